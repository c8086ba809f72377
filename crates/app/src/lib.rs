//! The interactive explorer (eframe + egui), in the spirit of Nate Robins' OpenGL
//! lightmaterial / lightposition tutors: a screen view of the lit object, a world view of the
//! scene from outside, a command view whose numbers can be dragged, and panels for the
//! material, the lights, the light model and the object.
//!
//! The explorer is a shell ([`App`]) over parts, each with its own state, drawing from what
//! it is given and returning what it wants changed as an [`Action`] that the shell applies
//! (see `docs/architecture.md`). The screen view is drawn by [`lightlab_render::gpu::Renderer`] on
//! eframe's wgpu device into the renderer's own colour + depth texture, which a paint callback
//! draws straight into egui's render pass ([`view_blit`]). Nothing repaints unless something changed (no continuous repaint).

// Without the `explorer` feature the crate is empty (see its manifest).
#![cfg(feature = "explorer")]

pub mod action;
mod apply;
mod bars;
pub mod exercise_view;
mod files;
mod frame_bench;
mod help;
pub mod history;
pub mod instruments;
mod keys;
mod layout;
pub mod lesson_view;
pub mod locks;
pub mod mesh_overlay;
mod meshes;
pub mod notice;
pub mod occlusion;
pub mod overlays;
pub mod panels;
mod shots;
pub mod state;
pub mod theme;
pub mod ui_paint;
pub mod view_blit;
pub mod viewport;
pub mod views;
pub mod world_camera;

use std::time::Instant;

pub use action::{Action, StepMove};
pub use files::{scenes_dir, shipped, shipped_scenes};
pub use help::SHORTCUTS as HELP_SHORTCUTS;
pub use lesson_view::{LessonSession, LessonView};
pub use state::{LessonPlace, Tab, UiState, Views};

use lightlab_model::scene::Scene;
use meshes::MeshCache;
use viewport::Viewport;

/// The key under which the state is stored between runs.
pub const STORAGE_KEY: &str = "lightlab-state";

/// The explorer: the persistent state, the shared renderer, meshes and undo history, and each
/// part's own state.
pub struct App {
    /// Everything persistent: the scene and the UI settings.
    pub state: UiState,
    /// The screen view's renderer (also used for PNG export).
    pub viewport: Viewport,
    /// Meshes of the object, built once per object.
    meshes: MeshCache,
    /// Undo / redo of the scene (Ctrl+Z, Ctrl+Shift+Z or Ctrl+Y).
    pub history: history::History,
    /// The status line.
    pub status: String,
    /// The teaching instruments (inspector, plots, term views, over-range, compare).
    pub instruments: instruments::Instruments,
    /// The screen view.
    pub screen: views::screen::ScreenView,
    /// The world view.
    pub world: views::world::WorldView,
    /// The command view.
    pub command: views::command::CommandView,
    /// The left panel's tabs.
    pub panels: panels::Panels,
    /// The lesson open, and presentation mode.
    pub lesson: LessonView,
    /// The exercise of the lesson step shown, if it has one.
    pub exercise: exercise_view::ExerciseView,
    /// The help and error windows.
    pub overlays: overlays::Overlays,
    /// The status bar.
    pub status_bar: bars::StatusBar,
    /// What says an edited scene was replaced, with Undo.
    pub notice: notice::Notice,
    /// PNG export of what is on screen (world view, inspector, plots).
    shots: shots::Shots,
    /// How this run goes: frames drawn, the UI scale applied, what is stored.
    pub run: Run,
}

/// How this run of the explorer goes.
pub struct Run {
    /// Frames drawn so far.
    pub frames: u64,
    /// Whether the app runs in a real window (presentation then goes full screen).
    pub real_window: bool,
    /// The egui context (kept to check which characters the fonts can draw).
    ctx: Option<egui::Context>,
    applied_scale: f32,
    /// Whether [`eframe::App::save`] stores the state (off with `LIGHTLAB_FRESH` and benches).
    persist: bool,
    started: Option<Instant>,
    bench: Option<frame_bench::FrameBench>,
    /// Reopen the saved lesson on the first frame (fonts are needed for its title).
    reopen_on_start: bool,
    /// The scene as last saved to a file (replacing it loses nothing).
    saved_scene: Option<Scene>,
    /// How to start, applied on the first frame (see [`App::start`]).
    pub start: Option<StartOptions>,
    /// The user's own folder, where copies of lesson and shipped scenes are saved
    /// ([`files::own_dir`] unless set otherwise).
    pub own_dir: std::path::PathBuf,
}

