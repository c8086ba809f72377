//! The shell's other half: what each [`Action`] does to the explorer, and the operations
//! tests and shortcuts call by name (each one an action applied).

use std::path::Path;

use super::App;
use super::action::{Action, Loaded, Outcome};
use super::files;
use crate::scene::{Scene, Shading};
use crate::shading::Model;

impl App {
    /// Does what `action` asks. `Err` holds the problems (one per line) of a file, lesson or
    /// export that failed; nothing else changed then but the status line and the error window.
    pub fn apply(&mut self, action: Action) -> Result<(), Vec<String>> {
        let ctx = self.run.ctx.clone();
        if let Some(ctx) = &ctx {
            // The parts drew this frame before the change: draw it once more.
            ctx.request_repaint();
        }
        let ctx = ctx.as_ref();
        let outcome = match action {
            Action::OpenScene(p) => files::open(&p),
            Action::SaveScene(p) => {
                let o = files::save(&self.state.scene, &p);
                if matches!(o, Outcome::Done(_)) {
                    self.state.scene_path = p.display().to_string();
                }
                o
            }
            Action::OpenShipped(name) => files::open_shipped(&name),
            Action::OpenDefault => Outcome::Stepped(Loaded {
                scene: Scene::default(),
                name: super::state::DEFAULT_SCENE_NAME.into(),
                path: None,
                status: None,
            }),
            Action::ExportPng { path, width, height } => files::export_png(
                &mut self.viewport,
                &mut self.meshes,
                &self.state.scene,
                &self.state.draw_options(),
                &path,
                [width, height],
            ),
            Action::ExportWorld(base) => {
                let parts: Vec<_> = self.world.rect.map(|r| ("world".to_string(), r)).into_iter().collect();
                if let Some(ctx) = ctx {
                    self.shots.request(ctx, &base, parts);
                }
                return Ok(());
            }
            Action::Reset => {
                self.reset();
                return Ok(());
            }
            Action::Undo => {
                self.undo();
                return Ok(());
            }
            Action::Redo => {
                self.redo();
                return Ok(());
            }
            Action::UseSetting { scene, samples } => {
                self.history.checkpoint(&self.state);
                self.state.scene = *scene;
                self.history.checkpoint(&self.state);
                self.state.samples = samples;
                return Ok(());
            }
            Action::OpenLesson(p) => self.lesson.open(&p, ctx),
            Action::OpenShippedLesson => self.lesson.open_shipped(ctx),
            Action::CloseLesson => {
                self.close_lesson();
                return Ok(());
            }
            Action::Step(m) => match self.lesson.step_move(m, ctx) {
                Some(o) => o,
                None => return Ok(()),
            },
            Action::Present(on) => {
                self.present(on);
                return Ok(());
            }
            Action::TogglePresentationPanels => {
                self.lesson.panels_shown = !self.lesson.panels_shown;
                return Ok(());
            }
            Action::ToggleHelp => {
                self.overlays.help_open = !self.overlays.help_open;
                return Ok(());
            }
            Action::Escape => {
                if self.overlays.any_open() {
                    self.overlays.close();
                } else if self.lesson.presenting {
                    self.present(false);
                } else if self.lesson.session.is_some() {
                    self.close_lesson();
                }
                return Ok(());
            }
            Action::ToggleView(v) => {
                self.state.views.toggle(v);
                return Ok(());
            }
            Action::SwitchModel => {
                let s = &mut self.state.scene;
                s.set_model(if s.model == Model::OpenGl {
                    Model::Textbook
                } else {
                    Model::OpenGl
                });
                return Ok(());
            }
            Action::SwitchShading => {
                let s = &mut self.state.scene.shading;
                *s = match *s {
                    Shading::Pixel => Shading::Vertex,
                    Shading::Vertex => Shading::Flat,
                    Shading::Flat => Shading::Pixel,
                };
                return Ok(());
            }
            Action::NextTerm => {
                self.state.next_term();
                return Ok(());
            }
            Action::Status(s) => Outcome::Done(s),
        };
        self.take(outcome)
    }

    /// Applies what an operation came to.
    fn take(&mut self, outcome: Outcome) -> Result<(), Vec<String>> {
        match outcome {
            Outcome::Opened(l) => {
                self.overlays.load_errors = None;
                self.show_loaded(l);
            }
            Outcome::Stepped(l) => self.show_loaded(l),
            Outcome::Done(s) => self.status = s,
            Outcome::Failed(s) => {
                self.status = s.clone();
                return Err(vec![s]);
            }
            Outcome::Problems { file, lines, status } => {
                self.overlays.load_errors = Some((file, lines.clone()));
                if let Some(s) = status {
                    self.status = s;
                }
                return Err(lines);
            }
        }
        Ok(())
    }

