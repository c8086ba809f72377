//! The rows of a graded class and their count per step: what the class table, CSV, JSON and
//! HTML report are made from.

use std::path::PathBuf;

use image::RgbImage;

use crate::grade::Grade;

/// A row's verdict.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// Every limit of the rule holds.
    Passed,
    /// Graded, and some limit does not hold.
    Failed,
    /// Not graded: the file does not load, or answers something else (the reason says what).
    NotGraded,
}

impl Verdict {
    /// The word in the table.
    pub fn word(self) -> &'static str {
        match self {
            Verdict::Passed => "passed",
            Verdict::Failed => "failed",
            Verdict::NotGraded => "not graded",
        }
    }
}

/// One submission's row.
#[derive(Clone, Debug)]
pub struct Row {
    /// The file as found (given, or joined to its folder).
    pub file: PathBuf,
    /// The student's name from the header (hostile text).
    pub student: Option<String>,
    /// The step graded (1-based), when one could be told.
    pub step: Option<u32>,
    /// The verdict.
    pub verdict: Verdict,
    /// Why it was not graded.
    pub reason: Option<String>,
    /// A warning (a bare scene file).
    pub warning: Option<String>,
    /// The grade, when graded.
    pub grade: Option<Grade>,
    /// Direction-only hints, when failed.
    pub hints: Vec<String>,
    /// The student's image as PNG (for the report), when graded and images were asked for.
    pub png: Option<Vec<u8>>,
}

/// An exercise step's target, made once for the class.
#[derive(Clone, Debug)]
pub struct StepTarget {
    /// The step, 1-based.
    pub step: u32,
    /// Its title.
    pub title: String,
    /// The target's image (or why it could not be made).
    pub image: Result<RgbImage, String>,
    /// The target's image as PNG, for the report.
    pub png: Option<Vec<u8>>,
}

/// Passed, failed and not graded per step (rows whose step is unknown under `None`, last).
pub fn summary(rows: &[Row]) -> Vec<(Option<u32>, [usize; 3])> {
    let mut out: Vec<(Option<u32>, [usize; 3])> = Vec::new();
    for r in rows {
        let k = match r.verdict {
            Verdict::Passed => 0,
            Verdict::Failed => 1,
            Verdict::NotGraded => 2,
        };
        match out.iter_mut().find(|(s, _)| *s == r.step) {
            Some((_, c)) => c[k] += 1,
            None => {
                let mut c = [0; 3];
                c[k] = 1;
                out.push((r.step, c));
            }
        }
    }
    out.sort_by_key(|(s, _)| s.map_or(u32::MAX, |s| s));
    out
}

/// The class's exit status (`lightlab grade`'s): 1 when any is not graded, else 2 when any
/// failed, else 0.
pub fn exit_status(rows: &[Row]) -> u8 {
    if rows.iter().any(|r| r.verdict == Verdict::NotGraded) {
        1
    } else if rows.iter().any(|r| r.verdict == Verdict::Failed) {
        2
    } else {
        0
    }
}
