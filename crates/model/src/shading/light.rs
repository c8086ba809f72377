use glam::DVec3;
use serde::{Deserialize, Serialize};

use super::Rgb;

/// Radial attenuation coefficients `[a0, a1, a2]` of `f_rad(d) = 1/(a0 + a1·d + a2·d²)`,
/// each ≥ 0 (OpenGL's constant, linear and quadratic attenuation). The default `[1, 0, 0]`
/// means no attenuation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Attenuation(pub [f64; 3]);

impl Default for Attenuation {
    fn default() -> Self {
        Self([1.0, 0.0, 0.0])
    }
}

impl Attenuation {
    /// True for `[1, 0, 0]`, i.e. `f_rad ≡ 1`.
    pub fn is_none(&self) -> bool {
        self.0 == [1.0, 0.0, 0.0]
    }
}

/// What kind of light it is; each kind carries only the parameters it uses.
/// Positions and directions are in world space (right-handed, y up).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "lowercase")]
pub enum LightKind {
    /// Infinitely distant light. `direction` is where its light travels, so
    /// `L = −normalize(direction)` (OpenGL position `(−d, 0)`). No attenuation.
    Directional { direction: DVec3 },
    /// Light at `position`, shining in every direction, with radial attenuation.
    Point { position: DVec3, attenuation: Attenuation },
    /// Light at `position` shining into a cone around `direction`.
    /// `cutoff` is the half-angle `θl` in degrees (a point is lit where `φ ≤ θl`, `φ` the
    /// angle between the axis and the ray from the light to the point; 180 = no cone);
    /// `exponent` is `al` of `f_ang = cos^al φ`.
    Spot {
        position: DVec3,
        direction: DVec3,
        cutoff: f64,
        exponent: f64,
        attenuation: Attenuation,
    },
}

impl LightKind {
    /// Short lower-case name, as used in scene files.
    pub fn name(&self) -> &'static str {
        match self {
            LightKind::Directional { .. } => "directional",
            LightKind::Point { .. } => "point",
            LightKind::Spot { .. } => "spot",
        }
    }

    /// The light's position, `None` for a directional light.
    pub fn position(&self) -> Option<DVec3> {
        match *self {
            LightKind::Directional { .. } => None,
            LightKind::Point { position, .. } | LightKind::Spot { position, .. } => Some(position),
        }
    }

    /// Radial attenuation coefficients, `None` for a directional light.
    pub fn attenuation(&self) -> Option<Attenuation> {
        match *self {
            LightKind::Directional { .. } => None,
            LightKind::Point { attenuation, .. } | LightKind::Spot { attenuation, .. } => Some(attenuation),
        }
    }
}

/// Where a light's `position` and `direction` are given, which decides what it moves with
/// (Nate Robins' *lightposition* tutor): OpenGL transforms `GL_POSITION` and
/// `GL_SPOT_DIRECTION` by the modelview matrix current when they are set.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LightSpace {
    /// World coordinates (set after `gluLookAt`): the light stays put as the camera moves.
    #[default]
    World,
    /// Eye coordinates (set under an identity modelview, before `gluLookAt`): x right, y up,
    /// looking down −z, the eye at the origin. The light moves with the camera.
    Eye,
}

impl LightSpace {
    /// The scene-file spelling: `"world"` or `"eye"`.
    pub fn name(self) -> &'static str {
        match self {
            LightSpace::World => "world",
            LightSpace::Eye => "eye",
        }
    }
}

/// One light source: its kind and its colours (linear RGB intensities, each ≥ 0).
///
/// The textbook model uses `diffuse` as `Il` in the diffuse term and `specular` as `Il` in
/// the specular term (scene files set both at once with `color`); it ignores `ambient`.
/// The OpenGL model uses all three as `GL_AMBIENT`, `GL_DIFFUSE` and `GL_SPECULAR`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Light {
    pub kind: LightKind,
    /// OpenGL per-light ambient (`GL_AMBIENT`), default black.
    pub ambient: Rgb,
    /// Diffuse intensity `Il` (`GL_DIFFUSE`).
    pub diffuse: Rgb,
    /// Specular intensity `Il` (`GL_SPECULAR`).
    pub specular: Rgb,
    /// A disabled light contributes nothing (the UI's on/off switch).
    pub enabled: bool,
    /// What `kind`'s position and direction are relative to. The evaluation functions of this
    /// module read them as world space: a scene turns eye-fixed lights into world-fixed ones
    /// for its camera before anything is evaluated (`Scene::in_world`).
    #[serde(default)]
    pub space: LightSpace,
}

impl Light {
    /// A white light of the given kind with no ambient part.
    pub fn white(kind: LightKind) -> Self {
        Self {
            kind,
            ambient: Rgb::ZERO,
            diffuse: Rgb::ONE,
            specular: Rgb::ONE,
            enabled: true,
            space: LightSpace::World,
        }
    }
}
