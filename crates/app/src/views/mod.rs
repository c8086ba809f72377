//! The central views: screen space, world space and the command view, and how the central
//! area lays them out ([`Central`]).

pub mod command;
pub mod light_handles;
pub mod screen;
pub mod world;

use egui::Rect;

use super::action::Action;
use super::instruments::Instruments;
use super::meshes::MeshCache;
use super::state::UiState;
use super::viewport::Viewport;
use lightlab_model::scene::Scene;

/// The command view's narrowest width beside the graphics, points.
pub const COMMAND_MIN_WIDTH: f32 = 320.0;
/// The command view's width beside the graphics until the user sets one, points.
pub const COMMAND_DEFAULT_WIDTH: f32 = 470.0;
/// The narrowest the screen and world views get when the command view is beside them, points.
pub const GRAPHICS_MIN_WIDTH: f32 = 300.0;

/// The central area for one frame: the three views' state and what they draw with.
pub struct Central<'a> {
    /// The scene and the settings the views show and edit.
    pub state: &'a mut UiState,
    /// The screen view's renderer.
    pub viewport: &'a mut Viewport,
    /// The object's meshes.
    pub meshes: &'a mut MeshCache,
    /// The instruments (they mark the pinned point in the screen and world views).
    pub instruments: &'a mut Instruments,
    /// The screen view.
    pub screen: &'a mut screen::ScreenView,
    /// The world view.
    pub world: &'a mut world::WorldView,
    /// The command view.
    pub command: &'a mut command::CommandView,
    /// The left column's width, points, when it is shown (how much narrowing it could give).
    pub controls_width: Option<f32>,
}

impl Central<'_> {
    /// The views switched on: the screen and world views one above the other, the command view
    /// beside them (at the width the user set), or alone. Where the command view would squeeze
    /// the graphics below [`GRAPHICS_MIN_WIDTH`] (a narrow window, a large UI scale) it waits
    /// until there is room: the screen view and the top bar's Command button say so, with the
    /// remedies that would bring it back ([`remedies`]). Returns the scene as the views drew
    /// it and what they ask for.
    pub fn show(mut self, ui: &mut egui::Ui) -> (Scene, Vec<Action>) {
        let v = self.state.views;
        let graphics = v.screen || v.world;
        let avail = ui.available_rect_before_wrap().width();
        let room = avail - COMMAND_MIN_WIDTH >= GRAPHICS_MIN_WIDTH;
        self.command.hidden = v.command && graphics && !room;
        self.command.hidden_hint = None;
        self.command.rect = None;
        if self.command.hidden {
            self.command.cell_rects.clear();
            let short = COMMAND_MIN_WIDTH + GRAPHICS_MIN_WIDTH - avail;
            let hint = remedies(ui.ctx(), short, self.controls_width, avail);
            self.command.hidden_hint = Some(hint);
        }
        if v.command && graphics && room {
            let panel = egui::Panel::right("command-panel")
                .resizable(true)
                .default_size(COMMAND_DEFAULT_WIDTH)
                .size_range(COMMAND_MIN_WIDTH..=avail - GRAPHICS_MIN_WIDTH)
                .frame(egui::Frame::NONE.fill(ui.visuals().panel_fill));
            let (command, scene) = (&mut *self.command, &mut self.state.scene);
            super::layout::remembered_width(
                ui,
                panel,
                "command-panel",
                &mut self.state.widths.command,
                COMMAND_DEFAULT_WIDTH,
                |ui| {
                    let r = ui.max_rect();
                    command.show(ui, r, scene);
                    ui.allocate_rect(r, egui::Sense::hover());
                },
            );
        }
        let mut out = (Scene::default(), Vec::new());
        egui::CentralPanel::no_frame().show(ui, |ui| {
            let gfx = ui.available_rect_before_wrap();
            // The gap between the views (transparent, so nothing, on a cleared window).
            ui.painter().rect_filled(gfx, 0.0, ui.visuals().panel_fill);
            let (gap, mid) = (4.0, gfx.center().y);
            let top = Rect::from_min_max(gfx.min, egui::pos2(gfx.max.x, mid - gap * 0.5));
            let bottom = Rect::from_min_max(egui::pos2(gfx.min.x, mid + gap * 0.5), gfx.max);
            if v.screen {
                out.1.extend(self.screen_view(ui, if v.world { top } else { gfx }));
            }
            if v.world {
                self.world_view(ui, if v.screen { bottom } else { gfx });
            }
            out.0 = self.state.scene.clone();
            if v.command && !graphics {
                self.command.show(ui, gfx, &mut self.state.scene);
            }
        });
        out
    }

    /// Presentation mode without the panels: the screen view alone, filling what the lesson
    /// leaves; with no lesson open, a hint says how to leave. Returns as [`Central::show`].
    pub fn presentation(mut self, ui: &mut egui::Ui, in_lesson: bool) -> (Scene, Vec<Action>) {
        let mut out = (Scene::default(), Vec::new());
        egui::CentralPanel::no_frame().show(ui, |ui| {
            // The screen view covers `r` (black where it has no image yet).
            let r = ui.available_rect_before_wrap();
            out.1.extend(self.screen_view(ui, r));
            out.0 = self.state.scene.clone();
            if !in_lesson {
                let hint = "Presentation — F5 or Esc leaves · Tab shows the panels";
                ui.painter().text(
                    r.left_bottom() + egui::vec2(16.0, -16.0),
                    egui::Align2::LEFT_BOTTOM,
                    hint,
                    egui::FontId::proportional(18.0),
                    ui.visuals().weak_text_color(),
                );
            }
        });
        out
    }

    fn screen_view(&mut self, ui: &mut egui::Ui, rect: Rect) -> Option<Action> {
        let look = screen::Look {
            home_camera: self.state.home_camera,
            render_scale: self.state.render_scale,
            options: self.state.draw_options(),
            command_hidden: self.command.hidden_hint.clone(),
            overlay: self.state.overlay,
        };
        let tools = screen::Tools {
            viewport: &mut *self.viewport,
            meshes: &mut *self.meshes,
            instruments: &mut *self.instruments,
        };
        self.screen.show(ui, rect, &mut self.state.scene, &look, tools)
    }

    fn world_view(&mut self, ui: &mut egui::Ui, rect: Rect) {
        let edits = world::Edits {
            camera: &mut self.state.world_camera,
            selected_light: &mut self.state.selected_light,
        };
        let reads = world::Reads {
            encoding: self.state.encoding,
            screen_aspect: self.screen.aspect,
            instruments: &*self.instruments,
            locks: &self.command.locks,
        };
        self.world
            .show(ui, rect, &mut self.state.scene, edits, reads, &mut *self.meshes);
    }
}

