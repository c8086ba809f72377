//! The term views: the object lit by emission only, ambient only, diffuse only, specular
//! only, and the full sum, as a small-multiples strip (`ke + ambient + diffuse + specular =
//! full`), for the whole scene or for one light. Clicking a thumbnail (or the row of buttons)
//! makes the screen view show that term (the GPU renderer's `DrawOptions.term`).
//!
//! The images are the screen view's own ([`super::render_cache`]): same pixel grid, same scene, so
//! the strip's maxima are the over-range view's and the inspector's numbers. A term much
//! dimmer than the others (ambient, emission) can be shown normalised: each image scaled so
//! that its brightest pixel is white, with the factor written under it. While the scene moves
//! the five are previews on a coarser grid, labelled on each image, and f64 again at rest
//! ([`super::render_cache::Quality`]).

use egui::{Color32, RichText, Sense, Stroke, TextureHandle, Ui, Vec2};
use serde::{Deserialize, Serialize};

use super::Inputs;
use super::render_cache::{Quality, RenderCache, max_of};
use super::textures::{color_image, set_texture};
use super::view_hooks::solo;
use super::widgets::{caption, note, paint_quality_tag, quality_label};
use crate::theme;
use lightlab_model::mesh::Mesh;
use lightlab_model::scene::Scene;
use lightlab_model::shading::{Rgb, Term};
use lightlab_render::cpu::Image;
use lightlab_render::output::Encoding;
use lightlab_teach::readout::NumberFormat;

/// The term views' settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TermsState {
    /// Show one light only (index into the scene's lights), or every light.
    pub solo: Option<usize>,
    /// The screen view shows that one light alone too (while the instruments are open).
    pub solo_in_screen: bool,
    /// Each image scaled so that its brightest pixel is white (the factor is written under
    /// it), instead of all on one scale.
    pub normalise: bool,
}

impl Default for TermsState {
    fn default() -> Self {
        Self {
            solo: None,
            solo_in_screen: true,
            normalise: false,
        }
    }
}

/// The term textures last made.
#[derive(Default)]
pub struct TermsCache {
    key: Option<(Scene, [u32; 2], Encoding, bool, Quality)>,
    textures: [Option<TextureHandle>; 5],
    max: [f64; 5],
}

/// Where the strip's images come from and where their textures are kept.
pub struct Strip<'a> {
    /// The screen view's grid and the images made on it.
    pub renders: &'a mut RenderCache,
    /// The textures.
    pub cache: &'a mut TermsCache,
}

/// The scale a normalised image is shown at: 1 / its maximum (1 for a black image).
pub fn normalising_scale(max: f64) -> f64 {
    if max > 1e-12 && max.is_finite() { 1.0 / max } else { 1.0 }
}

/// `img` with every unclamped value times `scale`, clamped for display.
pub fn scaled(img: &Image, scale: f64) -> Image {
    let mut out = img.clone();
    for (c, u) in out.color.iter_mut().zip(&img.unclamped) {
        *c = (*u * scale).clamp(Rgb::ZERO, Rgb::ONE);
    }
    out
}

/// The narrowest a thumbnail of the strip is drawn, points (its caption and maximum fit).
pub const THUMB_MIN: f32 = 96.0;

/// The strip's order: the four terms, then their sum.
pub const STRIP: [Term; 5] = [Term::Emission, Term::Ambient, Term::Diffuse, Term::Specular, Term::Full];

