use std::fmt;
use std::path::PathBuf;

use lightlab_model::scene::SceneError;
use lightlab_model::scene::diagnostics::{Located, format_invalid};

/// One thing wrong in a lesson file, located by line and column (1-based) and key path
/// (e.g. `step[2].scene`).
#[derive(Debug)]
pub struct LessonProblem {
    /// Line in `lesson.toml`, 1-based.
    pub line: usize,
    /// Column in `lesson.toml`, 1-based, in characters.
    pub column: usize,
    /// Dotted key path, `step[i].key` for step keys (0-based `i`); empty for syntax errors.
    pub key: String,
    /// What is wrong, in words.
    pub message: String,
    /// When a step's scene file is broken: the scene's own error, with its own locations.
    pub scene_error: Option<SceneError>,
}

/// Why a lesson could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum LessonError {
    /// The lesson file could not be read at all.
    #[error("{}: cannot read the lesson file: {reason}", lightlab_model::text::path(path))]
    Read {
        /// The `lesson.toml` (or the path given, when it is neither a folder nor a file).
        path: PathBuf,
        /// The I/O error.
        reason: std::io::Error,
    },
    /// A lesson named on a command line or in saved state is neither a folder or file on disk
    /// nor a shipped lesson.
    #[error(
        "{}: no lesson folder or lesson.toml there, and no shipped lesson of that name (the shipped lessons are {}; `lightlab lessons` lists them)",
        lightlab_model::files::shown(arg),
        shipped.join(", ")
    )]
    NotFound {
        /// What was given.
        arg: PathBuf,
        /// The names of the shipped lessons.
        shipped: Vec<String>,
    },
    /// The lesson file was read but has mistakes; every one found is listed.
    #[error("{}", format_invalid(path, problems))]
    Invalid {
        /// The `lesson.toml`.
        path: PathBuf,
        /// Every mistake found, in file order (never empty).
        problems: Vec<LessonProblem>,
    },
}

impl LessonError {
    /// The problems of an invalid lesson (empty for I/O errors).
    pub fn problems(&self) -> &[LessonProblem] {
        match self {
            LessonError::Invalid { problems, .. } => problems,
            LessonError::Read { .. } | LessonError::NotFound { .. } => &[],
        }
    }
}

impl Located for LessonProblem {
    fn line_column(&self) -> (usize, usize) {
        (self.line, self.column)
    }
}

impl fmt::Display for LessonProblem {
    /// `` `key`: message ``, then the scene's own errors indented on the following lines.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // The key and every value quoted in the message came from the file: escaped and cut.
        let message = lightlab_model::text::clip_quoted(&self.message);
        if self.key.is_empty() {
            write!(f, "{message}")?;
        } else {
            write!(f, "`{}`: {message}", lightlab_model::text::quote(&self.key))?;
        }
        if let Some(e) = &self.scene_error {
            for line in e.to_string().lines() {
                write!(f, "\n    {line}")?;
            }
        }
        Ok(())
    }
}
