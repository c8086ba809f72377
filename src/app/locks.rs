//! Which scene fields the widgets may change: all of them, or in an exercise only its free
//! fields. The shell enforces the locks by value whatever the widget (see `App::enforce_locks`);
//! this only shows the locked widgets disabled.

use egui::Ui;

use crate::lesson::FieldPath;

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
