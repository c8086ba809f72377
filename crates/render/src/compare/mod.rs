//! Image comparison: the metrics lightlab's own snapshot tests use, offered to users (course
//! auto-graders, their own snapshot tests) through `lightlab compare`.
//!
//! Images are 8-bit RGB. Differences are in 8-bit steps (1 step = 1/255). FLIP is NVIDIA's
//! perceptual metric (through the `nv-flip` crate) at its default 67 pixels per degree; its
//! percentiles are plain (unweighted) shares of pixels.

use image::RgbImage;

/// Why two images cannot be compared.
#[derive(Debug, thiserror::Error)]
pub enum CompareError {
    #[error("the images differ in size: {0}x{1} and {2}x{3}")]
    SizeMismatch(u32, u32, u32, u32),
    #[error("the images are empty")]
    Empty,
}

/// Every figure of one comparison: the pixel differences ([`PixelFigures`], read through
/// `Deref`: `c.max_diff`) and FLIP's.
#[derive(Clone, Debug)]
pub struct Comparison {
    /// The figures that need no FLIP.
    pub pixels: PixelFigures,
    /// Mean FLIP error (0 = identical, 1 = as different as can be).
    pub flip_mean: f64,
    /// 95th percentile of the per-pixel FLIP error.
    pub flip_p95: f64,
    /// 99th percentile of the per-pixel FLIP error.
    pub flip_p99: f64,
    flip_map: Vec<f32>,
}

impl std::ops::Deref for Comparison {
    type Target = PixelFigures;

    fn deref(&self) -> &PixelFigures {
        &self.pixels
    }
}

impl Comparison {
    /// The per-pixel FLIP error as a heat map (NVIDIA's magma colour map; black = equal).
    pub fn diff_image(&self) -> RgbImage {
        let lut = nv_flip::magma_lut();
        let map = nv_flip::FlipImageFloat::with_data(self.width, self.height, &self.flip_map);
        let rgb = map.apply_color_lut(&lut).to_vec();
        RgbImage::from_raw(self.width, self.height, rgb).unwrap_or_else(|| RgbImage::new(self.width, self.height))
    }

    /// Each figure `limits` sets, its value and its limit, in the order of [`Check::NAMES`].
    pub fn checks(&self, limits: &Thresholds) -> Vec<Check> {
        let figures = [
            (self.max_diff as f64, limits.max_diff.map(f64::from)),
            (self.rmse, limits.rmse),
            (self.share_over_1, limits.share_over_1),
            (self.share_over_4, limits.share_over_4),
            (self.flip_mean, limits.flip_mean),
            (self.flip_p95, limits.flip_p95),
            (self.flip_p99, limits.flip_p99),
        ];
        Check::NAMES
            .iter()
            .zip(figures)
            .filter_map(|(name, (value, limit))| limit.map(|limit| Check { name, value, limit }))
            .collect()
    }

    /// The figures that exceed `limits`, as human-readable lines (empty when all pass).
    pub fn failures(&self, limits: &Thresholds) -> Vec<String> {
        self.checks(limits)
            .into_iter()
            .filter(|c| !c.passed())
            .map(|c| format!("{} = {:.6} exceeds {}", c.name, c.value, c.limit))
            .collect()
    }
}

/// One figure of a comparison held against its limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Check {
    /// The figure's name, one of [`Check::NAMES`].
    pub name: &'static str,
    /// Its value (units as in [`Comparison`]).
    pub value: f64,
    /// The largest value that passes.
    pub limit: f64,
}

impl Check {
    /// The figures a limit can be set on, in the order they are checked and reported.
    pub const NAMES: [&'static str; 7] = [
        "max_diff",
        "rmse",
        "share_over_1",
        "share_over_4",
        "flip_mean",
        "flip_p95",
        "flip_p99",
    ];

    /// Whether the value is within its limit.
    pub fn passed(&self) -> bool {
        self.value <= self.limit
    }

    /// How far the value is past its limit (0 when it passes), in the figure's units.
    pub fn over(&self) -> f64 {
        (self.value - self.limit).max(0.0)
    }
}

