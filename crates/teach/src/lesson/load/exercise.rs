//! A step's `[step.exercise]`, checked against the step's scene.

use std::path::{Path, PathBuf};

use toml::Spanned;

use super::read::read_target_image;
use super::{LessonDiagnostics, RawExercise};
use crate::lesson::exercise::{self, Exercise, Target};
use lightlab_model::fields::{self, FieldPath};
use lightlab_model::{files, scene};
use lightlab_render::compare::Thresholds;

impl LessonDiagnostics<'_> {
    /// An exercise's `size`: the graded image's width and height (default
    /// [`exercise::DEFAULT_SIZE`] a side); `None`, with the problem recorded, when out of range.
    pub(super) fn exercise_size(&mut self, i: usize, r: &RawExercise) -> Option<[u32; 2]> {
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
    pub(super) fn exercise(
        &mut self,
        i: usize,
        raw: &Spanned<RawExercise>,
        start: &scene::Scene,
        dir: &Path,
    ) -> Option<Exercise> {
        let at = raw.span();
        let r = raw.get_ref();
        let key = |k: &str| format!("step[{i}].exercise.{k}");
        let before = self.diagnostics.problems.len();
        let (target, size) = self.exercise_target(i, raw, dir);
        let fields = self.exercise_fields(i, raw, start);
        let pass = self.exercise_pass(i, raw);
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

    /// The exercise's target (a scene for a teacher's lesson, an image of the exercise's size
    /// for a student pack) and its path, and that size; `None` for either, with the problems
    /// recorded in the order the file is read: the target's name, the size, the target itself.
    fn exercise_target(
        &mut self,
        i: usize,
        raw: &Spanned<RawExercise>,
        dir: &Path,
    ) -> (Option<(Target, PathBuf)>, Option<[u32; 2]>) {
        let at = raw.span();
        let r = raw.get_ref();
        let key = |k: &str| format!("step[{i}].exercise.{k}");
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
        (target, size)
    }

    /// The fields the student may change, each checked against the step's scene `start`.
    fn exercise_fields(&mut self, i: usize, raw: &Spanned<RawExercise>, start: &scene::Scene) -> Vec<FieldPath> {
        let at = raw.span();
        let r = raw.get_ref();
        let key = |k: &str| format!("step[{i}].exercise.{k}");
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
        fields
    }

    /// The pass rule's limits.
    fn exercise_pass(&mut self, i: usize, raw: &Spanned<RawExercise>) -> Thresholds {
        let at = raw.span();
        let r = raw.get_ref();
        let key = |k: &str| format!("step[{i}].exercise.{k}");
        let mut pass = Thresholds::default();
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
        pass
    }
}
