//! Small numeric building blocks shared by both models, each with one documented answer for
//! degenerate input.

use glam::DVec3;

/// `x^e` for the lighting model's exponents, defined everywhere:
/// * `x ≤ 0` gives `1` when `e == 0` (the `0^0 = 1` convention of C's `pow`, which Mesa's
///   spot factor inherits) and `0` otherwise;
/// * `x > 0` gives `x.powf(e)`, which is finite and in `[0, 1]` for `x ≤ 1`, `e ≥ 0`.
pub fn guarded_pow(x: f64, e: f64) -> f64 {
    if x <= 0.0 {
        if e == 0.0 { 1.0 } else { 0.0 }
    } else {
        x.powf(e)
    }
}

/// Normalises `v`, returning the zero vector when `v` is zero or not finite.
///
/// The vector is first divided by its largest component magnitude so that very large
/// (`1e200`) and very small (`1e-200`) coordinates neither overflow nor underflow.
pub fn safe_normalize(v: DVec3) -> DVec3 {
    let m = v.abs().max_element();
    if !m.is_finite() || m <= 0.0 {
        return DVec3::ZERO;
    }
    let s = v / m;
    let len = s.length();
    if len > 0.0 { s / len } else { DVec3::ZERO }
}

/// The lecture's radial attenuation `f_rad(d) = 1 / (a0 + a1·d + a2·d²)` for distance `d ≥ 0`.
///
/// Evaluated in Horner form `a0 + d·(a1 + a2·d)` so that a zero coefficient times a huge
/// distance is never `0·∞`. When the denominator is below [`RADIAL_DENOMINATOR_MIN`]
/// (all coefficients zero, or `a0 = 0` at `d = 0`) it is raised to that floor, so the factor
/// is at most `1e12` and always finite.
pub fn radial_attenuation(a: [f64; 3], d: f64) -> f64 {
    let denom = a[0] + d * (a[1] + a[2] * d);
    if denom.is_nan() {
        return 0.0;
    }
    1.0 / denom.max(RADIAL_DENOMINATOR_MIN)
}

/// Floor of the radial attenuation's denominator; see [`radial_attenuation`].
pub const RADIAL_DENOMINATOR_MIN: f64 = 1e-12;

/// Below this length `L + V` does not give Blinn's half vector: `L ≈ −V` (the light straight
/// behind the point as seen from the eye), where `L + V` is zero or rounding noise. There the
/// model has no specular term (OpenGL's spec leaves `H` undefined; Mesa gives none).
pub const HALF_VECTOR_MIN: f64 = 1e-6;

/// The versine `1 − cos φ` of the angle φ between unit vectors `a` and `b`, in `[0, 2]`.
///
/// Where the angle is small (`a·b > 0.5`) it is `|a − b|²/2`, which keeps full relative
/// precision when `cos φ` rounds to 1; elsewhere `1 − a·b` with `a·b` clamped to `[−1, 1]` (a
/// rounded dot product of anti-parallel unit vectors can fall below −1), which is exact when
/// `a ⊥ b` is exact (a point in a 90° spotlight's own plane). A zero vector gives 1
/// (`cos φ = 0`).
pub fn versine(a: DVec3, b: DVec3) -> f64 {
    let c = a.dot(b).clamp(-1.0, 1.0);
    if c > 0.5 {
        0.5 * (a - b).length_squared()
    } else {
        1.0 - c
    }
}

/// The versine `1 − cos θ` of an angle in degrees, accurate for tiny angles (`2·sin²(θ/2)`)
/// and exact at 90° (1) and 180° (2), where `1 − cos(θ.to_radians())` is off by an ulp.
pub fn versine_deg(theta_deg: f64) -> f64 {
    let t = theta_deg.abs();
    if t <= 60.0 {
        let s = (0.5 * t).to_radians().sin();
        2.0 * s * s
    } else {
        1.0 + (t - 90.0).to_radians().sin()
    }
}

/// `(1 − x)^e = exp(e·ln_1p(−x))` for `0 ≤ x < 1` (x the versine of an angle, so this is
/// `cos^e φ`), accurate for tiny `x` and exponents up to `1e30`; `e = 0` gives exactly 1.
fn cos_pow_of_versine(x: f64, e: f64) -> f64 {
    if e == 0.0 { 1.0 } else { (e * (-x).ln_1p()).exp() }
}

/// The lecture's angular attenuation `f_ang(φ) = cos^al φ` for `0 ≤ φ ≤ θ` (the cutoff), and
/// `0` outside the cone, from the versines `versin_phi = 1 − cos φ` ([`versine`]) and
/// `versin_cutoff = 1 − cos θ` ([`versine_deg`]). A point exactly on the cone's edge is inside.
/// `cos φ ≤ 0` (possible with cutoffs above 90°) follows [`guarded_pow`]: `1` for `al = 0`,
/// else `0`.
pub fn angular_attenuation(versin_phi: f64, versin_cutoff: f64, exponent: f64) -> f64 {
    let inside = versin_phi <= versin_cutoff; // false for NaN too
    if inside && versin_phi < 1.0 {
        cos_pow_of_versine(versin_phi.max(0.0), exponent)
    } else if inside && exponent == 0.0 {
        1.0
    } else {
        0.0
    }
}

/// `cos^e φ` of the specular lobe from the versine `x = 1 − cos φ` ([`versine`]): `0` where
/// `cos φ ≤ 0` (`x ≥ 1`, where `V·R ≤ 0` or `N·H ≤ 0` switches the term off), for every `e`.
pub fn lobe_of_versine(x: f64, e: f64) -> f64 {
    if x < 1.0 {
        cos_pow_of_versine(x.max(0.0), e)
    } else {
        0.0
    }
}

