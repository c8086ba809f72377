use rayon::prelude::*;

use crate::output::{Encoding, encode_rgb};
use lightlab_model::shading::Rgb;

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
        // Filled in parallel: at 2048² the two colour planes are 200 MB of fresh pages.
        let zeros = || {
            let mut v = Vec::with_capacity(n);
            v.par_extend(rayon::iter::repeat_n(Rgb::ZERO, n));
            v
        };
        Self {
            width,
            height,
            color: zeros(),
            unclamped: zeros(),
            covered: vec![false; n],
        }
    }

    /// This image made `width`×`height`, its memory reused; what the pixels hold is left as it
    /// was (a renderer that writes every pixel after this needs no fresh, zeroed pages).
    pub(crate) fn reshape(&mut self, width: u32, height: u32) {
        let n = width as usize * height as usize;
        (self.width, self.height) = (width, height);
        self.color.resize(n, Rgb::ZERO);
        self.unclamped.resize(n, Rgb::ZERO);
        self.covered.resize(n, false);
    }

    /// Tightly packed RGB8 with `background` where nothing is covered.
    pub fn to_rgb8(&self, background: Rgb, encoding: Encoding) -> Vec<u8> {
        let mut out = vec![0; self.color.len() * 3];
        out.par_chunks_mut(3)
            .zip(self.color.par_iter().zip(&self.covered))
            .for_each(|(px, (c, &cov))| {
                let c = if cov { *c } else { background };
                px.copy_from_slice(&encode_rgb(c, encoding));
            });
        out
    }
}
