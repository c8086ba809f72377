//! lightlab's teaching, over [`lightlab_model`] and [`lightlab_render`]: [`lesson`] (lessons
//! and their exercises), [`grade`] (grading on the f64 reference), [`class`] (a class graded
//! at once, its table, JSON and report, and the student pack), [`readout`] (the inspector's
//! readout), [`gl_code`] (the scene as OpenGL 1.x code) and [`bench`] (the speed-for-accuracy
//! benchmark; feature `gpu`). Their layers are drawn in `docs/architecture.md`.

#[cfg(feature = "gpu")]
pub mod bench;
pub mod class;
pub mod gl_code;
pub mod grade;
pub mod lesson;
pub mod readout;
