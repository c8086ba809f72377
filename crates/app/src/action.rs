//! What the explorer's parts ask for, as values: a part draws and returns [`Action`]s; the
//! shell (`App`) applies them in the order they come. File and lesson operations
//! answer with an [`Outcome`] that the shell applies the same way every time.

use std::path::PathBuf;

use lightlab_model::scene::Scene;

/// Where a lesson step moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StepMove {
    /// The next step (→, PageDown).
    Next,
    /// The previous step (←, PageUp).
    Previous,
    /// The first step (Home).
    First,
    /// The last step (End).
    Last,
}

/// One of the three central views.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum View {
    /// The lit object (key 1).
    Screen,
    /// The scene from outside (key 2).
    World,
    /// The settings as code (key 3).
    Command,
}

/// A change a part of the explorer asks the shell for.
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    /// Open the scene file at this path: it replaces the scene, or its problems are listed
    /// and nothing changes.
    OpenScene(PathBuf),
    /// Save the scene to this path (atomically).
    SaveScene(PathBuf),
    /// Load the shipped scene of this name.
    OpenShipped(String),
    /// Load the built-in default scene.
    OpenDefault,
    /// Render the screen view's image at `width`×`height` pixels into the PNG at `path`.
    ExportPng {
        /// Where the PNG goes.
        path: PathBuf,
        /// Pixels, 1 to 8192.
        width: u32,
        /// Pixels, 1 to 8192.
        height: u32,
    },
    /// Save the world view as it is on screen, beside the screen view's PNG at this path
    /// (`NAME-world.png`).
    ExportWorld(PathBuf),
    /// Back to the scene last opened (key r).
    Reset,
    /// Back one undo step (Ctrl+Z).
    Undo,
    /// Forward one undo step (Ctrl+Shift+Z, Ctrl+Y).
    Redo,
    /// The scene and multisampling of a measured setting (the quality table's Use), as one
    /// undo step.
    UseSetting {
        /// The scene with the setting applied.
        scene: Box<Scene>,
        /// Samples per pixel of the setting.
        samples: u32,
    },
    /// Open the lesson folder (or `lesson.toml`) at this path.
    OpenLesson(PathBuf),
    /// Open the first shipped lesson.
    OpenShippedLesson,
    /// Close the lesson (and leave presentation mode).
    CloseLesson,
    /// Move to another step of the open lesson.
    Step(StepMove),
    /// Enter (true) or leave presentation mode (F5).
    Present(bool),
    /// In presentation mode, show or hide the side panels (Tab, h).
    TogglePresentationPanels,
    /// Show or hide the keyboard shortcuts (F1, ?).
    ToggleHelp,
    /// Escape: close the help and error windows if open, else leave presentation mode, else
    /// close the lesson.
    Escape,
    /// Show or hide a central view (keys 1, 2, 3); one view always stays.
    ToggleView(View),
    /// Textbook ↔ OpenGL (key m).
    SwitchModel,
    /// Per-pixel → per-vertex → flat → per-pixel (key v).
    SwitchShading,
    /// The next term in the screen view (key t).
    NextTerm,
    /// Add a white point light where the world view shows it clear of the camera, and select
    /// it.
    AddLight,
    /// Say this on the status line.
    Status(String),
    /// In an exercise step: save the scene as a submission (the scene with a header naming the
    /// lesson's fingerprint, the step and the student), through the Save dialog in a real
    /// window.
    HandIn {
        /// The student's name as typed (may be empty).
        student: String,
    },
}

/// A scene that an operation wants shown.
#[derive(Clone, Debug, PartialEq)]
pub struct Loaded {
    /// The scene; it also becomes what `r` resets to.
    pub scene: Scene,
    /// Its name for the title bar.
    pub name: String,
    /// Its file, for the files tab's path field (unchanged when `None`).
    pub path: Option<String>,
    /// What the status line says (unchanged when `None`).
    pub status: Option<String>,
}

/// What a file or lesson operation came to.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// Opened something: its scene is shown and the error window closes.
    Opened(Loaded),
    /// Moved within a lesson: the step's scene is shown (the error window stays).
    Stepped(Loaded),
    /// Done; the status line says so.
    Done(String),
    /// Not done; the status line says why.
    Failed(String),
    /// Not opened because of the problems listed (one per line) for `file`: nothing changed.
    Problems {
        /// The file (or name) that did not open.
        file: String,
        /// Its problems, one `file:line:column: …` per line.
        lines: Vec<String>,
        /// What the status line says (unchanged when `None`).
        status: Option<String>,
    },
}
