//! One frame of a setting, on the GPU or the CPU renderer, at the benchmark's size.

use super::resample::resample;
use super::{Backend, BenchError, Setting};
use lightlab_model::mesh::Mesh;
use lightlab_model::scene::Scene;
use lightlab_render::cpu::RenderOptions;
use lightlab_render::gpu::{DrawOptions, Headless, UnclampedTarget};
use lightlab_render::output::Encoding;

/// Renders one frame of `setting`; returns RGB8 at the configured size.
pub(super) fn frame(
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
            let g = gpu.ok_or(lightlab_render::gpu::GpuError::NoAdapter {
                details: "no GPU context was given to the benchmark".into(),
            })?;
            let opts = DrawOptions {
                specialised: setting.specialised,
                samples: setting.samples,
                ..Default::default()
            };
            g.render_image(scene, mesh, rw, rh, &opts, UnclampedTarget::Skipped)?
                .rgb8
        }
        Backend::Cpu => lightlab_render::cpu::render(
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
