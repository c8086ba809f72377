//! The left panel (the controls) with its tabs, and the small widgets they share. Each tab
//! draws from what it edits (the scene, mostly); the few that need the shell return an
//! [`Action`].

pub mod field_row;
pub mod files;
pub mod light_model;
pub mod lights;
pub mod material;
pub mod object;
pub mod quality;

use egui::{DragValue, RichText, Ui};
use glam::DVec3;

use super::action::Action;
use super::locks::{LockedUi, Locks};
use super::state::{Tab, UiState};
use crate::theme;
use lightlab_model::scene::ranges;
use lightlab_model::shading::{Model, Rgb};

/// The tabs' own state: the OBJ path typed in the object tab and the quality measurement.
#[derive(Default)]
pub struct Panels {
    /// The object tab.
    pub object: object::ObjectPanel,
    /// The light-model tab's speed-and-accuracy control.
    pub quality: quality::QualityPanel,
    /// The fields the widgets may change (the shell sets it each frame; in an exercise only
    /// its free fields).
    pub locks: Locks,
}

/// The left column's narrowest width, points.
pub const CONTROLS_MIN_WIDTH: f32 = 300.0;
/// The left column's width until the user sets one, points.
pub const CONTROLS_DEFAULT_WIDTH: f32 = 360.0;

/// Draws the open lesson's step into the left column (the Step tab); returns what it asks.
pub type LessonTab<'a> = &'a mut dyn FnMut(&mut Ui, &lightlab_model::scene::Scene) -> Option<Action>;

impl Panels {
    /// Draws the left column: the tab bar and the open tab (`state.tab`), at the width the
    /// user set (`state.widths.controls`). With a lesson open (`lesson`) its step is the
    /// first tab, "Step". `sample_counts` are the multisample counts the screen view's
    /// renderer offers, `status` the status line. Returns what a tab asks for and the
    /// column's outer width. The Step tab, chosen while `lesson` is `None` (presentation has
    /// the lesson elsewhere), shows Material and stays chosen for later.
    pub fn show(
        &mut self,
        ui: &mut Ui,
        state: &mut UiState,
        sample_counts: &[u32],
        status: &str,
        lesson: Option<LessonTab<'_>>,
    ) -> (Option<Action>, f32) {
        let mut action = None;
        // The lesson's tab, chosen while no lesson is shown here, shows Material meanwhile.
        let mut shown = match state.tab {
            Tab::Lesson if lesson.is_none() => Tab::Material,
            t => t,
        };
        let panel = egui::Panel::left("controls")
            .resizable(true)
            .default_size(CONTROLS_DEFAULT_WIDTH)
            .min_size(CONTROLS_MIN_WIDTH);
        let mut widths = state.widths;
        let shown = super::layout::remembered_width(
            ui,
            panel,
            "controls",
            &mut widths.controls,
            CONTROLS_DEFAULT_WIDTH,
            |ui| {
                ui.add_space(4.0);
                ui.horizontal_wrapped(|ui| {
                    ui.spacing_mut().item_spacing.x = 3.0;
                    let lesson_tab = lesson.is_some().then_some(Tab::Lesson);
                    for t in lesson_tab.into_iter().chain(Tab::ALL) {
                        if ui
                            .selectable_value(&mut shown, t, RichText::new(t.title()).size(15.0))
                            .clicked()
                        {
                            state.tab = t;
                        }
                    }
                });
                ui.separator();
                match lesson {
                    Some(draw) if shown == Tab::Lesson => action = draw(ui, &state.scene),
                    _ => {
                        egui::ScrollArea::vertical().auto_shrink([false, false]).show(ui, |ui| {
                            action = self.tab(ui, state, sample_counts, status);
                        });
                    }
                }
            },
        );
        state.widths = widths;
        (action, shown.response.rect.width())
    }

