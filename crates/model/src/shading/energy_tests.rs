//! The energy of the model's terms: each closed form stated with its arithmetic, the
//! quadratures checked against them within their stated error, and both checked against the
//! model itself (`evaluate`) integrated over the hemisphere by brute force.

use std::f64::consts::{FRAC_PI_2, PI};

use glam::DVec3;

use super::*;

fn deg(x: f64) -> f64 {
    x.to_radians()
}

/// The quadrature's promise: within its error of `want`, and that error within the tolerance
/// (`ALBEDO_TOLERANCE · 2π/(ns+2) / cos θi`).
fn within(q: Quadrature, want: f64, ns: f64, theta_i: f64) {
    let err = (q.value - want).abs();
    assert!(
        err <= q.error + 4.0 * f64::EPSILON * want,
        "{q:?} against {want}: off by {err}"
    );
    let allowed = ALBEDO_TOLERANCE * phong_albedo_normal(ns) / theta_i.cos();
    assert!(q.error <= allowed, "error {} above {allowed}", q.error);
}

#[test]
fn lambert_sends_back_pi_kd_at_every_angle() {
    // ∫_{Ω+} cos θo dωo = 2π ∫_0^{π/2} cos θ sin θ dθ = 2π · 1/2 = π, the same at every θi
    // (the cos θi of Lambert's law cancels the cos θi of the beam's footprint).
    for t in [0.0, 30.0, 60.0, 89.9] {
        assert_eq!(lambert_albedo(deg(t)), PI);
    }
    assert_eq!(lambert_albedo(FRAC_PI_2), 0.0);
    assert_eq!(lambert_albedo(deg(120.0)), 0.0);
    let m = Material {
        diffuse: Rgb::new(0.8, 0.5, 0.0),
        ..Material::default()
    };
    // kd = 0.8: π·0.8 = 2.513274…, 2.5 times what arrives.
    let a = directional_albedo(Model::Textbook, SpecularNormalisation::None, &m, deg(40.0));
    assert!((a.diffuse - Rgb::new(0.8 * PI, 0.5 * PI, 0.0)).abs().max_element() < 1e-15);
    assert!((a.diffuse.x - 2.513_274_122_871_835).abs() < 1e-14);
}

#[test]
fn phong_at_normal_incidence_is_two_pi_over_ns_plus_two() {
    // R = N: 2π ∫_0^{π/2} cos^ns θ cos θ sin θ dθ = 2π/(ns+2): ns = 0 → π, 1 → 2π/3 =
    // 2.094395…, 10 → π/6 = 0.523598…, 128 → π/65 = 0.048332…
    for (ns, want) in [
        (0.0, PI),
        (1.0, 2.094_395_102_393_195),
        (10.0, 0.523_598_775_598_298_8),
        (128.0, 0.048_332_194_670_612_8),
    ] {
        assert!((phong_albedo_normal(ns) - want).abs() < 1e-15, "ns {ns}");
        let q = phong_albedo(ns, 0.0);
        assert!((q.value - want).abs() < 1e-15 && q.error == 0.0, "ns {ns}: {q:?}");
    }
}

#[test]
fn phong_with_ns_zero_is_the_overlap_of_two_hemispheres() {
    // ns = 0: the lobe is 1 wherever V·R > 0, so ∫ cos θo over the hemispheres about N and R
    // (at θi apart) = π(1 + cos θi)/2 (half the disc plus half the ellipse the R-hemisphere's
    // rim projects to); over cos θi: θi = 60° → π·1.5/2/0.5 = 1.5π = 4.712388…,
    // θi = 30° → π(1 + 0.866025)/2/0.866025 = 3.384596…
    within(phong_albedo(0.0, deg(60.0)), 1.5 * PI, 0.0, deg(60.0));
    let c = deg(30.0).cos();
    within(phong_albedo(0.0, deg(30.0)), PI * (1.0 + c) / 2.0 / c, 0.0, deg(30.0));
    assert!((PI * (1.0 + c) / 2.0 / c - 3.384_595_7).abs() < 1e-6);
}

