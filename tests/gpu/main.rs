//! GPU tests: the wgpu renderer against the f64 reference, shader layouts, snapshots and the speed/accuracy bench. They fail, never skip, when no adapter is found.

mod baked;
mod bench_tradeoff;
mod culling;
mod degenerate;
mod extremes;
mod msaa;
mod normalised;
mod random_scenes;
mod shader_constants;
mod shader_functions;
mod shader_layout;
mod snapshots;
mod vs_cpu;