    fn tab(&mut self, ui: &mut Ui, state: &mut UiState, sample_counts: &[u32], status: &str) -> Option<Action> {
        let shown = match state.tab {
            Tab::Lesson => Tab::Material,
            t => t,
        };
        match shown {
            Tab::Material => {
                material::show(ui, &mut state.scene, &self.locks);
                None
            }
            Tab::Lights => lights::show(ui, &mut state.scene, &mut state.selected_light, &self.locks),
            Tab::LightModel => {
                let display = light_model::Display {
                    term: &mut state.term,
                    encoding: &mut state.encoding,
                    render_scale: &mut state.render_scale,
                    samples: &mut state.samples,
                    overlay: &mut state.overlay,
                };
                light_model::show(ui, &mut state.scene, &self.locks, display, sample_counts);
                self.quality.show(ui, &state.scene, state.samples)
            }
            Tab::Object => {
                let object = &mut self.object;
                self.locks.whole(ui, |ui| object.show(ui, &mut state.scene))
            }
            Tab::Files => {
                let paths = files::Paths {
                    scene: &mut state.scene_path,
                    export: &mut state.export_path,
                    export_size: &mut state.export_size,
                };
                files::show(ui, paths, &state.scene_name, status)
            }
            // Drawn by the caller (see `show`).
            Tab::Lesson => None,
        }
    }
}

/// A colour picker, a link switch and one drag value per channel in `[0, max]`. Returns
/// whether the colour changed.
///
/// The link is on by default while the three channels are equal (every shipped lesson's
/// colours are grey); dragging a channel of a linked colour moves all three by the same
/// amount. Switched by hand, the choice is kept (in egui's memory, by `id`) for the session.
/// The picker edits the colour's hue at its intensity: a colour brighter than 1 (a light's
/// `Il` of 5) is shown as `rgb / max channel` and scaled back after the pick.
pub fn rgb_row(ui: &mut Ui, id: &str, label: &str, tip: &str, rgb: &mut Rgb, max: f64) -> bool {
    let mut changed = false;
    ui.horizontal(|ui| {
        ui.add_sized([44.0, 20.0], egui::Label::new(RichText::new(label).strong()))
            .on_hover_text(tip);
        ui.push_id(id, |ui| {
            let peak = rgb.max_element().max(1.0);
            let to8 = |v: f64| ((v / peak).clamp(0.0, 1.0) * 255.0).round() as u8;
            let mut bytes = [to8(rgb.x), to8(rgb.y), to8(rgb.z)];
            let before = bytes;
            if ui.color_edit_button_srgb(&mut bytes).on_hover_text(tip).changed() && bytes != before {
                *rgb = Rgb::new(bytes[0] as f64, bytes[1] as f64, bytes[2] as f64) / 255.0 * peak;
                changed = true;
            }
            let link_id = ui.scope_id().with("rgb-link");
            let chosen: Option<bool> = ui.data(|d| d.get_temp(link_id));
            let mut linked = chosen.unwrap_or(rgb.x == rgb.y && rgb.y == rgb.z);
            if ui
                .toggle_value(&mut linked, "=")
                .on_hover_text("Link the channels: dragging one moves all three by the same amount")
                .changed()
            {
                ui.data_mut(|d| d.insert_temp(link_id, linked));
            }
            let speed = (rgb.max_element() * 0.005).max(0.005);
            for (i, ch) in ["R", "G", "B"].iter().enumerate() {
                let old = rgb.to_array()[i];
                let mut v = old;
                let r = ui.add(
                    DragValue::new(&mut v)
                        .range(0.0..=max)
                        .speed(speed)
                        .fixed_decimals(2)
                        .prefix(format!("{ch} ")),
                );
                let r = r
                    .accessible_name(format!("{label} {ch}"))
                    .on_hover_text(format!("{tip} ({ch})"));
                if r.changed() {
                    *rgb = if linked {
                        (*rgb + Rgb::splat(v - old)).clamp(Rgb::ZERO, Rgb::splat(max))
                    } else {
                        let mut a = rgb.to_array();
                        a[i] = v;
                        Rgb::from_array(a)
                    };
                    changed = true;
                }
            }
        });
    });
    changed
}

