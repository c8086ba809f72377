//! The one GPU renderer, shared by the headless path and the explorer: [`Renderer::new`],
//! [`Renderer::resize`], [`Renderer::prepare`], [`Renderer::paint`], in the order they are
//! called. The targets live in `targets.rs`, the mesh buffers in `mesh_upload.rs`.

use bytemuck::Zeroable;

use super::GpuError;
use super::mesh_upload::{GpuMesh, mesh_fingerprint};
use super::pipeline::{PipelineKey, Pipelines};
use super::shader_source::Baked;
use super::targets::{COLOR_FORMAT, Capabilities, Sampled, Targets};
use super::uniforms::{FrameUniforms, LightsUniform};
use crate::output::{Encoding, encode_channel};
use lightlab_model::mesh::Mesh;
use lightlab_model::scene::{MAX_LIGHTS, Scene, Shading};
use lightlab_model::shading::Term;

/// What to draw besides the scene itself.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DrawOptions {
    /// Which term of the model the image shows.
    pub term: Term,
    /// How the colour target stores intensities.
    pub encoding: Encoding,
    /// Use the pipeline specialised for the scene (true) or the all-features one (false).
    pub specialised: bool,
    /// Samples per pixel of multisample anti-aliasing (MSAA): 1 is off; otherwise one of
    /// [`Renderer::sample_counts`] (4 on every WebGPU device). Lighting is still computed once
    /// per pixel and fragment; only coverage and depth are sampled more often, so edges are
    /// smoothed. With more than 1 sample the pass does not draw the unclamped target (see
    /// [`crate::gpu::Headless::render_image`] for reading it anyway).
    pub samples: u32,
}

impl Default for DrawOptions {
    /// The full model, linear encoding, specialised pipeline.
    fn default() -> Self {
        DrawOptions {
            term: Term::Full,
            encoding: Encoding::Linear,
            specialised: true,
            samples: 1,
        }
    }
}

/// When a renderer compiles the scene's light and material values into its pipeline
/// ([`Renderer::set_bake_values`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum BakeValues {
    /// Always read them from uniforms: no pipeline is built for a change of value (right where
    /// uniform loads are cheap, as on a hardware GPU).
    #[default]
    Never,
    /// Every frame: right for a headless render of fixed settings.
    Always,
    /// When they are the same as in the previous frame: an interactive view on a software
    /// rasteriser, where the camera orbits with the values at rest (baked) and a dragged
    /// slider changes them every frame (uniforms, no pipeline per frame).
    WhenResting,
}

/// Whether a pass draws the unclamped target ([`Renderer::set_unclamped_target`]) and, for
/// [`crate::gpu::Headless::render_image`], reads it back.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum UnclampedTarget {
    /// Drawn (and read back by the headless renderer).
    #[default]
    Drawn,
    /// Not written at all.
    Skipped,
}

/// Draws a [`Scene`] into its own colour, unclamped and depth targets.
///
/// Use: [`Renderer::new`] once per device, [`Renderer::resize`] whenever the image size
/// changes, [`Renderer::prepare`] after every edit (cheap when nothing but uniforms changed),
/// [`Renderer::paint`] to record the pass, then show [`Renderer::color_view`] or read it back.
#[derive(Debug)]
pub struct Renderer {
    pipelines: Pipelines,
    frame_buffer: wgpu::Buffer,
    lights_buffer: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    targets: Option<Targets>,
    targets_generation: u64,
    mesh: Option<GpuMesh>,
    mesh_fingerprint: Option<u64>,
    /// The shared mesh last prepared with [`Renderer::prepare_shared`]: while this clone is
    /// held nobody can change that mesh, so the same pointer means the same content.
    shared_mesh: Option<std::sync::Arc<Mesh>>,
    /// `Mesh::bounds` of the uploaded mesh (centre, radius), for the camera's near/far planes.
    mesh_bounds: (glam::DVec3, f64),
    /// `Mesh::encloses_volume` of the uploaded mesh.
    mesh_closed: bool,
    mesh_convex: bool,
    mesh_uploads: usize,
    /// Whether the pass draws the unclamped target (see [`Renderer::set_unclamped_target`]).
    unclamped_target: UnclampedTarget,
    /// When specialised pipelines are built with the scene's values as constants (see
    /// [`Renderer::set_bake_values`]).
    bake_values: BakeValues,
    /// The values the current pipeline was built with.
    baked: Option<Baked>,
    /// The values of the previous `prepare` (for [`BakeValues::WhenResting`]).
    last_values: Option<Baked>,
    pipeline: Option<wgpu::RenderPipeline>,
    key: Option<PipelineKey>,
    clear: wgpu::Color,
    unclamped_format: wgpu::TextureFormat,
    sample_counts: Vec<u32>,
}

