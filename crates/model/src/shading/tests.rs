//! Hand-computed values from the lecture's formulas and OpenGL's. Each test states the
//! arithmetic; results must match to 1e-12 (f64 rounding of a handful of operations).

use glam::DVec3;

use super::*;

const TOL: f64 = 1e-12;

fn close(a: Rgb, b: Rgb) -> bool {
    (a - b).abs().max_element() < TOL
}

fn mat(ka: f64, kd: f64, ks: f64, ke: f64, ns: f64) -> Material {
    Material {
        ambient: Rgb::splat(ka),
        diffuse: Rgb::splat(kd),
        specular: Rgb::splat(ks),
        emission: Rgb::splat(ke),
        shininess: ns,
    }
}

fn front(p: DVec3, n: DVec3) -> SurfacePoint {
    SurfacePoint {
        position: p,
        normal: n,
        facing: Facing::Front,
    }
}

fn eye_z(local: bool) -> Viewer {
    Viewer {
        eye: DVec3::new(0.0, 0.0, 5.0),
        direction: DVec3::Z,
        local,
    }
}

fn eval1(model: Model, ia: f64, lights: &[Light], m: &Material, p: SurfacePoint, v: Viewer) -> Evaluation {
    let lighting = Lighting {
        model,
        specular_normalisation: Default::default(),
        ambient: Rgb::splat(ia),
        two_sided: false,
        lights,
    };
    evaluate(&lighting, m, &p, &v)
}

fn point_light(pos: DVec3, att: [f64; 3]) -> Light {
    Light::white(LightKind::Point {
        position: pos,
        attenuation: Attenuation(att),
    })
}

fn dir_light(d: DVec3) -> Light {
    Light::white(LightKind::Directional { direction: d })
}

#[test]
fn textbook_head_on_point_light_with_attenuation() {
    // P = 0, N = z, light at (0,0,2): L = z, d = 2, N·L = 1, R = z, V = z, V·R = 1.
    // f_rad = 1/(1 + 0.5·2 + 0.25·4) = 1/3.
    // I = ke + ka·Ia + f_rad·(kd·N·L + ks·1^10) = 0.05 + 0.1·0.5 + (0.6 + 0.3)/3 = 0.4
    let e = eval1(
        Model::Textbook,
        0.5,
        &[point_light(DVec3::new(0.0, 0.0, 2.0), [1.0, 0.5, 0.25])],
        &mat(0.1, 0.6, 0.3, 0.05, 10.0),
        front(DVec3::ZERO, DVec3::Z),
        eye_z(true),
    );
    let t = &e.lights[0];
    assert!((t.f_rad - 1.0 / 3.0).abs() < TOL);
    assert_eq!(t.distance, Some(2.0));
    assert!((t.n_dot_l - 1.0).abs() < TOL && (t.spec_cos - 1.0).abs() < TOL);
    assert!(close(e.point.emission, Rgb::splat(0.05)));
    assert!(close(e.point.ambient, Rgb::splat(0.05)));
    assert!(close(t.diffuse, Rgb::splat(0.2)));
    assert!(close(t.specular, Rgb::splat(0.1)));
    assert!(close(e.point.color, Rgb::splat(0.4)));
}

#[test]
fn textbook_oblique_directional_light() {
    // direction (0,−1,−1)/√2 travels down and away, so L = (0,1,1)/√2, N·L = 1/√2.
    // R = 2(N·L)N − L = (0, −1/√2, 1/√2); V = z (infinite viewer); V·R = 1/√2.
    // diffuse = 0.8/√2 = 0.565685…, specular = 0.4·(1/√2)² = 0.2.
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let e = eval1(
        Model::Textbook,
        0.0,
        &[dir_light(DVec3::new(0.0, -1.0, -1.0))],
        &mat(0.0, 0.8, 0.4, 0.0, 2.0),
        front(DVec3::ZERO, DVec3::Z),
        eye_z(false),
    );
    let t = &e.lights[0];
    assert!((t.n_dot_l - s).abs() < TOL && (t.spec_cos - s).abs() < TOL);
    assert!((t.r_or_h - DVec3::new(0.0, -s, s)).length() < TOL);
    assert_eq!(t.distance, None);
    assert_eq!(t.f_rad, 1.0);
    assert!(close(t.diffuse, Rgb::splat(0.8 * s)));
    assert!(close(t.specular, Rgb::splat(0.2)));
    assert!(close(e.point.unclamped, Rgb::splat(0.8 * s + 0.2)));
}