impl App {
    /// The app as eframe creates it: the theme, the state restored from `cc.storage` (unless
    /// `LIGHTLAB_FRESH` is set; such runs store nothing either), and
    /// the GPU renderer on eframe's wgpu device.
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
    /// lesson that was open is reopened at its step.
    pub fn restored(ctx: &egui::Context, render_state: Option<&egui_wgpu::RenderState>, state: UiState) -> Self {
        let mut app = Self::with_state(ctx, render_state, state);
        app.run.reopen_on_start = true;
        app
    }

    /// The app with a given state; `render_state` is eframe's wgpu state (the CPU stand-in
    /// draws the screen view without one).
    pub fn with_state(ctx: &egui::Context, render_state: Option<&egui_wgpu::RenderState>, mut state: UiState) -> Self {
        theme::apply(ctx);
        ctx.set_zoom_factor(state.ui_scale);
        if let Some(s) = render_state {
            ui_paint::install(ctx, s);
        }
        let viewport = Viewport::new(render_state);
        let status = match &viewport.error {
            Some(e) => e.clone(),
            None => "Ready. F1 or ? shows the keyboard shortcuts.".into(),
        };
        Self {
            // The instruments keep their state; it goes back into `state` when saved.
            instruments: instruments::Instruments::with_state(std::mem::take(&mut state.instruments)),
            run: Run {
                frames: 0,
                real_window: false,
                ctx: Some(ctx.clone()),
                applied_scale: state.ui_scale,
                persist: std::env::var_os("LIGHTLAB_FRESH").is_none(),
                started: None,
                bench: None,
                reopen_on_start: false,
                own_dir: files::own_dir(),
                start: None,
                saved_scene: None,
            },
            state,
            viewport,
            meshes: MeshCache::default(),
            history: Default::default(),
            status,
            screen: Default::default(),
            world: Default::default(),
            command: Default::default(),
            panels: Default::default(),
            lesson: Default::default(),
            exercise: Default::default(),
            overlays: Default::default(),
            status_bar: Default::default(),
            notice: Default::default(),
            shots: Default::default(),
        }
    }

    /// Where light `i`'s gizmo was drawn in the world view (last frame's layout).
    pub fn world_gizmo(&self, i: usize) -> Option<egui::Pos2> {
        self.world.gizmo(&self.state.world_camera, &self.state.scene, i)
    }

    /// Where part `part` of light `i`'s gizmo is in the world view (the last layout): its
    /// position, a spotlight's aim or its cone's rim.
    pub fn world_light_handle(&self, i: usize, part: views::light_handles::LightPart) -> Option<egui::Pos2> {
        self.world
            .light_handle(&self.state.world_camera, &self.state.scene, i, part)
    }

    /// Where light `i`'s attenuation sphere is grabbed in the world view (the last layout), at
    /// the level the Plots tab sets; `None` where it has none.
    pub fn world_falloff_handle(&self, i: usize) -> Option<egui::Pos2> {
        let level = self.instruments.state.falloff.level;
        self.world
            .falloff_handle(&self.state.world_camera, &self.state.scene, i, level)
    }
}

impl eframe::App for App {
    /// The window is cleared to the panels' colour, so that in the real window the panels need
    /// not fill themselves (see [`theme::panels_on_cleared_window`]).
    fn clear_color(&self, _visuals: &egui::Visuals) -> [f32; 4] {
        theme::PANEL.to_normalized_gamma_f32()
    }

    /// One frame, in the order things are drawn.
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        self.frame_start(&ctx);
        let modes = keys::Modes {
            in_lesson: self.lesson.session.is_some(),
            presenting: self.lesson.presenting,
            scene_path: &self.state.scene_path,
        };
        let shortcuts = keys::read(&ctx, modes);
        self.apply_all(shortcuts);
        let drawn = if self.lesson.presenting && !self.lesson.panels_shown {
            // Presentation without the panels: the lesson in large type beside the screen view,
            // and the instrument chosen for it beside the object.
            self.lesson_panel(ui);
            self.instruments_panel(ui, true);
            self.central(ui, true, None)
        } else {
            self.panels_and_views(ui)
        };
        let undo = self.notice.show(&ctx, &self.state.scene);
        self.apply_all(undo);
        self.overlays.help(&ctx);
        self.instruments_pop_out(&ctx);
        self.overlays.errors(&ctx);
        self.frame_end(&ctx, drawn);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        self.state.lesson = self.lesson.place();
        self.state.instruments = self.instruments.state.clone();
        if self.run.persist {
            eframe::set_value(storage, STORAGE_KEY, &self.state);
        }
    }
}

