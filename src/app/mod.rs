//! The interactive explorer (eframe + egui), in the spirit of Nate Robins' OpenGL
//! lightmaterial / lightposition tutors: a screen view of the lit object, a world view of the
//! scene from outside, a command view whose numbers can be dragged, and panels for the
//! material, the lights, the light model and the object.
//!
//! The screen view is drawn by [`crate::gpu::Renderer`] on eframe's wgpu device into the
//! renderer's own colour + depth texture, shown as an egui texture. Nothing repaints unless
//! something changed (no continuous repaint).

mod cells;
pub mod fields;
mod files;
mod help;
pub mod history;
pub mod instruments;
mod layout;
pub mod lesson_view;
mod meshes;
pub mod panels;
pub mod state;
mod theme;
pub mod viewport;
pub mod views;

use std::collections::HashMap;
use std::time::Instant;

use egui::{Key, Modifiers, Rect, RichText};

pub use cells::{Spec, find as find_cell, rows as cell_rows};
pub use fields::Field;
pub use files::{SHIPPED, scenes_dir, shipped};
pub use lesson_view::{LessonSession, StepMove};
pub use state::{LessonPlace, Tab, UiState, Views};

use crate::scene::Scene;
use crate::shading::{Model, Term};
use meshes::MeshCache;
use viewport::Viewport;
use views::command::Edit;

/// The command view's narrowest width beside the graphics, points.
const COMMAND_MIN_WIDTH: f32 = 320.0;
/// The narrowest the screen and world views get when the command view is beside them, points.
const GRAPHICS_MIN_WIDTH: f32 = 300.0;

/// The key under which the state is stored between runs.
pub const STORAGE_KEY: &str = "lightlab-state";

/// Frame-time measurement driven by `LIGHTLAB_BENCH_FRAMES` (see [`run`]).
struct Bench {
    frames: usize,
    times: Vec<f64>,
    last: Option<Instant>,
}

/// One item of the top bar, drawn in whichever order the layout needs.
type TopBarItem = dyn Fn(&mut App, &mut egui::Ui);

/// The explorer.
pub struct App {
    /// Everything persistent: the scene and the UI settings.
    pub state: UiState,
    /// The screen view's renderer.
    pub viewport: Viewport,
    /// Meshes of the object, built once per object.
    pub meshes: MeshCache,
    /// Width / height of the screen view (for the world view's camera frustum).
    pub screen_aspect: f64,
    /// The light being dragged in the world view.
    pub world_drag: Option<usize>,
    /// Where the world view was drawn last frame.
    pub world_rect: Option<Rect>,
    /// The command-view number being dragged.
    pub cmd_edit: Option<Edit>,
    /// The command-view number under the pointer this frame.
    pub cmd_hover: Option<Field>,
    /// The command-view number under the pointer last frame (drawn highlighted).
    pub cmd_hover_prev: Option<Field>,
    /// The command-view number edited last (its explanation stays on the bottom line).
    pub cmd_last: Option<Field>,
    /// Where each command-view number was drawn this frame (tests press and drag them).
    pub cell_rects: HashMap<Field, Rect>,
    /// The status line.
    pub status: String,
    /// The OBJ path typed in the object tab.
    pub obj_path: String,
    /// A scene that did not open: its name and its problems, one per line.
    pub load_errors: Option<(String, Vec<String>)>,
    /// Whether the help overlay is shown.
    pub help_open: bool,
    /// The lesson open (lesson mode), if any.
    pub lesson: Option<LessonSession>,
    /// The lesson folder typed in the Lesson menu.
    pub lesson_path: String,
    /// Whether presentation mode is on (F5): full screen, large type, panels hidden.
    pub presenting: bool,
    /// In presentation mode, whether the side panels are shown (Tab or h).
    pub presentation_panels: bool,
    /// The egui context (kept to check which characters the fonts can draw).
    ctx: Option<egui::Context>,
    /// Whether the app runs in a real window (presentation then goes full screen).
    pub real_window: bool,
    /// The teaching instruments (inspector, plots, term views, over-range, compare).
    pub instruments: instruments::Instruments,
    /// Frames drawn so far.
    pub frames: u64,
    /// Whether the status bar shows the render time (off in snapshot tests: it varies).
    pub show_timings: bool,
    applied_scale: f32,
    /// Whether [`eframe::App::save`] stores the state (off with `LIGHTLAB_FRESH` and benches).
    persist: bool,
    started: Option<Instant>,
    bench: Option<Bench>,
    /// Reopen the saved lesson on the first frame (fonts are needed for its title).
    reopen_on_start: bool,
    /// Undo / redo of the scene (Ctrl+Z, Ctrl+Shift+Z or Ctrl+Y).
    pub history: history::History,
    /// Whether the command view is switched on but left out this frame for lack of room.
    pub command_hidden: bool,
}

