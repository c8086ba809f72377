//! `PreparedLighting::evaluate_batch` against the scalar evaluation, bit for bit, over points
//! picked to reach every branch the lanes replace with selects: zero, tiny and huge normals and
//! positions, NaN and infinite coordinates, the eye and a light at the point, back faces with
//! and without two-sided lighting, normals facing away from the light and the viewer,
//! shininess 0, both models, directional, point and spot lights, local and infinite viewers,
//! and the specular normalisation. Batches of every length from 0 to BATCH.

use glam::DVec3;

use super::*;

/// A small deterministic generator (xorshift64*), so that a failure names a repeatable case.
struct Numbers(u64);

impl Numbers {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    /// A coordinate, now and then one of the values that take the degenerate branches.
    fn coordinate(&mut self) -> f64 {
        const SPECIAL: [f64; 10] = [
            0.0,
            -0.0,
            1e-300,
            -1e-300,
            1e300,
            f64::INFINITY,
            f64::NAN,
            1.0,
            -1.0,
            0.5,
        ];
        let r = self.next();
        if r.is_multiple_of(8) {
            SPECIAL[(r >> 8) as usize % SPECIAL.len()]
        } else {
            (((r >> 11) as f64) / (1u64 << 53) as f64) * 6.0 - 3.0
        }
    }

    fn vector(&mut self) -> DVec3 {
        DVec3::new(self.coordinate(), self.coordinate(), self.coordinate())
    }
}

fn same_bits(a: &PointTerms, b: &PointTerms) -> bool {
    let v = |p: &PointTerms| {
        [
            p.normal,
            p.view,
            p.emission,
            p.ambient,
            p.diffuse,
            p.specular,
            p.unclamped,
            p.color,
        ]
        .map(|v| v.to_array().map(f64::to_bits))
    };
    v(a) == v(b)
}

fn lights() -> Vec<Light> {
    let spot = |cutoff, exponent| {
        Light::white(LightKind::Spot {
            position: DVec3::new(0.5, 2.0, 1.0),
            direction: DVec3::new(-0.2, -1.0, -0.4),
            cutoff,
            exponent,
            attenuation: Attenuation([1.0, 0.1, 0.02]),
        })
    };
    let mut coloured = Light::white(LightKind::Point {
        position: DVec3::new(-2.0, 2.0, 3.0),
        attenuation: Attenuation([0.0, 0.0, 0.0]),
    });
    (coloured.ambient, coloured.diffuse, coloured.specular) = (
        Rgb::new(0.1, 0.2, 0.3),
        Rgb::new(0.9, 0.5, 0.2),
        Rgb::new(0.3, 0.7, 1.0),
    );
    vec![
        Light::white(LightKind::Directional {
            direction: DVec3::new(0.3, -1.0, -0.5),
        }),
        coloured,
        Light::white(LightKind::Point {
            position: DVec3::ZERO,
            attenuation: Attenuation([1.0, 0.5, 0.25]),
        }),
        spot(30.0, 8.0),
        spot(180.0, 0.0),
    ]
}

