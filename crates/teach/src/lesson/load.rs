//! Reading `lesson.toml`: TOML → raw spanned structs → a validated [`Lesson`], with every
//! problem located by line, column and key.

use std::ops::Range;
use std::path::{Path, PathBuf};

use serde::Deserialize;
use toml::Spanned;

use super::exercise::{self, Exercise, Target};
use super::{Lesson, LessonError, LessonProblem, Step};
use lightlab_model::fields::{self, FieldPath};
use lightlab_model::files::{self, ReadProblem};
use lightlab_model::scene;
use lightlab_model::scene::diagnostics::Diagnostics;
use lightlab_render::output::{PngLimits, check_png};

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

    fn lesson(&mut self, raw: RawLesson, path: &Path, dir: &Path) -> Lesson {
        let title = match &raw.title {
            None => {
                self.push(
                    0..0,
                    "title",
                    "missing: the lesson needs a title (title = \"...\")".into(),
                    None,
                );
                String::new()
            }
            Some(t) if t.get_ref().trim().is_empty() => {
                self.push(t.span(), "title", "must not be empty".into(), None);
                String::new()
            }
            Some(t) => t.get_ref().trim().to_string(),
        };
        let pack = raw.pack.as_ref().and_then(|p| self.pack(p));
        self.pack = raw.pack.is_some();
        if raw.step.is_empty() {
            self.push(
                0..0,
                "step",
                "the lesson has no steps; add one [[step]] table per step".into(),
                None,
            );
        }
        if raw.step.len() > MAX_STEPS {
            let at = raw.step[MAX_STEPS].span();
            self.push(
                at,
                "step",
                format!("{} steps; a lesson may have at most {MAX_STEPS}", raw.step.len()),
                None,
            );
        }
        let mut steps = Vec::new();
        for (i, s) in raw.step.iter().enumerate().take(MAX_STEPS) {
            if let Some(step) = self.step(i, s, dir) {
                steps.push(step);
            }
        }
        let fingerprint = pack.as_ref().map(|(f, _)| f.clone()).unwrap_or_default();
        Lesson {
            title,
            dir: dir.to_path_buf(),
            file: path.to_path_buf(),
            steps,
            fingerprint,
            pack: pack.map(|(_, lightlab)| super::Pack { lightlab }),
        }
    }

    /// A pack's `[pack]` table: the teacher's lesson's fingerprint and the lightlab that made
    /// it.
    fn pack(&mut self, raw: &Spanned<RawPack>) -> Option<(String, String)> {
        let r = raw.get_ref();
        let fingerprint = match &r.fingerprint {
            None => {
                self.push(
                    raw.span(),
                    "pack.fingerprint",
                    "missing: a student pack names the fingerprint of the teacher's lesson it was made from (`lightlab lessons pack` writes it)".into(),
                    None,
                );
                None
            }
            Some(f) if !super::fingerprint::is_well_formed(f.get_ref()) => {
                self.push(
                    f.span(),
                    "pack.fingerprint",
                    format!(
                        "`{}` is not a fingerprint: it is `{}` and 64 lower-case hex digits",
                        f.get_ref(),
                        super::fingerprint::PREFIX
                    ),
                    None,
                );
                None
            }
            Some(f) => Some(f.get_ref().clone()),
        };
        let lightlab = r
            .lightlab
            .as_ref()
            .map(|v| v.get_ref().trim().to_string())
            .unwrap_or_default();
        fingerprint.map(|f| (f, lightlab))
    }

    fn step(&mut self, i: usize, raw: &Spanned<RawStep>, dir: &Path) -> Option<Step> {
        let at = raw.span();
        let r = raw.get_ref();
        let key = |k: &str| format!("step[{i}].{k}");
        let title = self.required(r.title.as_ref(), at.clone(), &key("title"), "a title (title = \"...\")");
        let scene_name = self.required(
            r.scene.as_ref(),
            at.clone(),
            &key("scene"),
            "a scene file (scene = \"NAME.toml\")",
        );
        let text_name = self.required(
            r.text.as_ref(),
            at.clone(),
            &key("text"),
            "a text file (text = \"NAME.md\")",
        );

        let mut try_this = Vec::new();
        if let Some(list) = &r.try_this {
            for (j, t) in list.get_ref().iter().enumerate() {
                if t.get_ref().trim().is_empty() {
                    self.push(
                        t.span(),
                        &format!("step[{i}].try[{j}]"),
                        "must not be empty".into(),
                        None,
                    );
                } else {
                    try_this.push(t.get_ref().trim().to_string());
                }
            }
        }

        let scene = scene_name.zip(r.scene.as_ref()).and_then(|(name, v)| {
            let p = self.confined(v.span(), &key("scene"), "scene file", dir, &name)?;
            if !files::is_file(&p) {
                self.push(
                    v.span(),
                    &key("scene"),
                    format!(
                        "scene file {} does not exist or is not a file (looked for {})",
                        files::shown(Path::new(&name)),
                        files::shown(&p)
                    ),
                    None,
                );
                return None;
            }
            match scene::load_in(&p, &self.root) {
                Ok(s) => Some((s, p)),
                Err(e) => {
                    let what = match &e {
                        scene::SceneError::Invalid { problems, .. } if problems.len() == 1 => "an error".to_string(),
                        scene::SceneError::Invalid { problems, .. } => format!("{} errors", problems.len()),
                        _ => "an error".to_string(),
                    };
                    self.push(
                        v.span(),
                        &key("scene"),
                        format!("scene file {} has {what}:", files::shown(Path::new(&name))),
                        Some(e),
                    );
                    None
                }
            }
        });

        let text = text_name.zip(r.text.as_ref()).and_then(|(name, v)| {
            let p = self.confined(v.span(), &key("text"), "text file", dir, &name)?;
            match read_text(&p) {
                Ok(t) => Some((t, p)),
                Err(why) => {
                    let name = files::shown(Path::new(&name));
                    self.push(v.span(), &key("text"), format!("text file {name} {why}"), None);
                    None
                }
            }
        });

        let (title, (scene, scene_path), (text, text_path)) = (title?, scene?, text?);
        let exercise = match &r.exercise {
            None => None,
            Some(e) => Some(self.exercise(i, e, &scene, dir)?),
        };
        Some(Step {
            title,
            scene,
            scene_path,
            text,
            text_path,
            try_this,
            exercise,
        })
    }

    /// An exercise's `size`: the graded image's width and height (default
    /// [`exercise::DEFAULT_SIZE`] a side); `None`, with the problem recorded, when out of range.
    fn exercise_size(&mut self, i: usize, r: &RawExercise) -> Option<[u32; 2]> {
        let key = |k: &str| format!("step[{i}].exercise.{k}");
        let mut size = [exercise::DEFAULT_SIZE; 2];
        if let Some(v) = &r.size {
            let ok = v.get_ref().len() == 2
                && v.get_ref()
                    .iter()
                    .all(|n| (i64::from(exercise::MIN_SIZE)..=i64::from(exercise::MAX_SIZE)).contains(n.get_ref()));
            if ok {
                size = [0, 1].map(|k| *v.get_ref()[k].get_ref() as u32);
            } else {
                self.push(
                    v.span(),
                    &key("size"),
                    format!(
                        "must be [width, height] in pixels, each {} to {}",
                        exercise::MIN_SIZE,
                        exercise::MAX_SIZE
                    ),
                    None,
                );
                return None;
            }
        }
        Some(size)
    }

    /// A step's `[step.exercise]`: its target scene, free fields, pass rule and size, checked
    /// against the step's scene (where the student starts).
    fn exercise(&mut self, i: usize, raw: &Spanned<RawExercise>, start: &scene::Scene, dir: &Path) -> Option<Exercise> {
        let at = raw.span();
        let r = raw.get_ref();
        let key = |k: &str| format!("step[{i}].exercise.{k}");
        let before = self.diagnostics.problems.len();
        // A teacher's lesson names target scenes; a student pack names target images only.
        let (wanted, refused) = if self.pack {
            (&r.target_image, &r.target)
        } else {
            (&r.target, &r.target_image)
        };
        if let Some(v) = refused {
            let message = if self.pack {
                "a student pack holds no target scene (its answers): name the target's image with `target_image`"
            } else {
                "`target_image` is for student packs (a lesson with a `[pack]` table); a teacher's lesson names its target scene with `target`"
            };
            let k = if self.pack { "target" } else { "target_image" };
            self.push(v.span(), &key(k), message.into(), None);
        }
        let target_name = match wanted.as_ref() {
            None if self.pack => {
                self.push(
                    at.clone(),
                    &key("target_image"),
                    "missing: an exercise of a student pack needs its target's image (target_image = \"NAME.png\")"
                        .into(),
                    None,
                );
                None
            }
            None => {
                self.push(
                    at.clone(),
                    &key("target"),
                    "missing: an exercise needs a target scene (target = \"NAME.toml\")".into(),
                    None,
                );
                None
            }
            Some(t) => self.required(Some(t), at.clone(), &key("target"), "a target"),
        };
        let size = self.exercise_size(i, r);
        let target = target_name.zip(wanted.as_ref()).and_then(|(name, v)| {
            if self.pack {
                let k = key("target_image");
                let p = self.confined(v.span(), &k, "target image", dir, &name)?;
                return match read_target_image(&p, size) {
                    Ok(img) => Some((Target::Image(img), p)),
                    Err(why) => {
                        let shown = files::shown(Path::new(&name));
                        self.push(v.span(), &k, format!("target image {shown} {why}"), None);
                        None
                    }
                };
            }
            let p = self.confined(v.span(), &key("target"), "target scene", dir, &name)?;
            match scene::load_in(&p, &self.root) {
                Ok(s) => Some((Target::Scene(Box::new(s)), p)),
                Err(e) => {
                    let shown = files::shown(Path::new(&name));
                    let msg = if files::is_file(&p) {
                        format!("target scene {shown} has errors:")
                    } else {
                        format!(
                            "target scene {shown} does not exist or is not a file (looked for {})",
                            files::shown(&p)
                        )
                    };
                    self.push(v.span(), &key("target"), msg, files::is_file(&p).then_some(e));
                    None
                }
            }
        });

        let mut fields = Vec::new();
        match &r.fields {
            None => self.push(
                at.clone(),
                &key("fields"),
                "missing: an exercise names the fields the student may change (fields = [\"material.diffuse\"])".into(),
                None,
            ),
            Some(list) if list.get_ref().is_empty() => self.push(
                list.span(),
                &key("fields"),
                "must name at least one field the student may change".into(),
                None,
            ),
            Some(list) => {
                for (j, f) in list.get_ref().iter().enumerate() {
                    let k = format!("step[{i}].exercise.fields[{j}]");
                    match FieldPath::parse(f.get_ref()) {
                        Err(e) => self.push(f.span(), &k, e, None),
                        Ok(p) if !p.can_be_free() => self.push(
                            f.span(),
                            &k,
                            format!(
                                "`{p}` cannot be free: the object, the number of lights and a light's type stay as the step's scene has them"
                            ),
                            None,
                        ),
                        Ok(p) if p.get(start).is_none() => self.push(
                            f.span(),
                            &k,
                            format!("the step's scene has no `{p}` (no such light, or a light of a kind without it)"),
                            None,
                        ),
                        Ok(p) if fields.contains(&p) => self.push(f.span(), &k, format!("`{p}` is listed twice"), None),
                        Ok(p) => fields.push(p),
                    }
                }
            }
        }

        let mut pass = lightlab_render::compare::Thresholds::default();
        match &r.pass {
            None => self.push(
                at.clone(),
                &key("pass"),
                "missing: an exercise needs a pass rule (pass = { flip_mean = 0.02, max_diff = 8 })".into(),
                None,
            ),
            Some(rule) => {
                for (name, v) in rule.get_ref() {
                    if let Err(e) = exercise::set_limit(&mut pass, name, *v.get_ref()) {
                        self.push(v.span(), &format!("step[{i}].exercise.pass.{name}"), e, None);
                    }
                }
                if rule.get_ref().is_empty() {
                    self.push(
                        rule.span(),
                        &key("pass"),
                        format!("must set at least one limit: {}", exercise::RULE_KEYS.join(", ")),
                        None,
                    );
                }
            }
        }

        let (target, target_path) = target?;
        let size = size?;
        if self.diagnostics.problems.len() > before {
            return None;
        }
        // The exercise must be solvable within its fields: the target may differ from the
        // start only there (a pack's target is an image: the pack was checked when made).
        let locked = match &target {
            Target::Scene(t) => fields::locked_changes(start, t, &fields),
            Target::Image(_) => Vec::new(),
        };
        if !locked.is_empty() {
            let names: Vec<String> = locked.iter().map(|p| format!("`{p}`")).collect();
            self.push(
                r.target.as_ref().map(|t| t.span()).unwrap_or(at),
                &key("target"),
                format!(
                    "the target differs from the step's scene in {}, which the student may not change (add it to `fields`, or make the two scenes agree)",
                    names.join(", ")
                ),
                None,
            );
            return None;
        }
        Some(Exercise {
            target,
            target_path,
            fields,
            pass,
            size,
        })
    }
}

