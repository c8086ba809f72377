//! The screen view's image: the scene rendered by [`lightlab_render::gpu::Renderer`] on eframe's own
//! wgpu device into the renderer's colour texture, which the screen view draws straight into
//! egui's render pass ([`super::view_blit`]; it is also registered as an egui texture). It is
//! re-rendered only when the scene, the drawing options (term, encoding, multisampling) or
//! the size changes. Without a wgpu render state (never in the app, only in odd test set-ups)
//! the f64 CPU renderer draws a reduced-size stand-in.

use std::time::Instant;

use egui::load::SizedTexture;

use super::meshes::MeshCache;
use super::view_blit::{BlitResources, ViewBlit};
use lightlab_model::mesh::Mesh;
use lightlab_model::scene::Scene;
use lightlab_render::gpu::{DrawOptions, Renderer, UnclampedTarget};

/// What one image depends on.
#[derive(Clone, Debug, PartialEq)]
struct Key {
    scene: Scene,
    opts: DrawOptions,
    size: [u32; 2],
}

/// Largest side rendered by the CPU stand-in (the f64 renderer is slow).
const CPU_MAX_SIDE: u32 = 360;

struct Gpu {
    state: egui_wgpu::RenderState,
    renderer: Renderer,
    /// A second renderer for PNG export at other sizes (created on first use).
    export: Option<Renderer>,
    texture: Option<egui::TextureId>,
    /// The blit's bind group for the current colour target.
    blit: Option<wgpu::BindGroup>,
    generation: u64,
}

/// The screen view's renderer and its texture.
pub struct Viewport {
    gpu: Option<Gpu>,
    cpu_texture: Option<egui::TextureHandle>,
    last: Option<Key>,
    /// Milliseconds the last render took on the CPU side (prepare + record + submit).
    pub last_render_ms: f64,
    /// Number of renders so far.
    pub renders: u64,
    /// Why the last render failed, if it did.
    pub error: Option<String>,
    adapter: String,
    /// What kind of device draws the view (None with the CPU stand-in).
    device_type: Option<wgpu::DeviceType>,
}

fn rgba_to_rgb(rgba: &[u8]) -> Vec<u8> {
    rgba.chunks_exact(4).flat_map(|p| [p[0], p[1], p[2]]).collect()
}

impl Viewport {
    /// A viewport drawing with the GPU renderer on `state`'s device, or with the CPU stand-in
    /// when there is no render state. A renderer that cannot be created is reported in
    /// [`Viewport::error`] and the CPU stand-in is used.
    pub fn new(state: Option<&egui_wgpu::RenderState>) -> Self {
        let mut error = None;
        let mut adapter = "CPU (f64 reference)".to_string();
        let mut device_type = None;
        let gpu = state.and_then(|s| match Renderer::new(&s.device, &s.queue) {
            Ok(mut renderer) => {
                // The explorer shows the RGB8 image only (the instruments read the f64
                // reference's unclamped values): the float target is not written.
                renderer.set_unclamped_target(UnclampedTarget::Skipped);
                let info = s.adapter.get_info();
                // A software rasteriser loads each uniform lane by lane; there the values are
                // compiled in while they rest (the camera orbiting), and read from uniforms
                // while they change. A hardware GPU reads uniforms at no cost and never waits
                // for a pipeline to be built.
                if info.device_type == wgpu::DeviceType::Cpu {
                    renderer.set_bake_values(lightlab_render::gpu::BakeValues::WhenResting);
                }
                let name = info.name.split(" (").next().unwrap_or(&info.name).to_string();
                adapter = format!("GPU {name} ({:?})", info.backend);
                device_type = Some(info.device_type);
                let mut egui_renderer = s.renderer.write();
                if !egui_renderer.callback_resources.contains::<BlitResources>() {
                    let blit = BlitResources::new(&s.device, s.target_format);
                    egui_renderer.callback_resources.insert(blit);
                }
                drop(egui_renderer);
                Some(Gpu {
                    state: s.clone(),
                    renderer,
                    export: None,
                    texture: None,
                    blit: None,
                    generation: 0,
                })
            }
            Err(e) => {
                error = Some(format!("GPU renderer unavailable: {e}"));
                None
            }
        });
        Self {
            gpu,
            cpu_texture: None,
            last: None,
            last_render_ms: 0.0,
            renders: 0,
            error,
            adapter,
            device_type,
        }
    }

    /// Which renderer draws the view, for the status bar.
    pub fn backend_name(&self) -> &str {
        &self.adapter
    }

