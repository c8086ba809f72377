//! Which step of a lesson a submission is graded as, and the lesson's exercise steps in words:
//! for one `grade` and for a class alike.

use crate::grade::submission::{self, Header, Mismatch};
use crate::lesson::Lesson;

/// Why a submission cannot be graded as any step.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum StepError {
    /// Its header names another lesson, version or step ([`submission::check`]).
    #[error(transparent)]
    Mismatch(#[from] Mismatch),
    /// A bare scene file (no header) with no step given.
    #[error("a bare scene file (no submission header) says no step: give --step N to grade it")]
    NoStep,
}

/// Which steps of `l` are exercises, in words ("the exercises are steps 2, 4").
pub fn exercise_steps(l: &Lesson) -> String {
    let exercises: Vec<String> = l
        .steps
        .iter()
        .enumerate()
        .filter(|(_, s)| s.exercise.is_some())
        .map(|(i, _)| (i + 1).to_string())
        .collect();
    if exercises.is_empty() {
        "this lesson has no exercises".to_string()
    } else {
        format!("the exercises are steps {}", exercises.join(", "))
    }
}

/// The step a submission is graded as: `given` (`--step`) when there is one (the header, if
/// any, must agree), else its header's; the header must name `l` and its version
/// ([`submission::check`]). A bare scene file (no header) needs `given` and is graded with a
/// warning, the second value.
pub fn step_of(l: &Lesson, given: Option<u32>, header: Option<&Header>) -> Result<(u32, Option<String>), StepError> {
    match (header, given) {
        (Some(h), _) => {
            let step = given.unwrap_or(h.step);
            submission::check(h, l, step)?;
            Ok((step, None))
        }
        (None, Some(step)) => Ok((
            step,
            Some(format!(
                "a bare scene file (no submission header): graded as step {step} without checking which lesson or version of it it was made for"
            )),
        )),
        (None, None) => Err(StepError::NoStep),
    }
}