/// Upper limits for a pass; `None` means not checked.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Thresholds {
    pub max_diff: Option<u8>,
    pub rmse: Option<f64>,
    pub share_over_1: Option<f64>,
    pub share_over_4: Option<f64>,
    pub flip_mean: Option<f64>,
    pub flip_p95: Option<f64>,
    pub flip_p99: Option<f64>,
}

/// The figures of a comparison that need no FLIP: the largest difference, the RMSE and the
/// shares of pixels off by more than 1, 2 and 4 steps (the same numbers as [`compare`]'s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelFigures {
    pub width: u32,
    pub height: u32,
    /// Largest absolute difference of any channel of any pixel, in 8-bit steps.
    pub max_diff: u8,
    /// Root-mean-square difference over all channels, in 8-bit steps.
    pub rmse: f64,
    /// Share of pixels (0..1) with some channel more than 1 step off.
    pub share_over_1: f64,
    /// Share of pixels (0..1) with some channel more than 2 steps off.
    pub share_over_2: f64,
    /// Share of pixels (0..1) with some channel more than 4 steps off.
    pub share_over_4: f64,
}

/// [`PixelFigures`] of `test` against `reference` (RGB8, the same size, not empty): one pass
/// over the bytes, no FLIP.
pub fn pixel_figures(reference: &RgbImage, test: &RgbImage) -> Result<PixelFigures, CompareError> {
    let (w, h) = reference.dimensions();
    if test.dimensions() != (w, h) {
        let (tw, th) = test.dimensions();
        return Err(CompareError::SizeMismatch(w, h, tw, th));
    }
    if w == 0 || h == 0 {
        return Err(CompareError::Empty);
    }
    let (a, b) = (reference.as_raw(), test.as_raw());
    let mut max_diff = 0u8;
    let mut sq = 0f64;
    let (mut over1, mut over2, mut over4) = (0usize, 0usize, 0usize);
    for (pa, pb) in a.chunks_exact(3).zip(b.chunks_exact(3)) {
        let mut m = 0u8;
        for c in 0..3 {
            let d = pa[c].abs_diff(pb[c]);
            m = m.max(d);
            sq += (d as f64) * (d as f64);
        }
        max_diff = max_diff.max(m);
        over1 += (m > 1) as usize;
        over2 += (m > 2) as usize;
        over4 += (m > 4) as usize;
    }
    let n = (w as usize * h as usize) as f64;
    Ok(PixelFigures {
        width: w,
        height: h,
        max_diff,
        rmse: (sq / (3.0 * n)).sqrt(),
        share_over_1: over1 as f64 / n,
        share_over_2: over2 as f64 / n,
        share_over_4: over4 as f64 / n,
    })
}

