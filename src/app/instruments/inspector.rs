//! The pixel inspector: a clicked pixel becomes a surface point (position, interpolated
//! normal, facing); [`crate::shading::evaluate`] gives every factor there, and the panel
//! writes N·L, V·R (N·H), d, f_rad, f_ang, each light's terms and the lecture's equation with
//! the numbers put in. The numbers are those `lightlab eval` prints for the same point,
//! rounded to [`DEFAULT_DIGITS`] significant digits unless the user asks for more
//! ([`set_digits`]).

use egui::{Align2, Color32, FontId, Painter, Pos2, Rect, RichText, Sense, Stroke, Ui, Vec2};
use glam::{DVec3, DVec4};
use serde::{Deserialize, Serialize};

use super::{Inputs, light_color, note};
use crate::mesh::Mesh;
use crate::scene::Scene;
use crate::shading::{Evaluation, Facing, LightKind, Model, SurfacePoint, evaluate};

/// Significant digits of the numbers the instruments show, unless the user asks for more.
pub const DEFAULT_DIGITS: usize = 3;

/// The most significant digits a user can ask for.
pub const MAX_DIGITS: usize = 10;

thread_local! {
    static DIGITS: std::cell::Cell<usize> = const { std::cell::Cell::new(DEFAULT_DIGITS) };
}

/// Sets the significant digits [`fmt_num`] gives on this thread (clamped to 1–[`MAX_DIGITS`]);
/// the explorer sets it from the instruments' state each frame.
pub fn set_digits(digits: usize) {
    DIGITS.with(|d| d.set(digits.clamp(1, MAX_DIGITS)));
}

/// The significant digits [`fmt_num`] gives on this thread.
pub fn digits() -> usize {
    DIGITS.with(|d| d.get())
}

/// `x` with `digits` significant digits: fixed-point from 1e-4 to below 1e6 (`0.907`,
/// `1.17`, `32.0`, `0.000123`), else scientific (`1.23e-7`); zero as `0` with the digits'
/// places (`0.00`); no negative zero. Not-a-number and infinities as Rust writes them.
pub fn fmt_sig(x: f64, digits: usize) -> String {
    let digits = digits.clamp(1, MAX_DIGITS);
    if !x.is_finite() {
        return format!("{x}");
    }
    let a = x.abs();
    let s = if a == 0.0 {
        format!("{:.*}", digits - 1, 0.0)
    } else if (1e-4..1e6).contains(&a) {
        let mag = a.log10().floor() as i32;
        let places = (digits as i32 - 1 - mag).max(0) as usize;
        let s = format!("{x:.places$}");
        // Rounding up may add a digit (9.996 → 10.00): one place fewer then.
        let rounded: f64 = s.parse().unwrap_or(x);
        if places > 0 && rounded.abs() >= 10f64.powi(mag + 1) {
            format!("{x:.*}", places - 1)
        } else {
            s
        }
    } else {
        format!("{x:.*e}", digits - 1)
    };
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

/// A pinned surface point, world space.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pin {
    /// The image pixel that was clicked (column, row).
    pub pixel: [u32; 2],
    /// The surface point under the pixel centre.
    pub position: DVec3,
    /// The vertex normals interpolated there (not normalised: the model normalises).
    pub normal: DVec3,
    /// Whether the front of the triangle faces the camera.
    pub front: bool,
}

impl Pin {
    /// The pin as the shading core's surface point.
    pub fn surface_point(&self) -> SurfacePoint {
        SurfacePoint {
            position: self.position,
            normal: self.normal,
            facing: if self.front { Facing::Front } else { Facing::Back },
        }
    }
}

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

/// Formats a number as the instruments show it: [`digits`] significant digits ([`fmt_sig`]).
pub fn fmt_num(x: f64) -> String {
    fmt_sig(x, digits())
}

/// A vector as `(x, y, z)`, each with [`fmt_num`].
pub fn fmt_vec(v: DVec3) -> String {
    format!("({}, {}, {})", fmt_num(v.x), fmt_num(v.y), fmt_num(v.z))
}

/// An exponent: whole numbers without decimals.
fn fmt_exp(e: f64) -> String {
    if e.fract() == 0.0 && e.abs() < 1e15 {
        format!("{e:.0}")
    } else {
        fmt_num(e)
    }
}

