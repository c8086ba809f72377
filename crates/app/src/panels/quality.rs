//! The speed-for-accuracy control: a quick measurement of the current scene on this machine,
//! showing the cost and error of the current setting next to the alternatives (shading mode,
//! mesh detail, multisampling, pipeline), so a teacher can show why Gouraud shading loses the
//! highlight on a coarse sphere and what it costs to get it back, and choose one with **Use**.

use std::sync::{Arc, Mutex};

use egui::{RichText, Ui};

use super::{heading, note};
use crate::action::Action;
use lightlab_model::scene::{Object, Scene};
use lightlab_teach::bench::{Config, Measurement, Setting, apply_setting, measure_scene};

#[derive(Default)]
struct Measuring {
    running: bool,
    rows: Vec<Measurement>,
    /// The scene the rows were measured for.
    measured: Option<Scene>,
    error: Option<String>,
}

type Shared = Arc<Mutex<Measuring>>;

/// The quick benchmark: small image, few frames, the scene's own detail ×1, ×2, ×4 (and ÷2).
fn config(scene: &Scene) -> Config {
    let details = match scene.object {
        Object::Shape { shape, detail } => {
            let (lo, hi) = shape.detail_range();
            let mut v: Vec<u32> = [detail / 2, detail * 2, detail * 4]
                .into_iter()
                .filter(|d| *d >= lo && *d <= hi)
                .collect();
            v.dedup();
            v
        }
        Object::Obj { .. } => Vec::new(),
    };
    Config {
        width: 160,
        height: 160,
        frames: 3,
        warmup: 1,
        details,
        scales: Vec::new(),
        msaa: vec![4],
        cpu: false,
    }
}

/// Runs the quick measurement the control shows (its own headless device; blocking).
pub fn quick_measure(scene: &Scene) -> Result<Vec<Measurement>, String> {
    let mut g = lightlab_render::gpu::Headless::new().map_err(|e| e.to_string())?;
    measure_scene("current", scene, &config(scene), Some(&mut g), |_| {}).map_err(|e| e.to_string())
}

fn start(shared: &Shared, scene: Scene, ctx: egui::Context) {
    if let Ok(mut q) = shared.lock() {
        q.running = true;
        q.error = None;
    }
    let shared = shared.clone();
    std::thread::spawn(move || {
        let result = quick_measure(&scene);
        if let Ok(mut q) = shared.lock() {
            q.running = false;
            match result {
                Ok(rows) => {
                    q.rows = rows;
                    q.measured = Some(scene);
                }
                Err(e) => q.error = Some(e),
            }
        }
        ctx.request_repaint();
    });
}

/// The control's state: the measurement, run on a thread of its own.
#[derive(Default)]
pub struct QualityPanel {
    shared: Shared,
}

impl QualityPanel {
    /// Draws the control for `scene` drawn with `samples` per pixel: a Measure button and the
    /// table of settings. Returns the setting chosen with Use.
    pub fn show(&mut self, ui: &mut Ui, scene: &Scene, samples: u32) -> Option<Action> {
        show(ui, &self.shared, scene, samples)
    }
}

fn show(ui: &mut Ui, shared: &Shared, scene: &Scene, samples: u32) -> Option<Action> {
    ui.add_space(8.0);
    heading(ui, "Speed and accuracy");
    note(
        ui,
        "Measures this scene on this machine: frame time (GPU, 160×160, readback included) and error against the \
         f64 reference (per-pixel, finest mesh, analytic normals, 4×4 supersampled).",
    );
    let Ok(q) = shared.lock() else { return None };
    let running = q.running;
    if ui
        .add_enabled(
            !running,
            egui::Button::new(if running { "Measuring…" } else { "Measure" }),
        )
        .clicked()
    {
        drop(q);
        start(shared, scene.clone(), ui.ctx().clone());
        return None;
    }
    if running {
        ui.spinner();
        ui.ctx().request_repaint_after(std::time::Duration::from_millis(250));
        return None;
    }
    if let Some(e) = &q.error {
        ui.colored_label(ui.visuals().error_fg_color, e);
    }
    let measured = q.measured.clone()?;
    if q.rows.is_empty() {
        return None;
    }
    // The row whose setting is the one now shown (the scene as measured, changed by that row).
    let is_current =
        |s: &Setting| s.specialised && s.scale == 1.0 && samples == s.samples && apply_setting(&measured, s) == *scene;
    // Use is offered only while the figures are for the scene as it is (else it would undo edits).
    let fresh = q.rows.iter().any(|r| is_current(&r.setting));
    if !fresh {
        note(ui, "Measured for an earlier setting: press Measure again.");
    }
    let mut chosen: Option<Setting> = None;
    egui::Grid::new("quality-table").striped(true).num_columns(5).show(ui, |ui| {
        for h in ["setting", "ms", "FLIP", "max", ""] {
            ui.label(RichText::new(h).strong());
        }
        ui.end_row();
        for r in &q.rows {
            let s = &r.setting;
            let current = is_current(s);
            let detail = s.detail.map(|d| format!(", {d} seg")).unwrap_or_default();
            let pipeline = if s.specialised { "" } else { ", all-features" };
            let msaa = if s.samples > 1 { format!(", {}× MSAA", s.samples) } else { String::new() };
            let mut text = RichText::new(format!("{}{detail}{msaa}{pipeline}{}", s.shading.name(), if r.pareto { " *" } else { "" }));
            if current {
                text = text.strong().color(ui.visuals().selection.stroke.color);
            }
            ui.label(text).on_hover_text(format!(
                "{} triangles; first frame {:.1} ms; RMSE {:.2} steps; * = on the Pareto front (nothing is both faster and more accurate)",
                r.triangles, r.first_frame_ms, r.rmse
            ));
            ui.label(format!("{:.1}", r.median_ms));
            ui.label(format!("{:.4}", r.flip_mean));
            ui.label(format!("{}", r.max_diff));
            // The all-features pipeline is the same image, only slower: nothing to choose.
            if current {
                ui.label("current");
            } else if fresh && s.specialised && s.scale == 1.0 {
                if ui.small_button("Use").on_hover_text("Switch the explorer to this setting").clicked() {
                    chosen = Some(*s);
                }
            } else {
                ui.label("");
            }
            ui.end_row();
        }
    });
    note(
        ui,
        "The highlighted row is the current setting; Use switches to another. FLIP: 0 = identical to the reference; \
         max: largest difference in 8-bit steps.",
    );
    drop(q);
    chosen.map(|s| Action::UseSetting {
        scene: Box::new(apply_setting(&measured, &s)),
        samples: s.samples,
    })
}
