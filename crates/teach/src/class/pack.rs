//! The student pack (`lightlab lessons pack DIR -o PACK/`): the lesson a student receives. Each exercise's target
//! scene is left out; in its place the pack holds what grading needs:
//!
//! - the target's image at the graded size, rendered on the f64 reference exactly as
//!   `lightlab grade` renders it (`NAME-target.png`, no text chunks);
//! - the locked fields' values, which are the start scene's (the step's scene file, copied as
//!   it is);
//! - the teacher's lesson's fingerprint (`[pack]` in `lesson.toml`).
//!
//! The steps' scene and text files and the OBJ files they name are copied byte for byte;
//! `lesson.toml` is written anew (the teacher's comments are not carried over), so nothing of
//! a target scene reaches the pack.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use image::RgbImage;
use lightlab_model::files::{self, ReadError, WriteError};
use lightlab_model::scene::{Object, Scene};
use lightlab_render::compare::Thresholds;
use rayon::prelude::*;
use serde::Serialize;

use crate::grade::{self, submission};
use crate::lesson::{self, LESSON_FILE, Lesson, LessonError};

#[derive(Serialize)]
struct PackFile {
    title: String,
    pack: PackTable,
    step: Vec<PackStep>,
}

#[derive(Serialize)]
struct PackTable {
    fingerprint: String,
    lightlab: String,
}

#[derive(Serialize)]
struct PackStep {
    title: String,
    scene: String,
    text: String,
    #[serde(rename = "try", skip_serializing_if = "Vec::is_empty")]
    try_this: Vec<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    exercise: Option<PackExercise>,
}

#[derive(Serialize)]
struct PackExercise {
    target_image: String,
    fields: Vec<String>,
    size: [u32; 2],
    pass: BTreeMap<String, f64>,
}

/// The place of `file` inside the lesson folder `dir`, written with `/` (`None` outside it).
fn place(file: &Path, dir: &Path) -> Option<String> {
    let s = |p: &Path| files::identity(p).to_string_lossy().replace('\\', "/");
    let (f, d) = (s(file), s(dir));
    let rel = f.strip_prefix(d.trim_end_matches('/'))?.strip_prefix('/')?;
    (!rel.is_empty() && !rel.split('/').any(|c| c == ".." || c.is_empty())).then(|| rel.to_string())
}

fn obj_of(s: &Scene) -> Option<&Path> {
    match &s.object {
        Object::Obj { path } => Some(path),
        Object::Shape { .. } => None,
    }
}

/// The pass rule as `lesson.toml` writes it.
fn pass_table(t: &Thresholds) -> BTreeMap<String, f64> {
    let mut m = BTreeMap::new();
    let mut put = |k: &str, v: Option<f64>| {
        if let Some(v) = v {
            m.insert(k.to_string(), v);
        }
    };
    put("max_diff", t.max_diff.map(f64::from));
    put("rmse", t.rmse);
    put("share_over_1", t.share_over_1);
    put("share_over_4", t.share_over_4);
    put("flip_mean", t.flip_mean);
    put("flip_p95", t.flip_p95);
    put("flip_p99", t.flip_p99);
    m
}

