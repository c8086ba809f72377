//! The central views: screen space, world space and the command view.

pub mod command;
pub mod occlusion;
pub mod screen;
pub mod world;
