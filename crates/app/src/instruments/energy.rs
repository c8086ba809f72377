//! The energy instrument: the share of a collimated white beam each term sends back into the
//! hemisphere (its directional albedo, `docs/energy.md`), against the angle of incidence θi
//! with the current θi marked, and against ns at the current θi with the lecture's reference
//! exponents marked; below them the plane-of-incidence plot ([`super::incidence`]). Every value comes from the shading core's
//! [`lightlab_model::shading::directional_albedo`]; a colour's share is the mean of its R, G and B.

use egui::{Color32, RichText, Ui};
use egui_plot::{Line, LineStyle, Plot, VLine};
use serde::{Deserialize, Serialize};

use super::incidence::{DIFFUSE, SPECULAR};
use super::inspector::InspectorState;
use super::plots::{REFERENCE_COLORS, REFERENCE_NS};
use super::widgets::{caption, note};
use crate::theme;
use lightlab_model::scene::Scene;
use lightlab_model::shading::{Material, Model, Rgb, SpecularNormalisation, directional_albedo};
use lightlab_teach::readout::NumberFormat;

/// The largest θi plotted, degrees: the lecture's lobes grow like 1/cos θi towards 90°.
pub const THETA_MAX_DEG: f64 = 85.0;
/// Samples per curve.
pub const SAMPLES: usize = 86;

/// The current θi's and ns's line.
const CURRENT: Color32 = theme::ENERGY_CURRENT;

/// What the energy instrument remembers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct EnergyState {
    /// θi in degrees (0 to [`THETA_MAX_DEG`]) used when no pinned point gives one.
    pub theta_deg: f64,
    /// Take θi from the pinned point and its first lit light when there is one.
    pub from_pin: bool,
    /// Overlay the other lobes (textbook Phong, OpenGL Blinn, each plain and normalised), per
    /// unit ks, on the plot against θi.
    pub overlay: bool,
    /// The plane-of-incidence plot's settings (drawn below the two plots).
    pub incidence: super::incidence::IncidenceState,
}

impl Default for EnergyState {
    fn default() -> Self {
        Self {
            theta_deg: 30.0,
            from_pin: true,
            overlay: false,
            incidence: Default::default(),
        }
    }
}

/// A colour's share as plotted: the mean of its channels.
fn mean(v: Rgb) -> f64 {
    (v.x + v.y + v.z) / 3.0
}

/// The three curves against θi (degrees), `n` points each from 0 to [`THETA_MAX_DEG`]:
/// `[θi°, share]` of the diffuse term, the specular term and their sum.
pub fn theta_curves(
    model: Model,
    normalisation: SpecularNormalisation,
    material: &Material,
    n: usize,
) -> [Vec<[f64; 2]>; 3] {
    let n = n.max(2);
    let mut out: [Vec<[f64; 2]>; 3] = Default::default();
    for i in 0..n {
        let t = THETA_MAX_DEG * i as f64 / (n - 1) as f64;
        let a = directional_albedo(model, normalisation, material, t.to_radians());
        out[0].push([t, mean(a.diffuse)]);
        out[1].push([t, mean(a.specular)]);
        out[2].push([t, mean(a.total())]);
    }
    out
}

/// The specular term's share against ns at `theta_deg`, `n` points `[ns, share]` from 0 to
/// `ns_max`, the material's other values kept.
pub fn ns_curve(
    model: Model,
    normalisation: SpecularNormalisation,
    material: &Material,
    theta_deg: f64,
    ns_max: f64,
    n: usize,
) -> Vec<[f64; 2]> {
    let n = n.max(2);
    (0..n)
        .map(|i| {
            let ns = ns_max * i as f64 / (n - 1) as f64;
            let m = Material {
                shininess: ns,
                ..*material
            };
            [
                ns,
                mean(directional_albedo(model, normalisation, &m, theta_deg.to_radians()).specular),
            ]
        })
        .collect()
}

/// The angle of incidence at the pinned point, degrees: that of the first enabled light that
/// reaches it (`N·L > 0`), `None` without a pin or such a light.
pub fn pinned_theta(scene: &Scene, inspector: &InspectorState) -> Option<f64> {
    super::incidence::plane(scene, inspector).map(|p| p.theta_i_deg)
}

