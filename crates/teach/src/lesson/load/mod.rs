//! Reading `lesson.toml`: TOML → raw spanned structs → a validated [`Lesson`], with every
//! problem located by line, column and key.

use std::ops::Range;
use std::path::{Path, PathBuf};

use serde::Deserialize;
use toml::Spanned;

use super::{Lesson, LessonError, LessonProblem};
use lightlab_model::files::{self, ReadProblem};
use lightlab_model::scene;
use lightlab_model::scene::diagnostics::Diagnostics;

/// The name of the lesson file inside a lesson folder.
pub const LESSON_FILE: &str = "lesson.toml";
/// Largest lesson file or step text read, bytes (these are short texts; this only stops mistakes).
pub const MAX_FILE_BYTES: u64 = 1024 * 1024;
/// Most steps a lesson may have.
pub const MAX_STEPS: usize = 200;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLesson {
    title: Option<Spanned<String>>,
    pack: Option<Spanned<RawPack>>,
    #[serde(default)]
    step: Vec<Spanned<RawStep>>,
}

/// A student pack's `[pack]` table.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPack {
    fingerprint: Option<Spanned<String>>,
    lightlab: Option<Spanned<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawStep {
    title: Option<Spanned<String>>,
    scene: Option<Spanned<String>>,
    text: Option<Spanned<String>>,
    #[serde(rename = "try")]
    try_this: Option<Spanned<Vec<Spanned<String>>>>,
    exercise: Option<Spanned<RawExercise>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawExercise {
    target: Option<Spanned<String>>,
    target_image: Option<Spanned<String>>,
    fields: Option<Spanned<Vec<Spanned<String>>>>,
    size: Option<Spanned<Vec<Spanned<i64>>>>,
    pass: Option<Spanned<std::collections::BTreeMap<String, Spanned<f64>>>>,
}

/// Reads and validates a lesson: `path` is the lesson folder or its `lesson.toml`, on disk or
/// shipped (a `shipped:` path, see [`lightlab_model::files::shipped`]). Every step's scene and text
/// file is read too (paths relative to the lesson folder).
///
/// The lesson folder is a root: the files a lesson names (`text`, `scene`, `target`, and the
/// OBJ files its scenes name) are resolved after symlinks and must lie inside the folder.
/// Every file is read with a byte limit ([`MAX_FILE_BYTES`] for `lesson.toml` and the texts),
/// and only regular files are read.
///
/// Errors name the file, line, column and key; a broken step scene carries the scene's own
/// located errors ([`LessonProblem::scene_error`]).
pub fn load(path: &Path) -> Result<Lesson, LessonError> {
    let file = if files::is_dir(path) {
        path.join(LESSON_FILE)
    } else {
        path.to_path_buf()
    };
    let whole_file = |message: String| LessonError::Invalid {
        path: file.clone(),
        problems: vec![LessonProblem {
            line: 1,
            column: 1,
            key: String::new(),
            message,
            scene_error: None,
        }],
    };
    let bytes = files::read(&file, MAX_FILE_BYTES, "lesson file").map_err(|e| match e.problem {
        ReadProblem::Io(reason) => LessonError::Read {
            path: file.clone(),
            reason,
        },
        ReadProblem::NotRegular(kind) => whole_file(format!(
            "it is {kind}, not a regular file (give a lesson folder or its lesson.toml)"
        )),
        other => whole_file(other.to_string()),
    })?;
    let text = std::str::from_utf8(&bytes).map_err(|e| {
        whole_file(format!(
            "the file is not UTF-8 text (invalid byte at offset {})",
            e.valid_up_to()
        ))
    })?;
    let dir = match file.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    parse(text, &file, &dir)
}

/// Parses and validates lesson text. `path` is only used in messages; the step files are
/// read from `dir`, and must lie inside it (after symlinks).
pub fn parse(text: &str, path: &Path, dir: &Path) -> Result<Lesson, LessonError> {
    let root = files::Root::folder(dir).map_err(|reason| LessonError::Read {
        path: dir.to_path_buf(),
        reason,
    })?;
    let mut cx = LessonDiagnostics {
        diagnostics: Diagnostics::new(text),
        scene_errors: Vec::new(),
        root,
        pack: false,
    };
    let lesson = cx
        .diagnostics
        .parse_toml::<RawLesson>()
        .map(|raw| cx.lesson(raw, path, dir));
    // A teacher's lesson's fingerprint is its files' (a pack carries the one it was made from).
    let lesson = match lesson {
        Some(mut l) if cx.diagnostics.problems.is_empty() && l.pack.is_none() => {
            l.fingerprint = super::fingerprint::of(&l).map_err(|e| LessonError::Read {
                path: e.path.clone(),
                reason: std::io::Error::other(e.to_string()),
            })?;
            Some(l)
        }
        other => other,
    };
    // TOML's own error (if any) carries no scene error.
    cx.scene_errors.resize_with(cx.diagnostics.problems.len(), || None);
    match lesson {
        Some(l) if cx.diagnostics.problems.is_empty() => Ok(l),
        _ => Err(LessonError::Invalid {
            path: path.to_path_buf(),
            problems: cx
                .diagnostics
                .problems
                .into_iter()
                .zip(cx.scene_errors)
                .map(|(p, scene_error)| LessonProblem {
                    line: p.line,
                    column: p.column,
                    key: p.key,
                    message: p.message,
                    scene_error,
                })
                .collect(),
        }),
    }
}

mod exercise;
mod read;
mod steps;

/// The lesson's located problems (the scene files' shared diagnostics) and, beside each, the
/// broken step scene's own error where there is one.
struct LessonDiagnostics<'a> {
    diagnostics: Diagnostics<'a>,
    scene_errors: Vec<Option<scene::SceneError>>,
    /// The lesson folder, which every file the lesson names must lie in.
    root: files::Root,
    /// Whether the lesson is a student pack (`[pack]`): its exercises name target images.
    pack: bool,
}

impl LessonDiagnostics<'_> {
    fn push(&mut self, span: Range<usize>, key: &str, message: String, scene_error: Option<scene::SceneError>) {
        self.diagnostics.push(span, key, message);
        self.scene_errors.push(scene_error);
    }

    /// The file `name` (written at `span` under `key`, a `what`) names in the lesson folder
    /// `dir`, after symlinks; `None`, with the problem recorded, when it cannot be resolved or
    /// lies outside the folder.
    fn confined(&mut self, span: Range<usize>, key: &str, what: &str, dir: &Path, name: &str) -> Option<PathBuf> {
        match files::resolve(&self.root, Some(dir), name) {
            Ok(p) => Some(p),
            Err(why) => {
                let shown = files::shown(Path::new(name));
                let looked = files::shown(&dir.join(name));
                let message = match why {
                    files::Refused::Missing(e) if what == "text file" => {
                        format!("{what} {shown} cannot be read: {e} (looked for {looked})")
                    }
                    files::Refused::Missing(_) => {
                        format!("{what} {shown} does not exist or is not a file (looked for {looked})")
                    }
                    outside => format!("{what} {shown} {outside}"),
                };
                self.push(span, key, message, None);
                None
            }
        }
    }

    /// A required, non-empty string.
    fn required(&mut self, v: Option<&Spanned<String>>, at: Range<usize>, key: &str, what: &str) -> Option<String> {
        match v {
            None => {
                self.push(at, key, format!("missing: every step needs {what}"), None);
                None
            }
            Some(s) if s.get_ref().trim().is_empty() => {
                self.push(s.span(), key, "must not be empty".into(), None);
                None
            }
            Some(s) => Some(s.get_ref().trim().to_string()),
        }
    }
}
