//! Scene files (open, save: the same TOML `lightlab render` reads), the shipped scenes, and
//! PNG export. Every operation has a plain function the tests call; the files tab is a thin
//! UI over them (a path field and buttons: no native dialog, so it works on any machine).

use std::path::{Path, PathBuf};

use egui::{RichText, Ui};

use super::App;
use super::panels::{heading, note};
use crate::scene::{self, Scene, SceneError};

/// The folder of the shipped scenes (relative OBJ paths in them resolve against it).
pub fn scenes_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("assets").join("scenes")
}

/// The shipped scenes: name and TOML text (compiled in).
pub const SHIPPED: [(&str, &str); 6] = [
    (
        "lecture-point-light",
        include_str!("../../assets/scenes/lecture-point-light.toml"),
    ),
    (
        "nate-lightmaterial",
        include_str!("../../assets/scenes/nate-lightmaterial.toml"),
    ),
    ("three-lights", include_str!("../../assets/scenes/three-lights.toml")),
    (
        "spotlight-attenuation",
        include_str!("../../assets/scenes/spotlight-attenuation.toml"),
    ),
    (
        "gouraud-coarse",
        include_str!("../../assets/scenes/gouraud-coarse.toml"),
    ),
    ("knot-model", include_str!("../../assets/scenes/knot-model.toml")),
];

/// Parses the shipped scene `name`.
pub fn shipped(name: &str) -> Result<Scene, SceneError> {
    let dir = scenes_dir();
    let text = SHIPPED.iter().find(|(n, _)| *n == name).map(|(_, t)| *t).unwrap_or("");
    scene::parse(text, &dir.join(format!("{name}.toml")), Some(&dir))
}

/// The first line of a scene file's comment header, as a description.
pub fn description(text: &str) -> String {
    text.lines()
        .take_while(|l| l.starts_with('#'))
        .map(|l| l.trim_start_matches('#').trim())
        .collect::<Vec<_>>()
        .join(" ")
}

/// Why a scene did not open, one `file:line:column: key: message` per problem.
pub fn error_lines(e: &SceneError) -> Vec<String> {
    e.to_string().lines().map(str::to_string).collect()
}

impl App {
    /// Opens the scene file at `path`. On success the scene replaces the current one (and
    /// becomes what `r` resets to); on failure nothing changes and the problems are shown.
    pub fn open_scene(&mut self, path: &Path) -> Result<(), Vec<String>> {
        match scene::load(path) {
            Ok(s) => {
                let name = path
                    .file_stem()
                    .map(|s| s.to_string_lossy().into_owned())
                    .unwrap_or_default();
                self.set_scene(s, &name);
                self.state.scene_path = path.display().to_string();
                self.load_errors = None;
                self.status = format!("Opened {}", path.display());
                Ok(())
            }
            Err(e) => {
                let lines = error_lines(&e);
                self.load_errors = Some((path.display().to_string(), lines.clone()));
                self.status = format!("{} not opened: it has errors", path.display());
                Err(lines)
            }
        }
    }

    /// Loads the shipped scene `name`.
    pub fn open_shipped(&mut self, name: &str) -> Result<(), Vec<String>> {
        match shipped(name) {
            Ok(s) => {
                self.set_scene(s, name);
                self.load_errors = None;
                self.status = format!("Loaded the shipped scene {name}");
                Ok(())
            }
            Err(e) => {
                let lines = error_lines(&e);
                self.load_errors = Some((name.to_string(), lines.clone()));
                Err(lines)
            }
        }
    }

    /// Saves the current scene to `path` atomically (never a half-written file).
    pub fn save_scene(&mut self, path: &Path) -> Result<(), String> {
        match scene::save_atomic(&self.state.scene, path) {
            Ok(()) => {
                self.state.scene_path = path.display().to_string();
                self.status = format!("Saved {}", path.display());
                Ok(())
            }
            Err(e) => {
                self.status = e.to_string();
                Err(e.to_string())
            }
        }
    }

