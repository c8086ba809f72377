//! The top bar (scene, views, lesson, presentation, model, UI scale, Reset, Help) and the
//! status bar (the status line and the renderer's figures).

use egui::RichText;

use super::action::Action;
use super::files::{description, shipped_scenes};
use super::lesson_view::LessonView;
use super::state::UiState;
use super::{layout, theme};
use lightlab_model::shading::Model;

/// Draws the top bar. It edits the view toggles, the model and the UI scale in `state`
/// directly, and whether the instruments are open; the rest it returns. `command_hidden` is
/// what the screen view said last frame about a command view left out for lack of room: the
/// Command button then reads "Command (hidden)" and its tip says why.
pub fn top_bar(
    ui: &mut egui::Ui,
    state: &mut UiState,
    instruments_open: &mut bool,
    lesson: &mut LessonView,
    command_hidden: Option<&str>,
) -> Vec<Action> {
    let mut actions = Vec::new();
    egui::Panel::top("top-bar").show(ui, |ui| {
        ui.add_space(3.0);
        // Wrapped: at a large UI scale the bar takes a second row rather than losing its end.
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new("lightlab").size(21.0).strong().color(theme::ACCENT));
            ui.separator();
            let label = ui.label("Scene");
            let current = state.scene_name.clone();
            egui::ComboBox::from_id_salt("scene-combo")
                .selected_text(current)
                .width(160.0)
                .show_ui(ui, |ui| {
                    for (name, text) in shipped_scenes() {
                        if ui
                            .selectable_label(state.scene_name == name, name)
                            .on_hover_text(description(text))
                            .clicked()
                        {
                            actions.push(Action::OpenShipped(name.to_string()));
                        }
                    }
                    if ui
                        .selectable_label(false, "default")
                        .on_hover_text("The built-in default scene")
                        .clicked()
                    {
                        actions.push(Action::OpenDefault);
                    }
                })
                .response
                .labelled_by(label.id);
            ui.separator();
            ui.label("Views");
            let v = &mut state.views;
            ui.toggle_value(&mut v.screen, "Screen")
                .on_hover_text("The lit object (key 1)");
            ui.toggle_value(&mut v.world, "World")
                .on_hover_text("The scene from outside: camera, lights, axes (key 2)");
            match command_hidden {
                Some(why) if v.command => {
                    let text = RichText::new("Command (hidden)").color(ui.visuals().weak_text_color());
                    ui.toggle_value(&mut v.command, text).on_hover_text(why);
                }
                _ => {
                    ui.toggle_value(&mut v.command, "Command")
                        .on_hover_text("The settings as code; drag the cells (key 3)");
                }
            }
            ui.toggle_value(instruments_open, "Instruments")
                .on_hover_text("Pixel inspector, plots, term views, over-range view and comparison");
            if !v.screen && !v.world && !v.command {
                v.screen = true;
            }
            ui.separator();
            actions.extend(lesson.menu(ui));
            let present = ui
                .selectable_label(lesson.presenting, "Present")
                .on_hover_text("Presentation: full screen, large type (F5)");
            if present.clicked() {
                actions.push(Action::Present(!lesson.presenting));
            }
            ui.add_space(4.0);
            let s = &mut state.scene;
            let mut m = s.model;
            ui.selectable_value(&mut m, Model::Textbook, "Textbook")
                .on_hover_text("The lecture's model (key m)");
            ui.selectable_value(&mut m, Model::OpenGl, "OpenGL")
                .on_hover_text("OpenGL 1.x fixed-function lighting (key m)");
            if m != s.model {
                s.set_model(m);
            }
            let ui_scale = &mut state.ui_scale;
            actions.extend(layout::row_end(ui, 210.0, |ui, reversed| {
                top_bar_end(ui, reversed, ui_scale)
            }));
        });
        ui.add_space(2.0);
    });
    actions
}

/// One item of the top bar's end: draws itself, returns what it asks for.
type Item<'a> = dyn FnMut(&mut egui::Ui) -> Option<Action> + 'a;

/// The top bar's last items: UI scale, Reset, Help (`reversed` for a right-to-left layout).
fn top_bar_end(ui: &mut egui::Ui, reversed: bool, ui_scale: &mut f32) -> Option<Action> {
    let mut items: [&mut Item<'_>; 4] = [
        &mut |ui| {
            ui.label("UI");
            None
        },
        &mut |ui| {
            ui.add(
                egui::DragValue::new(&mut *ui_scale)
                    .range(0.5..=3.0)
                    .speed(0.01)
                    .custom_formatter(|v, _| format!("{:.0} %", v * 100.0))
                    .custom_parser(|s| {
                        s.trim()
                            .trim_end_matches('%')
                            .trim()
                            .parse::<f64>()
                            .ok()
                            .map(|v| v / 100.0)
                    }),
            )
            .accessible_name("UI scale")
            .on_hover_text("UI scale (Ctrl + / Ctrl −): larger for a projector");
            None
        },
        &mut |ui| {
            ui.button("Reset")
                .on_hover_text("Back to the scene last opened (key r)")
                .clicked()
                .then_some(Action::Reset)
        },
        &mut |ui| {
            ui.button("Help")
                .on_hover_text("Keyboard shortcuts (F1 or ?)")
                .clicked()
                .then_some(Action::ToggleHelp)
        },
    ];
    if reversed {
        items.reverse();
    }
    let mut action = None;
    for item in items {
        action = item(ui).or(action);
    }
    action
}

/// The status bar's own state.
pub struct StatusBar {
    /// Whether it shows the render time (off in snapshot tests: it varies).
    pub show_timings: bool,
}

impl Default for StatusBar {
    fn default() -> Self {
        Self { show_timings: true }
    }
}

/// What the status bar shows on the right.
pub struct Figures<'a> {
    /// The renderer's name.
    pub backend: &'a str,
    /// Triangles of the object's mesh.
    pub triangles: usize,
    /// Lights in the scene.
    pub lights: usize,
    /// The last render's CPU time, milliseconds.
    pub render_ms: f64,
}

impl StatusBar {
    /// Draws the bar: `status` on the left (cut short with … on a narrow window, its whole
    /// text on hover), `figures` on the right.
    pub fn show(&self, ui: &mut egui::Ui, status: &str, figures: Figures<'_>) {
        egui::Panel::bottom("status-bar").show(ui, |ui| {
            // The figures on the right first; the status message gets what is left.
            ui.horizontal(|ui| {
                ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                    let timing = if self.show_timings {
                        format!(" · render {:.1} ms", figures.render_ms)
                    } else {
                        String::new()
                    };
                    ui.label(
                        RichText::new(format!(
                            "{} · {} triangles · {}{timing}",
                            figures.backend,
                            figures.triangles,
                            match figures.lights {
                                1 => "1 light".to_string(),
                                n => format!("{n} lights"),
                            },
                        ))
                        .small()
                        .color(ui.visuals().weak_text_color()),
                    );
                    ui.with_layout(egui::Layout::left_to_right(egui::Align::Center), |ui| {
                        ui.add(egui::Label::new(RichText::new(status).small()).truncate());
                    });
                });
            });
        });
    }
}
