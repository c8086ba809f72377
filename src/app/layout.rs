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