#[test]
fn textbook_light_behind_gives_ambient_only() {
    // N·L = −1 ≤ 0: no diffuse and no specular, only ka·Ia = 0.3·0.5.
    let e = eval1(
        Model::Textbook,
        0.5,
        &[dir_light(DVec3::Z)],
        &mat(0.3, 0.8, 1.0, 0.0, 1.0),
        front(DVec3::ZERO, DVec3::Z),
        eye_z(true),
    );
    assert!((e.lights[0].n_dot_l + 1.0).abs() < TOL);
    assert_eq!(e.lights[0].diffuse, Rgb::ZERO);
    assert_eq!(e.lights[0].specular, Rgb::ZERO);
    assert!(close(e.point.color, Rgb::splat(0.15)));
}

#[test]
fn textbook_specular_off_when_v_dot_r_negative() {
    // L = (0,1,1)/√2, R = (0,−1,1)/√2; V = y gives V·R = −1/√2 < 0: no specular even though
    // N·L > 0. Diffuse stays 1·(1/√2).
    let e = eval1(
        Model::Textbook,
        0.0,
        &[dir_light(DVec3::new(0.0, -1.0, -1.0))],
        &mat(0.0, 1.0, 1.0, 0.0, 1.0),
        front(DVec3::ZERO, DVec3::Z),
        Viewer {
            eye: DVec3::Y,
            direction: DVec3::Y,
            local: false,
        },
    );
    let t = &e.lights[0];
    assert!(t.spec_cos < 0.0);
    assert_eq!(t.specular, Rgb::ZERO);
    assert!(close(t.diffuse, Rgb::splat(std::f64::consts::FRAC_1_SQRT_2)));
}

#[test]
fn textbook_shininess_zero_is_one_inside_the_lobe() {
    // ns = 0: (V·R)^0 = 1 where V·R > 0 and N·L > 0, so specular = ks·Il = 0.25.
    let e = eval1(
        Model::Textbook,
        0.0,
        &[dir_light(-DVec3::Z)],
        &mat(0.0, 0.0, 0.25, 0.0, 0.0),
        front(DVec3::ZERO, DVec3::Z),
        eye_z(true),
    );
    assert!(close(e.lights[0].specular, Rgb::splat(0.25)));
}

#[test]
fn spotlight_inside_outside_and_on_the_edge() {
    // Spot at (0,0,2) pointing −z, cutoff 30°, al = 2. At P = (0.5,0,0) the ray light→P is
    // (0.5,0,−2)/√4.25, cos φ = 2/√4.25 = 0.970143 (φ = 14.04° ≤ 30°), f_ang = 4/4.25;
    // L = (−0.5,0,2)/√4.25 so N·L = 2/√4.25; diffuse = f_ang·N·L = (4/4.25)·(2/√4.25).
    let spot = |cutoff: f64| {
        Light::white(LightKind::Spot {
            position: DVec3::new(0.0, 0.0, 2.0),
            direction: -DVec3::Z,
            cutoff,
            exponent: 2.0,
            attenuation: Attenuation::default(),
        })
    };
    let m = mat(0.0, 1.0, 0.0, 0.0, 1.0);
    let e = eval1(
        Model::Textbook,
        0.0,
        &[spot(30.0)],
        &m,
        front(DVec3::new(0.5, 0.0, 0.0), DVec3::Z),
        eye_z(true),
    );
    let t = &e.lights[0];
    let r = 4.25f64.sqrt();
    assert!((t.spot_cos.unwrap() - 2.0 / r).abs() < TOL);
    assert!((t.f_ang - 4.0 / 4.25).abs() < TOL);
    assert!(close(t.diffuse, Rgb::splat(4.0 / 4.25 * 2.0 / r)));
    // P = (2,0,0): φ = 45° > 30°: nothing.
    let e = eval1(
        Model::Textbook,
        0.0,
        &[spot(30.0)],
        &m,
        front(DVec3::new(2.0, 0.0, 0.0), DVec3::Z),
        eye_z(true),
    );
    assert_eq!(e.lights[0].f_ang, 0.0);
    assert_eq!(e.point.color, Rgb::ZERO);
    // On the edge: with cutoff = φ exactly (computed the same way) the point is lit.
    let phi = (2.0 / r).acos().to_degrees();
    let v = 1.0 - 2.0 / r;
    let f = spot_factor(Model::Textbook, v, phi + 1e-9, 2.0);
    assert!((f - 4.0 / 4.25).abs() < 1e-9);
    assert_eq!(spot_factor(Model::Textbook, v, phi - 1e-6, 2.0), 0.0);
}

