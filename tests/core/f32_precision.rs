//! How precise is the specular lobe `cos^ns φ` in f32 (what the GPU computes) against f64, as
//! ns grows? The naive `pow(dot(V, R), ns)` loses the angle once cos φ rounds to 1 in f32
//! (φ below ~3.5e-4 rad); computing `1 − cos φ = |V − R|²/2` from the difference vector and
//! `x^ns = exp(ns·log1p(−|V−R|²/2))` keeps it. This test measures both in f32 arithmetic
//! (mirroring `cos_power` and `log1p_f32` of `shaders/lighting.wgsl`) and prints the table quoted in the README.

/// f32 `log1p(x)`, exactly as the shader's `log1p_f32` in `shaders/lighting.wgsl`: an atanh
/// series `2s(1 + s²/3 + s⁴/5 + …)` with `s = x/(2 + x)` for |x| < 0.25 (where `ln(1 + x)` in
/// f32 would round `1 + x` first), the plain log otherwise.
fn log1p_f32(x: f32) -> f32 {
    if x.abs() < 0.25 {
        let s = x / (2.0 + x);
        let s2 = s * s;
        let series =
            1.0 + s2 * (1.0 / 3.0 + s2 * (1.0 / 5.0 + s2 * (1.0 / 7.0 + s2 * (1.0 / 9.0 + s2 * (1.0 / 11.0)))));
        return 2.0 * s * series;
    }
    (1.0 + x).ln()
}

fn unit(phi: f32) -> [f32; 3] {
    [phi.sin(), 0.0, phi.cos()]
}

fn naive(phi: f32, ns: f32) -> f32 {
    let (v, r) = ([0.0f32, 0.0, 1.0], unit(phi));
    let d = v[0] * r[0] + v[1] * r[1] + v[2] * r[2];
    if d > 0.0 { d.powf(ns) } else { 0.0 }
}

fn robust(phi: f32, ns: f32) -> f32 {
    let (v, r) = ([0.0f32, 0.0, 1.0], unit(phi));
    let d = [v[0] - r[0], v[1] - r[1], v[2] - r[2]];
    let half_d2 = 0.5 * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if half_d2 >= 1.0 {
        return 0.0;
    }
    (ns * log1p_f32(-half_d2)).exp()
}

fn reference(phi: f32, ns: f32) -> f64 {
    // Same f32 angle, exact maths: cos^ns φ = exp(ns·ln_1p(−2 sin²(φ/2))).
    let phi = phi as f64;
    (ns as f64 * (-2.0 * (phi / 2.0).sin().powi(2)).ln_1p()).exp()
}

#[test]
fn specular_lobe_precision_in_f32() {
    println!("ns        naive f32 max error   robust f32 max error   (8-bit step = 0.0039)");
    let mut worst_robust = 0.0f64;
    for ns in [1.0f32, 10.0, 128.0, 1e3, 1e4, 1e5, 1e6, 1e8] {
        // Sample the lobe where it is visible: φ up to where cos^ns φ falls to 1e-3.
        let phi_max = (2.0 * 6.9 / ns as f64).sqrt().min(1.5);
        let (mut e_naive, mut e_robust) = (0.0f64, 0.0f64);
        for i in 0..=2000 {
            let phi = (phi_max * i as f64 / 2000.0) as f32;
            let r = reference(phi, ns);
            e_naive = e_naive.max((naive(phi, ns) as f64 - r).abs());
            e_robust = e_robust.max((robust(phi, ns) as f64 - r).abs());
        }
        println!("{ns:<9e} {e_naive:<21.6} {e_robust:.6}");
        worst_robust = worst_robust.max(e_robust);
        if ns >= 1e6 {
            assert!(
                e_naive > 0.01,
                "the naive form was expected to be visibly off at ns = {ns}"
            );
        }
    }
    assert!(worst_robust < 1e-3, "robust f32 lobe off by {worst_robust}");
}
