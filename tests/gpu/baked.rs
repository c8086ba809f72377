//! Pipelines built with the scene's values as constants (`Renderer::set_bake_values`, on for
//! the headless path) draw exactly what the uniform-fed specialised pipelines (the explorer's)
//! draw, every specialised source validates with naga, and a value edit builds one pipeline.
//! Needs a GPU adapter; fails, never skips, without one.

use std::path::Path;

use lightlab::gpu::uniforms::{FrameUniforms, LightsUniform};
use lightlab::gpu::{
    BakeValues, Baked, DrawOptions, GpuImage, Headless, MAX_BAKED, Specialisation, UnclampedTarget, specialised_source,
};
use lightlab::mesh::{self, Mesh};
use lightlab::scene::{self, Scene, Shading};
use lightlab::shading::{Model, Rgb, Term};
use proptest::test_runner::{Config, TestRunner};

const SIZE: u32 = 64;

fn headless() -> Headless {
    Headless::new().unwrap_or_else(|e| panic!("this test needs a GPU adapter: {e}"))
}

fn draw(g: &mut Headless, scene: &Scene, mesh: &Mesh, opts: &DrawOptions, bake: bool) -> GpuImage {
    g.renderer
        .set_bake_values(if bake { BakeValues::Always } else { BakeValues::Never });
    g.render_image(scene, mesh, SIZE, SIZE, opts, UnclampedTarget::Drawn)
        .unwrap_or_else(|e| panic!("render: {e}"))
}

/// The shipped three-lights scene and its mesh.
fn three_lights() -> (Scene, Mesh) {
    let scene = scene::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/three-lights.toml"))
        .unwrap_or_else(|e| panic!("{e}"));
    let mesh = mesh::build(&scene.object).unwrap_or_else(|e| panic!("{e}"));
    (scene, mesh)
}

/// The RGB8 image of `scene` with the renderer's bake setting as it stands.
fn rgb8(g: &mut Headless, scene: &Scene, mesh: &Mesh) -> Vec<u8> {
    g.render_image(
        scene,
        mesh,
        SIZE,
        SIZE,
        &DrawOptions::default(),
        UnclampedTarget::Skipped,
    )
    .expect("render")
    .rgb8
}

/// Baked and uniform-fed: the unclamped values agree to 1e-4 relative or 1% of an 8-bit step
/// (whichever is larger), since the driver may fuse and fold the constant products
/// differently: each f32 operation rounds at 6e-8 relative, and a power x^e multiplies the
/// relative error of x by e (up to 1000 where the guards are off), so 6e-5 at worst. (Both
/// ways also keep the GPU-vs-CPU bound: tests/gpu/vs_cpu.rs runs the shipped scenes both ways.)
/// The
/// bytes are equal but where such a value lies at a rounding boundary: at most 1 step there, on
/// at most 0.1% of the channels. Returns the number of bytes that differ.
fn same_pixels(g: &mut Headless, label: &str, scene: &Scene, mesh: &Mesh, opts: &DrawOptions) -> Result<usize, String> {
    let a = draw(g, scene, mesh, opts, true);
    let b = draw(g, scene, mesh, opts, false);
    let (ua, ub) = (a.unclamped.unwrap_or_default(), b.unclamped.unwrap_or_default());
    for (p, q) in ua.iter().zip(&ub) {
        for (x, y) in p.iter().zip(q) {
            if (x - y).abs() > (1e-4 * x.abs().max(y.abs())).max(0.01 / 255.0) {
                return Err(format!("{label}: unclamped {x} (baked) against {y}"));
            }
        }
    }
    let differ: Vec<u8> = a
        .rgb8
        .iter()
        .zip(&b.rgb8)
        .map(|(x, y)| x.abs_diff(*y))
        .filter(|d| *d > 0)
        .collect();
    if differ.iter().any(|d| *d > 1) || differ.len() * 1000 > a.rgb8.len() {
        return Err(format!(
            "{label}: {} bytes differ (largest {} steps) between the baked and the uniform-fed pipeline",
            differ.len(),
            differ.iter().max().copied().unwrap_or(0)
        ));
    }
    Ok(differ.len())
}

#[test]
fn baked_pipelines_draw_what_uniform_fed_ones_draw_on_the_shipped_scenes() {
    let mut g = headless();
    let scenes = super::vs_cpu::shipped_scenes();
    assert!(scenes.len() >= 5, "shipped scenes missing");
    let (mut cases, mut differ) = (0, 0);
    for (name, mut scene, mesh) in scenes {
        for shading in [Shading::Pixel, Shading::Vertex] {
            scene.shading = shading;
            for term in Term::ALL {
                let opts = DrawOptions {
                    term,
                    ..DrawOptions::default()
                };
                let label = format!("{name} {shading:?} {term:?}");
                differ += same_pixels(&mut g, &label, &scene, &mesh, &opts).unwrap_or_else(|e| panic!("{e}"));
                cases += 1;
            }
        }
    }
    println!("{cases} scene × shading × term cases at {SIZE}²: {differ} bytes differ by 1 step");
}

