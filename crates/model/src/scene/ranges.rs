//! The allowed range of every scene value, in one place: validation, the UI's widgets and
//! docs/scene-files.md quotes these.

use crate::shading::Model;

/// Largest colour or intensity channel accepted (lights brighter than 1 are fine; the sum is
/// clamped on display and reported as over-range).
pub const COLOR_MAX: f64 = 1000.0;
/// Largest magnitude of a position coordinate, world units.
pub const COORD_MAX: f64 = 1e30;
/// Largest attenuation coefficient.
pub const ATTENUATION_MAX: f64 = 1e30;
/// Largest shininess / spot exponent in the textbook model (OpenGL allows 128).
pub const EXPONENT_MAX_TEXTBOOK: f64 = 1e30;
/// OpenGL's limit for `GL_SHININESS` and `GL_SPOT_EXPONENT`.
pub const EXPONENT_MAX_OPENGL: f64 = 128.0;
/// Largest spot cutoff (cone half-angle, degrees) in the textbook model.
pub const CUTOFF_MAX_TEXTBOOK: f64 = 180.0;
/// OpenGL's largest `GL_SPOT_CUTOFF` that makes a cone, degrees.
pub const CUTOFF_MAX_OPENGL: f64 = 90.0;
/// The cutoff that means "not a spotlight" (no cone), degrees; allowed in both models.
pub const CUTOFF_NONE: f64 = 180.0;
/// Field of view limits, degrees.
pub const FOV_MIN: f64 = 1.0;
pub const FOV_MAX: f64 = 179.0;

/// Largest shininess or spot exponent OpenGL accepts (`GL_SHININESS`, `GL_SPOT_EXPONENT`) in
/// `model`: 128 for OpenGL, the textbook's own limit otherwise. A scene keeps larger values
/// in the OpenGL model too (switching models loses nothing); [`beyond_opengl`] names them.
pub fn exponent_max(model: Model) -> f64 {
    match model {
        Model::Textbook => EXPONENT_MAX_TEXTBOOK,
        Model::OpenGl => EXPONENT_MAX_OPENGL,
    }
}

/// Largest spot cutoff that makes a cone in `model`, degrees (see [`cutoff_allowed`]).
pub fn cutoff_max(model: Model) -> f64 {
    match model {
        Model::Textbook => CUTOFF_MAX_TEXTBOOK,
        Model::OpenGl => CUTOFF_MAX_OPENGL,
    }
}

/// Whether a spot cutoff (degrees) is allowed in `model`: textbook `[0, 180]`, OpenGL
/// `[0, 90]` or exactly `180` (no spotlight).
pub fn cutoff_allowed(model: Model, cutoff: f64) -> bool {
    match model {
        Model::Textbook => (0.0..=CUTOFF_MAX_TEXTBOOK).contains(&cutoff),
        Model::OpenGl => (0.0..=CUTOFF_MAX_OPENGL).contains(&cutoff) || cutoff == CUTOFF_NONE,
    }
}

/// Human-readable cutoff range for `model`.
pub fn cutoff_range_text(model: Model) -> &'static str {
    match model {
        Model::Textbook => "0 to 180 degrees",
        Model::OpenGl => "0 to 90 degrees, or exactly 180 (no spotlight) as in OpenGL",
    }
}

/// What OpenGL does with a value beyond its range, said where the explorer marks one.
pub const OPENGL_REJECTS: &str = "glMaterialf / glLightf would fail with GL_INVALID_VALUE and keep the \
previous value (until set: 0 for GL_SHININESS and GL_SPOT_EXPONENT, 180 for GL_SPOT_CUTOFF); lightlab \
draws the formula with the value as it is, and the textbook model keeps it";

/// One value of a scene that OpenGL 1.x would refuse.
#[derive(Clone, Debug, PartialEq)]
pub struct Beyond {
    /// The light it belongs to (`None`: the material).
    pub light: Option<usize>,
    /// The GL name: `GL_SHININESS`, `GL_SPOT_EXPONENT` or `GL_SPOT_CUTOFF`.
    pub gl_name: &'static str,
    /// The value.
    pub value: f64,
    /// OpenGL's range, in words.
    pub range: &'static str,
}

impl Beyond {
    /// E.g. "GL_SHININESS 150 is beyond OpenGL's 0 to 128".
    pub fn describe(&self) -> String {
        let whose = self.light.map(|l| format!(" of light {l}")).unwrap_or_default();
        format!(
            "{}{whose} {} is beyond OpenGL's {}",
            self.gl_name, self.value, self.range
        )
    }
}

/// Whether an exponent (`GL_SHININESS`, `GL_SPOT_EXPONENT`) is within OpenGL's `[0, 128]`.
pub fn opengl_exponent_ok(x: f64) -> bool {
    (0.0..=EXPONENT_MAX_OPENGL).contains(&x)
}

/// The values of `scene` that OpenGL 1.x would refuse (whatever the scene's model): shininess
/// and spot exponents above 128, spot cutoffs between 90 and 180 degrees.
pub fn beyond_opengl(scene: &super::Scene) -> Vec<Beyond> {
    let mut out = Vec::new();
    let shininess = scene.material.shininess;
    if !opengl_exponent_ok(shininess) {
        out.push(Beyond {
            light: None,
            gl_name: "GL_SHININESS",
            value: shininess,
            range: "0 to 128",
        });
    }
    for (i, l) in scene.lights.iter().enumerate() {
        if let crate::shading::LightKind::Spot { cutoff, exponent, .. } = l.kind {
            if !opengl_exponent_ok(exponent) {
                out.push(Beyond {
                    light: Some(i),
                    gl_name: "GL_SPOT_EXPONENT",
                    value: exponent,
                    range: "0 to 128",
                });
            }
            if !cutoff_allowed(Model::OpenGl, cutoff) {
                out.push(Beyond {
                    light: Some(i),
                    gl_name: "GL_SPOT_CUTOFF",
                    value: cutoff,
                    range: "0 to 90 degrees, or 180",
                });
            }
        }
    }
    out
}
