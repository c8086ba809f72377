//! Measuring the speed-for-accuracy trade: every knob that trades one for the other is set in
//! turn, and each setting's frame time and error against the f64 reference are measured.
//!
//! The reference is the CPU renderer in f64 with per-pixel shading, the finest mesh the shape
//! allows (512 segments), analytic normals where the shape has them, and 4×4 supersampling.
//! Error is measured on the final 8-bit images with [`crate::compare`].

mod fit;
mod own;
mod plot;

use std::time::Instant;

use serde::Serialize;

pub use fit::{LinearFit, fit_line};
pub use own::{OWN_SETTING_WARMUP, OwnTiming, time_own_setting};
pub use plot::draw_tradeoff_plot;

use crate::compare::compare;
use crate::cpu::{ReferenceOptions, RenderOptions};
use crate::gpu::{DrawOptions, Headless};
use crate::mesh::{self, Mesh};
use crate::output::Encoding;
use crate::scene::{Object, Scene, Shading, Shape};

/// Which renderer a setting uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Backend {
    /// wgpu, f32.
    Gpu,
    /// The CPU reference renderer, f64 (one sample per pixel).
    Cpu,
}

/// One point in the space of speed/accuracy knobs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Setting {
    pub backend: Backend,
    pub shading: Shading,
    /// Mesh detail for built-in shapes (`None`: the scene's own, or an OBJ).
    pub detail: Option<u32>,
    /// GPU only: the pipeline specialised to the scene (true) or the all-features one.
    pub specialised: bool,
    /// Render at `scale ×` the size, then resample to the size (2 = 2×2 supersampling).
    pub scale: f64,
    /// GPU only: samples per pixel of multisample anti-aliasing (1 = off).
    pub samples: u32,
    /// Which knob this setting varies from the scene's own setting (for the report).
    pub knob: &'static str,
}

impl Setting {
    /// The scene's own setting: the GPU, its shading and mesh, the specialised pipeline, full
    /// size, one sample per pixel.
    pub fn own(scene: &Scene) -> Setting {
        Setting {
            backend: Backend::Gpu,
            shading: scene.shading,
            detail: None,
            specialised: true,
            scale: 1.0,
            samples: 1,
            knob: "scene",
        }
    }

    /// A short human-readable label, e.g. `gpu pixel d64 spec x1`.
    pub fn label(&self) -> String {
        let b = match self.backend {
            Backend::Gpu => "gpu-f32",
            Backend::Cpu => "cpu-f64",
        };
        let d = self.detail.map(|d| format!(" d{d}")).unwrap_or_default();
        let p = if self.backend == Backend::Gpu {
            if self.specialised {
                " specialised"
            } else {
                " all-features"
            }
        } else {
            ""
        };
        let m = if self.samples > 1 {
            format!(" msaa{}", self.samples)
        } else {
            String::new()
        };
        format!("{b} {}{d}{p}{m} x{}", self.shading.name(), self.scale)
    }
}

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

/// How a benchmark run is set up.
#[derive(Clone, Debug)]
pub struct Config {
    pub width: u32,
    pub height: u32,
    /// Frames timed per setting (after `warmup`).
    pub frames: usize,
    pub warmup: usize,
    /// Mesh details tried for built-in shapes.
    pub details: Vec<u32>,
    /// Resolution scales tried (1 is always measured).
    pub scales: Vec<f64>,
    /// MSAA sample counts tried (above 1; those the GPU lacks are skipped).
    pub msaa: Vec<u32>,
    /// Also time the CPU renderer.
    pub cpu: bool,
}

impl Default for Config {
    fn default() -> Self {
        Self {
            width: 256,
            height: 256,
            frames: 15,
            warmup: 3,
            details: vec![8, 16, 32, 64, 128, 256, 512],
            scales: vec![0.5, 2.0],
            msaa: vec![2, 4, 8],
            cpu: true,
        }
    }
}

/// The settings measured for `scene`: its own, then one knob at a time.
pub fn settings_for(scene: &Scene, cfg: &Config) -> Vec<Setting> {
    let base = Setting::own(scene);
    let mut v = vec![base];
    let other = if scene.shading == Shading::Pixel {
        Shading::Vertex
    } else {
        Shading::Pixel
    };
    v.push(Setting {
        shading: other,
        knob: "shading",
        ..base
    });
    if let Object::Shape { shape, .. } = scene.object {
        let (lo, hi) = shape.detail_range();
        for &d in &cfg.details {
            if d >= lo && d <= hi {
                for sh in [Shading::Pixel, Shading::Vertex] {
                    v.push(Setting {
                        shading: sh,
                        detail: Some(d),
                        knob: "detail",
                        ..base
                    });
                }
            }
        }
    }
    v.push(Setting {
        specialised: false,
        knob: "pipeline",
        ..base
    });
    for &s in &cfg.scales {
        if s != 1.0 {
            v.push(Setting {
                scale: s,
                knob: "resolution",
                ..base
            });
        }
    }
    for &n in &cfg.msaa {
        if n > 1 {
            v.push(Setting {
                samples: n,
                knob: "multisampling",
                ..base
            });
        }
    }
    if cfg.cpu {
        v.push(Setting {
            backend: Backend::Cpu,
            knob: "backend",
            ..base
        });
    }
    v
}

