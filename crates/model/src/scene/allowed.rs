//! What each kind of scene value accepts, and the words that refuse one: the one definition
//! the scene loader checks a file with and the table of fields (`crate::fields`) checks an
//! edit with, so a value the loader refuses is refused by an edit with the same message. The
//! limits themselves are [`ranges`]'s.

use glam::DVec3;

use super::Camera;
use super::ranges::{self, ATTENUATION_MAX, COLOR_MAX, COORD_MAX};
use crate::shading::Model;

/// The values one scene field accepts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Allowed {
    /// A shininess or spot exponent: 0 to [`ranges::EXPONENT_MAX_TEXTBOOK`] in either model
    /// (OpenGL's 128 is marked, not refused).
    Exponent,
    /// A spot cutoff, degrees: 0 to 180 in either model (OpenGL's 90 is marked, not refused).
    Cutoff,
    /// The vertical field of view, degrees: [`ranges::FOV_MIN`] to [`ranges::FOV_MAX`].
    FieldOfView,
    /// A colour or intensity, linear RGB: each channel 0 to `max`.
    Colour {
        /// The largest channel (1 for the background, [`COLOR_MAX`] elsewhere).
        max: f64,
    },
    /// A point: each coordinate finite and within ±[`COORD_MAX`], world or eye units.
    Point,
    /// A direction: as [`Allowed::Point`] and not the zero vector.
    Direction,
    /// Attenuation `[a0, a1, a2]`: each 0 to [`ATTENUATION_MAX`].
    Attenuation,
    /// One of these names, as a scene file spells them.
    Choice(&'static [&'static str]),
    /// On or off (`true` / `false`).
    OnOff,
    /// Changed only as a whole with what depends on it (the object, the lights, a light's
    /// type): never edited as one value.
    Whole,
}

/// Every colour that is not the background: 0 to [`COLOR_MAX`] a channel.
pub const COLOUR: Allowed = Allowed::Colour { max: COLOR_MAX };
/// The background: 0 to 1 a channel (it is a pixel, not an intensity).
pub const BACKGROUND: Allowed = Allowed::Colour { max: 1.0 };

