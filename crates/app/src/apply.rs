//! The shell's other half: what each [`Action`] does to the explorer, and the operations
//! tests and shortcuts call by name (each one an action applied).

use std::path::Path;

use super::App;
use super::action::{Action, Loaded, Outcome};
use super::files;
use lightlab_model::scene::{Scene, Shading};
use lightlab_model::shading::Model;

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
                let lesson_dir = self.lesson_dir();
                if let Some(why) = files::read_only_reason(&p, lesson_dir.as_deref()) {
                    self.save_own_copy(&p, &why);
                    return Ok(());
                }
                if p.starts_with(&self.run.own_dir)
                    && let Some(dir) = p.parent()
                {
                    // The user's own folder is made on the first save into it.
                    let _ = std::fs::create_dir_all(dir);
                }
                let o = files::save(&self.state.scene, &p);
                if matches!(o, Outcome::Done(_)) {
                    self.state.scene_path = p.display().to_string();
                    self.run.saved_scene = Some(self.state.scene.clone());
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
            Action::OpenLesson(p) => {
                let o = self.lesson.open(&p, ctx);
                self.lesson_opened(&o);
                o
            }
            Action::OpenShippedLesson => {
                let o = self.lesson.open_shipped(ctx);
                self.lesson_opened(&o);
                o
            }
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
            Action::AddLight => {
                self.add_light();
                return Ok(());
            }
            Action::Status(s) => Outcome::Done(s),
            Action::HandIn { student } => match self.hand_in_to(&student) {
                Some(o) => o,
                None => return Ok(()),
            },
        };
        let r = self.take(outcome);
        self.state.lesson = self.lesson.place();
        r
    }

    /// Adds a white point light where the world view shows it, clear of the camera (its last
    /// layout; a view of 600×380 points while it is hidden), and selects it; not beyond
    /// [`super::panels::lights::MAX_UI_LIGHTS`].
    fn add_light(&mut self) {
        let n = self.state.scene.lights.len();
        if n >= super::panels::lights::MAX_UI_LIGHTS {
            return;
        }
        let rect = self
            .world
            .rect
            .unwrap_or_else(|| egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(600.0, 380.0)));
        let proj = super::world_camera::Projector::new(&self.state.world_camera, rect);
        let position = super::views::light_handles::new_light_position(&self.state.scene, &proj);
        self.state.scene.lights.push(lightlab_model::shading::Light::white(
            lightlab_model::shading::LightKind::Point {
                position,
                attenuation: lightlab_model::shading::Attenuation::default(),
            },
        ));
        self.state.selected_light = n;
    }

    /// A lesson that opened shows its step in the left column's Step tab.
    fn lesson_opened(&mut self, o: &Outcome) {
        if matches!(o, Outcome::Opened(_) | Outcome::Done(_)) && self.lesson.session.is_some() {
            self.state.tab = super::Tab::Lesson;
        }
    }

    /// Whether the scene holds work that replacing it would lose: changed since it was
    /// opened, and not saved as it is.
    fn edited(&self) -> bool {
        self.state.scene != self.state.home_scene && self.run.saved_scene.as_ref() != Some(&self.state.scene)
    }

    /// The open lesson's folder.
    fn lesson_dir(&self) -> Option<std::path::PathBuf> {
        let s = self.lesson.session.as_ref()?;
        s.lesson.file.parent().map(Path::to_path_buf)
    }

    /// Save on a file that is not the user's (`why` says whose): nothing is written there.
    /// In a real window the system's Save as… dialog opens in the user's own folder
    /// ([`files::own_dir`]); elsewhere, or where no dialog service runs, the files tab's path
    /// becomes the user's own copy and the status line says how to save it.
    fn save_own_copy(&mut self, p: &Path, why: &str) {
        let lesson = self
            .lesson
            .session
            .as_ref()
            .and_then(|s| s.lesson.file.parent()?.file_name())
            .map(|n| n.to_string_lossy().into_owned());
        let copy = files::own_copy(&self.run.own_dir, p, lesson.as_deref());
        self.state.scene_path = copy.display().to_string();
        if self.run.real_window {
            if let Some(dir) = copy.parent() {
                let _ = std::fs::create_dir_all(dir);
            }
            let mut d = rfd::FileDialog::new()
                .add_filter("lightlab scene", &["toml"])
                .set_title("Save your copy of the scene");
            if let Some(dir) = copy.parent() {
                d = d.set_directory(dir);
            }
            if let Some(name) = copy.file_name() {
                d = d.set_file_name(name.to_string_lossy());
            }
            if let Some(to) = d.save_file() {
                // The dialog may be steered back into the lesson: that is refused the same way.
                let _ = self.apply(Action::SaveScene(to));
                return;
            }
        }
        self.status = format!(
            "Not saved: {why}. Save again to keep your copy in {}, or use Save as…",
            copy.display()
        );
    }

    /// Hand in: the submission's header for the step shown, and where it goes (the Save
    /// dialog in a real window, else the user's own folder). `None` when the dialog was
    /// cancelled.
    fn hand_in_to(&mut self, student: &str) -> Option<Outcome> {
        let Some(s) = self.lesson.session.as_ref() else {
            return Some(Outcome::Failed("Hand in works in a lesson's exercise step".into()));
        };
        let Some(step) = s.lesson.step(s.index).filter(|st| st.exercise.is_some()) else {
            return Some(Outcome::Failed(
                "Hand in works in an exercise step; this step has no exercise".into(),
            ));
        };
        let header = lightlab_teach::grade::submission::Header {
            lesson: s.lesson.title.clone(),
            fingerprint: s.lesson.fingerprint.clone(),
            step: s.index as u32 + 1,
            student: Some(student.trim().to_string()).filter(|n| !n.is_empty()),
            lightlab: lightlab_teach::grade::submission::VERSION.to_string(),
        };
        let folder = s
            .lesson
            .file
            .parent()
            .and_then(|d| d.file_name())
            .map(|n| n.to_string_lossy().into_owned());
        let mut to = files::hand_in_path(&self.run.own_dir, folder.as_deref(), s.index, &step.title, student);
        let lesson_dir = self.lesson_dir();
        if self.run.real_window {
            let mut d = rfd::FileDialog::new()
                .add_filter("lightlab submission", &["toml"])
                .set_title("Hand in: save your submission");
            if let Some(dir) = to.parent() {
                let _ = std::fs::create_dir_all(dir);
                d = d.set_directory(dir);
            }
            if let Some(name) = to.file_name() {
                d = d.set_file_name(name.to_string_lossy());
            }
            to = d.save_file()?;
        } else if let Some(dir) = to.parent() {
            let _ = std::fs::create_dir_all(dir);
        }
        if let Some(why) = files::read_only_reason(&to, lesson_dir.as_deref()) {
            return Some(Outcome::Failed(format!(
                "Not handed in: {why}; save the submission in a folder of your own"
            )));
        }
        Some(files::hand_in(&self.state.scene, &header, &to))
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

    /// Replaces the scene (and what `r` resets to) with `scene`, called `name`: one undo step,
    /// the lesson and step shown with it. An edited scene replaced so is announced, with Undo
    /// (see [`super::notice`]).
    fn set_scene(&mut self, scene: Scene, name: &str) {
        let edited = self.edited() && self.state.scene != scene;
        // The lesson and step shown before (the lesson part has already moved on).
        let before = self.state.lesson.clone();
        self.history.checkpoint(&self.state);
        self.state.load_scene(scene, name);
        self.state.lesson = self.lesson.place();
        self.history.checkpoint(&self.state);
        self.command.edit = None;
        self.world.drag = None;
        if edited {
            let what = match self.lesson.session.as_ref() {
                Some(s) if self.state.lesson != before => {
                    format!("Step {} of \"{}\" is shown", s.index + 1, s.lesson.title)
                }
                _ => format!("Opened {name}"),
            };
            self.notice.replaced(what, self.state.scene.clone());
        }
    }

    /// Resets the scene to the one last opened (the default scene at first).
    fn reset(&mut self) {
        let edited = self.edited();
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
        if self.history.can_undo(&self.state) && edited {
            let what = format!("Reset to {}", self.state.scene_name);
            self.notice.replaced(what, self.state.scene.clone());
        }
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
        self.status = if done { yes } else { no }.to_string();
        if done {
            self.command.edit = None;
            self.world.drag = None;
            self.notice.replaced = None;
            self.follow_history_lesson();
        }
    }

    /// After undo or redo: the lesson and step shown become those of the restored point
    /// (`state.lesson`), the scene left as restored.
    fn follow_history_lesson(&mut self) {
        let want = self.state.lesson.clone();
        if want == self.lesson.place() {
            return;
        }
        match want {
            None => {
                self.lesson.close();
                if self.lesson.presenting {
                    self.present(false);
                }
                self.status = "Undone: the lesson is closed, as it was".into();
            }
            Some(place) => {
                let same = self.lesson.session.as_mut().filter(|s| s.path == place.path);
                if let Some(s) = same {
                    s.index = place.step.min(s.lesson.len().saturating_sub(1));
                    self.status = format!("Back at step {} with its scene as it was", s.index + 1);
                } else {
                    match self.lesson.reopen(place, self.run.ctx.as_ref()) {
                        Ok(s) => self.status = s,
                        Err(s) => {
                            self.lesson.close();
                            self.status = s;
                        }
                    }
                }
            }
        }
        self.state.lesson = self.lesson.place();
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
            Ok(s) => {
                self.status = s;
                self.state.tab = super::Tab::Lesson;
            }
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
