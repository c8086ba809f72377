//! The over-range view: the pixels whose unclamped intensity exceeds 1 in some channel
//! (where clamping hides how bright the model says the surface is) are striped in magenta,
//! in the screen view itself, and the largest unclamped value is given. Uses the f64 reference
//! renderer's `Image.unclamped` on the screen view's own pixel grid ([`super::render_cache`]):
//! while the scene moves, on its preview (labelled so); at rest, the f64 image's figures.

use egui::{Color32, RichText, TextureHandle, Ui};
use serde::{Deserialize, Serialize};

use super::quality::{PREVIEW_STEP, Quality};
use super::textures::{color_image, set_texture, to_u8};
use super::widgets::{note, quality_label};
use crate::theme;
use lightlab_model::shading::Rgb;
use lightlab_render::cpu::Image;
use lightlab_render::output::Encoding;
use lightlab_teach::readout::NumberFormat;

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

/// The image with its over-range pixels striped in magenta (for an image shown on its own).
pub fn marked_image(img: &Image, background: Rgb, encoding: Encoding) -> egui::ColorImage {
    let mut out = color_image(img, background, encoding);
    let w = img.width as usize;
    for (i, px) in out.pixels.iter_mut().enumerate() {
        if is_over(img, i) {
            let (x, y) = (i % w, i / w);
            *px = if on_stripe(x, y) {
                theme::OVER_RANGE_STRIPE
            } else {
                Color32::from_rgb(to_u8(0.25, encoding), 0, to_u8(0.2, encoding))
            };
        }
    }
    out
}

/// Whether a pixel at column `x`, row `y` lies on a stripe (8 pixels a period, diagonal).
fn on_stripe(x: usize, y: usize) -> bool {
    (x + y) % 8 < 4
}

/// The stripes alone, over a transparent image of `img`'s size: magenta and a dark magenta,
/// on the over-range pixels only (drawn over the screen view's own image). A preview's
/// stripes are as wide on the screen as the f64 image's.
pub fn stripes_image(img: &Image, encoding: Encoding, quality: Quality) -> egui::ColorImage {
    let w = img.width as usize;
    let step = match quality {
        Quality::Full => 1,
        Quality::Preview => PREVIEW_STEP as usize,
    };
    let dark = Color32::from_rgb(to_u8(0.25, encoding), 0, to_u8(0.2, encoding));
    let pixels = (0..img.covered.len())
        .map(|i| match is_over(img, i) {
            true if on_stripe(i % w * step, i / w * step) => theme::OVER_RANGE_STRIPE,
            true => dark,
            false => Color32::TRANSPARENT,
        })
        .collect();
    egui::ColorImage::new([w, img.height as usize], pixels)
}

/// The stripes texture last made, with what it was made from.
#[derive(Default)]
pub struct OverRangeCache {
    key: Option<(u64, Encoding)>,
    texture: Option<TextureHandle>,
}

impl OverRangeCache {
    /// The stripes of `img` as a texture; `key` says what `img` is (the grid's generation and
    /// the encoding): the texture is remade only when it changes.
    pub fn stripes(
        &mut self,
        ctx: &egui::Context,
        key: (u64, Encoding),
        img: &Image,
        encoding: Encoding,
        quality: Quality,
    ) -> Option<egui::TextureId> {
        if self.key != Some(key) || self.texture.is_none() {
            set_texture(
                ctx,
                &mut self.texture,
                "lightlab-over-range",
                stripes_image(img, encoding, quality),
            );
            self.key = Some(key);
        }
        self.texture.as_ref().map(|t| t.id())
    }
}

/// What the view shows of the screen view's image.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Figures {
    /// The image's figures (pixel counts and the brightest pixel in the image's own pixels).
    pub stats: OverRange,
    /// The screen view's grid, pixels (width, height).
    pub size: [u32; 2],
    /// The image's size, pixels: the grid's, or its preview's.
    pub image_size: [u32; 2],
    /// The brightest pixel on the screen view's grid (column, row).
    pub brightest: Option<[u32; 2]>,
    /// Which image the figures are of.
    pub quality: Quality,
}

/// Draws the view's figures (`None` before the screen view has been drawn).
pub fn show(ui: &mut Ui, state: &mut OverRangeState, figures: Option<Figures>, format: NumberFormat) {
    ui.checkbox(
        &mut state.mark,
        "Stripe the pixels whose unclamped intensity exceeds 1 (in the screen view)",
    );
    let Some(fig) = figures else {
        note(
            ui,
            "Switch the screen view on: the over-range figures are those of its image.",
        );
        return;
    };
    let (s, [w, h]) = (fig.stats, fig.size);
    ui.horizontal_wrapped(|ui| {
        ui.label("image");
        quality_label(ui, fig.quality);
        if fig.quality == Quality::Preview {
            let [pw, ph] = fig.image_size;
            note(ui, &format!("{pw}×{ph} pixels while the view moves; f64 at rest"));
        }
    });
    let f = |x: f64| format.num(x);
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new("Unclamped maximum").strong().size(18.0));
        for (k, ch) in ["R", "G", "B"].iter().enumerate() {
            let v = s.max[k];
            let text = RichText::new(format!("{ch} {}", f(v))).monospace().size(18.0);
            ui.label(if v > 1.0 {
                text.color(theme::OVER_RANGE_VALUE)
            } else {
                text
            });
        }
    });
    ui.horizontal_wrapped(|ui| {
        ui.label(
            RichText::new(format!("max {}", f(s.max.max_element())))
                .monospace()
                .strong()
                .size(18.0),
        );
        if let Some([x, y]) = fig.brightest {
            ui.label(format!("brightest at pixel ({x}, {y}) of the screen view's {w}×{h}"));
        }
    });
    let share = if s.covered > 0 {
        100.0 * s.over as f64 / s.covered as f64
    } else {
        0.0
    };
    ui.label(
        RichText::new(format!(
            "{} of {} object pixels{} over 1 ({share:.1} %)",
            s.over,
            s.covered,
            if fig.quality == Quality::Preview {
                " of the preview"
            } else {
                ""
            }
        ))
        .strong(),
    );
    note(
        ui,
        "The screen shows min(I, 1): where I > 1 the pixel saturates and the highlight's true size and colour are lost.",
    );
}