    /// Renders the screen view's image at `width`×`height` with the same renderer and writes
    /// it to `path` as PNG (atomically).
    pub fn export_png(&mut self, path: &Path, width: u32, height: u32) -> Result<(), String> {
        let result = (|| {
            if width == 0 || height == 0 || width > 8192 || height > 8192 {
                return Err(format!("{width}x{height}: each side must be 1 to 8192 pixels"));
            }
            let mesh = self.meshes.full(&self.state.scene.object)?;
            let rgb =
                self.viewport
                    .render_offscreen(&self.state.scene, &mesh, &self.state.draw_options(), width, height)?;
            crate::output::write_png_rgb8(path, width, height, &rgb).map_err(|e| e.to_string())
        })();
        self.status = match &result {
            Ok(()) => format!("Exported {} ({width}x{height})", path.display()),
            Err(e) => format!("Export failed: {e}"),
        };
        result
    }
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

/// Draws the files tab.
pub fn show(ui: &mut Ui, app: &mut App) {
    heading(ui, "Scene file");
    ui.add(
        egui::TextEdit::singleline(&mut app.state.scene_path)
            .desired_width(f32::INFINITY)
            .hint_text("path/to/scene.toml"),
    )
    .on_hover_text("The same TOML that `lightlab render` reads");
    ui.horizontal(|ui| {
        if ui
            .button("Open")
            .on_hover_text("Open this scene file (Ctrl+O)")
            .clicked()
        {
            let p = PathBuf::from(app.state.scene_path.trim());
            let _ = app.open_scene(&p);
        }
        if ui
            .button("Save")
            .on_hover_text("Save the scene to this file (Ctrl+S)")
            .clicked()
        {
            let p = PathBuf::from(app.state.scene_path.trim());
            let _ = app.save_scene(&p);
        }
    });
    ui.horizontal(|ui| {
        if ui
            .button("Browse…")
            .on_hover_text("Choose a scene file with the system's file dialog")
            .clicked()
            && let Some(p) = dialog(&app.state.scene_path, "lightlab scene", "toml").pick_file()
        {
            app.state.scene_path = p.display().to_string();
            let _ = app.open_scene(&p);
        }
        if ui
            .button("Save as…")
            .on_hover_text("Choose where to save with the system's file dialog")
            .clicked()
            && let Some(p) = dialog(&app.state.scene_path, "lightlab scene", "toml").save_file()
        {
            app.state.scene_path = p.display().to_string();
            let _ = app.save_scene(&p);
        }
    });
    note(
        ui,
        "A file with errors opens nothing: the errors are listed and your work stays.",
    );
    ui.add_space(8.0);
    heading(ui, "Shipped scenes");
    for (name, text) in SHIPPED {
        if ui
            .selectable_label(app.state.scene_name == name, name)
            .on_hover_text(description(text))
            .clicked()
        {
            let _ = app.open_shipped(name);
        }
    }
    ui.add_space(8.0);
    heading(ui, "Export PNG");
    ui.add(
        egui::TextEdit::singleline(&mut app.state.export_path)
            .desired_width(f32::INFINITY)
            .hint_text("image.png"),
    );
    ui.horizontal(|ui| {
        ui.label("Size");
        ui.add(
            egui::DragValue::new(&mut app.state.export_size[0])
                .range(16..=8192)
                .speed(4.0)
                .suffix(" px"),
        );
        ui.label("×");
        ui.add(
            egui::DragValue::new(&mut app.state.export_size[1])
                .range(16..=8192)
                .speed(4.0)
                .suffix(" px"),
        );
    });
    ui.horizontal(|ui| {
        for s in [512u32, 1024, 2048] {
            if ui.small_button(format!("{s}²")).clicked() {
                app.state.export_size = [s, s];
            }
        }
    });
    if ui
        .button("Export PNG")
        .on_hover_text("Render the screen view at this size and save it")
        .clicked()
    {
        let p = PathBuf::from(app.state.export_path.trim());
        let [w, h] = app.state.export_size;
        let _ = app.export_png(&p, w, h);
    }
    ui.horizontal(|ui| {
        if ui
            .button("Export as…")
            .on_hover_text("Choose the PNG file with the system's file dialog")
            .clicked()
            && let Some(p) = dialog(&app.state.export_path, "PNG image", "png").save_file()
        {
            app.state.export_path = p.display().to_string();
            let [w, h] = app.state.export_size;
            let _ = app.export_png(&p, w, h);
        }
    });
    ui.add_space(6.0);
    ui.label(RichText::new(&app.status).small());
}
