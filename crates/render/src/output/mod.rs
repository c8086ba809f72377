//! Turning linear intensities into stored pixels, writing PNG files (atomically, by
//! [`lightlab_model::files::write_atomically`]), and reading others' PNG files within limits.

#[cfg(feature = "contact-sheet")]
pub mod contact_sheet;
mod png_file;
mod png_read;

pub use png_file::{write_png_rgb8, write_png_rgb8_banded};
pub use png_read::{CheckedPng, PngError, PngLimits, check_png};

use serde::{Deserialize, Serialize};

/// How a linear intensity in `[0, 1]` becomes an 8-bit value.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Encoding {
    /// `round(255·clamp(I, 0, 1))`: the formula's value is the pixel's value, as
    /// fixed-function OpenGL wrote it to an 8-bit framebuffer.
    #[default]
    Linear,
    /// The sRGB transfer function applied to `clamp(I, 0, 1)`, then rounded.
    Srgb,
}

/// The sRGB transfer function (IEC 61966-2-1) for linear `c` in `[0, 1]`.
pub fn srgb_encode(c: f64) -> f64 {
    if c <= 0.0031308 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// One channel to 8 bits. NaN (which the renderers never produce) maps to 0.
#[inline]
pub fn encode_channel(c: f64, enc: Encoding) -> u8 {
    match enc {
        Encoding::Linear => byte_of(clamp_unit(c)),
        Encoding::Srgb => byte_of(srgb_encode(clamp_unit(c))),
    }
}

/// The three channels of `c` as [`encode_channel`] stores them, with the encoding chosen once.
#[inline]
pub fn encode_rgb(c: lightlab_model::shading::Rgb, enc: Encoding) -> [u8; 3] {
    match enc {
        Encoding::Linear => [c.x, c.y, c.z].map(|v| byte_of(clamp_unit(v))),
        Encoding::Srgb => [c.x, c.y, c.z].map(|v| byte_of(srgb_encode(clamp_unit(v)))),
    }
}

/// [`encode_channel`] of each of `values`, bit for bit, lane by lane (inlined, so that a
/// caller compiled for wider vectors encodes several values at once).
#[inline(always)]
pub fn encode_channels<const N: usize>(values: [f64; N], enc: Encoding) -> [u8; N] {
    let mut out = [0u8; N];
    match enc {
        Encoding::Linear => {
            for k in 0..N {
                // byte_of with `floor` for the cast's truncation (the same on 0 ≤ x ≤ 255), and
                // the whole number r in 0..=255 read from the low bits of r + 2^52, whose last
                // place is 1: arithmetic a vector register holds, with no float-to-integer cast.
                let x = 255.0 * clamp_unit(values[k]);
                let t = x.floor();
                let r = if x - t >= 0.5 { t + 1.0 } else { t };
                out[k] = ((r + WHOLE_FROM).to_bits() & 0xff) as u8;
            }
        }
        Encoding::Srgb => {
            for k in 0..N {
                out[k] = encode_channel(values[k], enc);
            }
        }
    }
    out
}

/// 2^52: from here on the spacing of f64 is 1.
const WHOLE_FROM: f64 = 4_503_599_627_370_496.0;

/// `c` clamped to `[0, 1]`, NaN to 0 (`max` returns the other argument for NaN; `clamp` would
/// keep the NaN, hence not `clamp`).
#[inline]
#[allow(clippy::manual_clamp)]
fn clamp_unit(c: f64) -> f64 {
    c.max(0.0).min(1.0)
}

/// `round(255·c)` for `c` in `[0, 1]`, halves away from zero, without the library calls that
/// f64::round and trunc are on baseline x86-64: the cast truncates exactly and x − t is exact.
#[inline]
fn byte_of(c: f64) -> u8 {
    let x = 255.0 * c;
    let t = x as u8;
    if x - t as f64 >= 0.5 { t + 1 } else { t }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bytes of the encoding before `clamp_unit` replaced `is_nan`/`clamp`, for comparison.
    fn old_byte(c: f64, enc: Encoding) -> u8 {
        let c = if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) };
        let c = match enc {
            Encoding::Linear => c,
            Encoding::Srgb => srgb_encode(c),
        };
        let x = 255.0 * c;
        let t = x as u8;
        if x - t as f64 >= 0.5 { t + 1 } else { t }
    }

    /// NaN, ±0, ±inf, out of range, subnormals, 1 and its neighbours, and each byte's rounding
    /// halves k/510 with their neighbours.
    fn awkward_values() -> Vec<f64> {
        let mut values = vec![
            f64::NAN,
            0.0,
            -0.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            -1.0,
            2.0,
            1e-310,
            1.0,
            1.0f64.next_down(),
            1.0f64.next_up(),
        ];
        for k in 0..=510 {
            let v = k as f64 / 510.0;
            values.extend([v, v.next_up(), v.next_down()]);
        }
        values
    }

    /// encode_channel and encode_rgb store the bytes the earlier clamp did, for every value:
    /// NaN, ±0, ±inf, negatives, values above 1, subnormals and each byte's rounding halves.
    #[test]
    fn encode_rgb_is_encode_channel_and_the_earlier_bytes() {
        let values = awkward_values();
        for enc in [Encoding::Linear, Encoding::Srgb] {
            for &v in &values {
                assert_eq!(encode_channel(v, enc), old_byte(v, enc), "{v:e} {enc:?}");
            }
            for w in values.windows(3) {
                let c = lightlab_model::shading::Rgb::new(w[0], w[1], w[2]);
                assert_eq!(encode_rgb(c, enc), [w[0], w[1], w[2]].map(|v| encode_channel(v, enc)));
            }
        }
    }

    /// encode_channels gives encode_channel's byte for every value the lanes are handed:
    /// NaN, ±0, ±inf, out of range, subnormals, and each byte's rounding halves and their
    /// neighbours, in both encodings.
    #[test]
    fn encode_channels_is_encode_channel_lane_by_lane() {
        let mut values = awkward_values();
        values.extend((0..100_000).map(|k| k as f64 / 99_999.0));
        for enc in [Encoding::Linear, Encoding::Srgb] {
            for chunk in values.chunks(8) {
                let mut lanes = [0.0; 8];
                lanes[..chunk.len()].copy_from_slice(chunk);
                let got = encode_channels(lanes, enc);
                for (k, &v) in lanes.iter().enumerate() {
                    assert_eq!(got[k], encode_channel(v, enc), "{v:e} {enc:?}");
                }
            }
        }
    }

    #[test]
    fn encodings() {
        assert_eq!(encode_channel(0.5, Encoding::Linear), 128); // 127.5 rounds half away from zero
        assert_eq!(encode_channel(0.2, Encoding::Linear), 51);
        assert_eq!(encode_channel(7.0, Encoding::Linear), 255);
        assert_eq!(encode_channel(-1.0, Encoding::Linear), 0);
        assert_eq!(encode_channel(f64::NAN, Encoding::Linear), 0);
        // sRGB(0.5) = 0.7354 → 187.5 → 188
        assert_eq!(encode_channel(0.5, Encoding::Srgb), 188);
        assert_eq!(encode_channel(1.0, Encoding::Srgb), 255);
    }
}
