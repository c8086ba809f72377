//! The files a lesson names that are not scenes: a pack's target images and the steps' texts.

use std::path::Path;

use super::MAX_FILE_BYTES;
use crate::lesson::exercise;
use lightlab_model::files::{self, ReadProblem};
use lightlab_render::output::{PngLimits, check_png};

/// Reads a pack's target image: a PNG of exactly `size` pixels (RGB, 8 bits a channel; other
/// PNG colour types are read as RGB), or says why not (completing "target image NAME ...").
pub(super) fn read_target_image(p: &Path, size: Option<[u32; 2]>) -> Result<image::RgbImage, String> {
    let bytes = files::read(p, exercise::MAX_IMAGE_BYTES, "target image").map_err(|e| match e.problem {
        ReadProblem::Io(reason) => format!("cannot be read: {reason} (looked for {})", files::shown(p)),
        other => format!("cannot be read: {other}"),
    })?;
    let limits = PngLimits {
        max_side: exercise::MAX_SIZE,
        max_pixels: exercise::MAX_SIZE as u64 * exercise::MAX_SIZE as u64,
    };
    let img = check_png(&bytes, limits)
        .and_then(|png| png.decode_rgb8())
        .map_err(|e| format!("is not a PNG image of at most {0}x{0} pixels: {e}", exercise::MAX_SIZE))?;
    if let Some([w, h]) = size
        && img.dimensions() != (w, h)
    {
        return Err(format!(
            "is {}x{} pixels; the exercise grades at {w}x{h} (`size`)",
            img.width(),
            img.height()
        ));
    }
    Ok(img)
}

/// Reads a step's Markdown text, or says why not (completing "text file NAME ...").
pub(super) fn read_text(p: &Path) -> Result<String, String> {
    let bytes = files::read(p, MAX_FILE_BYTES, "text file").map_err(|e| match e.problem {
        ReadProblem::Io(reason) => format!("cannot be read: {reason} (looked for {})", files::shown(p)),
        ReadProblem::TooLarge { .. } => format!("is too large: {}", e.problem),
        other => format!("cannot be read: {other}"),
    })?;
    String::from_utf8(bytes.into_owned()).map_err(|e| {
        format!(
            "is not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        )
    })
}
