use serde::{Deserialize, Serialize};

use super::Rgb;

/// A surface's reflectances (the lecture's `ka`, `kd`, `ks`), emission `ke` and Phong
/// exponent `ns`. Colours are linear RGB, usually in `[0, 1]`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Material {
    /// `ka`: fraction of ambient light reflected, per channel.
    pub ambient: Rgb,
    /// `kd`: fraction of incident light scattered diffusely (Lambert), per channel.
    pub diffuse: Rgb,
    /// `ks`: fraction of incident light reflected specularly (Phong / Blinn), per channel.
    pub specular: Rgb,
    /// `ke`: light emitted by the surface itself, added unattenuated.
    pub emission: Rgb,
    /// `ns`: specular exponent, ≥ 0 (OpenGL accepts 0..=128).
    pub shininess: f64,
}

impl Default for Material {
    /// OpenGL 1.x's default material: Ka 0.2, Kd 0.8, Ks 0, Ke 0, shininess 0.
    fn default() -> Self {
        Self {
            ambient: Rgb::splat(0.2),
            diffuse: Rgb::splat(0.8),
            specular: Rgb::ZERO,
            emission: Rgb::ZERO,
            shininess: 0.0,
        }
    }
}
