//! The material tab: ka, kd, ks, ke, ns (each the table of fields' widget) and the classic
//! presets.

use egui::Ui;

use super::field_row::field_row;
use super::{heading, note};
use crate::locks::{LockedUi, Locks};
use lightlab_model::fields::FieldPath;
use lightlab_model::fields::MaterialField as M;
use lightlab_model::scene::{Scene, presets};
use lightlab_model::shading::Model;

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
                            choose_preset(scene, p);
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
    for m in MATERIAL_FIELDS {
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

/// The material's fields, in the tab's order.
const MATERIAL_FIELDS: [M; 5] = [M::Ambient, M::Diffuse, M::Specular, M::Emission, M::Shininess];

/// Writes the preset's values into the material's fields through the table, and names the
/// preset (a preset's values are all allowed; were one not, nothing is written).
fn choose_preset(scene: &mut Scene, preset: &presets::Preset) {
    let from = Scene {
        material: preset.material,
        ..scene.clone()
    };
    let mut next = scene.clone();
    let written = MATERIAL_FIELDS
        .into_iter()
        .map(FieldPath::Material)
        .all(|f| f.get(&from).is_some_and(|v| f.set(&mut next, v).is_ok()));
    if written {
        next.material_preset = Some(preset.name.clone());
        *scene = next;
    }
}
