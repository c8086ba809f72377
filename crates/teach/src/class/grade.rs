//! A class graded: each exercise step's target made once, then every submission on the cores
//! (rayon), each for the step its header names (or the step given). One that does not load, or
//! answers another lesson, version or step, becomes a row that says why, and the rest go on.

use std::path::Path;

use image::RgbImage;
use rayon::prelude::*;

use lightlab_model::files::shown;

use super::error::ClassError;
use super::rows::{Row, StepTarget, Verdict};
use super::step::{exercise_steps, step_of};
use crate::grade::{self, submission};
use crate::lesson::Lesson;

/// A lesson a class is graded against, and the step every submission is graded as (when
/// one is given).
pub struct Class<'a> {
    lesson: &'a Lesson,
    step: Option<u32>,
}

impl<'a> Class<'a> {
    /// The class of `lesson`, every submission graded as `step` when given (else as its
    /// header says). Refused when the lesson has no exercise, or `step` is not one of them.
    pub fn new(lesson: &'a Lesson, step: Option<u32>) -> Result<Class<'a>, ClassError> {
        if lesson.steps.iter().all(|s| s.exercise.is_none()) {
            return Err(ClassError::NoExercises {
                file: shown(&lesson.file),
                which: exercise_steps(lesson),
            });
        }
        if let Some(n) = step {
            match lesson.step(n as usize - 1) {
                Some(s) if s.exercise.is_some() => {}
                _ => {
                    return Err(ClassError::NotAnExercise {
                        file: shown(&lesson.file),
                        step: n,
                        which: exercise_steps(lesson),
                    });
                }
            }
        }
        Ok(Class { lesson, step })
    }

    /// The lesson graded against.
    pub fn lesson(&self) -> &'a Lesson {
        self.lesson
    }

    /// The grader of this class: every exercise step's target rendered, in parallel. With
    /// `with_png`, the targets and the rows keep their images as PNG (for the report).
    pub fn grader(&self, with_png: bool) -> Grader<'a> {
        Grader {
            lesson: self.lesson,
            step: self.step,
            with_png,
            targets: targets(self.lesson, with_png),
        }
    }
}

/// A class's targets, made once, and the submissions graded against them.
pub struct Grader<'a> {
    lesson: &'a Lesson,
    step: Option<u32>,
    with_png: bool,
    targets: Vec<StepTarget>,
}

impl Grader<'_> {
    /// Each exercise step's target, in step order.
    pub fn targets(&self) -> &[StepTarget] {
        &self.targets
    }

    /// Every submission of `files` graded, in parallel, in the order of `files`; `done` is
    /// called once as each row is made (from any thread).
    pub fn grade_all(&self, files: &[impl AsRef<Path> + Sync], done: impl Fn() + Sync) -> Vec<Row> {
        files
            .par_iter()
            .map(|f| {
                let r = self.grade(f.as_ref());
                done();
                r
            })
            .collect()
    }

    /// The row of the submission at `file`.
    pub fn grade(&self, file: &Path) -> Row {
        let mut row = Row {
            file: file.to_path_buf(),
            student: None,
            step: self.step,
            verdict: Verdict::NotGraded,
            reason: None,
            warning: None,
            grade: None,
            hints: Vec::new(),
            png: None,
        };
        if let Err(why) = self.grade_into(&mut row) {
            row.reason = Some(why);
        }
        row
    }

    /// Fills `row` for its file; the error is why it is not graded.
    fn grade_into(&self, row: &mut Row) -> Result<(), String> {
        let l = self.lesson;
        let loaded = submission::load(&row.file).map_err(|e| e.to_string())?;
        if let Some(h) = &loaded.header {
            row.student = h.student.clone();
            row.step = Some(self.step.unwrap_or(h.step));
        }
        let (step, warning) = step_of(l, self.step, loaded.header.as_ref()).map_err(|e| e.to_string())?;
        row.warning = warning;
        let Some(s) = l.step(step as usize - 1) else {
            return Err(format!(
                "step {step} is out of range; the lesson has {} steps ({})",
                l.len(),
                exercise_steps(l)
            ));
        };
        let Some(ex) = &s.exercise else {
            return Err(format!("step {step} is not an exercise; {}", exercise_steps(l)));
        };
        let Some(target) = self.targets.iter().find(|t| t.step == step) else {
            return Err(format!("step {step} has no target"));
        };
        let target = match &target.image {
            Ok(t) => t,
            Err(e) => return Err(format!("the target of step {step} cannot be rendered: {e}")),
        };
        let (admitted, img, g) = grade::check_locks(ex, &s.scene, &loaded.scene)
            .and_then(|admitted| {
                let img = grade::render(&admitted, ex.size, "submitted")?;
                let g = grade::grade_images(target, &img, &ex.pass)?;
                Ok((admitted, img, g))
            })
            .map_err(|e| e.to_string())?;
        row.verdict = if g.passed() { Verdict::Passed } else { Verdict::Failed };
        if !g.passed() {
            row.hints = grade::exercise_hints(ex, &admitted);
        }
        if self.with_png {
            row.png = png(&img);
        }
        row.grade = Some(g);
        Ok(())
    }
}

/// Encodes an RGB image as PNG bytes.
fn png(img: &RgbImage) -> Option<Vec<u8>> {
    let mut out = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut out), image::ImageFormat::Png)
        .ok()?;
    Some(out)
}

/// The targets of every exercise step of `l`, in parallel.
fn targets(l: &Lesson, with_png: bool) -> Vec<StepTarget> {
    l.steps
        .par_iter()
        .enumerate()
        .filter_map(|(i, s)| {
            let ex = s.exercise.as_ref()?;
            let image = grade::target_image(ex).map_err(|e| e.to_string());
            let png = if with_png {
                image.as_ref().ok().and_then(png)
            } else {
                None
            };
            Some(StepTarget {
                step: i as u32 + 1,
                title: s.title.clone(),
                image,
                png,
            })
        })
        .collect()
}
