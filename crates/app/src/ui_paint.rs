//! The explorer's window painted by lightlab's own pipeline (`shaders/ui_paint.wgsl`): at the
//! end of each egui pass the frame's shapes are tessellated exactly as eframe would tessellate
//! them, and the meshes are handed to egui-wgpu as paint callbacks that draw them, in order,
//! with the same vertex arithmetic, texture filtering and premultiplied-alpha blending as
//! egui-wgpu's own pipeline with dithering off (the explorer's setting). egui's textures (the
//! font atlas, the instruments' images) are kept here, from the frames' texture changes.
//! Meshes on textures registered with egui-wgpu directly (`TextureId::User`) and other paint
//! callbacks pass through to egui-wgpu unchanged, in their place in the drawing order.
//!
//! Why: egui-wgpu's fragment shader chooses at run time between the GPU's texture filtering
//! and a filtering of its own, and whether to dither. A GPU takes one side of such a branch;
//! a software rasteriser (llvmpipe, lavapipe's) runs both sides for every block of pixels, so
//! every pixel of the window paid for four texel loads and their wrapping arithmetic it
//! never used. The picture is the same pixel for pixel (`tests/ui/ui_paint.rs`); the frame
//! cost is in `docs/performance.md`.

use std::collections::HashMap;
use std::ops::Range;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};

use egui::epaint::textures::{TextureFilter, TextureOptions, TextureWrapMode};
use egui::epaint::{ClippedPrimitive, ClippedShape, ImageData, ImageDelta, Mesh, Primitive, TextureId, Vertex};
use egui_wgpu::{CallbackResources, CallbackTrait, ScreenDescriptor};

use super::view_blit::{image_group, image_layout};

/// The window's WGSL (`shaders/ui_paint.wgsl`).
pub const UI_PAINT_WGSL: &str = include_str!("../../../shaders/ui_paint.wgsl");

/// The shader's uniform (`ScreenUniform` in `shaders/ui_paint.wgsl`): the window's size in
/// egui points, the unit of egui's vertex positions.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct ScreenUniform {
    /// Width and height of the window, points (pixels ÷ pixels per point).
    pub size_in_points: [f32; 2],
    /// Padding to 16 bytes (a uniform buffer's binding unit).
    pub pad: [f32; 2],
}

/// Paints `ctx`'s window with lightlab's pipeline from now on: its GPU resources go into the
/// callback resources of `state`'s egui renderer (the one that draws the window), and the
/// plugin that regroups each frame's shapes into `ctx`. Install it before `ctx`'s first
/// frame ends: the textures are kept from the changes of the frames it sees, and the first
/// frame makes the font atlas.
pub fn install(ctx: &egui::Context, state: &egui_wgpu::RenderState) {
    let mut renderer = state.renderer.write();
    if !renderer.callback_resources.contains::<UiPaintResources>() {
        let resources = UiPaintResources::new(&state.device, state.target_format);
        renderer.callback_resources.insert(resources);
    }
    drop(renderer);
    ctx.add_plugin(UiPaint::default());
}

/// Texture changes taken from the frames' output, applied by the next paint.
#[derive(Default)]
struct Pending {
    /// New textures and changed regions, in the order egui made them.
    sets: Vec<(TextureId, ImageDelta)>,
    /// Textures egui no longer uses after the frame that listed them.
    frees: Vec<TextureId>,
}

fn lock(pending: &Mutex<Pending>) -> MutexGuard<'_, Pending> {
    pending.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// The egui plugin: takes each pass's shapes and texture changes before eframe sees them.
#[derive(Default)]
struct UiPaint {
    pending: Arc<Mutex<Pending>>,
}

/// The rect of the callbacks, points: larger than any window, so that it covers the whole of
/// whichever viewport the pass is for (egui-wgpu keeps a callback's viewport and scissor inside
/// the target).
const COVER: egui::Rect = egui::Rect::from_min_max(egui::Pos2::ZERO, egui::pos2(1.0e5, 1.0e5));

/// Each frame's number, so that a paint never draws another frame's meshes.
static FRAMES: AtomicU64 = AtomicU64::new(1);

