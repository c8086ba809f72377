//! Core tests: the model, scenes, meshes and the CPU reference renderer, without wgpu or egui (they also run under `--no-default-features`).

mod app_graph;
mod cpu_render;
mod crate_graph;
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

/// The property tests' configuration: `cases` cases from a fixed seed, so that every run
/// draws the same inputs and a failure is seen again on the next run. `PROPTEST_RNG_SEED`
/// chooses another seed (for a search away from the fixed one; a failure prints its inputs,
/// and proptest records it under `proptest-regressions/`).
pub fn proptest_config(cases: u32) -> proptest::test_runner::Config {
    use proptest::test_runner::{Config, RngSeed};
    /// The seed every run starts from when `PROPTEST_RNG_SEED` is unset.
    const SEED: u64 = 0x6c69_6768_746c_6162;
    let mut config = Config::with_cases(cases);
    if config.rng_seed == RngSeed::Random {
        config.rng_seed = RngSeed::Fixed(SEED);
    }
    config
}
