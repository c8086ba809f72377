//! The plane-of-incidence plot: for the pinned point's N and the L of its first lit light, the
//! intensity the core evaluates ([`lightlab_model::shading::evaluate_with_view`]) towards every outgoing
//! direction in the plane of N and L, drawn as a polar curve per term (ambient, diffuse,
//! specular), with the viewer's direction (projected into the plane) marked. A log scale and a
//! "× cos θo" toggle; the textbook Phong, OpenGL Blinn and normalised lobes overlaid on request.

use egui::{Color32, Ui};
use egui_plot::{Line, LineStyle, Plot};
use glam::DVec3;
use serde::{Deserialize, Serialize};

use super::inspector::InspectorState;
use super::plots::REFERENCE_COLORS;
use super::widgets::{caption, note};
use crate::theme;
use lightlab_model::scene::Scene;
use lightlab_model::shading::{Lighting, Model, SpecularNormalisation, evaluate, evaluate_with_view, safe_normalize};
use lightlab_teach::readout::NumberFormat;

/// Outgoing directions sampled across the plane, −90° to 90° from N.
pub const SAMPLES: usize = 361;
/// Decades the log scale shows below the largest value.
pub const LOG_DECADES: f64 = 4.0;

/// The plot's settings.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct IncidenceState {
    /// Radius = log10 of the intensity (the top [`LOG_DECADES`] decades), not the intensity.
    pub log: bool,
    /// Radius = intensity × cos θo (what leaves per unit area), not the intensity.
    pub times_cos: bool,
    /// Overlay the textbook Phong, OpenGL Blinn and normalised specular lobes.
    pub overlay: bool,
}

/// The plane of incidence at a point: `N`, the unit in-plane tangent `t` towards the mirror
/// side (away from `L`), the light's index and `θi` (degrees).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plane {
    pub n: DVec3,
    pub t: DVec3,
    pub light: usize,
    pub theta_i_deg: f64,
    /// The viewer's direction at the point.
    pub v: DVec3,
}

/// The outgoing direction at `theta_deg` from `N` in the plane (positive towards the mirror side).
pub fn direction(plane: &Plane, theta_deg: f64) -> DVec3 {
    let (s, c) = theta_deg.to_radians().sin_cos();
    plane.n * c + plane.t * s
}

/// The plane of incidence of the pinned point with its first lit light (`N·L > 0`).
pub fn plane(scene: &Scene, inspector: &InspectorState) -> Option<Plane> {
    let scene = &*scene.in_world();
    let pin = inspector.pin?;
    let e = evaluate(
        &scene.lighting(),
        &scene.material,
        &pin.surface_point(),
        &scene.viewer(),
    );
    let t = e.lights.iter().find(|t| t.n_dot_l > 0.0)?;
    let n = e.point.normal;
    let along = t.l - n * t.n_dot_l;
    let tangent = if along.length() > 1e-9 {
        -safe_normalize(along)
    } else {
        // L along N: any direction across N (the viewer's side where it has one).
        let v = e.point.view - n * e.point.view.dot(n);
        if v.length() > 1e-9 {
            safe_normalize(v)
        } else {
            n.any_orthonormal_vector()
        }
    };
    Some(Plane {
        n,
        t: tangent,
        light: t.index,
        theta_i_deg: t.n_dot_l.clamp(-1.0, 1.0).acos().to_degrees(),
        v: e.point.view,
    })
}

/// `[θo°, ambient, diffuse, specular]` (means of R, G, B) at each outgoing direction, from the
/// core with that light alone, in `model` with `normalisation`.
pub fn samples(
    scene: &Scene,
    inspector: &InspectorState,
    plane: &Plane,
    model: Model,
    normalisation: SpecularNormalisation,
) -> Vec<[f64; 4]> {
    let scene = &*scene.in_world();
    let (Some(pin), Some(light)) = (inspector.pin, scene.lights.get(plane.light)) else {
        return Vec::new();
    };
    let lights = [*light];
    let lighting = Lighting {
        model,
        specular_normalisation: normalisation,
        lights: &lights,
        ..scene.lighting()
    };
    let mean = |v: lightlab_model::shading::Rgb| (v.x + v.y + v.z) / 3.0;
    (0..SAMPLES)
        .map(|i| {
            let th = -90.0 + 180.0 * i as f64 / (SAMPLES - 1) as f64;
            let p = evaluate_with_view(
                &lighting,
                &scene.material,
                &pin.surface_point(),
                direction(plane, th),
                |_| {},
            );
            [th, mean(p.ambient), mean(p.diffuse), mean(p.specular)]
        })
        .collect()
}

/// The radius drawn for intensity `i` at `theta_deg` under `state`, `top` the largest value
/// drawn (for the log scale).
pub fn radius(state: &IncidenceState, i: f64, theta_deg: f64, top: f64) -> f64 {
    let v = if state.times_cos {
        i * theta_deg.to_radians().cos()
    } else {
        i
    };
    if state.log {
        let floor = top * 10f64.powf(-LOG_DECADES);
        if v <= floor {
            0.0
        } else {
            (v / floor).log10() / LOG_DECADES
        }
    } else {
        v
    }
}

fn polar(state: &IncidenceState, pts: &[[f64; 4]], k: usize, top: f64) -> Vec<[f64; 2]> {
    pts.iter()
        .map(|p| {
            let r = radius(state, p[k], p[0], top);
            let (s, c) = p[0].to_radians().sin_cos();
            [r * s, r * c]
        })
        .collect()
}

