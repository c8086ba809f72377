//! The marks of the pinned point that other views draw: its N, L, V and R (H) arrows over
//! the screen view and in the world view.

use egui::{Align2, Color32, FontId, Painter, Pos2, Rect, Stroke, Vec2};
use glam::DVec3;

use super::InspectorState;
use super::arrows::{ARROW_COLORS, arrow};
use crate::theme;
use lightlab_model::mesh::Mesh;
use lightlab_model::scene::Scene;
use lightlab_model::shading::Model;
use lightlab_teach::readout::{NumberFormat, Pin, evaluate_at};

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
    let frame = lightlab_render::cpu::scene_frame(shown, mesh, size[0], size[1]);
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
    p.circle_stroke(at, 7.0, Stroke::new(1.5, theme::PIN_MARKER));
}

/// Marks the pinned point in the world view: its N, L, V and R (H) arrows, and a dashed ray
/// to the selected light labelled with its distance d.
pub fn paint_world_marker(
    p: &Painter,
    proj: &crate::world_camera::Projector,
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
    p.circle_filled(at, 4.5, theme::PIN_MARKER);
}
