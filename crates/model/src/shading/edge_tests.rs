//! The model's degenerate edges, each with its hand-computed answer: the undefined half
//! vector, spot factors for huge exponents and tiny cutoffs, the 90° and 180° cutoffs.

use glam::DVec3;

use super::*;

fn eval_at(model: Model, lights: &[Light], m: &Material, p: DVec3, n: DVec3, viewer: Viewer) -> Evaluation {
    let lighting = Lighting {
        model,
        specular_normalisation: Default::default(),
        ambient: Rgb::ZERO,
        two_sided: false,
        lights,
    };
    let point = SurfacePoint {
        position: p,
        normal: n,
        facing: Facing::Front,
    };
    evaluate(&lighting, m, &point, &viewer)
}

fn shiny(ns: f64) -> Material {
    Material {
        ambient: Rgb::ONE,
        diffuse: Rgb::splat(0.5),
        specular: Rgb::ONE,
        emission: Rgb::ZERO,
        shininess: ns,
    }
}

fn spot(position: DVec3, direction: DVec3, cutoff: f64, exponent: f64) -> Light {
    Light {
        ambient: Rgb::ONE,
        ..Light::white(LightKind::Spot {
            position,
            direction,
            cutoff,
            exponent,
            attenuation: Attenuation::default(),
        })
    }
}

/// cos^e φ of the angle between `a` and `b`, from the angle itself (atan2 of |a×b| and a·b,
/// accurate for every angle): exp(e·ln_1p(−2 sin²(φ/2))).
fn exact_cos_pow(a: DVec3, b: DVec3, e: f64) -> f64 {
    let phi = a.cross(b).length().atan2(a.dot(b));
    let s = (0.5 * phi).sin();
    (e * (-2.0 * s * s).ln_1p()).exp()
}

#[test]
fn no_half_vector_no_specular() {
    // Eye (0, −3, 1), infinite viewer, a directional light shining along (0, −3, 1): L = −V
    // exactly, L + V = 0, so H is undefined. N = y, N·L = 3/√10: diffuse 0.5·3/√10, and no
    // specular (an H of zero must not give 0.5^1 = 0.5).
    let eye = DVec3::new(0.0, -3.0, 1.0);
    let viewer = Viewer {
        eye,
        direction: eye,
        local: false,
    };
    let light = Light::white(LightKind::Directional { direction: eye });
    for ns in [0.0, 1.0, 128.0] {
        let e = eval_at(Model::OpenGl, &[light], &shiny(ns), DVec3::ZERO, DVec3::Y, viewer);
        let t = &e.lights[0];
        assert_eq!(t.specular, Rgb::ZERO, "ns {ns}");
        assert_eq!(t.spec_cos, 0.0);
        assert!((t.diffuse.x - 0.5 * 3.0 / 10f64.sqrt()).abs() < 1e-15);
    }
    // Nearly cancelling (|L + V| = 1e-9, rounding noise in f32): no specular either; at
    // |L + V| = 1e-3 the half vector is defined and N·H is its own.
    for (gap, lit) in [(1e-9, false), (1e-3, true)] {
        let l = DVec3::new(0.0, 3.0, -1.0).normalize();
        let v = -(l + DVec3::new(gap, 0.0, 0.0)).normalize();
        let viewer = Viewer {
            eye: v * 3.0,
            direction: v,
            local: false,
        };
        let light = Light::white(LightKind::Directional { direction: -l });
        let e = eval_at(Model::OpenGl, &[light], &shiny(1.0), DVec3::ZERO, DVec3::Y, viewer);
        let t = &e.lights[0];
        let h = (t.l + v).normalize();
        if lit {
            assert!((t.specular.x - h.y).abs() < 1e-9, "{} vs {}", t.specular.x, h.y);
        } else {
            assert_eq!(t.specular, Rgb::ZERO);
        }
    }
}

#[test]
fn textbook_eye_at_the_point_has_no_specular() {
    // Local viewer with the eye at the point: V = 0, no specular term (not 0.5^ns).
    let viewer = Viewer {
        eye: DVec3::ZERO,
        direction: DVec3::Z,
        local: true,
    };
    let light = Light::white(LightKind::Directional { direction: -DVec3::Z });
    let e = eval_at(Model::Textbook, &[light], &shiny(1.0), DVec3::ZERO, DVec3::Z, viewer);
    assert_eq!(e.point.view, DVec3::ZERO);
    assert_eq!(e.lights[0].specular, Rgb::ZERO);
    assert_eq!(e.lights[0].diffuse, Rgb::splat(0.5));
}

