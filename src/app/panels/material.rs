//! The material tab: ka, kd, ks, ke, ns and the classic presets.

use egui::Ui;

use super::{exponent_row, heading, note, rgb_row};
use crate::app::locks::{LockedUi, Locks};
use crate::fields::FieldPath;
use crate::fields::MaterialField as M;
use crate::scene::{Scene, presets};
use crate::shading::Model;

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
    let tip = if gl {
        "GL_SHININESS, 0 to 128: higher = smaller, sharper highlight"
    } else {
        "ns: the Phong exponent of (V·R)^ns; the slider is logarithmic (0 to 1e5), the number goes to 1e30"
    };
    changed |= locks.ui(ui, FieldPath::Material(M::Shininess), |ui| {
        exponent_row(ui, "ns", tip, &mut m.shininess, scene.model)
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
