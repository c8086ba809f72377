//! Live plots of the model's functions (egui_plot), every curve sampled from the shading
//! core: f_rad(d) of each positional light ([`lightlab_model::shading::radial_attenuation`]) with the
//! pinned point's distance marked, f_ang(φ) of each spotlight ([`lightlab_model::shading::spot_factor`])
//! with the cutoff marked, and the specular lobe cos^ns φ ([`lightlab_model::shading::specular_lobe`])
//! for the material's ns beside the lecture's reference exponents.

use egui::{Color32, RichText, Ui};
use egui_plot::{Line, LineStyle, Plot, Points, VLine};

use super::inspector::InspectorState;
use super::widgets::{caption, light_color, note};
use crate::theme;
use lightlab_model::scene::Scene;
use lightlab_model::shading::{
    Evaluation, FALLOFF_LEVEL_DEFAULT, FalloffSolve, LightKind, LightTerms, Model, evaluate, falloff_radius,
    radial_attenuation, specular_lobe, spot_factor, versine_deg,
};
use lightlab_teach::readout::NumberFormat;
use serde::{Deserialize, Serialize};

/// The reference exponents' colours ([`theme::PLOT_REFERENCES`]).
pub const REFERENCE_COLORS: [Color32; 4] = theme::PLOT_REFERENCES;

/// A plot's legend, drawn as a row under it (never over the curves): `(text, colour, dashed)`.
type Legend = Vec<(String, Color32, bool)>;

fn legend_row(ui: &mut Ui, legend: &Legend) {
    ui.horizontal_wrapped(|ui| {
        for (text, col, dashed) in legend {
            let mark = if *dashed { "╌╌ " } else { "━━ " };
            ui.label(RichText::new(format!("{mark}{text}")).color(*col).size(14.0));
            ui.add_space(8.0);
        }
    });
}

/// Samples per curve.
pub const SAMPLES: usize = 241;

/// The world view's attenuation spheres (set under the f_rad plot): each positional light's
/// sphere on which `f_rad` is `level`, and what dragging one solves for.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct FalloffGizmo {
    /// Draw the spheres in the world view.
    pub show: bool,
    /// The level of `f_rad` the sphere marks, 0.01 to 0.99 (½ by default).
    pub level: f64,
    /// The coefficient a drag of the sphere solves for; the other two are kept.
    pub solve: FalloffSolve,
}

impl Default for FalloffGizmo {
    fn default() -> Self {
        Self {
            show: false,
            level: FALLOFF_LEVEL_DEFAULT,
            solve: FalloffSolve::Linear,
        }
    }
}

/// The allowed levels of the attenuation sphere.
pub const FALLOFF_LEVELS: std::ops::RangeInclusive<f64> = 0.01..=0.99;

/// The attenuation sphere's controls: shown or not, its level, what a drag solves for.
fn falloff_controls(ui: &mut Ui, gizmo: &mut FalloffGizmo) {
    ui.horizontal_wrapped(|ui| {
        let shown = ui
            .checkbox(&mut gizmo.show, "Sphere in the world view where f_rad =")
            .on_hover_text("Each point light's and spotlight's sphere on which f_rad falls to this level; drag its outline to move it");
        ui.add(egui::DragValue::new(&mut gizmo.level).range(FALLOFF_LEVELS).speed(0.005))
            .on_hover_text("The level of f_rad the spheres mark (½ unless you choose another)")
            .labelled_by(shown.id);
        ui.label("· a drag solves for");
        ui.selectable_value(&mut gizmo.solve, FalloffSolve::Linear, "a1");
        ui.selectable_value(&mut gizmo.solve, FalloffSolve::Quadratic, "a2");
    });
}

/// The reference exponents drawn beside the material's, as in the lecture's graph.
pub const REFERENCE_NS: [f64; 4] = [1.0, 10.0, 50.0, 200.0];

/// `f_rad(d)` for `d` in `[0, d_max]`, `n` points `[d, f_rad]`.
pub fn radial_curve(a: [f64; 3], d_max: f64, n: usize) -> Vec<[f64; 2]> {
    let n = n.max(2);
    (0..n)
        .map(|i| {
            let d = d_max * i as f64 / (n - 1) as f64;
            [d, radial_attenuation(a, d)]
        })
        .collect()
}