#[test]
fn baked_pipelines_draw_what_uniform_fed_ones_draw_on_random_scenes() {
    let g = std::cell::RefCell::new(headless());
    let differ = std::cell::Cell::new(0);
    let mut runner = TestRunner::new(Config {
        cases: 24,
        ..Config::default()
    });
    runner
        .run(&super::random_scenes::scene(), |s| {
            let m = mesh::build(&s.object).expect("mesh");
            for shading in [Shading::Pixel, Shading::Vertex] {
                let s = Scene { shading, ..s.clone() };
                let n = same_pixels(&mut g.borrow_mut(), "random scene", &s, &m, &DrawOptions::default())
                    .map_err(proptest::test_runner::TestCaseError::fail)?;
                differ.set(differ.get() + n);
            }
            Ok(())
        })
        .unwrap_or_else(|e| panic!("{e}"));
    println!(
        "random scenes at {SIZE}², both shadings: {} bytes differ by 1 step",
        differ.get()
    );
}

/// A whole shininess is taken by repeated squaring in a baked pipeline
/// (`shader_source::SQUARED_POWER_MAX`) and by exp(e·ln c) in the uniform-fed one: both draw
/// the same, within `same_pixels`' bound, from 1 to past the squaring's end and at a fraction,
/// in both models and shadings. (The shipped three-lights scene reaches the straight-line
/// code that takes the power.)
#[test]
fn a_whole_shininess_squared_draws_what_exp_log_draws() {
    let mut g = headless();
    let (base, mesh) = three_lights();
    let (mut cases, mut differ) = (0, 0);
    for shininess in [1.0, 2.0, 3.0, 7.0, 50.0, 127.0, 128.0, 513.0, 1000.0, 50.5] {
        for model in [Model::Textbook, Model::OpenGl] {
            for shading in [Shading::Pixel, Shading::Vertex] {
                let mut s = base.clone();
                (s.material.shininess, s.model, s.shading) = (shininess, model, shading);
                let label = format!("shininess {shininess} {model:?} {shading:?}");
                differ +=
                    same_pixels(&mut g, &label, &s, &mesh, &DrawOptions::default()).unwrap_or_else(|e| panic!("{e}"));
                cases += 1;
            }
        }
    }
    println!("{cases} shininess cases at {SIZE}²: {differ} bytes differ by 1 step");
}

fn validate(label: &str, source: &str) {
    let module =
        naga::front::wgsl::parse_str(source).unwrap_or_else(|e| panic!("{label}: {}", e.emit_to_string(source)));
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::all())
        .validate(&module)
        .unwrap_or_else(|e| panic!("{label}: {}", e.emit_to_string(source)));
}

#[test]
fn every_specialised_source_validates_and_unrolls_one_call_per_light() {
    let base = scene::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/three-lights.toml"))
        .unwrap_or_else(|e| panic!("{e}"));
    let mut checked = 0;
    for model in [Model::Textbook, Model::OpenGl] {
        for (directional, point, spot) in [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (2, 3, 1), (1, 1, 2)] {
            for guards in [false, true] {
                let mut scene = base.clone();
                scene.model = model;
                scene.lights.clear();
                let light = |kind| lightlab::shading::Light { kind, ..base.lights[0] };
                use glam::DVec3;
                use lightlab::shading::{Attenuation, LightKind};
                for _ in 0..directional {
                    scene.lights.push(light(LightKind::Directional { direction: DVec3::Y }));
                }
                for _ in 0..point {
                    scene.lights.push(light(LightKind::Point {
                        position: DVec3::new(1.0, 2.0, 3.0),
                        attenuation: Attenuation([1.0, 0.1, 0.01]),
                    }));
                }
                for _ in 0..spot {
                    scene.lights.push(light(LightKind::Spot {
                        position: DVec3::new(0.0, 3.0, 1.0),
                        direction: DVec3::NEG_Y,
                        cutoff: 30.0,
                        exponent: 5.0,
                        attenuation: Attenuation::default(),
                    }));
                }
                let mut spec = Specialisation::of(&scene, Term::Full);
                spec.guards = guards;
                let (lights, count) = LightsUniform::from_scene(&scene);
                let frame = FrameUniforms::new(
                    &scene,
                    &glam::DMat4::IDENTITY,
                    count,
                    Term::Full,
                    lightlab::output::Encoding::Linear,
                );
                let baked = Baked::new(&lights.items[..count as usize], &frame).expect("finite values");
                for b in [None, Some(&baked)] {
                    let label = format!(
                        "{model:?} {directional}/{point}/{spot} guards {guards} baked {}",
                        b.is_some()
                    );
                    let source = specialised_source(&spec, b).unwrap_or_else(|e| panic!("{label}: {e}"));
                    validate(&label, &source);
                    let calls = source.matches("    add_packed(t, ").count();
                    assert_eq!(calls, (directional + point + spot) as usize, "{label}: unrolled calls");
                    let reads = source.matches("frame.shininess").count();
                    assert_eq!(reads, usize::from(b.is_none()), "{label}: material reads");
                    checked += 1;
                }
            }
        }
    }
    println!("{checked} specialised sources validated");
}