/// `scene` changed to `setting`'s shading and mesh detail (the other knobs are render options,
/// not part of the scene).
pub fn apply_setting(scene: &Scene, setting: &Setting) -> Scene {
    let mut s = scene.clone();
    s.shading = setting.shading;
    if let (Some(d), Object::Shape { shape, .. }) = (setting.detail, &scene.object) {
        s.object = Object::Shape {
            shape: *shape,
            detail: d,
        };
    }
    s
}

/// Why a benchmark could not run.
#[derive(Debug, thiserror::Error)]
pub enum BenchError {
    #[error(transparent)]
    Gpu(#[from] crate::gpu::GpuError),
    #[error(transparent)]
    Mesh(#[from] crate::mesh::MeshError),
    #[error(transparent)]
    Compare(#[from] crate::compare::CompareError),
}

/// The reference image of `scene` at the configured size (see the module docs).
pub fn reference_image(
    scene: &Scene,
    mesh_of_scene: &Mesh,
    width: u32,
    height: u32,
) -> Result<image::RgbImage, BenchError> {
    let fine = match scene.object {
        Object::Shape {
            shape: s @ (Shape::Sphere | Shape::Torus | Shape::Cylinder),
            ..
        } => mesh::build_shape(s, 512),
        _ => mesh_of_scene.clone(),
    };
    let opts = RenderOptions {
        width,
        height,
        ..Default::default()
    };
    let rgb = crate::cpu::render_reference(
        scene,
        &fine,
        &opts,
        &ReferenceOptions {
            analytic_normals: true,
            supersample: 4,
        },
        Encoding::Linear,
    );
    Ok(image::RgbImage::from_raw(width, height, rgb).unwrap_or_else(|| image::RgbImage::new(width, height)))
}

/// Resamples `src` (`sw×sh`) to `w×h`: box filter when shrinking by an integer factor, nearest
/// neighbour otherwise.
fn resample(src: &[u8], sw: u32, sh: u32, w: u32, h: u32) -> Vec<u8> {
    let mut out = Vec::with_capacity((w * h * 3) as usize);
    if sw >= w && sw.is_multiple_of(w) && sh.is_multiple_of(h) && sw / w == sh / h {
        let k = (sw / w) as usize;
        for y in 0..h as usize {
            for x in 0..w as usize {
                for c in 0..3 {
                    let mut acc = 0u32;
                    for j in 0..k {
                        for i in 0..k {
                            acc += src[((y * k + j) * sw as usize + x * k + i) * 3 + c] as u32;
                        }
                    }
                    out.push(((acc as f64) / (k * k) as f64).round() as u8);
                }
            }
        }
    } else {
        for y in 0..h {
            for x in 0..w {
                let (sx, sy) = ((x * sw / w).min(sw - 1), (y * sh / h).min(sh - 1));
                let i = ((sy * sw + sx) * 3) as usize;
                out.extend_from_slice(&src[i..i + 3]);
            }
        }
    }
    out
}

fn median(mut v: Vec<f64>) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Renders one frame of `setting`; returns RGB8 at the configured size.
fn frame(
    gpu: Option<&mut Headless>,
    scene: &Scene,
    mesh: &Mesh,
    setting: &Setting,
    w: u32,
    h: u32,
) -> Result<Vec<u8>, BenchError> {
    let (rw, rh) = (
        ((w as f64 * setting.scale).round() as u32).max(1),
        ((h as f64 * setting.scale).round() as u32).max(1),
    );
    let rgb = match setting.backend {
        Backend::Gpu => {
            let g = gpu.ok_or(crate::gpu::GpuError::NoAdapter {
                details: "no GPU context was given to the benchmark".into(),
            })?;
            let opts = DrawOptions {
                specialised: setting.specialised,
                samples: setting.samples,
                ..Default::default()
            };
            g.render_image(scene, mesh, rw, rh, &opts, false)?.rgb8
        }
        Backend::Cpu => crate::cpu::render(
            scene,
            mesh,
            &RenderOptions {
                width: rw,
                height: rh,
                ..Default::default()
            },
        )
        .to_rgb8(scene.background, Encoding::Linear),
    };
    Ok(if (rw, rh) == (w, h) {
        rgb
    } else {
        resample(&rgb, rw, rh, w, h)
    })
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

/// Marks the settings no other setting beats on both time and FLIP error.
pub fn mark_pareto(rows: &mut [Measurement]) {
    let pts: Vec<(f64, f64)> = rows.iter().map(|r| (r.median_ms, r.flip_mean)).collect();
    for (i, r) in rows.iter_mut().enumerate() {
        let (t, e) = pts[i];
        r.pareto = !pts
            .iter()
            .enumerate()
            .any(|(j, &(t2, e2))| j != i && t2 <= t && e2 <= e && (t2 < t || e2 < e));
    }
}

/// How frame time grows with one quantity.
#[derive(Clone, Debug, Serialize)]
pub struct Scaling {
    /// What was varied: "pixels", "triangles" or "lights".
    pub quantity: &'static str,
    /// (value, median ms) pairs.
    pub points: Vec<(f64, f64)>,
    /// Least-squares line through them: ms = intercept + slope·value.
    pub fit: LinearFit,
}

/// Frame time (GPU, specialised, per-pixel) against pixels, triangles and number of lights,
/// on a sphere lit by point lights.
pub fn measure_scaling(
    gpu: &mut Headless,
    frames: usize,
    mut progress: impl FnMut(&str),
) -> Result<Vec<Scaling>, BenchError> {
    let mut out = Vec::new();
    let time = |gpu: &mut Headless, scene: &Scene, mesh: &Mesh, w: u32, h: u32| -> Result<f64, BenchError> {
        let opts = DrawOptions::default();
        for _ in 0..2 {
            gpu.render_image(scene, mesh, w, h, &opts, false)?;
        }
        let mut t = Vec::new();
        for _ in 0..frames.max(1) {
            let s = Instant::now();
            gpu.render_image(scene, mesh, w, h, &opts, false)?;
            t.push(s.elapsed().as_secs_f64() * 1e3);
        }
        Ok(median(t))
    };
    let scene = Scene::default();
    let mesh = mesh::build(&scene.object)?;
    let mut pts = Vec::new();
    for side in [128u32, 256, 512, 768, 1024] {
        pts.push(((side * side) as f64, time(gpu, &scene, &mesh, side, side)?));
        progress(&format!("pixels {side}x{side}"));
    }
    out.push(Scaling {
        quantity: "pixels",
        fit: fit_line(&pts),
        points: pts,
    });
    let mut pts = Vec::new();
    for d in [16u32, 64, 128, 256, 512, 1024] {
        let m = mesh::build_shape(Shape::Sphere, d);
        pts.push((m.triangle_count() as f64, time(gpu, &scene, &m, 256, 256)?));
        progress(&format!("triangles {}", m.triangle_count()));
    }
    out.push(Scaling {
        quantity: "triangles",
        fit: fit_line(&pts),
        points: pts,
    });
    let mut pts = Vec::new();
    for n in [1usize, 2, 4, 8, 16, 32, 64] {
        let mut s = scene.clone();
        s.lights = (0..n)
            .map(|i| {
                let a = i as f64 / n as f64 * std::f64::consts::TAU;
                let mut l = scene.lights[0];
                l.kind = crate::shading::LightKind::Point {
                    position: glam::DVec3::new(2.0 * a.cos(), 2.0 * a.sin(), 2.0),
                    attenuation: crate::shading::Attenuation([1.0, 0.1, 0.05]),
                };
                l.diffuse /= n as f64;
                l.specular /= n as f64;
                l
            })
            .collect();
        pts.push((n as f64, time(gpu, &s, &mesh, 512, 512)?));
        progress(&format!("lights {n}"));
    }
    out.push(Scaling {
        quantity: "lights",
        fit: fit_line(&pts),
        points: pts,
    });
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resample_box_and_nearest() {
        // 2×2 → 1×1 averages; 1×1 → 2×2 repeats.
        let src = [0u8, 0, 0, 255, 255, 255, 255, 255, 255, 0, 0, 0];
        assert_eq!(resample(&src, 2, 2, 1, 1), vec![128, 128, 128]);
        assert_eq!(
            resample(&[9, 8, 7], 1, 1, 2, 2),
            vec![9, 8, 7, 9, 8, 7, 9, 8, 7, 9, 8, 7]
        );
    }

    #[test]
    fn pareto_front() {
        let mk = |t: f64, e: f64| Measurement {
            scene: String::new(),
            setting: Setting {
                backend: Backend::Gpu,
                shading: Shading::Pixel,
                detail: None,
                specialised: true,
                scale: 1.0,
                samples: 1,
                knob: "",
            },
            label: String::new(),
            triangles: 0,
            width: 1,
            height: 1,
            first_frame_ms: 0.0,
            median_ms: t,
            max_diff: 0,
            rmse: 0.0,
            flip_mean: e,
            share_over_4: 0.0,
            f64_share_over_2: None,
            f64_max_diff: None,
            pareto: false,
        };
        let mut rows = vec![mk(1.0, 0.5), mk(2.0, 0.1), mk(3.0, 0.2), mk(0.5, 0.9)];
        mark_pareto(&mut rows);
        assert_eq!(
            rows.iter().map(|r| r.pareto).collect::<Vec<_>>(),
            vec![true, true, false, true]
        );
    }
}
