//! The scene file as TOML reads it: every key optional and spanned, so that a problem names
//! its line, column and key; unknown keys are errors.

use serde::Deserialize;
use toml::Spanned;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawScene {
    pub(super) model: Option<Spanned<String>>,
    pub(super) specular_normalisation: Option<Spanned<String>>,
    pub(super) shading: Option<Spanned<String>>,
    pub(super) two_sided: Option<Spanned<bool>>,
    pub(super) background: Option<Spanned<[f64; 3]>>,
    pub(super) camera: Option<Spanned<RawCamera>>,
    pub(super) ambient: Option<Spanned<RawAmbient>>,
    pub(super) material: Option<Spanned<RawMaterial>>,
    pub(super) object: Option<Spanned<RawObject>>,
    #[serde(default)]
    pub(super) light: Vec<Spanned<RawLight>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawCamera {
    pub(super) eye: Option<Spanned<[f64; 3]>>,
    pub(super) target: Option<Spanned<[f64; 3]>>,
    pub(super) up: Option<Spanned<[f64; 3]>>,
    pub(super) fov_y: Option<Spanned<f64>>,
    pub(super) local_viewer: Option<Spanned<bool>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawAmbient {
    pub(super) color: Option<Spanned<[f64; 3]>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawMaterial {
    pub(super) preset: Option<Spanned<String>>,
    pub(super) ambient: Option<Spanned<[f64; 3]>>,
    pub(super) diffuse: Option<Spanned<[f64; 3]>>,
    pub(super) specular: Option<Spanned<[f64; 3]>>,
    pub(super) emission: Option<Spanned<[f64; 3]>>,
    pub(super) shininess: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawObject {
    pub(super) shape: Option<Spanned<String>>,
    pub(super) detail: Option<Spanned<i64>>,
    pub(super) obj: Option<Spanned<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawLight {
    #[serde(rename = "type")]
    pub(super) kind: Option<Spanned<String>>,
    pub(super) enabled: Option<Spanned<bool>>,
    pub(super) color: Option<Spanned<[f64; 3]>>,
    pub(super) ambient: Option<Spanned<[f64; 3]>>,
    pub(super) diffuse: Option<Spanned<[f64; 3]>>,
    pub(super) specular: Option<Spanned<[f64; 3]>>,
    /// `[x, y, z]`, or OpenGL's `GL_POSITION` `[x, y, z, w]` (w = 0: a directional light).
    pub(super) position: Option<Spanned<Vec<f64>>>,
    pub(super) direction: Option<Spanned<[f64; 3]>>,
    pub(super) cutoff: Option<Spanned<f64>>,
    pub(super) exponent: Option<Spanned<f64>>,
    pub(super) attenuation: Option<Spanned<[f64; 3]>>,
    /// `"world"` (default) or `"eye"`: what `position` and `direction` are relative to.
    pub(super) space: Option<Spanned<String>>,
}