#[test]
fn blinn_at_normal_incidence_is_its_closed_form() {
    // L = N: N·H = cos(θo/2). s = 2: 8π[2(1 − 1/8)/6 − (1 − 1/4)/4] = 8π(7/24 − 3/16) = 5π/6;
    // s = 4: 8π(15/64 − 7/48) = 17π/24; s = 8: 8π(63/384 − 31/320) = 129π/240; s = 0: π.
    for (s, want) in [
        (0.0, PI),
        (2.0, 5.0 * PI / 6.0),
        (4.0, 17.0 * PI / 24.0),
        (8.0, 129.0 * PI / 240.0),
    ] {
        assert!((blinn_albedo_normal(s) - want).abs() < 1e-14, "s {s}");
        within(blinn_albedo(s, 0.0), want, s, 0.0);
    }
    // Large s, where the lobe is 1/√s wide: the quadrature finds it and meets the closed form.
    for s in [50.0, 128.0, 1e4, 1e6] {
        within(blinn_albedo(s, 0.0), blinn_albedo_normal(s), s, 0.0);
    }
}

#[test]
fn blinn_with_s_zero_is_pi_over_cos_theta_i() {
    // s = 0: (N·H)^0 = 1 over the whole hemisphere: ∫ cos θo dωo = π, over cos θi.
    for t in [10.0, 45.0, 80.0] {
        within(blinn_albedo(0.0, deg(t)), PI / deg(t).cos(), 0.0, deg(t));
    }
    // θi = 60°: π/0.5 = 2π.
    assert!((blinn_albedo(0.0, deg(60.0)).value - 2.0 * PI).abs() < 1e-9);
}

#[test]
fn the_normalisation_factors_by_hand() {
    // Phong: π / (2π/(ns+2)) = (ns+2)/2: ns = 32 → 17, ns = 0 → 1.
    let f = |m, ns| specular_factor(m, SpecularNormalisation::Energy, ns);
    assert_eq!(f(Model::Textbook, 32.0), 17.0);
    assert_eq!(f(Model::Textbook, 0.0), 1.0);
    // Blinn: π / (5π/6) = 1.2 at s = 2; 24/17 at s = 4; 240/129 = 1.860465… at s = 8, where
    // the usual (s+8)/8 = 2 is 258/240 = 1.075 times it: 7.5% too large.
    assert!((f(Model::OpenGl, 2.0) - 1.2).abs() < 1e-14);
    assert!((f(Model::OpenGl, 4.0) - 24.0 / 17.0).abs() < 1e-14);
    assert!((f(Model::OpenGl, 8.0) - 240.0 / 129.0).abs() < 1e-14);
    assert!((2.0 / f(Model::OpenGl, 8.0) - 1.075).abs() < 1e-14);
    assert_eq!(f(Model::OpenGl, 0.0), 1.0);
    // None is 1 in both models, for every ns.
    for ns in [0.0, 3.5, 1e30] {
        for m in [Model::Textbook, Model::OpenGl] {
            assert_eq!(specular_factor(m, SpecularNormalisation::None, ns), 1.0);
        }
    }
    // Normalised, the lobe sends back π·ks at normal incidence: ks = 0.5 → π/2.
    let mat = Material {
        specular: Rgb::splat(0.5),
        shininess: 32.0,
        ..Material::default()
    };
    for m in [Model::Textbook, Model::OpenGl] {
        let a = directional_albedo(m, SpecularNormalisation::Energy, &mat, 0.0);
        assert!((a.specular.x - 0.5 * PI).abs() <= a.error + 1e-14, "{m:?}: {a:?}");
    }
}

/// The directional albedo of `evaluate`'s diffuse and specular terms (`which`), one white
/// directional light at `θi`, by a midpoint rule over the hemisphere of view directions:
/// `Σ I cos θo sin θo Δθ Δφ / cos θi`. Independent of `energy.rs`.
fn brute_force(model: Model, normalisation: SpecularNormalisation, ns: f64, theta_i: f64, specular: bool) -> f64 {
    let (nt, np) = (500, 1000);
    let m = Material {
        ambient: Rgb::ZERO,
        diffuse: Rgb::splat(if specular { 0.0 } else { 1.0 }),
        specular: Rgb::splat(if specular { 1.0 } else { 0.0 }),
        emission: Rgb::ZERO,
        shininess: ns,
    };
    let l = DVec3::new(theta_i.sin(), 0.0, theta_i.cos());
    let lights = [Light::white(LightKind::Directional { direction: -l })];
    let lighting = Lighting {
        model,
        specular_normalisation: normalisation,
        ambient: Rgb::ZERO,
        two_sided: false,
        lights: &lights,
    };
    let point = SurfacePoint {
        position: DVec3::ZERO,
        normal: DVec3::Z,
        facing: Facing::Front,
    };
    let (dt, dp) = (FRAC_PI_2 / nt as f64, 2.0 * PI / np as f64);
    let mut sum = 0.0;
    for i in 0..nt {
        let t = (i as f64 + 0.5) * dt;
        let mut ring = 0.0;
        for j in 0..np {
            let p = (j as f64 + 0.5) * dp;
            let v = DVec3::new(t.sin() * p.cos(), t.sin() * p.sin(), t.cos());
            let e = evaluate_with_view(&lighting, &m, &point, v, |_| {});
            ring += if specular { e.specular.x } else { e.diffuse.x };
        }
        sum += ring * t.cos() * t.sin();
    }
    sum * dt * dp / theta_i.cos()
}

