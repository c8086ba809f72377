//! GPU frame timings (not a test; nothing is asserted). `cargo bench --bench gpu_frame`.
//!
//! Prints, for the adapter wgpu picks: device start-up; then for every shipped scene and for the
//! specialised pipeline, the all-features pipeline and the specialised one with 4× MSAA, on a
//! fresh renderer: the first frame (shader
//! compilation, mesh upload, readback) and the steady frame (median of FRAMES) at 512×512 and
//! 1920×1080, with readback (RGB8 to the CPU) and without (prepare + paint + submit + wait for
//! the GPU).
//!
//! Mesa's on-disk shader cache is pointed at a fresh, empty folder (unless MESA_SHADER_CACHE_DIR
//! or MESA_SHADER_CACHE_DISABLE is set) so that each distinct pipeline's first frame includes a
//! real compilation. The all-features pipelines are the same for every scene, so from their
//! second scene on their "first frame" can be served from that cache. (Disabling the cache
//! altogether is not representative: lavapipe then runs per-vertex pipelines several times
//! slower at steady state.)

use std::path::PathBuf;
use std::time::{Duration, Instant};

use lightlab::gpu::{DrawOptions, Headless, Renderer, UnclampedTarget};
use lightlab::mesh::Mesh;
use lightlab::scene::Scene;

const FRAMES: usize = 25;
const SIZES: [(u32, u32); 2] = [(512, 512), (1920, 1080)];

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

/// "median/min" in milliseconds.
fn stats(mut v: Vec<Duration>) -> String {
    v.sort();
    format!("{:.1}/{:.1}", ms(v[v.len() / 2]), ms(v[0]))
}

fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "n/a".into())
}

fn frame_no_readback(h: &mut Headless, scene: &Scene, mesh: &Mesh, opts: &DrawOptions) -> Duration {
    let t = Instant::now();
    let (device, queue) = (&h.gpu.device, &h.gpu.queue);
    h.renderer.prepare(device, queue, scene, mesh, opts).expect("prepare");
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor::default());
    h.renderer.paint(&mut encoder);
    queue.submit([encoder.finish()]);
    device.poll(wgpu::PollType::wait_indefinitely()).expect("poll");
    t.elapsed()
}

fn main() {
    let _cache_dir = if std::env::var_os("MESA_SHADER_CACHE_DIR").is_none()
        && std::env::var_os("MESA_SHADER_CACHE_DISABLE").is_none()
    {
        let dir = tempfile::tempdir().expect("temporary folder");
        // SAFETY: no other thread exists yet.
        unsafe { std::env::set_var("MESA_SHADER_CACHE_DIR", dir.path()) };
        Some(dir)
    } else {
        None
    };
    let t = Instant::now();
    let mut h = match Headless::new() {
        Ok(h) => h,
        Err(e) => {
            eprintln!("gpu_frame: {e}");
            std::process::exit(1);
        }
    };
    let startup = t.elapsed();
    println!("adapter: {}", h.adapter_description());
    println!(
        "device start-up (instance, adapter, device, shader module): {:.1} ms",
        ms(startup)
    );
    println!(
        "load average at start: {} ({} CPUs)",
        load_average(),
        std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1)
    );
    println!(
        "steady = median/min of {FRAMES} frames in ms; 'no rb' = prepare + paint + submit + wait, 'rb' = the same plus RGB8 readback"
    );
    println!();
    println!(
        "{:<24} {:<10} {:>6} {:>10} | {:>12} {:>12} | {:>13} {:>15}",
        "scene", "pipeline", "tris", "first [ms]", "512² rb", "512² no rb", "1920×1080 rb", "1920×1080 no rb"
    );

    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/scenes");
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("assets/scenes")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    paths.sort();
    for path in paths {
        let name = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        let scene = lightlab::scene::load(&path).expect("scene");
        let mesh = lightlab::mesh::build(&scene.object).expect("mesh");
        for (specialised, samples) in [(true, 1), (false, 1), (true, 4)] {
            let opts = DrawOptions {
                specialised,
                samples,
                ..DrawOptions::default()
            };
            // A fresh renderer: nothing compiled, nothing uploaded.
            h.renderer = Renderer::new(&h.gpu.device, &h.gpu.queue).expect("renderer");
            let t = Instant::now();
            h.render(&scene, &mesh, SIZES[0].0, SIZES[0].1, &opts, UnclampedTarget::Skipped)
                .expect("first frame");
            let first = t.elapsed();
            let mut cells = Vec::new();
            for (w, hgt) in SIZES {
                h.render(&scene, &mesh, w, hgt, &opts, UnclampedTarget::Skipped)
                    .expect("warm-up");
                let rb: Vec<Duration> = (0..FRAMES)
                    .map(|_| {
                        let t = Instant::now();
                        h.render(&scene, &mesh, w, hgt, &opts, UnclampedTarget::Skipped)
                            .expect("frame");
                        t.elapsed()
                    })
                    .collect();
                let no_rb: Vec<Duration> = (0..FRAMES)
                    .map(|_| frame_no_readback(&mut h, &scene, &mesh, &opts))
                    .collect();
                cells.push((stats(rb), stats(no_rb)));
            }
            println!(
                "{:<24} {:<10} {:>6} {:>10.1} | {:>12} {:>12} | {:>13} {:>15}",
                name,
                match (specialised, samples) {
                    (true, 1) => "special.",
                    (false, _) => "all-feat.",
                    _ => "spec.+4×ms",
                },
                mesh.triangle_count(),
                ms(first),
                cells[0].0,
                cells[0].1,
                cells[1].0,
                cells[1].1
            );
        }
    }
    println!("load average at end: {}", load_average());
}
