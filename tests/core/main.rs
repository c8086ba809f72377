//! Core tests: the model, scenes, meshes and the CPU reference renderer, without wgpu or egui (they also run under `--no-default-features`).

mod app_graph;
mod cpu_render;
mod doc_links;
mod exercises;
mod extremes;
mod factor_maps;
mod falloff;
mod fast_reference;
mod field_table;
mod flat_shading;
mod fuzz_inputs;
mod layers;
mod lessons;
mod light_space;
mod normalisation_key;
mod properties;
mod set_model;
mod source_graph;
