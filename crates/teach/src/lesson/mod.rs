//! Lessons: a guided walk through the illumination model, one scene per step.
//!
//! A lesson is a folder of plain files, so a teacher can write one with a text editor:
//!
//! ```text
//! assets/lessons/illumination/
//!     lesson.toml          title, and one [[step]] table per step
//!     01-why-lighting.toml the step's scene (an ordinary scene file, see docs/scene-files.md)
//!     01-why-lighting.md   the step's text (Markdown)
//!     ...
//! ```
//!
//! `lesson.toml`:
//!
//! ```toml
//! title = "The illumination model"
//!
//! [[step]]
//! title = "Why lighting?"
//! scene = "01-why-lighting.toml"      # relative to the lesson folder
//! text = "01-why-lighting.md"         # relative to the lesson folder
//! try = ["Turn the light off", "Raise ka"]   # optional: short things to try
//!
//! [step.exercise]                     # optional: match a target image (see [`exercise`])
//! target = "01-target.toml"
//! fields = ["material.diffuse"]
//! pass = { flip_mean = 0.02, max_diff = 8 }
//! ```
//!
//! [`load`] reads the lesson, every step's scene and text, and reports every mistake it finds
//! with the file, line, column and key (see [`LessonError`]).

mod error;
pub mod exercise;
pub mod fingerprint;
mod load;

use std::path::{Path, PathBuf};

use lightlab_model::files;
use lightlab_model::scene::Scene;

pub use error::{LessonError, LessonProblem};
pub use exercise::{Exercise, Target};
pub use lightlab_model::fields::FieldPath;
pub use load::{LESSON_FILE, MAX_FILE_BYTES, MAX_STEPS, load, parse};

/// A loaded, validated lesson.
#[derive(Clone, Debug)]
pub struct Lesson {
    /// The lesson's title (`title` in `lesson.toml`).
    pub title: String,
    /// The lesson folder as given (on disk, or a `shipped:` path); step files are resolved
    /// against it and must lie inside it.
    pub dir: PathBuf,
    /// The `lesson.toml` file itself.
    pub file: PathBuf,
    /// The steps, in order; never empty.
    pub steps: Vec<Step>,
    /// The fingerprint of the teacher's lesson (see [`fingerprint`]): of this lesson's files,
    /// or, for a student pack, the one of the lesson it was made from.
    pub fingerprint: String,
    /// For a student pack (`[pack]` in `lesson.toml`), what it says of itself; `None` for a
    /// teacher's lesson.
    pub pack: Option<Pack>,
}

/// What a student pack says of itself (its `[pack]` table besides the fingerprint).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Pack {
    /// The version of lightlab that made the pack (empty when not written).
    pub lightlab: String,
}

/// One step of a lesson: a scene to look at, a text to read and things to try.
#[derive(Clone, Debug)]
pub struct Step {
    /// The step's title.
    pub title: String,
    /// The step's scene, loaded and validated.
    pub scene: Scene,
    /// Where the scene was loaded from: `scene` resolved in the lesson folder, after symlinks
    /// (a canonical path on disk, a normalised `shipped:` path for a shipped lesson).
    pub scene_path: PathBuf,
    /// The step's text, Markdown, as written in the file.
    pub text: String,
    /// Where the text was loaded from (resolved as `scene_path` is).
    pub text_path: PathBuf,
    /// Short "what to try" suggestions (`try` in `lesson.toml`); may be empty.
    pub try_this: Vec<String>,
    /// The step's exercise (`[step.exercise]`), if it has one: `scene` is then where the
    /// student starts.
    pub exercise: Option<Exercise>,
}

impl Lesson {
    /// Number of steps (at least 1).
    pub fn len(&self) -> usize {
        self.steps.len()
    }

    /// Always false: a lesson has at least one step. (Present for API symmetry with `len`.)
    pub fn is_empty(&self) -> bool {
        self.steps.is_empty()
    }

    /// The step at `index` (0-based), if there is one.
    pub fn step(&self, index: usize) -> Option<&Step> {
        self.steps.get(index)
    }

    /// The index after `index`, staying on the last step (for "next" / PageDown / →).
    pub fn next_index(&self, index: usize) -> usize {
        (index + 1).min(self.steps.len().saturating_sub(1))
    }

    /// The index before `index`, staying on the first step (for "previous" / PageUp / ←).
    pub fn previous_index(&self, index: usize) -> usize {
        index.saturating_sub(1).min(self.steps.len().saturating_sub(1))
    }

