//! Timing a scene's own setting only (`lightlab bench --own-setting`): no reference, no knobs,
//! no CPU renderer; what comparisons with other renderers need (`scripts/mesa-peer/run.sh`).

use std::time::Instant;

use serde::Serialize;

use super::frame::frame;
use super::median::median;
use super::{BenchError, Setting};
use lightlab_model::mesh;
use lightlab_model::scene::Scene;
use lightlab_render::gpu::Headless;

/// Frames drawn, untimed, after the first and before the timed ones.
pub const SCENE_SETTING_WARMUP: usize = 5;

/// The frame times of one scene drawn as it stands (its shading and mesh, the specialised
/// pipeline, one sample per pixel, linear encoding). A frame is recording and submitting the
/// pass, waiting for it and reading the RGB8 image back.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SceneSettingTiming {
    /// Triangles in the scene's mesh.
    pub triangles: usize,
    /// The first frame, milliseconds: it also builds the pipeline and uploads the mesh.
    pub first_ms: f64,
    /// Median of the timed frames, milliseconds.
    pub median_ms: f64,
    /// Fastest timed frame, milliseconds.
    pub min_ms: f64,
}

/// Times `scene`'s own setting at `width`×`height`: one first frame, [`SCENE_SETTING_WARMUP`]
/// untimed frames, then `frames` (at least 1) timed ones.
pub fn time_scene_setting(
    gpu: &mut Headless,
    scene: &Scene,
    width: u32,
    height: u32,
    frames: usize,
) -> Result<SceneSettingTiming, BenchError> {
    let mesh = mesh::build(&scene.object)?;
    let setting = Setting::of_scene(scene);
    let t0 = Instant::now();
    frame(Some(&mut *gpu), scene, &mesh, &setting, width, height)?;
    let first_ms = t0.elapsed().as_secs_f64() * 1e3;
    for _ in 0..SCENE_SETTING_WARMUP {
        frame(Some(&mut *gpu), scene, &mesh, &setting, width, height)?;
    }
    let mut times = Vec::with_capacity(frames.max(1));
    for _ in 0..frames.max(1) {
        let t = Instant::now();
        frame(Some(&mut *gpu), scene, &mesh, &setting, width, height)?;
        times.push(t.elapsed().as_secs_f64() * 1e3);
    }
    let min_ms = times.iter().copied().fold(f64::INFINITY, f64::min);
    Ok(SceneSettingTiming {
        triangles: mesh.triangle_count(),
        first_ms,
        median_ms: median(times),
        min_ms,
    })
}
