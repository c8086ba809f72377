//! The inspector's arrow diagram of the pinned point: N, L, V and R (H) over the tangent
//! plane, with the angles θ and φ as arcs.

use egui::{Align2, Color32, FontId, Painter, Pos2, Rect, Stroke, Vec2};
use glam::DVec3;

use super::arrows::{ARROW_COLORS, arrow, arrow_label_offset};
use crate::theme;
use lightlab_model::scene::Scene;
use lightlab_model::shading::{Evaluation, Model};
use lightlab_teach::readout::fmt_deg;

/// The arrow diagram: the tangent plane seen edge-on with N up and L in the drawing plane
/// (the plane of incidence, where R lies too), V drawn with its out-of-plane part tilted.
pub(super) fn paint_diagram(p: &Painter, rect: Rect, scene: &Scene, e: &Evaluation, light: usize) {
    p.rect_filled(rect, 6.0, theme::DIAGRAM_GROUND);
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
    let surf = Stroke::new(2.0, theme::DIAGRAM_SURFACE);
    p.line_segment([origin - Vec2::new(half, 0.0), origin + Vec2::new(half, 0.0)], surf);
    let mut x = -half;
    while x < half {
        p.line_segment(
            [origin + Vec2::new(x, 0.0), origin + Vec2::new(x - 8.0, 8.0)],
            Stroke::new(1.0, theme::DIAGRAM_HATCHING),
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
                p.rect_filled(r.expand(2.0), 3.0, theme::diagram_label_ground());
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
        theme::DIAGRAM_CAPTION,
    );
}