/// The θi the plots mark: the pinned point's where asked and available, else the state's.
pub fn current_theta(scene: &Scene, inspector: &InspectorState, state: &EnergyState) -> f64 {
    let pinned = state.from_pin.then(|| pinned_theta(scene, inspector)).flatten();
    pinned.unwrap_or(state.theta_deg).clamp(0.0, THETA_MAX_DEG)
}

/// The plot against ns runs to this: past the material's ns and the largest reference.
pub fn ns_range(ns: f64) -> f64 {
    (ns * 1.25).clamp(REFERENCE_NS[REFERENCE_NS.len() - 1] * 1.25, 1e4)
}

/// The curves as last drawn, and what they were drawn for.
#[derive(Default)]
pub struct EnergyCache {
    key: Vec<u64>,
    theta: [Vec<[f64; 2]>; 3],
    overlay: Vec<(String, Vec<[f64; 2]>)>,
    ns: Vec<[f64; 2]>,
}

impl EnergyCache {
    /// Recomputes the curves when anything they depend on changed.
    fn update(&mut self, scene: &Scene, theta: f64, overlay: bool) {
        let m = &scene.material;
        let mut key: Vec<u64> = [m.diffuse, m.specular]
            .iter()
            .flat_map(|v| v.to_array())
            .chain([m.shininess, theta])
            .map(f64::to_bits)
            .collect();
        key.extend([scene.model as u64, scene.specular_normalisation as u64, overlay as u64]);
        if key == self.key {
            return;
        }
        let norm = scene.specular_normalisation;
        self.theta = theta_curves(scene.model, norm, m, SAMPLES);
        self.ns = ns_curve(scene.model, norm, m, theta, ns_range(m.shininess), SAMPLES);
        self.overlay.clear();
        if overlay {
            let unit = Material {
                specular: Rgb::ONE,
                ..*m
            };
            for model in [Model::Textbook, Model::OpenGl] {
                for n in SpecularNormalisation::ALL {
                    let name = format!(
                        "{}{} per unit ks",
                        if model == Model::OpenGl { "Blinn" } else { "Phong" },
                        if n == SpecularNormalisation::Energy {
                            ", normalised"
                        } else {
                            ""
                        }
                    );
                    self.overlay
                        .push((name, theta_curves(model, n, &unit, SAMPLES)[1].clone()));
                }
            }
        }
        self.key = key;
    }
}

fn plot(id: &str, x_label: &str) -> Plot<'static> {
    Plot::new(id.to_string())
        .height(200.0)
        .x_axis_label(x_label.to_string())
        .y_axis_label("share sent back".to_string())
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .allow_double_click_reset(false)
        .include_y(0.0)
        .include_y(1.0)
}

fn legend(ui: &mut Ui, items: &[(String, Color32, bool)]) {
    ui.horizontal_wrapped(|ui| {
        for (text, col, dashed) in items {
            let mark = if *dashed { "╌╌ " } else { "━━ " };
            ui.label(RichText::new(format!("{mark}{text}")).color(*col).size(14.0));
            ui.add_space(8.0);
        }
    });
}

/// Draws the instrument. Returns where each plot was drawn (`energy-theta`, `energy-ns`,
/// `incidence`).
pub fn show(
    ui: &mut Ui,
    scene: &Scene,
    inspector: &InspectorState,
    state: &mut EnergyState,
    cache: &mut EnergyCache,
    format: NumberFormat,
) -> Vec<(String, egui::Rect)> {
    let pinned = pinned_theta(scene, inspector);
    ui.horizontal_wrapped(|ui| {
        ui.checkbox(&mut state.from_pin, "θi from the pinned point")
            .on_hover_text("The angle between N and L of the first light that reaches the pinned point");
        let manual = !(state.from_pin && pinned.is_some());
        ui.add_enabled(
            manual,
            egui::Slider::new(&mut state.theta_deg, 0.0..=THETA_MAX_DEG).text("θi (degrees)"),
        );
        ui.checkbox(&mut state.overlay, "Phong, Blinn and normalised")
            .on_hover_text("Overlay both models' lobes, plain and normalised, per unit ks");
    });
    let theta = current_theta(scene, inspector, state);
    cache.update(scene, theta, state.overlay);
    let norm = scene.specular_normalisation == SpecularNormalisation::Energy;
    let model = if scene.model == Model::OpenGl {
        "OpenGL's Blinn"
    } else {
        "the lecture's Phong"
    };
    let mut parts = Vec::new();
    let cache = &*cache;
    let theta_plot = |ui: &mut Ui| theta_plot(ui, cache, theta, model, norm, format);
    let ns_plot = |ui: &mut Ui| ns_plot(ui, scene, cache, theta, format);
    super::widgets::side_by_side(
        ui,
        900.0,
        &[("energy-theta", &theta_plot), ("energy-ns", &ns_plot)],
        &mut parts,
    );
    if let Some(r) = super::incidence::show(ui, scene, inspector, &mut state.incidence, format) {
        parts.push(("incidence".to_string(), r));
    }
    let a = directional_albedo(
        scene.model,
        scene.specular_normalisation,
        &scene.material,
        theta.to_radians(),
    );
    note(
        ui,
        &format!(
            "At θi = {}°: diffuse {}, specular {}, sum {} of what arrives (quadrature error below {}). \
             Above 1 the term sends back more than arrives.",
            format.num(theta),
            format.num(mean(a.diffuse)),
            format.num(mean(a.specular)),
            format.num(mean(a.total())),
            format.num(a.error.max(f64::MIN_POSITIVE)),
        ),
    );
    parts
}

