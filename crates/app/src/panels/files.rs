//! The files tab: the scene file's path with Open / Save (and the system's dialogs), the
//! shipped scenes, and PNG export. It only asks: the shell does what it returns.

use std::path::PathBuf;

use egui::{RichText, Ui};

use super::{heading, note};
use crate::action::Action;
use crate::files::{description, shipped_scenes};

/// What the files tab edits: the paths typed in it and the export size.
pub struct Paths<'a> {
    /// The scene file path.
    pub scene: &'a mut String,
    /// The PNG path.
    pub export: &'a mut String,
    /// The exported image's size, pixels (16 to 8192 each).
    pub export_size: &'a mut [u32; 2],
}

/// The system's file dialog (rfd), starting in the folder of `current` when it has one and
/// filtering on `ext`. Where no dialog service runs (e.g. a bare X server) it returns `None`
/// and the path field stays the way to name a file.
fn dialog(current: &str, what: &str, ext: &str) -> rfd::FileDialog {
    let mut d = rfd::FileDialog::new().add_filter(what, &[ext]);
    let p = PathBuf::from(current.trim());
    if let Some(dir) = p.parent().filter(|d| d.is_dir()) {
        d = d.set_directory(dir);
    }
    if let Some(name) = p.file_name() {
        d = d.set_file_name(name.to_string_lossy());
    }
    d
}

/// Draws the tab; `scene_name` is the scene shown, `status` the status line. Returns what
/// a button asked for.
pub fn show(ui: &mut Ui, paths: Paths<'_>, scene_name: &str, status: &str) -> Option<Action> {
    let mut action = None;
    heading(ui, "Scene file");
    ui.add(
        egui::TextEdit::singleline(paths.scene)
            .desired_width(f32::INFINITY)
            .hint_text("path/to/scene.toml"),
    )
    .accessible_name("Scene file")
    .on_hover_text("The same TOML that `lightlab render` reads");
    ui.horizontal(|ui| {
        if ui
            .button("Open")
            .on_hover_text("Open this scene file (Ctrl+O)")
            .clicked()
        {
            let p = PathBuf::from(paths.scene.trim());
            action = Some(Action::OpenScene(p));
        }
        if ui
            .button("Save")
            .on_hover_text("Save the scene to this file (Ctrl+S)")
            .clicked()
        {
            let p = PathBuf::from(paths.scene.trim());
            action = Some(Action::SaveScene(p));
        }
    });
    ui.horizontal(|ui| {
        if ui
            .button("Browse…")
            .on_hover_text("Choose a scene file with the system's file dialog")
            .clicked()
            && let Some(p) = dialog(paths.scene, "lightlab scene", "toml").pick_file()
        {
            *paths.scene = p.display().to_string();
            action = Some(Action::OpenScene(p));
        }
        if ui
            .button("Save as…")
            .on_hover_text("Choose where to save with the system's file dialog")
            .clicked()
            && let Some(p) = dialog(paths.scene, "lightlab scene", "toml").save_file()
        {
            *paths.scene = p.display().to_string();
            action = Some(Action::SaveScene(p));
        }
    });
    note(
        ui,
        "A file with errors opens nothing: the errors are listed and your work stays.",
    );
    ui.add_space(8.0);
    heading(ui, "Shipped scenes");
    for (name, text) in shipped_scenes() {
        if ui
            .selectable_label(scene_name == name, name)
            .on_hover_text(description(text))
            .clicked()
        {
            action = Some(Action::OpenShipped(name.to_string()));
        }
    }
    ui.add_space(8.0);
    heading(ui, "Export PNG");
    ui.add(
        egui::TextEdit::singleline(paths.export)
            .desired_width(f32::INFINITY)
            .hint_text("image.png"),
    )
    .accessible_name("Export PNG file");
    ui.horizontal(|ui| {
        ui.label("Size");
        ui.add(
            egui::DragValue::new(&mut paths.export_size[0])
                .range(16..=8192)
                .speed(4.0)
                .suffix(" px"),
        )
        .accessible_name("Export width");
        ui.label("×");
        ui.add(
            egui::DragValue::new(&mut paths.export_size[1])
                .range(16..=8192)
                .speed(4.0)
                .suffix(" px"),
        )
        .accessible_name("Export height");
    });
    ui.horizontal(|ui| {
        for s in [512u32, 1024, 2048] {
            if ui.small_button(format!("{s}²")).clicked() {
                *paths.export_size = [s, s];
            }
        }
    });
    if ui
        .button("Export PNG")
        .on_hover_text("Render the screen view at this size and save it")
        .clicked()
    {
        let p = PathBuf::from(paths.export.trim());
        let [w, h] = *paths.export_size;
        action = Some(Action::ExportPng {
            path: p,
            width: w,
            height: h,
        });
    }
    ui.horizontal(|ui| {
        if ui
            .button("Export as…")
            .on_hover_text("Choose the PNG file with the system's file dialog")
            .clicked()
            && let Some(p) = dialog(paths.export, "PNG image", "png").save_file()
        {
            *paths.export = p.display().to_string();
            let [w, h] = *paths.export_size;
            action = Some(Action::ExportPng {
                path: p,
                width: w,
                height: h,
            });
        }
    });
    if ui
        .button("Export the world view")
        .on_hover_text("Save the world view as it is on screen, as NAME-world.png beside the PNG above")
        .clicked()
    {
        action = Some(Action::ExportWorld(PathBuf::from(paths.export.trim())));
    }
    ui.add_space(6.0);
    ui.label(RichText::new(status).small());
    action
}
