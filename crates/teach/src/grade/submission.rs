//! A submission: the scene a student hands in, with a header saying what it answers.
//!
//! The header is a block of comment lines at the top of an ordinary scene file, so that a
//! submission still opens, renders and grades as a scene:
//!
//! ```text
//! # lightlab submission (format: docs/class.md)
//! # lesson = "Exercises: match the picture"
//! # fingerprint = "sha256:3f1a…"        (the teacher's lesson, see lesson::fingerprint)
//! # step = 3                            (1-based, as the explorer shows it)
//! # student = "Ada Lovelace"            (optional)
//! # lightlab = "0.1.0"
//! # lightlab scene (format: docs/scene-files.md)
//! model = "textbook"
//! ...
//! ```
//!
//! Each header line after the first is `# KEY = VALUE` with a TOML value; the header ends at
//! the first line that is not. A file without the first line is a bare scene file: it grades
//! with a warning ([`Submission::header`] is `None`).

use std::path::Path;

use crate::lesson::{Lesson, fingerprint};
use lightlab_model::files::{self, ReadProblem};
use lightlab_model::scene::{Scene, SceneError};

/// The header's first line.
pub const MARK: &str = "# lightlab submission (format: docs/class.md)";
/// The most bytes of a submission file read (as a scene file).
pub const MAX_FILE_BYTES: u64 = 4 * 1024 * 1024;
/// The longest student name kept, characters.
pub const MAX_NAME_CHARS: usize = 100;
/// The version of lightlab written into a header.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// What a submission says it answers.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Header {
    /// The title of the lesson it was made in.
    pub lesson: String,
    /// The fingerprint of the teacher's lesson ([`crate::lesson::fingerprint`]).
    pub fingerprint: String,
    /// The exercise's step, 1-based.
    pub step: u32,
    /// The student's name as typed (hostile text: escape it to show it), if given.
    pub student: Option<String>,
    /// The version of lightlab that wrote it.
    pub lightlab: String,
}

/// A submission file, loaded.
#[derive(Clone, Debug)]
pub struct Submission {
    /// The header; `None` for a bare scene file.
    pub header: Option<Header>,
    /// The scene handed in.
    pub scene: Scene,
}

/// Why a submission file could not be read.
#[derive(Debug, thiserror::Error)]
pub enum SubmissionError {
    /// The file could not be read, or is not UTF-8 text.
    #[error("{}: cannot read the submission: {reason}", files::shown(path))]
    Read {
        /// The file.
        path: std::path::PathBuf,
        /// Why not.
        reason: String,
    },
    /// The header is malformed.
    #[error("{}:{line}: the submission's header {message}", files::shown(path))]
    Header {
        /// The file.
        path: std::path::PathBuf,
        /// The header line at fault, 1-based.
        line: usize,
        /// What is wrong, in words (completing "the submission's header ...").
        message: String,
    },
    /// The scene is broken.
    #[error("{0}")]
    Scene(#[from] SceneError),
}

/// Why a submission is not graded against an exercise: what its header says does not match.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum Mismatch {
    /// Made for another lesson.
    #[error(
        "it was handed in for the lesson \"{}\", not \"{}\"; not graded",
        lightlab_model::text::quote(handed_in),
        lightlab_model::text::quote(graded)
    )]
    Lesson {
        /// The lesson title in the header.
        handed_in: String,
        /// The lesson graded against.
        graded: String,
    },
    /// Made against another version of this lesson.
    #[error(
        "it was made against another version of the lesson (fingerprint {}, this lesson's is {}): the lesson changed after it was handed out; not graded",
        fingerprint::short(handed_in),
        fingerprint::short(graded)
    )]
    Fingerprint {
        /// The fingerprint in the header.
        handed_in: String,
        /// The lesson's fingerprint.
        graded: String,
    },
    /// Made for another step.
    #[error("it was handed in for step {handed_in}, not step {graded}; not graded")]
    Step {
        /// The step in the header.
        handed_in: u32,
        /// The step asked for.
        graded: u32,
    },
}

