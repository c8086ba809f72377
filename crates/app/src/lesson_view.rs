//! Lesson mode: a lesson's steps shown beside the screen view, stepped with the arrow keys
//! or a presentation remote (PageUp / PageDown), and the flags of presentation mode (F5: full
//! screen, large type; the shell lays it out).

use std::path::Path;

use egui::{FontFamily, FontId, RichText, TextStyle, Ui};
use egui_commonmark::{CommonMarkCache, CommonMarkViewer};

use super::action::{Action, Loaded, Outcome, StepMove};
use super::exercise_view::ExercisePart;
use super::state::LessonPlace;
use super::theme;
use lightlab_teach::lesson::{self, Lesson};

/// A lesson open in the explorer and the step shown.
#[derive(Clone, Debug)]
pub struct LessonSession {
    /// The lesson.
    pub lesson: Lesson,
    /// The step shown (0-based).
    pub index: usize,
    /// The path it was opened from (folder or `lesson.toml`), as given.
    pub path: String,
}

impl LessonSession {
    /// The step shown.
    pub fn step(&self) -> Option<&lesson::Step> {
        self.lesson.step(self.index)
    }
}

/// The lesson part's state: the lesson open, the folder typed in the Lesson menu, whether
/// presentation mode is on, and the Markdown viewer's cache.
#[derive(Default)]
pub struct LessonView {
    /// What the Markdown viewer keeps between frames.
    markdown: CommonMarkCache,
    /// The lesson open (lesson mode), if any.
    pub session: Option<LessonSession>,
    /// The lesson folder typed in the Lesson menu.
    pub path: String,
    /// Whether presentation mode is on (F5): full screen, large type, panels hidden.
    pub presenting: bool,
    /// In presentation mode, whether the side panels are shown (Tab or h).
    pub panels_shown: bool,
    /// Where the step's text (its scrolled part) was drawn last frame.
    pub text_rect: Option<egui::Rect>,
    /// The steps (0-based) of the open lesson whose exercise has been solved.
    pub solved: std::collections::BTreeSet<usize>,
    /// Whether the step's text went on below the bottom of its scrolled part last frame (a
    /// "More below" button then sits over its bottom edge).
    pub more_below: bool,
    /// Where the text is scrolled to next frame (points from its top), after "More below".
    scroll_to: Option<f32>,
}

impl LessonView {
    /// Opens the lesson `path` names (a folder, its `lesson.toml`, or a shipped lesson's name:
    /// see [`lesson::open`]) and answers with its first step's
    /// scene. On failure nothing changes (the current lesson stays) and the answer lists the
    /// located problems. `ctx` tells which characters the fonts can draw.
    pub fn open(&mut self, path: &Path, ctx: Option<&egui::Context>) -> Outcome {
        let target = lesson::LessonRef::parse(path).path();
        match lesson::open(path) {
            Ok(l) => {
                let title = printable_status(ctx, &l.title);
                self.solved.clear();
                self.session = Some(LessonSession {
                    lesson: l,
                    index: 0,
                    path: if lightlab_model::files::is_shipped(&target) {
                        target.display().to_string()
                    } else {
                        std::path::absolute(&target)
                            .unwrap_or_else(|_| target.clone())
                            .display()
                            .to_string()
                    },
                });
                let status = format!(
                    "Opened the lesson \"{title}\" (Right / PageDown: next step, Left / PageUp: previous, F5: present)"
                );
                match self.step_scene(ctx) {
                    Some(step) => Outcome::Opened(Loaded {
                        status: Some(status),
                        ..step
                    }),
                    None => Outcome::Done(status),
                }
            }
            Err(e) => Outcome::Problems {
                file: path.display().to_string(),
                lines: e.to_string().lines().map(str::to_string).collect(),
                status: Some(format!("The lesson {} was not opened: it has errors", path.display())),
            },
        }
    }

    /// Opens the first shipped lesson (`shipped:lessons/illumination`).
    pub fn open_shipped(&mut self, ctx: Option<&egui::Context>) -> Outcome {
        match lesson::shipped().first() {
            Some(p) => self.open(&p.clone(), ctx),
            None => {
                let dir = lesson::shipped_dir();
                Outcome::Problems {
                    file: dir.display().to_string(),
                    lines: vec![format!("{}: no shipped lesson found", dir.display())],
                    status: None,
                }
            }
        }
    }

