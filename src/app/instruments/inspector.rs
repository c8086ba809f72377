//! The pixel inspector's panel: a clicked pixel becomes a surface point
//! ([`crate::readout::pick`]), and the panel draws what [`crate::readout::readout`] says there
//! (N·L, V·R (N·H), d, f_rad, f_ang, each light's terms and the lecture's equation with the
//! numbers put in) beside an arrow diagram, and marks the point in the screen and world views.
//! The numbers are those `lightlab eval` prints for the same point, written in the
//! [`NumberFormat`] the instruments hand in.

use egui::{Align2, Color32, FontId, Painter, Pos2, Rect, RichText, Sense, Stroke, Ui, Vec2};
use glam::DVec3;
use serde::{Deserialize, Serialize};

use super::{Inputs, light_color, note};
use crate::mesh::Mesh;
use crate::readout::{NumberFormat, Pin, equations_shown, evaluate_at, fmt_deg, readout};
use crate::scene::Scene;
use crate::shading::{Evaluation, Model};

/// The inspector's settings.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct InspectorState {
    /// The pinned point, if any.
    pub pin: Option<Pin>,
    /// Which light's L and R (H) the arrow diagrams show (index into the scene's lights).
    pub light: usize,
}

/// What the inspector reads from the screen view's own image ([`super::grid`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GridFacts {
    /// The image's size in pixels (width, height).
    pub size: [u32; 2],
    /// The largest unclamped channel over the object (the over-range view's maximum).
    pub max: f64,
    /// The brightest pixel as a pin (`None` when nothing is covered).
    pub brightest: Option<Pin>,
    /// The image's unclamped value at the pinned pixel, where the pin lies on this grid.
    pub at_pin: Option<crate::shading::Rgb>,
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
        });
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
        if let Some(v) = facts.and_then(|f| f.at_pin) {
            ui.label(RichText::new(format!("screen pixel max I = {}", format.num(v.max_element()))).strong())
                .on_hover_text(format!(
                    "The screen view's image here: R {}, G {}, B {}",
                    format.num(v.x),
                    format.num(v.y),
                    format.num(v.z)
                ));
        }
    });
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
        paint_diagram(ui.painter(), rect, scene, e, state.light);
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
        factor_grid(ui, scene, e, format);
        ui.add_space(6.0);
        result(ui, e, inputs.encoding, format);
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
                Color32::from_gray(235)
            } else {
                CHANNEL_COLORS[c]
            };
            ui.label(RichText::new(format!("{label}{eq}")).monospace().size(14.5).color(col));
        }
        ui.add_space(6.0);
        egui::CollapsingHeader::new(RichText::new("Every term, R G B").strong())
            .id_salt("inspector-totals-open")
            .default_open(!docked)
            .show(ui, |ui| totals_grid(ui, e, gl, state.light, format));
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
    } else {
        ui.horizontal_top(|ui| {
            left(ui, state);
            ui.vertical(|ui| numbers(ui, state));
        });
        ui.add_space(6.0);
        equation(ui, state);
    }
}

