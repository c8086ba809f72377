//! The allowed range of every scene value, in one place: validation, the UI's widgets and
//! the README's tables use these.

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

/// Largest shininess or spot exponent allowed in `model`.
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