#[test]
fn rgb_channels_are_independent() {
    // kd = (1, 0.5, 0), Il = (0.5, 1, 1), N·L = 1 → diffuse = (0.5, 0.5, 0).
    let mut l = dir_light(-DVec3::Z);
    l.diffuse = Rgb::new(0.5, 1.0, 1.0);
    let m = Material {
        diffuse: Rgb::new(1.0, 0.5, 0.0),
        ..mat(0.0, 0.0, 0.0, 0.0, 1.0)
    };
    let e = eval1(
        Model::Textbook,
        0.0,
        &[l],
        &m,
        front(DVec3::ZERO, DVec3::Z),
        eye_z(true),
    );
    assert!(close(e.point.color, Rgb::new(0.5, 0.5, 0.0)));
}

#[test]
fn several_lights_sum_and_disabled_lights_do_not_count() {
    // Two head-on directional lights with kd = 0.3: 0.3 + 0.3 = 0.6; a third, disabled, adds 0.
    let mut off = dir_light(-DVec3::Z);
    off.enabled = false;
    let lights = [dir_light(-DVec3::Z), dir_light(-DVec3::Z), off];
    let e = eval1(
        Model::Textbook,
        0.0,
        &lights,
        &mat(0.0, 0.3, 0.0, 0.0, 1.0),
        front(DVec3::ZERO, DVec3::Z),
        eye_z(true),
    );
    assert_eq!(e.lights.len(), 2);
    assert!(close(e.point.color, Rgb::splat(0.6)));
}

#[test]
fn opengl_blinn_half_vector_and_light_ambient() {
    // L = (0,1,1)/√2, V = z (infinite viewer): H = normalize(L + V) = (0, sin 22.5°, cos 22.5°),
    // N·H = cos 22.5° = 0.9238795…, (N·H)² = (1 + cos 45°)/2 = 0.8535534….
    // I = Ka·Ia + Ka·La + Kd·(N·L) + Ks·(N·H)^2
    //   = 0.2·0.2 + 0.2·0.1 + 0.4/√2 + 0.5·0.8535534 = 0.7696198…
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let mut l = dir_light(DVec3::new(0.0, -1.0, -1.0));
    l.ambient = Rgb::splat(0.1);
    let e = eval1(
        Model::OpenGl,
        0.2,
        &[l],
        &mat(0.2, 0.4, 0.5, 0.0, 2.0),
        front(DVec3::ZERO, DVec3::Z),
        eye_z(false),
    );
    let t = &e.lights[0];
    let c225 = (22.5f64).to_radians().cos();
    assert!((t.spec_cos - c225).abs() < TOL);
    assert!(close(t.ambient, Rgb::splat(0.02)));
    assert!(close(t.specular, Rgb::splat(0.5 * (1.0 + s) / 2.0)));
    assert!(close(
        e.point.color,
        Rgb::splat(0.04 + 0.02 + 0.4 * s + 0.5 * (1.0 + s) / 2.0)
    ));
}

