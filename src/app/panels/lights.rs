//! The lights tab: add, remove, enable, and edit the selected light (kind, position,
//! direction, colours, attenuation, cone).

use egui::{Color32, DragValue, RichText, Ui};

use crate::app::action::Action;
use crate::app::locks::{LockedUi, Locks};
use crate::fields::FieldPath;
use crate::fields::LightField as LF;
use glam::DVec3;

use super::{exponent_row, heading, note, rgb_row, vec3_row};
use crate::app::theme::light_color;
use crate::scene::{Scene, ranges};
use crate::shading::{Attenuation, Light, LightKind, LightSpace, Model, Rgb};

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
    for (i, l) in scene.lights.iter_mut().enumerate() {
        ui.horizontal(|ui| {
            ui.push_id(("light-row", i), |ui| {
                locks
                    .ui(ui, FieldPath::Light(i, LF::Enabled), |ui| {
                        ui.checkbox(&mut l.enabled, "")
                            .accessible_name(format!("Light L{i} on"))
                    })
                    .on_hover_text("On / off");
                let (rect, _) = ui.allocate_exact_size(egui::vec2(14.0, 14.0), egui::Sense::hover());
                ui.painter().circle_filled(
                    rect.center(),
                    6.0,
                    if l.enabled {
                        light_color(l)
                    } else {
                        Color32::from_gray(80)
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
    locks.ui(ui, FieldPath::Light(sel, LF::Space), |ui| {
        space_row(ui, sel, light, &in_space)
    });
    match &mut light.kind {
        LightKind::Directional { direction } => locks.ui(ui, FieldPath::Light(sel, LF::Direction), |ui| {
            vec3_row(
                ui,
                "dir",
                "Direction",
                "Where its light travels: L = −normalize(direction)",
                direction,
                100.0,
                0.01,
                true,
            );
        }),
        LightKind::Point { position, .. } => {
            locks.ui(ui, FieldPath::Light(sel, LF::Position), |ui| position_row(ui, position))
        }
        LightKind::Spot {
            position, direction, ..
        } => {
            locks.ui(ui, FieldPath::Light(sel, LF::Position), |ui| position_row(ui, position));
            locks.ui(ui, FieldPath::Light(sel, LF::Direction), |ui| {
                vec3_row(
                    ui,
                    "axis",
                    "Axis",
                    "The cone's axis: where the spotlight points",
                    direction,
                    100.0,
                    0.01,
                    true,
                )
            });
        }
    }
    ui.add_space(4.0);
    let (diffuse_free, specular_free) = (
        locks.allows(FieldPath::Light(sel, LF::Diffuse)),
        locks.allows(FieldPath::Light(sel, LF::Specular)),
    );
    ui.add_enabled_ui(diffuse_free && specular_free, |ui| {
        if model == Model::Textbook && light.diffuse == light.specular {
            let mut c = light.diffuse;
            if rgb_row(
                ui,
                "il",
                "Il",
                "Il: the light's intensity (diffuse and specular terms)",
                &mut c,
                ranges::COLOR_MAX,
            ) {
                light.diffuse = c;
                light.specular = c;
            }
            if ui.small_button("separate diffuse / specular").clicked() {
                light.specular = (light.specular * 0.999).max(Rgb::ZERO);
            }
        } else {
            ui.add_enabled_ui(diffuse_free, |ui| {
                rgb_row(
                    ui,
                    "ld",
                    "Ld",
                    "GL_DIFFUSE: Il of the diffuse term",
                    &mut light.diffuse,
                    ranges::COLOR_MAX,
                )
            });
            ui.add_enabled_ui(specular_free, |ui| {
                rgb_row(
                    ui,
                    "ls",
                    "Ls",
                    "GL_SPECULAR: Il of the specular term",
                    &mut light.specular,
                    ranges::COLOR_MAX,
                )
            });
        }
    });
    if model == Model::OpenGl {
        locks.ui(ui, FieldPath::Light(sel, LF::Ambient), |ui| {
            rgb_row(
                ui,
                "la",
                "La",
                "GL_AMBIENT: ambient light this light adds wherever it reaches",
                &mut light.ambient,
                ranges::COLOR_MAX,
            )
        });
    }
    if let LightKind::Point { attenuation, .. } | LightKind::Spot { attenuation, .. } = &mut light.kind {
        ui.add_space(4.0);
        locks.ui(ui, FieldPath::Light(sel, LF::Attenuation), |ui| {
            ui.horizontal(|ui| {
                ui.add_sized([70.0, 20.0], egui::Label::new(RichText::new("f_rad").strong()))
                    .on_hover_text("Radial attenuation 1/(a0 + a1·d + a2·d²)");
                for (k, name) in ["a0", "a1", "a2"].iter().enumerate() {
                    ui.add(
                        DragValue::new(&mut attenuation.0[k])
                            .range(0.0..=100.0)
                            .speed(0.01)
                            .fixed_decimals(2)
                            .prefix(format!("{name} ")),
                    )
                    .accessible_name(format!("attenuation {name}"))
                    .on_hover_text(["constant", "linear (× d)", "quadratic (× d²)"][k]);
                }
            })
        });
        if attenuation.0.iter().all(|a| *a < 1e-9) {
            attenuation.0[0] = 1e-3;
        }
    }
    if let LightKind::Spot { cutoff, exponent, .. } = &mut light.kind {
        locks.ui(ui, FieldPath::Light(sel, LF::Cutoff), |ui| {
            ui.horizontal(|ui| {
                let label = ui
                    .add_sized([70.0, 20.0], egui::Label::new(RichText::new("Cutoff").strong()))
                    .on_hover_text("θl: the cone's half-angle in degrees; 180 = no cone");
                let max = ranges::cutoff_max(model);
                let mut c = if *cutoff > max { max } else { *cutoff };
                let no_cone = *cutoff == ranges::CUTOFF_NONE;
                if ui
                    .add_enabled(
                        !no_cone,
                        egui::Slider::new(&mut c, 0.0..=max).suffix("°").fixed_decimals(0),
                    )
                    .labelled_by(label.id)
                    .changed()
                {
                    *cutoff = c;
                }
                let mut nc = no_cone;
                if ui
                    .checkbox(&mut nc, "180 (none)")
                    .on_hover_text("Cutoff 180: not a spotlight")
                    .changed()
                {
                    *cutoff = if nc { ranges::CUTOFF_NONE } else { 45.0f64.min(max) };
                }
            })
        });
        if model == Model::OpenGl && !ranges::cutoff_allowed(model, *cutoff) {
            ui.label(
                RichText::new(format!(
                    "{}° is beyond OpenGL's 0 to 90 (or 180): {}.",
                    *cutoff,
                    ranges::OPENGL_REJECTS
                ))
                .small()
                .color(Color32::from_rgb(255, 120, 120)),
            );
        }
        locks.ui(ui, FieldPath::Light(sel, LF::Exponent), |ui| {
            exponent_row(
                ui,
                "Exponent",
                "al of f_ang = cos^al φ: concentration towards the axis",
                exponent,
                model,
            )
        });
    }
    ui.add_space(6.0);
    note(ui, "Drag the light's gizmo in the World view to move it.");
    action
}

/// The light's world / eye switch: what its position and direction are relative to. The
/// light stays where it is: its numbers become that space's (`in_space`: the light given in
/// world and in eye coordinates, in that order).
fn space_row(ui: &mut Ui, index: usize, light: &mut Light, in_space: &[Light; 2]) {
    ui.horizontal(|ui| {
        ui.add_sized([70.0, 20.0], egui::Label::new(RichText::new("Fixed to").strong()))
            .on_hover_text("What the light moves with: where a GL program sets its GL_POSITION");
        let tips = [
            (
                LightSpace::World,
                "World",
                "World coordinates (GL_POSITION set after gluLookAt): the light stays put when the camera moves",
            ),
            (
                LightSpace::Eye,
                "Eye",
                "Eye coordinates (GL_POSITION set before gluLookAt, under an identity modelview): x right, y up, looking down −z; the light moves with the camera",
            ),
        ];
        for ((space, name, tip), there) in tips.into_iter().zip(in_space) {
            let tip = format!("{tip}. The light stays where it is: its numbers are converted.");
            if ui
                .selectable_label(light.space == space, name)
                .accessible_name(format!("L{index} fixed to {name}"))
                .on_hover_text(tip)
                .clicked()
                && light.space != space
            {
                *light = *there;
            }
        }
    });
}

/// A point or spot light's position row.
fn position_row(ui: &mut Ui, position: &mut glam::DVec3) {
    vec3_row(
        ui,
        "pos",
        "Position",
        "Where the light is, in the coordinates it is fixed to (world or eye)",
        position,
        100.0,
        0.02,
        false,
    );
}