    /// The file stem used for step `index` in handouts: `01-why-lighting` (1-based number,
    /// zero-padded to at least two digits, then the title up to its first `:` as a [`slug`],
    /// so that "Radial attenuation: 1/(a0 + a1·d + a2·d²)" gives `08-radial-attenuation`).
    pub fn file_stem(&self, index: usize) -> String {
        let title = self.steps.get(index).map(|s| s.title.as_str()).unwrap_or("");
        let head = title.split(':').next().unwrap_or(title);
        numbered_stem(index, self.steps.len(), head)
    }
}

/// `NN-slug` for item `index` (0-based) of `count`: the number is 1-based and zero-padded to
/// at least two digits (more when `count` needs them).
pub fn numbered_stem(index: usize, count: usize, name: &str) -> String {
    let width = count.max(1).to_string().len().max(2);
    let slug = slug(name);
    if slug.is_empty() {
        format!("{:0width$}", index + 1)
    } else {
        format!("{:0width$}-{slug}", index + 1)
    }
}

/// A file-name-safe form of `s`: lower-case ASCII letters and digits, other runs replaced by
/// one `-`, no leading or trailing `-`, at most 48 characters. `"Specular & ns"` → `"specular-ns"`.
pub fn slug(s: &str) -> String {
    let mut out = String::new();
    for c in s.chars() {
        if c.is_ascii_alphanumeric() {
            out.push(c.to_ascii_lowercase());
        } else if !out.is_empty() && !out.ends_with('-') {
            out.push('-');
        }
    }
    let mut out: String = out.chars().take(48).collect();
    while out.ends_with('-') {
        out.pop();
    }
    out
}

/// The folder of the lessons shipped with lightlab, compiled into the binary:
/// `shipped:lessons` (see [`lightlab_model::files::shipped`]). [`load`] reads lessons there as it reads
/// folders on disk.
pub fn shipped_dir() -> PathBuf {
    files::shipped::path("lessons")
}

/// The shipped lesson folders (each holding a `lesson.toml`), as `shipped:` paths sorted by
/// name.
pub fn shipped() -> Vec<PathBuf> {
    files::shipped::list(&shipped_dir())
        .into_iter()
        .filter(|p| files::is_file(&p.join(LESSON_FILE)))
        .collect()
}

/// The names of the shipped lessons (their folder names), sorted.
pub fn shipped_names() -> Vec<String> {
    shipped()
        .iter()
        .filter_map(|p| p.file_name().and_then(|n| n.to_str()).map(str::to_string))
        .collect()
}

/// A lesson as a command line, a menu or saved state names it: a shipped lesson's name, or
/// a folder (or its `lesson.toml`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LessonRef {
    /// A shipped lesson, by name (`illumination`).
    Shipped(String),
    /// A lesson folder or `lesson.toml`, on disk or a `shipped:` path.
    Folder(PathBuf),
}

impl LessonRef {
    /// What `arg` names: a folder or file on disk when one is there (a teacher's copy
    /// `illumination/` wins over the shipped lesson of that name), else the shipped lesson of
    /// that name, else the folder (which then fails to load with [`LessonError::NotFound`]
    /// from [`open`]).
    pub fn parse(arg: &Path) -> LessonRef {
        if files::is_shipped(arg) || arg.exists() {
            return LessonRef::Folder(arg.to_path_buf());
        }
        match arg.to_str() {
            Some(name) if shipped_names().iter().any(|n| n == name) => LessonRef::Shipped(name.to_string()),
            _ => LessonRef::Folder(arg.to_path_buf()),
        }
    }

    /// The folder (or `lesson.toml`) to load: the shipped lesson's `shipped:` path.
    pub fn path(&self) -> PathBuf {
        match self {
            LessonRef::Shipped(name) => shipped_dir().join(name),
            LessonRef::Folder(p) => p.clone(),
        }
    }
}

/// The folder (or `lesson.toml`, on disk or a `shipped:` path) that `arg` names, a shipped
/// lesson's name or a folder (see [`LessonRef::parse`]); [`LessonError::NotFound`], listing the
/// shipped lessons, when it names neither.
pub fn locate(arg: &Path) -> Result<PathBuf, LessonError> {
    let r = LessonRef::parse(arg);
    let path = r.path();
    if matches!(r, LessonRef::Folder(_)) && !files::is_shipped(&path) && !path.exists() {
        return Err(LessonError::NotFound {
            arg: arg.to_path_buf(),
            shipped: shipped_names(),
        });
    }
    Ok(path)
}

/// Loads the lesson `arg` names, a shipped lesson's name or a folder (see [`locate`]): the one
/// function behind every `--lesson NAME|DIR`.
pub fn open(arg: &Path) -> Result<Lesson, LessonError> {
    load(&locate(arg)?)
}

#[cfg(test)]
mod tests;
