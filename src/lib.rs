//! lightlab: the classic illumination model (ambient, Lambert diffuse, Phong specular,
//! attenuation, spotlights) and OpenGL 1.x fixed-function lighting, rendered exactly on the
//! CPU in f64 and fast on the GPU with wgpu.
//!
//! Layers, each using only those below it (`tests/core/layers.rs` checks them, and
//! `docs/architecture.md` draws them): `app` (the explorer) → `bench` → `gpu`, `grade`,
//! `readout` → `cpu`, `gl_code` → `mesh`, `lesson` → `fields` (the one table of the scene's
//! fields, read and written with the scene loader's ranges; cells and locks) → `scene` →
//! `output`, `compare` → `files` (other people's files read with limits, and the shipped
//! content) → `shading` (the model) and `text` (what a file holds, made safe to print). The
//! `lightlab` command (`main.rs`, `cli`) stands on top.

#[cfg(feature = "app")]
pub mod app;
#[cfg(feature = "gpu")]
pub mod bench;
pub mod compare;
pub mod cpu;
pub mod fields;
pub mod files;
pub mod gl_code;
#[cfg(feature = "gpu")]
pub mod gpu;
pub mod grade;
pub mod lesson;
pub mod mesh;
pub mod output;
pub mod readout;
pub mod scene;
pub mod shading;
pub mod text;
