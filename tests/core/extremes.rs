//! Numerical extremes on the CPU reference path: every one has a defined, finite answer
//! (docs/extremes.md lists them). The GPU renderer's tests check the same scenes.

use glam::DVec3;
use lightlab::cpu::{RenderOptions, render};
use lightlab::mesh;
use lightlab::scene::{self, Object, Scene, Shape};
use lightlab::shading::*;

fn head_on(model: Model, material: Material, lights: &[Light], p: DVec3, n: DVec3) -> Evaluation {
    let lighting = Lighting {
        model,
        specular_normalisation: Default::default(),
        ambient: Rgb::splat(0.1),
        two_sided: false,
        lights,
    };
    let viewer = Viewer {
        eye: DVec3::new(0.0, 0.0, 5.0),
        direction: DVec3::Z,
        local: false,
    };
    evaluate(
        &lighting,
        &material,
        &SurfacePoint {
            position: p,
            normal: n,
            facing: Facing::Front,
        },
        &viewer,
    )
}

fn shiny(ns: f64) -> Material {
    Material {
        ambient: Rgb::ZERO,
        diffuse: Rgb::ZERO,
        specular: Rgb::ONE,
        emission: Rgb::ZERO,
        shininess: ns,
    }
}

fn dir(d: DVec3) -> Light {
    Light::white(LightKind::Directional { direction: d })
}

fn all_finite(e: &Evaluation) -> bool {
    let p = &e.point;
    [p.emission, p.ambient, p.diffuse, p.specular, p.unclamped, p.color]
        .iter()
        .all(|v| v.is_finite() && v.min_element() >= 0.0)
        && e.lights
            .iter()
            .all(|t| t.f_rad.is_finite() && t.f_ang.is_finite() && t.total().is_finite())
}

#[test]
fn shininess_from_zero_to_1e30() {
    // Light head-on, viewer 0.01 rad off the mirror direction (textbook) and exactly on it.
    let off = |ns: f64, model: Model| {
        let a: f64 = 0.02; // L tilted by a; R is then 2a away from L about N, V is z: V·R = cos(a).
        let l = DVec3::new(a.sin(), 0.0, a.cos());
        head_on(model, shiny(ns), &[dir(-l)], DVec3::ZERO, DVec3::Z).lights[0]
            .specular
            .x
    };
    for model in [Model::Textbook, Model::OpenGl] {
        assert_eq!(off(0.0, model), 1.0, "0^0 rule / ns = 0 lobe is 1");
        assert!((off(1e-30, model) - 1.0).abs() < 1e-12);
        for ns in [1.0, 128.0, 1e3, 1e6, 1e30] {
            let s = off(ns, model);
            assert!(s.is_finite() && (0.0..=1.0).contains(&s), "{model:?} ns {ns}: {s}");
        }
        assert_eq!(off(1e30, model), 0.0, "a 1e30 lobe is a mirror: nothing 0.02 rad off");
        // Exactly on the mirror direction the lobe is 1 for every ns.
        let on = head_on(model, shiny(1e30), &[dir(-DVec3::Z)], DVec3::ZERO, DVec3::Z);
        assert_eq!(on.lights[0].specular.x, 1.0);
    }
    // Textbook: V·R = cos 0.02 exactly, so (V·R)^1000 = exp(1000·ln cos 0.02) = 0.81873…
    let want = (1000.0 * (0.02f64).cos().ln()).exp();
    assert!((off(1e3, Model::Textbook) - want).abs() < 1e-12);
}

