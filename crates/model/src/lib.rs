//! lightlab's model: the classic illumination model and what it is evaluated on, with no
//! renderer, window or GPU: [`shading`] (the model: pure maths on std, glam and serde),
//! [`text`] (what a file holds, made safe to print), [`files`] (other people's files read with
//! limits, outputs written atomically, the shipped content), [`scene`] (scenes and their TOML
//! files), [`fields`] (the one table of the scene's fields; cells and locks) and [`mesh`]
//! (shapes and OBJ files as triangles). Their layers are drawn in `docs/architecture.md`.

pub mod fields;
pub mod files;
pub mod mesh;
pub mod scene;
pub mod shading;
pub mod text;