    /// Where the open lesson is (its path as opened and the step), for the saved state.
    pub fn place(&self) -> Option<LessonPlace> {
        self.session.as_ref().map(|s| LessonPlace {
            path: s.path.clone(),
            step: s.index,
        })
    }

    /// Reopens the lesson of the saved `place` at its step, leaving the scene alone (the
    /// user's edits to a step survive a restart). Answers with the status line: `Err` when the
    /// lesson can no longer be opened (the saved place should then be forgotten).
    pub fn reopen(&mut self, place: LessonPlace, ctx: Option<&egui::Context>) -> Result<String, String> {
        match lesson::open(Path::new(&place.path)) {
            Ok(l) => {
                let index = place.step.min(l.len().saturating_sub(1));
                let title = printable_status(ctx, &l.title);
                self.solved.clear();
                self.session = Some(LessonSession {
                    lesson: l,
                    index,
                    path: place.path,
                });
                Ok(format!(
                    "Reopened the lesson \"{title}\" at step {} (your scene is as you left it)",
                    index + 1
                ))
            }
            Err(e) => {
                let first = e.to_string().lines().next().unwrap_or_default().to_string();
                Err(printable_status(
                    ctx,
                    &format!("The lesson open last time was not reopened: {first}"),
                ))
            }
        }
    }

    /// Closes the lesson; true when one was open.
    pub fn close(&mut self) -> bool {
        self.solved.clear();
        self.session.take().is_some()
    }

    /// Moves to another step of the open lesson: its scene, or `None` when the step stays.
    pub fn step_move(&mut self, m: StepMove, ctx: Option<&egui::Context>) -> Option<Outcome> {
        let s = self.session.as_mut()?;
        let last = s.lesson.len().saturating_sub(1);
        let i = match m {
            StepMove::Next => s.lesson.next_index(s.index),
            StepMove::Previous => s.lesson.previous_index(s.index),
            StepMove::First => 0,
            StepMove::Last => last,
        };
        if i == s.index {
            return None;
        }
        s.index = i;
        self.step_scene(ctx).map(Outcome::Stepped)
    }

    /// Goes to step `index` (0-based, clamped) of the open lesson: its scene.
    pub fn go(&mut self, index: usize, ctx: Option<&egui::Context>) -> Option<Outcome> {
        let s = self.session.as_mut()?;
        s.index = index.min(s.lesson.len().saturating_sub(1));
        self.step_scene(ctx).map(Outcome::Stepped)
    }

    /// The scene of the step shown (it also becomes what `r` resets to), its file, and the
    /// status line naming the step.
    fn step_scene(&self, ctx: Option<&egui::Context>) -> Option<Loaded> {
        let s = self.session.as_ref()?;
        let step = s.step()?;
        let msg = format!("Step {} of {}: {}", s.index + 1, s.lesson.len(), step.title);
        Some(Loaded {
            scene: step.scene.clone(),
            name: step
                .scene_path
                .file_stem()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default(),
            path: Some(step.scene_path.display().to_string()),
            status: Some(printable_status(ctx, &msg)),
        })
    }

    /// Presentation mode's lesson panel: the step in large type on the right, taking 45 % of
    /// the window (420 to 1000 points). `exercise` draws as in [`LessonView::contents`].
    /// Returns the button pressed.
    pub fn presentation_panel(
        &mut self,
        ui: &mut Ui,
        exercise: &mut dyn FnMut(&mut Ui, f32, ExercisePart, bool) -> Option<Action>,
    ) -> Option<Action> {
        self.session.as_ref()?;
        let size = (ui.ctx().content_rect().width() * 0.45).clamp(420.0, 1000.0);
        egui::Panel::right("lesson-presentation")
            .resizable(false)
            .exact_size(size)
            .show(ui, |ui| self.contents(ui, exercise))
            .inner
    }