/// The specular lobe of the lecture's graph at `φ` degrees off the mirror direction: the
/// model's own function ([`lobe_of_versine`] of [`versine_deg`]), so `0` from `|φ| = 90°` on
/// (also for `ns = 0`) and the same shape as the renderers for every `ns` up to `1e30`.
pub fn specular_lobe(phi_deg: f64, ns: f64) -> f64 {
    lobe_of_versine(versine_deg(phi_deg), ns)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pow_conventions() {
        assert_eq!(guarded_pow(0.0, 0.0), 1.0);
        assert_eq!(guarded_pow(-0.5, 0.0), 1.0);
        assert_eq!(guarded_pow(0.0, 3.0), 0.0);
        assert_eq!(guarded_pow(-0.5, 2.0), 0.0);
        assert_eq!(guarded_pow(0.5, 2.0), 0.25);
        assert_eq!(guarded_pow(0.9, 1e30), 0.0);
    }

    #[test]
    fn radial_by_hand() {
        // 1/(1 + 0.5·2 + 0.25·4) = 1/3
        assert!((radial_attenuation([1.0, 0.5, 0.25], 2.0) - 1.0 / 3.0).abs() < 1e-15);
        assert_eq!(radial_attenuation([1.0, 0.0, 0.0], 1e300), 1.0);
        assert_eq!(radial_attenuation([0.0, 0.0, 0.0], 0.0), 1e12);
        assert_eq!(radial_attenuation([0.0, 0.0, 1.0], 1e300), 0.0);
        assert!(radial_attenuation([0.0, 0.0, 1e30], 1e30).is_finite());
    }

    #[test]
    fn normalize_extremes() {
        assert_eq!(safe_normalize(DVec3::ZERO), DVec3::ZERO);
        let n = safe_normalize(DVec3::new(1e300, 1e300, 0.0));
        assert!((n.length() - 1.0).abs() < 1e-15);
        let n = safe_normalize(DVec3::new(1e-310, 0.0, 0.0));
        assert_eq!(n, DVec3::X);
        assert_eq!(safe_normalize(DVec3::new(f64::NAN, 0.0, 0.0)), DVec3::ZERO);
    }

    #[test]
    fn angular_edges() {
        let c = versine_deg(30.0);
        // cos 30° = √3/2; on the edge: inside, and cos^2 = 3/4.
        assert!((angular_attenuation(c, c, 2.0) - 0.75).abs() < 1e-15);
        assert_eq!(angular_attenuation(c + 1e-15, c, 2.0), 0.0);
        assert_eq!(angular_attenuation(0.0, c, 0.0), 1.0);
        assert_eq!(angular_attenuation(0.0, c, 1e30), 1.0);
        // Behind the light with a 180° textbook cone: 1 for al = 0, else 0.
        assert_eq!(angular_attenuation(2.0, 2.0, 0.0), 1.0);
        assert_eq!(angular_attenuation(2.0, 2.0, 3.0), 0.0);
    }

    #[test]
    fn versines_by_hand() {
        // 1 − cos 90° = 1 and 1 − cos 180° = 2 exactly; 1 − cos 60° = 1/2 (to an ulp);
        // 2 sin²(θ/2) for tiny θ: 1e-6° = 1.7453292519943295e-8 rad, θ²/2 = 1.523087e-16.
        assert_eq!(versine_deg(90.0), 1.0);
        assert_eq!(versine_deg(180.0), 2.0);
        assert_eq!(versine_deg(0.0), 0.0);
        assert!((versine_deg(60.0) - 0.5).abs() < 1e-15);
        assert!((versine_deg(120.0) - 1.5).abs() < 1e-15);
        let t = 1e-6f64.to_radians();
        assert!((versine_deg(1e-6) / (0.5 * t * t) - 1.0).abs() < 1e-12);
        // Vectors: perpendicular is exactly 1; anti-parallel is 2 even where the dot product
        // rounds below −1; a zero vector gives 1; a tiny angle keeps its relative precision.
        assert_eq!(versine(DVec3::X, DVec3::NEG_Y), 1.0);
        assert_eq!(versine(DVec3::ZERO, DVec3::Y), 1.0);
        let d = DVec3::ONE.normalize();
        assert_eq!(versine(-d, d), 2.0);
        let a = 1e-9f64;
        let v = versine(DVec3::Z, DVec3::new(a.sin(), 0.0, a.cos()));
        assert!((v / (0.5 * a * a) - 1.0).abs() < 1e-6, "{v}");
    }

    #[test]
    fn lobe_is_the_model_function() {
        // 0 at and beyond 90° for every ns, ns = 0 included (V·R ≤ 0 switches the term off).
        for ns in [0.0, 1.0, 128.0] {
            assert_eq!(specular_lobe(90.0, ns), 0.0, "ns {ns}");
            assert_eq!(specular_lobe(135.0, ns), 0.0, "ns {ns}");
        }
        assert_eq!(specular_lobe(89.0, 0.0), 1.0);
        assert_eq!(specular_lobe(0.0, 1e30), 1.0);
        // cos^1e6(0.05°): exp(1e6·ln cos(8.7266e-4 rad)) = exp(−0.380773…) = 0.683330…
        let want = (1e6 * (0.05f64.to_radians()).cos().ln()).exp();
        assert!((specular_lobe(0.05, 1e6) - want).abs() < 1e-9);
        assert!((specular_lobe(60.0, 2.0) - 0.25).abs() < 1e-15);
    }
}
