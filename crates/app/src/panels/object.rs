//! The object tab: built-in shapes with their detail, the shipped OBJ models, any OBJ file.

use std::path::PathBuf;

use egui::{DragValue, RichText, Ui};

use super::{heading, note};
use crate::action::Action;
use lightlab_model::scene::{Object, Scene, Shape};

/// The folder of the shipped OBJ models, compiled into the binary (`shipped:models`).
pub fn models_dir() -> PathBuf {
    lightlab_model::files::shipped::path("models")
}

/// The shipped OBJ models, as `shipped:` paths sorted by name.
pub fn shipped_models() -> Vec<PathBuf> {
    lightlab_model::files::shipped::list(&models_dir())
        .into_iter()
        .filter(|p| p.extension().is_some_and(|x| x.eq_ignore_ascii_case("obj")))
        .collect()
}

/// The object tab's own state.
#[derive(Default)]
pub struct ObjectPanel {
    /// The OBJ path typed.
    pub obj_path: String,
}

impl ObjectPanel {
    /// Draws the tab; returns what the status line should say after Open OBJ.
    pub fn show(&mut self, ui: &mut Ui, scene: &mut Scene) -> Option<Action> {
        show(ui, scene, &mut self.obj_path)
    }
}

fn show(ui: &mut Ui, scene: &mut Scene, obj_path: &mut String) -> Option<Action> {
    let mut status = None;
    heading(ui, "Object");
    ui.horizontal_wrapped(|ui| {
        for s in Shape::ALL {
            let selected = matches!(scene.object, Object::Shape { shape, .. } if shape == s);
            if ui.selectable_label(selected, s.name()).clicked() && !selected {
                scene.object = Object::Shape {
                    shape: s,
                    detail: s.default_detail(),
                };
            }
        }
    });
    if let Object::Shape { shape, detail } = &mut scene.object {
        let (lo, hi) = shape.detail_range();
        ui.horizontal(|ui| {
            let label = ui.label(RichText::new("Detail").strong());
            ui.add(DragValue::new(detail).range(lo..=hi).speed(0.3).prefix("detail "))
                .labelled_by(label.id)
                .on_hover_text("Segments or subdivisions: coarse meshes show what per-vertex shading loses");
            ui.add(egui::Slider::new(detail, lo..=hi.min(192)).show_value(false))
                .labelled_by(label.id);
        });
    }
    ui.add_space(6.0);
    ui.label(RichText::new("Models").strong());
    for p in shipped_models() {
        let name = p
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        let selected = matches!(&scene.object, Object::Obj { path } if *path == p);
        if ui.selectable_label(selected, format!("{name}.obj")).clicked() {
            scene.object = Object::Obj { path: p.clone() };
        }
    }
    ui.add_space(6.0);
    ui.label(RichText::new("OBJ file").strong());
    ui.horizontal(|ui| {
        ui.add(
            egui::TextEdit::singleline(obj_path)
                .desired_width(200.0)
                .hint_text("path/to/model.obj"),
        )
        .accessible_name("OBJ file");
        if ui.button("Open OBJ").clicked() {
            let path = PathBuf::from(obj_path.trim());
            match lightlab_model::mesh::build(&Object::Obj { path: path.clone() }) {
                Ok(_) => {
                    scene.object = Object::Obj { path };
                    status = Some(format!("Opened {}", obj_path.trim()));
                }
                Err(e) => status = Some(format!("OBJ not opened: {e}")),
            }
        }
    });
    if let Object::Obj { path } = &scene.object {
        note(ui, &format!("Showing {}", path.display()));
    }
    note(
        ui,
        "OBJ models are scaled to fit the unit sphere; missing normals are generated.",
    );
    status.map(Action::Status)
}