/// The surface point under pixel (`px`, `py`) of a `width`×`height` image of `scene`: the
/// nearest triangle hit by the ray through the pixel centre (between the near and far
/// planes), with the barycentric weights there (in world space, so perspective-correct: the
/// weights [`crate::cpu::rasterize`] gives at that pixel). `None` on the background.
pub fn pick(scene: &Scene, mesh: &Mesh, width: u32, height: u32, px: u32, py: u32) -> Option<Pin> {
    if px >= width || py >= height || width == 0 || height == 0 {
        return None;
    }
    let frame = crate::cpu::scene_frame(scene, mesh, width, height);
    let inv = frame.view_projection.inverse();
    let ndc_x = (px as f64 + 0.5) / width as f64 * 2.0 - 1.0;
    let ndc_y = 1.0 - (py as f64 + 0.5) / height as f64 * 2.0;
    let unproject = |z: f64| {
        let p: DVec4 = inv * DVec4::new(ndc_x, ndc_y, z, 1.0);
        p.truncate() / p.w
    };
    let (near, far) = (unproject(0.0), unproject(1.0));
    let dir = far - near;
    if !dir.is_finite() || dir.length_squared() == 0.0 {
        return None;
    }
    let mut best: Option<(f64, usize, DVec3)> = None;
    for (t, tri) in mesh.indices.chunks_exact(3).enumerate() {
        let get = |i: u32| mesh.positions.get(i as usize).copied();
        let (Some(a), Some(b), Some(c)) = (get(tri[0]), get(tri[1]), get(tri[2])) else {
            continue;
        };
        // Möller–Trumbore, with the segment near → far as the ray (s in [0, 1]).
        let (e1, e2) = (b - a, c - a);
        let p = dir.cross(e2);
        let det = e1.dot(p);
        if det == 0.0 || !det.is_finite() {
            continue;
        }
        let inv_det = 1.0 / det;
        let s0 = near - a;
        let u = s0.dot(p) * inv_det;
        if !(0.0..=1.0).contains(&u) {
            continue;
        }
        let q = s0.cross(e1);
        let v = dir.dot(q) * inv_det;
        if v < 0.0 || u + v > 1.0 {
            continue;
        }
        let s = e2.dot(q) * inv_det;
        if !(0.0..=1.0).contains(&s) || best.is_some_and(|(bs, _, _)| s >= bs) {
            continue;
        }
        best = Some((s, t, DVec3::new(1.0 - u - v, u, v)));
    }
    let (_, t, bary) = best?;
    let tri = &mesh.indices[3 * t..3 * t + 3];
    let [i0, i1, i2] = [tri[0] as usize, tri[1] as usize, tri[2] as usize];
    let position = mesh.positions[i0] * bary.x + mesh.positions[i1] * bary.y + mesh.positions[i2] * bary.z;
    let n = |i: usize| mesh.normals.get(i).copied().unwrap_or(DVec3::ZERO);
    let normal = n(i0) * bary.x + n(i1) * bary.y + n(i2) * bary.z;
    // Counter-clockwise on screen (the front) is the side the geometric normal points to.
    let geometric = (mesh.positions[i1] - mesh.positions[i0]).cross(mesh.positions[i2] - mesh.positions[i0]);
    let front = geometric.dot(scene.camera.eye - position) > 0.0;
    Some(Pin {
        pixel: [px, py],
        position,
        normal,
        front,
    })
}

/// One number the inspector shows, with where `lightlab eval` prints the same number.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// JSON pointer into one sample of `lightlab eval`'s output, e.g. `/terms/lights/0/n_dot_l`.
    pub pointer: String,
    /// What the number is, as shown.
    pub label: String,
    /// The number as shown ([`fmt_num`]).
    pub value: String,
}

/// Everything the inspector shows about one point, as text.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Readout {
    /// The evaluation itself.
    pub evaluation: Evaluation,
    /// Every number, labelled.
    pub rows: Vec<Row>,
    /// The model's equation with the numbers put in, one per channel (R, G, B); each is a few
    /// lines.
    pub equations: [String; 3],
    /// The equation in symbols.
    pub symbolic: String,
}

const CHANNELS: [&str; 3] = ["R", "G", "B"];

