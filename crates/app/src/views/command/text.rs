//! The text around the cells: a piece of the listing in its colour, a line of pieces.

use egui::{Color32, Label, RichText, Ui};

/// A piece of the listing's text in colour `c`, on one line.
pub(super) fn t(ui: &mut Ui, s: &str, c: Color32) {
    ui.add(
        Label::new(RichText::new(s).monospace().color(c))
            .selectable(false)
            .wrap_mode(egui::TextWrapMode::Extend),
    );
}

/// One line of the listing, its pieces with no gap between them.
pub(super) fn row(ui: &mut Ui, add: impl FnOnce(&mut Ui)) {
    ui.horizontal(|ui| {
        ui.spacing_mut().item_spacing.x = 0.0;
        add(ui);
    });
}
