//! The screen view's image drawn straight into egui's render pass (an egui-wgpu paint
//! callback) rather than as an egui texture: one opaque triangle over the view's rect that
//! reads the renderer's colour target, with no blending, no vertex colour and no uniforms.
//! Same pixels as the texture path when the image has the rect's size (each pixel its own
//! texel); filtered when the render resolution is reduced.
//!
//! Why: on a software rasteriser every egui-drawn pixel costs egui's full fragment path
//! (filtered sample, tint, blend with what is below); the view's image is the largest thing in
//! the window. Measured with `LIGHTLAB_BENCH_FRAMES` (docs/performance.md, the explorer's frame time).

use egui_wgpu::{CallbackResources, CallbackTrait};

/// The blit's WGSL (`shaders/view_blit.wgsl`).
pub const VIEW_BLIT_WGSL: &str = include_str!("../../../shaders/view_blit.wgsl");

/// What every blit shares, kept in egui-wgpu's callback resources: the two pipelines, the
/// layout of the image's bind group and the filtering sampler.
pub struct BlitResources {
    exact: wgpu::RenderPipeline,
    scaled: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
}

impl BlitResources {
    /// The pipelines for egui's render pass on `device`: colour `format` (the window's), one
    /// sample and no depth attachment, as eframe's and egui_kittest's passes are with
    /// lightlab's options (`NativeOptions::multisampling` and `depth_buffer` left at 0).
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("lightlab view blit"),
            source: wgpu::ShaderSource::Wgsl(VIEW_BLIT_WGSL.into()),
        });
        let layout = image_layout(device, "lightlab view blit");
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("lightlab view blit"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let constants = [("SRGB_FRAMEBUFFER", if format.is_srgb() { 1.0 } else { 0.0 })];
        let pipeline = |fs: &str| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some("lightlab view blit"),
                layout: Some(&pipeline_layout),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some("vs_blit"),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    buffers: &[],
                },
                primitive: wgpu::PrimitiveState::default(),
                depth_stencil: None,
                multisample: wgpu::MultisampleState::default(),
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some(fs),
                    compilation_options: wgpu::PipelineCompilationOptions {
                        constants: &constants,
                        zero_initialize_workgroup_memory: false,
                    },
                    targets: &[Some(wgpu::ColorTargetState {
                        format,
                        blend: None,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("lightlab view blit"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..Default::default()
        });
        BlitResources {
            exact: pipeline("fs_blit_exact"),
            scaled: pipeline("fs_blit_scaled"),
            layout,
            sampler,
        }
    }

    /// The bind group reading `view` (the renderer's colour target).
    pub fn bind(&self, device: &wgpu::Device, view: &wgpu::TextureView) -> wgpu::BindGroup {
        image_group(device, "lightlab view blit", &self.layout, view, &self.sampler)
    }
}

/// The layout of a bind group that samples one image: binding 0 a filterable 2D float texture,
/// binding 1 a filtering sampler, both read by the fragment stage (the blit's and the window's
/// painting, `app::ui_paint`).
pub fn image_layout(device: &wgpu::Device, label: &str) -> wgpu::BindGroupLayout {
    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some(label),
        entries: &[
            wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: true },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                },
                count: None,
            },
            wgpu::BindGroupLayoutEntry {
                binding: 1,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                count: None,
            },
        ],
    })
}

/// A bind group of [`image_layout`]'s `layout` sampling `view` with `sampler`.
pub fn image_group(
    device: &wgpu::Device,
    label: &str,
    layout: &wgpu::BindGroupLayout,
    view: &wgpu::TextureView,
    sampler: &wgpu::Sampler,
) -> wgpu::BindGroup {
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some(label),
        layout,
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::TextureView(view),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: wgpu::BindingResource::Sampler(sampler),
            },
        ],
    })
}

/// One frame's blit of the image `group` reads, `size` pixels, into the callback's rect.
pub struct ViewBlit {
    /// The image's bind group ([`BlitResources::bind`]).
    pub group: wgpu::BindGroup,
    /// The image's size, pixels.
    pub size: [u32; 2],
}

impl CallbackTrait for ViewBlit {
    fn paint(
        &self,
        info: egui::PaintCallbackInfo,
        render_pass: &mut wgpu::RenderPass<'static>,
        resources: &CallbackResources,
    ) {
        let Some(r) = resources.get::<BlitResources>() else {
            return;
        };
        let vp = info.viewport_in_pixels();
        let exact = [vp.width_px as u32, vp.height_px as u32] == self.size;
        render_pass.set_pipeline(if exact { &r.exact } else { &r.scaled });
        render_pass.set_bind_group(0, &self.group, &[]);
        render_pass.draw(0..3, 0..1);
    }
}
