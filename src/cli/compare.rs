use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::Context;
use clap::Args;
use lightlab::compare::{Thresholds, compare};
use lightlab::output::{CheckedPng, PngError, PngLimits, check_png};

/// Compare two PNG images: max per-channel difference (8-bit steps), RMSE, share of pixels more
/// than 1 and 4 steps off, FLIP mean / 95th / 99th percentile. Exits with status 2 when a
/// given threshold is exceeded.
#[derive(Args, Debug)]
pub struct CompareArgs {
    /// Reference image (PNG).
    pub reference: PathBuf,
    /// Image under test (PNG, same size).
    pub test: PathBuf,
    /// Write the FLIP error heat map here (PNG).
    #[arg(long)]
    pub diff: Option<PathBuf>,
    /// Print the figures as JSON.
    #[arg(long)]
    pub json: bool,
    /// Fail when any channel differs by more than this many 8-bit steps.
    #[arg(long)]
    pub max_diff: Option<u8>,
    /// Fail when the RMSE (8-bit steps) exceeds this.
    #[arg(long, value_parser = super::parse_limit)]
    pub max_rmse: Option<f64>,
    /// Fail when more than this share (0..1) of pixels is more than 1 step off.
    #[arg(long, value_parser = super::parse_unit_limit)]
    pub max_share_over_1: Option<f64>,
    /// Fail when more than this share (0..1) of pixels is more than 4 steps off.
    #[arg(long, value_parser = super::parse_unit_limit)]
    pub max_share_over_4: Option<f64>,
    /// Fail when the mean FLIP error exceeds this.
    #[arg(long, value_parser = super::parse_unit_limit)]
    pub max_flip_mean: Option<f64>,
    /// Fail when the 95th percentile of FLIP exceeds this.
    #[arg(long, value_parser = super::parse_unit_limit)]
    pub max_flip_p95: Option<f64>,
    /// Fail when the 99th percentile of FLIP exceeds this.
    #[arg(long, value_parser = super::parse_unit_limit)]
    pub max_flip_p99: Option<f64>,
}

/// Largest PNG file read, bytes: an RGBA image of [`super::MAX_PIXELS`] stored without
/// compression, and room for its chunk headers.
pub const MAX_PNG_BYTES: u64 = 4 * super::MAX_PIXELS + 16 * 1024 * 1024;

/// The size limits of an image compared: `render`'s ([`super::MAX_SIDE`] a side,
/// [`super::MAX_PIXELS`] in all).
const LIMITS: PngLimits = PngLimits {
    max_side: super::MAX_SIDE,
    max_pixels: super::MAX_PIXELS,
};

/// An image file's header, refused past [`LIMITS`] before any pixel is decoded.
fn checked<'a>(path: &Path, bytes: &'a [u8]) -> anyhow::Result<CheckedPng<'a>> {
    check_png(bytes, LIMITS).map_err(|e| match e {
        PngError::TooLarge { .. } => anyhow::anyhow!(
            "{}: {e}; compare takes at most {} a side and {} pixels in all",
            path.display(),
            super::MAX_SIDE,
            super::MAX_PIXELS
        ),
        _ => anyhow::anyhow!("{}: cannot read the image: {e}", path.display()),
    })
}

/// Decodes an image [`checked`] has passed.
fn decode(path: &Path, png: &CheckedPng) -> anyhow::Result<image::RgbImage> {
    png.decode_rgb8()
        .map_err(|e| anyhow::anyhow!("{}: cannot read the image: {e}", path.display()))
}

pub fn run(a: CompareArgs) -> anyhow::Result<ExitCode> {
    // Both headers first: an image too large for the memory budget is refused before either
    // is decoded.
    let read = |p: &Path| lightlab::files::read_bounded(p, MAX_PNG_BYTES, "image");
    let (r_bytes, t_bytes) = (read(&a.reference)?, read(&a.test)?);
    let (r_png, t_png) = (checked(&a.reference, &r_bytes)?, checked(&a.test, &t_bytes)?);
    if let Some(d) = &a.diff {
        super::check_output(d, &[&a.reference, &a.test])?;
    }
    let (r, t) = (decode(&a.reference, &r_png)?, decode(&a.test, &t_png)?);
    drop((r_bytes, t_bytes));
    let c = compare(&r, &t)
        .with_context(|| format!("cannot compare {} with {}", a.reference.display(), a.test.display()))?;
    let limits = Thresholds {
        max_diff: a.max_diff,
        rmse: a.max_rmse,
        share_over_1: a.max_share_over_1,
        share_over_4: a.max_share_over_4,
        flip_mean: a.max_flip_mean,
        flip_p95: a.max_flip_p95,
        flip_p99: a.max_flip_p99,
    };
    let failures = c.failures(&limits);
    if let Some(d) = &a.diff {
        let img = c.diff_image();
        lightlab::output::write_png_rgb8(d, img.width(), img.height(), img.as_raw())?;
    }
    if a.json {
        let v = serde_json::json!({
            "width": c.width, "height": c.height, "max_diff": c.max_diff, "rmse": c.rmse,
            "share_over_1": c.share_over_1, "share_over_4": c.share_over_4,
            "flip_mean": c.flip_mean, "flip_p95": c.flip_p95, "flip_p99": c.flip_p99,
            "pass": failures.is_empty(), "failures": failures,
        });
        outln!("{}", serde_json::to_string_pretty(&v)?)?;
    } else {
        outln!("size          {}x{}", c.width, c.height)?;
        outln!("max_diff      {} steps", c.max_diff)?;
        outln!("rmse          {:.4} steps", c.rmse)?;
        outln!("share_over_1  {:.4}%", 100.0 * c.share_over_1)?;
        outln!("share_over_4  {:.4}%", 100.0 * c.share_over_4)?;
        outln!("flip_mean     {:.6}", c.flip_mean)?;
        outln!("flip_p95      {:.6}", c.flip_p95)?;
        outln!("flip_p99      {:.6}", c.flip_p99)?;
        for f in &failures {
            eprintln!("lightlab: FAIL: {f}");
        }
    }
    Ok(if failures.is_empty() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(2)
    })
}
