//! The exercise of a lesson step: the target's image beside the student's, both rendered on
//! the f64 CPU reference at the exercise's size (exactly what `lightlab grade` compares), the
//! live score with how far each figure is from its limit, "Solved" once the rule holds,
//! direction-only hints, and the fields the student may change (the shell locks the rest).

use std::path::{Path, PathBuf};

use egui::{Color32, RichText, TextureHandle, TextureOptions, Ui};
use image::RgbImage;

use super::action::Action;
use super::theme;
use lightlab_model::scene::Scene;
use lightlab_teach::grade::{self, Grade};
use lightlab_teach::lesson::{Exercise, FieldPath, Step};

/// Which part of an exercise [`ExerciseView::show`] draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExercisePart {
    /// The target's and the student's images (kept in view above the step's scrolled text).
    Images,
    /// The score, "Solved" or the hints, the free fields and Reset (scrolled with the text).
    Score,
}

/// What a figure of the score measures, in words (shown on hover).
pub fn explain_figure(name: &str) -> &'static str {
    match name {
        "max_diff" => {
            "The largest difference between the two images at any one pixel and colour channel, in 8-bit steps (0 to 255): 0 means no pixel differs at all."
        }
        "rmse" => {
            "Root-mean-square difference over every pixel and channel, in 8-bit steps: a typical pixel's difference, large errors weighing more."
        }
        "share_over_1" => "The share of pixels (0 to 1) with some channel more than 1 step off.",
        "share_over_4" => "The share of pixels (0 to 1) with some channel more than 4 steps off.",
        "flip_mean" => {
            "NVIDIA's FLIP: how different the images look to a viewer, averaged over the image (0: identical, 1: as different as can be)."
        }
        "flip_p95" => "FLIP's per-pixel difference that 95 % of the pixels stay under (0 to 1).",
        "flip_p99" => "FLIP's per-pixel difference that 99 % of the pixels stay under (0 to 1).",
        _ => "A figure of the comparison between your image and the target's.",
    }
}

/// The colour of "Solved".
const SOLVED: Color32 = theme::EXERCISE_SOLVED;
/// The colour of a figure past its limit.
const OVER: Color32 = theme::EXERCISE_OVER;

/// The exercise part's state: the exercise of the step shown, if it has one.
#[derive(Default)]
pub struct ExerciseView {
    active: Option<Active>,
    /// The student's name typed in the step panel, written into a submission by Hand in.
    pub student: String,
}

/// An exercise being worked on.
struct Active {
    /// The lesson file and step index it belongs to.
    key: (PathBuf, usize),
    exercise: Exercise,
    /// The step's scene: where the student starts, and what the locked fields hold.
    start: Scene,
    /// The target's image (or why it could not be rendered).
    target: Result<RgbImage, String>,
    target_texture: Option<TextureHandle>,
    scored: Option<Scored>,
}

/// The student's scene as last scored.
struct Scored {
    scene: Scene,
    image: RgbImage,
    grade: Result<Grade, String>,
    hints: Vec<String>,
    texture: Option<TextureHandle>,
}

impl ExerciseView {
    /// Follows the lesson: `step` is the step shown (the lesson file, its index and the step),
    /// `None` when no lesson is open. A step with an exercise starts it (its target rendered
    /// once); any other step ends it. True when an exercise has just started.
    pub fn sync(&mut self, step: Option<(&Path, usize, &Step)>) -> bool {
        let Some((file, index, step)) = step else {
            self.active = None;
            return false;
        };
        let Some(exercise) = &step.exercise else {
            self.active = None;
            return false;
        };
        if self
            .active
            .as_ref()
            .is_some_and(|a| a.key.0 == file && a.key.1 == index)
        {
            return false;
        }
        let target = grade::target_image(exercise).map_err(|e| e.to_string());
        self.active = Some(Active {
            key: (file.to_path_buf(), index),
            exercise: exercise.clone(),
            start: step.scene.clone(),
            target,
            target_texture: None,
            scored: None,
        });
        true
    }

    /// The lesson file and step (0-based) of the exercise open, for its saved attempt.
    pub fn key(&self) -> Option<(String, usize)> {
        self.active.as_ref().map(|a| (a.key.0.display().to_string(), a.key.1))
    }

    /// The exercise's start scene and the fields the student may change, while one is open.
    pub fn locks(&self) -> Option<(&Scene, &[FieldPath])> {
        self.active.as_ref().map(|a| (&a.start, a.exercise.fields.as_slice()))
    }