#[test]
fn opengl_local_viewer_changes_h() {
    // Local viewer: V = normalize(eye − P). With eye (0,0,5), P = (5,0,0): V = (−1,0,1)/√2.
    // Light head-on (L = z): H = normalize(V + L) = normalize(−1/√2, 0, 1 + 1/√2).
    let e = eval1(
        Model::OpenGl,
        0.0,
        &[dir_light(-DVec3::Z)],
        &mat(0.0, 0.0, 1.0, 0.0, 1.0),
        front(DVec3::new(5.0, 0.0, 0.0), DVec3::Z),
        eye_z(true),
    );
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let h = DVec3::new(-s, 0.0, 1.0 + s).normalize();
    assert!((e.lights[0].r_or_h - h).length() < TOL);
    assert!(close(e.lights[0].specular, Rgb::splat(h.z)));
}

#[test]
fn opengl_outside_the_cone_contributes_nothing_not_even_ambient() {
    let mut l = Light::white(LightKind::Spot {
        position: DVec3::new(0.0, 0.0, 2.0),
        direction: -DVec3::Z,
        cutoff: 10.0,
        exponent: 0.0,
        attenuation: Attenuation::default(),
    });
    l.ambient = Rgb::splat(0.5);
    let m = mat(1.0, 1.0, 1.0, 0.0, 1.0);
    let e = eval1(
        Model::OpenGl,
        0.0,
        &[l],
        &m,
        front(DVec3::new(3.0, 0.0, 0.0), DVec3::Z),
        eye_z(false),
    );
    assert_eq!(e.lights[0].f_ang, 0.0);
    assert_eq!(e.point.unclamped, Rgb::ZERO);
    // Inside (on the axis) with exponent 0 the factor is 1 and the light's ambient shows.
    let e = eval1(Model::OpenGl, 0.0, &[l], &m, front(DVec3::ZERO, DVec3::Z), eye_z(false));
    assert_eq!(e.lights[0].f_ang, 1.0);
    assert!(close(e.lights[0].ambient, Rgb::splat(0.5)));
    // Cutoff 180 means no spotlight: factor 1 whatever the angle.
    assert_eq!(spot_factor(Model::OpenGl, 2.0, 180.0, 128.0), 1.0);
}

#[test]
fn opengl_defaults() {
    // OpenGL 1.x: Ka 0.2, Kd 0.8, Ks 0, Ke 0, shininess 0; global ambient 0.2 → Ka·Ia = 0.04.
    let m = Material::default();
    assert_eq!(m.ambient, Rgb::splat(0.2));
    assert_eq!(m.diffuse, Rgb::splat(0.8));
    assert_eq!(m.specular, Rgb::ZERO);
    assert_eq!(m.emission, Rgb::ZERO);
    assert_eq!(m.shininess, 0.0);
    assert_eq!(Attenuation::default().0, [1.0, 0.0, 0.0]);
    // Default light 0 (directional along −z, i.e. position (0,0,1,0)) head-on: 0.04 + 0.8 = 0.84;
    // specular with shininess 0 would be Ks·1 = 0 since Ks = 0.
    let e = eval1(
        Model::OpenGl,
        0.2,
        &[dir_light(-DVec3::Z)],
        &m,
        front(DVec3::ZERO, DVec3::Z),
        eye_z(false),
    );
    assert!(close(e.point.color, Rgb::splat(0.84)));
}

#[test]
fn opengl_shininess_zero_and_clamp() {
    // s = 0 and N·H > 0: (N·H)^0 = 1, so specular = Ks·Ls = 1; total 0.04+0.8+1 clamps to 1.
    let m = Material {
        specular: Rgb::ONE,
        ..Material::default()
    };
    let e = eval1(
        Model::OpenGl,
        0.2,
        &[dir_light(DVec3::new(0.0, -1.0, -1.0))],
        &m,
        front(DVec3::ZERO, DVec3::Z),
        eye_z(false),
    );
    assert!(close(e.lights[0].specular, Rgb::ONE));
    assert!(e.point.unclamped.x > 1.0);
    assert_eq!(e.point.color, Rgb::ONE);
}