impl App {
    /// The app as eframe creates it: the theme, the state restored from `cc.storage` (unless
    /// `LIGHTLAB_FRESH` is set; benches and `LIGHTLAB_FRESH` runs store nothing either), and the GPU renderer on eframe's wgpu device.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        let fresh = std::env::var_os("LIGHTLAB_FRESH").is_some();
        let restored = if fresh {
            None
        } else {
            cc.storage.and_then(|s| eframe::get_value::<UiState>(s, STORAGE_KEY))
        };
        let first_start = restored.is_none();
        let state = restored.map(UiState::validated).unwrap_or_default();
        let mut app = Self::restored(&cc.egui_ctx, cc.wgpu_render_state.as_ref(), state);
        if first_start {
            // Later starts keep whatever the user chose.
            app.state.samples = app.viewport.default_samples();
        }
        app
    }

    /// The app resuming a saved `state`: as [`App::with_state`], and on the first frame the
    /// lesson that was open is reopened at its step (see [`App::reopen_lesson`]).
    pub fn restored(ctx: &egui::Context, render_state: Option<&egui_wgpu::RenderState>, state: UiState) -> Self {
        let mut app = Self::with_state(ctx, render_state, state);
        app.reopen_on_start = true;
        app
    }

    /// The app with a given state; `render_state` is eframe's wgpu state (the CPU stand-in
    /// draws the screen view without one).
    pub fn with_state(ctx: &egui::Context, render_state: Option<&egui_wgpu::RenderState>, mut state: UiState) -> Self {
        theme::apply(ctx);
        ctx.set_zoom_factor(state.ui_scale);
        let bench = std::env::var("LIGHTLAB_BENCH_FRAMES")
            .ok()
            .and_then(|s| s.parse::<usize>().ok())
            .map(|frames| Bench {
                frames,
                times: Vec::new(),
                last: None,
            });
        // The instruments keep their state; it goes back into `state` when saved.
        let instruments = std::mem::take(&mut state.instruments);
        let mut app = Self {
            applied_scale: state.ui_scale,
            state,
            viewport: Viewport::new(render_state),
            meshes: MeshCache::default(),
            screen_aspect: 1.3,
            world_drag: None,
            world_rect: None,
            cmd_edit: None,
            cmd_hover: None,
            cmd_hover_prev: None,
            cmd_last: None,
            cell_rects: HashMap::new(),
            status: "Ready. F1 or ? shows the keyboard shortcuts.".into(),
            obj_path: String::new(),
            load_errors: None,
            help_open: false,
            lesson: None,
            lesson_path: String::new(),
            presenting: false,
            presentation_panels: false,
            real_window: false,
            ctx: Some(ctx.clone()),
            instruments: instruments::Instruments::with_state(instruments),
            frames: 0,
            show_timings: true,
            persist: std::env::var_os("LIGHTLAB_FRESH").is_none(),
            started: None,
            bench,
            reopen_on_start: false,
            history: Default::default(),
            command_hidden: false,
        };
        if app.bench.is_some() {
            app.persist = false;
        }
        if let Some(n) = std::env::var("LIGHTLAB_BENCH_LIGHTS")
            .ok()
            .and_then(|s| s.parse::<usize>().ok())
        {
            app.state.scene.lights = (0..n.min(crate::scene::MAX_LIGHTS))
                .map(panels::lights::new_light)
                .collect();
        }
        if let Some(e) = &app.viewport.error {
            app.status = e.clone();
        }
        app
    }

    /// Replaces the scene (and what `r` resets to) with `scene`, called `name`.
    pub fn set_scene(&mut self, scene: Scene, name: &str) {
        self.history.checkpoint(&self.state);
        self.state.load_scene(scene, name);
        self.history.checkpoint(&self.state);
        self.cmd_edit = None;
        self.world_drag = None;
    }

    /// Goes back to the scene before the last change (Ctrl+Z); says so on the status line.
    pub fn undo(&mut self) {
        let done = self.history.undo(&mut self.state);
        self.after_history(done, "Undone (Ctrl+Shift+Z or Ctrl+Y redoes)", "Nothing to undo");
    }

    /// Goes forward again after [`App::undo`] (Ctrl+Shift+Z or Ctrl+Y).
    pub fn redo(&mut self) {
        let done = self.history.redo(&mut self.state);
        self.after_history(done, "Redone", "Nothing to redo");
    }

    fn after_history(&mut self, done: bool, yes: &str, no: &str) {
        if done {
            self.cmd_edit = None;
            self.world_drag = None;
        }
        self.status = if done { yes } else { no }.to_string();
    }

    /// Where light `i`'s gizmo was drawn in the world view (last frame's layout).
    pub fn world_gizmo(&self, i: usize) -> Option<egui::Pos2> {
        let proj = views::world::Projector::new(&self.state.world_camera, self.world_rect?);
        proj.project(views::world::handle(self.state.scene.lights.get(i)?))
            .map(|(p, _)| p)
    }

    /// Resets the scene to the one last opened (the default scene at first).
    pub fn reset(&mut self) {
        self.history.checkpoint(&self.state);
        let home = self.state.home_scene.clone();
        self.state.scene = home;
        self.state.selected_light = 0;
        self.history.checkpoint(&self.state);
        self.cmd_edit = None;
        self.status = format!("Reset to {} (Ctrl+Z undoes)", self.state.scene_name);
    }

    fn shortcuts(&mut self, ctx: &egui::Context) {
        let typing = ctx.egui_wants_keyboard_input();
        let editing = ctx.text_edit_focused();
        let in_lesson = self.lesson.is_some();
        let presenting = self.presenting;
        let (mut open, mut save, mut undo, mut redo) = (false, false, false, false);
        let mut pressed = Vec::new();
        ctx.input_mut(|i| {
            open = i.consume_key(Modifiers::COMMAND, Key::O);
            save = i.consume_key(Modifiers::COMMAND, Key::S);
            // A text field keeps its own undo. Shift+Z first: Ctrl+Z alone matches it too.
            if !editing {
                redo = i.consume_key(Modifiers::COMMAND | Modifiers::SHIFT, Key::Z)
                    || i.consume_key(Modifiers::COMMAND, Key::Y);
                undo = !redo && i.consume_key(Modifiers::COMMAND, Key::Z);
            }
            if i.key_pressed(Key::F1) {
                pressed.push(Key::F1);
            }
            if !editing && i.consume_key(Modifiers::NONE, Key::F5) {
                pressed.push(Key::F5);
            }
            if !editing && in_lesson && !i.modifiers.command && !i.modifiers.alt {
                for k in [
                    Key::ArrowRight,
                    Key::PageDown,
                    Key::ArrowLeft,
                    Key::PageUp,
                    Key::Home,
                    Key::End,
                ] {
                    if i.consume_key(Modifiers::NONE, k) {
                        pressed.push(k);
                    }
                }
            }
            if !editing && presenting {
                for k in [Key::Tab, Key::H] {
                    if i.consume_key(Modifiers::NONE, k) {
                        pressed.push(k);
                    }
                }
            }
            if i.key_pressed(Key::Escape) {
                pressed.push(Key::Escape);
            }
            if !typing && !i.modifiers.command && !i.modifiers.alt {
                for k in [
                    Key::Questionmark,
                    Key::R,
                    Key::Num1,
                    Key::Num2,
                    Key::Num3,
                    Key::M,
                    Key::V,
                    Key::T,
                ] {
                    if i.key_pressed(k) {
                        pressed.push(k);
                    }
                }
            }
        });
        if open {
            let p = std::path::PathBuf::from(self.state.scene_path.trim());
            let _ = self.open_scene(&p);
        }
        if save {
            let p = std::path::PathBuf::from(self.state.scene_path.trim());
            let _ = self.save_scene(&p);
        }
        if undo {
            self.undo();
        }
        if redo {
            self.redo();
        }
        for k in pressed {
            match k {
                Key::F1 | Key::Questionmark => self.help_open = !self.help_open,
                Key::Escape => {
                    if self.help_open || self.load_errors.is_some() {
                        self.help_open = false;
                        self.load_errors = None;
                    } else if self.presenting {
                        self.set_presenting(ctx, false);
                    } else if self.lesson.is_some() {
                        self.close_lesson(ctx);
                    }
                }
                Key::F5 => self.set_presenting(ctx, !self.presenting),
                Key::ArrowRight | Key::PageDown => self.lesson_move(StepMove::Next),
                Key::ArrowLeft | Key::PageUp => self.lesson_move(StepMove::Previous),
                Key::Home => self.lesson_move(StepMove::First),
                Key::End => self.lesson_move(StepMove::Last),
                Key::Tab | Key::H => self.presentation_panels = !self.presentation_panels,
                Key::R => self.reset(),
                Key::Num1 => self.toggle_view(0),
                Key::Num2 => self.toggle_view(1),
                Key::Num3 => self.toggle_view(2),
                Key::M => {
                    let m = if self.state.scene.model == Model::OpenGl {
                        Model::Textbook
                    } else {
                        Model::OpenGl
                    };
                    panels::light_model::set_model(&mut self.state.scene, m);
                }
                Key::V => {
                    use crate::scene::Shading;
                    let s = &mut self.state.scene.shading;
                    *s = if *s == Shading::Pixel {
                        Shading::Vertex
                    } else {
                        Shading::Pixel
                    };
                }
                Key::T => {
                    let i = Term::ALL.iter().position(|t| *t == self.state.term).unwrap_or(0);
                    self.state.term = Term::ALL[(i + 1) % Term::ALL.len()];
                }
                _ => {}
            }
        }
    }

    fn toggle_view(&mut self, which: usize) {
        let v = &mut self.state.views;
        let flag = match which {
            0 => &mut v.screen,
            1 => &mut v.world,
            _ => &mut v.command,
        };
        *flag = !*flag;
        if !v.screen && !v.world && !v.command {
            v.screen = true;
        }
    }

    fn top_bar(&mut self, ui: &mut egui::Ui) {
        egui::Panel::top("top-bar").show(ui, |ui| {
            ui.add_space(3.0);
            // Wrapped: at a large UI scale the bar takes a second row rather than losing its end.
            ui.horizontal_wrapped(|ui| {
                ui.label(RichText::new("lightlab").size(21.0).strong().color(theme::ACCENT));
                ui.separator();
                let label = ui.label("Scene");
                let current = self.state.scene_name.clone();
                egui::ComboBox::from_id_salt("scene-combo")
                    .selected_text(current)
                    .width(160.0)
                    .show_ui(ui, |ui| {
                        for (name, text) in SHIPPED {
                            if ui
                                .selectable_label(self.state.scene_name == name, name)
                                .on_hover_text(files::description(text))
                                .clicked()
                            {
                                let _ = self.open_shipped(name);
                            }
                        }
                        if ui
                            .selectable_label(false, "default")
                            .on_hover_text("The built-in default scene")
                            .clicked()
                        {
                            self.set_scene(Scene::default(), "default");
                        }
                    })
                    .response
                    .labelled_by(label.id);
                ui.separator();
                ui.label("Views");
                let v = &mut self.state.views;
                ui.toggle_value(&mut v.screen, "Screen")
                    .on_hover_text("The lit object (key 1)");
                ui.toggle_value(&mut v.world, "World")
                    .on_hover_text("The scene from outside: camera, lights, axes (key 2)");
                ui.toggle_value(&mut v.command, "Command")
                    .on_hover_text("The settings as code; drag the numbers (key 3)");
                ui.toggle_value(&mut self.instruments.state.open, "Instruments")
                    .on_hover_text("Pixel inspector, plots, term views, over-range view and comparison");
                if !v.screen && !v.world && !v.command {
                    v.screen = true;
                }
                ui.separator();
                self.lesson_menu(ui);
                let present = ui
                    .selectable_label(self.presenting, "Present")
                    .on_hover_text("Presentation: full screen, large type (F5)");
                if present.clicked() {
                    let ctx = ui.ctx().clone();
                    self.set_presenting(&ctx, !self.presenting);
                }
                ui.add_space(4.0);
                let s = &mut self.state.scene;
                let mut m = s.model;
                ui.selectable_value(&mut m, Model::Textbook, "Textbook")
                    .on_hover_text("The lecture's model (key m)");
                ui.selectable_value(&mut m, Model::OpenGl, "OpenGL")
                    .on_hover_text("OpenGL 1.x fixed-function lighting (key m)");
                if m != s.model {
                    panels::light_model::set_model(s, m);
                }
                layout::row_end(ui, 210.0, |ui, reversed| self.top_bar_end(ui, reversed));
            });
            ui.add_space(2.0);
        });
    }

    /// The top bar's last items: UI scale, Reset, Help (`reversed` for a right-to-left layout).
    fn top_bar_end(&mut self, ui: &mut egui::Ui, reversed: bool) {
        let mut items: [&TopBarItem; 4] = [
            &|_, ui| {
                ui.label("UI");
            },
            &|app, ui| {
                ui.add(
                    egui::DragValue::new(&mut app.state.ui_scale)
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
                .on_hover_text("UI scale (Ctrl + / Ctrl −): larger for a projector");
            },
            &|app, ui| {
                if ui
                    .button("Reset")
                    .on_hover_text("Back to the scene last opened (key r)")
                    .clicked()
                {
                    app.reset();
                }
            },
            &|app, ui| {
                if ui
                    .button("Help")
                    .on_hover_text("Keyboard shortcuts (F1 or ?)")
                    .clicked()
                {
                    app.help_open = !app.help_open;
                }
            },
        ];
        if reversed {
            items.reverse();
        }
        for item in items {
            item(self, ui);
        }
    }

    fn status_bar(&mut self, ui: &mut egui::Ui) {
        egui::Panel::bottom("status-bar").show(ui, |ui| {
            // The figures on the right first; the status message gets what is left, cut short
            // with … (its whole text on hover) when the window is narrow.
            ui.horizontal(|ui| {
                ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                    let tris = self
                        .meshes
                        .full(&self.state.scene.object)
                        .map(|m| m.triangle_count())
                        .unwrap_or(0);
                    let timing = if self.show_timings {
                        format!(" · render {:.1} ms", self.viewport.last_render_ms)
                    } else {
                        String::new()
                    };
                    ui.label(
                        RichText::new(format!(
                            "{} · {} triangles · {}{timing}",
                            self.viewport.backend_name(),
                            tris,
                            match self.state.scene.lights.len() {
                                1 => "1 light".to_string(),
                                n => format!("{n} lights"),
                            },
                        ))
                        .small()
                        .color(ui.visuals().weak_text_color()),
                    );
                    ui.with_layout(egui::Layout::left_to_right(egui::Align::Center), |ui| {
                        ui.add(egui::Label::new(RichText::new(&self.status).small()).truncate());
                    });
                });
            });
        });
    }

    fn left_panel(&mut self, ui: &mut egui::Ui) {
        egui::Panel::left("controls")
            .resizable(true)
            .default_size(360.0)
            .min_size(300.0)
            .show(ui, |ui| {
                ui.add_space(4.0);
                ui.horizontal_wrapped(|ui| {
                    ui.spacing_mut().item_spacing.x = 3.0;
                    for t in Tab::ALL {
                        ui.selectable_value(&mut self.state.tab, t, RichText::new(t.title()).size(15.0));
                    }
                });
                ui.separator();
                egui::ScrollArea::vertical()
                    .auto_shrink([false, false])
                    .show(ui, |ui| match self.state.tab {
                        Tab::Material => panels::material::show(ui, self),
                        Tab::Lights => panels::lights::show(ui, self),
                        Tab::LightModel => panels::light_model::show(ui, self),
                        Tab::Object => panels::object::show(ui, self),
                        Tab::Files => files::show(ui, self),
                    });
            });
    }

    fn central(&mut self, ui: &mut egui::Ui) -> Option<Scene> {
        let v = self.state.views;
        let graphics = v.screen || v.world;
        // On a narrow window (or a large UI scale, or beside a lesson) the command view would
        // squeeze the screen view to nothing: it then waits until there is room, and the
        // screen view says so. It may never take the graphics below GRAPHICS_MIN_WIDTH.
        let avail = ui.available_rect_before_wrap().width();
        let room = avail - COMMAND_MIN_WIDTH >= GRAPHICS_MIN_WIDTH && (self.lesson.is_none() || avail >= 880.0);
        self.command_hidden = v.command && graphics && !room;
        if self.command_hidden {
            self.cell_rects.clear();
        }
        if v.command && graphics && room {
            egui::Panel::right("command-panel")
                .resizable(true)
                .default_size(470.0)
                .size_range(COMMAND_MIN_WIDTH..=avail - GRAPHICS_MIN_WIDTH)
                .frame(egui::Frame::NONE)
                .show(ui, |ui| {
                    let r = ui.max_rect();
                    self.cell_rects.clear();
                    views::command::show(ui, self, r);
                    ui.allocate_rect(r, egui::Sense::hover());
                });
        }
        let mut drawn = None;
        egui::CentralPanel::no_frame().show(ui, |ui| {
            let gfx = ui.available_rect_before_wrap();
            ui.painter().rect_filled(gfx, 0.0, ui.visuals().panel_fill);
            let gap = 4.0;
            if v.screen && v.world {
                let mid = gfx.center().y;
                views::screen::show(
                    ui,
                    self,
                    Rect::from_min_max(gfx.min, egui::pos2(gfx.max.x, mid - gap * 0.5)),
                );
                views::world::show(
                    ui,
                    self,
                    Rect::from_min_max(egui::pos2(gfx.min.x, mid + gap * 0.5), gfx.max),
                );
            } else if v.screen {
                views::screen::show(ui, self, gfx);
            } else if v.world {
                views::world::show(ui, self, gfx);
            }
            drawn = Some(self.state.scene.clone());
            if v.command && !graphics {
                self.cell_rects.clear();
                views::command::show(ui, self, gfx);
            }
        });
        drawn
    }

    fn error_window(&mut self, ctx: &egui::Context) {
        let Some((file, lines)) = self.load_errors.clone() else {
            return;
        };
        let mut open = true;
        egui::Window::new("Scene not opened")
            .id(egui::Id::unique("lightlab-errors"))
            .open(&mut open)
            .collapsible(false)
            .anchor(egui::Align2::CENTER_TOP, [0.0, 80.0])
            .default_width(640.0)
            .show(ctx, |ui| {
                ui.label(
                    RichText::new(format!(
                        "{file} has errors, so nothing was opened; the current scene is unchanged."
                    ))
                    .strong(),
                );
                ui.add_space(4.0);
                egui::ScrollArea::vertical().max_height(260.0).show(ui, |ui| {
                    for l in &lines {
                        ui.label(
                            RichText::new(l)
                                .monospace()
                                .color(egui::Color32::from_rgb(255, 140, 120)),
                        );
                    }
                });
                ui.add_space(4.0);
                if ui.button("Close").clicked() {
                    self.load_errors = None;
                }
            });
        if !open {
            self.load_errors = None;
        }
    }

    fn bench_step(&mut self, ctx: &egui::Context) {
        let Some(b) = &mut self.bench else { return };
        let now = Instant::now();
        if let Some(last) = b.last {
            b.times.push((now - last).as_secs_f64() * 1e3);
        }
        b.last = Some(now);
        if b.times.len() >= b.frames {
            let mut t = b.times.clone();
            t.sort_by(f64::total_cmp);
            let mean = t.iter().sum::<f64>() / t.len().max(1) as f64;
            let pick = |q: f64| {
                t.get(((t.len() as f64 - 1.0) * q).round() as usize)
                    .copied()
                    .unwrap_or(0.0)
            };
            eprintln!(
                "lightlab bench: {} frames, {} lights, {} — frame time mean {:.2} ms, median {:.2} ms, p95 {:.2} ms (render CPU side {:.2} ms)",
                t.len(),
                self.state.scene.lights.len(),
                self.viewport.backend_name(),
                mean,
                pick(0.5),
                pick(0.95),
                self.viewport.last_render_ms
            );
            self.bench = None;
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            return;
        }
        // Orbit a little so that every frame renders the scene anew.
        views::screen::orbit(&mut self.state.scene.camera, egui::vec2(2.0, 0.0));
        ctx.request_repaint();
    }
}

