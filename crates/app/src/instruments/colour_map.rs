//! The factor maps' colour maps, from d3-scale-chromatic (the `colorous` crate): viridis for a
//! factor on one side of zero, and red–blue (blue for −1, near-white for 0, red for +1) for a
//! signed cosine on its whole range `[−1, 1]`. Both are perceptual: viridis' lightness rises
//! steadily from one end to the other, red–blue's rises to the middle and falls again, so
//! equal steps of the factor look like equal steps of colour.

use crate::theme;
use egui::Color32;

/// Which colour map a bar uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColourMap {
    /// Viridis: dark purple (0) through blue and green to yellow (1).
    Viridis,
    /// Red–blue, diverging about the middle: blue (0), near-white (½), red (1).
    Diverging,
}

impl ColourMap {
    /// The colour at `t` along the bar, `t` in `[0, 1]` (clamped; NaN is taken as 0).
    pub fn at(self, t: f64) -> Color32 {
        let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
        let c = match self {
            ColourMap::Viridis => colorous::VIRIDIS.eval_continuous(t),
            // d3's RdBu runs red to blue: reversed, so that negative cosines are blue.
            ColourMap::Diverging => colorous::RED_BLUE.eval_continuous(1.0 - t),
        };
        Color32::from_rgb(c.r, c.g, c.b)
    }
}

/// The two greys of the stripes that mark pixels where the factor is undefined: no colour of
/// either map is this grey.
pub const UNDEFINED: [Color32; 2] = theme::FACTOR_UNDEFINED;

/// The CIE L* lightness (0 black to 100 white) of an sRGB colour (D65 white).
pub fn lightness(c: Color32) -> f64 {
    let lin = |u: u8| {
        let v = u as f64 / 255.0;
        if v <= 0.04045 {
            v / 12.92
        } else {
            ((v + 0.055) / 1.055).powf(2.4)
        }
    };
    let y = 0.2126 * lin(c.r()) + 0.7152 * lin(c.g()) + 0.0722 * lin(c.b());
    if y > 216.0 / 24389.0 {
        116.0 * y.cbrt() - 16.0
    } else {
        y * 24389.0 / 27.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 101 samples from 0 to 1.
    fn samples(map: ColourMap) -> Vec<f64> {
        (0..=100).map(|i| lightness(map.at(i as f64 / 100.0))).collect()
    }

    #[test]
    fn viridis_runs_from_dark_purple_to_yellow() {
        // matplotlib's viridis: #440154 at 0, #fde725 at 1 (within one step of 8 bits).
        let near = |c: Color32, want: [u8; 3]| {
            let d = [c.r(), c.g(), c.b()].iter().zip(want).map(|(a, b)| a.abs_diff(b)).max();
            d.unwrap_or(0) <= 1
        };
        assert!(
            near(ColourMap::Viridis.at(0.0), [0x44, 0x01, 0x54]),
            "{:?}",
            ColourMap::Viridis.at(0.0)
        );
        assert!(
            near(ColourMap::Viridis.at(1.0), [0xfd, 0xe7, 0x25]),
            "{:?}",
            ColourMap::Viridis.at(1.0)
        );
        // Out of range and NaN clamp to the ends.
        assert_eq!(ColourMap::Viridis.at(-3.0), ColourMap::Viridis.at(0.0));
        assert_eq!(ColourMap::Viridis.at(7.0), ColourMap::Viridis.at(1.0));
        assert_eq!(ColourMap::Viridis.at(f64::NAN), ColourMap::Viridis.at(0.0));
    }

    #[test]
    fn viridis_lightness_rises_steadily() {
        let l = samples(ColourMap::Viridis);
        for w in l.windows(2) {
            assert!(w[1] > w[0], "lightness falls: {} then {}", w[0], w[1]);
        }
        assert!(l[0] < 20.0 && l[100] > 85.0, "{} .. {}", l[0], l[100]);
    }

    #[test]
    fn the_diverging_map_is_blue_below_light_in_the_middle_and_red_above() {
        let (lo, mid, hi) = (
            ColourMap::Diverging.at(0.0),
            ColourMap::Diverging.at(0.5),
            ColourMap::Diverging.at(1.0),
        );
        assert!(lo.b() > lo.r(), "−1 is blue: {lo:?}");
        assert!(hi.r() > hi.b(), "+1 is red: {hi:?}");
        assert!(
            mid.r() > 230 && mid.g() > 230 && mid.b() > 230,
            "0 is near-white: {mid:?}"
        );
        let l = samples(ColourMap::Diverging);
        for w in l[..=50].windows(2) {
            assert!(w[1] > w[0], "lightness falls below the middle: {} then {}", w[0], w[1]);
        }
        for w in l[50..].windows(2) {
            assert!(w[1] < w[0], "lightness rises above the middle: {} then {}", w[0], w[1]);
        }
    }

    #[test]
    fn the_undefined_greys_are_no_colour_of_either_map() {
        for map in [ColourMap::Viridis, ColourMap::Diverging] {
            for i in 0..=1000 {
                let c = map.at(i as f64 / 1000.0);
                for g in UNDEFINED {
                    let d = [c.r().abs_diff(g.r()), c.g().abs_diff(g.g()), c.b().abs_diff(g.b())];
                    assert!(d.iter().any(|d| *d > 12), "{map:?} at {i}: {c:?} is grey {g:?}");
                }
            }
        }
    }

    #[test]
    fn lightness_of_black_mid_grey_and_white() {
        assert!(lightness(Color32::BLACK).abs() < 1e-9);
        assert!((lightness(Color32::WHITE) - 100.0).abs() < 1e-6);
        // sRGB 119 is CIE L* 50.0 (its linear value 0.1845 is 18.4 % of white).
        let grey = lightness(Color32::from_gray(119));
        assert!((grey - 50.0).abs() < 0.3, "{grey}");
    }
}
