//! The wgpu renderer: the same illumination model as [`lightlab_model::shading`], in f32 WGSL
//! (`shaders/lighting.wgsl`, `shaders/scene.wgsl`), drawn into the renderer's own targets.
//!
//! One [`Renderer`] serves both the headless path ([`Headless`], used by the CLI and the tests)
//! and the interactive explorer, which creates it on eframe's device:
//!
//! ```no_run
//! # fn demo(device: &wgpu::Device, queue: &wgpu::Queue, scene: &lightlab_model::scene::Scene,
//! #         mesh: &lightlab_model::mesh::Mesh) -> Result<(), lightlab_render::gpu::GpuError> {
//! use lightlab_render::gpu::{DrawOptions, Renderer};
//! let mut renderer = Renderer::new(device, queue)?;
//! renderer.resize(device, 640, 480)?;
//! renderer.prepare(device, queue, scene, mesh, &DrawOptions::default())?;
//! let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor::default());
//! renderer.paint(&mut encoder);
//! queue.submit([encoder.finish()]);
//! let _view = renderer.color_view(); // register with egui_wgpu; re-register when
//!                                     // `targets_generation()` changes (after a resize)
//! # Ok(()) }
//! ```
//!
//! Conventions shared with [`crate::cpu`]: the camera matrices come from
//! [`crate::cpu::scene_frame`] (cast to f32), pixel centres at `(x + 0.5, y + 0.5)`, depth
//! `0..1` with test "less" and clear 1, back faces culled only where none can show, front
//! faces counter-clockwise on screen,
//! and pixels stored as `round(255·enc(clamp(I)))` exactly as [`crate::output::encode_channel`].

mod device;
mod error;
mod headless;
mod mesh_upload;
mod pipeline;
mod readback;
mod renderer;
mod shader_source;
mod specialisation;
mod targets;
pub mod uniforms;

pub use device::{GpuContext, create_headless};
pub use error::GpuError;
pub use headless::{GpuImage, Headless, Rgb8AndUnclamped};
pub use pipeline::{FROM_UNIFORM, LIGHT_COUNT_FROM_UNIFORM, MAX_BAKED, PipelineKey, Pipelines, TERM_FROM_UNIFORM};
pub use readback::{ReadbackTarget, read_texture};
pub use renderer::{BakeValues, DrawOptions, Renderer, UnclampedTarget};
pub use shader_source::{Baked, LIGHTING_WGSL, SCENE_WGSL, shader_source, specialised_source};
pub use specialisation::Specialisation;
pub use targets::{COLOR_FORMAT, DEPTH_FORMAT, UNCLAMPED_FORMATS};
