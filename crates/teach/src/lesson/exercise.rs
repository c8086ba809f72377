//! An exercise step: match a target image by changing only some of the scene's fields.
//!
//! In `lesson.toml`, under a `[[step]]` (whose `scene` is where the student starts):
//!
//! ```toml
//! [step.exercise]
//! target = "11-find-kd-target.toml"  # the scene whose image is to be matched (relative to the lesson folder)
//! fields = ["material.diffuse"]       # what the student may change; every other field is locked
//! size = [160, 160]                   # optional: the graded image, pixels (default 160x160)
//! pass = { flip_mean = 0.02, max_diff = 8 }   # upper limits on the comparison's figures
//! ```
//!
//! The pass rule's keys are [`lightlab_render::compare::Comparison`]'s figures: `max_diff` (8-bit
//! steps, whole number 0 to 255), `rmse` (8-bit steps), `share_over_1`, `share_over_4`
//! (shares 0 to 1), `flip_mean`, `flip_p95`, `flip_p99` (FLIP, 0 to 1). A submission passes
//! when every figure named is at most its limit.
//!
//! A student pack (`lightlab lessons pack`, see `docs/class.md`) holds no target scene: its
//! exercise names the target's image instead, rendered as grading renders it, and the lesson
//! carries the teacher's lesson's fingerprint in a `[pack]` table:
//!
//! ```toml
//! [pack]
//! fingerprint = "sha256:…"            # the teacher's lesson (see [`super::fingerprint`])
//! lightlab = "0.1.0"                  # the lightlab that made the pack
//!
//! [[step]]
//! # ...
//! [step.exercise]
//! target_image = "01-find-kd-target.png"   # RGB, 8 bits a channel, exactly `size`
//! fields = ["material.diffuse"]
//! size = [160, 160]
//! pass = { flip_mean = 0.05, max_diff = 12 }
//! ```

use std::path::PathBuf;

use image::RgbImage;

use lightlab_model::fields::FieldPath;
use lightlab_model::scene::Scene;
use lightlab_render::compare::Thresholds;

/// Default side of the graded image, pixels.
pub const DEFAULT_SIZE: u32 = 160;
/// Smallest side of the graded image, pixels.
pub const MIN_SIZE: u32 = 16;
/// Largest side of the graded image, pixels (the explorer renders it on every edit).
pub const MAX_SIZE: u32 = 1024;

/// Largest target image file a pack may hold, bytes (a 1024x1024 RGB image stored without
/// compression is about 3 MiB).
pub const MAX_IMAGE_BYTES: u64 = 8 * 1024 * 1024;

/// What the student's image is compared with.
#[derive(Clone, Debug, PartialEq)]
pub enum Target {
    /// The teacher's target scene, rendered when graded (a teacher's lesson).
    Scene(Box<Scene>),
    /// The target's image as grading renders it, `size` pixels (a student pack).
    Image(RgbImage),
}

/// A lesson step's exercise, loaded and validated.
#[derive(Clone, Debug, PartialEq)]
pub struct Exercise {
    /// The target the student is to match: a scene, or in a pack its image.
    pub target: Target,
    /// Where the target (scene or image) was loaded from.
    pub target_path: PathBuf,
    /// The fields the student may change (never empty; each one [`FieldPath::can_be_free`]
    /// and present in both the start and the target scene).
    pub fields: Vec<FieldPath>,
    /// Upper limits on the comparison's figures; at least one is set.
    pub pass: Thresholds,
    /// The graded image's width and height, pixels, each [`MIN_SIZE`] to [`MAX_SIZE`].
    pub size: [u32; 2],
}

impl Exercise {
    /// Whether the student may change `field`.
    pub fn is_free(&self, field: FieldPath) -> bool {
        self.fields.contains(&field)
    }

    /// The target scene, in a teacher's lesson; `None` in a pack, which holds only its image.
    pub fn target_scene(&self) -> Option<&Scene> {
        match &self.target {
            Target::Scene(s) => Some(s.as_ref()),
            Target::Image(_) => None,
        }
    }
}

/// The pass rule's keys, in the order they are listed and checked.
pub const RULE_KEYS: [&str; 7] = lightlab_render::compare::Check::NAMES;

/// Sets the limit `key` (one of [`RULE_KEYS`]) of `t` to `value`, or says why it cannot be
/// (an unknown key, a negative or non-finite limit, a share or FLIP limit above 1, a
/// `max_diff` that is not a whole number from 0 to 255).
pub fn set_limit(t: &mut Thresholds, key: &str, value: f64) -> Result<(), String> {
    if !value.is_finite() || value < 0.0 {
        return Err(format!("the limit {value} must be a number ≥ 0"));
    }
    let unit = |v: f64| -> Result<f64, String> {
        if v > 1.0 {
            Err(format!("the limit {v} is out of range; this figure is from 0 to 1"))
        } else {
            Ok(v)
        }
    };
    match key {
        "max_diff" => {
            if value.fract() != 0.0 || value > 255.0 {
                return Err(format!(
                    "the limit {value} is not a whole number of 8-bit steps from 0 to 255"
                ));
            }
            t.max_diff = Some(value as u8);
        }
        "rmse" => t.rmse = Some(value),
        "share_over_1" => t.share_over_1 = Some(unit(value)?),
        "share_over_4" => t.share_over_4 = Some(unit(value)?),
        "flip_mean" => t.flip_mean = Some(unit(value)?),
        "flip_p95" => t.flip_p95 = Some(unit(value)?),
        "flip_p99" => t.flip_p99 = Some(unit(value)?),
        _ => {
            return Err(format!(
                "`{key}` is not a figure of the comparison; use {}",
                RULE_KEYS.join(", ")
            ));
        }
    }
    Ok(())
}

/// Whether `t` sets any limit.
pub fn any_limit(t: &Thresholds) -> bool {
    *t != Thresholds::default()
}
