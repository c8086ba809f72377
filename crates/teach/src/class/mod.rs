//! A class at once, from the student pack to the report (docs/class.md): [`collect`] finds the
//! hand-ins that the command line (or a chooser) names; [`Class`] checks the lesson, and its
//! [`Grader`] makes each exercise step's target once and grades every submission against it
//! ([`Row`]: the verdict, the figures, the hints, or why it was not graded); [`tables`] and
//! [`report`] write the rows as a text table, CSV records, JSON and a printable HTML page.
//! [`pack`] makes the lesson a student receives. Nothing here prints: the `lightlab` command
//! and the explorer show what comes back.
//!
//! [`step_of`] chooses the step a submission is graded as, for a class and for one grade alike.

mod collect;
mod error;
mod grade;
pub mod pack;
pub mod report;
mod rows;
mod step;
pub mod tables;

pub use collect::collect;
pub use error::ClassError;
pub use grade::{Class, Grader};
pub use rows::{Row, StepTarget, Verdict, exit_status, summary};
pub use step::{StepError, exercise_steps, step_of};

/// The most submissions graded at once: a folder with more is refused before any is read
/// (each row keeps its figures and, for the report, its image as PNG: about 30 KB).
pub const MAX_SUBMISSIONS: usize = 1000;
/// The most entries of a folder looked at (files of other kinds included) before it is refused.
pub const MAX_FOLDER_ENTRIES: usize = 20_000;
