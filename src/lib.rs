//! lightlab: the classic illumination model (ambient, Lambert diffuse, Phong specular,
//! attenuation, spotlights) and OpenGL 1.x fixed-function lighting, rendered exactly on the
//! CPU in f64 and fast on the GPU with wgpu.
//!
//! Layers, each using only those below it:
//! `app` (explorer UI) → `gpu`, `cpu` (renderers) → `lesson`, `scene`, `mesh` → `files` (reading
//! other people's files, and the shipped content) and `shading` (the model).

#[cfg(feature = "app")]
pub mod app;
#[cfg(feature = "gpu")]
pub mod bench;
pub mod compare;
pub mod cpu;
pub mod files;
#[cfg(feature = "gpu")]
pub mod gpu;
pub mod grade;
pub mod lesson;
pub mod mesh;
pub mod output;
pub mod scene;
pub mod shading;
