//! The over-range view: the pixels whose unclamped intensity exceeds 1 in some channel
//! (where clamping hides how bright the model says the surface is) are striped in magenta,
//! and the largest unclamped value is given. Uses the CPU renderer's `Image.unclamped`.

use egui::{Color32, RichText, TextureHandle, Ui, Vec2};
use serde::{Deserialize, Serialize};

use super::{Inputs, color_image, note, set_texture, to_u8};
use crate::cpu::{Image, RenderOptions, render};
use crate::output::Encoding;
use crate::scene::Scene;
use crate::shading::{Rgb, Term};

/// Pixel size of the view (square).
pub const SIZE: u32 = 320;

/// The over-range view's settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct OverRangeState {
    /// Stripe the over-range pixels (otherwise the plain image is shown).
    pub mark: bool,
}

impl Default for OverRangeState {
    fn default() -> Self {
        Self { mark: true }
    }
}

/// The over-range figures of one image.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct OverRange {
    /// Largest unclamped value of each channel over the covered pixels.
    pub max: Rgb,
    /// The pixel (column, row) holding the largest unclamped value of any channel.
    pub max_pixel: Option<[u32; 2]>,
    /// Covered pixels with some channel above 1.
    pub over: usize,
    /// Covered pixels.
    pub covered: usize,
}

/// The over-range figures of `img`.
pub fn stats(img: &Image) -> OverRange {
    let mut r = OverRange::default();
    let mut best = f64::NEG_INFINITY;
    for (i, (v, c)) in img.unclamped.iter().zip(&img.covered).enumerate() {
        if !c {
            continue;
        }
        r.covered += 1;
        r.max = r.max.max(*v);
        if v.max_element() > 1.0 {
            r.over += 1;
        }
        if v.max_element() > best {
            best = v.max_element();
            r.max_pixel = Some([i as u32 % img.width, i as u32 / img.width]);
        }
    }
    r
}

/// Whether pixel `i` of `img` is over range (some unclamped channel above 1).
pub fn is_over(img: &Image, i: usize) -> bool {
    img.covered.get(i).copied().unwrap_or(false) && img.unclamped.get(i).is_some_and(|v| v.max_element() > 1.0)
}

/// The image with its over-range pixels striped in magenta.
pub fn marked_image(img: &Image, background: Rgb, encoding: Encoding) -> egui::ColorImage {
    let mut out = color_image(img, background, encoding);
    let w = img.width as usize;
    for (i, px) in out.pixels.iter_mut().enumerate() {
        if is_over(img, i) {
            let (x, y) = (i % w, i / w);
            *px = if (x + y) % 8 < 4 {
                Color32::from_rgb(255, 0, 220)
            } else {
                Color32::from_rgb(to_u8(0.25, encoding), 0, to_u8(0.2, encoding))
            };
        }
    }
    out
}

/// The image last made.
#[derive(Default)]
pub struct OverRangeCache {
    key: Option<(Scene, bool, Encoding)>,
    texture: Option<TextureHandle>,
    stats: OverRange,
}

/// Draws the view.
pub fn show(ui: &mut Ui, inputs: Inputs<'_>, state: &mut OverRangeState, cache: &mut OverRangeCache) {
    let scene = inputs.scene;
    ui.checkbox(&mut state.mark, "Stripe the pixels whose unclamped intensity exceeds 1");
    let Some(mesh) = inputs.mesh else {
        note(ui, "The object has no mesh.");
        return;
    };
    let key = (scene.clone(), state.mark, inputs.encoding);
    if cache.key.as_ref() != Some(&key) || cache.texture.is_none() {
        let img = render(
            scene,
            mesh,
            &RenderOptions {
                width: SIZE,
                height: SIZE,
                term: Term::Full,
            },
        );
        cache.stats = stats(&img);
        let image = if state.mark {
            marked_image(&img, scene.background, inputs.encoding)
        } else {
            color_image(&img, scene.background, inputs.encoding)
        };
        set_texture(ui.ctx(), &mut cache.texture, "lightlab-over-range", image);
        cache.key = Some(key);
    }
    let s = cache.stats;
    ui.horizontal(|ui| {
        if let Some(t) = &cache.texture {
            let side = (ui.available_width() * 0.5).clamp(160.0, 360.0);
            ui.image(egui::load::SizedTexture::new(t.id(), Vec2::splat(side)));
        }
        ui.vertical(|ui| {
            let f = super::inspector::fmt_num;
            ui.label(RichText::new("Unclamped maximum").strong().size(16.0));
            egui::Grid::new("over-range-max").spacing([12.0, 4.0]).show(ui, |ui| {
                for (k, ch) in ["R", "G", "B"].iter().enumerate() {
                    ui.label(*ch);
                    let v = s.max[k];
                    let text = RichText::new(f(v)).monospace().size(16.0);
                    ui.label(if v > 1.0 { text.color(Color32::from_rgb(255, 90, 220)) } else { text });
                    ui.end_row();
                }
            });
            if let Some([x, y]) = s.max_pixel {
                ui.label(format!("brightest at pixel ({x}, {y}) of {SIZE}×{SIZE}"));
            }
            ui.add_space(6.0);
            let share = if s.covered > 0 { 100.0 * s.over as f64 / s.covered as f64 } else { 0.0 };
            ui.label(RichText::new(format!("{} of {} object pixels over 1 ({share:.1} %)", s.over, s.covered)).strong());
            note(ui, "The screen shows min(I, 1): where I > 1 the pixel saturates and the highlight's true size and colour are lost.");
        });
    });
}