    /// The step shown: lesson title, step number and title, the text and the "Try this"
    /// list (scrolled), and the step buttons below; in presentation mode in large type.
    /// `exercise` draws a part of the step's exercise (if any): its images above the scrolled
    /// text, its score at the top of it; it is given the text scale and whether a next step
    /// follows. Returns the button pressed.
    pub fn contents(
        &mut self,
        ui: &mut Ui,
        exercise: &mut dyn FnMut(&mut Ui, f32, ExercisePart, bool) -> Option<Action>,
    ) -> Option<Action> {
        let s = self.session.as_ref()?;
        let cache = &mut self.markdown;
        let scale = if self.presenting { 1.85 } else { 1.0 };
        let step = s.step()?;
        let mut action = None;
        let p = |ui: &Ui, t: &str| printable(ui.ctx(), t, &FontFamily::Proportional);
        ui.add_space(8.0 * scale);
        ui.label(
            RichText::new(p(ui, &s.lesson.title))
                .size(13.0 * scale)
                .color(ui.visuals().weak_text_color()),
        );
        ui.horizontal(|ui| {
            ui.label(
                RichText::new(format!("Step {} of {}", s.index + 1, s.lesson.len()))
                    .size(14.0 * scale)
                    .color(theme::ACCENT),
            );
            if self.solved.contains(&s.index) {
                ui.label(
                    RichText::new("solved")
                        .size(14.0 * scale)
                        .strong()
                        .color(theme::EXERCISE_SOLVED),
                )
                .on_hover_text("This step's exercise is solved");
            }
        });
        ui.add_space(2.0 * scale);
        ui.label(RichText::new(p(ui, &step.title)).size(22.0 * scale).strong());
        ui.separator();
        // The buttons below take two rows on a narrow panel (see the wrap there).
        let rows = if ui.available_width() < 300.0 * scale { 2.0 } else { 1.0 };
        let nav_h = 36.0 * scale * rows;
        let has_next = s.index + 1 < s.lesson.len();
        // An exercise's two images stay in view above the scrolled text.
        if let Some(a) = exercise(ui, scale, ExercisePart::Images, has_next) {
            action = Some(a);
        }
        // A solid bar, drawn whenever the text goes on below the fold (a projector's large
        // type): egui's floating bar shows only under the pointer.
        ui.spacing_mut().scroll = egui::style::ScrollStyle::solid();
        let mut area = egui::ScrollArea::vertical()
            .id_salt(("lesson-text", s.index))
            .auto_shrink([false, false])
            .max_height((ui.available_height() - nav_h - 12.0).max(80.0));
        if let Some(y) = self.scroll_to.take() {
            area = area.vertical_scroll_offset(y);
        }
        let text = area.show(ui, |ui| {
            if let Some(a) = exercise(ui, scale, ExercisePart::Score, has_next) {
                action = Some(a);
            }
            markdown(ui, cache, &step.text, 15.0 * scale);
            if !step.try_this.is_empty() {
                ui.add_space(10.0 * scale);
                ui.label(
                    RichText::new("Try this")
                        .size(17.0 * scale)
                        .strong()
                        .color(theme::ACCENT),
                );
                let list: String = step.try_this.iter().map(|t| format!("- {t}\n")).collect();
                markdown(ui, cache, &list, 15.0 * scale);
            }
        });
        self.text_rect = Some(text.inner_rect);
        // Text that goes on below the fold says so over its bottom edge; the button scrolls
        // a page (for a room that cannot see the scroll bar).
        let view = text.inner_rect;
        self.more_below = text.state.clamped_offset().y + view.height() < text.content_size.y - 1.0;
        if self.more_below {
            let size = egui::vec2(140.0, 28.0) * scale.min(1.4);
            let at = egui::Rect::from_min_size(view.right_bottom() - size - egui::vec2(18.0, 4.0), size);
            let more = egui::Button::new(
                RichText::new("More below ↓")
                    .size(14.0 * scale.min(1.4))
                    .color(theme::ACCENT),
            )
            .fill(theme::PANEL)
            .stroke(egui::Stroke::new(1.0, theme::ACCENT));
            if ui.put(at, more).on_hover_text("Scroll the text down a page").clicked() {
                let last = (text.content_size.y - view.height()).max(0.0);
                self.scroll_to = Some((text.state.clamped_offset().y + view.height() * 0.8).min(last));
                ui.ctx().request_repaint();
            }
        }
        ui.separator();
        ui.horizontal_wrapped(|ui| {
            let b = |t: &str| egui::Button::new(RichText::new(t).size(15.0 * scale));
            if ui
                .add_enabled(s.index > 0, b("← Previous"))
                .on_hover_text("Previous step (← or PageUp)")
                .clicked()
            {
                action = Some(Action::Step(StepMove::Previous));
            }
            if ui
                .add_enabled(s.index + 1 < s.lesson.len(), b("Next →"))
                .on_hover_text("Next step (→ or PageDown)")
                .clicked()
            {
                action = Some(Action::Step(StepMove::Next));
            }
            if super::layout::row_end(ui, 120.0 * scale, |ui, _| {
                ui.add(b("Close lesson"))
                    .on_hover_text("Close the lesson (Esc)")
                    .clicked()
            }) {
                action = Some(Action::CloseLesson);
            }
        });
        action
    }

