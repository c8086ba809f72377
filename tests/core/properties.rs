//! Property tests over the legal input domain of the shading model and the scene format.

use glam::DVec3;
use lightlab::scene::{self, Scene};
use lightlab::shading::*;
use proptest::prelude::*;

fn vec3(r: f64) -> impl Strategy<Value = DVec3> {
    (-r..r, -r..r, -r..r).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn dir() -> impl Strategy<Value = DVec3> {
    vec3(1.0).prop_filter("non-zero", |v| v.length() > 1e-3)
}

fn rgb(max: f64) -> impl Strategy<Value = Rgb> {
    (0.0..max, 0.0..max, 0.0..max).prop_map(|(r, g, b)| Rgb::new(r, g, b))
}

fn model() -> impl Strategy<Value = Model> {
    prop_oneof![Just(Model::Textbook), Just(Model::OpenGl)]
}

fn light_kind(m: Model) -> impl Strategy<Value = LightKind> {
    let att = (0.0..10.0, 0.0..10.0, 0.0..10.0).prop_map(|(a, b, c)| Attenuation([a, b, c]));
    let cutoff = match m {
        Model::Textbook => (0.0..180.0f64).boxed(),
        Model::OpenGl => prop_oneof![0.0..90.0f64, Just(180.0)].boxed(),
    };
    prop_oneof![
        dir().prop_map(|direction| LightKind::Directional { direction }),
        (vec3(10.0), att.clone()).prop_map(|(position, attenuation)| LightKind::Point { position, attenuation }),
        (vec3(10.0), dir(), cutoff, 0.0..128.0, att).prop_map(
            |(position, direction, cutoff, exponent, attenuation)| {
                LightKind::Spot {
                    position,
                    direction,
                    cutoff,
                    exponent,
                    attenuation,
                }
            }
        ),
    ]
}

fn light(m: Model) -> impl Strategy<Value = Light> {
    // The evaluation reads every light as world-fixed; `space` matters to scenes (round trip).
    (
        light_kind(m),
        rgb(2.0),
        rgb(2.0),
        rgb(2.0),
        any::<bool>(),
        any::<bool>(),
    )
        .prop_map(|(kind, ambient, diffuse, specular, on, eye)| Light {
            kind,
            ambient,
            diffuse,
            specular,
            enabled: on,
            space: if eye { LightSpace::Eye } else { LightSpace::World },
        })
}

fn material(m: Model) -> impl Strategy<Value = Material> {
    let max_ns = if m == Model::OpenGl { 128.0 } else { 1e6 };
    (rgb(1.0), rgb(1.0), rgb(1.0), rgb(0.5), 0.0..max_ns).prop_map(
        |(ambient, diffuse, specular, emission, shininess)| Material {
            ambient,
            diffuse,
            specular,
            emission,
            shininess,
        },
    )
}

#[derive(Debug, Clone)]
struct Case {
    model: Model,
    ia: Rgb,
    two_sided: bool,
    lights: Vec<Light>,
    material: Material,
    p: DVec3,
    n: DVec3,
    back: bool,
    eye: DVec3,
    local: bool,
}

fn case() -> impl Strategy<Value = Case> {
    model().prop_flat_map(|m| {
        (
            Just(m),
            rgb(1.0),
            any::<bool>(),
            prop::collection::vec(light(m), 0..6),
            material(m),
            vec3(2.0),
            vec3(1.0),
            any::<bool>(),
            vec3(10.0),
            any::<bool>(),
        )
            .prop_map(
                |(model, ia, two_sided, lights, material, p, n, back, eye, local)| Case {
                    model,
                    ia,
                    two_sided,
                    lights,
                    material,
                    p,
                    n,
                    back,
                    eye,
                    local,
                },
            )
    })
}

/// The infinite viewer's direction for a case: towards the eye from the origin.
fn view_dir(c: &Case) -> DVec3 {
    let d = safe_normalize(c.eye);
    if d == DVec3::ZERO { DVec3::Z } else { d }
}

fn run(c: &Case) -> Evaluation {
    let lighting = Lighting {
        model: c.model,
        specular_normalisation: Default::default(),
        ambient: c.ia,
        two_sided: c.two_sided,
        lights: &c.lights,
    };
    let viewer = Viewer {
        eye: c.eye,
        direction: view_dir(c),
        local: c.local,
    };
    let facing = if c.back { Facing::Back } else { Facing::Front };
    evaluate(
        &lighting,
        &c.material,
        &SurfacePoint {
            position: c.p,
            normal: c.n,
            facing,
        },
        &viewer,
    )
}

fn nonneg_finite(v: Rgb) -> bool {
    v.is_finite() && v.min_element() >= 0.0
}

/// The formulas written out naively (plain `powf` and dot products), to check the optimised
/// evaluation against; valid where neither uses its degenerate-case conventions.
fn naive(c: &Case) -> Rgb {
    let mut n = c.n.normalize();
    if c.two_sided && c.back {
        n = -n;
    }
    let v = if c.local {
        (c.eye - c.p).normalize()
    } else {
        view_dir(c)
    };
    let m = &c.material;
    let mut i = m.emission + m.ambient * c.ia;
    for l in c.lights.iter().filter(|l| l.enabled) {
        let (lv, frad, fang) = match l.kind {
            LightKind::Directional { direction } => (-direction.normalize(), 1.0, 1.0),
            LightKind::Point {
                position,
                attenuation: Attenuation(a),
            } => {
                let d = (position - c.p).length();
                (
                    (position - c.p) / d,
                    1.0 / (a[0] + a[1] * d + a[2] * d * d).max(1e-12),
                    1.0,
                )
            }
            LightKind::Spot {
                position,
                direction,
                cutoff,
                exponent,
                attenuation: Attenuation(a),
            } => {
                let d = (position - c.p).length();
                let lv = (position - c.p) / d;
                let cos_phi = (-lv).dot(direction.normalize());
                let inside = cutoff >= 180.0 || cos_phi >= cutoff.to_radians().cos();
                let f = if c.model == Model::OpenGl && cutoff >= 180.0 {
                    1.0
                } else if inside {
                    if cos_phi > 0.0 {
                        cos_phi.powf(exponent)
                    } else if exponent == 0.0 {
                        1.0
                    } else {
                        0.0
                    }
                } else {
                    0.0
                };
                (lv, 1.0 / (a[0] + a[1] * d + a[2] * d * d).max(1e-12), f)
            }
        };
        let ndl = n.dot(lv);
        let s = frad * fang;
        match c.model {
            Model::Textbook => {
                if ndl > 0.0 {
                    let r = 2.0 * ndl * n - lv;
                    let vr = v.dot(r);
                    i += s * m.diffuse * l.diffuse * ndl;
                    if vr > 0.0 {
                        i += s * m.specular * l.specular * vr.powf(m.shininess);
                    }
                }
            }
            Model::OpenGl => {
                i += s * m.ambient * l.ambient;
                if ndl > 0.0 {
                    let h = (lv + v).normalize();
                    let nh = n.dot(h);
                    i += s * m.diffuse * l.diffuse * ndl;
                    if nh > 0.0 {
                        i += s * m.specular * l.specular * nh.powf(m.shininess);
                    }
                }
            }
        }
    }
    i
}

proptest! {
    #![proptest_config(crate::proptest_config(2000))]

    #[test]
    fn every_term_is_finite_and_non_negative(c in case()) {
        let e = run(&c);
        let p = &e.point;
        for v in [p.emission, p.ambient, p.diffuse, p.specular, p.unclamped] {
            prop_assert!(nonneg_finite(v), "{v:?}");
        }
        prop_assert!(p.color.min_element() >= 0.0 && p.color.max_element() <= 1.0);
        for t in &e.lights {
            prop_assert!(nonneg_finite(t.ambient) && nonneg_finite(t.diffuse) && nonneg_finite(t.specular));
            prop_assert!(t.f_rad.is_finite() && t.f_rad > 0.0 && t.f_ang.is_finite() && t.f_ang >= 0.0 && t.f_ang <= 1.0);
            // Diffuse never above f_rad·f_ang·kd·Il (so never above kd·Il when f_rad ≤ 1).
            let light = &c.lights[t.index];
            let bound = t.f_rad * t.f_ang * c.material.diffuse * light.diffuse;
            prop_assert!((t.diffuse - bound).max_element() <= 1e-12 * (1.0 + bound.max_element()));
        }
    }

    #[test]
    fn the_evaluation_equals_the_formula(c in case()) {
        // Away from the degenerate conventions (zero normal, light on the point), the result is
        // the formula; powers via ln_1p differ from powf by a few ulps times ns.
        prop_assume!(c.n.length() > 1e-3);
        prop_assume!(c.lights.iter().all(|l| l.kind.position().is_none_or(|p| (p - c.p).length() > 1e-3)));
        prop_assume!(!c.local || (c.eye - c.p).length() > 1e-3);
        let got = run(&c).point.unclamped;
        let want = naive(&c);
        let tol = 1e-9 * (1.0 + want.max_element()) * (1.0 + c.material.shininess.max(1.0).log10());
        prop_assert!((got - want).abs().max_element() <= tol, "got {got:?} want {want:?}");
    }

    #[test]
    fn raising_attenuation_never_brightens(c in case(), which in 0usize..3, extra in 0.0..5.0f64) {
        let before = run(&c).point.unclamped;
        let mut c2 = c.clone();
        for l in &mut c2.lights {
            match &mut l.kind {
                LightKind::Point { attenuation, .. } | LightKind::Spot { attenuation, .. } => attenuation.0[which] += extra,
                LightKind::Directional { .. } => {}
            }
        }
        let after = run(&c2).point.unclamped;
        prop_assert!((after - before).max_element() <= 1e-12 * (1.0 + before.max_element()), "{before:?} → {after:?}");
    }

    #[test]
    fn widening_the_cutoff_never_darkens(c in case(), extra in 0.0..90.0f64) {
        let before = run(&c).point.unclamped;
        let mut c2 = c.clone();
        for l in &mut c2.lights {
            if let LightKind::Spot { cutoff, .. } = &mut l.kind {
                let max = if c.model == Model::OpenGl { 90.0 } else { 180.0 };
                if *cutoff <= max { *cutoff = (*cutoff + extra).min(max); }
            }
        }
        let after = run(&c2).point.unclamped;
        prop_assert!((before - after).max_element() <= 1e-12 * (1.0 + before.max_element()), "{before:?} → {after:?}");
    }

    #[test]
    fn scene_files_round_trip(c in case(), shading in 0..3usize, bg in rgb(1.0), energy in any::<bool>()) {
        let mut s = Scene {
            model: c.model,
            specular_normalisation: if energy { SpecularNormalisation::Energy } else { SpecularNormalisation::None },
            shading: scene::Shading::ALL[shading],
            two_sided: c.two_sided,
            background: bg,
            ambient: c.ia,
            material: c.material,
            lights: c.lights.clone(),
            ..Scene::default()
        };
        s.camera.eye = c.eye + DVec3::new(0.0, 0.0, 11.0);
        s.camera.local_viewer = c.local;
        let text = scene::to_toml(&s, None);
        let back = scene::parse(&text, std::path::Path::new("roundtrip.toml"), None);
        prop_assert!(back.is_ok(), "{}\n{text}", back.err().map(|e| e.to_string()).unwrap_or_default());
        prop_assert_eq!(back.ok(), Some(s));
    }
}

#[test]
fn shipped_scenes_survive_a_save_and_reload() {
    let dir = tempfile::tempdir().unwrap();
    for e in std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes")).unwrap() {
        let p = e.unwrap().path();
        let s = scene::load(&p).unwrap();
        let out = dir.path().join("saved.toml");
        scene::save_atomic(&s, &out).unwrap();
        let mut back = scene::load(&out).unwrap();
        // OBJ paths are written absolute when outside the save folder; compare canonically.
        if let (scene::Object::Obj { path: a }, scene::Object::Obj { path: b }) = (&s.object, &mut back.object) {
            assert_eq!(std::fs::canonicalize(a).unwrap(), std::fs::canonicalize(&*b).unwrap());
            *b = a.clone();
        }
        assert_eq!(back, s, "{}", p.display());
    }
}