    /// The fields the student may change, while an exercise is open.
    pub fn free_fields(&self) -> Option<Vec<FieldPath>> {
        self.active.as_ref().map(|a| a.exercise.fields.clone())
    }

    /// The last grade of the student's scene (after [`ExerciseView::score`]).
    pub fn grade(&self) -> Option<&Grade> {
        self.active.as_ref()?.scored.as_ref()?.grade.as_ref().ok()
    }

    /// Whether the student's scene, as last scored, passes.
    pub fn solved(&self) -> bool {
        self.grade().is_some_and(Grade::passed)
    }

    /// The hints for the scene as last scored.
    pub fn hints(&self) -> &[String] {
        match self.active.as_ref().and_then(|a| a.scored.as_ref()) {
            Some(s) => &s.hints,
            None => &[],
        }
    }

    /// Grades `scene` against the target unless it was graded as it is already.
    pub fn score(&mut self, scene: &Scene) {
        let Some(a) = &mut self.active else { return };
        if a.scored.as_ref().is_some_and(|s| s.scene == *scene) {
            return;
        }
        let Ok(target) = &a.target else { return };
        let size = a.exercise.size;
        let (image, grade) = match grade::render(scene, size, "submitted") {
            Ok(img) => {
                let g = grade::grade_images(target, &img, &a.exercise.pass).map_err(|e| e.to_string());
                (img, g)
            }
            Err(e) => (RgbImage::new(size[0], size[1]), Err(e.to_string())),
        };
        let hints = match &grade {
            Ok(g) if !g.passed() => grade::exercise_hints(&a.exercise, scene),
            _ => Vec::new(),
        };
        a.scored = Some(Scored {
            scene: scene.clone(),
            image,
            grade,
            hints,
            texture: None,
        });
    }

    /// Draws `part` of the exercise (nothing when the step has none): the two images side by
    /// side ([`ExercisePart::Images`], kept in view above the scrolled text), or the score, "Solved"
    /// with the next step or the hints, the free fields and Reset ([`ExercisePart::Score`]). `scene`
    /// is the student's; `scale` the text scale (presentation mode is larger); `has_next`
    /// whether the lesson has a step after this one. Returns Reset or Next when pressed.
    pub fn show(
        &mut self,
        ui: &mut Ui,
        scene: &Scene,
        scale: f32,
        part: ExercisePart,
        has_next: bool,
    ) -> Option<Action> {
        self.score(scene);
        match part {
            ExercisePart::Images => {
                self.images(ui, scale);
                None
            }
            ExercisePart::Score => self.score_part(ui, scale, has_next),
        }
    }

    fn images(&mut self, ui: &mut Ui, scale: f32) {
        let Some(a) = self.active.as_mut() else { return };
        ui.add_space(6.0 * scale);
        ui.label(
            RichText::new("Exercise: match the target")
                .size(17.0 * scale)
                .strong()
                .color(theme::ACCENT),
        )
        .on_hover_text("Change the free fields until your image is close enough to the target's by every figure below");
        let [w, h] = a.exercise.size;
        let gap = 8.0;
        // At most about a fifth of the height left, so that the text below keeps its room.
        let side = ((ui.available_width() - gap) / 2.0)
            .min(w as f32 * scale)
            .min(ui.available_height() * 0.22)
            .max(32.0);
        let shown = egui::vec2(side, side * h as f32 / w as f32);
        let target_tex = match &a.target {
            Ok(img) => Some(
                a.target_texture
                    .get_or_insert_with(|| texture(ui.ctx(), "exercise-target", img))
                    .clone(),
            ),
            Err(e) => {
                ui.colored_label(OVER, format!("The target cannot be rendered: {e}"));
                None
            }
        };
        let yours_tex = a.scored.as_mut().map(|s| {
            s.texture
                .get_or_insert_with(|| texture(ui.ctx(), "exercise-yours", &s.image))
                .clone()
        });
        ui.horizontal(|ui| {
            ui.spacing_mut().item_spacing.x = gap;
            for (name, tex) in [("Target", &target_tex), ("Yours", &yours_tex)] {
                ui.vertical(|ui| {
                    ui.label(RichText::new(name).size(13.0 * scale).strong());
                    if let Some(t) = tex {
                        ui.add(egui::Image::new((t.id(), shown)))
                            .on_hover_text(format!("{w}x{h}, the f64 CPU reference, as lightlab grade renders it"));
                    }
                });
            }
        });
    }