    fn show_loaded(&mut self, l: Loaded) {
        self.set_scene(l.scene, &l.name);
        if let Some(p) = l.path {
            self.state.scene_path = p;
        }
        if let Some(s) = l.status {
            self.status = s;
        }
    }

    /// Replaces the scene (and what `r` resets to) with `scene`, called `name`: one undo step.
    fn set_scene(&mut self, scene: Scene, name: &str) {
        self.history.checkpoint(&self.state);
        self.state.load_scene(scene, name);
        self.history.checkpoint(&self.state);
        self.command.edit = None;
        self.world.drag = None;
    }

    /// Resets the scene to the one last opened (the default scene at first).
    fn reset(&mut self) {
        self.history.checkpoint(&self.state);
        // In an exercise: its start, whatever scene was opened since.
        self.state.scene = match self.exercise.locks() {
            Some((start, _)) => start.clone(),
            None => self.state.home_scene.clone(),
        };
        self.state.selected_light = 0;
        self.history.checkpoint(&self.state);
        self.command.edit = None;
        self.status = format!("Reset to {} (Ctrl+Z undoes)", self.state.scene_name);
    }

    /// Goes back to the scene before the last change (Ctrl+Z); says so on the status line.
    fn undo(&mut self) {
        let done = self.history.undo(&mut self.state);
        self.after_history(done, "Undone (Ctrl+Shift+Z or Ctrl+Y redoes)", "Nothing to undo");
    }

    /// Goes forward again after [`App::undo`] (Ctrl+Shift+Z or Ctrl+Y).
    fn redo(&mut self) {
        let done = self.history.redo(&mut self.state);
        self.after_history(done, "Redone", "Nothing to redo");
    }

    fn after_history(&mut self, done: bool, yes: &str, no: &str) {
        if done {
            self.command.edit = None;
            self.world.drag = None;
        }
        self.status = if done { yes } else { no }.to_string();
    }

    /// Enters or leaves presentation mode (full screen in a real window).
    fn present(&mut self, on: bool) {
        self.lesson.presenting = on;
        self.lesson.panels_shown = false;
        if self.run.real_window
            && let Some(ctx) = &self.run.ctx
        {
            ctx.send_viewport_cmd(egui::ViewportCommand::Fullscreen(on));
        }
        self.status = if on {
            "Presentation: F5 or Esc leaves, Tab or h shows the panels".into()
        } else {
            "Presentation ended".into()
        };
    }

    /// Closes the lesson (the scene of the step shown stays) and leaves presentation mode.
    fn close_lesson(&mut self) {
        if self.lesson.close() {
            self.status = "Lesson closed".into();
        }
        if self.lesson.presenting {
            self.present(false);
        }
    }

    /// Reopens the lesson of the saved state at its step, keeping the scene as it was saved.
    /// A lesson that can no longer be opened is reported in the status bar; the scene stays.
    pub(super) fn reopen_lesson(&mut self) {
        let Some(place) = self.state.lesson.clone() else { return };
        match self.lesson.reopen(place, self.run.ctx.as_ref()) {
            Ok(s) => self.status = s,
            Err(s) => {
                self.state.lesson = None;
                self.status = s;
            }
        }
    }

    /// Opens the scene file at `path` ([`Action::OpenScene`]).
    pub fn open_scene(&mut self, path: &Path) -> Result<(), Vec<String>> {
        self.apply(Action::OpenScene(path.to_path_buf()))
    }

    /// Loads the shipped scene `name` ([`Action::OpenShipped`]).
    pub fn open_shipped(&mut self, name: &str) -> Result<(), Vec<String>> {
        self.apply(Action::OpenShipped(name.to_string()))
    }

    /// Saves the scene to `path` ([`Action::SaveScene`]).
    pub fn save_scene(&mut self, path: &Path) -> Result<(), Vec<String>> {
        self.apply(Action::SaveScene(path.to_path_buf()))
    }

    /// Renders the screen view's image at `width`×`height` into the PNG at `path`
    /// ([`Action::ExportPng`]).
    pub fn export_png(&mut self, path: &Path, width: u32, height: u32) -> Result<(), Vec<String>> {
        self.apply(Action::ExportPng {
            path: path.to_path_buf(),
            width,
            height,
        })
    }

    /// Opens the lesson at `path` at its first step ([`Action::OpenLesson`]).
    pub fn open_lesson(&mut self, path: &Path) -> Result<(), Vec<String>> {
        self.apply(Action::OpenLesson(path.to_path_buf()))
    }

    /// Opens the first shipped lesson ([`Action::OpenShippedLesson`]).
    pub fn open_shipped_lesson(&mut self) -> Result<(), Vec<String>> {
        self.apply(Action::OpenShippedLesson)
    }

    /// Goes to step `index` (0-based, clamped) of the open lesson.
    pub fn lesson_go(&mut self, index: usize) {
        if let Some(o) = self.lesson.go(index, self.run.ctx.as_ref()) {
            let _ = self.take(o);
        }
    }
}
