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
    #[error("{path}: cannot read the scene file: {reason}")]
    Read { path: PathBuf, reason: std::io::Error },
    #[error("{path}: cannot write the scene file: {reason}")]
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
        if self.key.is_empty() {
            write!(f, "{}", self.message)
        } else {
            write!(f, "`{}`: {}", self.key, self.message)
        }
    }
}
