//! Factor maps (`cpu::factor_map`): one factor of one light at every covered pixel.
//! * The square plane seen from straight above, lit by a light 2 above its centre: at every
//!   pixel the factors equal their closed forms at the pixel's point P = (x, 0, z), within
//!   1e-9 (the rasterizer's and the ray pick's barycentrics agree to that):
//!   N·L = 2/√(x² + z² + 4), d = √(x² + z² + 4), f_rad = 1/(a0 + a1·d + a2·d²), and at the
//!   centre pixel N·L = V·R = 1 and d = 2.
//! * A spotlight pointing straight down with a 30° cone and al = 2: φ = acos(2/d) and
//!   f_ang = cos² φ = 4/d² inside the cone (r = √(x² + z²) ≤ 2·tan 30° ≈ 1.1547); outside it
//!   f_ang is undefined (`OutsideCone`), not 0, while φ is still the angle.
//! * A directional light has no d or f_rad, a point light no φ or f_ang (`Undefined`).
//! * OpenGL's N·H from an infinite viewer along +y: H = normalize(L + y).
//! * On the shipped scenes every factor at a grid of pixels is the inspector's (the readout's
//!   evaluation at the picked point) within 1e-9.

use glam::DVec3;
use lightlab::cpu::{Factor, FactorMap, FactorValue, Undefined, factor_map};
use lightlab::mesh::{self, Mesh};
use lightlab::readout::{self, NumberFormat};
use lightlab::scene::{Object, Scene, Shape};
use lightlab::shading::{Attenuation, Light, LightKind, Model};

/// Pixels a side: odd, so that the centre pixel's centre is on the view axis.
const SIZE: u32 = 65;
const CENTRE: u32 = SIZE / 2;
/// The attenuation of the point and spot lights.
const ATT: [f64; 3] = [1.0, 0.35, 0.44];
/// Positions agree within this between the rasterizer and the ray pick, and so do the factors.
const TOL: f64 = 1e-9;

/// The plane (side 2, in the xz plane, normal +y) seen from 3 above its centre, lit by `light`.
fn plane_under(light: LightKind) -> Scene {
    let mut s = Scene {
        object: Object::Shape {
            shape: Shape::Plane,
            detail: 4,
        },
        lights: vec![Light::white(light)],
        ..Scene::default()
    };
    s.camera.eye = DVec3::new(0.0, 3.0, 0.0);
    s.camera.target = DVec3::ZERO;
    s.camera.up = DVec3::NEG_Z;
    s
}

fn point_above() -> LightKind {
    LightKind::Point {
        position: DVec3::new(0.0, 2.0, 0.0),
        attenuation: Attenuation(ATT),
    }
}

fn spot_above(cutoff: f64, exponent: f64) -> LightKind {
    LightKind::Spot {
        position: DVec3::new(0.0, 2.0, 0.0),
        direction: DVec3::NEG_Y,
        cutoff,
        exponent,
        attenuation: Attenuation(ATT),
    }
}

fn map(s: &Scene, m: &Mesh, factor: Factor) -> FactorMap {
    factor_map(s, m, SIZE, SIZE, 0, factor).expect("light 0 exists")
}

fn defined(v: Option<FactorValue>) -> f64 {
    match v {
        Some(FactorValue::Defined(x)) => x,
        other => panic!("expected a value, got {other:?}"),
    }
}

/// Every covered pixel with its point on the plane (the ray pick's).
fn covered_points(s: &Scene, m: &Mesh) -> Vec<(u32, u32, DVec3)> {
    let mut out = Vec::new();
    for y in 0..SIZE {
        for x in 0..SIZE {
            if let Some(p) = readout::pick(s, m, SIZE, SIZE, x, y) {
                out.push((x, y, p.position));
            }
        }
    }
    out
}