impl egui::Plugin for UiPaint {
    fn debug_name(&self) -> &'static str {
        "lightlab ui paint"
    }

    fn output_hook(&mut self, ctx: &egui::Context, output: &mut egui::FullOutput) {
        // egui-wgpu keeps the font atlas's changes too (the image is shared, not copied), so
        // that what is added to the output after this hook (egui_kittest's pointer) is still
        // drawn; every other image (the instruments' change while the view moves) is uploaded
        // once, here.
        {
            let delta = &mut output.textures_delta;
            let mut pending = lock(&self.pending);
            for (id, deltas) in &delta.set {
                pending.sets.extend(deltas.iter().map(|d| (*id, d.clone())));
            }
            delta.set.retain(|id, _| *id == TextureId::default());
            pending.frees.extend(delta.free.iter().copied());
        }
        let primitives = ctx.tessellate(std::mem::take(&mut output.shapes), output.pixels_per_point);
        output.shapes = regroup(primitives, COVER, &self.pending);
    }
}

/// One frame's meshes, in the batches its callbacks draw.
struct FrameMeshes {
    id: u64,
    pending: Arc<Mutex<Pending>>,
    batches: Vec<Vec<(egui::Rect, Mesh)>>,
}

/// The shapes handed to eframe for `primitives`: each run of meshes on egui's own textures
/// becomes one callback drawing them, over `screen` (points, covering the window); anything else keeps
/// its place between them. The first callback, always there, applies the texture changes and
/// uploads every batch.
fn regroup(primitives: Vec<ClippedPrimitive>, screen: egui::Rect, pending: &Arc<Mutex<Pending>>) -> Vec<ClippedShape> {
    // Each entry: Ok(batch index) or Err(a shape passed through).
    let mut order: Vec<Result<usize, ClippedShape>> = vec![Ok(0)];
    let mut batches: Vec<Vec<(egui::Rect, Mesh)>> = vec![Vec::new()];
    for ClippedPrimitive { clip_rect, primitive } in primitives {
        match primitive {
            Primitive::Mesh(mesh) if matches!(mesh.texture_id, TextureId::Managed(_)) => {
                if !matches!(order.last(), Some(Ok(_))) {
                    order.push(Ok(batches.len()));
                    batches.push(Vec::new());
                }
                if let Some(batch) = batches.last_mut() {
                    batch.push((clip_rect, mesh));
                }
            }
            Primitive::Mesh(mesh) => order.push(Err(ClippedShape::new(clip_rect, egui::Shape::Mesh(Arc::new(mesh))))),
            Primitive::Callback(callback) => {
                order.push(Err(ClippedShape::new(clip_rect, egui::Shape::Callback(callback))))
            }
        }
    }
    let frame = Arc::new(FrameMeshes {
        id: FRAMES.fetch_add(1, Ordering::Relaxed),
        pending: Arc::clone(pending),
        batches,
    });
    order
        .into_iter()
        .map(|entry| match entry {
            Ok(index) => {
                let batch = UiBatch {
                    frame: Arc::clone(&frame),
                    index,
                };
                let callback = egui_wgpu::Callback::new_paint_callback(screen, batch);
                ClippedShape::new(screen, egui::Shape::Callback(callback))
            }
            Err(shape) => shape,
        })
        .collect()
}

/// One draw: a mesh's indices, where its vertices start, its texture and its scissor.
struct Draw {
    indices: Range<u32>,
    base_vertex: i32,
    texture: TextureId,
    /// x, y, width, height in pixels, inside the window.
    scissor: [u32; 4],
}

/// An egui texture on the GPU with the bind group that samples it as its options say.
struct UiTexture {
    texture: wgpu::Texture,
    options: TextureOptions,
    group: wgpu::BindGroup,
}

/// What the window's painting keeps between frames, in egui-wgpu's callback resources.
pub struct UiPaintResources {
    pipeline: wgpu::RenderPipeline,
    texture_layout: wgpu::BindGroupLayout,
    screen_buffer: wgpu::Buffer,
    screen_group: wgpu::BindGroup,
    samplers: HashMap<TextureOptions, wgpu::Sampler>,
    textures: HashMap<TextureId, UiTexture>,
    /// Freed at the next paint (egui may draw a texture in the frame that frees it).
    to_free: Vec<TextureId>,
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    /// The frame whose meshes are uploaded, and its draws, batch by batch.
    frame: u64,
    draws: Vec<Vec<Draw>>,
}

