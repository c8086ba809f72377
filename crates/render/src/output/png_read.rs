//! PNG images from others (a pack's target image, `compare`'s inputs), read in two steps: the
//! header is checked against a size limit before any pixel is decoded, so that an image too
//! large for the memory budget costs nothing but its header; then the pixels are decoded as
//! RGB8, with the decoder's own allocation bounded by what that size needs.

use std::io::Cursor;

use image::{ImageFormat, ImageReader, RgbImage};

/// The largest PNG accepted: at most `max_side` pixels wide and high, and `max_pixels` pixels
/// in all.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PngLimits {
    /// The most pixels a side, 1 or more.
    pub max_side: u32,
    /// The most pixels in all (width × height), 1 or more.
    pub max_pixels: u64,
}

/// Why a PNG was refused.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum PngError {
    /// The header is not a PNG header (the decoder's message).
    #[error("{0}")]
    Header(String),
    /// The header's size is past the limits; no pixel was decoded.
    #[error("the image is {width}x{height} ({} pixels)", *width as u64 * *height as u64)]
    TooLarge {
        /// Pixels wide, from the header.
        width: u32,
        /// Pixels high, from the header.
        height: u32,
    },
    /// The pixels could not be decoded (the decoder's message).
    #[error("{0}")]
    Decode(String),
}

/// A PNG whose header has been read and is within its limits.
#[derive(Debug)]
pub struct CheckedPng<'a> {
    bytes: &'a [u8],
    /// Pixels wide.
    pub width: u32,
    /// Pixels high.
    pub height: u32,
}

/// Reads the header of the PNG `bytes` and refuses it past `limits`, before decoding.
pub fn check_png(bytes: &[u8], limits: PngLimits) -> Result<CheckedPng<'_>, PngError> {
    let (width, height) = ImageReader::with_format(Cursor::new(bytes), ImageFormat::Png)
        .into_dimensions()
        .map_err(|e| PngError::Header(e.to_string()))?;
    let pixels = width as u64 * height as u64;
    if width > limits.max_side || height > limits.max_side || pixels > limits.max_pixels {
        return Err(PngError::TooLarge { width, height });
    }
    Ok(CheckedPng { bytes, width, height })
}

impl CheckedPng<'_> {
    /// The pixels as RGB8 (other PNG colour types converted). The decoder may allocate what an
    /// RGBA image of 16 bits a channel of this size takes, and no more.
    pub fn decode_rgb8(&self) -> Result<RgbImage, PngError> {
        let mut reader = ImageReader::with_format(Cursor::new(self.bytes), ImageFormat::Png);
        let mut limits = image::Limits::default();
        limits.max_image_width = Some(self.width);
        limits.max_image_height = Some(self.height);
        limits.max_alloc = Some(8 * self.width as u64 * self.height as u64 + 1024 * 1024);
        reader.limits(limits);
        let img = reader.decode().map_err(|e| PngError::Decode(e.to_string()))?;
        Ok(img.to_rgb8())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn png(width: u32, height: u32) -> Vec<u8> {
        let mut out = Vec::new();
        image::RgbImage::from_pixel(width, height, image::Rgb([10, 20, 30]))
            .write_to(&mut Cursor::new(&mut out), ImageFormat::Png)
            .expect("encode");
        out
    }

    const LIMITS: PngLimits = PngLimits {
        max_side: 8,
        max_pixels: 40,
    };

    #[test]
    fn an_image_within_the_limits_is_read() {
        let bytes = png(8, 5);
        let checked = check_png(&bytes, LIMITS).expect("within the limits");
        assert_eq!((checked.width, checked.height), (8, 5));
        let img = checked.decode_rgb8().expect("decodes");
        assert_eq!(img.get_pixel(7, 4).0, [10, 20, 30]);
    }

    #[test]
    fn a_side_or_a_pixel_count_past_the_limits_is_refused_from_the_header() {
        assert_eq!(
            check_png(&png(9, 1), LIMITS).unwrap_err(),
            PngError::TooLarge { width: 9, height: 1 }
        );
        let e = check_png(&png(7, 6), LIMITS).unwrap_err();
        assert_eq!(e.to_string(), "the image is 7x6 (42 pixels)");
        // The header alone decides: the first 33 bytes (signature and IHDR) and an image-data
        // chunk cut short are refused for their size, not for the missing pixels.
        let mut cut = png(100, 100)[..33].to_vec();
        cut.extend_from_slice(&32768u32.to_be_bytes());
        cut.extend_from_slice(b"IDAT");
        assert_eq!(
            check_png(&cut, LIMITS).unwrap_err(),
            PngError::TooLarge {
                width: 100,
                height: 100
            }
        );
    }

    #[test]
    fn a_file_that_is_not_a_png_or_is_cut_short_is_an_error() {
        assert!(matches!(check_png(b"not a png", LIMITS), Err(PngError::Header(_))));
        let bytes = png(4, 4);
        let cut = &bytes[..bytes.len() - 20];
        let checked = check_png(cut, LIMITS).expect("the header is whole");
        assert!(matches!(checked.decode_rgb8(), Err(PngError::Decode(_))));
    }
}
