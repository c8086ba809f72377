//! Undo and redo of the scene (Ctrl+Z; Ctrl+Shift+Z or Ctrl+Y), kept by egui's
//! [`Undoer`]: a change becomes an undo point once the scene has stayed put for
//! [`STABLE_SECONDS`], so one drag of a number or a light is one step. Opening a scene,
//! a lesson step, Reset and the quality table's Use are steps of their own. Each point holds
//! the lesson and step shown with its scene, so that undo never leaves a step's number over
//! another step's scene.

use egui::util::undoer::{Settings, Undoer};

use super::state::{LessonPlace, UiState};
use lightlab_model::scene::Scene;

/// Seconds a scene must stay unchanged before its change becomes an undo point.
pub const STABLE_SECONDS: f32 = 0.5;

/// Undo points kept (the oldest are dropped).
pub const MAX_UNDOS: usize = 200;

/// What one undo point restores: the scene, what `r` resets to, the scene's name, and the
/// lesson and step shown with it.
#[derive(Clone, PartialEq)]
struct Point {
    scene: Scene,
    home: Scene,
    name: String,
    lesson: Option<LessonPlace>,
}

impl Point {
    fn of(state: &UiState) -> Self {
        Point {
            scene: state.scene.clone(),
            home: state.home_scene.clone(),
            name: state.scene_name.clone(),
            lesson: state.lesson.clone(),
        }
    }

    fn restore(&self, state: &mut UiState) {
        state.scene = self.scene.clone();
        state.home_scene = self.home.clone();
        state.home_camera = self.home.camera;
        state.scene_name = self.name.clone();
        state.lesson = self.lesson.clone();
        state.selected_light = state.selected_light.min(state.scene.lights.len().saturating_sub(1));
    }
}

/// The explorer's undo history (not saved between runs).
pub struct History {
    undoer: Undoer<Point>,
}

impl Default for History {
    fn default() -> Self {
        History {
            undoer: Undoer::with_settings(Settings {
                max_undos: MAX_UNDOS,
                stable_time: STABLE_SECONDS,
                ..Default::default()
            }),
        }
    }
}

impl History {
    /// Called once a frame with the frame's time in seconds: records the state's changes.
    pub fn feed(&mut self, time: f64, state: &UiState) {
        self.undoer.feed_state(time, &Point::of(state));
    }

    /// Makes the state as it is now an undo point at once (before and after a discrete
    /// action such as opening a scene, so the action is a step of its own).
    pub fn checkpoint(&mut self, state: &UiState) {
        self.undoer.add_undo(&Point::of(state));
    }

    /// Whether there is an earlier state to go back to.
    pub fn can_undo(&self, state: &UiState) -> bool {
        self.undoer.has_undo(&Point::of(state))
    }

    /// Whether there is a later state to go forward to (right after undoing).
    pub fn can_redo(&self, state: &UiState) -> bool {
        self.undoer.has_redo(&Point::of(state))
    }

    /// Goes back one step; false when there is none.
    pub fn undo(&mut self, state: &mut UiState) -> bool {
        let to = self.undoer.undo(&Point::of(state)).cloned();
        to.map(|p| p.restore(state)).is_some()
    }

    /// Goes forward one step after an undo; false when there is none.
    pub fn redo(&mut self, state: &mut UiState) -> bool {
        let to = self.undoer.redo(&Point::of(state)).cloned();
        to.map(|p| p.restore(state)).is_some()
    }
}