    fn score_part(&mut self, ui: &mut Ui, scale: f32, has_next: bool) -> Option<Action> {
        let student = &mut self.student;
        let a = self.active.as_mut()?;
        let mut action = None;
        if let Some(s) = &a.scored {
            match &s.grade {
                Ok(g) => score_table(ui, g, scale),
                Err(e) => {
                    ui.colored_label(OVER, format!("Your scene cannot be graded: {e}"));
                }
            }
            let passed = s.grade.as_ref().is_ok_and(Grade::passed);
            if passed {
                ui.horizontal_wrapped(|ui| {
                    ui.label(RichText::new("Solved").size(20.0 * scale).strong().color(SOLVED));
                    if has_next
                        && ui
                            .button(RichText::new("Next step →").size(15.0 * scale))
                            .on_hover_text("On to the next step (→ or PageDown)")
                            .clicked()
                    {
                        action = Some(Action::Step(crate::action::StepMove::Next));
                    }
                });
            } else {
                ui.label(RichText::new("Not yet").size(15.0 * scale).strong().color(OVER));
                for hint in &s.hints {
                    ui.label(RichText::new(format!("- {hint}")).size(14.0 * scale));
                }
            }
        }
        let free: Vec<String> = a.exercise.fields.iter().map(|f| f.to_string()).collect();
        ui.label(
            RichText::new(format!(
                "You may change {}; everything else is locked.",
                free.join(", ")
            ))
            .size(13.0 * scale)
            .color(ui.visuals().weak_text_color()),
        );
        if ui
            .button(RichText::new("Reset the exercise").size(14.0 * scale))
            .on_hover_text("Back to the exercise's start (r)")
            .clicked()
        {
            action = Some(Action::Reset);
        }
        ui.horizontal_wrapped(|ui| {
            let label = ui
                .label(RichText::new("Your name").size(13.0 * scale))
                .on_hover_text("Written into the submission Hand in saves (optional)");
            ui.add(
                egui::TextEdit::singleline(student)
                    .hint_text("optional")
                    .char_limit(lightlab_teach::grade::submission::MAX_NAME_CHARS)
                    .desired_width(150.0 * scale),
            )
            .labelled_by(label.id);
            if ui
                .button(RichText::new("Hand in…").size(14.0 * scale))
                .on_hover_text(
                    "Save your scene as a submission for your teacher: the scene, this step, the lesson's fingerprint and your name",
                )
                .clicked()
            {
                action = Some(Action::HandIn {
                    student: student.clone(),
                });
            }
        });
        ui.separator();
        action
    }
}

/// The figures the rule checks: value, limit, and "ok" or how far over.
fn score_table(ui: &mut Ui, g: &Grade, scale: f32) {
    egui::Grid::new("exercise-score")
        .num_columns(4)
        .spacing([12.0, 2.0])
        .show(ui, |ui| {
            let size = 13.0 * scale;
            let tips = [
                "Each figure compares your image with the target's (hover one for what it measures)",
                "Your image's figure",
                "The most it may be for the exercise to count as solved",
                "",
            ];
            for (h, tip) in ["figure", "yours", "limit", ""].into_iter().zip(tips) {
                let l = ui.label(RichText::new(h).size(size).color(ui.visuals().weak_text_color()));
                if !tip.is_empty() {
                    l.on_hover_text(tip);
                }
            }
            ui.end_row();
            for c in &g.checks {
                let fmt = |v: f64| {
                    if c.name == "max_diff" {
                        format!("{v:.0}")
                    } else {
                        format!("{v:.4}")
                    }
                };
                let why = explain_figure(c.name);
                ui.label(RichText::new(c.name).size(size).monospace())
                    .on_hover_text(why);
                ui.label(RichText::new(fmt(c.value)).size(size).monospace())
                    .on_hover_text(why);
                ui.label(RichText::new(fmt(c.limit)).size(size).monospace())
                    .on_hover_text(why);
                if c.passed() {
                    ui.label(RichText::new("ok").size(size).color(SOLVED));
                } else {
                    ui.label(RichText::new(format!("{} over", fmt(c.over()))).size(size).color(OVER));
                }
                ui.end_row();
            }
        });
}

fn texture(ctx: &egui::Context, name: &str, img: &RgbImage) -> TextureHandle {
    let (w, h) = img.dimensions();
    let color = egui::ColorImage::from_rgb([w as usize, h as usize], img.as_raw());
    ctx.load_texture(name, color, TextureOptions::NEAREST)
}