/// The frame's steps, in the order `ui` above takes them.
impl App {
    /// The first frame's chores and the UI scale: a zoom made with Ctrl + / − is kept.
    fn frame_start(&mut self, ctx: &egui::Context) {
        if self.run.frames == 0
            && let Some(t0) = self.run.started
        {
            eprintln!(
                "lightlab: first frame {:.0} ms after start",
                t0.elapsed().as_secs_f64() * 1e3
            );
        }
        if let Some(s) = self.shots.take_status() {
            self.status = s;
        }
        if let Some(start) = self.run.start.take() {
            // A lesson named on the command line wins over the one open last time.
            if start.lesson.is_some() {
                self.run.reopen_on_start = false;
            }
            if let Err(lines) = self.start(&start) {
                self.status = lines.first().cloned().unwrap_or_default();
            }
        }
        if std::mem::take(&mut self.run.reopen_on_start) {
            self.reopen_lesson();
            self.state.lesson = self.lesson.place();
        }
        self.run.frames += 1;
        self.lesson.text_rect = None;
        self.lesson.more_below = false;
        let z = ctx.zoom_factor();
        if (z - self.run.applied_scale).abs() > 1e-4 {
            self.state.ui_scale = z;
            self.run.applied_scale = z;
        }
    }

    /// The top bar, the status bar, the controls and the lesson panel, then the central views;
    /// returns the scene as the views drew it.
    fn panels_and_views(&mut self, ui: &mut egui::Ui) -> Scene {
        let actions = bars::top_bar(
            ui,
            &mut self.state,
            &mut self.instruments.state.open,
            &mut self.lesson,
            self.command.hidden_hint.as_deref(),
        );
        self.apply_all(actions);
        let figures = bars::Figures {
            backend: self.viewport.backend_name(),
            triangles: self
                .meshes
                .full(&self.state.scene.object)
                .map(|m| m.triangle_count())
                .unwrap_or(0),
            lights: self.state.scene.lights.len(),
            render_ms: self.viewport.last_render_ms,
        };
        self.status_bar.show(ui, &self.status, figures);
        let counts = self.viewport.sample_counts();
        // The lesson takes the left column's first tab, so that the screen view, the command
        // view and the step's text are on screen together; in presentation it has a panel
        // of its own in large type.
        let (lesson, exercise) = (&mut self.lesson, &mut self.exercise);
        let in_column = lesson.session.is_some() && !lesson.presenting;
        let mut tab = |ui: &mut egui::Ui, scene: &Scene| {
            lesson.contents(ui, &mut |ui, scale, part, next| {
                exercise.show(ui, scene, scale, part, next)
            })
        };
        let lesson_tab: Option<panels::LessonTab<'_>> = if in_column { Some(&mut tab) } else { None };
        let (action, controls_width) = self.panels.show(ui, &mut self.state, &counts, &self.status, lesson_tab);
        self.apply_all(action);
        if self.lesson.presenting {
            self.lesson_panel(ui);
        }
        self.instruments_panel(ui, false);
        self.central(ui, false, Some(controls_width))
    }

    /// Presentation mode's lesson panel, beside the screen view.
    fn lesson_panel(&mut self, ui: &mut egui::Ui) {
        let (exercise, scene) = (&mut self.exercise, &self.state.scene);
        let action = self.lesson.presentation_panel(ui, &mut |ui, scale, part, next| {
            exercise.show(ui, scene, scale, part, next)
        });
        self.apply_all(action);
    }

    /// The central views (see [`views::Central`]); `controls_width` is the left column's
    /// width when it is shown. Returns the scene as the views drew it.
    fn central(&mut self, ui: &mut egui::Ui, presenting: bool, controls_width: Option<f32>) -> Scene {
        self.command.scene_name.clone_from(&self.state.scene_name);
        let central = views::Central {
            state: &mut self.state,
            viewport: &mut self.viewport,
            meshes: &mut self.meshes,
            instruments: &mut self.instruments,
            screen: &mut self.screen,
            world: &mut self.world,
            command: &mut self.command,
            controls_width,
        };
        let in_lesson = self.lesson.session.is_some();
        let (drawn, actions) = if presenting {
            central.presentation(ui, in_lesson)
        } else {
            central.show(ui)
        };
        self.apply_all(actions);
        drawn
    }