#[test]
fn the_quadratures_agree_with_the_model_integrated_by_brute_force() {
    // The model's own terms over a 500 × 1000 grid of view directions (midpoint rule, error
    // ~1e-4 relative for these lobes) against the one-dimensional quadratures.
    let cases = [
        (Model::Textbook, 10.0, 30.0),
        (Model::Textbook, 40.0, 70.0),
        (Model::OpenGl, 10.0, 30.0),
        (Model::OpenGl, 40.0, 70.0),
    ];
    for (model, ns, t) in cases {
        let want = brute_force(model, SpecularNormalisation::None, ns, deg(t), true);
        let got = lobe_albedo(model, ns, deg(t)).value;
        assert!(
            (got / want - 1.0).abs() < 5e-4,
            "{model:?} ns {ns} θi {t}: {got} against {want}"
        );
    }
    // The diffuse term: π.
    let d = brute_force(Model::OpenGl, SpecularNormalisation::None, 1.0, deg(50.0), false);
    assert!((d / PI - 1.0).abs() < 5e-4, "{d}");
    // Normalised Blinn at normal incidence sends back π (ks = 1) as `evaluate` computes it.
    let n = brute_force(Model::OpenGl, SpecularNormalisation::Energy, 20.0, 0.0, true);
    assert!((n / PI - 1.0).abs() < 5e-4, "{n}");
}

#[test]
fn the_normalised_term_is_the_plain_one_times_the_factor() {
    // Head-on (N = L = V = z): the lobe is 1, so the specular term is ks·factor·Il:
    // textbook ns = 10 → 0.5·6 = 3; OpenGL s = 2 → 0.5·1.2 = 0.6.
    let lights = [Light::white(LightKind::Directional {
        direction: DVec3::NEG_Z,
    })];
    let point = SurfacePoint {
        position: DVec3::ZERO,
        normal: DVec3::Z,
        facing: Facing::Front,
    };
    for (model, ns, want) in [(Model::Textbook, 10.0, 3.0), (Model::OpenGl, 2.0, 0.6)] {
        let m = Material {
            specular: Rgb::splat(0.5),
            shininess: ns,
            ..Material::default()
        };
        let lit = |specular_normalisation| Lighting {
            model,
            specular_normalisation,
            ambient: Rgb::ZERO,
            two_sided: false,
            lights: &lights,
        };
        let plain = evaluate_with_view(&lit(SpecularNormalisation::None), &m, &point, DVec3::Z, |_| {});
        let norm = evaluate_with_view(&lit(SpecularNormalisation::Energy), &m, &point, DVec3::Z, |_| {});
        assert!((plain.specular.x - 0.5).abs() < 1e-15);
        assert!((norm.specular.x - want).abs() < 1e-14, "{model:?}: {}", norm.specular.x);
        assert_eq!(plain.diffuse, norm.diffuse);
    }
}

#[test]
fn phong_grows_without_bound_towards_grazing_and_blinn_with_it() {
    // Near 90° the lobe about R (close to the horizon) keeps about half its cos θo-weighted
    // integral while the beam's footprint cos θi goes to 0: at 89° (1/cos θi = 57) both send
    // back more than 5 times their normal-incidence share (Phong, ns = 10: 3.96 against
    // π/6 = 0.52), and neither sends anything back from 90° on.
    for model in [Model::Textbook, Model::OpenGl] {
        let grazing = lobe_albedo(model, 10.0, deg(89.0)).value;
        assert!(
            grazing > 5.0 * lobe_albedo(model, 10.0, 0.0).value,
            "{model:?}: {grazing}"
        );
        assert_eq!(lobe_albedo(model, 10.0, FRAC_PI_2).value, 0.0);
    }
}
