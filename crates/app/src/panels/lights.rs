//! The lights tab: add, remove, enable, and edit the selected light (kind, position,
//! direction, colours, attenuation, cone).

use egui::{RichText, Ui};
use glam::DVec3;

use super::field_row::{field_checkbox, field_row, shared_row};
use super::{heading, note};
use crate::action::Action;
use crate::locks::{LockedUi, Locks};
use crate::theme;
use crate::theme::light_color;
use lightlab_model::fields::LightField as LF;
use lightlab_model::fields::{Choice, FieldPath, FieldValue, IL_LABEL, IL_TIP};
use lightlab_model::scene::Scene;
use lightlab_model::shading::{Attenuation, Light, LightKind, LightSpace, Model, Rgb};

/// Most lights the tab lets one add (OpenGL 1.x guarantees eight); scene files may hold more.
pub const MAX_UI_LIGHTS: usize = 8;

/// `kind` turned into each of the three kinds, in the order directional, point, spot (itself
/// where it is that kind already), carrying over what makes sense: a positional light becomes
/// a directional one shining from where it was towards the origin (and back), a new
/// spotlight aims at the origin with a 30° cone.
pub fn kind_choices(kind: &LightKind) -> [LightKind; 3] {
    let towards_origin = |p: DVec3| (-p).try_normalize().unwrap_or(DVec3::NEG_Z);
    let (position, attenuation) = match *kind {
        LightKind::Directional { direction } => (
            -direction.try_normalize().unwrap_or(DVec3::NEG_Z) * 3.0,
            Attenuation::default(),
        ),
        LightKind::Point { position, attenuation }
        | LightKind::Spot {
            position, attenuation, ..
        } => (position, attenuation),
    };
    let directional = match *kind {
        LightKind::Directional { .. } => *kind,
        LightKind::Spot { direction, .. } => LightKind::Directional { direction },
        LightKind::Point { .. } => LightKind::Directional {
            direction: towards_origin(position),
        },
    };
    let point = match *kind {
        LightKind::Point { .. } => *kind,
        _ => LightKind::Point { position, attenuation },
    };
    let spot = match *kind {
        LightKind::Spot { .. } => *kind,
        _ => LightKind::Spot {
            position,
            direction: match *kind {
                LightKind::Directional { direction } => direction,
                _ => towards_origin(position),
            },
            cutoff: 30.0,
            exponent: 2.0,
            attenuation,
        },
    };
    [directional, point, spot]
}

/// A white point light for slot `i`, around the object in turn, wherever the views are (the
/// benches' lights; the tab's Add light asks the shell, which places one in the world view's
/// sight).
pub fn new_light(i: usize) -> Light {
    let a = i as f64 * 2.3 + 0.6;
    Light::white(LightKind::Point {
        position: DVec3::new(3.0 * a.cos(), 2.0, 3.0 * a.sin().abs() + 0.5),
        attenuation: Attenuation::default(),
    })
}