impl UiPaintResources {
    /// The pipeline for egui's render pass on `device`: colour `format` (the window's), one
    /// sample, no depth attachment (lightlab's eframe options and egui_kittest's pass).
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("lightlab ui paint"),
            source: wgpu::ShaderSource::Wgsl(UI_PAINT_WGSL.into()),
        });
        let screen_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("lightlab ui paint screen"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: wgpu::BufferSize::new(std::mem::size_of::<ScreenUniform>() as u64),
                },
                count: None,
            }],
        });
        let texture_layout = image_layout(device, "lightlab ui paint texture");
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("lightlab ui paint"),
            bind_group_layouts: &[Some(&screen_layout), Some(&texture_layout)],
            immediate_size: 0,
        });
        let constants = [("SRGB_FRAMEBUFFER", if format.is_srgb() { 1.0 } else { 0.0 })];
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("lightlab ui paint"),
            layout: Some(&layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_ui"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: std::mem::size_of::<Vertex>() as u64,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &wgpu::vertex_attr_array![0 => Float32x2, 1 => Float32x2, 2 => Uint32],
                })],
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs_ui"),
                compilation_options: wgpu::PipelineCompilationOptions {
                    constants: &constants,
                    zero_initialize_workgroup_memory: false,
                },
                targets: &[Some(wgpu::ColorTargetState {
                    format,
                    // Premultiplied alpha over what is below, as egui blends.
                    blend: Some(wgpu::BlendState {
                        color: wgpu::BlendComponent {
                            src_factor: wgpu::BlendFactor::One,
                            dst_factor: wgpu::BlendFactor::OneMinusSrcAlpha,
                            operation: wgpu::BlendOperation::Add,
                        },
                        alpha: wgpu::BlendComponent {
                            src_factor: wgpu::BlendFactor::OneMinusDstAlpha,
                            dst_factor: wgpu::BlendFactor::One,
                            operation: wgpu::BlendOperation::Add,
                        },
                    }),
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        let screen_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("lightlab ui paint screen"),
            size: std::mem::size_of::<ScreenUniform>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let screen_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("lightlab ui paint screen"),
            layout: &screen_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: screen_buffer.as_entire_binding(),
            }],
        });
        Self {
            pipeline,
            texture_layout,
            screen_buffer,
            screen_group,
            samplers: HashMap::new(),
            textures: HashMap::new(),
            to_free: Vec::new(),
            vertices: vertex_buffer(device, 1 << 16),
            indices: index_buffer(device, 1 << 16),
            frame: 0,
            draws: Vec::new(),
        }
    }

    /// Frees what earlier frames gave up (when this paint is of a new frame: a frame painted
    /// again still draws what it freed), then applies `pending`'s texture changes.
    fn apply(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, pending: Pending, new_frame: bool) {
        if new_frame {
            for id in std::mem::take(&mut self.to_free) {
                self.textures.remove(&id);
            }
        }
        for (id, delta) in &pending.sets {
            self.set_texture(device, queue, *id, delta);
        }
        self.to_free.extend(pending.frees);
    }

    /// A new texture (`delta.pos` is `None`) or a changed region of one. A change that does
    /// not fit (an unknown texture, a region outside it, pixels that do not match the size)
    /// is left out rather than drawn wrong.
    fn set_texture(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, id: TextureId, delta: &ImageDelta) {
        let ImageData::Color(image) = &delta.image;
        let [w, h] = image.size;
        if w == 0 || h == 0 || w * h != image.pixels.len() {
            return;
        }
        let (Ok(w), Ok(h)) = (u32::try_from(w), u32::try_from(h)) else {
            return;
        };
        let origin = match delta.pos {
            None => {
                let max = device.limits().max_texture_dimension_2d;
                if w > max || h > max {
                    return;
                }
                let texture = device.create_texture(&wgpu::TextureDescriptor {
                    label: Some("lightlab ui texture"),
                    size: wgpu::Extent3d {
                        width: w,
                        height: h,
                        depth_or_array_layers: 1,
                    },
                    mip_level_count: 1,
                    sample_count: 1,
                    dimension: wgpu::TextureDimension::D2,
                    format: wgpu::TextureFormat::Rgba8Unorm,
                    usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
                    view_formats: &[],
                });
                self.keep(device, id, texture, delta.options);
                wgpu::Origin3d::ZERO
            }
            Some([x, y]) => {
                let Some(t) = self.textures.get(&id) else {
                    return;
                };
                let (Ok(x), Ok(y)) = (u32::try_from(x), u32::try_from(y)) else {
                    return;
                };
                let fits = x.checked_add(w).is_some_and(|r| r <= t.texture.width())
                    && y.checked_add(h).is_some_and(|b| b <= t.texture.height());
                if !fits {
                    return;
                }
                if t.options != delta.options {
                    let texture = t.texture.clone();
                    self.keep(device, id, texture, delta.options);
                }
                wgpu::Origin3d { x, y, z: 0 }
            }
        };
        let Some(t) = self.textures.get(&id) else {
            return;
        };
        queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &t.texture,
                mip_level: 0,
                origin,
                aspect: wgpu::TextureAspect::All,
            },
            bytemuck::cast_slice(&image.pixels),
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(4 * w),
                rows_per_image: Some(h),
            },
            wgpu::Extent3d {
                width: w,
                height: h,
                depth_or_array_layers: 1,
            },
        );
    }

    /// Keeps `texture` as `id`'s, sampled as `options` say.
    fn keep(&mut self, device: &wgpu::Device, id: TextureId, texture: wgpu::Texture, options: TextureOptions) {
        let group = self.bind(device, &texture, options);
        self.textures.insert(
            id,
            UiTexture {
                texture,
                options,
                group,
            },
        );
    }

    /// The bind group sampling `texture` with `options`' filters and wrapping.
    fn bind(&mut self, device: &wgpu::Device, texture: &wgpu::Texture, options: TextureOptions) -> wgpu::BindGroup {
        let sampler = self.samplers.entry(options).or_insert_with(|| sampler(device, options));
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        image_group(device, "lightlab ui texture", &self.texture_layout, &view, sampler)
    }

    /// Uploads every batch of `frame` into one vertex and one index buffer and records the
    /// draws; the window is `screen`.
    fn upload(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, screen: &ScreenDescriptor, frame: &FrameMeshes) {
        let ppp = screen.pixels_per_point;
        let [sw, sh] = screen.size_in_pixels;
        let uniform = ScreenUniform {
            size_in_points: [sw as f32 / ppp, sh as f32 / ppp],
            pad: [0.0; 2],
        };
        queue.write_buffer(&self.screen_buffer, 0, bytemuck::bytes_of(&uniform));
        let meshes = frame.batches.iter().flatten();
        let (nv, ni) = meshes.fold((0usize, 0usize), |(v, i), (_, m)| {
            (v + m.vertices.len(), i + m.indices.len())
        });
        let mut vertices: Vec<Vertex> = Vec::with_capacity(nv);
        let mut indices: Vec<u32> = Vec::with_capacity(ni);
        let mut draws = Vec::with_capacity(frame.batches.len());
        for batch in &frame.batches {
            let mut list = Vec::with_capacity(batch.len());
            for (clip, mesh) in batch {
                let scissor = scissor(*clip, ppp, [sw, sh]);
                let (Ok(base_vertex), Ok(first)) = (i32::try_from(vertices.len()), u32::try_from(indices.len())) else {
                    break;
                };
                if scissor[2] == 0 || scissor[3] == 0 || mesh.indices.is_empty() {
                    continue;
                }
                vertices.extend_from_slice(&mesh.vertices);
                indices.extend_from_slice(&mesh.indices);
                let Ok(last) = u32::try_from(indices.len()) else {
                    break;
                };
                list.push(Draw {
                    indices: first..last,
                    base_vertex,
                    texture: mesh.texture_id,
                    scissor,
                });
            }
            draws.push(list);
        }
        let vertex_bytes: &[u8] = bytemuck::cast_slice(&vertices);
        let index_bytes: &[u8] = bytemuck::cast_slice(&indices);
        if vertex_bytes.len() as u64 > self.vertices.size() {
            self.vertices = vertex_buffer(device, (vertex_bytes.len() as u64).next_power_of_two());
        }
        if index_bytes.len() as u64 > self.indices.size() {
            self.indices = index_buffer(device, (index_bytes.len() as u64).next_power_of_two());
        }
        if !vertex_bytes.is_empty() {
            queue.write_buffer(&self.vertices, 0, vertex_bytes);
        }
        if !index_bytes.is_empty() {
            queue.write_buffer(&self.indices, 0, index_bytes);
        }
        self.frame = frame.id;
        self.draws = draws;
    }
}

