//! Measuring one scene: every setting's first and median frame time and its error against the
//! reference.

use std::time::Instant;

use serde::Serialize;

use super::frame::frame;
use super::median::median;
use super::pareto::mark_pareto;
use super::reference::reference_image;
use super::{Backend, BenchError, Config, Setting, apply_setting, settings_for};
use lightlab_model::mesh;
use lightlab_model::scene::{Object, Scene};
use lightlab_render::compare::compare;
use lightlab_render::gpu::Headless;

/// What was measured for one setting.
#[derive(Clone, Debug, Serialize)]
pub struct Measurement {
    pub scene: String,
    pub setting: Setting,
    pub label: String,
    pub triangles: usize,
    pub width: u32,
    pub height: u32,
    /// The first frame of this setting (includes shader compilation when its pipeline is new).
    pub first_frame_ms: f64,
    /// Median frame time after warm-up, readback included, milliseconds.
    pub median_ms: f64,
    /// Largest channel difference from the reference, 8-bit steps.
    pub max_diff: u8,
    /// RMSE from the reference, 8-bit steps.
    pub rmse: f64,
    /// Mean FLIP error from the reference.
    pub flip_mean: f64,
    /// Share of pixels more than 4 steps off.
    pub share_over_4: f64,
    /// Precision alone: share of pixels more than 2 steps from the CPU f64 renderer at the
    /// same setting (same mesh, shading and size); edge pixels whose coverage differs make up
    /// most of it. Zero for the CPU setting itself; `None` with multisampling, which the CPU
    /// renderer does not do (its silhouette differs by design).
    pub f64_share_over_2: Option<f64>,
    /// Precision alone: the largest difference from the CPU f64 renderer at the same setting
    /// (`None` as above).
    pub f64_max_diff: Option<u8>,
    /// On the Pareto front of (time, FLIP) within its scene.
    pub pareto: bool,
}

/// Measures every setting of [`settings_for`] on one scene. `progress` is called after each
/// setting with its label. Multisampled settings whose sample count the GPU lacks are skipped
/// (their label is passed to `progress` with "skipped").
pub fn measure_scene(
    name: &str,
    scene: &Scene,
    cfg: &Config,
    mut gpu: Option<&mut Headless>,
    mut progress: impl FnMut(&str),
) -> Result<Vec<Measurement>, BenchError> {
    let base_mesh = mesh::build(&scene.object)?;
    let reference = reference_image(scene, &base_mesh, cfg.width, cfg.height)?;
    let mut rows = Vec::new();
    let sample_counts = gpu
        .as_deref()
        .map(|g| g.renderer.sample_counts().to_vec())
        .unwrap_or_default();
    for setting in settings_for(scene, cfg) {
        if setting.samples > 1 && !sample_counts.contains(&setting.samples) {
            progress(&format!("{} skipped: not on this GPU", setting.label()));
            continue;
        }
        let s = apply_setting(scene, &setting);
        let mesh = match (setting.detail, &scene.object) {
            (Some(d), Object::Shape { shape, .. }) => mesh::build_shape(*shape, d),
            _ => base_mesh.clone(),
        };
        let t0 = Instant::now();
        let first = frame(gpu.as_deref_mut(), &s, &mesh, &setting, cfg.width, cfg.height)?;
        let first_ms = t0.elapsed().as_secs_f64() * 1e3;
        let (warm, frames) = if setting.backend == Backend::Cpu {
            (1, cfg.frames.min(5))
        } else {
            (cfg.warmup, cfg.frames)
        };
        for _ in 0..warm {
            frame(gpu.as_deref_mut(), &s, &mesh, &setting, cfg.width, cfg.height)?;
        }
        let mut times = Vec::with_capacity(frames);
        for _ in 0..frames.max(1) {
            let t = Instant::now();
            frame(gpu.as_deref_mut(), &s, &mesh, &setting, cfg.width, cfg.height)?;
            times.push(t.elapsed().as_secs_f64() * 1e3);
        }
        let img = image::RgbImage::from_raw(cfg.width, cfg.height, first)
            .unwrap_or_else(|| image::RgbImage::new(cfg.width, cfg.height));
        let c = compare(&reference, &img)?;
        let (f64_share_over_2, f64_max_diff) = if setting.samples > 1 {
            (None, None)
        } else if setting.backend == Backend::Gpu {
            let cpu_setting = Setting {
                backend: Backend::Cpu,
                ..setting
            };
            let cpu = frame(None, &s, &mesh, &cpu_setting, cfg.width, cfg.height)?;
            let a = image::RgbImage::from_raw(cfg.width, cfg.height, cpu)
                .unwrap_or_else(|| image::RgbImage::new(cfg.width, cfg.height));
            let p = compare(&a, &img)?;
            (Some(p.share_over_2), Some(p.max_diff))
        } else {
            (Some(0.0), Some(0))
        };
        let label = setting.label();
        progress(&label);
        rows.push(Measurement {
            scene: name.to_string(),
            setting,
            label,
            triangles: mesh.triangle_count(),
            width: cfg.width,
            height: cfg.height,
            first_frame_ms: first_ms,
            median_ms: median(times),
            max_diff: c.max_diff,
            rmse: c.rmse,
            flip_mean: c.flip_mean,
            share_over_4: c.share_over_4,
            f64_share_over_2,
            f64_max_diff,
            pareto: false,
        });
    }
    mark_pareto(&mut rows);
    Ok(rows)
}
