//! The double-precision CPU reference renderer: the ground truth every other path is
//! measured against. Deterministic (a serial visibility pass, then a parallel shading pass
//! whose result does not depend on scheduling).
//!
//! Its files, each one job, read top-down:
//!
//! - `render.rs`: the entry points ([`render`], [`render_into`], [`render_terms`],
//!   [`render_reference`], [`render_rgb8`], [`render_rgb8_banded`]) and their options;
//! - `shader.rs`: the fragment shader, what shading a fragment needs and its colour;
//! - `point.rs`: one surface point shaded, what the shader and the vertex lighting share;
//! - `batch.rs`: a band's covered pixels shaded in batches of surface points, to RGB8 (with
//!   its AVX2 dispatch) or to f64 images;
//! - `vertex_light.rs`: the colours lit ahead of the fragments, at the vertices of per-vertex
//!   shading and the triangles of flat shading ([`light_vertices`]);
//! - `clamp.rs`: the one clamp of a colour channel to `[0, 1]`;
//! - `raster/`: visibility, which triangle covers each pixel centre, and where;
//! - `factors.rs`: factor maps, one factor of one light at every pixel;
//! - `image.rs`: the f64 image;
//! - `straightforward.rs`: the straightforward evaluation the fast renderer is checked
//!   against (for tests).

mod batch;
mod clamp;
mod factors;
mod image;
mod point;
mod raster;
mod render;
#[cfg(test)]
mod run_tests;
mod shader;
mod straightforward;
mod vertex_light;

pub use factors::{Factor, FactorMap, FactorValue, Undefined, factor_map};
pub use image::Image;
pub use point::VertexColours;
pub use raster::{Coverage, Fragment, rasterize, scene_frame};
pub use render::{
    ReferenceOptions, RenderOptions, render, render_into, render_reference, render_rgb8, render_rgb8_banded,
    render_terms, render_terms_into,
};
#[doc(hidden)]
pub use straightforward::render_straightforward;
pub use vertex_light::light_vertices;
