//! The lesson's top level, its `[pack]` table and each step, checked into a [`Lesson`].

use std::path::Path;

use toml::Spanned;

use super::read::read_text;
use super::{LessonDiagnostics, MAX_STEPS, RawLesson, RawPack, RawStep};
use crate::lesson::{Lesson, Step};
use lightlab_model::{files, scene};

impl LessonDiagnostics<'_> {
    pub(super) fn lesson(&mut self, raw: RawLesson, path: &Path, dir: &Path) -> Lesson {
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
            pack: pack.map(|(_, lightlab)| crate::lesson::Pack { lightlab }),
        }
    }

    /// A pack's `[pack]` table: the teacher's lesson's fingerprint and the lightlab that made
    /// it.
    pub(super) fn pack(&mut self, raw: &Spanned<RawPack>) -> Option<(String, String)> {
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
            Some(f) if !crate::lesson::fingerprint::is_well_formed(f.get_ref()) => {
                self.push(
                    f.span(),
                    "pack.fingerprint",
                    format!(
                        "`{}` is not a fingerprint: it is `{}` and 64 lower-case hex digits",
                        f.get_ref(),
                        crate::lesson::fingerprint::PREFIX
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

    pub(super) fn step(&mut self, i: usize, raw: &Spanned<RawStep>, dir: &Path) -> Option<Step> {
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
}