    /// The instruments' dock (or, `presenting`, their panel beside the object), which takes
    /// its room from the views; the term strip sets the screen view's term.
    fn instruments_panel(&mut self, ui: &mut egui::Ui, presenting: bool) {
        let mesh = self.meshes.full(&self.state.scene.object).ok();
        let inputs = instruments::Inputs {
            scene: &self.state.scene,
            mesh: mesh.as_deref(),
            encoding: self.state.encoding,
        };
        let term = &mut self.state.term;
        let changed = if presenting {
            self.instruments.presentation_panel(ui, inputs, term, 0.5)
        } else {
            self.instruments.dock(ui, inputs, term)
        };
        if changed {
            ui.ctx().request_repaint();
        }
        self.instruments_export(ui.ctx());
    }

    /// The instruments popped out into a window of their own (when so placed).
    fn instruments_pop_out(&mut self, ctx: &egui::Context) {
        let mesh = self.meshes.full(&self.state.scene.object).ok();
        let inputs = instruments::Inputs {
            scene: &self.state.scene,
            mesh: mesh.as_deref(),
            encoding: self.state.encoding,
        };
        if self.instruments.pop_out(ctx, inputs, &mut self.state.term) {
            ctx.request_repaint();
        }
        self.instruments_export(ctx);
    }

    /// The instrument's Export PNG: this frame's inspector or plots, cut out of the window.
    fn instruments_export(&mut self, ctx: &egui::Context) {
        if self.instruments.take_export_request() {
            let base = std::path::PathBuf::from(self.state.export_path.trim());
            self.shots.request(ctx, &base, self.instruments.shot_parts().to_vec());
        }
    }

    /// The frame's end: a UI scale set in the top bar, a repaint when the scene changed after
    /// the views drew it, the undo history, and the frame bench.
    fn frame_end(&mut self, ctx: &egui::Context, drawn: Scene) {
        if (self.state.ui_scale - self.run.applied_scale).abs() > 1e-4 {
            self.run.applied_scale = self.state.ui_scale;
            ctx.set_zoom_factor(self.state.ui_scale);
        }
        // An edit made after the views were drawn (command view, windows) shows next frame.
        if drawn != self.state.scene {
            ctx.request_repaint();
        }
        self.history.feed(ctx.input(|i| i.time), &self.state);
        if let Some(b) = &mut self.run.bench {
            let about = frame_bench::About {
                lights: self.state.scene.lights.len(),
                backend: self.viewport.backend_name(),
                render_ms: self.viewport.last_render_ms,
            };
            if b.step(ctx, &mut self.state.scene.camera, about) {
                self.run.bench = None;
            }
        }
    }

    /// Applies each of `actions` in turn, then the exercise's locks (every part's edits of
    /// the scene have been made by the time its actions are applied).
    fn apply_all(&mut self, actions: impl IntoIterator<Item = Action>) {
        for a in actions {
            let _ = self.apply(a);
        }
        self.enforce_locks();
    }

    /// Follows the lesson step into the exercise part, and puts back any field the exercise
    /// locks that something changed (a widget, a shortcut, the world view's gizmo, undo, an
    /// opened file): the one place locks are enforced, whatever made the change. The panels
    /// are told which fields are free, to show the others disabled. The scene is remembered as
    /// the exercise's attempt, and an exercise entered at its start resumes its attempt.
    fn enforce_locks(&mut self) {
        let step = self
            .lesson
            .session
            .as_ref()
            .and_then(|s| Some((s.lesson.file.as_path(), s.index, s.step()?)));
        let started = self.exercise.sync(step);
        if self.exercise.solved()
            && let Some(s) = &self.lesson.session
        {
            self.lesson.solved.insert(s.index);
        }
        self.panels.locks = locks::Locks::new(self.exercise.free_fields());
        self.command.locks = self.panels.locks.clone();
        let (Some((start, free)), Some((lesson, index))) = (self.exercise.locks(), self.exercise.key()) else {
            return;
        };
        // Coming back to an exercise at its start resumes the attempt made there before.
        if started
            && self.state.scene == *start
            && let Some(attempt) = self.state.attempt(&lesson, index)
        {
            self.state.scene = lightlab_model::fields::with_locks(start, attempt, free);
        }
        let locked = lightlab_model::fields::locked_changes(start, &self.state.scene, free);
        if !locked.is_empty() {
            self.state.scene = lightlab_model::fields::with_locks(start, &self.state.scene, free);
        }
        self.state.remember_attempt(&lesson, index);
        if locked.is_empty() {
            return;
        }
        let names: Vec<String> = locked.iter().map(|p| p.to_string()).collect();
        let free: Vec<String> = free.iter().map(|p| p.to_string()).collect();
        self.status = format!(
            "{} is locked in this exercise (you may change {})",
            names.join(", "),
            free.join(", ")
        );
    }
}

