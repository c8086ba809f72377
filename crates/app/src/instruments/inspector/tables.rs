//! The inspector's tables: the factors of each light at the pin (N·L, θ, V·R or N·H, φ, d,
//! f_rad, f_ang), every term in R G B, and the shown colour beside the 8-bit values a PNG
//! stores.

use egui::{Color32, RichText, Sense, Stroke, Ui, Vec2};

use super::super::widgets::light_color;
use crate::theme;
use lightlab_model::scene::Scene;
use lightlab_model::shading::{Evaluation, Model};
use lightlab_teach::readout::{NumberFormat, fmt_deg};

/// The result: the shown colour as a swatch and as the 8-bit values a PNG stores (in
/// `encoding`), beside the unclamped total.
pub(super) fn result(ui: &mut Ui, e: &Evaluation, encoding: lightlab_render::output::Encoding, format: NumberFormat) {
    let p = &e.point;
    let bytes = [0, 1, 2].map(|c| lightlab_render::output::encode_channel(p.color[c], encoding));
    ui.horizontal(|ui| {
        let (rect, _) = ui.allocate_exact_size(Vec2::new(54.0, 36.0), Sense::hover());
        ui.painter()
            .rect_filled(rect, 4.0, Color32::from_rgb(bytes[0], bytes[1], bytes[2]));
        ui.painter().rect_stroke(
            rect,
            4.0,
            Stroke::new(1.5, theme::INSPECTOR_SWATCH_OUTLINE),
            egui::StrokeKind::Outside,
        );
        ui.vertical(|ui| {
            ui.label(
                RichText::new(format!("8-bit ({}, {}, {})", bytes[0], bytes[1], bytes[2]))
                    .monospace()
                    .strong()
                    .size(16.0),
            );
            let enc = match encoding {
                lightlab_render::output::Encoding::Srgb => "sRGB",
                lightlab_render::output::Encoding::Linear => "linear",
            };
            ui.label(
                RichText::new(format!(
                    "what a PNG stores ({enc}) for I = ({}, {}, {}) clamped to 1",
                    format.num(p.unclamped.x),
                    format.num(p.unclamped.y),
                    format.num(p.unclamped.z)
                ))
                .color(ui.visuals().weak_text_color()),
            );
        });
    });
}

/// The factors of each light at the pin: a row per light where the width allows, otherwise
/// (a narrow dock) a column per light and a row per factor; where even that is too wide, it
/// scrolls sideways inside its own strip rather than being cut off.
pub(super) fn factor_grid(ui: &mut Ui, scene: &Scene, e: &Evaluation, format: NumberFormat) {
    let gl = scene.model == Model::OpenGl;
    let names = ["N·L", "θ", if gl { "N·H" } else { "V·R" }, "φ", "d", "f_rad", "f_ang"];
    let rows: Vec<(usize, [String; 7])> = e
        .lights
        .iter()
        .map(|t| {
            (
                t.index,
                [
                    format.num(t.n_dot_l),
                    fmt_deg(t.n_dot_l),
                    format.num(t.spec_cos),
                    fmt_deg(t.spec_cos),
                    t.distance.map(|d| format.num(d)).unwrap_or_else(|| "∞".into()),
                    format.num(t.f_rad),
                    format.num(t.f_ang),
                ],
            )
        })
        .collect();
    // Each column's width as drawn (its widest cell), for the two layouts' widths.
    let (gap, painter) = (14.0, ui.painter().clone());
    let width_of = |text: &str, style: egui::TextStyle| {
        painter
            .layout_no_wrap(text.to_owned(), style.resolve(ui.style()), Color32::WHITE)
            .size()
            .x
    };
    let mono = |v: &String| width_of(v, egui::TextStyle::Monospace);
    let name = rows
        .iter()
        .map(|(i, _)| width_of(&format!("light {i}"), egui::TextStyle::Body))
        .fold(0.0, f32::max);
    let across = name
        + (0..names.len())
            .map(|k| {
                let widest = rows.iter().map(|(_, v)| mono(&v[k])).fold(0.0, f32::max);
                widest.max(width_of(names[k], egui::TextStyle::Body)) + gap
            })
            .sum::<f32>();
    let down_width = names
        .iter()
        .map(|n| width_of(n, egui::TextStyle::Body))
        .fold(0.0, f32::max)
        + rows
            .iter()
            .map(|(i, v)| {
                v.iter()
                    .map(mono)
                    .fold(width_of(&format!("light {i}"), egui::TextStyle::Body), f32::max)
                    + gap
            })
            .sum::<f32>();
    let light_label = |i: usize| {
        RichText::new(format!("light {i}"))
            .strong()
            .color(light_color(scene, i))
    };
    if ui.available_width() >= across {
        egui::Grid::new("inspector-factors")
            .striped(true)
            .spacing([gap, 4.0])
            .show(ui, |ui| {
                ui.label("");
                for h in names {
                    ui.label(RichText::new(h).strong());
                }
                ui.end_row();
                for (i, values) in &rows {
                    ui.label(light_label(*i));
                    for v in values {
                        ui.monospace(v);
                    }
                    ui.end_row();
                }
            });
        return;
    }
    let down = |ui: &mut Ui| {
        egui::Grid::new("inspector-factors")
            .striped(true)
            .spacing([gap, 4.0])
            .show(ui, |ui| {
                ui.label("");
                for (i, _) in &rows {
                    ui.label(light_label(*i));
                }
                ui.end_row();
                for (k, h) in names.iter().enumerate() {
                    ui.label(RichText::new(*h).strong());
                    for (_, values) in &rows {
                        ui.monospace(&values[k]);
                    }
                    ui.end_row();
                }
            });
    };
    if ui.available_width() >= down_width {
        down(ui);
    } else {
        egui::ScrollArea::horizontal()
            .id_salt("inspector-factors-scroll")
            .show(ui, down);
    }
}

/// The terms, R G B: every light's parts for the light `expanded`, one line (its sum) for each
/// of the others, then the totals.
pub(super) fn totals_grid(ui: &mut Ui, e: &Evaluation, gl: bool, expanded: usize, format: NumberFormat) {
    egui::Grid::new("inspector-totals")
        .striped(true)
        .spacing([18.0, 3.0])
        .show(ui, |ui| {
            for h in ["term", "R", "G", "B"] {
                ui.label(RichText::new(h).strong());
            }
            ui.end_row();
            let row = |ui: &mut Ui, name: String, v: lightlab_model::shading::Rgb, strong: bool| {
                ui.label(if strong {
                    RichText::new(name).strong()
                } else {
                    RichText::new(name)
                });
                for c in 0..3 {
                    ui.monospace(format.num(v[c]));
                }
                ui.end_row();
            };
            for t in &e.lights {
                if t.index != expanded && e.lights.len() > 1 {
                    let sum = t.diffuse + t.specular + if gl { t.ambient } else { Default::default() };
                    row(ui, format!("light {} (all its terms)", t.index), sum, false);
                    continue;
                }
                if gl {
                    row(ui, format!("light {} ambient", t.index), t.ambient, false);
                }
                row(ui, format!("light {} diffuse", t.index), t.diffuse, false);
                row(ui, format!("light {} specular", t.index), t.specular, false);
            }
            let p = &e.point;
            for (name, v) in [
                ("emission", p.emission),
                ("ambient (all)", p.ambient),
                ("diffuse (all)", p.diffuse),
                ("specular (all)", p.specular),
            ] {
                row(ui, name.to_string(), v, false);
            }
            row(ui, "total I (unclamped)".into(), p.unclamped, true);
            row(ui, "shown (clamped to 1)".into(), p.color, true);
        });
}
