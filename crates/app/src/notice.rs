//! The notice shown when the scene being edited was replaced (a lesson or a scene opened, a
//! lesson step taken, Reset): what happened, with Undo one click away. It goes once the scene
//! changes again, on Undo, or when dismissed.

use egui::RichText;

use super::action::Action;
use super::theme;
use lightlab_model::scene::Scene;

/// An edited scene that was replaced: what replaced it, and the scene shown since.
#[derive(Clone, Debug, PartialEq)]
pub struct Replaced {
    /// What happened, as the notice says it ("Opened the lesson …").
    pub what: String,
    /// The scene that replaced the edited one (the notice goes once the scene differs).
    pub after: Scene,
}

/// The notice's state.
#[derive(Default)]
pub struct Notice {
    /// The replacement shown, if any.
    pub replaced: Option<Replaced>,
    /// Where the notice was drawn last frame.
    pub rect: Option<egui::Rect>,
}

impl Notice {
    /// Shows the notice of `replaced` from now on.
    pub fn replaced(&mut self, what: String, after: Scene) {
        self.replaced = Some(Replaced { what, after });
    }

    /// Draws the notice at the top of the window while `scene` is still the one that replaced
    /// the edited scene; returns Undo when its button is pressed.
    pub fn show(&mut self, ctx: &egui::Context, scene: &Scene) -> Option<Action> {
        self.rect = None;
        if self.replaced.as_ref().is_some_and(|r| r.after != *scene) {
            self.replaced = None;
        }
        let r = self.replaced.as_ref()?;
        let mut action = None;
        let mut dismiss = false;
        let shown = egui::Area::new(egui::Id::unique("replaced-notice"))
            .anchor(egui::Align2::CENTER_TOP, egui::vec2(0.0, 44.0))
            .order(egui::Order::Foreground)
            .show(ctx, |ui| {
                egui::Frame::popup(ui.style()).fill(theme::NOTICE_FILL).show(ui, |ui| {
                    ui.set_max_width((ctx.content_rect().width() - 40.0).max(200.0));
                    ui.horizontal_wrapped(|ui| {
                        ui.label(RichText::new(format!("{}: your edited scene was replaced.", r.what)).strong());
                        if ui
                            .button(RichText::new("Undo").color(theme::ACCENT).strong())
                            .on_hover_text("Bring back the edited scene (Ctrl+Z)")
                            .clicked()
                        {
                            action = Some(Action::Undo);
                        }
                        if ui.button("Dismiss").on_hover_text("Keep the new scene").clicked() {
                            dismiss = true;
                        }
                    });
                });
            });
        self.rect = Some(shown.response.rect);
        if dismiss || action.is_some() {
            self.replaced = None;
        }
        action
    }
}