/// Reads a pack's target image: a PNG of exactly `size` pixels (RGB, 8 bits a channel; other
/// PNG colour types are read as RGB), or says why not (completing "target image NAME ...").
fn read_target_image(p: &Path, size: Option<[u32; 2]>) -> Result<image::RgbImage, String> {
    let bytes = files::read(p, exercise::MAX_IMAGE_BYTES, "target image").map_err(|e| match e.problem {
        ReadProblem::Io(reason) => format!("cannot be read: {reason} (looked for {})", files::shown(p)),
        other => format!("cannot be read: {other}"),
    })?;
    let limits = PngLimits {
        max_side: exercise::MAX_SIZE,
        max_pixels: exercise::MAX_SIZE as u64 * exercise::MAX_SIZE as u64,
    };
    let img = check_png(&bytes, limits)
        .and_then(|png| png.decode_rgb8())
        .map_err(|e| format!("is not a PNG image of at most {0}x{0} pixels: {e}", exercise::MAX_SIZE))?;
    if let Some([w, h]) = size
        && img.dimensions() != (w, h)
    {
        return Err(format!(
            "is {}x{} pixels; the exercise grades at {w}x{h} (`size`)",
            img.width(),
            img.height()
        ));
    }
    Ok(img)
}

/// Reads a step's Markdown text, or says why not (completing "text file NAME ...").
fn read_text(p: &Path) -> Result<String, String> {
    let bytes = files::read(p, MAX_FILE_BYTES, "text file").map_err(|e| match e.problem {
        ReadProblem::Io(reason) => format!("cannot be read: {reason} (looked for {})", files::shown(p)),
        ReadProblem::TooLarge { .. } => format!("is too large: {}", e.problem),
        other => format!("cannot be read: {other}"),
    })?;
    String::from_utf8(bytes.into_owned()).map_err(|e| {
        format!(
            "is not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        )
    })
}
