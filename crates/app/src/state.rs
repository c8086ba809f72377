//! The explorer's persistent state: the scene being edited plus the UI settings, restored on
//! the next start.

use serde::{Deserialize, Serialize};

use lightlab_model::scene::{Camera, Scene};
use lightlab_model::shading::Term;
use lightlab_render::output::Encoding;

use super::action::View;
pub use super::world_camera::WorldCamera;

/// The left panel's tabs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Tab {
    /// ka, kd, ks, ke, ns and the presets.
    #[default]
    Material,
    /// The light list and the selected light.
    Lights,
    /// Ia, local viewer, two-sided, model, shading.
    LightModel,
    /// Shape, detail, OBJ models.
    Object,
    /// Open, save, export.
    Files,
    /// The open lesson's step: its text, exercise and step buttons (the tab "Step", offered
    /// while a lesson is open, and chosen when one opens).
    Lesson,
}

impl Tab {
    /// Every tab in display order.
    pub const ALL: [Tab; 5] = [Tab::Material, Tab::Lights, Tab::LightModel, Tab::Object, Tab::Files];

    /// The tab's title.
    pub fn title(self) -> &'static str {
        match self {
            Tab::Material => "Material",
            Tab::Lights => "Lights",
            Tab::LightModel => "Light model",
            Tab::Object => "Object",
            Tab::Files => "Files",
            Tab::Lesson => "Step",
        }
    }
}

/// Which views the central area shows side by side.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Views {
    /// The lit object as the scene camera sees it.
    pub screen: bool,
    /// The scene from outside: object, camera, lights, axes.
    pub world: bool,
    /// The settings as code / as the lecture's equation.
    pub command: bool,
}

impl Views {
    /// Shows or hides `view`; one view always stays (the screen view when all would go).
    pub fn toggle(&mut self, view: View) {
        let flag = match view {
            View::Screen => &mut self.screen,
            View::World => &mut self.world,
            View::Command => &mut self.command,
        };
        *flag = !*flag;
        if !self.screen && !self.world && !self.command {
            self.screen = true;
        }
    }
}

impl Default for Views {
    fn default() -> Self {
        Self {
            screen: true,
            world: true,
            command: true,
        }
    }
}

/// The widths of the side panels as the user set them by dragging their edges (outer
/// widths, points; `None` until set): kept across presentation mode, UI scale changes and
/// restarts. Each is shown narrower only while the window has no room for it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Widths {
    /// The left column: the controls' tabs and the lesson.
    pub controls: Option<f32>,
    /// The command view beside the graphics.
    pub command: Option<f32>,
}

impl Widths {
    /// Widths a stored state may hold: finite, 100 to 4000 points (others are forgotten).
    pub fn validated(self) -> Self {
        let ok = |w: Option<f32>| w.filter(|w| w.is_finite() && (100.0..=4000.0).contains(w));
        Self {
            controls: ok(self.controls),
            command: ok(self.command),
        }
    }
}

/// Where the open lesson was: what the explorer reopens on the next run.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct LessonPlace {
    /// The lesson folder (or its `lesson.toml`), as opened.
    pub path: String,
    /// The step shown, 0-based.
    pub step: usize,
}

/// Everything the explorer remembers between runs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct UiState {
    /// The scene being edited.
    pub scene: Scene,
    /// The camera a double-click in the screen view returns to (the loaded scene's).
    pub home_camera: Camera,
    /// The scene `r` resets to: the one last opened (the default scene at first).
    pub home_scene: Scene,
    /// The left panel's open tab.
    pub tab: Tab,
    /// The central views shown.
    pub views: Views,
    /// Which term of the model the screen view shows.
    pub term: Term,
    /// How intensities become pixels.
    pub encoding: Encoding,
    /// UI zoom factor (1 = 100 %).
    pub ui_scale: f32,
    /// Resolution of the screen view's image relative to the display (1 = one rendered pixel
    /// per screen pixel; less is faster on a software GPU).
    pub render_scale: f32,
    /// Multisample anti-aliasing of the screen view and of exported PNGs: samples per pixel,
    /// 1 (off) or a count the GPU offers (4 everywhere); smooths the silhouette only.
    pub samples: u32,
    /// The world view's camera.
    pub world_camera: WorldCamera,
    /// The light shown in the lights panel.
    pub selected_light: usize,
    /// The scene file path typed in the files panel.
    pub scene_path: String,
    /// The PNG path typed in the files panel.
    pub export_path: String,
    /// The exported image's size, pixels.
    pub export_size: [u32; 2],
    /// The name of the shipped scene or preset last loaded, shown in the title bar.
    pub scene_name: String,
    /// The lesson open and its step (kept up to date by the shell; what a restart reopens).
    pub lesson: Option<LessonPlace>,
    /// The instruments as they were left: open or not, the tab, the pinned point, the term
    /// views', over-range and comparison settings (its saved snapshot included).
    pub instruments: super::instruments::InstrumentsState,
    /// The student's scene in each exercise worked on, so that leaving a step and coming
    /// back (or quitting and starting again) resumes it.
    pub attempts: Vec<Attempt>,
    /// The screen view's wireframe and vertex-normal overlays.
    pub overlay: super::mesh_overlay::MeshOverlay,
    /// The side panels' widths as the user set them.
    pub widths: Widths,
}

