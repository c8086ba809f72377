//! GPU equals CPU within the agreement bound on random legal scenes (a bounded number per CI
//! run: `CASES`, or PROPTEST_CASES). Needs a GPU adapter; fails, never skips, without one.

use glam::DVec3;
use lightlab::cpu::{RenderOptions, render};
use lightlab::gpu::{DrawOptions, Headless, UnclampedTarget};
use lightlab::mesh;
use lightlab::output::Encoding;
use lightlab::scene::{Object, Scene, Shading, Shape};
use lightlab::shading::*;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

const CASES: u32 = 32;
const SIZE: u32 = 64;

fn v3(r: f64) -> BoxedStrategy<DVec3> {
    (-r..r, -r..r, -r..r).prop_map(|(x, y, z)| DVec3::new(x, y, z)).boxed()
}

fn rgb(max: f64) -> impl Strategy<Value = Rgb> {
    (0.0..max, 0.0..max, 0.0..max).prop_map(|(r, g, b)| Rgb::new(r, g, b))
}

pub fn scene() -> impl Strategy<Value = Scene> {
    let model = prop_oneof![Just(Model::Textbook), Just(Model::OpenGl)];
    model.prop_flat_map(|m| {
        let max_e: f64 = if m == Model::OpenGl { 128.0 } else { 1000.0 };
        let cutoff = if m == Model::OpenGl {
            prop_oneof![1.0..90.0f64, Just(180.0)].boxed()
        } else {
            (1.0..180.0f64).boxed()
        };
        let att = (0.2..2.0, 0.0..1.0, 0.0..1.0).prop_map(|(a, b, c)| Attenuation([a, b, c]));
        let dir = v3(1.0).prop_filter("non-zero", |d| d.length() > 0.1).boxed();
        let pos = v3(4.0).prop_filter("outside the object", |p| p.length() > 1.6).boxed();
        let kind = prop_oneof![
            dir.clone().prop_map(|direction| LightKind::Directional { direction }),
            (pos.clone(), att.clone()).prop_map(|(position, attenuation)| LightKind::Point { position, attenuation }),
            (pos, dir, cutoff, 0.0..max_e.min(64.0), att).prop_map(
                |(position, direction, cutoff, exponent, attenuation)| LightKind::Spot {
                    position,
                    direction,
                    cutoff,
                    exponent,
                    attenuation
                }
            ),
        ];
        let light = (kind, rgb(0.3), rgb(1.2), rgb(1.2)).prop_map(|(kind, ambient, diffuse, specular)| Light {
            kind,
            ambient,
            diffuse,
            specular,
            enabled: true,
            space: Default::default(),
        });
        let material = (rgb(1.0), rgb(1.0), rgb(1.0), rgb(0.3), 0.0..max_e).prop_map(
            |(ambient, diffuse, specular, emission, shininess)| Material {
                ambient,
                diffuse,
                specular,
                emission,
                shininess,
            },
        );
        let shape = prop_oneof![
            Just(Shape::Sphere),
            Just(Shape::Torus),
            Just(Shape::Cube),
            Just(Shape::Plane),
            Just(Shape::Cylinder)
        ];
        (
            Just(m),
            prop::collection::vec(light, 0..5),
            material,
            shape,
            any::<bool>(),
            any::<bool>(),
            any::<bool>(),
            rgb(0.5),
            v3(1.0).prop_filter("eye away", |e| e.length() > 0.2),
        )
            .prop_map(
                |(model, lights, material, shape, vertex, two_sided, local, ia, eye_dir)| {
                    let mut s = Scene {
                        model,
                        lights,
                        material,
                        object: Object::Shape {
                            shape,
                            detail: shape.default_detail().min(32),
                        },
                        shading: if vertex { Shading::Vertex } else { Shading::Pixel },
                        two_sided,
                        ..Scene::default()
                    };
                    s.camera.local_viewer = local;
                    s.camera.eye = eye_dir.normalize() * 3.5;
                    if s.camera.eye.normalize().cross(DVec3::Y).length() < 0.05 {
                        s.camera.up = DVec3::Z;
                    }
                    s.ambient = ia;
                    s
                },
            )
    })
}

#[test]
fn gpu_equals_cpu_on_random_scenes() {
    let g = std::cell::RefCell::new(Headless::new().unwrap_or_else(|e| panic!("this test needs a GPU adapter: {e}")));
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(CASES);
    let mut runner = TestRunner::new(Config {
        cases,
        ..Config::default()
    });
    let worst_share = std::cell::Cell::new(0.0f64);
    runner
        .run(&scene(), |s| {
            let m = mesh::build(&s.object).unwrap();
            let gi = g
                .borrow_mut()
                .render_image(&s, &m, SIZE, SIZE, &DrawOptions::default(), UnclampedTarget::Drawn)
                .unwrap();
            prop_assert!(
                gi.unclamped
                    .as_ref()
                    .unwrap()
                    .iter()
                    .all(|p| p.iter().all(|c| c.is_finite())),
                "NaN/Inf on the GPU"
            );
            let cpu = render(
                &s,
                &m,
                &RenderOptions {
                    width: SIZE,
                    height: SIZE,
                    ..Default::default()
                },
            )
            .to_rgb8(s.background, Encoding::Linear);
            let over = cpu
                .chunks_exact(3)
                .zip(gi.rgb8.chunks_exact(3))
                .filter(|(a, b)| a.iter().zip(b.iter()).any(|(x, y)| x.abs_diff(*y) > 2))
                .count();
            let share = over as f64 / (SIZE * SIZE) as f64;
            worst_share.set(worst_share.get().max(share));
            // Interior pixels agree within 2 steps; silhouette pixels (f32 vs f64 coverage) and
            // pixels on a hard cone or terminator edge may not: at most 3% of the image.
            prop_assert!(share <= 0.03, "{:.2}% of pixels more than 2 steps apart", 100.0 * share);
            Ok(())
        })
        .unwrap_or_else(|e| panic!("{e}"));
    eprintln!(
        "{cases} random scenes: worst share of pixels > 2 steps from f64: {:.3}%",
        100.0 * worst_share.get()
    );
}
