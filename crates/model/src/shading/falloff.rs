//! Where radial attenuation falls to a level, and the coefficient that puts that level at a
//! distance: the world view's attenuation sphere and its drag, both read from
//! [`radial_attenuation`]'s own polynomial `a0 + a1·d + a2·d²`.

use super::maths::{RADIAL_DENOMINATOR_MIN, radial_attenuation};

/// The default level of the attenuation sphere: where `f_rad` has fallen to ½.
pub const FALLOFF_LEVEL_DEFAULT: f64 = 0.5;

/// The distance `d ≥ 0` at which [`radial_attenuation`]`(a, d)` equals `level` (`> 0`): the
/// positive root of `a2·d² + a1·d + (a0 − 1/level) = 0`, taken as `2(1/level − a0) / (a1 +
/// √(a1² + 4·a2·(1/level − a0)))`, which adds only terms of one sign (no cancellation), so
/// `f_rad` there is `level` to a few ulp. `None` where there is no such distance: `f_rad`
/// already below `level` at `d = 0` (`a0 > 1/level`), constant (`a1 = a2 = 0`), or a level
/// beyond the factor's floor (`1/level` below [`RADIAL_DENOMINATOR_MIN`]), and for coefficients
/// that are negative or not finite.
pub fn falloff_radius(a: [f64; 3], level: f64) -> Option<f64> {
    let [a0, a1, a2] = a;
    let target = 1.0 / level;
    let ok = a.iter().all(|x| x.is_finite() && *x >= 0.0) && level > 0.0 && target.is_finite();
    if !ok || target < RADIAL_DENOMINATOR_MIN || a0 > target || (a1 == 0.0 && a2 == 0.0) {
        return None;
    }
    let c = target - a0;
    let disc = (a1 * a1 + 4.0 * a2 * c).sqrt();
    let r = 2.0 * c / (a1 + disc);
    r.is_finite().then_some(r)
}

/// Which coefficient a drag of the attenuation sphere solves for; the others are kept.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FalloffSolve {
    /// The linear coefficient `a1`.
    #[default]
    Linear,
    /// The quadratic coefficient `a2`.
    Quadratic,
}

/// The coefficients with `a1` (or `a2`, by `solve`) changed so that `f_rad(r) = level`, the
/// other two kept bit for bit: `a1 = (1/level − a0 − a2·r²)/r` or `a2 = (1/level − a0 −
/// a1·r)/r²`. `None` where that would need a negative or non-finite coefficient, or above
/// `max` (the scene's limit), or for `r ≤ 0` or a level `≤ 0`.
pub fn solve_falloff(a: [f64; 3], level: f64, r: f64, solve: FalloffSolve, max: f64) -> Option<[f64; 3]> {
    let [a0, a1, a2] = a;
    if !(r > 0.0 && r.is_finite() && level > 0.0) {
        return None;
    }
    let target = 1.0 / level;
    let mut out = a;
    let (i, v) = match solve {
        FalloffSolve::Linear => (1, (target - a0 - a2 * r * r) / r),
        FalloffSolve::Quadratic => (2, (target - a0 - a1 * r) / (r * r)),
    };
    if !(v.is_finite() && v >= 0.0 && v <= max) {
        return None;
    }
    out[i] = v;
    // The level is reached where the factor's own function says so (not only in exact
    // arithmetic): refuse a solution the floor or rounding would move.
    let got = radial_attenuation(out, r);
    ((got - level).abs() <= 1e-9 * level).then_some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn radii_by_hand() {
        // 1/(1 + 0.5·d) = ½ at d = 2; 1/(1 + d²) = ½ at d = 1; 1/(1 + 0.35d + 0.44d²) = ½:
        // 0.44d² + 0.35d − 1 = 0, d = (−0.35 + √(0.1225 + 1.76))/0.88 = 1.161335…
        assert_eq!(falloff_radius([1.0, 0.5, 0.0], 0.5), Some(2.0));
        assert_eq!(falloff_radius([1.0, 0.0, 1.0], 0.5), Some(1.0));
        let r = falloff_radius([1.0, 0.35, 0.44], 0.5).expect("a radius");
        assert!((r - (-0.35 + (0.1225f64 + 1.76).sqrt()) / 0.88).abs() < 1e-15, "{r}");
        // No attenuation, or already below the level at the light: no sphere.
        assert_eq!(falloff_radius([1.0, 0.0, 0.0], 0.5), None);
        assert_eq!(falloff_radius([3.0, 1.0, 0.0], 0.5), None);
        assert_eq!(falloff_radius([1.0, -1.0, 0.0], 0.5), None);
    }

    #[test]
    fn solving_keeps_the_other_coefficients() {
        // a = [1, 0.5, 0.25], r = 4, level ½: a1 = (2 − 1 − 0.25·16)/4 < 0: none;
        // a2 = (2 − 1 − 0.5·4)/16 < 0: none; r = 1: a1 = (2 − 1 − 0.25)/1 = 0.75,
        // a2 = (2 − 1 − 0.5)/1 = 0.5.
        let a = [1.0, 0.5, 0.25];
        assert_eq!(solve_falloff(a, 0.5, 4.0, FalloffSolve::Linear, 1e30), None);
        assert_eq!(solve_falloff(a, 0.5, 4.0, FalloffSolve::Quadratic, 1e30), None);
        assert_eq!(
            solve_falloff(a, 0.5, 1.0, FalloffSolve::Linear, 1e30),
            Some([1.0, 0.75, 0.25])
        );
        assert_eq!(
            solve_falloff(a, 0.5, 1.0, FalloffSolve::Quadratic, 1e30),
            Some([1.0, 0.5, 0.5])
        );
        assert_eq!(solve_falloff(a, 0.5, 1.0, FalloffSolve::Linear, 0.5), None);
        assert_eq!(solve_falloff(a, 0.5, 0.0, FalloffSolve::Linear, 1e30), None);
    }
}
