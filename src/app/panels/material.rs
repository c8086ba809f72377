//! The material tab: ka, kd, ks, ke, ns and the classic presets.

use egui::{DragValue, RichText, Ui};

use super::{heading, note, rgb_row};
use crate::app::locks::Locks;
use crate::lesson::FieldPath;
use crate::lesson::field_path::MaterialField as M;
use crate::scene::{Scene, presets, ranges};
use crate::shading::Model;

/// Largest shininess the widgets offer in the textbook model (the model allows more).
pub const TEXTBOOK_SHININESS_UI_MAX: f64 = 1000.0;

/// Largest shininess / spot exponent the widgets offer in `model`.
pub fn exponent_ui_max(model: Model) -> f64 {
    match model {
        Model::OpenGl => ranges::EXPONENT_MAX_OPENGL,
        Model::Textbook => TEXTBOOK_SHININESS_UI_MAX,
    }
}

/// Draws the tab.
pub fn show(ui: &mut Ui, scene: &mut Scene, locks: &Locks) {
    heading(ui, "Material");
    let gl = scene.model == Model::OpenGl;
    locks.whole(ui, |ui| {
        ui.horizontal(|ui| {
            let label = ui.label("Preset");
            let current = scene.material_preset.clone().unwrap_or_else(|| "custom".into());
            egui::ComboBox::from_id_salt("material-preset")
                .selected_text(current.replace('_', " "))
                .height(500.0)
                .show_ui(ui, |ui| {
                    for p in presets::all() {
                        let selected = scene.material_preset.as_deref() == Some(p.name.as_str());
                        if ui
                            .selectable_label(selected, p.name.replace('_', " "))
                            .on_hover_text(format!("from {}", p.source))
                            .clicked()
                        {
                            scene.material = p.material;
                            scene.material_preset = Some(p.name.clone());
                        }
                    }
                })
                .response
                .labelled_by(label.id);
        })
    });
    note(
        ui,
        "The classic OpenGL materials (Nate Robins' tutors and the Red Book).",
    );
    ui.add_space(6.0);
    let m = &mut scene.material;
    let mut changed = false;
    let (a, d, s, e) = if gl {
        (
            "GL_AMBIENT: fraction of ambient light reflected (ka)",
            "GL_DIFFUSE: fraction scattered equally in all directions (kd)",
            "GL_SPECULAR: fraction reflected as the highlight (ks)",
            "GL_EMISSION: light the surface gives off itself (ke)",
        )
    } else {
        (
            "ka: ambient reflectance",
            "kd: diffuse (Lambert) reflectance",
            "ks: specular (Phong) reflectance",
            "ke: emission, added unlit",
        )
    };
    changed |= locks.ui(ui, FieldPath::Material(M::Ambient), |ui| {
        rgb_row(ui, "mat-ka", "ka", a, &mut m.ambient, 1.0)
    });
    changed |= locks.ui(ui, FieldPath::Material(M::Diffuse), |ui| {
        rgb_row(ui, "mat-kd", "kd", d, &mut m.diffuse, 1.0)
    });
    changed |= locks.ui(ui, FieldPath::Material(M::Specular), |ui| {
        rgb_row(ui, "mat-ks", "ks", s, &mut m.specular, 1.0)
    });
    changed |= locks.ui(ui, FieldPath::Material(M::Emission), |ui| {
        rgb_row(ui, "mat-ke", "ke", e, &mut m.emission, 1.0)
    });
    locks.ui(ui, FieldPath::Material(M::Shininess), |ui| {
        ui.horizontal(|ui| {
            let label = ui.add_sized([44.0, 20.0], egui::Label::new(RichText::new("ns").strong()));
            let max = exponent_ui_max(if gl { Model::OpenGl } else { Model::Textbook });
            let r = ui
                .add(
                    DragValue::new(&mut m.shininess)
                        .range(0.0..=max)
                        .speed(0.5)
                        .max_decimals(2)
                        .prefix("ns "),
                )
                .on_hover_text(if gl {
                    "GL_SHININESS, 0 to 128: higher = smaller, sharper highlight"
                } else {
                    "ns: the Phong exponent of (V·R)^ns"
                });
            changed |= r.changed();
            let r = ui
                .add(egui::Slider::new(&mut m.shininess, 0.0..=max.min(256.0)).show_value(false))
                .labelled_by(label.id);
            changed |= r.changed();
        })
    });
    if changed {
        scene.material_preset = None;
    }
    ui.add_space(8.0);
    note(
        ui,
        if gl {
            "OpenGL: I = ke + ka·Ia + Σ att·spot·(ka·La + kd·Ld·(N·L) + ks·Ls·(N·H)^ns)"
        } else {
            "Textbook: I = ke + ka·Ia + Σ f_rad·f_ang·(kd·Il·(N·L) + ks·Il·(V·R)^ns)"
        },
    );
}
