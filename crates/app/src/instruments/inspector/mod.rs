//! The pixel inspector's panel: a clicked pixel becomes a surface point
//! ([`lightlab_teach::readout::pick`]), and the panel draws what [`lightlab_teach::readout::readout`] says there
//! (N·L, V·R (N·H), d, f_rad, f_ang, each light's terms and the lecture's equation with the
//! numbers put in) beside an arrow diagram ([`diagram`]) and the tables of factors and terms
//! ([`tables`]); [`markers`] marks the point in the screen and world views. The numbers are
//! those `lightlab eval` prints for the same point, written in the [`NumberFormat`] the
//! instruments hand in.

mod arrows;
mod diagram;
mod markers;
mod tables;

use egui::{Color32, RichText, Sense, Ui, Vec2};
use serde::{Deserialize, Serialize};

use super::Inputs;
use super::widgets::note;
use crate::theme;
use lightlab_model::shading::{Model, Rgb};
use lightlab_teach::readout::{NumberFormat, Pin, equations_shown, readout};

pub use arrows::ARROW_COLORS;
pub use markers::{paint_screen_marker, paint_world_marker};

/// The inspector's settings.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct InspectorState {
    /// The pinned point, if any.
    pub pin: Option<Pin>,
    /// Which light's L and R (H) the arrow diagrams show (index into the scene's lights).
    pub light: usize,
}

/// What the inspector reads from the screen view's own image ([`super::render_cache`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GridFacts {
    /// The image's size in pixels (width, height).
    pub size: [u32; 2],
    /// The largest unclamped channel over the object (the over-range view's maximum).
    pub max: f64,
    /// The brightest pixel as a pin (`None` when nothing is covered).
    pub brightest: Option<Pin>,
    /// The image's unclamped value at the pinned pixel, where the pin lies on this grid.
    pub at_pin: Option<lightlab_model::shading::Rgb>,
    /// Which image the figures are read from: the f64 image, or its preview while the scene
    /// moves (the pinned point's own numbers below are always evaluated in f64 at the point).
    pub quality: super::render_cache::Quality,
}

/// Draws the inspector.
pub fn show(
    ui: &mut Ui,
    inputs: Inputs<'_>,
    state: &mut InspectorState,
    facts: Option<&GridFacts>,
    format: NumberFormat,
) {
    let scene = &*inputs.scene.in_world();
    if let Some(f) = facts {
        grid_row(ui, state, f, format);
    }
    let Some(pin) = state.pin else {
        ui.add_space(8.0);
        ui.label(RichText::new("Click a point of the object in the screen view to pin it.").size(17.0));
        note(
            ui,
            "The inspector then shows N, L, V and R (H in the OpenGL model) at that point and the model's equation with every number put in. It follows every edit of the lights and the material.",
        );
        return;
    };
    let r = readout(scene, &pin, format);
    let e = &r.evaluation;
    pin_row(ui, state, &pin, facts.and_then(|f| f.at_pin), format);
    if e.lights.is_empty() {
        note(ui, "No light is on: only emission and ambient light remain.");
    }
    let enabled: Vec<usize> = e.lights.iter().map(|t| t.index).collect();
    if !enabled.contains(&state.light) {
        state.light = enabled.first().copied().unwrap_or(0);
    }
    let gl = scene.model == Model::OpenGl;
    // Wide (a dock below the views, presentation): diagram, numbers and equation side by side,
    // so that several lights need no scrolling; narrow: one above the other.
    let wide = ui.available_width() >= 1200.0;
    // Wider than tall (a dock below the views): everything beside the diagram.
    let docked = !wide && ui.available_width() >= 820.0 && ui.available_width() > 1.6 * ui.available_height();
    let side = (ui.available_width() * if wide || docked { 0.24 } else { 0.36 }).clamp(210.0, 420.0);
    let left = |ui: &mut Ui, state: &mut InspectorState| {
        let (rect, _) = ui.allocate_exact_size(Vec2::new(side, side * 0.9), Sense::hover());
        diagram::paint_diagram(ui.painter(), rect, scene, e, state.light);
    };
    let numbers = |ui: &mut Ui, state: &mut InspectorState| {
        if enabled.len() > 1 {
            ui.horizontal_wrapped(|ui| {
                ui.label("Arrows and details of");
                for &i in &enabled {
                    ui.selectable_value(&mut state.light, i, format!("light {i}"));
                }
            });
        }
        tables::factor_grid(ui, scene, e, format);
        ui.add_space(6.0);
        tables::result(ui, e, inputs.encoding, format);
    };
    let equation = |ui: &mut Ui, state: &InspectorState| {
        ui.label(
            RichText::new(&r.symbolic)
                .monospace()
                .size(15.0)
                .color(super::super::theme::ACCENT),
        );
        let shown = equations_shown(&r);
        for (c, (label, eq)) in shown.iter().enumerate() {
            let col = if shown.len() == 1 {
                theme::INSPECTOR_EQUATION
            } else {
                CHANNEL_COLORS[c]
            };
            ui.label(RichText::new(format!("{label}{eq}")).monospace().size(14.5).color(col));
        }
        ui.add_space(6.0);
        egui::CollapsingHeader::new(RichText::new("Every term, R G B").strong())
            .id_salt("inspector-totals-open")
            .default_open(!docked)
            .show(ui, |ui| tables::totals_grid(ui, e, gl, state.light, format));
    };
    if wide {
        ui.horizontal_top(|ui| {
            left(ui, state);
            ui.vertical(|ui| {
                ui.set_width(side * 1.3);
                numbers(ui, state)
            });
            ui.vertical(|ui| equation(ui, state));
        });
    } else if docked {
        // A dock below the views: the numbers and the equation right of the diagram, so that
        // little needs scrolling in its height.
        ui.horizontal_top(|ui| {
            left(ui, state);
            ui.vertical(|ui| {
                numbers(ui, state);
                ui.add_space(6.0);
                equation(ui, state);
            });
        });
    } else if ui.available_width() - side >= NUMBERS_BESIDE {
        ui.horizontal_top(|ui| {
            left(ui, state);
            ui.vertical(|ui| numbers(ui, state));
        });
        ui.add_space(6.0);
        equation(ui, state);
    } else {
        // A narrow dock: the numbers below the diagram, at the dock's whole width.
        left(ui, state);
        ui.add_space(6.0);
        numbers(ui, state);
        ui.add_space(6.0);
        equation(ui, state);
    }
}

