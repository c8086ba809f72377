//! Adaptive Gauss–Kronrod quadrature in `f64`: the 15-point Kronrod rule with its embedded
//! 7-point Gauss rule on each panel (QUADPACK's `qk15` nodes and weights), the panel with the
//! largest `|K15 − G7|` halved until the sum of those differences is within the tolerance.

/// A definite integral and a bound on its error.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Quadrature {
    /// The integral (the sum of the panels' 15-point Kronrod values).
    pub value: f64,
    /// `Σ |K15 − G7|` over the panels: the error of the 7-point Gauss values, which bounds the
    /// error of the Kronrod values for an integrand smooth on each panel (K15 is exact for
    /// polynomials of degree 22, G7 for degree 13). `tests.rs` checks it against closed forms.
    pub error: f64,
}

/// Kronrod nodes on `[−1, 1]`, from the outside in (the centre last); the odd ones (1, 3, 5, 7)
/// are the 7-point Gauss nodes.
#[allow(clippy::excessive_precision)] // QUADPACK's digits as published; each rounds to its f64
const XGK: [f64; 8] = [
    0.991_455_371_120_812_639_206_854_697_526_329,
    0.949_107_912_342_758_524_526_189_684_047_851,
    0.864_864_423_359_769_072_789_712_788_640_926,
    0.741_531_185_599_394_439_863_864_773_280_788,
    0.586_087_235_467_691_130_294_144_845_693_013,
    0.405_845_151_377_397_166_906_606_412_076_961,
    0.207_784_955_007_898_467_600_689_403_773_245,
    0.0,
];

/// Kronrod weights of [`XGK`].
#[allow(clippy::excessive_precision)] // QUADPACK's digits as published; each rounds to its f64
const WGK: [f64; 8] = [
    0.022_935_322_010_529_224_963_732_008_058_970,
    0.063_092_092_629_978_553_290_700_663_189_204,
    0.104_790_010_322_250_183_839_876_322_541_518,
    0.140_653_259_715_525_918_745_189_590_510_238,
    0.169_004_726_639_267_902_826_583_426_598_550,
    0.190_350_578_064_785_409_913_256_402_421_014,
    0.204_432_940_075_298_892_414_161_999_234_649,
    0.209_482_141_084_727_828_012_999_174_891_714,
];

/// Gauss weights of the nodes `XGK[1]`, `XGK[3]`, `XGK[5]` and `XGK[7]`.
#[allow(clippy::excessive_precision)] // QUADPACK's digits as published; each rounds to its f64
const WG: [f64; 4] = [
    0.129_484_966_168_869_693_270_611_432_679_082,
    0.279_705_391_489_276_667_901_467_771_423_780,
    0.381_830_050_505_118_944_950_369_775_488_975,
    0.417_959_183_673_469_387_755_102_040_816_327,
];

/// Panels the adaptive rule may split the range into before it stops (its error then says
/// how far it got).
pub const MAX_PANELS: usize = 400;

/// One panel `[a, b]`: `(K15, |K15 − G7|)`.
fn panel(f: &impl Fn(f64) -> f64, a: f64, b: f64) -> (f64, f64) {
    let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
    let centre = f(mid);
    let (mut k, mut g) = (WGK[7] * centre, WG[3] * centre);
    for j in 0..7 {
        let dx = half * XGK[j];
        let pair = f(mid - dx) + f(mid + dx);
        k += WGK[j] * pair;
        if j % 2 == 1 {
            g += WG[j / 2] * pair;
        }
    }
    (k * half, ((k - g) * half).abs())
}

/// `∫ f` over `[breaks[0], breaks[last]]`, the integrand smooth between consecutive `breaks`
/// (ascending; its kinks and peaks belong there): panels are halved, the worst first, until
/// the summed error is at most `tolerance` (absolute) or there are [`MAX_PANELS`].
pub fn integrate(f: impl Fn(f64) -> f64, breaks: &[f64], tolerance: f64) -> Quadrature {
    let mut panels: Vec<(f64, f64, f64, f64)> = breaks
        .windows(2)
        .filter(|w| w[1] > w[0])
        .map(|w| {
            let (v, e) = panel(&f, w[0], w[1]);
            (w[0], w[1], v, e)
        })
        .collect();
    loop {
        let error: f64 = panels.iter().map(|p| p.3).sum();
        let worst = panels
            .iter()
            .enumerate()
            .max_by(|x, y| x.1.3.total_cmp(&y.1.3))
            .map(|(i, _)| i);
        match worst {
            Some(i) if error > tolerance && panels.len() < MAX_PANELS => {
                let (a, b, _, _) = panels[i];
                let m = 0.5 * (a + b);
                let (v1, e1) = panel(&f, a, m);
                let (v2, e2) = panel(&f, m, b);
                panels[i] = (a, m, v1, e1);
                panels.push((m, b, v2, e2));
            }
            _ => {
                return Quadrature {
                    value: panels.iter().map(|p| p.2).sum(),
                    error,
                };
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One panel integrates `x^k` on `[−1, 1]` (`2/(k+1)` for even k, 0 for odd) exactly up to
    /// k = 22 (Kronrod) and reports a zero difference up to k = 13 (Gauss): the constants are
    /// right to rounding.
    #[test]
    fn one_panel_is_exact_for_the_degrees_it_claims() {
        for k in 0..=22 {
            let (v, e) = panel(&|x: f64| x.powi(k), -1.0, 1.0);
            let want = if k % 2 == 0 { 2.0 / (k as f64 + 1.0) } else { 0.0 };
            assert!((v - want).abs() < 1e-15, "x^{k}: {v} against {want}");
            if k <= 13 {
                assert!(e < 1e-15, "x^{k}: G7 differs by {e}");
            }
        }
        // x^24 is beyond both: the difference is seen.
        assert!(panel(&|x: f64| x.powi(24), -1.0, 1.0).1 > 1e-6);
    }

    /// `∫_0^π sin = 2`, `∫_0^1 √x = 2/3` (a singular derivative at 0): both within their error,
    /// which is within the tolerance asked.
    #[test]
    fn adaptive_integrals_are_within_their_stated_error() {
        let q = integrate(f64::sin, &[0.0, std::f64::consts::PI], 1e-13);
        assert!((q.value - 2.0).abs() <= q.error.max(1e-15) && q.error <= 1e-13, "{q:?}");
        let q = integrate(f64::sqrt, &[0.0, 1.0], 1e-11);
        assert!((q.value - 2.0 / 3.0).abs() <= q.error && q.error <= 1e-11, "{q:?}");
    }
}