impl Renderer {
    /// Creates the shader module, layouts and uniform buffers on `device` (headless or
    /// eframe's). No targets yet: call [`Renderer::resize`].
    pub fn new(device: &wgpu::Device, queue: &wgpu::Queue) -> Result<Self, GpuError> {
        let Capabilities {
            unclamped_format,
            sample_counts,
        } = Capabilities::probe(device)?;
        let pipelines = Pipelines::new(device)?;
        let frame_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("lightlab FrameUniforms"),
            size: std::mem::size_of::<FrameUniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let lights_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("lightlab LightsUniform"),
            size: std::mem::size_of::<LightsUniform>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        queue.write_buffer(&frame_buffer, 0, bytemuck::bytes_of(&FrameUniforms::zeroed()));
        queue.write_buffer(&lights_buffer, 0, bytemuck::bytes_of(&LightsUniform::zeroed()));
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("lightlab uniforms"),
            layout: pipelines.bind_group_layout(),
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: frame_buffer.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: lights_buffer.as_entire_binding(),
                },
            ],
        });
        Ok(Renderer {
            pipelines,
            frame_buffer,
            lights_buffer,
            bind_group,
            targets: None,
            targets_generation: 0,
            mesh: None,
            mesh_fingerprint: None,
            shared_mesh: None,
            mesh_bounds: (glam::DVec3::ZERO, 1.0),
            mesh_closed: false,
            mesh_convex: false,
            mesh_uploads: 0,
            unclamped_target: UnclampedTarget::Drawn,
            bake_values: BakeValues::Never,
            baked: None,
            last_values: None,
            pipeline: None,
            key: None,
            clear: wgpu::Color::BLACK,
            unclamped_format,
            sample_counts,
        })
    }

    /// Makes the targets `width`×`height` pixels (each 1 to the device's texture limit). Does
    /// nothing when the size is unchanged; otherwise the old views become invalid and
    /// [`Renderer::targets_generation`] increases.
    pub fn resize(&mut self, device: &wgpu::Device, width: u32, height: u32) -> Result<(), GpuError> {
        let max = device.limits().max_texture_dimension_2d;
        if width == 0 || height == 0 || width > max || height > max {
            return Err(GpuError::Size { width, height, max });
        }
        let samples = match &self.targets {
            Some(t) if t.width == width && t.height == height => return Ok(()),
            Some(t) => t.sampled.samples,
            None => 1,
        };
        self.targets = Some(Targets::new(device, width, height, samples, self.unclamped_format)?);
        self.targets_generation += 1;
        Ok(())
    }

    /// Uploads everything `paint` needs to draw `scene` (whose mesh is `mesh`) with `opts`:
    /// the uniforms always; the vertex and index buffers only when the mesh's content changed;
    /// a new pipeline only when the [`PipelineKey`] is new. Call after [`Renderer::resize`].
    ///
    /// Finding out whether the mesh changed means hashing it, in time linear in the triangles;
    /// [`Renderer::prepare_shared`] skips that for a mesh held in an `Arc`.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        scene: &Scene,
        mesh: &Mesh,
        opts: &DrawOptions,
    ) -> Result<(), GpuError> {
        self.shared_mesh = None;
        self.prepare_inner(device, queue, scene, mesh, opts, MeshState::MayHaveChanged)
    }

    /// As [`Renderer::prepare`] for a mesh shared through an `Arc`: when it is the same `Arc`
    /// as last time the mesh is known to be unchanged (an `Arc` with another owner cannot be
    /// mutated) and is not hashed again. What the explorer uses on every edit.
    pub fn prepare_shared(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        scene: &Scene,
        mesh: &std::sync::Arc<Mesh>,
        opts: &DrawOptions,
    ) -> Result<(), GpuError> {
        let same = self
            .shared_mesh
            .as_ref()
            .is_some_and(|m| std::sync::Arc::ptr_eq(m, mesh))
            && self.mesh_fingerprint.is_some();
        let state = if same {
            MeshState::Unchanged
        } else {
            MeshState::MayHaveChanged
        };
        self.shared_mesh = None;
        self.prepare_inner(device, queue, scene, mesh, opts, state)?;
        self.shared_mesh = Some(mesh.clone());
        Ok(())
    }

    fn prepare_inner(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        scene: &Scene,
        mesh: &Mesh,
        opts: &DrawOptions,
        mesh_state: MeshState,
    ) -> Result<(), GpuError> {
        // Eye-fixed lights placed in the world for this frame's camera.
        let scene = &*scene.in_world();
        let (width, height) = match &self.targets {
            Some(t) => (t.width, t.height),
            None => return Err(GpuError::NoTarget),
        };
        if !self.sample_counts.contains(&opts.samples) {
            return Err(GpuError::Samples {
                asked: opts.samples,
                supported: self.sample_counts.clone(),
            });
        }
        if let Some(t) = &mut self.targets
            && t.sampled.samples != opts.samples
        {
            t.sampled = Sampled::new(device, width, height, opts.samples)?;
        }
        let enabled = scene.lights.iter().filter(|l| l.enabled).count();
        if enabled > MAX_LIGHTS {
            return Err(GpuError::TooManyLights {
                count: enabled,
                max: MAX_LIGHTS,
            });
        }

        // Geometry.
        let fingerprint = match mesh_state {
            MeshState::Unchanged => self.mesh_fingerprint,
            MeshState::MayHaveChanged => Some(mesh_fingerprint(mesh)),
        };
        if let Some(fingerprint) = fingerprint
            && self.mesh_fingerprint != Some(fingerprint)
        {
            self.mesh = None;
            self.mesh_fingerprint = None;
            self.mesh = GpuMesh::upload(device, mesh)?;
            self.mesh_bounds = mesh.bounds();
            let solid = mesh.solid();
            self.mesh_closed = solid != lightlab_model::mesh::Solid::Open;
            self.mesh_convex = solid == lightlab_model::mesh::Solid::Convex;
            self.mesh_fingerprint = Some(fingerprint);
            self.mesh_uploads += 1;
        }
        if scene.shading == Shading::Flat
            && let Some(m) = &mut self.mesh
        {
            m.upload_flat(device, mesh)?;
        }

        // Pipeline. The specialised one also leaves out what no pixel of this scene needs: back
        // faces where none can show (one-sided lighting, a closed mesh, the eye outside its
        // bounding sphere with nothing cut by the near plane), the depth test where those faces
        // are culled on a convex solid (no two drawn triangles then share a pixel), the guards
        // the scene cannot reach, and the unclamped target when nobody reads it.
        let (centre, radius) = self.mesh_bounds;
        let frame = scene.camera.frame(width as f64 / height as f64, centre, radius);
        let mut key = if opts.specialised {
            let mut key = PipelineKey::specialised(scene, opts.term, COLOR_FORMAT, self.unclamped_format);
            let dist = (scene.camera.eye - centre).length();
            key.cull_back = !scene.two_sided && self.mesh_closed && frame.near < dist - radius;
            key.depth_test = !(key.cull_back && self.mesh_convex);
            key.specialisation = key.specialisation.map(|s| s.without_guards(scene, centre, radius));
            key
        } else {
            PipelineKey::all_features(scene.shading, COLOR_FORMAT, self.unclamped_format)
        }
        .with_samples(opts.samples);
        key.unclamped = self.unclamped_target == UnclampedTarget::Drawn;
        if let Some(spec) = &mut key.specialisation {
            spec.unclamped_out = key.unclamped && key.samples == 1;
            spec.encoding = opts.encoding;
        }
        // Uniforms: the same camera matrices as the CPU renderer (`cpu::scene_frame`), from the
        // bounds kept with the uploaded mesh. Only the enabled lights are written (the shader
        // reads no further), at least one so that the write is never empty.
        let (lights, count) = LightsUniform::from_scene(scene);
        let uniforms = FrameUniforms::new(scene, &frame.view_projection, count, opts.term, opts.encoding);
        let values = (self.bake_values != BakeValues::Never && key.specialisation.is_some())
            .then(|| Baked::new(&lights.items[..(count as usize).min(MAX_LIGHTS)], &uniforms))
            .flatten();
        let baked = match self.bake_values {
            BakeValues::Never => None,
            BakeValues::Always => values,
            // Baked once the values are those of the previous frame: while a slider moves they
            // change every frame and the uniform-fed pipeline draws; while the camera orbits
            // they stay, and one pipeline is built for them.
            BakeValues::WhenResting => {
                let resting = values.is_some() && values == self.last_values;
                self.last_values = values.clone();
                if resting { values } else { None }
            }
        };
        if self.key != Some(key) || self.baked != baked || self.pipeline.is_none() {
            self.pipeline = Some(self.pipelines.get(device, &key, baked.as_ref())?.clone());
            self.key = Some(key);
            self.baked = baked;
        }
        queue.write_buffer(&self.frame_buffer, 0, bytemuck::bytes_of(&uniforms));
        let used = (count as usize).clamp(1, MAX_LIGHTS);
        queue.write_buffer(&self.lights_buffer, 0, bytemuck::cast_slice(&lights.items[..used]));

        // Background, encoded as the CPU path does, as an exact byte value.
        let bg = scene
            .background
            .to_array()
            .map(|c| encode_channel(c, opts.encoding) as f64 / 255.0);
        self.clear = wgpu::Color {
            r: bg[0],
            g: bg[1],
            b: bg[2],
            a: 1.0,
        };
        Ok(())
    }

    /// Records the render pass into the renderer's own targets: clear to the scene's
    /// background (colour), zero (unclamped) and 1 (depth), then draw the mesh. With
    /// multisampling the pass draws into the multisampled colour attachment, which is resolved
    /// (averaged) into the colour target, and the unclamped target is left out. Does nothing
    /// before [`Renderer::resize`].
    pub fn paint(&self, encoder: &mut wgpu::CommandEncoder) {
        let Some(t) = &self.targets else { return };
        let attachment = |view, clear| {
            Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(clear),
                    store: wgpu::StoreOp::Store,
                },
            })
        };
        let colors = match &t.sampled.msaa_color {
            None if self.key.is_some_and(|k| !k.unclamped) => vec![attachment(&t.color_view, self.clear)],
            None => vec![
                attachment(&t.color_view, self.clear),
                attachment(&t.unclamped_view, wgpu::Color::TRANSPARENT),
            ],
            Some((_, msaa_view)) => vec![Some(wgpu::RenderPassColorAttachment {
                view: msaa_view,
                depth_slice: None,
                resolve_target: Some(&t.color_view),
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(self.clear),
                    store: wgpu::StoreOp::Discard,
                },
            })],
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("lightlab scene"),
            color_attachments: &colors,
            depth_stencil_attachment: self.key.is_none_or(|k| k.depth_test).then_some(
                wgpu::RenderPassDepthStencilAttachment {
                    view: &t.sampled.depth_view,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                },
            ),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        if let (Some(pipeline), Some(mesh)) = (&self.pipeline, &self.mesh) {
            pass.set_pipeline(pipeline);
            pass.set_bind_group(0, &self.bind_group, &[]);
            match (self.key.map(|k| k.shading), &mesh.flat) {
                (Some(Shading::Flat), Some(flat)) => {
                    pass.set_vertex_buffer(0, flat.slice(..));
                    pass.draw(0..mesh.index_count, 0..1);
                }
                (Some(Shading::Flat), None) => {}
                _ => {
                    pass.set_vertex_buffer(0, mesh.vertices.slice(..));
                    pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
                    pass.draw_indexed(0..mesh.index_count, 0, 0..1);
                }
            }
        }
    }

    /// The displayed image (format [`COLOR_FORMAT`]); `None` before [`Renderer::resize`].
    pub fn color_view(&self) -> Option<&wgpu::TextureView> {
        self.targets.as_ref().map(|t| &t.color_view)
    }

    /// The displayed image's texture.
    pub fn color_texture(&self) -> Option<&wgpu::Texture> {
        self.targets.as_ref().map(|t| &t.color)
    }

    /// The unclamped selected term (format [`Renderer::unclamped_format`]; Rgba32Float is not
    /// filterable: read it with `textureLoad`); alpha marks coverage. `None` before
    /// [`Renderer::resize`] and while the renderer is set to multisample (the pass does not
    /// draw it then).
    pub fn unclamped_view(&self) -> Option<&wgpu::TextureView> {
        self.targets
            .as_ref()
            .filter(|t| t.sampled.samples == 1 && self.unclamped_target == UnclampedTarget::Drawn)
            .map(|t| &t.unclamped_view)
    }

    /// When the following `prepare`s build specialised pipelines with the scene's light and
    /// material values as shader constants (default [`BakeValues::Never`]). Baked, a software
    /// rasteriser draws much faster (no uniform loads per pixel: see `gpu::shader_source`), the
    /// image is the same, and each new set of values builds a pipeline (the last
    /// [`super::MAX_BAKED`] are kept).
    pub fn set_bake_values(&mut self, when: BakeValues) {
        self.bake_values = when;
    }

    /// Whether the following `prepare`s set the pass to draw the unclamped target (default
    /// [`UnclampedTarget::Drawn`]). Skipped, the float target is not written at all (faster where nothing reads it, as
    /// for a headless image without its unclamped values), and
    /// [`Renderer::unclamped_view`] and [`Renderer::unclamped_texture`] give `None`.
    pub fn set_unclamped_target(&mut self, target: UnclampedTarget) {
        self.unclamped_target = target;
    }

    /// The format of the unclamped target (the first of [`super::UNCLAMPED_FORMATS`] the device can
    /// render to).
    pub fn unclamped_format(&self) -> wgpu::TextureFormat {
        self.unclamped_format
    }

    /// The unclamped target's texture (`None` as for [`Renderer::unclamped_view`]).
    pub fn unclamped_texture(&self) -> Option<&wgpu::Texture> {
        self.targets
            .as_ref()
            .filter(|t| t.sampled.samples == 1 && self.unclamped_target == UnclampedTarget::Drawn)
            .map(|t| &t.unclamped)
    }

    /// The sample counts [`DrawOptions::samples`] may take on this device, ascending; always
    /// starts with 1 (no multisampling). WebGPU guarantees 4; 2, 8 and 16 depend on the
    /// adapter.
    pub fn sample_counts(&self) -> &[u32] {
        &self.sample_counts
    }

    /// The sample count of the current targets (1 before the first multisampled `prepare`).
    pub fn samples(&self) -> u32 {
        self.targets.as_ref().map_or(1, |t| t.sampled.samples)
    }

    /// Current target size in pixels, `None` before [`Renderer::resize`].
    pub fn size(&self) -> Option<(u32, u32)> {
        self.targets.as_ref().map(|t| (t.width, t.height))
    }

    /// Increases each time `resize` replaces the targets (a UI must then re-register the view).
    pub fn targets_generation(&self) -> u64 {
        self.targets_generation
    }

    /// Render pipelines built so far (pipeline-cache misses).
    pub fn pipelines_built(&self) -> usize {
        self.pipelines.built()
    }

    /// Times the vertex and index buffers were (re)uploaded.
    pub fn mesh_uploads(&self) -> usize {
        self.mesh_uploads
    }

    /// The key of the pipeline the last `prepare` selected.
    pub fn current_key(&self) -> Option<&PipelineKey> {
        self.key.as_ref()
    }
}

/// What [`Renderer::prepare`] knows of the mesh it is handed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum MeshState {
    /// The same mesh as last time (the same `Arc`, which cannot have been mutated): not hashed.
    Unchanged,
    /// Perhaps another mesh or changed content: hashed and compared.
    MayHaveChanged,
}