#[test]
fn spot_exponent_extremes_and_cutoffs() {
    let spot = |cutoff: f64, exponent: f64| {
        Light::white(LightKind::Spot {
            position: DVec3::new(0.0, 0.0, 2.0),
            direction: -DVec3::Z,
            cutoff,
            exponent,
            attenuation: Attenuation::default(),
        })
    };
    let m = Material {
        ambient: Rgb::ZERO,
        diffuse: Rgb::ONE,
        specular: Rgb::ZERO,
        emission: Rgb::ZERO,
        shininess: 0.0,
    };
    let at = |x: f64, cutoff: f64, exponent: f64, model: Model| {
        head_on(model, m, &[spot(cutoff, exponent)], DVec3::new(x, 0.0, 0.0), DVec3::Z).lights[0].f_ang
    };
    for model in [Model::Textbook, Model::OpenGl] {
        // On the axis: cos φ = 1, so f_ang = 1 for any exponent and any cutoff ≥ 0.
        assert_eq!(at(0.0, 0.0, 128.0, model), 1.0);
        assert_eq!(at(0.0, 1e-9, 0.0, model), 1.0);
        // Off the axis with cutoff 0 or tiny: outside.
        assert_eq!(at(0.01, 0.0, 0.0, model), 0.0);
        assert_eq!(at(0.01, 1e-6, 0.0, model), 0.0);
        // 89.999 and 90: a point at 45° is inside; exponent 0 gives exactly 1.
        assert_eq!(at(2.0, 89.999, 0.0, model), 1.0);
        assert_eq!(at(2.0, 90.0, 0.0, model), 1.0);
        let e = at(2.0, 90.0, 128.0, model);
        assert!((e - 0.5f64.powi(64)).abs() < 1e-30, "cos^128 45° = 2^-64: {e}");
    }
    // Textbook exponents up to 1e30 keep their shape: 1 on the axis; at φ = 1/√al (x = tan φ
    // with the light 2 above) cos^al φ = e^{-1/2}; 0 far out.
    for al in [1e6, 1e12, 1e20, 1e30] {
        assert_eq!(at(0.0, 10.0, al, Model::Textbook), 1.0);
        let x = 2.0 * (1.0 / f64::sqrt(al)).tan();
        let f = at(x, 10.0, al, Model::Textbook);
        assert!((f - (-0.5f64).exp()).abs() < 1e-6, "al {al}: {f}");
        assert_eq!(at(0.2, 10.0, al, Model::Textbook), 0.0);
    }
    // Cutoffs down to 1e-6°: lit inside the cone's own angle, dark just outside it.
    for cutoff in [1e-6f64, 1e-3] {
        let t = 2.0 * cutoff.to_radians().tan();
        for model in [Model::Textbook, Model::OpenGl] {
            assert_eq!(at(0.9 * t, cutoff, 0.0, model), 1.0, "{model:?} {cutoff}° inside");
            assert_eq!(at(1.1 * t, cutoff, 0.0, model), 0.0, "{model:?} {cutoff}° outside");
        }
    }
    // Exactly on the cone edge (1 − cos φ = 1 − cos θ computed the same way): inside,
    // cos 60° = 1/2 to an ulp.
    let edge = versine_deg(60.0);
    for model in [Model::Textbook, Model::OpenGl] {
        assert!(
            (spot_factor(model, edge, 60.0, 1.0) - 0.5).abs() < 1e-15,
            "on the edge is inside"
        );
        assert_eq!(spot_factor(model, edge + 1e-15, 60.0, 1.0), 0.0, "just outside");
    }
    // 180: OpenGL's "no spotlight" (1 everywhere); textbook cos^al φ, 0 behind for al > 0
    // (1 − cos φ = 1.5: cos φ = −0.5).
    assert_eq!(spot_factor(Model::OpenGl, 1.5, 180.0, 128.0), 1.0);
    assert_eq!(spot_factor(Model::Textbook, 1.5, 180.0, 2.0), 0.0);
    assert_eq!(spot_factor(Model::Textbook, 1.5, 180.0, 0.0), 1.0);
}

