//! The locked widgets: a widget of a field an open exercise locks is drawn disabled. Which
//! fields are locked is the core's [`Locks`] (asked of a field or of a command-view cell);
//! the shell enforces the locks by value whatever the widget (see `App::enforce_locks`).

use egui::Ui;

use lightlab_model::fields::FieldPath;
pub use lightlab_model::fields::Locks;

/// Widgets drawn enabled or disabled as the locks say.
pub trait LockedUi {
    /// Draws `add` enabled when `field` may change, disabled (greyed, not editable) when not.
    fn ui<R>(&self, ui: &mut Ui, field: FieldPath, add: impl FnOnce(&mut Ui) -> R) -> R;

    /// Draws `add` disabled while an exercise is open: for controls of fields that are always
    /// locked (the object, adding or removing a light, a light's type, a material preset).
    fn whole<R>(&self, ui: &mut Ui, add: impl FnOnce(&mut Ui) -> R) -> R;
}

impl LockedUi for Locks {
    fn ui<R>(&self, ui: &mut Ui, field: FieldPath, add: impl FnOnce(&mut Ui) -> R) -> R {
        ui.add_enabled_ui(self.allows(field), add).inner
    }

    fn whole<R>(&self, ui: &mut Ui, add: impl FnOnce(&mut Ui) -> R) -> R {
        ui.add_enabled_ui(!self.any(), add).inner
    }
}
