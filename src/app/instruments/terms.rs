//! The term views: the object lit by emission only, ambient only, diffuse only, specular
//! only, and the full sum, as a small-multiples strip (`ke + ambient + diffuse + specular =
//! full`), for the whole scene or for one light. Clicking a thumbnail (or the row of buttons)
//! makes the screen view show that term (the GPU renderer's `DrawOptions.term`).

use egui::{Color32, RichText, Sense, Stroke, TextureHandle, Ui, Vec2};
use serde::{Deserialize, Serialize};

use super::{Inputs, caption, color_image, note, set_texture, solo};
use crate::cpu::{Image, RenderOptions, render};
use crate::mesh::Mesh;
use crate::output::Encoding;
use crate::scene::Scene;
use crate::shading::Term;

/// Pixel size of each thumbnail (square).
pub const THUMB: u32 = 150;

/// The term views' settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TermsState {
    /// Show one light only (index into the scene's lights), or every light.
    pub solo: Option<usize>,
    /// The screen view shows that one light alone too (while the instruments are open).
    pub solo_in_screen: bool,
}

impl Default for TermsState {
    fn default() -> Self {
        Self {
            solo: None,
            solo_in_screen: true,
        }
    }
}

/// The term images last made.
#[derive(Default)]
pub struct TermsCache {
    key: Option<(Scene, Option<usize>, Encoding)>,
    textures: [Option<TextureHandle>; 5],
    max: [f64; 5],
}

/// The strip's order: the four terms, then their sum.
pub const STRIP: [Term; 5] = [Term::Emission, Term::Ambient, Term::Diffuse, Term::Specular, Term::Full];

/// Renders every term of `scene` with the f64 CPU renderer, in [`Term::ALL`] order (full,
/// emission, ambient, diffuse, specular). Each image's `unclamped` holds the term before
/// clamping, so `emission + ambient + diffuse + specular = full` pixel by pixel.
pub fn render_terms(scene: &Scene, mesh: &Mesh, width: u32, height: u32) -> [Image; 5] {
    Term::ALL.map(|term| render(scene, mesh, &RenderOptions { width, height, term }))
}

/// A term's title in the strip.
pub fn title(t: Term) -> &'static str {
    match t {
        Term::Full => "full sum",
        Term::Emission => "emission ke",
        Term::Ambient => "ambient ka·Ia",
        Term::Diffuse => "diffuse",
        Term::Specular => "specular",
    }
}

/// Draws the term views; `term` is what the screen view shows.
pub fn show(ui: &mut Ui, inputs: Inputs<'_>, state: &mut TermsState, cache: &mut TermsCache, term: &mut Term) {
    let scene = inputs.scene;
    if state.solo.is_some_and(|i| i >= scene.lights.len()) {
        state.solo = None;
    }
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new("Screen view shows").strong());
        for t in Term::ALL {
            ui.selectable_value(term, t, t.name())
                .on_hover_text(format!("Show the {} term in the screen view (key t cycles)", t.name()));
        }
    });
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new("Lights").strong());
        ui.selectable_value(&mut state.solo, None, "all");
        for i in 0..scene.lights.len() {
            ui.selectable_value(&mut state.solo, Some(i), format!("light {i} only"));
        }
        if state.solo.is_some() {
            ui.checkbox(&mut state.solo_in_screen, "in the screen view too");
        }
    });
    let Some(mesh) = inputs.mesh else {
        note(ui, "The object has no mesh.");
        return;
    };
    let shown = solo(scene, state.solo);
    let key = (shown.clone(), state.solo, inputs.encoding);
    if cache.key.as_ref() != Some(&key) || cache.textures.iter().any(Option::is_none) {
        let images = render_terms(&shown, mesh, THUMB, THUMB);
        for (k, t) in STRIP.iter().enumerate() {
            let img = &images[t.index() as usize];
            let max = img
                .unclamped
                .iter()
                .zip(&img.covered)
                .filter(|(_, c)| **c)
                .map(|(v, _)| v.max_element())
                .fold(0.0, f64::max);
            cache.max[k] = max;
            set_texture(
                ui.ctx(),
                &mut cache.textures[k],
                &format!("lightlab-term-{}", t.name()),
                color_image(img, shown.background, inputs.encoding),
            );
        }
        cache.key = Some(key);
    }
    ui.add_space(6.0);
    let gap = 22.0;
    let side = ((ui.available_width() - 4.0 * gap) / 5.0).clamp(60.0, 240.0);
    ui.horizontal(|ui| {
        ui.spacing_mut().item_spacing.x = 0.0;
        for (k, t) in STRIP.iter().enumerate() {
            ui.vertical(|ui| {
                ui.set_width(side);
                caption(ui, title(*t));
                let Some(tex) = &cache.textures[k] else { return };
                let (rect, resp) = ui.allocate_exact_size(Vec2::splat(side), Sense::click());
                ui.painter().image(
                    tex.id(),
                    rect,
                    egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0)),
                    Color32::WHITE,
                );
                let selected = *term == *t;
                let stroke = if selected {
                    Stroke::new(3.0, super::super::theme::ACCENT)
                } else {
                    Stroke::new(1.0, Color32::from_gray(70))
                };
                ui.painter().rect_stroke(rect, 2.0, stroke, egui::StrokeKind::Outside);
                if resp
                    .on_hover_text(format!("Show the {} term in the screen view", t.name()))
                    .clicked()
                {
                    *term = *t;
                }
                ui.label(RichText::new(format!("max {}", super::inspector::fmt_num(cache.max[k]))).small());
            });
            if k < 4 {
                ui.vertical(|ui| {
                    ui.set_width(gap);
                    ui.add_space(side * 0.5 + 10.0);
                    ui.vertical_centered(|ui| {
                        ui.label(RichText::new(if k == 3 { "=" } else { "+" }).size(22.0).strong())
                    });
                });
            }
        }
    });
    ui.add_space(6.0);
    note(
        ui,
        match state.solo {
            Some(i) => format!("Light {i} alone (the others switched off in a copy of the scene). Each image is clamped to [0, 1] for display; the sum holds before clamping."),
            None => "Every light on. Each image is clamped to [0, 1] for display; the sum holds before clamping.".to_string(),
        }
        .as_str(),
    );
}
