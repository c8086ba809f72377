//! lightlab's renderers, over [`lightlab_model`]: [`cpu`] (the f64 reference renderer that
//! every image is measured against; factor maps), [`gpu`] (the wgpu renderer, windowed and
//! headless; feature `gpu`), [`output`] (pixel encoding, PNG, the contact sheet with feature
//! `contact-sheet`) and [`compare`] (image comparison, FLIP). Their layers are drawn in
//! `docs/architecture.md`.

pub mod compare;
pub mod cpu;
#[cfg(feature = "gpu")]
pub mod gpu;
pub mod output;