/// The share of a collimated beam each term sends back against θi (`model` names the
/// specular term, `norm` whether it is normalised), with the current θi marked, and its legend.
fn theta_plot(ui: &mut Ui, cache: &EnergyCache, theta: f64, model: &str, norm: bool, format: NumberFormat) {
    caption(
        ui,
        &format!(
            "Share of a collimated beam sent back against θi: Lambert π·kd, {model}{}",
            if norm { " (normalised)" } else { "" }
        ),
    );
    let mut items = vec![
        ("diffuse".to_string(), DIFFUSE, false),
        ("specular".to_string(), SPECULAR, false),
        ("sum".to_string(), super::super::theme::ACCENT, false),
    ];
    plot("energy-theta", "θi (degrees)")
        .include_x(0.0)
        .include_x(THETA_MAX_DEG)
        .show(ui, |pu| {
            let [d, s, t] = &cache.theta;
            pu.line(Line::new("diffuse", d.clone()).color(DIFFUSE).width(2.5));
            pu.line(Line::new("specular", s.clone()).color(SPECULAR).width(2.5));
            pu.line(
                Line::new("sum", t.clone())
                    .color(super::super::theme::ACCENT)
                    .width(3.0),
            );
            for (k, (name, c)) in cache.overlay.iter().enumerate() {
                let col = REFERENCE_COLORS[k % REFERENCE_COLORS.len()];
                pu.line(
                    Line::new(name.clone(), c.clone())
                        .color(col)
                        .width(1.2)
                        .style(LineStyle::dashed_dense()),
                );
            }
            pu.vline(VLine::new("current θi", theta).color(CURRENT).width(1.5));
        });
    for (k, (name, _)) in cache.overlay.iter().enumerate() {
        items.push((name.clone(), REFERENCE_COLORS[k % REFERENCE_COLORS.len()], true));
    }
    items.push((format!("θi = {}°", format.num(theta)), CURRENT, false));
    legend(ui, &items);
}

/// The specular term's share against ns at θi = `theta`, with the reference exponents and the
/// material's ns marked, and its legend.
fn ns_plot(ui: &mut Ui, scene: &Scene, cache: &EnergyCache, theta: f64, format: NumberFormat) {
    ui.add_space(8.0);
    let ns = scene.material.shininess;
    caption(
        ui,
        &format!("The specular term's share against ns at θi = {}°", format.num(theta)),
    );
    let mut items = vec![("specular".to_string(), SPECULAR, false)];
    plot("energy-ns", "ns").include_x(0.0).show(ui, |pu| {
        pu.line(Line::new("specular", cache.ns.clone()).color(SPECULAR).width(2.5));
        for (k, r) in REFERENCE_NS.iter().enumerate() {
            pu.vline(
                VLine::new(format!("ns = {r}"), *r)
                    .color(REFERENCE_COLORS[k])
                    .style(LineStyle::dashed_loose()),
            );
        }
        pu.vline(VLine::new("material ns", ns).color(CURRENT).width(1.5));
    });
    for (k, r) in REFERENCE_NS.iter().enumerate() {
        items.push((format!("ns = {r}"), REFERENCE_COLORS[k], true));
    }
    items.push((format!("material ns = {}", format.num(ns)), CURRENT, false));
    legend(ui, &items);
}
