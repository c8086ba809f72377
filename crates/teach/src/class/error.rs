//! Why a class is not graded at all (a row says why one submission is not).

use std::path::Path;

use lightlab_model::files::shown;

use super::{MAX_FOLDER_ENTRIES, MAX_SUBMISSIONS};

/// Why a class cannot be graded: the lesson has no exercise to grade, or the submissions cannot
/// be collected.
#[derive(Debug, thiserror::Error)]
pub enum ClassError {
    /// The lesson has no exercise step.
    #[error("{file}: {which}")]
    NoExercises {
        /// The lesson's file, as shown.
        file: String,
        /// The lesson's exercise steps in words ([`super::exercise_steps`]).
        which: String,
    },
    /// The step asked for is not an exercise of the lesson.
    #[error("{file}: --step {step} is not an exercise of the lesson; {which}")]
    NotAnExercise {
        /// The lesson's file, as shown.
        file: String,
        /// The step asked for, 1-based.
        step: u32,
        /// The lesson's exercise steps in words.
        which: String,
    },
    /// More submissions than [`MAX_SUBMISSIONS`].
    #[error(
        "more than {MAX_SUBMISSIONS} submissions: a class is graded {MAX_SUBMISSIONS} submissions at most at once; split the folder"
    )]
    TooManySubmissions,
    /// A folder of more entries than [`MAX_FOLDER_ENTRIES`].
    #[error(
        "{folder}: the folder holds more than {MAX_FOLDER_ENTRIES} entries; a class is graded from a folder of at most that many (and {MAX_SUBMISSIONS} submissions)"
    )]
    TooManyEntries {
        /// The folder, as shown.
        folder: String,
    },
    /// A folder that cannot be listed.
    #[error("{folder}: cannot read the folder")]
    ReadFolder {
        /// The folder, as shown.
        folder: String,
        /// What the system said.
        #[source]
        source: std::io::Error,
    },
}

impl ClassError {
    /// [`ClassError::ReadFolder`] for `folder`.
    pub(super) fn read_folder(folder: &Path, source: std::io::Error) -> ClassError {
        ClassError::ReadFolder {
            folder: shown(folder),
            source,
        }
    }
}
