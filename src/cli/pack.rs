//! `lightlab lessons pack DIR -o PACK/`: the lesson a student receives. Each exercise's target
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
use std::process::ExitCode;

use anyhow::Context;
use lightlab::files;
use lightlab::lesson::{self, LESSON_FILE, Lesson};
use lightlab::scene::{Object, Scene};
use rayon::prelude::*;
use serde::Serialize;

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
fn pass_table(t: &lightlab::compare::Thresholds) -> BTreeMap<String, f64> {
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

/// Writes the pack of the teacher's lesson `arg` into the new folder `out`.
pub fn run(arg: &Path, out: &Path) -> anyhow::Result<ExitCode> {
    let l = lesson::open(arg)?;
    if l.pack.is_some() {
        anyhow::bail!(
            "{}: this is a student pack already; pack the teacher's lesson it was made from",
            files::shown(&l.file)
        );
    }
    if l.steps.iter().all(|s| s.exercise.is_none()) {
        eprintln!(
            "lightlab: warning: {}: the lesson has no exercises; the pack is a copy of it",
            lightlab::text::path(&l.file)
        );
    }
    let root = l.dir.clone();
    let inside =
        |p: &Path| place(p, &root).with_context(|| format!("{}: lies outside the lesson folder", files::shown(p)));
    // Every file copied, as (place in the pack, source), and every image to render.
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
            anyhow::bail!(
                "{}: the target scene is also a step's scene or text: a pack would hold the answer",
                files::shown(&ex.target_path)
            );
        }
    }
    let toml_text = lesson_toml(&l, steps)?;
    let rendered: Vec<(String, anyhow::Result<image::RgbImage>)> = images
        .par_iter()
        .map(|(name, i)| {
            let ex = l.steps[*i].exercise.as_ref().expect("an exercise step");
            let img = lightlab::grade::target_image(ex).map_err(anyhow::Error::from);
            (name.clone(), img)
        })
        .collect();
    let count = copies.len() + rendered.len() + 1;
    super::new_folder::write_folder(out, |staging| {
        let write = |rel: &str, bytes: &[u8]| -> anyhow::Result<()> {
            let to = staging.join(rel);
            if let Some(p) = to.parent() {
                std::fs::create_dir_all(p).with_context(|| format!("{}: cannot create the folder", files::shown(p)))?;
            }
            std::fs::write(&to, bytes).with_context(|| format!("{}: cannot write", files::shown(&out.join(rel))))
        };
        write(LESSON_FILE, toml_text.as_bytes())?;
        for (rel, from) in &copies {
            let limit = if rel.to_ascii_lowercase().ends_with(".obj") {
                lightlab::mesh::MAX_OBJ_BYTES
            } else {
                lightlab::grade::submission::MAX_FILE_BYTES
            };
            let bytes = files::read(from, limit, "lesson file")?;
            write(rel, &bytes)?;
        }
        for (name, img) in &rendered {
            let img = img
                .as_ref()
                .map_err(|e| anyhow::anyhow!("{name}: the target cannot be rendered: {e}"))?;
            let to = staging.join(name);
            if let Some(p) = to.parent() {
                std::fs::create_dir_all(p)?;
            }
            lightlab::output::write_png_rgb8(&to, img.width(), img.height(), img.as_raw())?;
        }
        Ok(())
    })?;
    // What was written loads as a pack.
    let packed = lesson::load(out).with_context(|| format!("{}: the pack written does not load", files::shown(out)))?;
    debug_assert_eq!(packed.fingerprint, l.fingerprint);
    eprintln!(
        "lightlab: wrote the student pack of \"{}\" ({count} files, {} target images, fingerprint {}) into {}; hand it out, and grade with --exercise {} or the teacher's folder",
        lightlab::text::escape(&l.title),
        rendered.len(),
        lesson::fingerprint::short(&l.fingerprint),
        files::shown(out),
        files::shown(out)
    );
    Ok(ExitCode::SUCCESS)
}

/// The pack's `lesson.toml`.
fn lesson_toml(l: &Lesson, step: Vec<PackStep>) -> anyhow::Result<String> {
    let file = PackFile {
        title: l.title.clone(),
        pack: PackTable {
            fingerprint: l.fingerprint.clone(),
            lightlab: lightlab::grade::submission::VERSION.to_string(),
        },
        step,
    };
    let body = toml::to_string(&file).context("the pack's lesson.toml")?;
    Ok(format!(
        "# A student pack made by `lightlab lessons pack` from the teacher's lesson (docs/class.md).\n\
         # Its exercises hold their targets' images, not the target scenes.\n{body}"
    ))
}