/// What the inspector reads from the screen view's grid `f`: its size and brightest value,
/// the button that pins the brightest pixel, and which image it is.
fn grid_row(ui: &mut Ui, state: &mut InspectorState, f: &GridFacts, format: NumberFormat) {
    ui.horizontal_wrapped(|ui| {
        if let Some(b) = f.brightest
            && ui
                .button("Pin the brightest pixel")
                .on_hover_text("The pixel of the screen view's image with the largest unclamped value")
                .clicked()
        {
            state.pin = Some(b);
        }
        let [w, h] = f.size;
        ui.label(format!("screen view {w}×{h} px · brightest I = {}", format.num(f.max)));
        super::widgets::quality_label(ui, f.quality);
    });
}

/// The pinned pixel, its point and face, the Unpin button, and the screen view's value there
/// (`at_pin`, when the pin is on its grid).
fn pin_row(ui: &mut Ui, state: &mut InspectorState, pin: &Pin, at_pin: Option<Rgb>, format: NumberFormat) {
    ui.horizontal_wrapped(|ui| {
        ui.label(
            RichText::new(format!("Pixel ({}, {})", pin.pixel[0], pin.pixel[1]))
                .strong()
                .size(16.0),
        );
        ui.label(format!("P = {}", format.vec(pin.position)));
        ui.label(if pin.front { "front face" } else { "back face" });
        if ui.button("Unpin").clicked() {
            state.pin = None;
        }
        if let Some(v) = at_pin {
            ui.label(RichText::new(format!("screen pixel max I = {}", format.num(v.max_element()))).strong())
                .on_hover_text(format!(
                    "The screen view's image here: R {}, G {}, B {}",
                    format.num(v.x),
                    format.num(v.y),
                    format.num(v.z)
                ));
        }
    });
}

/// The least width the numbers get beside the diagram, points; a narrower dock puts them
/// below it.
const NUMBERS_BESIDE: f32 = 300.0;

/// The colours of the equations of the red, green and blue channels.
const CHANNEL_COLORS: [Color32; 3] = theme::INSPECTOR_CHANNELS;
