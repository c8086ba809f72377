//! The arrows the inspector draws, in its diagram and over the screen and world views: their
//! colours and a labelled arrow.

use crate::theme;
use egui::{Align2, Color32, FontId, Painter, Pos2, Stroke, Vec2};

/// Arrow colours: N, L, V, R/H.
pub const ARROW_COLORS: [Color32; 4] = theme::INSPECTOR_ARROWS;

pub(super) fn arrow(p: &Painter, from: Pos2, to: Pos2, color: Color32, label: &str, width: f32) {
    arrow_label_offset(p, from, to, color, label, width, Vec2::ZERO);
}

/// [`arrow`] with the label moved by `offset` (to keep near-parallel arrows readable).
pub(super) fn arrow_label_offset(
    p: &Painter,
    from: Pos2,
    to: Pos2,
    color: Color32,
    label: &str,
    width: f32,
    offset: Vec2,
) {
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