    /// The "Lesson" menu of the top bar: the shipped lessons, a folder by path, close. Returns
    /// the choice.
    pub fn menu(&mut self, ui: &mut Ui) -> Option<Action> {
        let mut action = None;
        ui.menu_button("Lesson", |ui| {
            for p in lesson::shipped() {
                let name = p
                    .file_name()
                    .map(|n| n.to_string_lossy().into_owned())
                    .unwrap_or_default();
                if ui
                    .button(format!("Open {name}"))
                    .on_hover_text(p.display().to_string())
                    .clicked()
                {
                    action = Some(Action::OpenLesson(p.clone()));
                    ui.close();
                }
            }
            ui.separator();
            ui.label("Lesson folder:");
            ui.horizontal(|ui| {
                ui.add(
                    egui::TextEdit::singleline(&mut self.path)
                        .desired_width(260.0)
                        .hint_text("path/to/lesson"),
                )
                .accessible_name("Lesson folder");
                if ui.button("Open").clicked() {
                    let p = std::path::PathBuf::from(self.path.trim());
                    action = Some(Action::OpenLesson(p.clone()));
                    ui.close();
                }
            });
            if self.session.is_some() {
                ui.separator();
                if ui.button("Close lesson").clicked() {
                    action = Some(Action::CloseLesson);
                    ui.close();
                }
            }
        })
        .response
        .on_hover_text("Open a lesson: a guided walk through the model, one scene per step");
        action
    }
}

/// `msg` made drawable by the status bar's font (see [`printable`]), when the context is known.
fn printable_status(ctx: Option<&egui::Context>, msg: &str) -> String {
    match ctx {
        Some(ctx) => printable(ctx, msg, &FontFamily::Proportional),
        None => msg.chars().map(|c| if c.is_ascii() { c } else { '?' }).collect(),
    }
}

/// `text` with every character the font `family` cannot draw replaced by an ASCII stand-in
/// (`→` by `->`, `≤` by `<=`, …; `?` when there is none), so that any lesson text renders.
pub fn printable(ctx: &egui::Context, text: &str, family: &FontFamily) -> String {
    let font = FontId::new(14.0, family.clone());
    ctx.fonts_mut(|f| {
        if f.has_glyphs(&font, text) {
            return text.to_string();
        }
        let mut out = String::with_capacity(text.len());
        for c in text.chars() {
            if c.is_whitespace() || f.has_glyph(&font, c) {
                out.push(c);
                continue;
            }
            let stand_in = match c {
                '→' => "->",
                '←' => "<-",
                '⇒' => "=>",
                '≤' => "<=",
                '≥' => ">=",
                '≈' => "~",
                '≠' => "!=",
                '−' | '–' | '—' => "-",
                '²' => "^2",
                '³' => "^3",
                '·' | '×' => "*",
                '°' => " deg",
                'Σ' => "sum",
                '“' | '”' => "\"",
                '‘' | '’' => "'",
                '…' => "...",
                _ => "?",
            };
            out.push_str(stand_in);
        }
        out
    })
}

/// Shows `text` (CommonMark: headings, paragraphs, lists, code, emphasis) at body size `size`
/// points, headings and code scaled with it; characters the fonts cannot draw get stand-ins
/// ([`printable`]).
fn markdown(ui: &mut Ui, cache: &mut CommonMarkCache, text: &str, size: f32) {
    let text = printable(ui.ctx(), text, &FontFamily::Proportional);
    ui.scope(|ui| {
        // The body's family also has the icon of a code block's copy button (egui draws a
        // button's text in the body font); the text itself is already printable without it.
        let body = FontFamily::Name(theme::LESSON_TEXT.into());
        let styles = &mut ui.style_mut().text_styles;
        styles.insert(TextStyle::Body, FontId::new(size, body));
        styles.insert(TextStyle::Heading, FontId::new(size * 1.45, FontFamily::Proportional));
        styles.insert(TextStyle::Monospace, FontId::new(size * 0.95, FontFamily::Monospace));
        CommonMarkViewer::new().show(ui, cache, &text);
    });
}