/// Renders every term of `scene` with the f64 CPU renderer, in [`Term::ALL`] order (full,
/// emission, ambient, diffuse, specular). Each image's `unclamped` holds the term before
/// clamping, so `emission + ambient + diffuse + specular = full` pixel by pixel.
pub fn render_terms(scene: &Scene, mesh: &Mesh, width: u32, height: u32) -> [Image; 5] {
    lightlab_render::cpu::render_terms(scene, mesh, width, height)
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
pub fn show(
    ui: &mut Ui,
    inputs: Inputs<'_>,
    state: &mut TermsState,
    strip: Strip<'_>,
    term: &mut Term,
    format: NumberFormat,
) {
    let scene = inputs.scene;
    if state.solo.is_some_and(|i| i >= scene.lights.len()) {
        state.solo = None;
    }
    controls(ui, state, term, scene.lights.len());
    let Some(mesh) = inputs.mesh else {
        note(ui, "The object has no mesh.");
        return;
    };
    let Strip { renders, cache } = strip;
    let Some(g) = renders.grid().cloned() else {
        note(ui, "Switch the screen view on: the strip shows its image term by term.");
        return;
    };
    let shown = solo(&g.all_lights, state.solo);
    let quality = renders.quality();
    let key = (shown.clone(), g.size, inputs.encoding, state.normalise, quality);
    if cache.key.as_ref() != Some(&key) || cache.textures.iter().any(Option::is_none) {
        if !make_textures(ui.ctx(), renders, cache, mesh, &shown, inputs.encoding, state.normalise) {
            return;
        }
        cache.key = Some(key);
    }
    let aspect = g.size[1] as f32 / g.size[0].max(1) as f32;
    ui.add_space(6.0);
    let gap = 22.0;
    // As many thumbnails a row as fit at THUMB_MIN or wider, each followed by its + or =:
    // a narrow dock wraps the strip onto more rows rather than cutting it off.
    let avail = ui.available_width();
    let per_row = (((avail + gap) / (THUMB_MIN + gap)).floor() as usize).clamp(1, STRIP.len());
    // A row that wraps ends with its operator; the whole strip in one row does not.
    let operators = if per_row == STRIP.len() { per_row - 1 } else { per_row };
    let side = ((avail - operators as f32 * gap) / per_row as f32).clamp(THUMB_MIN.min(avail), 480.0);
    let max_size = if side < 110.0 { 13.0 } else { 15.0 };
    for row in (0..STRIP.len()).collect::<Vec<_>>().chunks(per_row) {
        ui.horizontal(|ui| {
            ui.spacing_mut().item_spacing.x = 0.0;
            for &k in row {
                let t = &STRIP[k];
                ui.vertical(|ui| {
                    ui.set_width(side);
                    caption(ui, title(*t));
                    let Some(tex) = &cache.textures[k] else { return };
                    let (rect, resp) = ui.allocate_exact_size(Vec2::new(side, side * aspect), Sense::click());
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
                        Stroke::new(1.0, theme::TERMS_THUMBNAIL_OUTLINE)
                    };
                    ui.painter().rect_stroke(rect, 2.0, stroke, egui::StrokeKind::Outside);
                    paint_quality_tag(ui.painter(), rect, quality);
                    if resp
                        .on_hover_text(format!("Show the {} term in the screen view", t.name()))
                        .clicked()
                    {
                        *term = *t;
                    }
                    let max = format.num(cache.max[k]);
                    ui.label(RichText::new(format!("max {max}")).monospace().size(max_size));
                    if state.normalise {
                        let s = format.num(normalising_scale(cache.max[k]));
                        ui.label(
                            RichText::new(format!("shown ×{s}"))
                                .size(14.0)
                                .color(super::super::theme::ACCENT),
                        );
                    }
                });
                if k + 1 < STRIP.len() {
                    ui.vertical(|ui| {
                        ui.set_width(gap);
                        ui.add_space(side * aspect * 0.5 + 10.0);
                        ui.vertical_centered(|ui| {
                            ui.label(RichText::new(if k == 3 { "=" } else { "+" }).size(22.0).strong())
                        });
                    });
                }
            }
        });
        if per_row < STRIP.len() {
            ui.add_space(4.0);
        }
    }
    ui.add_space(6.0);
    ui.horizontal_wrapped(|ui| {
        ui.label("images");
        quality_label(ui, quality);
        if quality == Quality::Preview {
            note(ui, "while the view moves: the maxima are the preview's; f64 at rest");
        }
    });
    note(
        ui,
        match state.solo {
            Some(i) => format!(
                "Light {i} alone (the others switched off in a copy of the scene). {}",
                scale_note(state.normalise)
            ),
            None => format!("Every light on. {}", scale_note(state.normalise)),
        }
        .as_str(),
    );
}

/// Which term the screen view shows, which lights the strip lights (all, or one of `lights`
/// alone, in the screen view too), and whether each image is normalised.
fn controls(ui: &mut Ui, state: &mut TermsState, term: &mut Term, lights: usize) {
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
        for i in 0..lights {
            ui.selectable_value(&mut state.solo, Some(i), format!("light {i} only"));
        }
        if state.solo.is_some() {
            ui.checkbox(&mut state.solo_in_screen, "in the screen view too");
        }
        ui.separator();
        ui.checkbox(&mut state.normalise, "normalise each image")
            .on_hover_text("Scale each image so that its brightest pixel is white; the factor is written under it");
    });
}

/// Renders the strip's terms of `shown` and loads them as the cache's textures with their
/// maxima (each scaled to white when `normalise`). Returns false when a term's image is not
/// made (the cache is then left part-filled).
fn make_textures(
    ctx: &egui::Context,
    renders: &mut RenderCache,
    cache: &mut TermsCache,
    mesh: &Mesh,
    shown: &Scene,
    encoding: Encoding,
    normalise: bool,
) -> bool {
    renders.strip_all(mesh, shown);
    for (k, t) in STRIP.iter().enumerate() {
        let Some(img) = renders.strip(mesh, shown, *t) else {
            return false;
        };
        let max = max_of(img);
        cache.max[k] = max;
        let image = if normalise {
            color_image(&scaled(img, normalising_scale(max)), shown.background, encoding)
        } else {
            color_image(img, shown.background, encoding)
        };
        set_texture(
            ctx,
            &mut cache.textures[k],
            &format!("lightlab-term-{}", t.name()),
            image,
        );
    }
    true
}

/// What the strip says about the images' scale.
fn scale_note(normalise: bool) -> &'static str {
    if normalise {
        "Normalised: each image is scaled to its own maximum, so brightness cannot be compared between them; the sum holds before scaling."
    } else {
        "One scale for all: each image is clamped to [0, 1] for display; the sum holds before clamping."
    }
}
