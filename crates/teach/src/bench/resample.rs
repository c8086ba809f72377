//! Resampling an RGB8 image to the benchmark's size (a setting rendered at another scale).

/// Resamples `src` (`sw×sh`) to `w×h`: box filter when shrinking by an integer factor, nearest
/// neighbour otherwise.
pub(super) fn resample(src: &[u8], sw: u32, sh: u32, w: u32, h: u32) -> Vec<u8> {
    let mut out = Vec::with_capacity((w * h * 3) as usize);
    if sw >= w && sw.is_multiple_of(w) && sh.is_multiple_of(h) && sw / w == sh / h {
        let k = (sw / w) as usize;
        for y in 0..h as usize {
            for x in 0..w as usize {
                for c in 0..3 {
                    let mut acc = 0u32;
                    for j in 0..k {
                        for i in 0..k {
                            acc += src[((y * k + j) * sw as usize + x * k + i) * 3 + c] as u32;
                        }
                    }
                    out.push(((acc as f64) / (k * k) as f64).round() as u8);
                }
            }
        }
    } else {
        for y in 0..h {
            for x in 0..w {
                let (sx, sy) = ((x * sw / w).min(sw - 1), (y * sh / h).min(sh - 1));
                let i = ((sy * sw + sx) * 3) as usize;
                out.extend_from_slice(&src[i..i + 3]);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resample_box_and_nearest() {
        // 2×2 → 1×1 averages; 1×1 → 2×2 repeats.
        let src = [0u8, 0, 0, 255, 255, 255, 255, 255, 255, 0, 0, 0];
        assert_eq!(resample(&src, 2, 2, 1, 1), vec![128, 128, 128]);
        assert_eq!(
            resample(&[9, 8, 7], 1, 1, 2, 2),
            vec![9, 8, 7, 9, 8, 7, 9, 8, 7, 9, 8, 7]
        );
    }
}