#[test]
fn spot_factor_stays_exact_for_huge_exponents() {
    // A textbook spot 1 above the plane z = 0 pointing down; a point at angle φ off the axis
    // (x = tan φ). With al·φ²/2 = 1/2 the factor is e^{-1/2} = 0.606531 whatever al is, as long
    // as φ is resolved: for al = 1e20, φ = 1e-10 and cos φ = 1 − 5e-21 rounds to 1 in f64.
    let viewer = Viewer {
        eye: DVec3::new(0.0, 0.0, 5.0),
        direction: DVec3::Z,
        local: false,
    };
    for al in [1e6, 1e12, 1e20, 1e30] {
        let phi = 1.0 / f64::sqrt(al);
        let p = DVec3::new(phi.tan(), 0.0, 0.0);
        let light = spot(DVec3::Z, -DVec3::Z, 10.0, al);
        let e = eval_at(Model::Textbook, &[light], &shiny(0.0), p, DVec3::Z, viewer);
        let want = exact_cos_pow(p - DVec3::Z, -DVec3::Z, al);
        assert!((want - (-0.5f64).exp()).abs() < 1e-6, "reference {want}");
        let f = e.lights[0].f_ang;
        assert!((f - want).abs() < 1e-6, "al {al}: f_ang {f}, want {want}");
    }
    // The example of the issue: spot at (0.05, 20, 0.03) along (0.01, −1, 0.02), cutoff 10°,
    // exponent 1e6, at points near where the axis meets the plane y = 0.
    let (pos, axis) = (DVec3::new(0.05, 20.0, 0.03), DVec3::new(0.01, -1.0, 0.02));
    let hit = pos + axis * (20.0 / 1.0);
    for k in 0..20 {
        let p = hit + DVec3::new(0.002 * k as f64, 0.0, -0.001 * k as f64);
        let e = eval_at(
            Model::Textbook,
            &[spot(pos, axis, 10.0, 1e6)],
            &shiny(0.0),
            p,
            DVec3::Y,
            viewer,
        );
        let want = exact_cos_pow(p - pos, axis.normalize(), 1e6);
        assert!(
            (e.lights[0].f_ang - want).abs() < 1e-9,
            "k {k}: {} vs {want}",
            e.lights[0].f_ang
        );
    }
}

#[test]
fn tiny_cutoffs_light_only_their_cone() {
    // Spot 1 above the plane pointing down; a point at angle φ = k·θ off the axis is inside
    // for k < 1, outside for k > 1, down to θ = 1e-6°.
    let viewer = Viewer {
        eye: DVec3::new(0.0, 0.0, 5.0),
        direction: DVec3::Z,
        local: false,
    };
    for model in [Model::Textbook, Model::OpenGl] {
        for cutoff in [1e-6f64, 1e-4, 1e-3, 0.014, 1.0] {
            let theta = cutoff.to_radians();
            for (k, inside) in [
                (0.0f64, true),
                (0.7, true),
                (0.95, true),
                (1.05, false),
                (1.5, false),
                (3.0, false),
            ] {
                let p = DVec3::new((k * theta).tan(), 0.0, 0.0);
                let light = spot(DVec3::Z, -DVec3::Z, cutoff, 0.0);
                let e = eval_at(model, &[light], &shiny(0.0), p, DVec3::Z, viewer);
                let want = if inside { 1.0 } else { 0.0 };
                assert_eq!(e.lights[0].f_ang, want, "{model:?} cutoff {cutoff}° at {k}·θ");
            }
        }
    }
}

#[test]
fn cutoff_90_edge_is_inside() {
    // OpenGL spot at the origin pointing down, cutoff 90, exponent 0, light ambient 1: a point
    // in the light's own plane (y = 0) is on the edge, so inside: f_ang = 1 and the light's
    // ambient Ka·La = 1 shows (comparing cos 90° = 6e-17 with cos φ = 0 would put it outside).
    let viewer = Viewer {
        eye: DVec3::new(0.0, 3.0, 3.0),
        direction: DVec3::new(0.0, 1.0, 1.0).normalize(),
        local: false,
    };
    let light = spot(DVec3::ZERO, -DVec3::Y, 90.0, 0.0);
    for model in [Model::OpenGl, Model::Textbook] {
        for p in [
            DVec3::X,
            DVec3::new(-0.3, 0.0, 0.7),
            DVec3::new(1e-20, 0.0, 1e20),
            DVec3::new(0.1, 0.0, -0.2),
        ] {
            let e = eval_at(model, &[light], &shiny(0.0), p, DVec3::Y, viewer);
            assert_eq!(e.lights[0].f_ang, 1.0, "{model:?} at {p}");
            if model == Model::OpenGl {
                assert_eq!(e.lights[0].ambient, Rgb::ONE);
            }
        }
        // The light at the point: L = 0, cos φ = 0, so on the edge of a 90° cone too.
        let e = eval_at(model, &[light], &shiny(0.0), DVec3::ZERO, DVec3::Y, viewer);
        assert_eq!(e.lights[0].f_ang, 1.0, "{model:?} light at the point");
    }
}