#[test]
fn attenuation_extremes() {
    let point = |pos: DVec3, a: [f64; 3]| {
        Light::white(LightKind::Point {
            position: pos,
            attenuation: Attenuation(a),
        })
    };
    let m = Material {
        ambient: Rgb::ZERO,
        diffuse: Rgb::splat(0.5),
        specular: Rgb::ZERO,
        emission: Rgb::ZERO,
        shininess: 0.0,
    };
    let z2 = DVec3::new(0.0, 0.0, 2.0);
    // All zero: f_rad = 1/max(0, 1e-12) = 1e12; the sum is far above 1 and clamps to 1.
    let e = head_on(Model::Textbook, m, &[point(z2, [0.0; 3])], DVec3::ZERO, DVec3::Z);
    assert_eq!(e.lights[0].f_rad, 1e12);
    assert_eq!(e.point.color, Rgb::ONE);
    assert!(e.point.unclamped.x > 1e11 && all_finite(&e));
    // a0 tiny and d = 0 (light on the surface): L = 0, so no diffuse; f_rad floored.
    let e = head_on(
        Model::Textbook,
        m,
        &[point(DVec3::ZERO, [1e-30, 0.0, 0.0])],
        DVec3::ZERO,
        DVec3::Z,
    );
    assert_eq!(e.lights[0].f_rad, 1e12);
    assert_eq!(e.lights[0].diffuse, Rgb::ZERO);
    // Huge coefficients: practically black, still finite.
    let e = head_on(
        Model::OpenGl,
        m,
        &[point(z2, [1e30, 1e30, 1e30])],
        DVec3::ZERO,
        DVec3::Z,
    );
    assert!(e.lights[0].f_rad > 0.0 && e.lights[0].f_rad < 1e-29 && all_finite(&e));
    // d huge (1e30): d² = 1e60 is fine in f64; f_rad = 1/(1 + 1e60) ≈ 1e-60.
    let e = head_on(
        Model::Textbook,
        m,
        &[point(DVec3::new(0.0, 0.0, 1e30), [1.0, 0.0, 1.0])],
        DVec3::ZERO,
        DVec3::Z,
    );
    assert!((e.lights[0].f_rad - 1e-60).abs() < 1e-72);
    assert!((e.lights[0].n_dot_l - 1.0).abs() < 1e-15);
}

#[test]
fn geometry_extremes() {
    let m = Material {
        ambient: Rgb::splat(0.2),
        diffuse: Rgb::ONE,
        specular: Rgb::ONE,
        emission: Rgb::ZERO,
        shininess: 10.0,
    };
    // Grazing light, N·L = ±ε: diffuse is ε·kd or nothing, continuously.
    for eps in [1e-12, -1e-12] {
        let l = DVec3::new((1.0f64 - eps * eps).sqrt(), 0.0, eps);
        let e = head_on(Model::Textbook, m, &[dir(-l)], DVec3::ZERO, DVec3::Z);
        assert!(e.lights[0].diffuse.x <= 1e-11 && all_finite(&e));
    }
    // Zero and non-unit normals.
    let e = head_on(Model::OpenGl, m, &[dir(-DVec3::Z)], DVec3::ZERO, DVec3::ZERO);
    assert!(
        (e.point.unclamped - Rgb::splat(0.2 * 0.1)).abs().max_element() < 1e-15,
        "only ka·Ia"
    );
    let a = head_on(Model::OpenGl, m, &[dir(-DVec3::Z)], DVec3::ZERO, DVec3::Z * 1e-20);
    let b = head_on(Model::OpenGl, m, &[dir(-DVec3::Z)], DVec3::ZERO, DVec3::Z * 1e20);
    assert_eq!(a.point.unclamped, b.point.unclamped);
    // Coordinates of 1e20 and 1e-20: directions stay exact.
    let far = Light::white(LightKind::Point {
        position: DVec3::new(0.0, 0.0, 1e20),
        attenuation: Attenuation::default(),
    });
    let e = head_on(Model::Textbook, m, &[far], DVec3::new(1e-20, 0.0, 0.0), DVec3::Z);
    assert!((e.lights[0].n_dot_l - 1.0).abs() < 1e-15 && all_finite(&e));
    // Colours above 1 and zero everywhere.
    let bright = Light {
        diffuse: Rgb::splat(1000.0),
        specular: Rgb::splat(1000.0),
        ..dir(-DVec3::Z)
    };
    let e = head_on(Model::Textbook, m, &[bright], DVec3::ZERO, DVec3::Z);
    assert_eq!(e.point.color, Rgb::ONE);
    assert!(e.point.unclamped.x > 1000.0);
    let black = Material {
        ambient: Rgb::ZERO,
        diffuse: Rgb::ZERO,
        specular: Rgb::ZERO,
        emission: Rgb::ZERO,
        shininess: 0.0,
    };
    let e = head_on(Model::OpenGl, black, &[], DVec3::ZERO, DVec3::Z);
    assert_eq!(e.point.color, Rgb::ZERO);
}