    /// Whether the GPU renderer is in use.
    pub fn is_gpu(&self) -> bool {
        self.gpu.is_some()
    }

    /// The MSAA sample counts the view can use, ascending from 1 (just `[1]` with the CPU
    /// stand-in).
    pub fn sample_counts(&self) -> Vec<u32> {
        self.gpu
            .as_ref()
            .map_or_else(|| vec![1], |g| g.renderer.sample_counts().to_vec())
    }

    /// The multisampling a first start uses: see [`default_samples`].
    pub fn default_samples(&self) -> u32 {
        default_samples(self.device_type, &self.sample_counts())
    }

    /// `samples` if the GPU offers it, else 1 (a count saved on another machine).
    fn usable_samples(&self, samples: u32) -> u32 {
        match &self.gpu {
            Some(g) if g.renderer.sample_counts().contains(&samples) => samples,
            _ => 1,
        }
    }

    /// Renders if anything changed and returns the texture to show; `size` in pixels.
    pub fn update(
        &mut self,
        ctx: &egui::Context,
        meshes: &mut MeshCache,
        scene: &Scene,
        opts: DrawOptions,
        size: [u32; 2],
    ) -> Option<SizedTexture> {
        let opts = DrawOptions {
            samples: self.usable_samples(opts.samples),
            ..opts
        };
        let size = [size[0].clamp(1, 8192), size[1].clamp(1, 8192)];
        let rsize = if self.gpu.is_some() {
            size
        } else {
            let scale = (CPU_MAX_SIDE as f64 / size[0].max(size[1]) as f64).min(1.0);
            [
                ((size[0] as f64 * scale) as u32).max(1),
                ((size[1] as f64 * scale) as u32).max(1),
            ]
        };
        let key = Key {
            scene: scene.clone(),
            opts,
            size: rsize,
        };
        let fresh = match &self.gpu {
            Some(g) => g.texture.is_none(),
            None => self.cpu_texture.is_none(),
        };
        if self.last.as_ref() != Some(&key) || fresh {
            let t0 = Instant::now();
            let result = meshes
                .full(&scene.object)
                .and_then(|mesh| self.render(ctx, scene, &mesh, &opts, rsize));
            self.error = result.err();
            self.last = Some(key);
            self.renders += 1;
            self.last_render_ms = t0.elapsed().as_secs_f64() * 1e3;
        }
        let id = match &self.gpu {
            Some(g) => g.texture?,
            None => self.cpu_texture.as_ref()?.id(),
        };
        Some(SizedTexture::new(id, egui::vec2(size[0] as f32, size[1] as f32)))
    }

