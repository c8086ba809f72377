//! How the command view is drawn: its frame, the title with "Copy as C", the listing of the
//! scene's model, and the explanation of the cell in hand on the bottom line.

use egui::{Label, RichText, Ui};

use lightlab_model::fields::Cell;
use lightlab_model::scene::Scene;
use lightlab_model::shading::Model;

use super::gl_listing::gl_code;
use super::state::CommandView;
use super::textbook::textbook;
use crate::theme;

/// The view and the scene it edits, while it draws.
pub(super) struct ViewAndScene<'a> {
    pub(super) view: &'a mut CommandView,
    pub(super) scene: &'a mut Scene,
}

impl CommandView {
    /// Draws the view of `scene` into `rect`: its numbers can be dragged to change it.
    pub fn show(&mut self, ui: &mut Ui, rect: egui::Rect, scene: &mut Scene) {
        self.cell_rects.clear();
        self.link_rects.clear();
        self.rect = Some(rect);
        self.focused = None;
        show(ui, &mut ViewAndScene { view: self, scene }, rect);
    }
}

/// The frame, the title with "Copy as C", the listing of the scene's model (scrolled) and
/// the explanation of the cell in hand below it.
fn show(ui: &mut Ui, vs: &mut ViewAndScene<'_>, rect: egui::Rect) {
    // On the window's own background (cleared to the panels' colour, see docs/performance.md,
    // "Where the frame goes"), outlined.
    ui.painter().rect_stroke(
        rect,
        0.0,
        ui.visuals().widgets.noninteractive.bg_stroke,
        egui::StrokeKind::Inside,
    );
    vs.view.hover_prev = vs.view.hover.take();
    // Room for the explanation: more while it says what OpenGL does with a refused value.
    let refused =
        |f: Option<Cell>| f.is_some_and(|f| vs.scene.model == Model::OpenGl && f.beyond_opengl(vs.scene).is_some());
    let explain_h = if refused(vs.view.edit.map(|e| e.cell).or(vs.view.hover_prev).or(vs.view.last)) {
        84.0
    } else {
        46.0
    };
    let code_rect = egui::Rect::from_min_max(
        rect.min + egui::vec2(8.0, 4.0),
        egui::pos2(rect.max.x - 4.0, rect.max.y - explain_h),
    );
    let mut code_ui = ui.new_child(
        egui::UiBuilder::new()
            .max_rect(code_rect)
            .layout(egui::Layout::top_down(egui::Align::Min)),
    );
    code_ui.set_clip_rect(code_rect);
    code_ui.spacing_mut().item_spacing.y = 1.0;
    egui::ScrollArea::both()
        .id_salt("command-scroll")
        .auto_shrink([false, false])
        .show(&mut code_ui, |ui| {
            ui.horizontal(|ui| {
                ui.label(RichText::new("COMMAND").size(13.0).color(theme::COMMAND_TITLE));
                copy_as_c(ui, vs);
            });
            match vs.scene.model {
                Model::OpenGl => gl_code(ui, vs),
                Model::Textbook => textbook(ui, vs),
            }
        });
    let shown = vs.view.edit.map(|e| e.cell).or(vs.view.hover).or(vs.view.last);
    if vs.view.edit.is_some() || vs.view.hover.is_some() {
        vs.view.copied = false;
    }
    let text = match shown {
        _ if vs.view.copied => "Copied as C: the listing is on the clipboard, as lightlab code prints it.".into(),
        Some(f) if vs.scene.model == Model::OpenGl && f.beyond_opengl(vs.scene).is_some() => {
            let b = f.beyond_opengl(vs.scene).map(|b| b.describe()).unwrap_or_default();
            format!("{b}: {}.", lightlab_model::scene::ranges::OPENGL_REJECTS)
        }
        Some(f) => f.explain(vs.scene.model),
        None => {
            "Each number here is a cell: press one and drag up or down to change it; double-click it for its default."
                .into()
        }
    };
    let bar = egui::Rect::from_min_max(egui::pos2(rect.min.x, rect.max.y - explain_h), rect.max);
    ui.painter().rect_filled(bar, 0.0, theme::COMMAND_EXPLANATION_BAR);
    let mut bar_ui = ui.new_child(egui::UiBuilder::new().max_rect(bar.shrink2(egui::vec2(8.0, 4.0))));
    bar_ui.add(Label::new(RichText::new(text).color(theme::COMMAND_EXPLANATION)).wrap());
}

/// The "Copy as C" button (and Ctrl+Shift+C while the view is shown): the listing as a C
/// function on the clipboard.
fn copy_as_c(ui: &mut Ui, vs: &mut ViewAndScene<'_>) {
    let shortcut = egui::KeyboardShortcut::new(egui::Modifiers::COMMAND | egui::Modifiers::SHIFT, egui::Key::C);
    let pressed = !ui.ctx().egui_wants_keyboard_input() && ui.input_mut(|i| i.consume_shortcut(&shortcut));
    let clicked = ui
        .small_button("Copy as C")
        .on_hover_text(format!(
            "Copy this listing to the clipboard as a C function, what lightlab code prints ({})",
            ui.ctx().format_shortcut(&shortcut)
        ))
        .clicked();
    if clicked || pressed {
        ui.ctx().copy_text(vs.view.c_listing(vs.scene));
        vs.view.copied = true;
    }
}
