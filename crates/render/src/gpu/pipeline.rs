//! Shader specialisation and the pipeline cache.
//!
//! A [`PipelineKey`] names everything that selects code in the shader. Its
//! [`Specialisation`] becomes WGSL override constants, so the driver compiles only what the
//! scene needs (a fixed light count it can unroll, no spotlight code without spotlights, …);
//! [`PipelineKey::all_features`] leaves every override at its default (every path compiled,
//! model, term, light count, two-sided and local viewer read from the uniforms) and is kept for
//! comparison. Pipelines are cached by key: an edit that keeps the key builds nothing.

use std::collections::HashMap;

use super::GpuError;
use super::shader_source::{Baked, shader_source, specialised_source};
use super::specialisation::Specialisation;
use super::targets::validated;
use super::uniforms::{FlatVertex, FrameUniforms, LightsUniform, Vertex};
use lightlab_model::scene::{Scene, Shading};
use lightlab_model::shading::Term;

/// The most pipelines with baked values a [`Pipelines`] keeps (each a scene's values: a renderer
/// that draws many scenes would otherwise keep one per scene).
pub const MAX_BAKED: usize = 16;

/// The value of the `MODEL`, `TWO_SIDED` and `LOCAL_VIEWER` overrides that makes the shader read
/// the uniform instead (their default: the all-features pipeline). WGSL `FROM_UNIFORM`.
pub const FROM_UNIFORM: u32 = 2;
/// The `TERM` override's value that reads `FrameUniforms::term` (one past the last
/// [`Term::index`]). WGSL `TERM_FROM_UNIFORM`.
pub const TERM_FROM_UNIFORM: u32 = Term::ALL.len() as u32;
/// The `LIGHT_COUNT` override's value that reads `FrameUniforms::light_count`. WGSL
/// `LIGHT_COUNT_FROM_UNIFORM`.
pub const LIGHT_COUNT_FROM_UNIFORM: i32 = -1;

/// Everything that selects a render pipeline.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PipelineKey {
    /// Per-pixel, per-vertex or flat (different entry points; flat also its own vertex buffer).
    pub shading: Shading,
    /// Format of colour attachment 0 (the displayed image).
    pub format: wgpu::TextureFormat,
    /// Format of colour attachment 1 (the unclamped term).
    pub unclamped_format: wgpu::TextureFormat,
    /// `None`: the all-features pipeline.
    pub specialisation: Option<Specialisation>,
    /// Samples per pixel (1: no multisampling; above 1 the unclamped attachment is left out).
    pub samples: u32,
    /// The unclamped attachment is drawn (with one sample only; see `samples`).
    pub unclamped: bool,
    /// Back faces are culled (only where no pixel can show one: see `Renderer::prepare`).
    pub cull_back: bool,
    /// Depth is tested (and the pass has a depth attachment); off only where no two drawn
    /// triangles can cover one pixel (back faces culled on a convex solid).
    pub depth_test: bool,
}

impl PipelineKey {
    /// The specialised key for `scene` showing `term`.
    pub fn specialised(
        scene: &Scene,
        term: Term,
        format: wgpu::TextureFormat,
        unclamped_format: wgpu::TextureFormat,
    ) -> Self {
        PipelineKey {
            shading: scene.shading,
            format,
            unclamped_format,
            specialisation: Some(Specialisation::of(scene, term)),
            samples: 1,
            unclamped: true,
            cull_back: false,
            depth_test: true,
        }
    }

    /// The same key with `samples` samples per pixel.
    pub fn with_samples(self, samples: u32) -> Self {
        PipelineKey { samples, ..self }
    }

    /// The all-features key: one pipeline per shading mode and format for every scene.
    pub fn all_features(shading: Shading, format: wgpu::TextureFormat, unclamped_format: wgpu::TextureFormat) -> Self {
        PipelineKey {
            shading,
            format,
            unclamped_format,
            specialisation: None,
            samples: 1,
            unclamped: true,
            cull_back: false,
            depth_test: true,
        }
    }
}

/// The shader module, layouts and the cache of pipelines built from them.
#[derive(Debug)]
pub struct Pipelines {
    module: wgpu::ShaderModule,
    bind_group_layout: wgpu::BindGroupLayout,
    layout: wgpu::PipelineLayout,
    cache: HashMap<(PipelineKey, Option<Baked>), wgpu::RenderPipeline>,
    built: usize,
}

fn uniform_entry(binding: u32, size: usize) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: wgpu::BufferSize::new(size as u64),
        },
        count: None,
    }
}