/// `x` as a message shows it (exponent notation from a million on).
pub fn fmt_num(x: f64) -> String {
    if x.abs() >= 1e6 && x.is_finite() {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// The allowed range of a shininess or spot exponent, as messages say it.
pub fn exponent_range_text() -> String {
    format!(
        "0 to {:e} (OpenGL itself takes 0 to 128; lightlab keeps larger values in model = \"opengl\" and marks them)",
        ranges::EXPONENT_MAX_TEXTBOOK
    )
}

impl Allowed {
    /// The range of one number or of each of three (a channel, a coordinate, a
    /// coefficient), for widgets; `None` for names, on/off and whole values.
    pub fn range(self) -> Option<(f64, f64)> {
        match self {
            Allowed::Exponent => Some((0.0, ranges::EXPONENT_MAX_TEXTBOOK)),
            Allowed::Cutoff => Some((0.0, ranges::CUTOFF_MAX_TEXTBOOK)),
            Allowed::FieldOfView => Some((ranges::FOV_MIN, ranges::FOV_MAX)),
            Allowed::Colour { max } => Some((0.0, max)),
            Allowed::Point | Allowed::Direction => Some((-COORD_MAX, COORD_MAX)),
            Allowed::Attenuation => Some((0.0, ATTENUATION_MAX)),
            Allowed::Choice(_) | Allowed::OnOff | Allowed::Whole => None,
        }
    }

    /// The range of a single number in words, as the loader's messages say it.
    pub fn number_text(self) -> String {
        match self {
            Allowed::Exponent => exponent_range_text(),
            Allowed::Cutoff => format!(
                "{} (OpenGL itself takes {})",
                ranges::cutoff_range_text(Model::Textbook),
                ranges::cutoff_range_text(Model::OpenGl)
            ),
            Allowed::FieldOfView => format!("{} to {} degrees", ranges::FOV_MIN, ranges::FOV_MAX),
            other => match other.range() {
                Some((lo, hi)) => format!("{} to {}", fmt_num(lo), fmt_num(hi)),
                None => "not a number".into(),
            },
        }
    }

    /// Whether the single number `x` is allowed; the error is the loader's message.
    pub fn check_number(self, x: f64) -> Result<(), String> {
        let Some((lo, hi)) = self.range().filter(|_| self.is_single_number()) else {
            return Err(format!(
                "{} is a number; this field takes {}",
                fmt_num(x),
                self.describe()
            ));
        };
        if !x.is_finite() {
            Err(format!(
                "{} is not a finite number; allowed: {}",
                fmt_num(x),
                self.number_text()
            ))
        } else if x < lo || x > hi {
            Err(format!(
                "{} is out of range; allowed: {}",
                fmt_num(x),
                self.number_text()
            ))
        } else {
            Ok(())
        }
    }

    /// Whether the three numbers `c` are allowed; the error is the loader's message.
    pub fn check_triple(self, c: [f64; 3]) -> Result<(), String> {
        match self {
            Allowed::Colour { max } => {
                for (x, ch) in c.iter().zip(["red", "green", "blue"]) {
                    if !x.is_finite() || *x < 0.0 || *x > max {
                        let what = if x.is_finite() {
                            "is out of range"
                        } else {
                            "is not a finite number"
                        };
                        return Err(format!(
                            "{ch} channel {} {what}; allowed: 0 to {} (linear RGB)",
                            fmt_num(*x),
                            fmt_num(max)
                        ));
                    }
                }
                Ok(())
            }
            Allowed::Point | Allowed::Direction => {
                if c.iter().any(|x| !x.is_finite() || x.abs() > COORD_MAX) {
                    Err(format!(
                        "{c:?} has a coordinate that is not finite or beyond ±{COORD_MAX:e}"
                    ))
                } else if self == Allowed::Direction && DVec3::from_array(c) == DVec3::ZERO {
                    Err("must not be the zero vector (it gives a direction)".into())
                } else {
                    Ok(())
                }
            }
            Allowed::Attenuation => {
                if c.iter().any(|x| !x.is_finite() || *x < 0.0 || *x > ATTENUATION_MAX) {
                    Err(format!(
                        "{c:?}: each of [a0, a1, a2] must be a finite number from 0 to {ATTENUATION_MAX:e} (OpenGL rejects negative attenuation)"
                    ))
                } else {
                    Ok(())
                }
            }
            other => Err(format!("{c:?} is three numbers; this field takes {}", other.describe())),
        }
    }

    /// Whether the name `s` is one of the choices (`true` / `false` for on/off); the error is
    /// the loader's message.
    pub fn check_name(self, s: &str) -> Result<(), String> {
        match self {
            Allowed::Choice(names) if names.contains(&s) => Ok(()),
            Allowed::OnOff if s == "true" || s == "false" => Ok(()),
            Allowed::Choice(names) => Err(not_one_of(s, names)),
            Allowed::OnOff => Err(format!("\"{s}\" is not one of true, false")),
            other => Err(format!("\"{s}\" is a name; this field takes {}", other.describe())),
        }
    }

    /// What the field takes, in words (for a value of the wrong shape).
    pub fn describe(self) -> String {
        match self {
            Allowed::Colour { .. } => format!("[red, green, blue], each {}", self.number_text()),
            Allowed::Point => "[x, y, z]".into(),
            Allowed::Direction => "[x, y, z], not all 0".into(),
            Allowed::Attenuation => format!("[a0, a1, a2], each {}", self.number_text()),
            Allowed::Choice(names) => format!("one of {}", names.join(", ")),
            Allowed::OnOff => "true or false".into(),
            Allowed::Whole => "no single value: it changes with what depends on it".into(),
            Allowed::Exponent | Allowed::Cutoff | Allowed::FieldOfView => format!("a number, {}", self.number_text()),
        }
    }

    fn is_single_number(self) -> bool {
        matches!(self, Allowed::Exponent | Allowed::Cutoff | Allowed::FieldOfView)
    }
}

/// The message for a name that is none of `names`.
pub fn not_one_of(s: &str, names: &[&str]) -> String {
    let names: Vec<String> = names.iter().map(|n| format!("\"{n}\"")).collect();
    format!("\"{s}\" is not one of {}", names.join(", "))
}

/// Which camera value a problem of the camera as a whole is said of.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CameraKey {
    /// `camera.eye`.
    Eye,
    /// `camera.up`.
    Up,
}

/// What is wrong with a camera as a whole, if anything: the eye at the target, or up along
/// the view direction. The key it is said of and the loader's message.
pub fn camera_problem(cam: &Camera) -> Option<(CameraKey, &'static str)> {
    let dir = cam.target - cam.eye;
    if dir == DVec3::ZERO {
        return Some((
            CameraKey::Eye,
            "the eye must not be at the target (the view direction would be undefined)",
        ));
    }
    if cam.up != DVec3::ZERO {
        let f = crate::shading::safe_normalize(dir);
        let u = crate::shading::safe_normalize(cam.up);
        if f.cross(u).length() < 1e-9 {
            return Some((
                CameraKey::Up,
                "must not be parallel to the view direction (target − eye)",
            ));
        }
    }
    None
}

/// The spellings of `model`, `specular_normalisation`, `shading` and a light's `space`.
pub mod names {
    /// `model`.
    pub const MODEL: &[&str] = &["textbook", "opengl"];
    /// `specular_normalisation`.
    pub const SPECULAR_NORMALISATION: &[&str] = &["none", "energy"];
    /// `shading`.
    pub const SHADING: &[&str] = &["pixel", "vertex", "flat"];
    /// A light's `space`.
    pub const SPACE: &[&str] = &["world", "eye"];
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Shading;
    use crate::shading::{LightSpace, SpecularNormalisation};

    #[test]
    fn the_names_are_the_types_own_spellings() {
        assert_eq!(names::MODEL, [Model::Textbook.name(), Model::OpenGl.name()]);
        assert_eq!(
            names::SPECULAR_NORMALISATION,
            SpecularNormalisation::ALL.map(|n| n.name())
        );
        assert_eq!(names::SHADING, Shading::ALL.map(|s| s.name()));
        assert_eq!(names::SPACE, [LightSpace::World.name(), LightSpace::Eye.name()]);
    }

    #[test]
    fn ranges_refuse_outside_and_keep_their_ends() {
        assert!(Allowed::Exponent.check_number(0.0).is_ok());
        assert!(Allowed::Exponent.check_number(ranges::EXPONENT_MAX_TEXTBOOK).is_ok());
        assert!(Allowed::Exponent.check_number(-0.5).is_err());
        assert!(Allowed::Cutoff.check_number(180.0).is_ok());
        assert!(Allowed::Cutoff.check_number(180.5).is_err());
        assert!(Allowed::FieldOfView.check_number(0.5).is_err());
        assert!(BACKGROUND.check_triple([1.0, 0.0, 0.0]).is_ok());
        assert_eq!(
            BACKGROUND.check_triple([0.0, 2.0, 0.0]).unwrap_err(),
            "green channel 2 is out of range; allowed: 0 to 1 (linear RGB)"
        );
        assert!(Allowed::Direction.check_triple([0.0; 3]).is_err());
        assert!(Allowed::Point.check_triple([0.0; 3]).is_ok());
        assert!(Allowed::Attenuation.check_triple([0.0, -1.0, 0.0]).is_err());
        assert!(Allowed::Choice(names::MODEL).check_name("opengl").is_ok());
        assert_eq!(
            Allowed::Choice(names::MODEL).check_name("gl").unwrap_err(),
            "\"gl\" is not one of \"textbook\", \"opengl\""
        );
    }
}
