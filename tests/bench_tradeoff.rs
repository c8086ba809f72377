//! The benchmark's error figures mean what they say: per-pixel GPU shading of the default
//! scene agrees with the f64 renderer (precision), and per-vertex shading of a coarse sphere
//! with a sharp highlight is reported as clearly worse than per-pixel shading.
//! Needs a GPU adapter (lavapipe is enough); fails, never skips, without one.

use lightlab::bench::{Backend, Config, measure_scene};
use lightlab::gpu::Headless;
use lightlab::scene::{self, Shading};

fn gpu() -> Headless {
    Headless::new().unwrap_or_else(|e| panic!("these tests need a GPU adapter: {e}"))
}

fn small() -> Config {
    Config { width: 128, height: 128, frames: 1, warmup: 0, details: vec![], scales: vec![], cpu: false }
}

#[test]
fn per_pixel_gpu_agrees_with_f64_on_the_default_scene() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/lecture-point-light.toml");
    let s = scene::load(path.as_ref()).unwrap();
    let mut g = gpu();
    let rows = measure_scene("lecture", &s, &small(), Some(&mut g), |_| {}).unwrap();
    let px = rows.iter().find(|r| r.setting.backend == Backend::Gpu && r.setting.shading == Shading::Pixel && r.setting.knob == "scene").unwrap();
    eprintln!("per-pixel GPU vs f64: {:.3}% of pixels > 2 steps, max {} (edge pixels)", 100.0 * px.f64_share_over_2, px.f64_max_diff);
    // The agreement bound of the GPU renderer: interior pixels within 2 steps; only pixels on
    // the silhouette (under 2% of a 128×128 image of a sphere) may differ more.
    assert!(px.f64_share_over_2 < 0.02, "{}", px.f64_share_over_2);
}

#[test]
fn gouraud_on_a_coarse_sphere_is_reported_clearly_worse() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/gouraud-coarse.toml");
    let s = scene::load(path.as_ref()).unwrap();
    assert_eq!(s.shading, Shading::Vertex);
    let mut g = gpu();
    let rows = measure_scene("coarse", &s, &small(), Some(&mut g), |_| {}).unwrap();
    let find = |sh: Shading| rows.iter().find(|r| r.setting.shading == sh && r.setting.detail.is_none() && r.setting.specialised && r.setting.scale == 1.0).unwrap();
    let (v, p) = (find(Shading::Vertex), find(Shading::Pixel));
    eprintln!("coarse sphere: vertex FLIP {:.4} max {}, pixel FLIP {:.4} max {}", v.flip_mean, v.max_diff, p.flip_mean, p.max_diff);
    assert!(v.flip_mean > 1.5 * p.flip_mean, "vertex {} vs pixel {}", v.flip_mean, p.flip_mean);
    assert!(v.max_diff as f64 > 1.2 * p.max_diff as f64);
}
