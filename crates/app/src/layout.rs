//! Layout helpers shared by the explorer's bars and panels.

use egui::{Align, Layout, Ui};

/// Adds `add` at the end of a (wrapping) row: right-aligned where at least `width` points are
/// left on the current row, else inline, so that the wrap puts it on the next row rather than
/// over what is already there. `add` is told whether the layout runs right to left (its
/// widgets then go in reverse order).
pub fn row_end<R>(ui: &mut Ui, width: f32, add: impl FnOnce(&mut Ui, bool) -> R) -> R {
    if ui.max_rect().right() - ui.next_widget_position().x >= width {
        ui.with_layout(Layout::right_to_left(Align::Center), |ui| add(ui, true))
            .inner
    } else {
        add(ui, false)
    }
}

/// Shows `panel` (a left or right side panel made with the id salt `salt`, resizable) at the
/// width the user last set by dragging its edge, `width` (outer width, points; `None`: never
/// set, `default` is used). The width is handed to egui every frame, so neither a narrower
/// window, a larger UI scale nor another mode's panel of the same name changes what is kept:
/// egui only narrows the panel while the room is short, and it comes back when there is room.
/// A drag of the edge sets `width`.
pub fn remembered_width<R>(
    ui: &mut Ui,
    panel: egui::Panel,
    salt: &str,
    width: &mut Option<f32>,
    default: f32,
    add_contents: impl FnOnce(&mut Ui) -> R,
) -> egui::InnerResponse<R> {
    let id = ui.scope_id().with(salt);
    let resize = id.with("__resize");
    let ctx = ui.ctx().clone();
    let dragging = |ctx: &egui::Context| {
        ctx.read_response(resize)
            .is_some_and(|r| r.dragged() || r.drag_stopped())
    };
    if !dragging(&ctx) {
        let w = width.filter(|w| w.is_finite() && *w > 0.0).unwrap_or(default);
        let avail = ui.available_rect_before_wrap();
        let outer_rect = egui::Rect::from_min_size(avail.min, egui::vec2(w, avail.height().max(1.0)));
        ctx.data_mut(|d| d.insert_persisted(id, egui::PanelState { outer_rect }));
    }
    let shown = panel.show(ui, add_contents);
    if dragging(&ctx) {
        *width = Some(shown.response.rect.width());
    }
    shown
}
