//! Normalised specular: the scene key `specular_normalisation`, and the factor that makes the
//! specular lobe send back, at normal incidence, the share of the beam a Lambert term with the
//! same coefficient sends back (`π·k`, see `docs/energy.md`).

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use super::model::Model;

/// Whether the specular term is scaled to conserve energy (scene key
/// `specular_normalisation`, beside `model`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SpecularNormalisation {
    /// The lecture's and OpenGL's specular term as they stand: `ks·Il·cos^ns`.
    #[default]
    None,
    /// The specular term times [`specular_factor`]: its directional albedo at normal incidence
    /// is `π·ks`, that of a Lambert term with coefficient `ks`.
    Energy,
}

impl SpecularNormalisation {
    /// Both values, in the order the explorer lists them.
    pub const ALL: [SpecularNormalisation; 2] = [SpecularNormalisation::None, SpecularNormalisation::Energy];

    /// The scene-file spelling: `"none"` or `"energy"`.
    pub fn name(self) -> &'static str {
        match self {
            SpecularNormalisation::None => "none",
            SpecularNormalisation::Energy => "energy",
        }
    }
}

/// The directional albedo of the textbook Phong lobe `(V·R)^ns` at normal incidence, per unit
/// `ks`: `∫ cos^ns θ · cos θ dω` over the hemisphere `= 2π/(ns+2)` (sr; `π` at `ns = 0`).
pub fn phong_albedo_normal(ns: f64) -> f64 {
    2.0 * PI / (ns + 2.0)
}

/// The directional albedo of OpenGL's Blinn lobe `(N·H)^s` at normal incidence, per unit `Ks`
/// (sr), in closed form: with `L = N`, `N·H = cos(θo/2)`; putting `c = cos(θo/2)`,
/// `cos θo = 2c² − 1` and `sin θo dθo = −4c dc`,
/// `2π ∫_{1/√2}^{1} c^s (2c² − 1) 4c dc = 8π·[2(1 − 2^{−(s+4)/2})/(s+4) − (1 − 2^{−(s+2)/2})/(s+2)]`.
/// `π` at `s = 0`; `≈ 8π·s/((s+2)(s+4))` for large `s`.
pub fn blinn_albedo_normal(s: f64) -> f64 {
    let a = 2.0 * (1.0 - (-(s + 4.0) / 2.0).exp2()) / (s + 4.0);
    let b = (1.0 - (-(s + 2.0) / 2.0).exp2()) / (s + 2.0);
    8.0 * PI * (a - b)
}

/// The factor the specular term of `model` is multiplied by under `normalisation`, for
/// shininess `ns ≥ 0`: 1 for [`SpecularNormalisation::None`]; for
/// [`SpecularNormalisation::Energy`] `π / albedo(ns)` at normal incidence, which is exactly
/// `(ns+2)/2` for textbook Phong and `π /` [`blinn_albedo_normal`]`(s)` for OpenGL's Blinn (an
/// exact closed form; the usual `(s+8)/8` is up to 7.5% larger, at `s = 8`, and 1.4% at
/// `s = 128`, see `docs/energy.md`). Both are 1 at `ns = 0` and grow like `ns/2` and `s/8`.
pub fn specular_factor(model: Model, normalisation: SpecularNormalisation, ns: f64) -> f64 {
    match normalisation {
        SpecularNormalisation::None => 1.0,
        SpecularNormalisation::Energy => match model {
            Model::Textbook => (ns + 2.0) / 2.0,
            Model::OpenGl => PI / blinn_albedo_normal(ns),
        },
    }
}
