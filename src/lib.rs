//! lightlab: the classic illumination model (ambient, Lambert diffuse, Phong specular,
//! attenuation, spotlights) and OpenGL 1.x fixed-function lighting, rendered exactly on the
//! CPU in f64 and fast on the GPU with wgpu.
//!
//! Layers, each using only those below it:
//! `app` (explorer UI) → `gpu`, `cpu` (renderers) → `scene`, `mesh` → `shading` (the model);
//! `text` (what a file holds, made safe to print) sits at the bottom beside `shading`.

#[cfg(feature = "app")]
pub mod app;
#[cfg(feature = "gpu")]
pub mod bench;
pub mod compare;
pub mod cpu;
#[cfg(feature = "gpu")]
pub mod gpu;
pub mod grade;
pub mod lesson;
pub mod mesh;
pub mod output;
pub mod scene;
pub mod shading;
pub mod text;
