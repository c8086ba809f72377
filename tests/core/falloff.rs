//! The world view's attenuation sphere is drawn from `radial_attenuation` itself: its radius
//! puts the factor at the level asked for, and a drag that solves for a1 or a2 keeps the other
//! coefficients, over a wide range of coefficients and levels.

use lightlab::scene::ranges::ATTENUATION_MAX;
use lightlab::shading::{FalloffSolve, falloff_radius, radial_attenuation, solve_falloff};
use proptest::prelude::*;

/// A coefficient from 1e-6 to 1e6 (spread on a log scale), or exactly 0 a quarter of the time.
fn coefficient() -> impl Strategy<Value = f64> {
    prop_oneof![1 => Just(0.0), 3 => (-6.0..6.0f64).prop_map(|e| 10f64.powf(e))]
}

proptest! {
    #![proptest_config(crate::proptest_config(4000))]

    /// `radial_attenuation(falloff_radius(a, level)) = level` within 1e-12 relative wherever a
    /// radius exists, and one exists exactly where the factor starts above the level and falls.
    #[test]
    fn the_radius_is_where_the_factor_is_the_level(
        a0 in prop_oneof![Just(0.0), Just(1.0), 0.0..1.9f64],
        a1 in coefficient(),
        a2 in coefficient(),
        level in prop_oneof![Just(0.5), 0.01..0.99f64],
    ) {
        let a = [a0, a1, a2];
        match falloff_radius(a, level) {
            Some(r) => {
                prop_assert!(r >= 0.0 && r.is_finite());
                let f = radial_attenuation(a, r);
                prop_assert!((f / level - 1.0).abs() <= 1e-12, "a = {a:?}, level {level}: f_rad({r}) = {f}");
            }
            None => prop_assert!(a0 > 1.0 / level || (a1 == 0.0 && a2 == 0.0), "a = {a:?}, level {level}"),
        }
    }

    /// Dragging the sphere to radius `r` solves for the chosen coefficient only: the others are
    /// the same bits, and the new sphere's radius is `r` (1e-9 relative) with the factor at the
    /// level there (1e-12).
    #[test]
    fn a_drag_solves_for_one_coefficient_and_keeps_the_others(
        a0 in prop_oneof![Just(1.0), 0.0..1.5f64],
        a1 in coefficient(),
        a2 in coefficient(),
        r in (-3.0..3.0f64).prop_map(|e| 10f64.powf(e)),
        level in prop_oneof![Just(0.5), 0.05..0.95f64],
        quadratic in any::<bool>(),
    ) {
        let solve = if quadratic { FalloffSolve::Quadratic } else { FalloffSolve::Linear };
        let a = [a0, a1, a2];
        if let Some(b) = solve_falloff(a, level, r, solve, ATTENUATION_MAX) {
            let kept: &[usize] = if quadratic { &[0, 1] } else { &[0, 2] };
            for &i in kept {
                prop_assert_eq!(b[i].to_bits(), a[i].to_bits());
            }
            let f = radial_attenuation(b, r);
            prop_assert!((f / level - 1.0).abs() <= 1e-9, "{b:?}: f_rad({r}) = {f}");
            if let Some(r2) = falloff_radius(b, level) {
                prop_assert!((r2 / r - 1.0).abs() <= 1e-9, "{b:?}: radius {r2} for {r}");
                prop_assert!((radial_attenuation(b, r2) / level - 1.0).abs() <= 1e-12);
            }
        } else {
            // No solution only where the others alone already pass the level at r.
            let rest = if quadratic { a0 + a1 * r } else { a0 + a2 * r * r };
            prop_assert!(rest > 1.0 / level * (1.0 - 1e-9) || rest.is_nan(), "a = {a:?} r {r} level {level}");
        }
    }
}