#[test]
fn two_sided_flips_the_normal_of_back_faces() {
    // Light at +z, back face with N = −z: one-sided N·L = −1 (dark); two-sided uses N = +z.
    let lights = [dir_light(-DVec3::Z)];
    let m = mat(0.0, 0.5, 0.0, 0.0, 1.0);
    let p = SurfacePoint {
        position: DVec3::ZERO,
        normal: -DVec3::Z,
        facing: Facing::Back,
    };
    for (two_sided, expect) in [(false, 0.0), (true, 0.5)] {
        let lighting = Lighting {
            model: Model::OpenGl,
            specular_normalisation: Default::default(),
            ambient: Rgb::ZERO,
            two_sided,
            lights: &lights,
        };
        let e = evaluate(&lighting, &m, &p, &eye_z(false));
        assert!(close(e.point.color, Rgb::splat(expect)), "two_sided {two_sided}");
    }
}

#[test]
fn degenerate_input_has_finite_documented_answers() {
    let m = mat(0.1, 0.8, 1.0, 0.05, 0.0);
    // Zero normal: N = 0, so only ke + ka·Ia = 0.05 + 0.1·1.
    let e = eval1(
        Model::Textbook,
        1.0,
        &[dir_light(-DVec3::Z)],
        &m,
        front(DVec3::ZERO, DVec3::ZERO),
        eye_z(true),
    );
    assert!(close(e.point.color, Rgb::splat(0.15)));
    // Light exactly at the point with all-zero attenuation: L = 0, N·L = 0, f_rad floored.
    for model in [Model::Textbook, Model::OpenGl] {
        let e = eval1(
            model,
            1.0,
            &[point_light(DVec3::ZERO, [0.0, 0.0, 0.0])],
            &m,
            front(DVec3::ZERO, DVec3::Z),
            eye_z(true),
        );
        let t = &e.lights[0];
        assert_eq!(t.l, DVec3::ZERO);
        assert_eq!(t.f_rad, 1e12);
        assert!(e.point.unclamped.is_finite());
        assert!(close(e.point.color, Rgb::splat(0.15)));
    }
    // Eye at the point with a local viewer: V = 0, no specular, still finite.
    let e = eval1(
        Model::Textbook,
        0.0,
        &[dir_light(-DVec3::Z)],
        &m,
        front(DVec3::new(0.0, 0.0, 5.0), DVec3::Z),
        eye_z(true),
    );
    assert!(e.point.unclamped.is_finite());
}

#[test]
fn huge_exponent_stays_accurate() {
    // V·R = cos(1e-4 rad); ns = 1e8: cos^ns φ = exp(ns·ln cos φ) ≈ exp(−ns·φ²/2) = exp(−0.5).
    let phi: f64 = 1e-4;
    let l = DVec3::new(phi.sin(), 0.0, phi.cos()); // R = (−sin φ, 0, cos φ) with N = z
    let light = dir_light(-l);
    let m = mat(0.0, 0.0, 1.0, 0.0, 1e8);
    let e = eval1(
        Model::Textbook,
        0.0,
        &[light],
        &m,
        front(DVec3::ZERO, DVec3::Z),
        Viewer {
            eye: DVec3::Z,
            direction: DVec3::Z,
            local: false,
        },
    );
    // Reference without cancellation: cos φ − 1 = −2 sin²(φ/2).
    let exact = (1e8 * (-2.0 * (phi / 2.0).sin().powi(2)).ln_1p()).exp();
    assert!(
        (e.lights[0].specular.x - exact).abs() < 1e-9,
        "{} vs {exact}",
        e.lights[0].specular.x
    );
    assert!((exact - (-0.5f64).exp()).abs() < 1e-6);
}