fn render_ok(s: &Scene) -> lightlab::cpu::Image {
    let m = mesh::build(&s.object).unwrap();
    let img = render(
        s,
        &m,
        &RenderOptions {
            width: 64,
            height: 64,
            ..Default::default()
        },
    );
    assert!(
        img.color.iter().chain(&img.unclamped).all(|c| c.is_finite()),
        "NaN or Inf in a pixel"
    );
    img
}

#[test]
fn camera_extremes_render_finite_images() {
    // Inside the sphere: the near plane clips, the inside (back faces) is seen.
    let mut s = Scene::default();
    s.camera.eye = DVec3::new(0.0, 0.0, 0.3);
    s.two_sided = true;
    let img = render_ok(&s);
    assert!(img.covered.iter().all(|&c| c), "inside a sphere every pixel sees it");
    // Eye 1e20 away: the object is far below a pixel; nothing NaN.
    s.camera.eye = DVec3::new(0.0, 0.0, 1e20);
    let img = render_ok(&s);
    assert!(img.covered.iter().filter(|&&c| c).count() <= 1);
    // A degenerate (zero-area) triangle and a cube seen edge-on.
    s.camera.eye = DVec3::new(0.0, 0.0, 3.0);
    s.object = Object::Shape {
        shape: Shape::Cube,
        detail: 1,
    };
    let img = render_ok(&s);
    assert!(img.covered.iter().any(|&c| c));
    // eye = target is refused by the scene file.
    let e = scene::parse(
        "[camera]\neye = [1.0, 2.0, 3.0]\ntarget = [1.0, 2.0, 3.0]\n",
        "x.toml".as_ref(),
        None,
    )
    .unwrap_err();
    assert!(e.to_string().contains("camera.eye"));
    // NaN and Inf are refused wherever a number goes.
    for text in [
        "[material]\nshininess = inf\n",
        "[material]\ndiffuse = [nan, 0.0, 0.0]\n",
        "[camera]\nfov_y = -inf\n",
    ] {
        assert!(scene::parse(text, "x.toml".as_ref(), None).is_err(), "{text}");
    }
}

#[test]
fn degenerate_triangles_are_skipped() {
    let m = lightlab::mesh::Mesh {
        positions: vec![DVec3::ZERO, DVec3::X, DVec3::X * 2.0, DVec3::ZERO, DVec3::X, DVec3::Y],
        normals: vec![DVec3::Z; 6],
        indices: vec![0, 1, 2, 3, 4, 5],
    };
    let s = Scene::default();
    let img = render(
        &s,
        &m,
        &RenderOptions {
            width: 32,
            height: 32,
            ..Default::default()
        },
    );
    assert!(img.color.iter().all(|c| c.is_finite()));
    let mut m2 = m.clone();
    m2.generate_normals();
    assert_eq!(
        m2.normals[1],
        DVec3::ZERO,
        "a vertex only on a zero-area triangle gets no normal"
    );
}