impl eframe::App for App {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        if self.frames == 0
            && let Some(t0) = self.started
        {
            eprintln!(
                "lightlab: first frame {:.0} ms after start",
                t0.elapsed().as_secs_f64() * 1e3
            );
        }
        if std::mem::take(&mut self.reopen_on_start) {
            self.reopen_lesson();
        }
        self.frames += 1;
        let z = ctx.zoom_factor();
        if (z - self.applied_scale).abs() > 1e-4 {
            self.state.ui_scale = z;
            self.applied_scale = z;
        }
        self.shortcuts(&ctx);
        let drawn = if self.presenting {
            self.presentation(ui)
        } else {
            self.top_bar(ui);
            self.status_bar(ui);
            self.left_panel(ui);
            self.lesson_panel(ui);
            self.central(ui)
        };
        help::show(&ctx, &mut self.help_open);
        instruments::hook(&ctx, self);
        self.error_window(&ctx);
        if (self.state.ui_scale - self.applied_scale).abs() > 1e-4 {
            self.applied_scale = self.state.ui_scale;
            ctx.set_zoom_factor(self.state.ui_scale);
        }
        // An edit made after the views were drawn (command view, windows) shows next frame.
        if drawn.as_ref() != Some(&self.state.scene) {
            ctx.request_repaint();
        }
        self.history.feed(ctx.input(|i| i.time), &self.state);
        self.bench_step(&ctx);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        self.state.lesson = self.lesson_place();
        self.state.instruments = self.instruments.state.clone();
        if self.persist {
            eframe::set_value(storage, STORAGE_KEY, &self.state);
        }
    }
}

/// Opens the explorer window (1280×800, wgpu renderer on eframe's device).
///
/// Environment: `LIGHTLAB_FRESH=1` neither restores nor stores the state; `LIGHTLAB_BENCH_FRAMES=N`
/// renders N frames (orbiting the camera), prints frame-time statistics to stderr and quits;
/// `LIGHTLAB_BENCH_LIGHTS=K` replaces the lights with K point lights.
pub fn run() -> eframe::Result {
    let started = Instant::now();
    let options = eframe::NativeOptions {
        renderer: eframe::Renderer::Wgpu,
        viewport: egui::ViewportBuilder::default()
            .with_title("lightlab — the classic illumination model")
            .with_inner_size([1280.0, 800.0])
            .with_min_inner_size([800.0, 560.0]),
        ..Default::default()
    };
    eframe::run_native(
        "lightlab",
        options,
        Box::new(move |cc| {
            let mut app = App::new(cc);
            app.started = Some(started);
            app.real_window = true;
            Ok(Box::new(app))
        }),
    )
}