#[test]
fn textbook_cutoff_180_lights_the_backward_axis() {
    // Textbook spot, cutoff 180, exponent 0: every direction is inside, the backward axis
    // too, where the f64 dot product of the anti-parallel unit vectors can round below −1.
    let viewer = Viewer {
        eye: DVec3::new(0.0, 0.0, 5.0),
        direction: DVec3::Z,
        local: false,
    };
    let light = spot(DVec3::ZERO, DVec3::ONE, 180.0, 0.0);
    let e = eval_at(Model::Textbook, &[light], &shiny(0.0), -DVec3::ONE, DVec3::Z, viewer);
    assert_eq!(e.lights[0].f_ang, 1.0, "the issue's example");
    let mut below = 0;
    for i in 0..200 {
        // Directions spread over the sphere (a golden-angle spiral).
        let z = 1.0 - (i as f64 + 0.5) / 100.0;
        let a = i as f64 * 2.399963229728653;
        let d = DVec3::new((1.0 - z * z).sqrt() * a.cos(), (1.0 - z * z).sqrt() * a.sin(), z);
        let light = spot(DVec3::ZERO, d, 180.0, 0.0);
        let p = -d * 1.7;
        below += ((-safe_normalize(-p)).dot(safe_normalize(d)) < -1.0) as usize;
        let e = eval_at(Model::Textbook, &[light], &shiny(0.0), p, DVec3::Z, viewer);
        assert_eq!(e.lights[0].f_ang, 1.0, "direction {d}");
        // al > 0 behind the light: 0.
        let light = spot(DVec3::ZERO, d, 180.0, 2.0);
        assert_eq!(
            eval_at(Model::Textbook, &[light], &shiny(0.0), p, DVec3::Z, viewer).lights[0].f_ang,
            0.0
        );
    }
    assert!(below > 0, "no direction exercised a dot product below −1");
}

#[test]
fn opengl_shininess_0_lights_where_n_dot_h_is_negative() {
    // OpenGL's specular is (max(N·H, 0))^s; with s = 0 that is 0^0 = 1 wherever N·L > 0, also
    // where N·H ≤ 0 (the eye far below the surface): Ks·Ls = 1 (Mesa gives it too), not 0.
    // N = z, L = (1, 0, 0.2)/|.|, V = (−1, 0, −0.9)/|.|: N·L > 0, N·H < 0.
    let l = DVec3::new(1.0, 0.0, 0.2).normalize();
    let v = DVec3::new(-1.0, 0.0, -0.9).normalize();
    let viewer = Viewer {
        eye: v * 3.0,
        direction: v,
        local: false,
    };
    let light = Light::white(LightKind::Directional { direction: -l });
    let e = eval_at(Model::OpenGl, &[light], &shiny(0.0), DVec3::ZERO, DVec3::Z, viewer);
    assert!(e.lights[0].spec_cos < 0.0);
    assert_eq!(e.lights[0].specular, Rgb::ONE);
}

/// `length_and_unit` is the separate length (`m·|v/m|`, overflow-free) and `safe_normalize`
/// bit for bit, on ordinary, tiny, huge, zero and non-finite vectors: the renderers' images
/// do not change by a bit when they share the work.
#[test]
fn length_and_unit_is_the_length_and_the_unit_vector_bit_for_bit() {
    use super::eval::length_and_unit;
    use super::safe_normalize;
    let separate = |v: DVec3| {
        let m = v.abs().max_element();
        let length = if !m.is_finite() || m <= 0.0 {
            if m.is_infinite() { f64::MAX } else { 0.0 }
        } else {
            m * (v / m).length()
        };
        (length, safe_normalize(v))
    };
    let mut vectors = vec![
        DVec3::ZERO,
        DVec3::new(3.0, 4.0, 0.0),
        DVec3::new(1e-310, -2e-310, 0.0),
        DVec3::new(1e300, 1e300, -1e300),
        DVec3::new(f64::INFINITY, 0.0, 1.0),
        DVec3::new(f64::NAN, 1.0, 1.0),
        DVec3::new(-0.0, 0.0, -0.0),
    ];
    let mut state = 0x2545_f491_4f6c_dd1du64;
    for _ in 0..20_000 {
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            // Mantissa and sign random, exponent within ±2^60.
            f64::from_bits((state & 0x800f_ffff_ffff_ffff) | ((1023 + (state >> 52) % 121 - 60) << 52))
        };
        vectors.push(DVec3::new(next(), next(), next()));
    }
    for v in vectors {
        let (a, b) = (length_and_unit(v), separate(v));
        assert_eq!(a.0.to_bits(), b.0.to_bits(), "length of {v}");
        assert_eq!(
            a.1.to_array().map(f64::to_bits),
            b.1.to_array().map(f64::to_bits),
            "unit of {v}"
        );
    }
}
