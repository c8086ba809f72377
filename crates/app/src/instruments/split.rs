//! A split view drawn over a rectangle: one image left of a vertical line, another right of
//! it, each labelled, with a handle that drags the line. It knows nothing but the rectangle,
//! the two textures and where the line lies, so that any view can show two images this way
//! (the comparison in the screen view; a target image beside the student's).

use egui::{Align2, Color32, FontId, Painter, Pos2, Rect, Sense, Stroke, Ui, Vec2, pos2};

/// Width of the strip around the line that takes a drag, points.
const HANDLE: f32 = 14.0;

/// Draws `left` over the part of `rect` left of the split and `right` over the rest, each
/// showing its own part of the picture (both textures cover the whole of `rect`), the line
/// between them and the two labels in the top corners. `split` is the line's place as a
/// fraction of the width from the left, clamped to 0–1.
pub fn paint_split(
    painter: &Painter,
    rect: Rect,
    left: egui::TextureId,
    right: egui::TextureId,
    split: f32,
    labels: [&str; 2],
) {
    let f = split.clamp(0.0, 1.0);
    let x = rect.left() + rect.width() * f;
    let uv = |u0: f32, u1: f32| Rect::from_min_max(pos2(u0, 0.0), pos2(u1, 1.0));
    painter.image(
        left,
        Rect::from_min_max(rect.min, pos2(x, rect.bottom())),
        uv(0.0, f),
        Color32::WHITE,
    );
    painter.image(
        right,
        Rect::from_min_max(pos2(x, rect.top()), rect.max),
        uv(f, 1.0),
        Color32::WHITE,
    );
    let line = [pos2(x, rect.top()), pos2(x, rect.bottom())];
    painter.line_segment(line, Stroke::new(4.0, Color32::from_black_alpha(160)));
    painter.line_segment(line, Stroke::new(2.0, crate::theme::ACCENT));
    // A grip in the middle of the line.
    let grip = Rect::from_center_size(pos2(x, rect.center().y), Vec2::new(12.0, 36.0));
    painter.rect_filled(grip, 4.0, crate::theme::ACCENT);
    let font = FontId::proportional(18.0);
    let top = rect.top() + 30.0;
    for (pos, align, text) in [
        (pos2(x - 10.0, top), Align2::RIGHT_TOP, labels[0]),
        (pos2(x + 10.0, top), Align2::LEFT_TOP, labels[1]),
    ] {
        label(painter, pos, align, text, font.clone());
    }
}

/// White text on a dark box.
fn label(painter: &Painter, pos: Pos2, align: Align2, text: &str, font: FontId) {
    let galley = painter.layout_no_wrap(text.to_string(), font, Color32::WHITE);
    let r = align.anchor_size(pos, galley.size());
    painter.rect_filled(r.expand(4.0), 4.0, Color32::from_black_alpha(170));
    painter.galley(r.min, galley, Color32::WHITE);
}

/// The handle on the split line of a split drawn in `rect`: dragging it moves `split`
/// (fraction of the width, kept within 0–1). Register it after the view's own input so that
/// it takes the drag. Returns whether `split` changed.
pub fn drag_split(ui: &Ui, rect: Rect, id: egui::Id, split: &mut f32) -> bool {
    let x = rect.left() + rect.width() * split.clamp(0.0, 1.0);
    let handle = Rect::from_min_max(
        pos2(x - HANDLE * 0.5, rect.top()),
        pos2(x + HANDLE * 0.5, rect.bottom()),
    );
    let r = ui
        .interact(handle, id, Sense::drag())
        .on_hover_cursor(egui::CursorIcon::ResizeHorizontal);
    if r.dragged()
        && let Some(p) = r.interact_pointer_pos()
        && rect.width() > 0.0
    {
        let new = ((p.x - rect.left()) / rect.width()).clamp(0.0, 1.0);
        if new != *split {
            *split = new;
            return true;
        }
    }
    false
}