/// Why a student pack cannot be made, written or read back.
#[derive(Debug, thiserror::Error)]
pub enum PackError {
    /// The teacher's lesson does not load.
    #[error(transparent)]
    Lesson(#[from] LessonError),
    /// The lesson is a student pack itself.
    #[error("{0}: this is a student pack already; pack the teacher's lesson it was made from")]
    AlreadyPack(String),
    /// A file the lesson names lies outside its folder.
    #[error("{0}: lies outside the lesson folder")]
    Outside(String),
    /// A target scene is also a step's scene or text.
    #[error("{0}: the target scene is also a step's scene or text: a pack would hold the answer")]
    TargetShown(String),
    /// The pack's `lesson.toml` cannot be written as TOML.
    #[error("the pack's lesson.toml")]
    Toml(#[source] toml::ser::Error),
    /// A target image cannot be rendered.
    #[error("{name}: the target cannot be rendered: {message}")]
    Render {
        /// The image's place in the pack.
        name: String,
        /// Why not.
        message: String,
    },
    /// A folder of the pack cannot be made.
    #[error("{0}: cannot create the folder")]
    CreateFolder(String, #[source] std::io::Error),
    /// A file of the pack cannot be written.
    #[error("{0}: cannot write")]
    Write(String, #[source] std::io::Error),
    /// A lesson file cannot be read.
    #[error(transparent)]
    Read(#[from] ReadError),
    /// The system refused a step of writing.
    #[error(transparent)]
    Io(#[from] std::io::Error),
    /// A target image cannot be written.
    #[error(transparent)]
    Png(#[from] WriteError),
    /// What was written does not load as a lesson.
    #[error("{0}: the pack written does not load")]
    NotLoading(String, #[source] LessonError),
}

/// Refuses a student pack: a pack is made from the teacher's lesson, not from another pack.
pub fn refuse_pack(l: &Lesson) -> Result<(), PackError> {
    match l.pack {
        Some(_) => Err(PackError::AlreadyPack(files::shown(&l.file))),
        None => Ok(()),
    }
}

/// The pack of a teacher's lesson, made and ready to write: its `lesson.toml`, the files
/// copied and the target images rendered.
pub struct Pack {
    /// The pack's `lesson.toml`.
    lesson_toml: String,
    /// Every file copied, as (place in the pack, source).
    copies: Vec<(String, PathBuf)>,
    /// Every target image, as (place in the pack, the image or why it cannot be rendered).
    images: Vec<(String, Result<RgbImage, String>)>,
}

impl Pack {
    /// The pack of the teacher's lesson `l`: its files checked to lie inside its folder, no
    /// target scene among the files copied, and each exercise's target image rendered on the
    /// f64 reference, in parallel (one that cannot be rendered is refused by [`Pack::write_into`]).
    pub fn new(l: &Lesson) -> Result<Pack, PackError> {
        refuse_pack(l)?;
        let root = l.dir.clone();
        let inside = |p: &Path| place(p, &root).ok_or_else(|| PackError::Outside(files::shown(p)));
        let mut copies: Vec<(String, PathBuf)> = Vec::new();
        fn add(copies: &mut Vec<(String, PathBuf)>, rel: String, from: &Path) {
            if !copies.iter().any(|(r, _)| *r == rel) {
                copies.push((rel, from.to_path_buf()));
            }
        }
        let mut steps = Vec::new();
        let mut images: Vec<(String, usize)> = Vec::new();
        for (i, s) in l.steps.iter().enumerate() {
            let scene = inside(&s.scene_path)?;
            let text = inside(&s.text_path)?;
            add(&mut copies, scene.clone(), &s.scene_path);
            add(&mut copies, text.clone(), &s.text_path);
            if let Some(o) = obj_of(&s.scene) {
                add(&mut copies, inside(o)?, o);
            }
            let exercise = match &s.exercise {
                None => None,
                Some(ex) => {
                    let target = inside(&ex.target_path)?;
                    let stem = target.strip_suffix(".toml").unwrap_or(&target).to_string();
                    let mut name = format!("{stem}.png");
                    let mut k = 2;
                    while copies.iter().any(|(r, _)| *r == name) || images.iter().any(|(r, _)| *r == name) {
                        name = format!("{stem}-{k}.png");
                        k += 1;
                    }
                    images.push((name.clone(), i));
                    Some(PackExercise {
                        target_image: name,
                        fields: ex.fields.iter().map(|f| f.to_string()).collect(),
                        size: ex.size,
                        pass: pass_table(&ex.pass),
                    })
                }
            };
            steps.push(PackStep {
                title: s.title.clone(),
                scene,
                text,
                try_this: s.try_this.clone(),
                exercise,
            });
        }
        // A file of the pack may not be a target scene, whatever else names it.
        for s in &l.steps {
            if let Some(ex) = &s.exercise
                && let Some(t) = place(&ex.target_path, &root)
                && copies.iter().any(|(r, _)| *r == t)
            {
                return Err(PackError::TargetShown(files::shown(&ex.target_path)));
            }
        }
        let lesson_toml = lesson_toml(l, steps)?;
        let images = images
            .par_iter()
            .map(|(name, i)| {
                let ex = l.steps[*i].exercise.as_ref().expect("an exercise step");
                (name.clone(), grade::target_image(ex).map_err(|e| e.to_string()))
            })
            .collect();
        Ok(Pack {
            lesson_toml,
            copies,
            images,
        })
    }

    /// How many files the pack holds (its `lesson.toml` among them).
    pub fn file_count(&self) -> usize {
        self.copies.len() + self.images.len() + 1
    }

    /// How many target images the pack holds.
    pub fn image_count(&self) -> usize {
        self.images.len()
    }

    /// Writes the pack's files into the folder `staging`, which becomes the folder `out`
    /// (named in messages): `lesson.toml`, the files copied byte for byte, then the target
    /// images as PNG (no text chunks).
    pub fn write_into(&self, staging: &Path, out: &Path) -> Result<(), PackError> {
        let write = |rel: &str, bytes: &[u8]| -> Result<(), PackError> {
            let to = staging.join(rel);
            if let Some(p) = to.parent() {
                std::fs::create_dir_all(p).map_err(|e| PackError::CreateFolder(files::shown(p), e))?;
            }
            std::fs::write(&to, bytes).map_err(|e| PackError::Write(files::shown(&out.join(rel)), e))
        };
        write(LESSON_FILE, self.lesson_toml.as_bytes())?;
        for (rel, from) in &self.copies {
            let limit = if rel.to_ascii_lowercase().ends_with(".obj") {
                lightlab_model::mesh::MAX_OBJ_BYTES
            } else {
                submission::MAX_FILE_BYTES
            };
            let bytes = files::read(from, limit, "lesson file")?;
            write(rel, &bytes)?;
        }
        for (name, img) in &self.images {
            let img = img.as_ref().map_err(|e| PackError::Render {
                name: name.clone(),
                message: e.clone(),
            })?;
            let to = staging.join(name);
            if let Some(p) = to.parent() {
                std::fs::create_dir_all(p)?;
            }
            lightlab_render::output::write_png_rgb8(&to, img.width(), img.height(), img.as_raw())?;
        }
        Ok(())
    }
}

/// The pack written at `out`, loaded back as a lesson.
pub fn load_written(out: &Path) -> Result<Lesson, PackError> {
    lesson::load(out).map_err(|e| PackError::NotLoading(files::shown(out), e))
}

/// The pack's `lesson.toml`.
fn lesson_toml(l: &Lesson, step: Vec<PackStep>) -> Result<String, PackError> {
    let file = PackFile {
        title: l.title.clone(),
        pack: PackTable {
            fingerprint: l.fingerprint.clone(),
            lightlab: submission::VERSION.to_string(),
        },
        step,
    };
    let body = toml::to_string(&file).map_err(PackError::Toml)?;
    Ok(format!(
        "# A student pack made by `lightlab lessons pack` from the teacher's lesson (docs/class.md).\n\
         # Its exercises hold their targets' images, not the target scenes.\n{body}"
    ))
}
