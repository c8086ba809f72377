//! Measuring the speed-for-accuracy trade: every knob that trades one for the other is set in
//! turn, and each setting's frame time and error against the f64 reference are measured.
//!
//! The reference is the CPU renderer in f64 with per-pixel shading, the finest mesh the shape
//! allows (512 segments), analytic normals where the shape has them, and 4×4 supersampling.
//! Error is measured on the final 8-bit images with [`lightlab_render::compare`].

mod error;
mod fit;
mod frame;
mod measure;
mod median;
mod pareto;
mod plot;
mod reference;
mod resample;
mod scaling;
mod scene_setting;
mod settings;

pub use error::BenchError;
pub use fit::{LinearFit, fit_line};
pub use measure::{Measurement, measure_scene};
pub use pareto::mark_pareto;
pub use plot::draw_tradeoff_plot;
pub use reference::reference_image;
pub use scaling::{Scaling, measure_scaling};
pub use scene_setting::{SCENE_SETTING_WARMUP, SceneSettingTiming, time_scene_setting};
pub use settings::{Backend, Config, Setting, apply_setting, settings_for};
