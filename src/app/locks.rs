//! Which scene fields the widgets may change: all of them, or in an exercise only its free
//! fields. The shell enforces the locks by value whatever the widget (see `App::enforce_locks`);
//! this only shows the locked widgets disabled.

use egui::Ui;

use crate::lesson::FieldPath;
use crate::scene::Scene;

/// The fields the widgets may change.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Locks {
    /// `None`: every field; `Some(fields)`: only these (an exercise is open).
    free: Option<Vec<FieldPath>>,
}

impl Locks {
    /// Only `free` may change (`None`: everything may).
    pub fn new(free: Option<Vec<FieldPath>>) -> Self {
        Self { free }
    }

    /// Whether `field` may change.
    pub fn allows(&self, field: FieldPath) -> bool {
        self.free.as_ref().is_none_or(|f| f.contains(&field))
    }

    /// Whether an exercise locks anything.
    pub fn any(&self) -> bool {
        self.free.is_some()
    }

    /// Whether `edit` of `scene` changes only free fields (always true outside an exercise):
    /// for widgets whose numbers do not map onto one field (the command view's cells, where a
    /// light's `w` changes its type).
    pub fn allows_edit(&self, scene: &Scene, edit: impl FnOnce(&mut Scene)) -> bool {
        let Some(free) = &self.free else { return true };
        let mut s = scene.clone();
        edit(&mut s);
        crate::lesson::field_path::locked_changes(scene, &s, free).is_empty()
    }

    /// Draws `add` enabled when `field` may change, disabled (greyed, not editable) when not.
    pub fn ui<R>(&self, ui: &mut Ui, field: FieldPath, add: impl FnOnce(&mut Ui) -> R) -> R {
        ui.add_enabled_ui(self.allows(field), add).inner
    }

    /// Draws `add` disabled while an exercise is open: for controls of fields that are always
    /// locked (the object, adding or removing a light, a light's type, a material preset).
    pub fn whole<R>(&self, ui: &mut Ui, add: impl FnOnce(&mut Ui) -> R) -> R {
        ui.add_enabled_ui(!self.any(), add).inner
    }
}