impl Pipelines {
    /// Compiles the shader module (validated by wgpu's naga) and creates the layouts.
    pub fn new(device: &wgpu::Device) -> Result<Self, GpuError> {
        let ((module, bind_group_layout, layout), error) = validated(device, || {
            let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some("lightlab scene.wgsl"),
                source: wgpu::ShaderSource::Wgsl(shader_source().into()),
            });
            let bind_group_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("lightlab uniforms"),
                entries: &[
                    uniform_entry(0, std::mem::size_of::<FrameUniforms>()),
                    uniform_entry(1, std::mem::size_of::<LightsUniform>()),
                ],
            });
            let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some("lightlab pipeline layout"),
                bind_group_layouts: &[Some(&bind_group_layout)],
                immediate_size: 0,
            });
            (module, bind_group_layout, layout)
        });
        if let Some(e) = error {
            return Err(GpuError::Pipeline(e.to_string()));
        }
        Ok(Pipelines {
            module,
            bind_group_layout,
            layout,
            cache: HashMap::new(),
            built: 0,
        })
    }

    /// The layout of bind group 0 (binding 0: `FrameUniforms`, 1: `LightsUniform`).
    pub fn bind_group_layout(&self) -> &wgpu::BindGroupLayout {
        &self.bind_group_layout
    }

    /// How many pipelines have been built (cache misses) since creation.
    pub fn built(&self) -> usize {
        self.built
    }

    /// The pipeline for `key`, with `baked`'s values compiled in when given (a specialised key
    /// only), built on first use. At most [`MAX_BAKED`] baked pipelines are kept.
    pub fn get(
        &mut self,
        device: &wgpu::Device,
        key: &PipelineKey,
        baked: Option<&Baked>,
    ) -> Result<&wgpu::RenderPipeline, GpuError> {
        let baked = baked.filter(|_| key.specialisation.is_some());
        let entry = (*key, baked.cloned());
        if !self.cache.contains_key(&entry) {
            if baked.is_some() && self.cache.keys().filter(|(_, b)| b.is_some()).count() >= MAX_BAKED {
                self.cache.retain(|(_, b), _| b.is_none());
            }
            let p = self.build(device, key, baked)?;
            self.built += 1;
            self.cache.insert(entry.clone(), p);
        }
        self.cache
            .get(&entry)
            .ok_or_else(|| GpuError::Pipeline("pipeline cache lost an entry".into()))
    }

    fn build(
        &self,
        device: &wgpu::Device,
        key: &PipelineKey,
        baked: Option<&Baked>,
    ) -> Result<wgpu::RenderPipeline, GpuError> {
        // A specialised pipeline has its own module: the packed lights unrolled (and the values
        // baked in); the all-features one shares the file as it stands.
        let own = match &key.specialisation {
            Some(spec) => {
                let source = specialised_source(spec, baked)?;
                let (module, error) = validated(device, || {
                    device.create_shader_module(wgpu::ShaderModuleDescriptor {
                        label: Some("lightlab scene.wgsl (specialised)"),
                        source: wgpu::ShaderSource::Wgsl(source.into()),
                    })
                });
                if let Some(e) = error {
                    return Err(GpuError::Pipeline(e.to_string()));
                }
                Some(module)
            }
            None => None,
        };
        let module = own.as_ref().unwrap_or(&self.module);
        let constants = key.specialisation.map(|s| s.constants()).unwrap_or_default();
        let options = wgpu::PipelineCompilationOptions {
            constants: &constants,
            zero_initialize_workgroup_memory: false,
        };
        let (vs, fs) = match key.shading {
            Shading::Pixel => ("vs_pixel", "fs_pixel"),
            Shading::Vertex => ("vs_vertex", "fs_vertex"),
            Shading::Flat => ("vs_flat", "fs_flat"),
        };
        let attributes = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3];
        let flat_attributes = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x3];
        let vertex_layout = match key.shading {
            Shading::Flat => wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<FlatVertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &flat_attributes,
            },
            _ => wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<Vertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &attributes,
            },
        };
        let colour = Some(wgpu::ColorTargetState {
            format: key.format,
            blend: None,
            write_mask: wgpu::ColorWrites::ALL,
        });
        let unclamped = Some(wgpu::ColorTargetState {
            format: key.unclamped_format,
            blend: None,
            write_mask: wgpu::ColorWrites::ALL,
        });
        // Rgba32Float cannot be multisampled: with MSAA, or when nothing reads it, the shader's
        // second output (the unclamped term) has no target and is ignored.
        let targets = if key.samples > 1 || !key.unclamped {
            vec![colour]
        } else {
            vec![colour, unclamped]
        };
        let (pipeline, error) = validated(device, || {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(match (key.shading, key.specialisation.is_some()) {
                    (Shading::Pixel, true) => "lightlab per-pixel (specialised)",
                    (Shading::Pixel, false) => "lightlab per-pixel (all features)",
                    (Shading::Vertex, true) => "lightlab per-vertex (specialised)",
                    (Shading::Vertex, false) => "lightlab per-vertex (all features)",
                    (Shading::Flat, true) => "lightlab flat (specialised)",
                    (Shading::Flat, false) => "lightlab flat (all features)",
                }),
                layout: Some(&self.layout),
                vertex: wgpu::VertexState {
                    module,
                    entry_point: Some(vs),
                    compilation_options: options.clone(),
                    buffers: &[Some(vertex_layout)],
                },
                primitive: wgpu::PrimitiveState {
                    topology: wgpu::PrimitiveTopology::TriangleList,
                    strip_index_format: None,
                    // Counter-clockwise on screen is the front, as in cpu::rasterize; back faces
                    // are drawn (lit two-sided or not) unless no pixel can show one.
                    front_face: wgpu::FrontFace::Ccw,
                    cull_mode: key.cull_back.then_some(wgpu::Face::Back),
                    unclipped_depth: false,
                    polygon_mode: wgpu::PolygonMode::Fill,
                    conservative: false,
                },
                depth_stencil: key.depth_test.then(|| wgpu::DepthStencilState {
                    format: super::DEPTH_FORMAT,
                    depth_write_enabled: Some(true),
                    depth_compare: Some(wgpu::CompareFunction::Less),
                    stencil: wgpu::StencilState::default(),
                    bias: wgpu::DepthBiasState::default(),
                }),
                multisample: wgpu::MultisampleState {
                    count: key.samples,
                    mask: !0,
                    alpha_to_coverage_enabled: false,
                },
                fragment: Some(wgpu::FragmentState {
                    module,
                    entry_point: Some(fs),
                    compilation_options: options,
                    targets: &targets,
                }),
                multiview_mask: None,
                cache: None,
            })
        });
        if let Some(e) = error {
            return Err(GpuError::Pipeline(e.to_string()));
        }
        Ok(pipeline)
    }
}
