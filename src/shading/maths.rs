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

/// The lecture's angular attenuation `f_ang(φ) = cos^al φ` for `0 ≤ φ ≤ θ` (the cutoff), and
/// `0` outside the cone. `cos_phi` is `cos φ`, `cos_cutoff` is `cos θ`. A point exactly on the
/// cone's edge (`cos φ = cos θ`) is inside. `cos φ ≤ 0` (possible with cutoffs above 90°)
/// follows [`guarded_pow`]: `1` for `al = 0`, else `0`.
pub fn angular_attenuation(cos_phi: f64, cos_cutoff: f64, exponent: f64) -> f64 {
    // A dot product of unit vectors can exceed 1 by an ulp; with exponents up to 1e30 that
    // ulp would become infinity. A cosine is at most 1.
    let cos_phi = cos_phi.min(1.0);
    if cos_phi >= cos_cutoff {
        guarded_pow(cos_phi, exponent)
    } else {
        0.0
    }
}

/// The specular lobe `cos^ns φ` of the lecture's graph, for `φ` in radians: `0` for
/// `|φ| ≥ 90°` (where `V·R ≤ 0` switches the term off).
pub fn specular_lobe(phi: f64, ns: f64) -> f64 {
    let c = phi.cos();
    if c > 0.0 { c.powf(ns) } else { 0.0 }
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
        let c = 30f64.to_radians().cos();
        assert_eq!(angular_attenuation(c, c, 2.0), c * c); // on the edge: inside
        assert_eq!(angular_attenuation(c - 1e-12, c, 2.0), 0.0);
        assert_eq!(angular_attenuation(1.0, c, 0.0), 1.0);
        // One ulp above 1 (a rounded dot product) with a huge exponent stays 1, not infinity.
        assert_eq!(angular_attenuation(1.0 + f64::EPSILON, c, 1e30), 1.0);
    }
}