/// Where a student got to in one exercise.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Attempt {
    /// The lesson file (`lesson.toml`), as loaded.
    pub lesson: String,
    /// The exercise's step, 0-based.
    pub step: usize,
    /// The student's scene.
    pub scene: Scene,
}

/// The name of the built-in default scene (the scene list's "default").
pub const DEFAULT_SCENE_NAME: &str = "default";

/// Most attempts remembered (the oldest go first).
pub const MAX_ATTEMPTS: usize = 64;

impl UiState {
    /// The attempt at step `step` of the lesson file `lesson`, if there is one.
    pub fn attempt(&self, lesson: &str, step: usize) -> Option<&Scene> {
        self.attempts
            .iter()
            .find(|a| a.lesson == lesson && a.step == step)
            .map(|a| &a.scene)
    }

    /// Remembers the scene as the attempt at step `step` of `lesson` (the latest last).
    pub fn remember_attempt(&mut self, lesson: &str, step: usize) {
        if self.attempt(lesson, step) == Some(&self.scene) {
            return;
        }
        self.attempts.retain(|a| !(a.lesson == lesson && a.step == step));
        self.attempts.push(Attempt {
            lesson: lesson.to_string(),
            step,
            scene: self.scene.clone(),
        });
        if self.attempts.len() > MAX_ATTEMPTS {
            self.attempts.remove(0);
        }
    }
}

impl Default for UiState {
    fn default() -> Self {
        let scene = Scene::default();
        Self {
            home_camera: scene.camera,
            home_scene: scene.clone(),
            scene,
            tab: Tab::default(),
            views: Views::default(),
            term: Term::Full,
            encoding: Encoding::Linear,
            ui_scale: 1.0,
            render_scale: 1.0,
            samples: 1,
            world_camera: WorldCamera::default(),
            selected_light: 0,
            scene_path: "scene.toml".into(),
            export_path: "lightlab.png".into(),
            export_size: [1024, 1024],
            scene_name: DEFAULT_SCENE_NAME.into(),
            lesson: None,
            instruments: Default::default(),
            attempts: Vec::new(),
            overlay: Default::default(),
            widths: Widths::default(),
        }
    }
}

impl UiState {
    /// How the screen view and exported PNGs are drawn: the chosen term, encoding and
    /// multisampling, with the pipeline specialised to the scene.
    pub fn draw_options(&self) -> lightlab_render::gpu::DrawOptions {
        lightlab_render::gpu::DrawOptions {
            term: self.term,
            encoding: self.encoding,
            specialised: true,
            samples: self.samples,
        }
    }

    /// Shows the next term of the model in the screen view (key t), after the last the first.
    pub fn next_term(&mut self) {
        let i = Term::ALL.iter().position(|t| *t == self.term).unwrap_or(0);
        self.term = Term::ALL[(i + 1) % Term::ALL.len()];
    }

    /// The state with `scene` loaded: its camera becomes the home camera.
    pub fn load_scene(&mut self, scene: Scene, name: &str) {
        self.home_camera = scene.camera;
        self.home_scene = scene.clone();
        self.scene = scene;
        self.selected_light = 0;
        self.scene_name = name.to_string();
    }

    /// Checks a restored state: the scene must survive a round trip through the scene-file
    /// format (so every value is in range); otherwise the default scene is used.
    pub fn validated(mut self) -> Self {
        match round_trip(&self.scene) {
            Some(s) => self.scene = s,
            None => {
                self.scene = Scene::default();
                self.home_camera = self.scene.camera;
            }
        }
        self.home_scene = round_trip(&self.home_scene).unwrap_or_default();
        self.instruments = self.instruments.validated(round_trip);
        // Only attempts a scene file could hold survive a restart.
        self.attempts = std::mem::take(&mut self.attempts)
            .into_iter()
            .filter_map(|a| {
                Some(Attempt {
                    scene: round_trip(&a.scene)?,
                    ..a
                })
            })
            .collect();
        if !lightlab_model::fields::camera_valid(&self.home_camera) {
            self.home_camera = self.scene.camera;
        }
        if !(0.25..=1.0).contains(&self.render_scale) {
            self.render_scale = 1.0;
        }
        if ![1, 2, 4, 8, 16].contains(&self.samples) {
            self.samples = 1;
        }
        if !(0.5..=3.0).contains(&self.ui_scale) {
            self.ui_scale = 1.0;
        }
        self.export_size = self.export_size.map(|v| v.clamp(16, 8192));
        self.widths = self.widths.validated();
        self
    }
}

/// `scene` written as a scene file and read back: None when the file would not load (a value
/// out of range), so a restored state only ever holds scenes a file could.
fn round_trip(scene: &Scene) -> Option<Scene> {
    let text = lightlab_model::scene::to_toml(scene, None);
    let mut s = lightlab_model::scene::parse(&text, std::path::Path::new("<restored state>"), None).ok()?;
    s.material_preset = scene.material_preset.clone();
    Some(s)
}
