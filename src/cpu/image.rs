use crate::output::{Encoding, encode_channel};
use crate::shading::Rgb;

/// A rendered image in linear f64, row-major from the top-left pixel.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    pub width: u32,
    pub height: u32,
    /// Displayed linear colour per pixel (clamped to `[0, 1]`); background pixels are zero.
    pub color: Vec<Rgb>,
    /// Colour before clamping (per-vertex shading: the interpolated unclamped vertex values).
    pub unclamped: Vec<Rgb>,
    /// Whether the object covers the pixel's centre.
    pub covered: Vec<bool>,
}

impl Image {
    pub fn new(width: u32, height: u32) -> Self {
        let n = width as usize * height as usize;
        Self {
            width,
            height,
            color: vec![Rgb::ZERO; n],
            unclamped: vec![Rgb::ZERO; n],
            covered: vec![false; n],
        }
    }

    /// Tightly packed RGB8 with `background` where nothing is covered.
    pub fn to_rgb8(&self, background: Rgb, encoding: Encoding) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.color.len() * 3);
        for (c, &cov) in self.color.iter().zip(&self.covered) {
            let c = if cov { *c } else { background };
            out.extend([c.x, c.y, c.z].map(|v| encode_channel(v, encoding)));
        }
        out
    }
}
