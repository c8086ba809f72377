//! The help overlay (F1 or ?): keyboard shortcuts and mouse use.

use egui::{Align2, RichText};

/// Shortcut, meaning.
pub const SHORTCUTS: [(&str, &str); 17] = [
    ("F1  or  ?", "show / hide this help"),
    (
        "r",
        "reset the scene to the one last opened (the default scene at first)",
    ),
    ("1  2  3", "show / hide the screen, world and command views"),
    ("m", "switch the model: textbook or OpenGL 1.x"),
    ("v", "switch shading: per-pixel, per-vertex, flat"),
    ("t", "show the next term: full, emission, ambient, diffuse, specular"),
    (
        "Ctrl+Z / Ctrl+Shift+Z",
        "undo / redo a change to the scene (Ctrl+Y also redoes)",
    ),
    ("Ctrl+O / Ctrl+S", "open / save the scene file named in the Files tab"),
    (
        "Ctrl+Shift+C",
        "copy the command view's listing as C (what lightlab code prints)",
    ),
    ("Ctrl +  /  Ctrl −", "larger / smaller UI (also the UI scale box)"),
    (
        "Screen view",
        "drag: orbit the camera · scroll: zoom · double-click: reset the camera",
    ),
    (
        "World view",
        "drag a light: move it · drag elsewhere: orbit · scroll: zoom",
    ),
    (
        "Command view",
        "press a cell and drag up/down to change it · double-click: its default",
    ),
    (
        "Tab  ↑ ↓  Enter",
        "command view: Tab to a cell, ↑ ↓ by Nate's steps, Enter: type it in",
    ),
    (
        "Right/PageDown  Left/PageUp",
        "lesson: next / previous step (Home / End: first / last)",
    ),
    (
        "F5",
        "presentation mode: full screen, large type (Tab or h: show / hide the panels)",
    ),
    (
        "Esc",
        "close this help or the error list, else leave presentation, else close the lesson",
    ),
];

/// Shows the overlay while `*open`.
pub fn show(ctx: &egui::Context, open: &mut bool) {
    if !*open {
        return;
    }
    let mut still = true;
    egui::Window::new("Help — keyboard and mouse")
        .id(egui::Id::unique("lightlab-help"))
        .open(&mut still)
        .collapsible(false)
        .resizable(false)
        .anchor(Align2::CENTER_CENTER, [0.0, 0.0])
        .show(ctx, |ui| {
            // Scrolls where a large UI scale makes it taller than the window.
            egui::ScrollArea::vertical().max_height(ctx.content_rect().height() - 110.0).show(ui, shortcut_grid);
            ui.add_space(8.0);
            ui.label(RichText::new("lightlab — the classic illumination model: ambient, Lambert diffuse, Phong specular, attenuation, spotlights.").small());
        });
    *open = still;
}

/// The shortcuts, a row each.
fn shortcut_grid(ui: &mut egui::Ui) {
    egui::Grid::new("shortcuts")
        .num_columns(2)
        .spacing([24.0, 8.0])
        .striped(true)
        .show(ui, |ui| {
            for (k, v) in SHORTCUTS {
                ui.label(RichText::new(k).monospace().strong());
                ui.label(v);
                ui.end_row();
            }
        });
}
