//! The windows over everything: the keyboard shortcuts (F1) and the problems of a scene or
//! lesson that did not open.

use crate::theme;
use egui::RichText;

/// The overlays' state.
#[derive(Default)]
pub struct Overlays {
    /// Whether the help overlay is shown.
    pub help_open: bool,
    /// A scene or lesson that did not open: its name and its problems, one per line.
    pub load_errors: Option<(String, Vec<String>)>,
}

impl Overlays {
    /// Whether the help or the error window is shown.
    pub fn any_open(&self) -> bool {
        self.help_open || self.load_errors.is_some()
    }

    /// Closes the help and the error window.
    pub fn close(&mut self) {
        self.help_open = false;
        self.load_errors = None;
    }

    /// The help overlay (when open).
    pub fn help(&mut self, ctx: &egui::Context) {
        super::help::show(ctx, &mut self.help_open);
    }

    /// The error window (when there are problems to show).
    pub fn errors(&mut self, ctx: &egui::Context) {
        let Some((file, lines)) = self.load_errors.clone() else {
            return;
        };
        let mut open = true;
        egui::Window::new("Scene not opened")
            .id(egui::Id::unique("lightlab-errors"))
            .open(&mut open)
            .collapsible(false)
            .anchor(egui::Align2::CENTER_TOP, [0.0, 80.0])
            .default_width(640.0)
            .show(ctx, |ui| {
                ui.label(
                    RichText::new(format!(
                        "{file} has errors, so nothing was opened; the current scene is unchanged."
                    ))
                    .strong(),
                );
                ui.add_space(4.0);
                egui::ScrollArea::vertical().max_height(260.0).show(ui, |ui| {
                    for l in &lines {
                        ui.label(RichText::new(l).monospace().color(theme::ERROR_LINE));
                    }
                });
                ui.add_space(4.0);
                if ui.button("Close").clicked() {
                    self.load_errors = None;
                }
            });
        if !open {
            self.load_errors = None;
        }
    }
}
