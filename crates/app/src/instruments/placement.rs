//! Where the instruments are shown: docked below or right of the views, which they take their
//! room from, popped out into a window of their own, or large beside the object in
//! presentation mode.

use egui::RichText;
use serde::{Deserialize, Serialize};

use lightlab_model::shading::Term;

use super::instrument_set::{Inputs, Instruments};

/// Where the instruments are shown.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Placement {
    /// Docked below the views, which get shorter.
    #[default]
    Bottom,
    /// Docked right of the views, which get narrower.
    Right,
    /// Popped out into a window of their own (a second window on the desktop, for a second
    /// screen; inside the main window where the platform has only one).
    Window,
}

impl Placement {
    /// Every placement, in display order.
    pub const ALL: [Placement; 3] = [Placement::Bottom, Placement::Right, Placement::Window];

    /// The placement's button text.
    pub fn title(self) -> &'static str {
        match self {
            Placement::Bottom => "Dock below",
            Placement::Right => "Dock right",
            Placement::Window => "Pop out",
        }
    }
}

/// The dock's smallest and first size (height below, width at the right), points.
const DOCK_MIN: f32 = 170.0;
const DOCK_DEFAULT: [f32; 2] = [330.0, 460.0];
/// What the dock always leaves to the views, points.
const VIEWS_MIN: f32 = 220.0;

impl Instruments {
    /// The dock (when open and docked): a resizable panel below or right of what is left of
    /// `ui`, which the views then fill. `term` is the screen view's term: the term strip sets
    /// it. Returns whether something outside the instruments changed (the caller repaints).
    pub fn dock(&mut self, ui: &mut egui::Ui, inputs: Inputs<'_>, term: &mut Term) -> bool {
        if !self.state.open || self.state.placement == Placement::Window {
            self.panel_rect = None;
            return false;
        }
        let before = (*term, self.state.placement);
        let avail = ui.available_rect_before_wrap();
        let frame = egui::Frame::NONE
            .fill(ui.visuals().panel_fill)
            .inner_margin(egui::Margin::symmetric(10, 6));
        let panel = match self.state.placement {
            Placement::Right => egui::Panel::right("instruments-dock")
                .default_size(DOCK_DEFAULT[1])
                .size_range(DOCK_MIN..=(avail.width() - VIEWS_MIN).max(DOCK_MIN)),
            _ => egui::Panel::bottom("instruments-dock")
                .default_size(DOCK_DEFAULT[0])
                .size_range(DOCK_MIN..=(avail.height() - VIEWS_MIN).max(DOCK_MIN)),
        };
        let shown = panel.resizable(true).frame(frame).show(ui, |ui| {
            self.ui(ui, inputs, term, true);
        });
        self.panel_rect = Some(shown.response.rect);
        before != (*term, self.state.placement)
    }

    /// The instruments popped out (when open and so placed): a window of their own, or, where
    /// the platform has one window only, a window inside it. Closing it docks them again.
    /// Returns as [`Instruments::dock`].
    pub fn pop_out(&mut self, ctx: &egui::Context, inputs: Inputs<'_>, term: &mut Term) -> bool {
        if !self.state.open || self.state.placement != Placement::Window {
            return false;
        }
        let before = (*term, self.state.placement);
        let builder = egui::ViewportBuilder::default()
            .with_title("lightlab — instruments")
            .with_inner_size([720.0, 640.0]);
        let id = egui::ViewportId::from_hash_of("lightlab-instruments");
        ctx.show_viewport_immediate(id, builder, |ui, _class| {
            // A window of its own is not cleared to the panels' colour: the panel fills itself.
            let frame = egui::Frame::central_panel(ui.style()).fill(crate::theme::PANEL);
            egui::CentralPanel::default()
                .frame(frame)
                .show(ui, |ui| self.ui(ui, inputs, term, true));
            if ui.input(|i| i.viewport().close_requested()) {
                self.state.placement = Placement::Bottom;
            }
        });
        before != (*term, self.state.placement)
    }

    /// Presentation mode's instrument: the open tab alone, large, in a panel taking `share`
    /// (0.3–0.7) of the width right of the screen view (when open and asked for). Returns as
    /// [`Instruments::dock`].
    pub fn presentation_panel(&mut self, ui: &mut egui::Ui, inputs: Inputs<'_>, term: &mut Term, share: f32) -> bool {
        if !(self.state.open && self.state.in_presentation) {
            self.panel_rect = None;
            return false;
        }
        let before = *term;
        let w = ui.available_rect_before_wrap().width() * share.clamp(0.3, 0.7);
        let frame = egui::Frame::NONE
            .fill(ui.visuals().panel_fill)
            .inner_margin(egui::Margin::symmetric(16, 12));
        let shown = egui::Panel::right("instruments-presentation")
            .exact_size(w)
            .resizable(false)
            .frame(frame)
            .show(ui, |ui| {
                ui.label(RichText::new(self.state.tab.title()).size(26.0).strong());
                ui.separator();
                egui::ScrollArea::vertical()
                    .auto_shrink([false, false])
                    .show(ui, |ui| self.tab_ui(ui, inputs, term));
            });
        self.panel_rect = Some(shown.response.rect);
        before != *term
    }
}
