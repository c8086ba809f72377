//! The illumination model of the lecture (Hearn & Baker) and of OpenGL 1.x fixed-function
//! lighting, evaluated in `f64` at one surface point, with every term reported apart.
//!
//! This module is pure: it depends on `std`, `glam` and `serde` only, so the GPU renderer,
//! the CPU reference renderer, the explorer UI and the CLI all share one definition.
//!
//! Colour space: every colour and intensity here is *linear* RGB, each channel a plain
//! number (0 = black, 1 = the display's full intensity). Nothing is gamma-encoded.

mod batch;
mod energy;
mod eval;
mod falloff;
mod light;
mod material;
mod maths;
mod model;
mod normalisation;
mod quadrature;
mod term;

pub use batch::{BATCH, Points};
pub use energy::{
    ALBEDO_TOLERANCE, Albedo, blinn_albedo, directional_albedo, lambert_albedo, lobe_albedo, phong_albedo,
};
pub use eval::{
    Evaluation, Facing, LightTerms, Lighting, PointTerms, PreparedLighting, SurfacePoint, Viewer, evaluate,
    evaluate_with, evaluate_with_view, spot_cone, spot_factor, view_vector,
};
pub use falloff::{FALLOFF_LEVEL_DEFAULT, FalloffSolve, falloff_radius, solve_falloff};
pub use light::{Attenuation, Light, LightKind, LightSpace};
pub use material::Material;
pub use maths::{
    HALF_VECTOR_MIN, RADIAL_DENOMINATOR_MIN, angular_attenuation, guarded_pow, lobe_of_versine, radial_attenuation,
    safe_normalize, specular_lobe, versine, versine_deg,
};
pub use model::Model;
pub use normalisation::{SpecularNormalisation, blinn_albedo_normal, phong_albedo_normal, specular_factor};
pub use quadrature::Quadrature;
pub use term::Term;

/// A linear RGB triple (red, green, blue), each channel ≥ 0; 1.0 is full display intensity.
pub type Rgb = glam::DVec3;

#[cfg(test)]
mod batch_tests;
#[cfg(test)]
mod edge_tests;
#[cfg(test)]
mod energy_tests;
#[cfg(test)]
mod tests;