/// A buffer of `size` bytes for `usage` (vertices or indices) that the queue writes.
fn buffer(device: &wgpu::Device, label: &str, usage: wgpu::BufferUsages, size: u64) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size,
        usage: usage | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

fn vertex_buffer(device: &wgpu::Device, size: u64) -> wgpu::Buffer {
    buffer(device, "lightlab ui vertices", wgpu::BufferUsages::VERTEX, size)
}

fn index_buffer(device: &wgpu::Device, size: u64) -> wgpu::Buffer {
    buffer(device, "lightlab ui indices", wgpu::BufferUsages::INDEX, size)
}

/// The sampler egui's `options` ask for (egui's textures have no mipmaps).
fn sampler(device: &wgpu::Device, options: TextureOptions) -> wgpu::Sampler {
    let filter = |f: TextureFilter| match f {
        TextureFilter::Nearest => wgpu::FilterMode::Nearest,
        TextureFilter::Linear => wgpu::FilterMode::Linear,
    };
    let address = match options.wrap_mode {
        TextureWrapMode::ClampToEdge => wgpu::AddressMode::ClampToEdge,
        TextureWrapMode::Repeat => wgpu::AddressMode::Repeat,
        TextureWrapMode::MirroredRepeat => wgpu::AddressMode::MirrorRepeat,
    };
    device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("lightlab ui texture"),
        mag_filter: filter(options.magnification),
        min_filter: filter(options.minification),
        address_mode_u: address,
        address_mode_v: address,
        ..Default::default()
    })
}