/// lightlab's icon, 256×256 px: the lit sphere of `assets/icon/icon.toml` as the f64 CPU
/// renderer draws it (`scripts/make-icons.sh`), compiled into the binary.
pub const ICON_PNG: &[u8] = include_bytes!("../../../assets/icon/hicolor/256x256/apps/lightlab.png");

/// The window icon: [`ICON_PNG`] decoded to RGBA. Should the PNG not decode, an empty icon, which
/// leaves the window with the platform's default icon.
pub fn window_icon() -> egui::IconData {
    match image::load_from_memory_with_format(ICON_PNG, image::ImageFormat::Png) {
        Ok(img) => {
            let rgba = img.into_rgba8();
            egui::IconData {
                width: rgba.width(),
                height: rgba.height(),
                rgba: rgba.into_raw(),
            }
        }
        Err(_) => egui::IconData::default(),
    }
}

/// How the explorer starts (`lightlab --lesson DIR --step N --present`).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct StartOptions {
    /// The lesson to open: its folder or its `lesson.toml`.
    pub lesson: Option<std::path::PathBuf>,
    /// The step to show, 0-based (the first when `None`); must be one of the lesson's.
    pub step: Option<usize>,
    /// Start in presentation mode (full screen in a real window, large type).
    pub present: bool,
}

impl App {
    /// Applies the start-up `options`: opens the lesson at the step, then presentation mode.
    /// `Err` holds the problems (one per line; a step out of range names the lesson's); the
    /// explorer then starts as it would without them.
    pub fn start(&mut self, options: &StartOptions) -> Result<(), Vec<String>> {
        if let Some(path) = &options.lesson {
            self.open_lesson(path)?;
            if let Some(step) = options.step {
                let len = self.lesson.session.as_ref().map_or(0, |s| s.lesson.len());
                if step >= len {
                    return Err(vec![format!(
                        "{}: there is no step {}; the lesson has steps 1 to {len}",
                        path.display(),
                        step + 1
                    )]);
                }
                self.lesson_go(step);
                self.state.lesson = self.lesson.place();
            }
        }
        if options.present {
            self.apply_all([Action::Present(true)]);
        }
        Ok(())
    }
}

/// Opens the explorer window (1280×800, wgpu renderer on eframe's device).
///
/// Environment: `LIGHTLAB_FRESH=1` neither restores nor stores the state; `LIGHTLAB_BENCH_FRAMES=N`
/// renders N frames (orbiting the camera), prints frame-time statistics to stderr and quits;
/// `LIGHTLAB_BENCH_LIGHTS=K` replaces the lights with K point lights; `LIGHTLAB_BENCH_VIEWS` (e.g.
/// `screen,world`) shows only those views, `LIGHTLAB_BENCH_INSTRUMENTS=Terms` (a tab's title)
/// opens the instruments on that tab, and `LIGHTLAB_BENCH_STILL=1` keeps the camera still,
/// so that the frame can be taken apart. These are read here, by [`frame_bench::configure`],
/// not by the app's constructors.
/// `options` say what it starts on (a lesson, its step, presentation mode).
pub fn run(start: StartOptions) -> eframe::Result {
    let started = Instant::now();
    let options = eframe::NativeOptions {
        renderer: eframe::Renderer::Wgpu,
        viewport: egui::ViewportBuilder::default()
            .with_title("lightlab — the classic illumination model")
            .with_inner_size([1280.0, 800.0])
            .with_min_inner_size([800.0, 560.0])
            .with_icon(window_icon()),
        // The screen view shows the renderer's own 8-bit values (what `lightlab render` stores
        // in a PNG and the instruments quote), not values dithered by ±½ step.
        dithering: false,
        // One sample and no depth buffer in egui's pass: the screen view's blit pipeline
        // (`view_blit::BlitResources`) is built for exactly that pass.
        multisampling: 0,
        depth_buffer: 0,
        ..Default::default()
    };
    eframe::run_native(
        "lightlab",
        options,
        Box::new(move |cc| {
            let mut app = App::new(cc);
            app.run.bench = frame_bench::configure(&mut app.state, &mut app.instruments.state);
            if app.run.bench.is_some() {
                app.run.persist = false;
            }
            app.run.start = Some(start);
            app.run.started = Some(started);
            app.run.real_window = true;
            // eframe clears the window to `clear_color` (the panels' colour) every frame.
            theme::panels_on_cleared_window(&cc.egui_ctx);
            Ok(Box::new(app))
        }),
    )
}
