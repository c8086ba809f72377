//! What the inspector and the handout say about one surface point, as text: the point under
//! a pixel ([`pick`]), every factor of the model there with where `lightlab eval` prints the
//! same number ([`readout`]), and the lecture's equation with the numbers put in, written in a
//! [`NumberFormat`] handed in by the caller.

mod format;
mod pick;

use lightlab_model::scene::Scene;
use lightlab_model::shading::{Evaluation, LightKind, Model, SpecularNormalisation, evaluate, specular_factor};

pub use format::{DEFAULT_DIGITS, MAX_DIGITS, NumberFormat, fmt_deg, fmt_sig};
pub use pick::{Pin, pick, ray_hit};

/// One number the inspector shows, with where `lightlab eval` prints the same number.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// JSON pointer into one sample of `lightlab eval`'s output, e.g. `/terms/lights/0/n_dot_l`.
    pub pointer: String,
    /// What the number is, as shown.
    pub label: String,
    /// The number as shown ([`NumberFormat::num`]).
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

/// Every factor of the model at `pin` in `scene` (its eye-fixed lights taken to the world), as
/// [`lightlab_model::shading::evaluate`] gives them and `lightlab eval` prints them.
pub fn evaluate_at(scene: &Scene, pin: &Pin) -> Evaluation {
    let scene = &*scene.in_world();
    evaluate(
        &scene.lighting(),
        &scene.material,
        &pin.surface_point(),
        &scene.viewer(),
    )
}

/// The inspector's readout of `pin` in `scene`, computed with [`lightlab_model::shading::evaluate`]
/// exactly as `lightlab eval` does.
pub fn readout(scene: &Scene, pin: &Pin, format: NumberFormat) -> Readout {
    let scene = &*scene.in_world();
    let e = evaluate_at(scene, pin);
    let gl = scene.model == Model::OpenGl;
    let mut rows = Vec::new();
    let mut push = |pointer: String, label: String, x: f64| {
        rows.push(Row {
            pointer,
            label,
            value: format.num(x),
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
    let normalised = scene.specular_normalisation == SpecularNormalisation::Energy;
    let symbolic = match (gl, normalised) {
        (true, false) => "I = ke + ka·Ia + Σ att·spot·( ka·La + kd·Ld·(N·L) + ks·Ls·(N·H)^s )".to_string(),
        (true, true) => "I = ke + ka·Ia + Σ att·spot·( ka·La + kd·Ld·(N·L) + ks·Ls·n(s)·(N·H)^s ),  \
                         n(s) = π / ∫(N·H)^s cos θo dω at normal incidence"
            .to_string(),
        (false, false) => "I = ke + ka·Ia + Σ f_rad·f_ang·( kd·Il·(N·L) + ks·Il·(V·R)^ns )".to_string(),
        (false, true) => "I = ke + ka·Ia + Σ f_rad·f_ang·( kd·Il·(N·L) + ks·Il·(ns+2)/2·(V·R)^ns )".to_string(),
    };
    let equations = [0, 1, 2].map(|c| equation(scene, &e, c, format));
    Readout {
        evaluation: e,
        rows,
        equations,
        symbolic,
    }
}

/// The equation of channel `c` with the numbers put in.
fn equation(scene: &Scene, e: &Evaluation, c: usize, format: NumberFormat) -> String {
    let m = &scene.material;
    let gl = scene.model == Model::OpenGl;
    let f = |x: f64| format.num(x);
    let mut s = format!(
        "I_{} = {} + {}·{}",
        CHANNELS[c],
        f(m.emission[c]),
        f(m.ambient[c]),
        f(scene.ambient[c])
    );
    // The normalisation's factor, written between ks·Il and the power where the scene has one.
    let factor = match scene.specular_normalisation {
        SpecularNormalisation::None => String::new(),
        SpecularNormalisation::Energy => format!(
            "{}·",
            f(specular_factor(scene.model, scene.specular_normalisation, m.shininess))
        ),
    };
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
                "{}·{}·{factor}({}^{} = {})",
                f(m.specular[c]),
                f(light.specular[c]),
                f(t.spec_cos),
                format.exp(m.shininess),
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

/// The equations as the inspector shows them, `(label, text)`: one for all three channels
/// when they read the same, else one per channel in the order R, G, B.
pub fn equations_shown(r: &Readout) -> Vec<(String, String)> {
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
        )];
    }
    (0..3)
        .map(|c| (format!("I_{} = ", CHANNELS[c]), bodies[c].clone()))
        .collect()
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use super::*;
    use lightlab_model::shading::{Light, Rgb};

    /// Head-on (N = L = V = z, one directional light): V·R = 1, so the specular part is
    /// ks·Il·factor·(1^ns = 1): with ns = 10 and ks = 0.5 the textbook factor is (10+2)/2 = 6
    /// and the equation reads `0.500·1.00·6.00·(1.00^10 = 1.00)` (three digits) and sums to
    /// 0.8·1 + 3 = 3.8; the plain scene has no factor written and sums to 0.8 + 0.5 = 1.3.
    #[test]
    fn the_equation_shows_the_normalisation_factor() {
        let mut scene = Scene {
            ambient: Rgb::ZERO,
            lights: vec![Light::white(LightKind::Directional {
                direction: DVec3::NEG_Z,
            })],
            ..Scene::default()
        };
        scene.camera.eye = DVec3::new(0.0, 0.0, 5.0);
        scene.camera.target = DVec3::ZERO;
        scene.camera.local_viewer = false;
        scene.material.specular = Rgb::splat(0.5);
        scene.material.shininess = 10.0;
        let pin = Pin {
            pixel: [0, 0],
            position: DVec3::new(0.0, 0.0, 1.0),
            normal: DVec3::Z,
            front: true,
        };
        let plain = readout(&scene, &pin, NumberFormat::default());
        assert!(
            plain.equations[0].contains("+ 0.500·1.00·(1.00^10 = 1.00))"),
            "{}",
            plain.equations[0]
        );
        assert!(
            plain.equations[0].contains("= 1.30  → shown as 1.00"),
            "{}",
            plain.equations[0]
        );
        scene.specular_normalisation = SpecularNormalisation::Energy;
        let norm = readout(&scene, &pin, NumberFormat::default());
        assert!(
            norm.equations[0].contains("+ 0.500·1.00·6.00·(1.00^10 = 1.00))"),
            "{}",
            norm.equations[0]
        );
        assert!(
            norm.equations[0].contains("= 3.80  → shown as 1.00"),
            "{}",
            norm.equations[0]
        );
        assert!(norm.symbolic.contains("(ns+2)/2"), "{}", norm.symbolic);
    }
}