/// The spotlight factor over `φ` in degrees, `[0, phi_max]`, `n` points `[φ°, f_ang]`, plus
/// the two points either side of the cutoff so that the edge is drawn sharp.
pub fn angular_curve(model: Model, cutoff_deg: f64, exponent: f64, phi_max_deg: f64, n: usize) -> Vec<[f64; 2]> {
    let n = n.max(2);
    let mut xs: Vec<f64> = (0..n).map(|i| phi_max_deg * i as f64 / (n - 1) as f64).collect();
    if cutoff_deg < phi_max_deg {
        xs.push(cutoff_deg);
        xs.push(cutoff_deg + 1e-9 * cutoff_deg.max(1.0));
    }
    xs.sort_by(f64::total_cmp);
    xs.into_iter()
        .map(|x| [x, spot_factor(model, versine_deg(x), cutoff_deg, exponent)])
        .collect()
}

/// The specular lobe `cos^ns φ` for `φ` in degrees, `[-90, 90]`, `n` points `[φ°, lobe]`.
pub fn lobe_curve(ns: f64, n: usize) -> Vec<[f64; 2]> {
    let n = n.max(2);
    (0..n)
        .map(|i| {
            let x = -90.0 + 180.0 * i as f64 / (n - 1) as f64;
            [x, specular_lobe(x, ns)]
        })
        .collect()
}

/// The plot's x range for the radial curves: beyond every light's distance to the object and
/// to the pinned point.
pub fn radial_range(scene: &Scene, e: Option<&Evaluation>) -> f64 {
    let mut d: f64 = 4.0;
    for l in &scene.lights {
        if let Some(p) = l.kind.position() {
            d = d.max(p.length() * 1.6);
        }
    }
    if let Some(e) = e {
        for t in &e.lights {
            if let Some(x) = t.distance {
                d = d.max(x * 1.4);
            }
        }
    }
    d.min(1e6)
}

fn plot(id: &str, x_label: &str, y_label: &str) -> Plot<'static> {
    Plot::new(id.to_string())
        .height(200.0)
        .x_axis_label(x_label.to_string())
        .y_axis_label(y_label.to_string())
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .allow_double_click_reset(false)
        .include_y(0.0)
        .include_y(1.05)
}

/// Draws the three plots. Returns where each was drawn (with its caption and legend), named
/// `plot-radial`, `plot-angular`, `plot-lobe`.
pub fn show(
    ui: &mut Ui,
    scene: &Scene,
    inspector: &InspectorState,
    gizmo: &mut FalloffGizmo,
    format: NumberFormat,
) -> Vec<(String, egui::Rect)> {
    let scene = &*scene.in_world();
    let e = inspector
        .pin
        .map(|p| evaluate(&scene.lighting(), &scene.material, &p.surface_point(), &scene.viewer()));
    if e.is_none() {
        note(
            ui,
            "Pin a point (click the object in the screen view) to see its values marked on the curves.",
        );
    }
    let reads = Reads {
        scene,
        pinned: e.as_ref(),
        format,
    };
    // The plots are drawn through `Fn` closures: they read the spheres' settings as they were.
    let sphere = *gizmo;
    let radial = |ui: &mut Ui| radial_plot(ui, reads, sphere);
    let angular = |ui: &mut Ui| angular_plot(ui, reads);
    let lobe = |ui: &mut Ui| lobe_plot(ui, reads);
    // Wide (a dock below the views, the lesson room's included): the three plots side by
    // side, each at least 280 points wide, so that none waits below the dock's edge.
    let mut parts = Vec::new();
    super::widgets::side_by_side(
        ui,
        840.0,
        &[
            ("plot-radial", &radial),
            ("plot-angular", &angular),
            ("plot-lobe", &lobe),
        ],
        &mut parts,
    );
    if scene.lights.iter().any(|l| l.enabled && l.kind.position().is_some()) {
        falloff_controls(ui, gizmo);
    }
    ui.label(
        RichText::new("Curves are sampled from the shading core itself; nothing here is a separate formula.")
            .small()
            .color(ui.visuals().weak_text_color()),
    );
    parts
}