#[test]
fn a_light_above_the_plane_gives_the_closed_forms_at_every_pixel() {
    let s = plane_under(point_above());
    let m = mesh::build(&s.object).unwrap();
    let (n_dot_l, d, f_rad, spec) = (
        map(&s, &m, Factor::NDotL),
        map(&s, &m, Factor::Distance),
        map(&s, &m, Factor::FRad),
        map(&s, &m, Factor::SpecCos),
    );
    // The centre: P = 0, L = V = R = +y.
    assert!((defined(n_dot_l.at(CENTRE, CENTRE)) - 1.0).abs() < TOL);
    assert!((defined(spec.at(CENTRE, CENTRE)) - 1.0).abs() < TOL);
    assert!((defined(d.at(CENTRE, CENTRE)) - 2.0).abs() < TOL);
    let f2 = 1.0 / (1.0 + 0.35 * 2.0 + 0.44 * 4.0);
    assert!((defined(f_rad.at(CENTRE, CENTRE)) - f2).abs() < TOL);
    let points = covered_points(&s, &m);
    assert!(points.len() > 3000, "only {} covered pixels", points.len());
    for (x, y, p) in points {
        let dist = (p.x * p.x + p.z * p.z + 4.0).sqrt();
        let want = [
            (&n_dot_l, 2.0 / dist),
            (&d, dist),
            (&f_rad, 1.0 / (ATT[0] + ATT[1] * dist + ATT[2] * dist * dist)),
        ];
        for (map, w) in want {
            let got = defined(map.at(x, y));
            assert!((got - w).abs() < TOL, "{:?} at ({x}, {y}): {got} ≠ {w}", map.factor);
        }
    }
    // Background pixels are None: the plane does not reach the image's corners.
    assert_eq!(n_dot_l.at(0, 0), None);
    assert_eq!(n_dot_l.at(SIZE, 0), None, "outside the image");
}

#[test]
fn a_spotlight_gives_phi_and_cos_power_inside_its_cone_and_nothing_outside() {
    let s = plane_under(spot_above(30.0, 2.0));
    let m = mesh::build(&s.object).unwrap();
    let (phi, f_ang) = (map(&s, &m, Factor::SpotAngle), map(&s, &m, Factor::FAng));
    assert!(defined(phi.at(CENTRE, CENTRE)).abs() < 1e-6, "φ at the centre");
    assert!((defined(f_ang.at(CENTRE, CENTRE)) - 1.0).abs() < TOL);
    let edge = 2.0 * 30f64.to_radians().tan();
    let (mut inside, mut outside) = (0, 0);
    for (x, y, p) in covered_points(&s, &m) {
        let r = (p.x * p.x + p.z * p.z).sqrt();
        let dist = (r * r + 4.0).sqrt();
        // acos loses precision where cos φ ≈ 1: within 1e-6° away from the axis.
        let want_phi = (2.0 / dist).acos().to_degrees();
        let got_phi = defined(phi.at(x, y));
        assert!(
            (got_phi - want_phi).abs() < 1e-6,
            "φ at ({x}, {y}): {got_phi} ≠ {want_phi}"
        );
        if r < edge - 1e-6 {
            let got = defined(f_ang.at(x, y));
            assert!((got - 4.0 / (dist * dist)).abs() < TOL, "f_ang at ({x}, {y}): {got}");
            inside += 1;
        } else if r > edge + 1e-6 {
            assert_eq!(
                f_ang.at(x, y),
                Some(FactorValue::Undefined(Undefined::OutsideCone)),
                "({x}, {y}) r = {r}"
            );
            outside += 1;
        }
    }
    assert!(inside > 2000 && outside > 200, "{inside} inside, {outside} outside");
    assert!(
        f_ang
            .undefined_counts()
            .iter()
            .any(|(u, n)| *u == Undefined::OutsideCone && *n >= outside)
    );
    let (lo, hi) = f_ang.range().expect("values inside");
    assert!(
        lo >= 0.75 - 1e-9 && (hi - 1.0).abs() < TOL,
        "cos² φ over [0, 30°]: {lo}..{hi}"
    );
}

