//! Which step of a lesson a submission is graded as, and the lesson's exercise steps in words:
//! shared by one `grade` and a class.

use lightlab::grade::submission;
use lightlab::lesson;

/// Which steps of `l` are exercises, in words ("the exercises are steps 2, 4").
pub fn exercise_steps(l: &lesson::Lesson) -> String {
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

/// The step a submission is graded as: `--step` when given (the header, if any, must agree),
/// else its header's; the header must name `l` and its version ([`submission::check`]). A
/// bare scene file (no header) needs `--step` and is graded with a warning, the second value.
pub fn step_of(
    l: &lesson::Lesson,
    given: Option<u32>,
    header: Option<&submission::Header>,
) -> Result<(u32, Option<String>), String> {
    match (header, given) {
        (Some(h), _) => {
            let step = given.unwrap_or(h.step);
            submission::check(h, l, step).map_err(|m| m.to_string())?;
            Ok((step, None))
        }
        (None, Some(step)) => Ok((
            step,
            Some(format!(
                "a bare scene file (no submission header): graded as step {step} without checking which lesson or version of it it was made for"
            )),
        )),
        (None, None) => {
            Err("a bare scene file (no submission header) says no step: give --step N to grade it".to_string())
        }
    }
}