/// What the plots read: the scene (its lights in world space), the pinned point's evaluation
/// (`None` while nothing is pinned) and how numbers are written.
#[derive(Clone, Copy)]
struct Reads<'a> {
    scene: &'a Scene,
    pinned: Option<&'a Evaluation>,
    format: NumberFormat,
}

impl Reads<'_> {
    /// Light `i`'s terms at the pinned point.
    fn pinned_light(&self, i: usize) -> Option<LightTerms> {
        self.pinned
            .and_then(|e| e.lights.iter().find(|t| t.index == i).copied())
    }
}

/// f_rad(d) of each positional light that is on, with the spheres' level (while shown) and the
/// pinned point's distance marked, and its legend.
fn radial_plot(ui: &mut Ui, reads: Reads<'_>, gizmo: FalloffGizmo) {
    let Reads { scene, format, .. } = reads;
    let mut legend = Legend::new();
    caption(ui, "Radial attenuation  f_rad(d) = 1 / (a0 + a1·d + a2·d²)");
    let positional: Vec<usize> = scene
        .lights
        .iter()
        .enumerate()
        .filter(|(_, l)| l.enabled && l.kind.position().is_some())
        .map(|(i, _)| i)
        .collect();
    if positional.is_empty() {
        note(
            ui,
            "No point light or spotlight is on (directional lights are not attenuated).",
        );
    } else {
        let d_max = radial_range(scene, reads.pinned);
        plot("plot-radial", "distance d", "f_rad")
            .include_y(1.3)
            .include_x(0.0)
            .include_x(d_max)
            .show(ui, |pu| {
                for &i in &positional {
                    let Some(a) = scene.lights[i].kind.attenuation() else {
                        continue;
                    };
                    let col = light_color(scene, i);
                    let a_text = a.0.map(|x| format.num(x)).join(", ");
                    legend.push((format!("light {i}: a = [{a_text}]"), col, false));
                    pu.line(
                        Line::new(format!("light {i}: a = {:?}", a.0), radial_curve(a.0, d_max, SAMPLES))
                            .color(col)
                            .width(2.5),
                    );
                    if gizmo.show
                        && let Some(r) = falloff_radius(a.0, gizmo.level)
                    {
                        let name = format!(
                            "light {i}: f_rad = {} at d = {}",
                            format.num(gizmo.level),
                            format.num(r)
                        );
                        legend.push((name.clone(), col, true));
                        pu.points(
                            Points::new(name, vec![[r, gizmo.level]])
                                .color(col)
                                .radius(4.0)
                                .filled(false),
                        );
                    }
                    if let Some(t) = reads.pinned_light(i)
                        && let Some(d) = t.distance
                    {
                        legend.push((format!("light {i}: pinned d = {}", format.num(d)), col, true));
                        pu.vline(
                            VLine::new(format!("light {i}: pinned d = {}", format.num(d)), d)
                                .color(col)
                                .style(LineStyle::dashed_loose()),
                        );
                        pu.points(
                            Points::new(format!("light {i}: pinned d = {}", format.num(d)), vec![[d, t.f_rad]])
                                .color(col)
                                .radius(5.0),
                        );
                    }
                }
            });
    }
    legend_row(ui, &legend);
}

