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
use crate::scene::Scene;

/// The command view's narrowest width beside the graphics, points.
pub const COMMAND_MIN_WIDTH: f32 = 320.0;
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
}

impl Central<'_> {
    /// The views switched on: the screen and world views one above the other, the command view
    /// beside them, or alone. On a narrow window (or a large UI scale, or `beside_lesson`) the
    /// command view would squeeze the screen view to nothing: it then waits until there is
    /// room, and the screen view says so; it never takes the graphics below
    /// [`GRAPHICS_MIN_WIDTH`]. Returns the scene as the views drew it and what they ask for.
    pub fn show(mut self, ui: &mut egui::Ui, beside_lesson: bool) -> (Scene, Vec<Action>) {
        let v = self.state.views;
        let graphics = v.screen || v.world;
        let avail = ui.available_rect_before_wrap().width();
        let room = avail - COMMAND_MIN_WIDTH >= GRAPHICS_MIN_WIDTH && (!beside_lesson || avail >= 880.0);
        self.command.hidden = v.command && graphics && !room;
        if self.command.hidden {
            self.command.cell_rects.clear();
        }
        if v.command && graphics && room {
            egui::Panel::right("command-panel")
                .resizable(true)
                .default_size(470.0)
                .size_range(COMMAND_MIN_WIDTH..=avail - GRAPHICS_MIN_WIDTH)
                .frame(egui::Frame::NONE.fill(ui.visuals().panel_fill))
                .show(ui, |ui| {
                    let r = ui.max_rect();
                    self.command.show(ui, r, &mut self.state.scene);
                    ui.allocate_rect(r, egui::Sense::hover());
                });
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
            command_hidden: self.command.hidden,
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
        };
        self.world
            .show(ui, rect, &mut self.state.scene, edits, reads, &mut *self.meshes);
    }
}