#[test]
fn factors_that_a_light_does_not_have_are_undefined_not_zero() {
    let dir = plane_under(LightKind::Directional {
        direction: DVec3::new(0.0, -1.0, -1.0),
    });
    let m = mesh::build(&dir.object).unwrap();
    for (factor, why) in [
        (Factor::Distance, Undefined::Directional),
        (Factor::FRad, Undefined::Directional),
        (Factor::SpotAngle, Undefined::NotSpot),
        (Factor::FAng, Undefined::NotSpot),
    ] {
        let mp = map(&dir, &m, factor);
        assert_eq!(mp.at(CENTRE, CENTRE), Some(FactorValue::Undefined(why)), "{factor:?}");
        assert_eq!(mp.range(), None, "{factor:?} has no value anywhere");
    }
    // L = normalize(0, 1, 1): N·L = cos 45° everywhere on the plane.
    let n_dot_l = map(&dir, &m, Factor::NDotL);
    let (lo, hi) = n_dot_l.range().unwrap();
    let c = 0.5f64.sqrt();
    assert!((lo - c).abs() < 1e-12 && (hi - c).abs() < 1e-12, "{lo}..{hi}");
    let point = plane_under(point_above());
    for factor in [Factor::SpotAngle, Factor::FAng] {
        assert_eq!(
            map(&point, &m, factor).at(CENTRE, CENTRE),
            Some(FactorValue::Undefined(Undefined::NotSpot))
        );
    }
    assert_eq!(factor_map(&point, &m, SIZE, SIZE, 1, Factor::NDotL), None, "no light 1");
}

#[test]
fn a_switched_off_light_is_mapped_as_if_it_were_on() {
    let mut s = plane_under(point_above());
    let m = mesh::build(&s.object).unwrap();
    let on = map(&s, &m, Factor::Distance);
    s.lights[0].enabled = false;
    assert_eq!(map(&s, &m, Factor::Distance), on);
}

#[test]
fn opengl_maps_n_dot_h_with_the_half_vector() {
    let mut s = plane_under(point_above());
    s.model = Model::OpenGl;
    s.camera.local_viewer = false;
    let m = mesh::build(&s.object).unwrap();
    let nh = map(&s, &m, Factor::SpecCos);
    for (x, y, p) in covered_points(&s, &m) {
        let l = (DVec3::new(0.0, 2.0, 0.0) - p).normalize();
        let h = (l + DVec3::Y).normalize();
        let got = defined(nh.at(x, y));
        assert!((got - h.y).abs() < TOL, "N·H at ({x}, {y}): {got} ≠ {}", h.y);
    }
    assert_eq!(Factor::SpecCos.name(Model::OpenGl), "N·H");
    assert_eq!(Factor::SpecCos.name(Model::Textbook), "V·R");
}

/// The factor in the readout's terms of light `k` (what the inspector shows), or `None` where
/// the map says it is undefined.
fn readout_factor(t: &lightlab::shading::LightTerms, factor: Factor) -> f64 {
    match factor {
        Factor::NDotL => t.n_dot_l,
        Factor::SpecCos => t.spec_cos,
        Factor::SpotAngle => t.spot_cos.expect("a spot").acos().to_degrees(),
        Factor::Distance => t.distance.expect("a position"),
        Factor::FRad => t.f_rad,
        Factor::FAng => t.f_ang,
    }
}

#[test]
fn every_factor_is_the_inspectors_at_the_same_pixel() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes");
    let mut checked = 0;
    for name in ["spotlight-attenuation", "three-lights", "nate-lightmaterial"] {
        let s = lightlab::scene::load(&dir.join(format!("{name}.toml"))).unwrap();
        let m = mesh::build(&s.object).unwrap();
        let size = 48;
        for k in 0..s.lights.len() {
            for factor in Factor::ALL {
                let mp = factor_map(&s, &m, size, size, k, factor).unwrap();
                for y in (0..size).step_by(5) {
                    for x in (0..size).step_by(5) {
                        let Some(pin) = readout::pick(&s, &m, size, size, x, y) else {
                            continue;
                        };
                        // The CPU rasterizer and the pick agree on which side is seen.
                        let r = readout::readout(&s, &pin, NumberFormat::default());
                        let Some(t) = r.evaluation.lights.iter().find(|t| t.index == k) else {
                            continue;
                        };
                        match mp.at(x, y) {
                            Some(FactorValue::Defined(v)) => {
                                let w = readout_factor(t, factor);
                                let tol = if factor == Factor::SpotAngle { 1e-6 } else { TOL };
                                assert!((v - w).abs() < tol, "{name} light {k} {factor:?} ({x}, {y}): {v} ≠ {w}");
                                checked += 1;
                            }
                            Some(FactorValue::Undefined(Undefined::OutsideCone)) => assert_eq!(t.f_ang, 0.0),
                            Some(FactorValue::Undefined(_)) => {}
                            None => panic!("{name} ({x}, {y}): the pick hits, the map has background"),
                        }
                    }
                }
            }
        }
    }
    assert!(checked > 800, "only {checked} values checked");
}
