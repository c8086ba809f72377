//! Reading a scene file: TOML → raw spanned structs → a validated [`Scene`], with every problem
//! located by line, column and key.
//!
//! The checks are methods of [`Diagnostics`], one file a part of the file: the values every
//! table shares ([`values`]), the top level ([`top`]), `[camera]`, `[material]`, `[object]` and
//! each `[[light]]`; the raw spanned structs TOML is read into are in [`raw`].

mod camera;
mod light;
mod material;
mod object;
mod raw;
mod top;
mod values;

use std::path::Path;

use super::diagnostics::Diagnostics;
use super::{Problem, Scene, SceneError};
use crate::files::{self, ReadProblem, Root};
use raw::RawScene;

/// Largest scene file read, bytes (a scene is a few hundred bytes; this only stops mistakes).
pub const MAX_FILE_BYTES: u64 = 4 * 1024 * 1024;

/// Reads and validates the scene file at `path` (relative OBJ paths resolve against its
/// folder). A scene the user opens may name any regular file; a `shipped:` path reads the
/// scene compiled into lightlab.
pub fn load(path: &Path) -> Result<Scene, SceneError> {
    load_in(path, &Root::Any)
}

/// Reads and validates the scene file at `path` as [`load`] does, with the OBJ file it names
/// confined to `root` (a lesson's scenes name files inside the lesson folder only).
pub fn load_in(path: &Path, root: &Root) -> Result<Scene, SceneError> {
    let whole_file = |message: String| SceneError::Invalid {
        path: path.to_path_buf(),
        problems: vec![Problem {
            line: 1,
            column: 1,
            key: String::new(),
            message,
        }],
    };
    let bytes = files::read(path, MAX_FILE_BYTES, "scene file").map_err(|e| match e.problem {
        ReadProblem::Io(reason) => SceneError::Read {
            path: path.to_path_buf(),
            reason,
        },
        other => whole_file(other.to_string()),
    })?;
    let text = std::str::from_utf8(&bytes).map_err(|e| {
        whole_file(format!(
            "the file is not UTF-8 text (invalid byte at offset {})",
            e.valid_up_to()
        ))
    })?;
    parse_in(text, path, path.parent(), root)
}

/// Parses and validates scene text. `path` is only used in messages; relative OBJ paths
/// resolve against `base_dir` (the current directory when `None`).
pub fn parse(text: &str, path: &Path, base_dir: Option<&Path>) -> Result<Scene, SceneError> {
    parse_in(text, path, base_dir, &Root::Any)
}

/// [`parse`] with the OBJ file confined to `root`.
pub fn parse_in(text: &str, path: &Path, base_dir: Option<&Path>, root: &Root) -> Result<Scene, SceneError> {
    let mut cx = Diagnostics::new(text);
    let scene = cx.parse_toml::<RawScene>().map(|raw| cx.scene(raw, base_dir, root));
    match scene {
        Some(s) if cx.problems.is_empty() => Ok(s),
        _ => Err(SceneError::Invalid {
            path: path.to_path_buf(),
            problems: cx.problems,
        }),
    }
}
