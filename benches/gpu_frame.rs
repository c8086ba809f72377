//! GPU frame timings (not a test; nothing is asserted). `cargo bench --bench gpu_frame`.
//!
//! Prints, for the adapter wgpu picks: device start-up; then for every shipped scene and for the
//! specialised and the all-features pipeline, on a fresh renderer: the first frame (shader
//! compilation, mesh upload, readback) and the steady frame (median of FRAMES) at 512×512 and
//! 1920×1080, with readback (RGB8 to the CPU) and without (prepare + paint + submit + wait for
//! the GPU).
//!
//! Mesa's on-disk shader cache is switched off (MESA_SHADER_CACHE_DISABLE=true unless already
//! set) so that "first frame" includes the compilation every run.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use lightlab::gpu::{DrawOptions, Headless, Renderer};
use lightlab::mesh::Mesh;
use lightlab::scene::Scene;

const FRAMES: usize = 25;
const SIZES: [(u32, u32); 2] = [(512, 512), (1920, 1080)];

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

fn median(mut v: Vec<Duration>) -> Duration {
    v.sort();
    v[v.len() / 2]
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
    if std::env::var_os("MESA_SHADER_CACHE_DISABLE").is_none() {
        // SAFETY: no other thread exists yet.
        unsafe { std::env::set_var("MESA_SHADER_CACHE_DISABLE", "true") };
    }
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
    println!("device start-up (instance, adapter, device, shader module): {:.1} ms", ms(startup));
    println!("steady = median of {FRAMES} frames; 'no rb' = prepare + paint + submit + wait, 'rb' = the same plus RGB8 readback");
    println!();
    println!(
        "{:<24} {:<10} {:>7} {:>11} | {:>12} {:>12} | {:>13} {:>13}",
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
        let name = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        let scene = lightlab::scene::load(&path).expect("scene");
        let mesh = lightlab::mesh::build(&scene.object).expect("mesh");
        for specialised in [true, false] {
            let opts = DrawOptions { specialised, ..DrawOptions::default() };
            // A fresh renderer: nothing compiled, nothing uploaded.
            h.renderer = Renderer::new(&h.gpu.device, &h.gpu.queue).expect("renderer");
            let t = Instant::now();
            h.render(&scene, &mesh, SIZES[0].0, SIZES[0].1, &opts, false).expect("first frame");
            let first = t.elapsed();
            let mut cells = Vec::new();
            for (w, hgt) in SIZES {
                h.render(&scene, &mesh, w, hgt, &opts, false).expect("warm-up");
                let rb: Vec<Duration> = (0..FRAMES)
                    .map(|_| {
                        let t = Instant::now();
                        h.render(&scene, &mesh, w, hgt, &opts, false).expect("frame");
                        t.elapsed()
                    })
                    .collect();
                let no_rb: Vec<Duration> = (0..FRAMES).map(|_| frame_no_readback(&mut h, &scene, &mesh, &opts)).collect();
                cells.push((median(rb), median(no_rb)));
            }
            println!(
                "{:<24} {:<10} {:>7} {:>11.1} | {:>12.2} {:>12.2} | {:>13.2} {:>13.2}",
                name,
                if specialised { "special." } else { "all-feat." },
                mesh.triangle_count(),
                ms(first),
                ms(cells[0].0),
                ms(cells[0].1),
                ms(cells[1].0),
                ms(cells[1].1)
            );
        }
    }
}