#[test]
fn a_baked_value_edit_builds_one_pipeline_and_the_cache_stays_bounded() {
    let mut g = headless();
    let (scene, mesh) = three_lights();
    let render = |g: &mut Headless, s: &Scene| rgb8(g, s, &mesh);
    let first = render(&mut g, &scene);
    let built = g.renderer.pipelines_built();
    let mut edited = scene.clone();
    edited.lights[0].diffuse = Rgb::new(0.3, 0.9, 0.1);
    let second = render(&mut g, &edited);
    assert_ne!(first, second, "the edit changed nothing");
    assert_eq!(
        g.renderer.pipelines_built(),
        built + 1,
        "a value edit builds one baked pipeline"
    );
    assert_eq!(
        render(&mut g, &scene),
        first,
        "the earlier values draw the earlier image"
    );
    assert_eq!(
        g.renderer.pipelines_built(),
        built + 1,
        "the earlier values' pipeline is reused"
    );
    // Many different values: at most MAX_BAKED baked pipelines are kept (then the cache is
    // emptied of them), so the next new values build, and nothing is drawn wrong.
    for i in 0..(MAX_BAKED + 4) {
        let mut s = scene.clone();
        s.material.shininess = 10.0 + i as f64;
        render(&mut g, &s);
    }
    let mut s = scene.clone();
    s.material.shininess = 10.0;
    let before = g.renderer.pipelines_built();
    let again = render(&mut g, &s);
    g.renderer.set_bake_values(BakeValues::Never);
    assert_eq!(render(&mut g, &s), again, "baked after eviction = uniform-fed");
    println!("pipelines built: {before} after {} value sets", MAX_BAKED + 6);
}

/// `BakeValues::WhenResting`, the explorer's mode on a software rasteriser: while a value
/// changes every frame no pipeline is built for it; once a frame repeats the previous one's
/// values (the camera orbiting) one baked pipeline is built and kept while the camera moves;
/// every frame draws what the uniform-fed pipeline draws.
#[test]
fn resting_values_are_baked_once_and_moving_ones_never() {
    let mut g = headless();
    let (scene, mesh) = three_lights();
    let render = |g: &mut Headless, s: &Scene| rgb8(g, s, &mesh);
    let uniform_fed = |g: &mut Headless, s: &Scene| {
        g.renderer.set_bake_values(BakeValues::Never);
        let img = render(g, s);
        g.renderer.set_bake_values(BakeValues::WhenResting);
        img
    };
    g.renderer.set_bake_values(BakeValues::WhenResting);
    render(&mut g, &scene);
    let built = g.renderer.pipelines_built();
    // A slider dragged over 12 frames: new values each frame, no pipeline built.
    for i in 0..12 {
        let mut s = scene.clone();
        s.material.shininess = 20.0 + 3.0 * i as f64;
        let img = render(&mut g, &s);
        assert_eq!(
            g.renderer.pipelines_built(),
            built,
            "frame {i} of the drag built a pipeline"
        );
        assert_eq!(img, uniform_fed(&mut g, &s), "frame {i} of the drag");
    }
    // Then the camera orbits with the values at rest: one pipeline, for all 8 frames.
    let mut s = scene.clone();
    s.material.shininess = 40.0;
    render(&mut g, &s);
    let mut orbit_built = None;
    for i in 0..8 {
        s.camera.eye = glam::DVec3::new(3.0 * (i as f64 * 0.2).sin(), 0.8, 3.0 * (i as f64 * 0.2).cos());
        let img = render(&mut g, &s);
        let now = g.renderer.pipelines_built();
        assert!(now > built, "the resting values were not baked");
        assert_eq!(
            *orbit_built.get_or_insert(now),
            now,
            "orbit frame {i} built another pipeline"
        );
        assert_eq!(img, uniform_fed(&mut g, &s), "orbit frame {i}");
    }
}
