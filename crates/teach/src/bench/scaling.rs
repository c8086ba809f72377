//! How frame time grows with pixels, triangles and lights, with a line fitted to each.

use std::time::Instant;

use serde::Serialize;

use super::median::median;
use super::{BenchError, LinearFit, fit_line};
use lightlab_model::mesh::{self, Mesh};
use lightlab_model::scene::{Scene, Shape};
use lightlab_render::gpu::{DrawOptions, Headless, UnclampedTarget};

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
            gpu.render_image(scene, mesh, w, h, &opts, UnclampedTarget::Skipped)?;
        }
        let mut t = Vec::new();
        for _ in 0..frames.max(1) {
            let s = Instant::now();
            gpu.render_image(scene, mesh, w, h, &opts, UnclampedTarget::Skipped)?;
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
                l.kind = lightlab_model::shading::LightKind::Point {
                    position: glam::DVec3::new(2.0 * a.cos(), 2.0 * a.sin(), 2.0),
                    attenuation: lightlab_model::shading::Attenuation([1.0, 0.1, 0.05]),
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
