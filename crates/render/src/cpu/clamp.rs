//! The one clamp of a colour channel to `[0, 1]`, used wherever the CPU renderer clamps.

use lightlab_model::shading::Rgb;

/// `v` clamped to `[0, 1]`: `max(v, 0)` then `min(_, 1)`, each a comparison that keeps its
/// right-hand side unless the left is strictly greater (less): NaN and −0 give +0, +∞ gives 1.
/// The same bits as glam's `Rgb::clamp(v, Rgb::ZERO, Rgb::ONE)` channel by channel.
#[inline(always)]
pub(super) fn unit(v: f64) -> f64 {
    let low = if v > 0.0 { v } else { 0.0 };
    if low < 1.0 { low } else { 1.0 }
}

/// A colour and its channels clamped ([`unit`]): `(unclamped, clamped)`.
#[inline(always)]
pub(super) fn with_clamped(v: Rgb) -> (Rgb, Rgb) {
    (v, Rgb::new(unit(v.x), unit(v.y), unit(v.z)))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// [`unit`] gives glam's clamp bit for bit, on ordinary values, both zeros, the edges and
    /// their neighbours, the infinities and NaN.
    #[test]
    fn the_clamp_is_glams_bit_for_bit() {
        let xs = [
            0.5,
            0.0,
            -0.0,
            1.0,
            1.0f64.next_up(),
            1.0f64.next_down(),
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            -3.0,
            7.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            -f64::NAN,
        ];
        for x in xs {
            let v = Rgb::new(x, 0.25, x);
            let want = v.clamp(Rgb::ZERO, Rgb::ONE);
            let (un, cl) = with_clamped(v);
            assert_eq!(un.to_array().map(f64::to_bits), v.to_array().map(f64::to_bits), "{x:e}");
            assert_eq!(
                cl.to_array().map(f64::to_bits),
                want.to_array().map(f64::to_bits),
                "{x:e}"
            );
            assert_eq!(unit(x).to_bits(), want.x.to_bits(), "{x:e}");
        }
    }
}
