//! The material tab: ka, kd, ks, ke, ns (each the table of fields' widget) and the classic
//! presets.

use egui::Ui;

use super::field_row::field_row;
use super::{heading, note};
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
    let mut changed = false;
    for m in [M::Ambient, M::Diffuse, M::Specular, M::Emission, M::Shininess] {
        changed |= field_row(ui, scene, locks, FieldPath::Material(m));
    }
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