/// The inspector's readout of `pin` in `scene`, computed with [`crate::shading::evaluate`]
/// exactly as `lightlab eval` does.
pub fn readout(scene: &Scene, pin: &Pin) -> Readout {
    let scene = &*scene.in_world();
    let e = evaluate(
        &scene.lighting(),
        &scene.material,
        &pin.surface_point(),
        &scene.viewer(),
    );
    let gl = scene.model == Model::OpenGl;
    let mut rows = Vec::new();
    let mut push = |pointer: String, label: String, x: f64| {
        rows.push(Row {
            pointer,
            label,
            value: fmt_num(x),
        })
    };
    let pt = &e.point;
    for (k, axis) in ["x", "y", "z"].iter().enumerate() {
        push(format!("/terms/N/{k}"), format!("N.{axis}"), pt.normal[k]);
        push(format!("/terms/V/{k}"), format!("V.{axis}"), pt.view[k]);
    }
    for (j, t) in e.lights.iter().enumerate() {
        let p = format!("/terms/lights/{j}");
        let name = format!("light {}", t.index);
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            push(format!("{p}/L/{k}"), format!("{name} L.{axis}"), t.l[k]);
            push(
                format!("{p}/{}/{k}", if gl { "H" } else { "R" }),
                format!("{name} {}.{axis}", if gl { "H" } else { "R" }),
                t.r_or_h[k],
            );
        }
        push(format!("{p}/n_dot_l"), format!("{name} N·L"), t.n_dot_l);
        push(
            format!("{p}/{}", if gl { "n_dot_h" } else { "v_dot_r" }),
            format!("{name} {}", if gl { "N·H" } else { "V·R" }),
            t.spec_cos,
        );
        if let Some(d) = t.distance {
            push(format!("{p}/distance"), format!("{name} d"), d);
        }
        push(format!("{p}/f_rad"), format!("{name} f_rad"), t.f_rad);
        push(format!("{p}/f_ang"), format!("{name} f_ang"), t.f_ang);
        if let (Some(c), Some(LightKind::Spot { .. })) = (t.spot_cos, scene.lights.get(t.index).map(|l| l.kind)) {
            push(format!("{p}/cos_phi"), format!("{name} cos φ"), c);
        }
        for (k, ch) in CHANNELS.iter().enumerate() {
            push(format!("{p}/ambient/{k}"), format!("{name} ambient {ch}"), t.ambient[k]);
            push(format!("{p}/diffuse/{k}"), format!("{name} diffuse {ch}"), t.diffuse[k]);
            push(
                format!("{p}/specular/{k}"),
                format!("{name} specular {ch}"),
                t.specular[k],
            );
        }
    }
    for (k, ch) in CHANNELS.iter().enumerate() {
        push(format!("/terms/emission/{k}"), format!("emission {ch}"), pt.emission[k]);
        push(format!("/terms/ambient/{k}"), format!("ambient {ch}"), pt.ambient[k]);
        push(format!("/terms/diffuse/{k}"), format!("diffuse {ch}"), pt.diffuse[k]);
        push(format!("/terms/specular/{k}"), format!("specular {ch}"), pt.specular[k]);
        push(format!("/unclamped/{k}"), format!("I {ch} unclamped"), pt.unclamped[k]);
        push(format!("/color/{k}"), format!("I {ch} shown"), pt.color[k]);
    }
    let symbolic = if gl {
        "I = ke + ka·Ia + Σ att·spot·( ka·La + kd·Ld·(N·L) + ks·Ls·(N·H)^s )".to_string()
    } else {
        "I = ke + ka·Ia + Σ f_rad·f_ang·( kd·Il·(N·L) + ks·Il·(V·R)^ns )".to_string()
    };
    let equations = [0, 1, 2].map(|c| equation(scene, &e, c));
    Readout {
        evaluation: e,
        rows,
        equations,
        symbolic,
    }
}