/// The result: the shown colour as a swatch and as the 8-bit values a PNG stores (in
/// `encoding`), beside the unclamped total.
fn result(ui: &mut Ui, e: &Evaluation, encoding: crate::output::Encoding, format: NumberFormat) {
    let p = &e.point;
    let bytes = [0, 1, 2].map(|c| crate::output::encode_channel(p.color[c], encoding));
    ui.horizontal(|ui| {
        let (rect, _) = ui.allocate_exact_size(Vec2::new(54.0, 36.0), Sense::hover());
        ui.painter()
            .rect_filled(rect, 4.0, Color32::from_rgb(bytes[0], bytes[1], bytes[2]));
        ui.painter().rect_stroke(
            rect,
            4.0,
            Stroke::new(1.5, Color32::from_gray(200)),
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
                crate::output::Encoding::Srgb => "sRGB",
                crate::output::Encoding::Linear => "linear",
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

fn factor_grid(ui: &mut Ui, scene: &Scene, e: &Evaluation, format: NumberFormat) {
    let gl = scene.model == Model::OpenGl;
    egui::Grid::new("inspector-factors")
        .striped(true)
        .spacing([14.0, 4.0])
        .show(ui, |ui| {
            for h in [
                "",
                "N·L",
                "θ",
                if gl { "N·H" } else { "V·R" },
                "φ",
                "d",
                "f_rad",
                "f_ang",
            ] {
                ui.label(RichText::new(h).strong());
            }
            ui.end_row();
            for t in &e.lights {
                ui.label(
                    RichText::new(format!("light {}", t.index))
                        .strong()
                        .color(light_color(scene, t.index)),
                );
                ui.monospace(format.num(t.n_dot_l));
                ui.monospace(fmt_deg(t.n_dot_l));
                ui.monospace(format.num(t.spec_cos));
                ui.monospace(fmt_deg(t.spec_cos));
                ui.monospace(t.distance.map(|d| format.num(d)).unwrap_or_else(|| "∞".into()));
                ui.monospace(format.num(t.f_rad));
                ui.monospace(format.num(t.f_ang));
                ui.end_row();
            }
        });
}

/// The terms, R G B: every light's parts for the light `expanded`, one line (its sum) for each
/// of the others, then the totals.
fn totals_grid(ui: &mut Ui, e: &Evaluation, gl: bool, expanded: usize, format: NumberFormat) {
    egui::Grid::new("inspector-totals")
        .striped(true)
        .spacing([18.0, 3.0])
        .show(ui, |ui| {
            for h in ["term", "R", "G", "B"] {
                ui.label(RichText::new(h).strong());
            }
            ui.end_row();
            let row = |ui: &mut Ui, name: String, v: crate::shading::Rgb, strong: bool| {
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

/// The colours of the equations of the red, green and blue channels.
const CHANNEL_COLORS: [Color32; 3] = [
    Color32::from_rgb(255, 130, 120),
    Color32::from_rgb(130, 230, 130),
    Color32::from_rgb(140, 170, 255),
];

/// Arrow colours: N, L, V, R/H.
pub const ARROW_COLORS: [Color32; 4] = [
    Color32::from_rgb(235, 235, 235),
    Color32::from_rgb(255, 200, 60),
    Color32::from_rgb(110, 220, 120),
    Color32::from_rgb(90, 200, 255),
];

fn arrow(p: &Painter, from: Pos2, to: Pos2, color: Color32, label: &str, width: f32) {
    arrow_label_offset(p, from, to, color, label, width, Vec2::ZERO);
}

/// [`arrow`] with the label moved by `offset` (to keep near-parallel arrows readable).
fn arrow_label_offset(p: &Painter, from: Pos2, to: Pos2, color: Color32, label: &str, width: f32, offset: Vec2) {
    let d = to - from;
    if d.length() < 1.0 {
        return;
    }
    let stroke = Stroke::new(width, color);
    p.line_segment([from, to], stroke);
    let dir = d.normalized();
    let side = Vec2::new(-dir.y, dir.x);
    let head = 9.0;
    p.line_segment([to, to - dir * head + side * head * 0.5], stroke);
    p.line_segment([to, to - dir * head - side * head * 0.5], stroke);
    p.text(
        to + dir * 10.0 + offset,
        Align2::CENTER_CENTER,
        label,
        FontId::proportional(17.0),
        color,
    );
}

/// The arrow diagram: the tangent plane seen edge-on with N up and L in the drawing plane
/// (the plane of incidence, where R lies too), V drawn with its out-of-plane part tilted.
fn paint_diagram(p: &Painter, rect: Rect, scene: &Scene, e: &Evaluation, light: usize) {
    p.rect_filled(rect, 6.0, Color32::from_rgb(18, 19, 24));
    let n = e.point.normal;
    let t = e.lights.iter().find(|t| t.index == light);
    let up = if n.length_squared() > 0.0 { n } else { DVec3::Y };
    let lin = t.map(|t| t.l).unwrap_or(e.point.view);
    let mut right = lin - up * lin.dot(up);
    if right.length_squared() < 1e-12 {
        right = e.point.view - up * e.point.view.dot(up);
    }
    let right = right.try_normalize().unwrap_or_else(|| up.any_orthonormal_vector());
    // L is drawn towards the left, so that R (its mirror image) points to the right.
    let right = -right;
    let depth = right.cross(up);
    let origin = rect.center_bottom() + Vec2::new(0.0, -44.0);
    let s = rect.height().min(rect.width()) * 0.52;
    let proj = |v: DVec3| {
        origin
            + Vec2::new(
                (v.dot(right) + 0.35 * v.dot(depth)) as f32,
                -(v.dot(up) + 0.25 * v.dot(depth)) as f32,
            ) * s
    };
    // The surface, edge-on, hatched underneath.
    let half = rect.width() * 0.45;
    let surf = Stroke::new(2.0, Color32::from_gray(150));
    p.line_segment([origin - Vec2::new(half, 0.0), origin + Vec2::new(half, 0.0)], surf);
    let mut x = -half;
    while x < half {
        p.line_segment(
            [origin + Vec2::new(x, 0.0), origin + Vec2::new(x - 8.0, 8.0)],
            Stroke::new(1.0, Color32::from_gray(90)),
        );
        x += 12.0;
    }
    arrow(p, origin, proj(n), ARROW_COLORS[0], "N", 2.5);
    arrow(p, origin, proj(e.point.view), ARROW_COLORS[2], "V", 2.5);
    if let Some(t) = t {
        arrow(p, origin, proj(t.l), ARROW_COLORS[1], "L", 2.5);
        let gl = scene.model == Model::OpenGl;
        let label = if gl { "H" } else { "R" };
        // Labels of arrows within ~12° of N or V would overlap theirs: move this one aside.
        let close = [n, e.point.view].iter().any(|o| o.dot(t.r_or_h) > 0.978);
        let offset = if close { Vec2::new(15.0, 6.0) } else { Vec2::ZERO };
        arrow_label_offset(p, origin, proj(t.r_or_h), ARROW_COLORS[3], label, 2.5, offset);
        // θ between N and L, φ between V and R (or N and H), as arcs with their degrees.
        let arc = |a: DVec3, b: DVec3, radius: f64, color: Color32, text: String| {
            let dir = |k: f64| (a * (1.0 - k) + b * k).try_normalize();
            let pts: Vec<Pos2> = (0..=32)
                .filter_map(|i| dir(i as f64 / 32.0))
                .map(|v| proj(v * radius))
                .collect();
            p.add(egui::Shape::line(pts, Stroke::new(2.0, color)));
            if let Some(mid) = dir(0.5) {
                let at = proj(mid * (radius + 0.2));
                let galley = p.layout_no_wrap(text, FontId::proportional(15.0), color);
                let r = Align2::CENTER_CENTER.anchor_size(at, galley.size());
                p.rect_filled(r.expand(2.0), 3.0, Color32::from_rgba_unmultiplied(18, 19, 24, 220));
                p.galley(r.min, galley, color);
            }
        };
        if t.n_dot_l > -1.0 {
            arc(n, t.l, 0.42, ARROW_COLORS[1], format!("θ {}", fmt_deg(t.n_dot_l)));
        }
        let (from, to) = if gl { (n, t.r_or_h) } else { (e.point.view, t.r_or_h) };
        arc(from, to, 0.7, ARROW_COLORS[3], format!("φ {}", fmt_deg(t.spec_cos)));
    }
    p.circle_filled(origin, 4.0, Color32::WHITE);
    p.text(
        rect.left_bottom() + Vec2::new(8.0, -8.0),
        Align2::LEFT_BOTTOM,
        format!("at the pin, light {light}"),
        FontId::proportional(13.0),
        Color32::from_gray(150),
    );
}

/// Marks the pinned point in the screen view and draws its N, L, V and R (H) arrows there.
/// `shown` and `size` are the scene and the pixel size the view was rendered with.
#[allow(clippy::too_many_arguments)]
pub fn paint_screen_marker(
    p: &Painter,
    rect: Rect,
    ppp: f32,
    shown: &Scene,
    mesh: &Mesh,
    size: [u32; 2],
    pin: &Pin,
    state: &InspectorState,
) {
    let shown = &*shown.in_world();
    let frame = crate::cpu::scene_frame(shown, mesh, size[0], size[1]);
    let to_screen = |w: DVec3| -> Option<Pos2> {
        let c = frame.view_projection * w.extend(1.0);
        if c.w <= 1e-9 {
            return None;
        }
        let x = (c.x / c.w + 1.0) * 0.5 * size[0] as f64;
        let y = (1.0 - c.y / c.w) * 0.5 * size[1] as f64;
        Some(rect.min + Vec2::new(x as f32, y as f32) / ppp)
    };
    let Some(at) = to_screen(pin.position) else { return };
    let e = evaluate_at(shown, pin);
    let len = 0.6 * mesh.bounds().1.max(1e-6);
    let draw = |v: DVec3, color: Color32, label: &str| {
        if let Some(tip) = to_screen(pin.position + v * len) {
            let outline = Stroke::new(5.0, Color32::from_black_alpha(170));
            p.line_segment([at, tip], outline);
            arrow(p, at, tip, color, label, 2.5);
        }
    };
    draw(e.point.normal, ARROW_COLORS[0], "N");
    if let Some(t) = e.lights.iter().find(|t| t.index == state.light).or(e.lights.first()) {
        draw(t.l, ARROW_COLORS[1], "L");
        draw(
            t.r_or_h,
            ARROW_COLORS[3],
            if shown.model == Model::OpenGl { "H" } else { "R" },
        );
    }
    // V points at the eye, so it is drawn foreshortened; a ring marks the point.
    draw(e.point.view, ARROW_COLORS[2], "V");
    p.circle_stroke(at, 7.0, Stroke::new(3.0, Color32::BLACK));
    p.circle_stroke(at, 7.0, Stroke::new(1.5, Color32::from_rgb(255, 80, 200)));
}

/// Marks the pinned point in the world view: its N, L, V and R (H) arrows, and a dashed ray
/// to the selected light labelled with its distance d.
pub fn paint_world_marker(
    p: &Painter,
    proj: &crate::app::world_camera::Projector,
    scene: &Scene,
    pin: &Pin,
    state: &InspectorState,
    format: NumberFormat,
) {
    let Some((at, _)) = proj.project(pin.position) else {
        return;
    };
    let scene = &*scene.in_world();
    let e = evaluate_at(scene, pin);
    let len = 0.8;
    let draw = |v: DVec3, color: Color32, label: &str| {
        if let Some((tip, _)) = proj.project(pin.position + v * len) {
            p.line_segment([at, tip], Stroke::new(5.0, Color32::from_black_alpha(170)));
            arrow(p, at, tip, color, label, 2.5);
        }
    };
    let light = e.lights.iter().find(|t| t.index == state.light).or(e.lights.first());
    if let Some(t) = light
        && let Some(lp) = scene.lights.get(t.index).and_then(|l| l.kind.position())
        && let Some((ls, _)) = proj.project(lp)
    {
        p.add(egui::Shape::dashed_line(
            &[at, ls],
            Stroke::new(1.5, ARROW_COLORS[1].gamma_multiply(0.7)),
            6.0,
            5.0,
        ));
        if let Some(d) = t.distance {
            p.text(
                at + (ls - at) * 0.5 + Vec2::new(6.0, -6.0),
                Align2::LEFT_BOTTOM,
                format!("d = {}", format.num(d)),
                FontId::proportional(15.0),
                ARROW_COLORS[1],
            );
        }
    }
    draw(e.point.normal, ARROW_COLORS[0], "N");
    if let Some(t) = light {
        draw(t.l, ARROW_COLORS[1], "L");
        draw(
            t.r_or_h,
            ARROW_COLORS[3],
            if scene.model == Model::OpenGl { "H" } else { "R" },
        );
    }
    draw(e.point.view, ARROW_COLORS[2], "V");
    p.circle_filled(at, 4.5, Color32::from_rgb(255, 80, 200));
}
