//! The scene's fields, one table for every part that reads or writes them: each field a scene
//! file names ([`FieldPath`]: `material.diffuse`, `light[0].position`), read, copied and
//! compared for the exercises, the grader and the locks ([`path`]); written with the scene
//! loader's ranges and messages ([`set`]); the values it accepts, its unit, its widget's name
//! and tooltip ([`about`]); each cell of them that the command view edits ([`Cell`]: one
//! channel or coordinate, with how it is edited, its explanation and the fields an edit of it
//! writes, in [`cell`]); and which fields an open exercise leaves free ([`Locks`]), asked of a
//! field or of a cell ([`locks`]). How Nate Robins' tutors edit their cells is in
//! [`tutor_cells`].

pub mod about;
pub mod cell;
pub mod locks;
pub mod path;
pub mod set;
pub mod tutor_cells;

pub use about::{Choice, IL_LABEL, IL_TIP};
pub use cell::{Cell, LOG_STEP, camera_valid};
pub use locks::Locks;
pub use path::{
    CameraField, FieldPath, FieldValue, LightField, MaterialField, all, free_fields_text, locked_changes, with_locks,
};
pub use set::RangeError;
pub use tutor_cells::{CellSpec, Scale};