/// The equation of channel `c` with the numbers put in.
fn equation(scene: &Scene, e: &Evaluation, c: usize) -> String {
    let m = &scene.material;
    let gl = scene.model == Model::OpenGl;
    let f = fmt_num;
    let mut s = format!(
        "I_{} = {} + {}·{}",
        CHANNELS[c],
        f(m.emission[c]),
        f(m.ambient[c]),
        f(scene.ambient[c])
    );
    for t in &e.lights {
        let Some(light) = scene.lights.get(t.index) else {
            continue;
        };
        let lit = t.n_dot_l > 0.0 && t.f_rad * t.f_ang > 0.0;
        let spec_on = lit && t.spec_cos > 0.0;
        let diffuse = if lit {
            format!("{}·{}·{}", f(m.diffuse[c]), f(light.diffuse[c]), f(t.n_dot_l))
        } else {
            "0".into()
        };
        let specular = if spec_on {
            format!(
                "{}·{}·({}^{} = {})",
                f(m.specular[c]),
                f(light.specular[c]),
                f(t.spec_cos),
                fmt_exp(m.shininess),
                f(t.spec_cos.powf(m.shininess))
            )
        } else {
            "0".into()
        };
        let ambient = if gl {
            format!("{}·{} + ", f(m.ambient[c]), f(light.ambient[c]))
        } else {
            String::new()
        };
        let why = if t.f_rad * t.f_ang <= 0.0 {
            ": outside the cone"
        } else if t.n_dot_l <= 0.0 {
            ": N·L ≤ 0, the surface faces away"
        } else if t.spec_cos <= 0.0 {
            if gl {
                ": N·H ≤ 0, no highlight"
            } else {
                ": V·R ≤ 0, no highlight"
            }
        } else {
            ""
        };
        let head = format!("    + {}·{}·(", f(t.f_rad), f(t.f_ang));
        let one_line = format!("{head}{ambient}{diffuse} + {specular})");
        let many = e.lights.len() > 1;
        let tag = if many || !why.is_empty() {
            format!("   [light {}{why}]", t.index)
        } else {
            String::new()
        };
        if !many && one_line.chars().count() + tag.chars().count() <= 72 {
            s += &format!("\n{one_line}{tag}");
        } else {
            // The specular part on a line of its own, under the "(", followed by the light.
            let indent = " ".repeat(head.chars().count());
            s += &format!("\n{head}{ambient}{diffuse}\n{indent}+ {specular}){tag}");
        }
    }
    let pt = &e.point;
    s += &format!("\n    = {}", f(pt.unclamped[c]));
    if pt.unclamped[c] > 1.0 {
        s += &format!("  → shown as {} (clamped)", f(pt.color[c]));
    }
    s
}

/// Draws the inspector.
pub fn show(ui: &mut Ui, inputs: Inputs<'_>, state: &mut InspectorState, facts: Option<&GridFacts>) {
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
            ui.label(format!("screen view {w}×{h} px · brightest I = {}", fmt_num(f.max)));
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
    let r = readout(scene, &pin);
    let e = &r.evaluation;
    ui.horizontal_wrapped(|ui| {
        ui.label(
            RichText::new(format!("Pixel ({}, {})", pin.pixel[0], pin.pixel[1]))
                .strong()
                .size(16.0),
        );
        ui.label(format!("P = {}", fmt_vec(pin.position)));
        ui.label(if pin.front { "front face" } else { "back face" });
        if ui.button("Unpin").clicked() {
            state.pin = None;
        }
        if let Some(v) = facts.and_then(|f| f.at_pin) {
            ui.label(RichText::new(format!("screen pixel max I = {}", fmt_num(v.max_element()))).strong())
                .on_hover_text(format!(
                    "The screen view's image here: R {}, G {}, B {}",
                    fmt_num(v.x),
                    fmt_num(v.y),
                    fmt_num(v.z)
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
        factor_grid(ui, scene, e);
        ui.add_space(6.0);
        result(ui, e, inputs.encoding);
    };
    let equation = |ui: &mut Ui, state: &InspectorState| {
        ui.label(
            RichText::new(&r.symbolic)
                .monospace()
                .size(15.0)
                .color(super::super::theme::ACCENT),
        );
        for (label, eq, col) in shown_equations(&r) {
            ui.label(RichText::new(format!("{label}{eq}")).monospace().size(14.5).color(col));
        }
        ui.add_space(6.0);
        egui::CollapsingHeader::new(RichText::new("Every term, R G B").strong())
            .id_salt("inspector-totals-open")
            .default_open(!docked)
            .show(ui, |ui| totals_grid(ui, e, gl, state.light));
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
fn result(ui: &mut Ui, e: &Evaluation, encoding: crate::output::Encoding) {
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
                    fmt_num(p.unclamped.x),
                    fmt_num(p.unclamped.y),
                    fmt_num(p.unclamped.z)
                ))
                .color(ui.visuals().weak_text_color()),
            );
        });
    });
}

