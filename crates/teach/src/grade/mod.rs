//! Grading: a submitted scene rendered on the f64 CPU reference and compared with a target's
//! image through [`lightlab_render::compare`], held against a pass rule; direction-only hints; the
//! locks of an exercise. The result does not depend on any GPU, so a course's auto-grader
//! and the explorer's live score agree.

mod hints;
pub mod submission;

use std::path::{Path, PathBuf};

use image::RgbImage;

use crate::lesson::{Exercise, Target};
use lightlab_model::fields::{self, FieldPath};
use lightlab_model::scene::{Object, Scene};
use lightlab_model::shading::Term;
use lightlab_render::compare::{Check, CompareError, Comparison, Thresholds, compare};
use lightlab_render::cpu::{RenderOptions, render_rgb8};
use lightlab_render::output::Encoding;

pub use hints::hints;

/// Why a grade could not be given.
#[derive(Debug, thiserror::Error)]
pub enum GradeError {
    /// A scene's object could not be built (an OBJ file that does not load).
    #[error("cannot build the {which} scene's object: {source}")]
    Mesh {
        /// "target" or "submitted".
        which: &'static str,
        /// What went wrong.
        source: lightlab_model::mesh::MeshError,
    },
    /// The images could not be compared (never for two renders of the same size).
    #[error("cannot compare the images: {0}")]
    Compare(#[from] CompareError),
    /// The submission changes fields the exercise locks.
    #[error("{}", locked_message(.0, .1))]
    Locked(Vec<FieldPath>, Vec<FieldPath>),
    /// The submission's `obj` names a file other than the exercise's own OBJ file.
    #[error("{}", foreign_obj_message(submitted, own.as_deref()))]
    ForeignObj {
        /// The OBJ file the submission names.
        submitted: PathBuf,
        /// The exercise's own OBJ file; `None` when its object is a built-in shape.
        own: Option<PathBuf>,
    },
}

fn foreign_obj_message(submitted: &Path, own: Option<&Path>) -> String {
    let sub = lightlab_model::files::shown(submitted);
    match own {
        Some(own) => format!(
            "the submission's `object.obj` names {sub}, which is not the exercise's own OBJ file {}; a submission may name only that file (any spelling of it)",
            lightlab_model::files::shown(own)
        ),
        None => format!(
            "the submission's `object.obj` names {sub}, but the exercise's object is a built-in shape; a submission may name no OBJ file"
        ),
    }
}

fn locked_message(locked: &[FieldPath], free: &[FieldPath]) -> String {
    let names: Vec<String> = locked.iter().map(|p| format!("`{p}`")).collect();
    let free: Vec<String> = free.iter().map(|p| p.to_string()).collect();
    format!(
        "the submission changes the locked field{} {}; this exercise lets you change {} only",
        if locked.len() == 1 { "" } else { "s" },
        names.join(", "),
        free.join(", ")
    )
}

/// The result of grading: the comparison's figures, each limit checked, and the verdict.
#[derive(Clone, Debug)]
pub struct Grade {
    /// Every figure of the comparison of the target's image (reference) with the submission's.
    pub comparison: Comparison,
    /// Each limit of the rule, in [`Check::NAMES`] order.
    pub checks: Vec<Check>,
}

impl Grade {
    /// Whether every limit holds.
    pub fn passed(&self) -> bool {
        self.checks.iter().all(Check::passed)
    }
}

/// Renders `scene` as grading sees it: the f64 CPU reference at `size` (width, height),
/// the full model, the scene's background and shading, `round(255·clamp(I))` per channel.
pub fn render(scene: &Scene, size: [u32; 2], which: &'static str) -> Result<RgbImage, GradeError> {
    let mesh = lightlab_model::mesh::build(&scene.object).map_err(|source| GradeError::Mesh { which, source })?;
    let opts = RenderOptions {
        width: size[0],
        height: size[1],
        term: Term::Full,
    };
    let rgb = render_rgb8(scene, &mesh, &opts, scene.background, Encoding::Linear);
    Ok(RgbImage::from_raw(size[0], size[1], rgb).unwrap_or_else(|| RgbImage::new(size[0], size[1])))
}

/// Grades the image `submitted` against `target` (same size) under `pass`.
pub fn grade_images(target: &RgbImage, submitted: &RgbImage, pass: &Thresholds) -> Result<Grade, GradeError> {
    let comparison = compare(target, submitted)?;
    let checks = comparison.checks(pass);
    Ok(Grade { comparison, checks })
}

/// Renders both scenes at `size` and grades `submitted` against `target` under `pass`.
pub fn grade(target: &Scene, submitted: &Scene, pass: &Thresholds, size: [u32; 2]) -> Result<Grade, GradeError> {
    let t = render(target, size, "target")?;
    let s = render(submitted, size, "submitted")?;
    grade_images(&t, &s, pass)
}

/// The exercise's target image at its size: its target scene rendered as [`render`] renders it
/// (a teacher's lesson), or the image a student pack holds, which is that same render.
pub fn target_image(exercise: &Exercise) -> Result<RgbImage, GradeError> {
    match &exercise.target {
        Target::Scene(s) => render(s, exercise.size, "target"),
        Target::Image(img) => Ok(img.clone()),
    }
}

/// Grades a submission to an exercise whose student starts from `start`: refused
/// ([`GradeError::Locked`], [`GradeError::ForeignObj`]) when it changes a field the exercise
/// locks or names another OBJ file, else rendered and compared with the exercise's target
/// image ([`target_image`]) under its rule.
pub fn grade_exercise(exercise: &Exercise, start: &Scene, submitted: &Scene) -> Result<Grade, GradeError> {
    let admitted = check_locks(exercise, start, submitted)?;
    let target = target_image(exercise)?;
    let s = render(&admitted, exercise.size, "submitted")?;
    grade_images(&target, &s, &exercise.pass)
}

/// The direction-only hints for `submitted` in `exercise` ([`hints`]): from the target scene's
/// values; none from a student pack, which holds the target's image only.
pub fn exercise_hints(exercise: &Exercise, submitted: &Scene) -> Vec<String> {
    match exercise.target_scene() {
        Some(t) => hints(t, submitted, &exercise.fields),
        None => Vec::new(),
    }
}

/// The submission as it is graded, when it changes nothing but the exercise's free fields
/// (compared with `start`, the step's scene); else the locked fields it changed. Its OBJ file
/// is checked first with [`admit_object`].
pub fn check_locks(exercise: &Exercise, start: &Scene, submitted: &Scene) -> Result<Scene, GradeError> {
    let admitted = admit_object(&start.object, submitted)?;
    let locked = fields::locked_changes(start, &admitted, &exercise.fields);
    if locked.is_empty() {
        Ok(admitted)
    } else {
        Err(GradeError::Locked(locked, exercise.fields.clone()))
    }
}

/// The submission with its OBJ file checked against `own`, the object of the scene it is
/// graded against: a submission may name only that file. The files are compared, not their
/// spellings: `./knot.obj`, an absolute path and another folder's path to it all name the
/// same file (the same canonical path, or the same content). The answer names the exercise's
/// own path, so that grading reads no file the submission chose. A built-in shape passes
/// unchanged (the object's lock is [`check_locks`]'s).
pub fn admit_object(own: &Object, submitted: &Scene) -> Result<Scene, GradeError> {
    let Object::Obj { path: theirs } = &submitted.object else {
        return Ok(submitted.clone());
    };
    match own {
        Object::Obj { path: ours }
            if lightlab_model::files::same_file(theirs, ours, lightlab_model::mesh::MAX_OBJ_BYTES) =>
        {
            let mut s = submitted.clone();
            s.object = own.clone();
            Ok(s)
        }
        Object::Obj { path: ours } => Err(GradeError::ForeignObj {
            submitted: theirs.clone(),
            own: Some(ours.clone()),
        }),
        Object::Shape { .. } => Err(GradeError::ForeignObj {
            submitted: theirs.clone(),
            own: None,
        }),
    }
}