/// f_ang(φ) (the spotlight factor, in the OpenGL model) of each spotlight that is on, with its
/// cutoff and the pinned point's angle marked, and its legend.
fn angular_plot(ui: &mut Ui, reads: Reads<'_>) {
    let Reads { scene, format, .. } = reads;
    let mut legend = Legend::new();
    ui.add_space(8.0);
    caption(
        ui,
        if scene.model == Model::OpenGl {
            "Spotlight factor  spot(φ) = max(cos φ, 0)^e inside the cutoff"
        } else {
            "Angular attenuation  f_ang(φ) = cos^al φ for φ ≤ θ"
        },
    );
    let spots: Vec<usize> = scene
        .lights
        .iter()
        .enumerate()
        .filter(|(_, l)| l.enabled && matches!(l.kind, LightKind::Spot { .. }))
        .map(|(i, _)| i)
        .collect();
    if spots.is_empty() {
        note(ui, "No spotlight is on.");
    } else {
        let mut phi_max: f64 = 90.0;
        for &i in &spots {
            if let LightKind::Spot { cutoff, .. } = scene.lights[i].kind
                && cutoff < 180.0
            {
                phi_max = phi_max.max((cutoff * 1.25).min(180.0));
            }
        }
        plot("plot-angular", "φ (degrees from the axis)", "f_ang")
            .include_y(1.35)
            .include_x(0.0)
            .include_x(phi_max)
            .show(ui, |pu| {
                for &i in &spots {
                    let LightKind::Spot { cutoff, exponent, .. } = scene.lights[i].kind else {
                        continue;
                    };
                    let col = light_color(scene, i);
                    legend.push((format!("light {i}: al = {exponent}"), col, false));
                    pu.line(
                        Line::new(
                            format!("light {i}: al = {exponent}"),
                            angular_curve(scene.model, cutoff, exponent, phi_max, SAMPLES),
                        )
                        .color(col)
                        .width(2.5),
                    );
                    if cutoff < 180.0 {
                        legend.push((format!("light {i}: cutoff θ = {cutoff}°"), theme::PLOT_CUTOFF, false));
                        pu.vline(
                            VLine::new(format!("light {i}: cutoff θ = {cutoff}°"), cutoff)
                                .color(theme::PLOT_CUTOFF)
                                .width(1.5),
                        );
                    }
                    if let Some(t) = reads.pinned_light(i)
                        && let Some(c) = t.spot_cos
                    {
                        let phi = c.clamp(-1.0, 1.0).acos().to_degrees();
                        legend.push((format!("light {i}: pinned φ = {}°", format.num(phi)), col, false));
                        pu.points(
                            Points::new(
                                format!("light {i}: pinned φ = {}°", format.num(phi)),
                                vec![[phi, t.f_ang]],
                            )
                            .color(col)
                            .radius(5.0),
                        );
                    }
                }
            });
    }
    legend_row(ui, &legend);
}

/// The specular lobe cos^ns φ of the material's ns beside the reference exponents, with each
/// light's angle at the pinned point marked, and its legend.
fn lobe_plot(ui: &mut Ui, reads: Reads<'_>) {
    let Reads { scene, format, .. } = reads;
    let mut legend = Legend::new();
    ui.add_space(8.0);
    let ns = scene.material.shininess;
    let gl = scene.model == Model::OpenGl;
    caption(
        ui,
        if gl {
            "Specular lobe  (N·H)^s = cos^s φ, φ the angle between N and H"
        } else {
            "Specular lobe  (V·R)^ns = cos^ns φ, φ the angle between V and R"
        },
    );
    let lobe = plot("plot-lobe", "φ (degrees)", "cos^ns φ")
        .height(220.0)
        .include_y(1.1)
        .x_grid_spacer(egui_plot::uniform_grid_spacer(|_| [10.0, 30.0, 90.0]));
    lobe.include_x(-90.0).include_x(90.0).show(ui, |pu| {
        let greys = REFERENCE_COLORS;
        legend.push((format!("material ns = {ns}"), theme::ACCENT, false));
        pu.line(
            Line::new(format!("material ns = {ns}"), lobe_curve(ns, SAMPLES))
                .color(theme::ACCENT)
                .width(3.0),
        );
        for (k, r) in REFERENCE_NS.iter().enumerate() {
            legend.push((format!("ns = {r}"), greys[k], true));
            pu.line(
                Line::new(format!("ns = {r}"), lobe_curve(*r, SAMPLES))
                    .color(greys[k])
                    .width(1.2)
                    .style(LineStyle::dashed_dense()),
            );
        }
        if let Some(e) = reads.pinned {
            for t in &e.lights {
                if t.spec_cos > 0.0 {
                    let phi = t.spec_cos.clamp(-1.0, 1.0).acos().to_degrees();
                    let name = format!("light {}: pinned φ = {}°", t.index, format.num(phi));
                    legend.push((name.clone(), light_color(scene, t.index), false));
                    pu.points(
                        Points::new(name, vec![[phi, specular_lobe(phi, ns)]])
                            .color(light_color(scene, t.index))
                            .radius(5.0),
                    );
                }
            }
        }
    });
    legend_row(ui, &legend);
}