/// What would bring back the command view, which is `short` points short of room beside the
/// graphics in a central area `avail` points wide: only what works here. A narrower left
/// column (`controls_width`, when it can give that much), a smaller UI scale (when one of at
/// least 50 % is enough), a wider window (unless it is maximised or full screen), and always
/// the command view alone (keys 1 and 2 hide the screen and world views).
pub fn remedies(ctx: &egui::Context, short: f32, controls_width: Option<f32>, avail: f32) -> String {
    let mut ways = Vec::new();
    if let Some(w) = controls_width
        && w - super::panels::CONTROLS_MIN_WIDTH >= short
    {
        ways.push(format!(
            "the left column {:.0} points narrower (drag its edge)",
            short.ceil()
        ));
    }
    // At zoom z the window is `px / z` points wide; the rest of the row keeps its points.
    let zoom = ctx.zoom_factor();
    let window = ctx.content_rect().width();
    let others = window - avail;
    let px = window * zoom;
    let z = px / (COMMAND_MIN_WIDTH + GRAPHICS_MIN_WIDTH + others);
    let percent = (z * 100.0 / 5.0).floor() * 5.0;
    if percent >= 50.0 && percent < zoom * 100.0 {
        ways.push(format!("UI scale {percent:.0} % or less (Ctrl −)"));
    }
    let (maximized, fullscreen) = ctx.input(|i| (i.viewport().maximized, i.viewport().fullscreen));
    if maximized != Some(true) && fullscreen != Some(true) {
        ways.push(format!("a window {:.0} pixels wider", (short * zoom).ceil()));
    }
    ways.push("keys 1 and 2 (the command view alone)".into());
    format!(
        "Command view hidden: no room. It comes back with {}.",
        ways.join(", or ")
    )
}

/// `response` with the hover tip `tip`, except while anything is being dragged or a pointer
/// button is held (a drag from one view over another shows no tip over the views).
pub fn tip_unless_dragging(ui: &egui::Ui, response: egui::Response, tip: &str) -> egui::Response {
    let busy = ui.ctx().dragged_id().is_some() || ui.input(|i| i.pointer.any_down());
    if busy { response } else { response.on_hover_text(tip) }
}