/// Compares `reference` with `test`.
pub fn compare(reference: &RgbImage, test: &RgbImage) -> Result<Comparison, CompareError> {
    let p = pixel_figures(reference, test)?;
    let (w, h) = (p.width, p.height);
    let flip = nv_flip::flip(
        nv_flip::FlipImageRgb8::with_data(w, h, reference.as_raw()),
        nv_flip::FlipImageRgb8::with_data(w, h, test.as_raw()),
        nv_flip::DEFAULT_PIXELS_PER_DEGREE,
    );
    let mut pool = nv_flip::FlipPool::from_image(&flip);
    Ok(Comparison {
        pixels: p,
        flip_mean: pool.mean() as f64,
        flip_p95: pool.get_percentile(0.95, false) as f64,
        flip_p99: pool.get_percentile(0.99, false) as f64,
        flip_map: flip.to_vec(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grey(w: u32, h: u32, v: u8) -> RgbImage {
        RgbImage::from_pixel(w, h, image::Rgb([v, v, v]))
    }

    fn gradient(w: u32, h: u32) -> RgbImage {
        RgbImage::from_fn(w, h, |x, y| image::Rgb([(x * 4) as u8, (y * 4) as u8, 128]))
    }

    #[test]
    fn pixel_figures_are_the_figures_compare_gives() {
        let a = gradient(48, 32);
        let mut b = a.clone();
        for (i, p) in b.pixels_mut().enumerate() {
            p.0[i % 3] = p.0[i % 3].saturating_add((i % 7) as u8);
        }
        let c = compare(&a, &b).unwrap();
        let p = pixel_figures(&a, &b).unwrap();
        assert_eq!(
            (
                p.width,
                p.height,
                p.max_diff,
                p.rmse,
                p.share_over_1,
                p.share_over_2,
                p.share_over_4
            ),
            (
                c.width,
                c.height,
                c.max_diff,
                c.rmse,
                c.share_over_1,
                c.share_over_2,
                c.share_over_4
            )
        );
        assert_eq!(p.max_diff, 6);
        assert!(matches!(
            pixel_figures(&a, &gradient(4, 4)),
            Err(CompareError::SizeMismatch(48, 32, 4, 4))
        ));
        assert!(matches!(
            pixel_figures(&grey(0, 0, 1), &grey(0, 0, 1)),
            Err(CompareError::Empty)
        ));
    }

    #[test]
    fn identical_images_are_zero_everywhere() {
        let a = gradient(48, 32);
        let c = compare(&a, &a).unwrap();
        assert_eq!(c.max_diff, 0);
        assert_eq!(c.rmse, 0.0);
        assert_eq!(c.share_over_1, 0.0);
        assert_eq!(c.flip_mean, 0.0);
        assert_eq!(c.flip_p99, 0.0);
        assert!(
            c.failures(&Thresholds {
                max_diff: Some(0),
                flip_mean: Some(0.0),
                ..Default::default()
            })
            .is_empty()
        );
    }

    #[test]
    fn one_pixel_off_by_k_steps() {
        // 40×25 = 1000 pixels; one channel of one pixel off by 9: max 9, RMSE = sqrt(81/3000),
        // share over 1 and over 4 = 1/1000.
        let a = grey(40, 25, 100);
        let mut b = a.clone();
        b.get_pixel_mut(7, 3).0[1] = 109;
        let c = compare(&a, &b).unwrap();
        assert_eq!(c.max_diff, 9);
        assert!((c.rmse - (81.0f64 / 3000.0).sqrt()).abs() < 1e-12);
        assert!((c.share_over_1 - 0.001).abs() < 1e-12);
        assert!((c.share_over_4 - 0.001).abs() < 1e-12);
        assert!(c.flip_mean > 0.0 && c.flip_mean < 0.01, "{}", c.flip_mean);
        let f = c.failures(&Thresholds {
            max_diff: Some(4),
            ..Default::default()
        });
        assert_eq!(f.len(), 1, "{f:?}");
    }

    #[test]
    fn constant_offset() {
        // Every channel +3: max 3, RMSE 3, all pixels over 1 step, none over 4.
        let a = grey(32, 32, 60);
        let b = grey(32, 32, 63);
        let c = compare(&a, &b).unwrap();
        assert_eq!(c.max_diff, 3);
        assert!((c.rmse - 3.0).abs() < 1e-12);
        assert_eq!(c.share_over_1, 1.0);
        assert_eq!(c.share_over_4, 0.0);
        // FLIP sees a uniform small colour difference: non-zero and the same everywhere.
        assert!(c.flip_mean > 0.0);
        assert!((c.flip_p95 - c.flip_mean).abs() < 0.02);
    }

    #[test]
    fn black_against_white_is_large() {
        let c = compare(&grey(16, 16, 0), &grey(16, 16, 255)).unwrap();
        assert_eq!(c.max_diff, 255);
        assert!(c.flip_mean > 0.5, "{}", c.flip_mean);
        assert_eq!(c.diff_image().dimensions(), (16, 16));
    }

    #[test]
    fn size_mismatch_is_an_error() {
        assert!(matches!(
            compare(&grey(4, 4, 0), &grey(4, 5, 0)),
            Err(CompareError::SizeMismatch(4, 4, 4, 5))
        ));
    }
}