#[test]
fn a_batch_gives_the_scalar_evaluation_bit_for_bit_at_every_point() {
    let lights = lights();
    let mut numbers = Numbers(0x9e37_79b9_7f4a_7c15);
    let mut checked = 0;
    for model in [Model::Textbook, Model::OpenGl] {
        for normalisation in [SpecularNormalisation::None, SpecularNormalisation::Energy] {
            for (two_sided, local, shininess) in [(false, true, 40.0), (true, false, 0.0), (true, true, 7.5)] {
                let lighting = Lighting {
                    model,
                    specular_normalisation: normalisation,
                    ambient: Rgb::new(0.2, 0.1, 0.3),
                    two_sided,
                    lights: &lights,
                };
                let prepared = PreparedLighting::new(&lighting);
                let material = Material {
                    ambient: Rgb::new(0.3, 0.2, 0.1),
                    diffuse: Rgb::new(0.6, 0.5, 0.4),
                    specular: Rgb::new(0.5, 0.6, 0.7),
                    emission: Rgb::new(0.01, 0.0, 0.02),
                    shininess,
                };
                let viewer = Viewer {
                    eye: DVec3::new(0.0, 0.0, 3.5),
                    direction: DVec3::new(0.1, 0.0, 1.0),
                    local,
                };
                for len in 0..=BATCH {
                    let (mut points, mut lanes) = (Points::default(), Points::default());
                    let mut scalar = Vec::new();
                    for k in 0..len {
                        let point = SurfacePoint {
                            // Now and then the eye or a light's position itself.
                            position: match k % 23 {
                                5 => viewer.eye,
                                9 => DVec3::ZERO,
                                _ => numbers.vector(),
                            },
                            normal: numbers.vector(),
                            facing: if numbers.next().is_multiple_of(2) {
                                Facing::Front
                            } else {
                                Facing::Back
                            },
                        };
                        points.push(&point);
                        // The same points a lane at a time through push_lanes (runs of one side
                        // are tried below).
                        let (position, normal) = lanes.push_lanes(1, point.facing);
                        for (c, (p, n)) in position.into_iter().zip(normal).enumerate() {
                            p[0] = point.position[c];
                            n[0] = point.normal[c];
                        }
                        scalar.push(prepared.evaluate(&material, &point, view_vector(&viewer, point.position)));
                    }
                    for term in Term::ALL {
                        let mut seen = 0;
                        prepared.evaluate_batch(&material, &points, &viewer, term, |i, t, v| {
                            assert!(
                                same_bits(t, &scalar[i]),
                                "{model:?} {normalisation:?} lane {i}: {t:?} {:?}",
                                scalar[i]
                            );
                            assert_eq!(
                                v.to_array().map(f64::to_bits),
                                t.term(term).to_array().map(f64::to_bits)
                            );
                            seen += 1;
                        });
                        assert_eq!(seen, len);
                        // The chosen term as planes, from either batch.
                        for batch in [&points, &lanes] {
                            let mut planes = [[f64::NAN; BATCH]; 3];
                            prepared.evaluate_batch_term(&material, batch, &viewer, term, &mut planes);
                            for (i, want) in scalar.iter().enumerate() {
                                let want = want.term(term).to_array().map(f64::to_bits);
                                let got = [planes[0][i], planes[1][i], planes[2][i]].map(f64::to_bits);
                                assert_eq!(got, want, "{model:?} {normalisation:?} {term:?} lane {i}");
                            }
                        }
                    }
                    // Every term as planes, from either batch.
                    for batch in [&points, &lanes] {
                        let mut planes = [[[f64::NAN; BATCH]; 3]; 5];
                        prepared.evaluate_batch_terms(&material, batch, &viewer, &mut planes);
                        for (term, planes) in Term::ALL.into_iter().zip(&planes) {
                            for (i, want) in scalar.iter().enumerate() {
                                let want = want.term(term).to_array().map(f64::to_bits);
                                let got = [planes[0][i], planes[1][i], planes[2][i]].map(f64::to_bits);
                                assert_eq!(got, want, "{model:?} {normalisation:?} {term:?} lane {i}: all terms");
                            }
                        }
                    }
                    checked += len;
                }
            }
        }
    }
    assert_eq!(checked, 12 * BATCH * (BATCH + 1) / 2);
}

/// `push_lanes` holds what `push` holds: runs of points seen from one side, pushed as planes,
/// give the batch of the same points pushed one at a time, and a run longer than the room left
/// is cut at [`BATCH`].
#[test]
fn pushing_lanes_holds_the_points_push_holds() {
    let mut numbers = Numbers(0x2545_f491_4f6c_dd1d);
    let (mut one, mut runs) = (Points::default(), Points::default());
    while !runs.is_full() {
        let facing = if numbers.next().is_multiple_of(2) {
            Facing::Front
        } else {
            Facing::Back
        };
        let want = 1 + (numbers.next() % 9) as usize;
        let points: Vec<SurfacePoint> = (0..want)
            .map(|_| SurfacePoint {
                position: numbers.vector(),
                normal: numbers.vector(),
                facing,
            })
            .collect();
        let from = runs.len();
        let (position, normal) = runs.push_lanes(want, facing);
        let added = position[0].len();
        assert_eq!(added, want.min(BATCH - from));
        for (j, p) in points.iter().take(added).enumerate() {
            for c in 0..3 {
                (position[c][j], normal[c][j]) = (p.position[c], p.normal[c]);
            }
            one.push(p);
        }
        assert_eq!(runs.len(), one.len());
    }
    // The same numbers out of both, in every lane, for every term and both kinds of lighting.
    let lights = lights();
    for two_sided in [false, true] {
        let lighting = Lighting {
            model: Model::OpenGl,
            specular_normalisation: SpecularNormalisation::None,
            ambient: Rgb::new(0.2, 0.1, 0.3),
            two_sided,
            lights: &lights,
        };
        let prepared = PreparedLighting::new(&lighting);
        let material = Material {
            ambient: Rgb::new(0.3, 0.2, 0.1),
            diffuse: Rgb::new(0.6, 0.5, 0.4),
            specular: Rgb::new(0.5, 0.6, 0.7),
            emission: Rgb::new(0.01, 0.0, 0.02),
            shininess: 12.0,
        };
        let viewer = Viewer {
            eye: DVec3::new(0.0, 0.0, 3.5),
            direction: DVec3::new(0.1, 0.0, 1.0),
            local: true,
        };
        for term in Term::ALL {
            let planes = |p: &Points| {
                let mut out = [[0.0; BATCH]; 3];
                prepared.evaluate_batch_term(&material, p, &viewer, term, &mut out);
                out.map(|q| q.map(f64::to_bits))
            };
            assert_eq!(planes(&runs), planes(&one), "two-sided {two_sided} {term:?}");
        }
    }
}
