//! lightlab: the classic illumination model (ambient, Lambert diffuse, Phong specular,
//! attenuation, spotlights) and OpenGL 1.x fixed-function lighting, rendered exactly on the
//! CPU in f64 and fast on the GPU with wgpu.
//!
//! This library is the workspace's crates under one name, for the `lightlab` command, the
//! tests and anyone embedding lightlab: `lightlab_model`, `lightlab_render`, `lightlab_teach`
//! and, with feature `app`, `lightlab_app`. `docs/architecture.md` draws the crates and their
//! arrows. The `lightlab` command (`main.rs`, `cli`) stands on top.

pub use lightlab_model::{fields, files, mesh, scene, shading, text};
#[cfg(feature = "gpu")]
pub use lightlab_render::gpu;
pub use lightlab_render::{compare, cpu, output};
#[cfg(feature = "gpu")]
pub use lightlab_teach::bench;
pub use lightlab_teach::{class, gl_code, grade, lesson, readout};

/// The explorer (eframe + egui).
#[cfg(feature = "app")]
pub use lightlab_app as app;