/// The diffuse term's colour here and in the energy plots (the accent is their sum's).
pub const DIFFUSE: Color32 = theme::TERM_DIFFUSE;
/// The specular term's colour here and in the energy plots.
pub const SPECULAR: Color32 = theme::TERM_SPECULAR;
/// Ambient, diffuse and specular.
const TERM_COLORS: [Color32; 3] = [theme::TERM_AMBIENT, DIFFUSE, SPECULAR];
/// The light's direction.
const LIGHT: Color32 = theme::INCIDENCE_LIGHT;

/// Draws the plot. Returns where it was drawn (`incidence`).
pub fn show(
    ui: &mut Ui,
    scene: &Scene,
    inspector: &InspectorState,
    state: &mut IncidenceState,
    format: NumberFormat,
) -> Option<egui::Rect> {
    ui.add_space(8.0);
    caption(
        ui,
        "The plane of incidence: intensity towards each outgoing direction in the plane of N and L",
    );
    let Some(plane) = plane(scene, inspector) else {
        note(
            ui,
            "Pin a point that a light reaches (click the object) to see its plane of incidence.",
        );
        return None;
    };
    ui.horizontal_wrapped(|ui| {
        ui.checkbox(&mut state.log, "log scale").on_hover_text(format!(
            "The radius is log10 of the value, over the top {LOG_DECADES} decades"
        ));
        ui.checkbox(&mut state.times_cos, "× cos θo").on_hover_text(
            "The radius is the intensity times cos θo: what leaves per unit area, as the energy plots sum it",
        );
        ui.checkbox(&mut state.overlay, "Phong, Blinn and normalised")
            .on_hover_text(
                "Overlay the textbook Phong and OpenGL Blinn specular lobes, and the current model's normalised one",
            );
    });
    let state = *state;
    let state = &state;
    let pts = samples(scene, inspector, &plane, scene.model, scene.specular_normalisation);
    let mut overlays: Vec<(String, Vec<[f64; 4]>)> = Vec::new();
    if state.overlay {
        let other = if scene.specular_normalisation == SpecularNormalisation::Energy {
            SpecularNormalisation::None
        } else {
            SpecularNormalisation::Energy
        };
        for (name, m, n) in [
            ("Phong", Model::Textbook, SpecularNormalisation::None),
            ("Blinn", Model::OpenGl, SpecularNormalisation::None),
            (
                if other == SpecularNormalisation::Energy {
                    "normalised"
                } else {
                    "as it stands"
                },
                scene.model,
                other,
            ),
        ] {
            overlays.push((name.to_string(), samples(scene, inspector, &plane, m, n)));
        }
    }
    let top = pts
        .iter()
        .chain(overlays.iter().flat_map(|(_, o)| o.iter()))
        .flat_map(|p| [p[1], p[2], p[3]])
        .fold(0.0f64, f64::max)
        .max(1e-12);
    let r_max = pts
        .iter()
        .flat_map(|p| (1..4).map(move |k| radius(state, p[k], p[0], top)))
        .fold(0.0f64, f64::max)
        .max(1e-9);
    let theta_v = plane.v.dot(plane.t).atan2(plane.v.dot(plane.n)).to_degrees();
    let mut legend = vec![
        ("ambient".to_string(), TERM_COLORS[0], false),
        ("diffuse".to_string(), TERM_COLORS[1], false),
        ("specular".to_string(), TERM_COLORS[2], false),
    ];
    let r = Plot::new("incidence")
        .height(240.0)
        .data_aspect(1.0)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .allow_double_click_reset(false)
        .include_y(0.0)
        .include_y(r_max * 1.1)
        .include_x(-r_max * 1.1)
        .include_x(r_max * 1.1)
        .show(ui, |pu| {
            for (k, col) in TERM_COLORS.iter().enumerate() {
                let name = ["ambient", "diffuse", "specular"][k];
                pu.line(Line::new(name, polar(state, &pts, k + 1, top)).color(*col).width(2.5));
            }
            for (j, (name, o)) in overlays.iter().enumerate() {
                pu.line(
                    Line::new(name.clone(), polar(state, o, 3, top))
                        .color(REFERENCE_COLORS[j])
                        .width(1.2)
                        .style(LineStyle::dashed_dense()),
                );
            }
            let ray = |deg: f64, len: f64| {
                let (s, c) = deg.to_radians().sin_cos();
                vec![[0.0, 0.0], [len * s, len * c]]
            };
            pu.line(
                Line::new("N", ray(0.0, r_max * 1.05))
                    .color(theme::INCIDENCE_NORMAL)
                    .width(1.0),
            );
            pu.line(
                Line::new("L", ray(-plane.theta_i_deg, r_max * 1.05))
                    .color(LIGHT)
                    .width(1.5),
            );
            if theta_v.abs() <= 90.0 {
                pu.line(
                    Line::new("V (in the plane)", ray(theta_v, r_max * 1.05))
                        .color(theme::INCIDENCE_VIEW)
                        .width(1.5)
                        .style(LineStyle::dashed_loose()),
                );
            }
        })
        .response
        .rect;
    for (j, (name, _)) in overlays.iter().enumerate() {
        legend.push((format!("{name} specular"), REFERENCE_COLORS[j], true));
    }
    legend.push(("L".into(), LIGHT, false));
    legend.push((
        format!("V at {}° from N (projected)", format.num(theta_v)),
        theme::INCIDENCE_VIEW,
        true,
    ));
    ui.horizontal_wrapped(|ui| {
        for (text, col, dashed) in &legend {
            let mark = if *dashed { "╌╌ " } else { "━━ " };
            ui.label(egui::RichText::new(format!("{mark}{text}")).color(*col).size(14.0));
        }
    });
    note(
        ui,
        &format!(
            "Light {} at θi = {}°; θo runs from −90° (the light's side) to 90° (the mirror side).",
            plane.light,
            format.num(plane.theta_i_deg)
        ),
    );
    Some(r)
}
