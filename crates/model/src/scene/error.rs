use std::fmt;
use std::path::PathBuf;

use super::diagnostics::format_invalid;

/// One thing wrong in a scene file, located by line and column (1-based) and key path
/// (e.g. `light[2].cutoff`).
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    pub line: usize,
    pub column: usize,
    /// Dotted key path; empty for syntax errors.
    pub key: String,
    pub message: String,
}

/// Why a scene could not be loaded or saved.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    #[error("{}: cannot read the scene file: {reason}", crate::text::path(path))]
    Read { path: PathBuf, reason: std::io::Error },
    #[error("{}: cannot write the scene file: {reason}", crate::text::path(path))]
    Write { path: PathBuf, reason: std::io::Error },
    #[error("{}", format_invalid(path, problems))]
    Invalid { path: PathBuf, problems: Vec<Problem> },
}

impl SceneError {
    /// The problems of an invalid file (empty for I/O errors).
    pub fn problems(&self) -> &[Problem] {
        match self {
            SceneError::Invalid { problems, .. } => problems,
            _ => &[],
        }
    }
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // The key and every value quoted in the message came from the file: escaped and cut.
        let message = crate::text::clip_quoted(&self.message);
        if self.key.is_empty() {
            write!(f, "{message}")
        } else {
            write!(f, "`{}`: {message}", crate::text::quote(&self.key))
        }
    }
}