    fn render(
        &mut self,
        ctx: &egui::Context,
        scene: &Scene,
        mesh: &std::sync::Arc<Mesh>,
        opts: &DrawOptions,
        size: [u32; 2],
    ) -> Result<(), String> {
        match &mut self.gpu {
            Some(g) => {
                let (device, queue) = (&g.state.device, &g.state.queue);
                g.renderer.resize(device, size[0], size[1]).map_err(|e| e.to_string())?;
                g.renderer
                    .prepare_shared(device, queue, scene, mesh, opts)
                    .map_err(|e| e.to_string())?;
                let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
                    label: Some("lightlab viewport"),
                });
                g.renderer.paint(&mut encoder);
                queue.submit([encoder.finish()]);
                let view = g.renderer.color_view().ok_or("the renderer has no target")?;
                let mut egui_renderer = g.state.renderer.write();
                match g.texture {
                    None => {
                        g.texture = Some(egui_renderer.register_native_texture(device, view, wgpu::FilterMode::Linear));
                    }
                    Some(id) if g.generation != g.renderer.targets_generation() => {
                        egui_renderer.update_egui_texture_from_wgpu_texture(device, view, wgpu::FilterMode::Linear, id);
                    }
                    Some(_) => {}
                }
                if g.blit.is_none() || g.generation != g.renderer.targets_generation() {
                    g.blit = egui_renderer
                        .callback_resources
                        .get::<BlitResources>()
                        .map(|b| b.bind(device, view));
                }
                g.generation = g.renderer.targets_generation();
                Ok(())
            }
            None => {
                let cpu = lightlab_render::cpu::RenderOptions {
                    width: size[0],
                    height: size[1],
                    term: opts.term,
                };
                let rgb = lightlab_render::cpu::render(scene, mesh, &cpu).to_rgb8(scene.background, opts.encoding);
                let image = egui::ColorImage::from_rgb([size[0] as usize, size[1] as usize], &rgb);
                match &mut self.cpu_texture {
                    Some(t) => t.set(image, egui::TextureOptions::LINEAR),
                    None => {
                        self.cpu_texture =
                            Some(ctx.load_texture("lightlab-viewport", image, egui::TextureOptions::LINEAR))
                    }
                }
                Ok(())
            }
        }
    }

    /// What draws the last image straight into egui's render pass over `rect` (the GPU
    /// renderer only; `None` with the CPU stand-in, which is shown as a texture).
    pub fn blit(&self, rect: egui::Rect) -> Option<egui::PaintCallback> {
        let g = self.gpu.as_ref()?;
        let group = g.blit.clone()?;
        let tex = g.renderer.color_texture()?;
        let blit = ViewBlit {
            group,
            size: [tex.width(), tex.height()],
        };
        Some(egui_wgpu::Callback::new_paint_callback(rect, blit))
    }

    /// The pixels now shown (RGB8, width, height), read back from the GPU texture; `None`
    /// before the first render or with the CPU stand-in.
    pub fn read_rgb8(&self) -> Option<(u32, u32, Vec<u8>)> {
        let g = self.gpu.as_ref()?;
        let tex = g.renderer.color_texture()?;
        let rgba = lightlab_render::gpu::read_texture(&g.state.device, &g.state.queue, tex, 4).ok()?;
        Some((tex.width(), tex.height(), rgba_to_rgb(&rgba)))
    }

    /// Renders `scene` at `width`×`height` off screen with the same renderer (a second
    /// instance on the same device) and returns RGB8; `opts.samples` falls back to 1 where
    /// the GPU lacks it. Without a GPU, the CPU renderer (one sample).
    pub fn render_offscreen(
        &mut self,
        scene: &Scene,
        mesh: &Mesh,
        opts: &DrawOptions,
        width: u32,
        height: u32,
    ) -> Result<Vec<u8>, String> {
        let opts = DrawOptions {
            samples: self.usable_samples(opts.samples),
            ..*opts
        };
        match &mut self.gpu {
            Some(g) => {
                let (device, queue) = (&g.state.device, &g.state.queue);
                if g.export.is_none() {
                    let mut r = Renderer::new(device, queue).map_err(|e| e.to_string())?;
                    r.set_unclamped_target(UnclampedTarget::Skipped);
                    g.export = Some(r);
                }
                let r = g.export.as_mut().ok_or("no export renderer")?;
                r.resize(device, width, height).map_err(|e| e.to_string())?;
                r.prepare(device, queue, scene, mesh, &opts)
                    .map_err(|e| e.to_string())?;
                let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
                    label: Some("lightlab export"),
                });
                r.paint(&mut encoder);
                queue.submit([encoder.finish()]);
                let tex = r.color_texture().ok_or("the renderer has no target")?;
                let rgba = lightlab_render::gpu::read_texture(device, queue, tex, 4).map_err(|e| e.to_string())?;
                Ok(rgba_to_rgb(&rgba))
            }
            None => {
                let cpu = lightlab_render::cpu::RenderOptions {
                    width,
                    height,
                    term: opts.term,
                };
                Ok(lightlab_render::cpu::render(scene, mesh, &cpu).to_rgb8(scene.background, opts.encoding))
            }
        }
    }
}

/// The explorer's multisampling on a first start: 4× MSAA on a hardware GPU that offers it
/// (smooth silhouettes for next to nothing), 1 sample on a software rasteriser such as
/// lavapipe (where 4× costs 1.7–2× the frame, see docs/performance.md) or with no GPU at all.
pub fn default_samples(device_type: Option<wgpu::DeviceType>, counts: &[u32]) -> u32 {
    let software = matches!(device_type, None | Some(wgpu::DeviceType::Cpu));
    if !software && counts.contains(&4) { 4 } else { 1 }
}

#[cfg(test)]
mod tests {
    use super::default_samples;
    use wgpu::DeviceType;

    #[test]
    fn hardware_gpus_start_with_4x_msaa_software_with_1_sample() {
        assert_eq!(default_samples(Some(DeviceType::DiscreteGpu), &[1, 2, 4, 8]), 4);
        assert_eq!(default_samples(Some(DeviceType::IntegratedGpu), &[1, 4]), 4);
        assert_eq!(
            default_samples(Some(DeviceType::Cpu), &[1, 4]),
            1,
            "lavapipe, llvmpipe, WARP"
        );
        assert_eq!(default_samples(None, &[1]), 1, "the CPU stand-in");
        assert_eq!(
            default_samples(Some(DeviceType::DiscreteGpu), &[1]),
            1,
            "a GPU without 4 (never on WebGPU, but then 1)"
        );
    }
}