/// A shininess or spot exponent: a drag value up to the textbook's limit and a slider across
/// the rest of the row (it does not snap to round values), logarithmic from 0 to 1e5 in the
/// textbook model, OpenGL's 0 to 128 (linear, Nate's) in the
/// OpenGL model. A value OpenGL refuses is kept as it is (neither widget clamps what it did
/// not change) and marked, with what OpenGL would do with it. Returns whether it changed.
pub fn exponent_row(ui: &mut Ui, label: &str, tip: &str, value: &mut f64, model: Model) -> bool {
    let mut changed = false;
    let gl = model == Model::OpenGl;
    ui.horizontal(|ui| {
        let l = ui.add_sized([70.0, 20.0], egui::Label::new(RichText::new(label).strong()));
        let speed = (value.abs() * 0.01).max(0.5);
        let r = ui
            .add(
                DragValue::new(value)
                    .range(0.0..=ranges::EXPONENT_MAX_TEXTBOOK)
                    .clamp_existing_to_range(false)
                    .speed(speed)
                    .max_decimals(2),
            )
            .labelled_by(l.id)
            .on_hover_text(tip);
        changed |= r.changed();
        let slider = if gl {
            egui::Slider::new(value, 0.0..=ranges::EXPONENT_MAX_OPENGL)
        } else {
            egui::Slider::new(value, 0.0..=SLIDER_EXPONENT_MAX)
                .logarithmic(true)
                .smallest_positive(0.1)
        };
        // The rest of the row, and no aiming at round values: a pixel moves the value a
        // little, never onto a round number (a target's, in an exercise) by itself.
        ui.spacing_mut().slider_width = (ui.available_width() - 12.0).max(100.0);
        let r = ui
            .add(
                slider
                    .show_value(false)
                    .smart_aim(false)
                    .clamping(egui::SliderClamping::Edits),
            )
            .labelled_by(l.id);
        changed |= r.changed();
    });
    if gl && !ranges::opengl_exponent_ok(*value) {
        ui.label(
            RichText::new(format!(
                "{} is beyond OpenGL's 0 to 128: {}.",
                *value,
                ranges::OPENGL_REJECTS
            ))
            .small()
            .color(theme::BEYOND_OPENGL_NOTE),
        );
    }
    changed
}

/// The top of the exponent sliders in the textbook model (the drag value goes further).
pub const SLIDER_EXPONENT_MAX: f64 = 1e5;

/// Three drag values for a vector; a zero result is refused when `nonzero`. Returns whether
/// it changed.
#[allow(clippy::too_many_arguments)]
pub fn vec3_row(
    ui: &mut Ui,
    id: &str,
    label: &str,
    tip: &str,
    v: &mut DVec3,
    limit: f64,
    speed: f64,
    nonzero: bool,
) -> bool {
    let mut changed = false;
    ui.horizontal(|ui| {
        ui.add_sized([70.0, 20.0], egui::Label::new(RichText::new(label).strong()))
            .on_hover_text(tip);
        ui.push_id(id, |ui| {
            let mut a = v.to_array();
            for (i, ch) in ["x", "y", "z"].iter().enumerate() {
                if ui
                    .add(
                        DragValue::new(&mut a[i])
                            .range(-limit..=limit)
                            .speed(speed)
                            .fixed_decimals(2)
                            .prefix(format!("{ch} ")),
                    )
                    .accessible_name(format!("{label} {ch}"))
                    .on_hover_text(tip)
                    .changed()
                {
                    changed = true;
                }
            }
            let nv = DVec3::from_array(a);
            if changed && (!nonzero || nv.length() > 1e-9) {
                *v = nv;
            } else {
                changed = false;
            }
        });
    });
    changed
}

/// A section heading.
pub fn heading(ui: &mut Ui, text: &str) {
    ui.add_space(4.0);
    ui.label(RichText::new(text).heading());
    ui.add_space(2.0);
}

/// A dim explanatory line.
pub fn note(ui: &mut Ui, text: &str) {
    ui.label(RichText::new(text).small().color(ui.visuals().weak_text_color()));
}