/// A TOML basic string on one line holding `s`: backslash, quote and every control character
/// (line breaks included) escaped.
fn toml_string(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if c.is_control() => out.push_str(&format!("\\u{:04X}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// The submission file's text: the header then the scene as [`lightlab_model::scene::to_toml`]
/// writes it (`dir`: the folder the file is saved in, for an OBJ path). A name longer than
/// [`MAX_NAME_CHARS`] is cut; an empty one is left out.
pub fn to_text(header: &Header, scene: &Scene, dir: Option<&Path>) -> String {
    let mut o = String::new();
    o.push_str(MARK);
    o.push('\n');
    o.push_str(&format!("# lesson = {}\n", toml_string(&header.lesson)));
    o.push_str(&format!("# fingerprint = {}\n", toml_string(&header.fingerprint)));
    o.push_str(&format!("# step = {}\n", header.step));
    if let Some(name) = header.student.as_deref().map(str::trim).filter(|n| !n.is_empty()) {
        let name: String = name.chars().take(MAX_NAME_CHARS).collect();
        o.push_str(&format!("# student = {}\n", toml_string(&name)));
    }
    o.push_str(&format!("# lightlab = {}\n", toml_string(&header.lightlab)));
    o.push_str(&lightlab_model::scene::to_toml(scene, dir));
    o
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct RawHeader {
    lesson: String,
    fingerprint: String,
    step: i64,
    student: Option<String>,
    lightlab: String,
}

/// The header of submission text `text`, if it has one; the error is `(line, message)`.
pub fn parse_header(text: &str) -> Result<Option<Header>, (usize, String)> {
    let mut lines = text.lines();
    match lines.next() {
        Some(first) if first.trim_end() == MARK => {}
        _ => return Ok(None),
    }
    let mut body = String::new();
    let mut count = 1;
    for l in lines {
        let Some(rest) = l.strip_prefix("# ") else { break };
        let is_entry = rest
            .split_once(" = ")
            .is_some_and(|(k, _)| !k.is_empty() && k.chars().all(|c| c.is_ascii_lowercase() || c == '_'));
        if !is_entry {
            break;
        }
        count += 1;
        body.push_str(rest);
        body.push('\n');
        // `lightlab` is the last key written: what follows is the scene's own comments.
        if rest.starts_with("lightlab = ") {
            break;
        }
    }
    let raw: RawHeader = toml::from_str(&body).map_err(|e| {
        let line = e.span().map(|s| body[..s.start].matches('\n').count() + 2).unwrap_or(1);
        (
            line,
            format!(
                "is not as lightlab writes it: {}",
                lightlab_model::text::clip_quoted(e.message())
            ),
        )
    })?;
    let step = u32::try_from(raw.step)
        .ok()
        .filter(|s| (1..=crate::lesson::MAX_STEPS as u32).contains(s))
        .ok_or((
            count,
            format!("names step {}; steps are 1 to {}", raw.step, crate::lesson::MAX_STEPS),
        ))?;
    if !fingerprint::is_well_formed(&raw.fingerprint) {
        return Err((
            count,
            format!(
                "has a fingerprint that is not `{}` and 64 hex digits",
                fingerprint::PREFIX
            ),
        ));
    }
    if let Some(n) = &raw.student
        && n.chars().count() > MAX_NAME_CHARS
    {
        return Err((
            count,
            format!(
                "has a student name of {} characters; at most {MAX_NAME_CHARS} are kept",
                n.chars().count()
            ),
        ));
    }
    if raw.lesson.chars().count() > 1000 || raw.lightlab.chars().count() > 100 {
        return Err((count, "has a lesson title or version too long to be lightlab's".into()));
    }
    Ok(Some(Header {
        lesson: raw.lesson,
        fingerprint: raw.fingerprint,
        step,
        student: raw.student.map(|s| s.trim().to_string()).filter(|s| !s.is_empty()),
        lightlab: raw.lightlab,
    }))
}

/// Reads the submission file at `path` (a regular file of at most [`MAX_FILE_BYTES`]): its
/// header, if any, and its scene (OBJ paths relative to its folder).
pub fn load(path: &Path) -> Result<Submission, SubmissionError> {
    let read_err = |reason: String| SubmissionError::Read {
        path: path.to_path_buf(),
        reason,
    };
    let bytes = files::read_bounded(path, MAX_FILE_BYTES, "submission").map_err(|e| match e.problem {
        ReadProblem::Io(reason) => read_err(reason.to_string()),
        other => read_err(other.to_string()),
    })?;
    let text = std::str::from_utf8(&bytes).map_err(|e| {
        read_err(format!(
            "the file is not UTF-8 text (invalid byte at offset {})",
            e.valid_up_to()
        ))
    })?;
    let header = parse_header(text).map_err(|(line, message)| SubmissionError::Header {
        path: path.to_path_buf(),
        line,
        message,
    })?;
    let scene = lightlab_model::scene::parse(text, path, path.parent())?;
    Ok(Submission { header, scene })
}

/// Whether `header` answers step `step` (1-based) of `lesson`: the same lesson (title), the
/// same version of it (fingerprint) and the same step; the first that differs otherwise.
pub fn check(header: &Header, lesson: &Lesson, step: u32) -> Result<(), Mismatch> {
    if header.fingerprint != lesson.fingerprint {
        return Err(if header.lesson != lesson.title {
            Mismatch::Lesson {
                handed_in: header.lesson.clone(),
                graded: lesson.title.clone(),
            }
        } else {
            Mismatch::Fingerprint {
                handed_in: header.fingerprint.clone(),
                graded: lesson.fingerprint.clone(),
            }
        });
    }
    if header.step != step {
        return Err(Mismatch::Step {
            handed_in: header.step,
            graded: step,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn header() -> Header {
        Header {
            lesson: "Exercises".into(),
            fingerprint: format!("sha256:{}", "ab".repeat(32)),
            step: 3,
            student: Some("Ada \"the first\"\n\u{1b}[31m".into()),
            lightlab: VERSION.into(),
        }
    }

    #[test]
    fn a_header_reads_back_as_written_and_the_scene_stays_a_scene() {
        let h = header();
        let text = to_text(&h, &Scene::default(), None);
        let back = parse_header(&text).expect("parses").expect("has a header");
        assert_eq!(back.student.as_deref(), Some("Ada \"the first\"\n\u{1b}[31m"));
        assert_eq!(
            back,
            Header {
                student: back.student.clone(),
                ..h
            }
        );
        // Every header line is a comment: the text is an ordinary scene file.
        let s = lightlab_model::scene::parse(&text, Path::new("x.toml"), None).expect("a scene");
        assert_eq!(s, Scene::default());
        // A bare scene has no header.
        assert_eq!(
            parse_header(&lightlab_model::scene::to_toml(&Scene::default(), None)),
            Ok(None)
        );
    }

    #[test]
    fn a_malformed_header_is_refused_with_its_line() {
        let text = to_text(&header(), &Scene::default(), None);
        let bad = text.replace("# step = 3", "# step = 0");
        let (line, m) = parse_header(&bad).expect_err("step 0");
        assert!(m.contains("step 0"), "{m}");
        assert!(line >= 1);
        let bad = text.replace("# step = 3", "# step = \"three\"");
        assert!(parse_header(&bad).is_err());
        let long = to_text(
            &Header {
                student: None,
                ..header()
            },
            &Scene::default(),
            None,
        )
        .replace(
            "# lightlab = ",
            &format!("# student = \"{}\"\n# lightlab = ", "x".repeat(500)),
        );
        let (_, m) = parse_header(&long).expect_err("a long name");
        assert!(m.contains("500 characters"), "{m}");
    }
}
