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
    Config {
        width: 128,
        height: 128,
        frames: 1,
        warmup: 0,
        details: vec![],
        scales: vec![],
        msaa: vec![],
        cpu: false,
    }
}

#[test]
fn per_pixel_gpu_agrees_with_f64_on_the_default_scene() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/lecture-point-light.toml");
    let s = scene::load(path.as_ref()).unwrap();
    let mut g = gpu();
    let rows = measure_scene("lecture", &s, &small(), Some(&mut g), |_| {}).unwrap();
    let px = rows
        .iter()
        .find(|r| r.setting.backend == Backend::Gpu && r.setting.shading == Shading::Pixel && r.setting.knob == "scene")
        .unwrap();
    eprintln!(
        "per-pixel GPU vs f64: {:.3}% of pixels > 2 steps, max {} (edge pixels)",
        100.0 * px.f64_share_over_2.expect("1 sample"),
        px.f64_max_diff.expect("1 sample")
    );
    // The agreement bound of the GPU renderer: interior pixels within 2 steps; only pixels on
    // the silhouette (under 2% of a 128×128 image of a sphere) may differ more.
    assert!(
        px.f64_share_over_2.is_some_and(|v| v < 0.02),
        "{:?}",
        px.f64_share_over_2
    );
}

#[test]
fn gouraud_on_a_coarse_sphere_is_reported_clearly_worse() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/gouraud-coarse.toml");
    let s = scene::load(path.as_ref()).unwrap();
    assert_eq!(s.shading, Shading::Vertex);
    let mut g = gpu();
    let rows = measure_scene("coarse", &s, &small(), Some(&mut g), |_| {}).unwrap();
    let find = |sh: Shading| {
        rows.iter()
            .find(|r| {
                r.setting.shading == sh && r.setting.detail.is_none() && r.setting.specialised && r.setting.scale == 1.0
            })
            .unwrap()
    };
    let (v, p) = (find(Shading::Vertex), find(Shading::Pixel));
    eprintln!(
        "coarse sphere: vertex FLIP {:.4} max {}, pixel FLIP {:.4} max {}",
        v.flip_mean, v.max_diff, p.flip_mean, p.max_diff
    );
    assert!(
        v.flip_mean > 1.5 * p.flip_mean,
        "vertex {} vs pixel {}",
        v.flip_mean,
        p.flip_mean
    );
    assert!(v.max_diff as f64 > 1.2 * p.max_diff as f64);
}

#[test]
fn multisampling_is_measured_where_the_gpu_has_it_and_lowers_the_edge_error() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/lecture-point-light.toml");
    let s = scene::load(path.as_ref()).unwrap();
    let mut g = gpu();
    let counts = g.renderer.sample_counts().to_vec();
    // 3 samples exist on no GPU: that setting must be skipped, not measured or failed.
    let cfg = Config {
        msaa: vec![3, 4],
        ..small()
    };
    let mut skipped = Vec::new();
    let rows = measure_scene("lecture", &s, &cfg, Some(&mut g), |label| {
        if label.contains("skipped") {
            skipped.push(label.to_string());
        }
    })
    .unwrap();
    assert!(!counts.contains(&3));
    assert_eq!(skipped.len(), 1, "{skipped:?}");
    assert!(skipped[0].contains("msaa3"), "{skipped:?}");
    let ms: Vec<_> = rows.iter().filter(|r| r.setting.knob == "multisampling").collect();
    assert_eq!(ms.len(), 1, "only the 4-sample setting is measured");
    let (m, base) = (ms[0], rows.iter().find(|r| r.setting.knob == "scene").unwrap());
    assert_eq!(m.setting.samples, 4);
    assert!(m.label.contains("msaa4"), "{}", m.label);
    assert_eq!(
        m.f64_share_over_2, None,
        "the CPU renderer has no MSAA to compare precision with"
    );
    eprintln!(
        "msaa4: RMSE {:.3} FLIP {:.5}; 1 sample: RMSE {:.3} FLIP {:.5}",
        m.rmse, m.flip_mean, base.rmse, base.flip_mean
    );
    // The reference is supersampled 4×4: smoother edges bring the image clearly closer to it.
    assert!(
        m.rmse < 0.75 * base.rmse,
        "msaa4 RMSE {} vs 1 sample {}",
        m.rmse,
        base.rmse
    );
    assert!(
        m.flip_mean < base.flip_mean,
        "msaa4 FLIP {} vs 1 sample {}",
        m.flip_mean,
        base.flip_mean
    );
}