fn factor_grid(ui: &mut Ui, scene: &Scene, e: &Evaluation) {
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
                ui.monospace(fmt_num(t.n_dot_l));
                ui.monospace(fmt_deg(t.n_dot_l));
                ui.monospace(fmt_num(t.spec_cos));
                ui.monospace(fmt_deg(t.spec_cos));
                ui.monospace(t.distance.map(fmt_num).unwrap_or_else(|| "∞".into()));
                ui.monospace(fmt_num(t.f_rad));
                ui.monospace(fmt_num(t.f_ang));
                ui.end_row();
            }
        });
}

/// The angle whose cosine is `c`, in whole degrees and tenths: `57.3°`.
pub fn fmt_deg(c: f64) -> String {
    format!("{:.1}°", c.clamp(-1.0, 1.0).acos().to_degrees())
}

/// The terms, R G B: every light's parts for the light `expanded`, one line (its sum) for each
/// of the others, then the totals.
fn totals_grid(ui: &mut Ui, e: &Evaluation, gl: bool, expanded: usize) {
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
                    ui.monospace(fmt_num(v[c]));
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

/// The equations to show: one for all three channels when they read the same, else one per
/// channel; each with its label and colour.
fn shown_equations(r: &Readout) -> Vec<(String, String, Color32)> {
    let body = |eq: &str| {
        eq.split_once(" = ")
            .map(|(_, b)| b.to_string())
            .unwrap_or_else(|| eq.to_string())
    };
    let bodies: Vec<String> = r.equations.iter().map(|e| body(e)).collect();
    if bodies[0] == bodies[1] && bodies[1] == bodies[2] {
        return vec![(
            "I = ".into(),
            format!("{}\n    (R = G = B: one equation for all three channels)", bodies[0]),
            Color32::from_gray(235),
        )];
    }
    let cols = [
        Color32::from_rgb(255, 130, 120),
        Color32::from_rgb(130, 230, 130),
        Color32::from_rgb(140, 170, 255),
    ];
    (0..3)
        .map(|c| (format!("I_{} = ", CHANNELS[c]), bodies[c].clone(), cols[c]))
        .collect()
}

/// The equations as the inspector shows them, `(label, text)`: one for all three channels
/// when they read the same, else one per channel.
pub fn equations_shown(r: &Readout) -> Vec<(String, String)> {
    shown_equations(r).into_iter().map(|(l, e, _)| (l, e)).collect()
}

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
    let e = evaluate(
        &shown.lighting(),
        &shown.material,
        &pin.surface_point(),
        &shown.viewer(),
    );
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
) {
    let Some((at, _)) = proj.project(pin.position) else {
        return;
    };
    let scene = &*scene.in_world();
    let e = evaluate(
        &scene.lighting(),
        &scene.material,
        &pin.surface_point(),
        &scene.viewer(),
    );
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
                format!("d = {}", fmt_num(d)),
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

#[cfg(test)]
mod tests {
    use super::fmt_sig;

    #[test]
    fn significant_digits() {
        for (x, d, want) in [
            (0.907_012, 3, "0.907"),
            (1.1737, 3, "1.17"),
            (1.1769, 3, "1.18"),
            (32.0, 3, "32.0"),
            (0.0, 3, "0.00"),
            (-0.0001, 2, "-0.00010"),
            (-0.000_000_4, 3, "-4.00e-7"),
            (9.996, 3, "10.0"),
            (0.09996, 3, "0.100"),
            (123_456.0, 3, "123456"),
            (2.5e6, 3, "2.50e6"),
            (-1e-12, 1, "-1e-12"),
            (1.1737, 5, "1.1737"),
        ] {
            assert_eq!(fmt_sig(x, d), want, "{x} to {d} digits");
        }
        // No negative zero.
        assert_eq!(fmt_sig(-0.0, 3), "0.00");
        assert_eq!(fmt_sig(-0.00004, 1), "-4e-5");
    }
}