/// `clip` (points) as a scissor in pixels (x, y, width, height): rounded to whole pixels and
/// kept inside the `target`, as egui-wgpu does; width or height 0 when nothing is left.
pub fn scissor(clip: egui::Rect, pixels_per_point: f32, target: [u32; 2]) -> [u32; 4] {
    // `as u32` saturates: negative and NaN coordinates become 0.
    let px = |v: f32| (v * pixels_per_point).round() as u32;
    let x0 = px(clip.min.x).min(target[0]);
    let y0 = px(clip.min.y).min(target[1]);
    let x1 = px(clip.max.x).clamp(x0, target[0]);
    let y1 = px(clip.max.y).clamp(y0, target[1]);
    [x0, y0, x1 - x0, y1 - y0]
}

/// One run of meshes of a frame, drawn as a paint callback in its place among the shapes.
struct UiBatch {
    frame: Arc<FrameMeshes>,
    index: usize,
}

impl CallbackTrait for UiBatch {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        screen: &ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if self.index == 0
            && let Some(r) = resources.get_mut::<UiPaintResources>()
        {
            let pending = std::mem::take(&mut *lock(&self.frame.pending));
            let new_frame = r.frame != self.frame.id;
            r.apply(device, queue, pending, new_frame);
            r.upload(device, queue, screen, &self.frame);
        }
        Vec::new()
    }

    fn paint(
        &self,
        info: egui::PaintCallbackInfo,
        render_pass: &mut wgpu::RenderPass<'static>,
        resources: &CallbackResources,
    ) {
        let Some(r) = resources.get::<UiPaintResources>() else {
            return;
        };
        if r.frame != self.frame.id {
            return;
        }
        let Some(draws) = r.draws.get(self.index).filter(|d| !d.is_empty()) else {
            return;
        };
        let [w, h] = info.screen_size_px;
        if w == 0 || h == 0 {
            return;
        }
        render_pass.set_viewport(0.0, 0.0, w as f32, h as f32, 0.0, 1.0);
        render_pass.set_pipeline(&r.pipeline);
        render_pass.set_bind_group(0, &r.screen_group, &[]);
        render_pass.set_vertex_buffer(0, r.vertices.slice(..));
        render_pass.set_index_buffer(r.indices.slice(..), wgpu::IndexFormat::Uint32);
        for d in draws {
            let Some(t) = r.textures.get(&d.texture) else {
                continue;
            };
            let [x, y, sw, sh] = d.scissor;
            render_pass.set_scissor_rect(x, y, sw, sh);
            render_pass.set_bind_group(1, &t.group, &[]);
            render_pass.draw_indexed(d.indices.clone(), d.base_vertex, 0..1);
        }
        render_pass.set_scissor_rect(0, 0, w, h);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_scissor_is_the_clip_rounded_to_pixels_and_kept_inside_the_window() {
        let r = |x0: f32, y0: f32, x1: f32, y1: f32| egui::Rect::from_min_max(egui::pos2(x0, y0), egui::pos2(x1, y1));
        assert_eq!(scissor(r(10.2, 20.6, 100.4, 50.5), 1.0, [1280, 800]), [10, 21, 90, 30]);
        assert_eq!(scissor(r(10.0, 20.0, 100.0, 50.0), 1.5, [1280, 800]), [15, 30, 135, 45]);
        assert_eq!(
            scissor(r(-50.0, -5.0, 2000.0, 900.0), 1.0, [1280, 800]),
            [0, 0, 1280, 800]
        );
        assert_eq!(
            scissor(r(1300.0, 10.0, 1400.0, 20.0), 1.0, [1280, 800]),
            [1280, 10, 0, 10]
        );
        assert_eq!(scissor(egui::Rect::NOTHING, 1.0, [1280, 800])[2..], [0, 0]);
        assert_eq!(scissor(r(f32::NAN, 0.0, 10.0, 10.0), 1.0, [1280, 800]), [0, 0, 10, 10]);
    }

    #[test]
    fn the_uniform_is_one_binding_unit() {
        assert_eq!(std::mem::size_of::<ScreenUniform>(), 16);
        assert_eq!(std::mem::size_of::<Vertex>(), 20);
    }
}