/// Draws the tab: the light list of `scene` and the light `selected` (an index into it).
/// Returns [`Action::AddLight`] when Add light is pressed (the shell places the light).
pub fn show(ui: &mut Ui, scene: &mut Scene, selected: &mut usize, locks: &Locks) -> Option<Action> {
    let mut action = None;
    let n = scene.lights.len();
    heading(ui, &format!("Lights ({n})"));
    locks.whole(ui, |ui| {
        ui.horizontal(|ui| {
            let can_add = n < MAX_UI_LIGHTS;
            if ui
                .add_enabled(can_add, egui::Button::new("Add light"))
                .on_hover_text("Add a white point light (up to 8), placed in the World view's sight")
                .clicked()
            {
                action = Some(Action::AddLight);
            }
            if ui
                .add_enabled(n > 0, egui::Button::new("Remove"))
                .on_hover_text("Remove the selected light")
                .clicked()
                && *selected < n
            {
                scene.lights.remove(*selected);
                *selected = selected.saturating_sub(1);
            }
        })
    });
    ui.add_space(4.0);
    let mut remove = None;
    for i in 0..scene.lights.len() {
        ui.horizontal(|ui| {
            ui.push_id(("light-row", i), |ui| {
                field_checkbox(
                    ui,
                    scene,
                    locks,
                    FieldPath::Light(i, LF::Enabled),
                    "",
                    Some(format!("Light L{i} on")),
                );
                let l = &scene.lights[i];
                let (rect, _) = ui.allocate_exact_size(egui::vec2(14.0, 14.0), egui::Sense::hover());
                ui.painter().circle_filled(
                    rect.center(),
                    6.0,
                    if l.enabled {
                        light_color(l)
                    } else {
                        theme::PANEL_LIGHT_OFF
                    },
                );
                let text = format!("L{i}  {}", l.kind.name());
                if ui.selectable_label(*selected == i, text).clicked() {
                    *selected = i;
                }
                if locks.whole(ui, |ui| {
                    ui.small_button("×")
                        .accessible_name(format!("Remove light L{i}"))
                        .on_hover_text("Remove this light")
                        .clicked()
                }) {
                    remove = Some(i);
                }
            });
        });
    }
    if let Some(i) = remove {
        scene.lights.remove(i);
        if *selected >= scene.lights.len() {
            *selected = scene.lights.len().saturating_sub(1);
        }
    }
    let model = scene.model;
    let sel = *selected;
    // The selected light in each space, where it is now (what the World / Eye switch gives).
    let in_space = scene.lights.get(sel).map(|l| {
        let world = scene.light_in_world(l);
        [LightSpace::World, LightSpace::Eye].map(|space| scene.light_from_world(&world, space))
    });
    let (Some(light), Some(in_space)) = (scene.lights.get_mut(sel), in_space) else {
        note(ui, "No lights: only ambient and emission remain.");
        return action;
    };
    ui.separator();
    ui.label(RichText::new(format!("Light L{sel}")).strong().size(17.0));
    locks.whole(ui, |ui| {
        ui.horizontal(|ui| {
            let tips = [
                (
                    "Directional",
                    "Infinitely far away: one direction L everywhere, no attenuation (w = 0)",
                ),
                (
                    "Point",
                    "At a position, shining in every direction, with radial attenuation (w = 1)",
                ),
                ("Spot", "At a position, shining into a cone around its axis"),
            ];
            for (choice, (name, tip)) in kind_choices(&light.kind).into_iter().zip(tips) {
                let current = std::mem::discriminant(&choice) == std::mem::discriminant(&light.kind);
                if ui.selectable_label(current, name).on_hover_text(tip).clicked() {
                    light.kind = choice;
                }
            }
        })
    });
    // The switch writes the space and the light's numbers in it: each of them must be free.
    let field = |f: LF| FieldPath::Light(sel, f);
    let place = [field(LF::Space), field(LF::Position), field(LF::Direction)];
    let (label, tip) = (place[0].widget_label(scene), place[0].tip(scene));
    let free = place.iter().all(|f| locks.allows(*f));
    let current = scene.lights[sel].space;
    let chosen = ui
        .add_enabled_ui(free, |ui| space_row(ui, sel, current, label, tip, place[0].choices()))
        .inner;
    if let Some(there) = chosen.and_then(|i| in_space.get(i)).filter(|_| free) {
        let mut with = scene.clone();
        with.lights[sel] = *there;
        // The same light in the other space: its space, position and direction, written.
        let mut next = scene.clone();
        let written = place
            .iter()
            .filter_map(|f| Some((*f, f.get(&with)?)))
            .all(|(f, v)| f.set(&mut next, v).is_ok());
        if written {
            *scene = next;
        }
    }
    // A field the light's kind does not have draws nothing.
    field_row(ui, scene, locks, field(LF::Position));
    field_row(ui, scene, locks, field(LF::Direction));
    ui.add_space(4.0);
    let both = [field(LF::Diffuse), field(LF::Specular)];
    let light = &scene.lights[sel];
    if model == Model::Textbook && light.diffuse == light.specular {
        shared_row(ui, scene, locks, &both, IL_LABEL, IL_TIP);
        let free = both.iter().all(|f| locks.allows(*f));
        if ui
            .add_enabled(free, egui::Button::new("separate diffuse / specular").small())
            .clicked()
        {
            let separate = (scene.lights[sel].specular * 0.999).max(Rgb::ZERO);
            // A colour 0.999 of an allowed one is allowed.
            let _ = field(LF::Specular).set(scene, FieldValue::Triple(separate.to_array()));
        }
    } else {
        field_row(ui, scene, locks, field(LF::Diffuse));
        field_row(ui, scene, locks, field(LF::Specular));
    }
    if model == Model::OpenGl {
        field_row(ui, scene, locks, field(LF::Ambient));
    }
    ui.add_space(4.0);
    field_row(ui, scene, locks, field(LF::Attenuation));
    field_row(ui, scene, locks, field(LF::Cutoff));
    field_row(ui, scene, locks, field(LF::Exponent));
    ui.add_space(6.0);
    note(ui, "Drag the light's gizmo in the World view to move it.");
    action
}

/// The light's world / eye switch: what its position and direction are relative to, now
/// `current`; the choices' words are the table's. Returns the index of a choice clicked that
/// is not `current` (the light stays where it is: its numbers become that space's).
fn space_row(
    ui: &mut Ui,
    index: usize,
    current: LightSpace,
    label: &str,
    tip: &str,
    choices: &[Choice],
) -> Option<usize> {
    let mut chosen = None;
    ui.horizontal(|ui| {
        ui.add_sized([70.0, 20.0], egui::Label::new(RichText::new(label).strong()))
            .on_hover_text(tip);
        let spaces = [LightSpace::World, LightSpace::Eye];
        for (i, (space, choice)) in spaces.into_iter().zip(choices).enumerate() {
            let tip = format!(
                "{}. The light stays where it is: its numbers are converted.",
                choice.tip
            );
            if ui
                .selectable_label(current == space, choice.text)
                .accessible_name(format!("L{index} fixed to {}", choice.text))
                .on_hover_text(tip)
                .clicked()
                && current != space
            {
                chosen = Some(i);
            }
        }
    });
    chosen
}
