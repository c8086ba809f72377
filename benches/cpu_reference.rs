//! The f64 reference renderer's speed (not a test; nothing is asserted).
//!
//!     cargo bench --bench cpu_reference -- [--size N] [--reps R] [--lights 1,2,4,8] [--path rgb8,image,terms] [SCENE.toml]
//!
//! For each light count and each path, renders the scene (default
//! `assets/scenes/lecture-point-light.toml`) at N×N (default 2048) R times (default 5, after one
//! warm-up) and prints the covered pixels, the median and fastest render in milliseconds and
//! the covered-pixel rate of the median. The paths: `rgb8` is `cpu::render_rgb8` (what `lightlab
//! render --backend cpu` shades, without the PNG), `image` is `cpu::render_into` (the f64
//! planes an instrument reads), `terms` is `cpu::render_terms_into` (the Terms tab's five images,
//! whose rate counts each covered pixel once). A light count above the scene's own adds copies
//! of its first light turned about the y axis by `360°·k/count`, so every light lights the
//! object; below it, the first lights are kept.

use std::time::{Duration, Instant};

use glam::DQuat;
use lightlab::cpu::{Image, RenderOptions, render_into, render_rgb8, render_terms_into};
use lightlab::scene::Scene;
use lightlab::shading::{LightKind, Rgb};

/// `count` lights from the scene's own (see the module's head).
fn lights_for(scene: &Scene, count: usize) -> Vec<lightlab::shading::Light> {
    let first = scene.lights[0];
    (0..count)
        .map(|k| {
            if let Some(l) = scene.lights.get(k) {
                return *l;
            }
            let turn = DQuat::from_rotation_y(std::f64::consts::TAU * k as f64 / count as f64);
            let mut l = first;
            l.kind = match l.kind {
                LightKind::Directional { direction } => LightKind::Directional {
                    direction: turn * direction,
                },
                LightKind::Point { position, attenuation } => LightKind::Point {
                    position: turn * position,
                    attenuation,
                },
                LightKind::Spot {
                    position,
                    direction,
                    cutoff,
                    exponent,
                    attenuation,
                } => LightKind::Spot {
                    position: turn * position,
                    direction: turn * direction,
                    cutoff,
                    exponent,
                    attenuation,
                },
            };
            l
        })
        .collect()
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "n/a".into())
}

fn main() {
    let (mut size, mut reps) = (2048u32, 5usize);
    let mut counts = vec![1usize, 2, 4, 8];
    let mut paths = vec!["rgb8".to_string(), "image".into(), "terms".into()];
    let mut scene_path = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/lecture-point-light.toml").to_string();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let list = |v: Option<String>| v.unwrap_or_default().split(',').map(str::to_string).collect::<Vec<_>>();
        match a.as_str() {
            "--size" => size = args.next().and_then(|v| v.parse().ok()).expect("--size N"),
            "--reps" => reps = args.next().and_then(|v| v.parse().ok()).expect("--reps R"),
            "--lights" => {
                counts = list(args.next())
                    .iter()
                    .map(|c| c.parse().expect("--lights 1,2"))
                    .collect()
            }
            "--path" => paths = list(args.next()),
            "--bench" => {}
            other => scene_path = other.to_string(),
        }
    }
    let base = lightlab::scene::load(std::path::Path::new(&scene_path)).expect("scene");
    let mesh = lightlab::mesh::build(&base.object).expect("mesh");
    println!(
        "# {scene_path}, {} triangles, {size}x{size}, {} threads, load {}",
        mesh.triangle_count(),
        rayon::current_num_threads(),
        load_average()
    );
    println!("lights path  covered  median_ms  min_ms  Mpx/s");
    let opts = RenderOptions {
        width: size,
        height: size,
        ..Default::default()
    };
    let mut image = Image::new(size, size);
    let mut terms: [Image; 5] = std::array::from_fn(|_| Image::new(1, 1));
    for &count in &counts {
        let mut scene = base.clone();
        scene.lights = lights_for(&base, count);
        render_into(&scene, &mesh, &opts, &mut image);
        let covered = image.covered.iter().filter(|&&c| c).count();
        for path in &paths {
            let mut run = || match path.as_str() {
                "rgb8" => drop(std::hint::black_box(render_rgb8(
                    &scene,
                    &mesh,
                    &opts,
                    Rgb::ZERO,
                    lightlab::output::Encoding::Linear,
                ))),
                "image" => render_into(&scene, &mesh, &opts, &mut image),
                "terms" => render_terms_into(&scene, &mesh, size, size, &mut terms),
                other => panic!("unknown path {other} (rgb8, image, terms)"),
            };
            run();
            let mut times: Vec<Duration> = (0..reps)
                .map(|_| {
                    let t = Instant::now();
                    run();
                    t.elapsed()
                })
                .collect();
            times.sort();
            let median = times[times.len() / 2];
            println!(
                "{count:>6} {path:<5} {covered:>8} {:>10.1} {:>7.1} {:>6.1}",
                ms(median),
                ms(times[0]),
                covered as f64 / median.as_secs_f64() / 1e6
            );
        }
    }
}
