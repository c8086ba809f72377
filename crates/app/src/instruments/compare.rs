//! Compare: one image split in two halves with different settings (textbook vs OpenGL,
//! per-pixel vs per-vertex, the specular term as it stands vs normalised, the current material vs a preset, the current scene vs a saved
//! snapshot), and the FLIP difference heat map with [`lightlab_render::compare::compare`]'s figures.
//! The split is drawn across the screen view itself, on its own pixel grid (see
//! [`super::split`]); the dock holds the settings and the figures. While the scene moves both
//! halves and the figures are those of the preview ([`super::render_cache::Quality`]), at rest
//! those of the f64 images on the screen view's grid.

use egui::{RichText, TextureHandle, Ui};
use image::RgbImage;
use serde::{Deserialize, Serialize};

use super::Inputs;
use super::render_cache::Quality;
use super::textures::set_texture;
use super::widgets::{note, quality_label};
use crate::theme;
use lightlab_model::mesh::Mesh;
use lightlab_model::scene::{Scene, Shading, presets};
use lightlab_model::shading::{Model, SpecularNormalisation, Term};
use lightlab_render::cpu::{RenderOptions, render};
use lightlab_render::output::Encoding;

/// What the two halves differ in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum CompareMode {
    /// The lecture's model on the left, OpenGL 1.x on the right.
    #[default]
    Model,
    /// Per-pixel (Phong) shading on the left, per-vertex (Gouraud) on the right.
    Shading,
    /// The current material on the left, a preset on the right.
    Material,
    /// The current scene on the left, the saved snapshot on the right.
    Snapshot,
    /// The specular term as it stands on the left, normalised on the right.
    Normalisation,
}

impl CompareMode {
    /// Every mode in display order.
    pub const ALL: [CompareMode; 5] = [
        CompareMode::Model,
        CompareMode::Shading,
        CompareMode::Normalisation,
        CompareMode::Material,
        CompareMode::Snapshot,
    ];

    /// The mode's button text.
    pub fn title(self) -> &'static str {
        match self {
            CompareMode::Model => "textbook | OpenGL",
            CompareMode::Shading => "per-pixel | per-vertex",
            CompareMode::Material => "material | preset",
            CompareMode::Snapshot => "current | snapshot",
            CompareMode::Normalisation => "specular | normalised",
        }
    }
}

/// The comparison's settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct CompareState {
    /// What the halves differ in.
    pub mode: CompareMode,
    /// The preset of [`CompareMode::Material`].
    pub preset: String,
    /// The scene saved for [`CompareMode::Snapshot`].
    pub snapshot: Option<Scene>,
    /// Show the FLIP difference heat map right of the split instead of the right-hand side.
    pub show_diff: bool,
    /// Where the split lies, as a fraction of the width from the left (0.5 = the middle).
    pub split: f32,
}

impl Default for CompareState {
    fn default() -> Self {
        Self {
            mode: CompareMode::Model,
            preset: "polished_gold".into(),
            snapshot: None,
            show_diff: false,
            split: 0.5,
        }
    }
}

/// The two scenes compared (left, right) and their labels.
pub fn sides(scene: &Scene, state: &CompareState) -> ((String, Scene), (String, Scene)) {
    let mut a = scene.clone();
    let mut b = scene.clone();
    match state.mode {
        CompareMode::Model => {
            a.set_model(Model::Textbook);
            b.set_model(Model::OpenGl);
            (("textbook".into(), a), ("OpenGL".into(), b))
        }
        CompareMode::Shading => {
            a.shading = Shading::Pixel;
            b.shading = Shading::Vertex;
            (("per-pixel".into(), a), ("per-vertex".into(), b))
        }
        CompareMode::Normalisation => {
            a.specular_normalisation = SpecularNormalisation::None;
            b.specular_normalisation = SpecularNormalisation::Energy;
            (("specular as it stands".into(), a), ("normalised specular".into(), b))
        }
        CompareMode::Material => {
            let name = match presets::find(&state.preset) {
                Some(p) => {
                    b.material = p.material;
                    b.material_preset = Some(p.name.clone());
                    p.name.clone()
                }
                None => "(no preset)".into(),
            };
            (("current material".into(), a), (name, b))
        }
        CompareMode::Snapshot => match &state.snapshot {
            Some(s) => (("current".into(), a), ("snapshot".into(), s.clone())),
            None => (("current".into(), a), ("no snapshot yet".into(), b)),
        },
    }
}

/// Both sides rendered by the CPU renderer as RGB8 images of `size` (width, height) pixels.
pub fn render_sides(
    a: &Scene,
    b: &Scene,
    mesh_a: &Mesh,
    mesh_b: &Mesh,
    size: [u32; 2],
    encoding: Encoding,
) -> (RgbImage, RgbImage) {
    let [w, h] = size;
    let opts = RenderOptions {
        width: w,
        height: h,
        term: Term::Full,
    };
    let img = |s: &Scene, m: &Mesh| {
        let rgb = render(s, m, &opts).to_rgb8(s.background, encoding);
        RgbImage::from_raw(w, h, rgb).unwrap_or_else(|| RgbImage::new(w, h))
    };
    (img(a, mesh_a), img(b, mesh_b))
}

fn to_color_image(img: &RgbImage) -> egui::ColorImage {
    egui::ColorImage::from_rgb([img.width() as usize, img.height() as usize], img.as_raw())
}

/// The figures of the last comparison: all of them, or, while the view moves with the
/// difference image hidden, those that need no FLIP (FLIP is most of a comparison's cost).
#[derive(Clone, Debug)]
pub enum CompareFigures {
    /// Every figure, FLIP included.
    Full(lightlab_render::compare::Comparison),
    /// The pixel differences alone.
    Pixels(lightlab_render::compare::PixelFigures),
}

/// The images and figures last made.
#[derive(Default)]
pub struct CompareCache {
    /// The sides, the size, the encoding and whether FLIP was run.
    key: Option<(Scene, Scene, [u32; 2], Encoding, bool)>,
    left: Option<TextureHandle>,
    right: Option<TextureHandle>,
    diff: Option<TextureHandle>,
    figures: Option<Result<CompareFigures, String>>,
    /// Which images the textures and figures are of.
    quality: Quality,
}

impl CompareCache {
    /// The two sides of `shown` (the scene as the screen view drew it) rendered at `size`
    /// pixels (the screen view's grid, or its preview's, as `quality` says) as textures for
    /// the split: left, and right (or the difference image, as `state` says). Made again only
    /// when the sides or the size change. FLIP is run at rest, and while the view moves only
    /// when the difference image is shown.
    #[allow(clippy::too_many_arguments)]
    pub fn update(
        &mut self,
        ctx: &egui::Context,
        shown: &Scene,
        mesh: &Mesh,
        size: [u32; 2],
        state: &CompareState,
        encoding: Encoding,
        quality: Quality,
    ) -> Option<(egui::TextureId, egui::TextureId)> {
        let ((_, a), (_, b)) = sides(shown, state);
        let flip = quality == Quality::Full || state.show_diff;
        let key = (a.clone(), b.clone(), size, encoding, flip);
        if self.key.as_ref() != Some(&key) || self.left.is_none() || self.right.is_none() {
            // The snapshot may hold another object.
            let other = if b.object != shown.object {
                lightlab_model::mesh::build(&b.object).ok()
            } else {
                None
            };
            let mesh_b = other.as_ref().unwrap_or(mesh);
            let (ia, ib) = render_sides(&a, &b, mesh, mesh_b, size, encoding);
            set_texture(ctx, &mut self.left, "lightlab-compare-left", to_color_image(&ia));
            set_texture(ctx, &mut self.right, "lightlab-compare-right", to_color_image(&ib));
            let figures = if flip {
                let cmp = lightlab_render::compare::compare(&ia, &ib);
                if let Ok(c) = &cmp {
                    set_texture(
                        ctx,
                        &mut self.diff,
                        "lightlab-compare-diff",
                        to_color_image(&c.diff_image()),
                    );
                }
                cmp.map(CompareFigures::Full)
            } else {
                lightlab_render::compare::pixel_figures(&ia, &ib).map(CompareFigures::Pixels)
            };
            self.figures = Some(figures.map_err(|e| e.to_string()));
            self.quality = quality;
            self.key = Some(key);
        }
        let right = if state.show_diff {
            self.diff.as_ref()
        } else {
            self.right.as_ref()
        };
        Some((self.left.as_ref()?.id(), right?.id()))
    }

    /// The figures of the last comparison drawn.
    pub fn figures(&self) -> Option<&Result<CompareFigures, String>> {
        self.figures.as_ref()
    }

    /// Which images the last comparison drawn was of.
    pub fn quality(&self) -> Quality {
        self.quality
    }
}

/// Draws the comparison.
pub fn show(ui: &mut Ui, inputs: Inputs<'_>, state: &mut CompareState, cache: &CompareCache) {
    let scene = inputs.scene;
    ui.horizontal_wrapped(|ui| {
        for m in CompareMode::ALL {
            ui.selectable_value(&mut state.mode, m, m.title());
        }
    });
    match state.mode {
        CompareMode::Material => {
            ui.horizontal(|ui| {
                ui.label("Preset");
                egui::ComboBox::from_id_salt("compare-preset")
                    .selected_text(state.preset.clone())
                    .width(200.0)
                    .show_ui(ui, |ui| {
                        for p in presets::all() {
                            ui.selectable_value(&mut state.preset, p.name.clone(), &p.name);
                        }
                    });
            });
        }
        CompareMode::Snapshot => {
            ui.horizontal(|ui| {
                if ui
                    .button("Save snapshot")
                    .on_hover_text("Remember the scene as it is now; edit, then compare")
                    .clicked()
                {
                    state.snapshot = Some(scene.clone());
                }
                if state.snapshot.is_none() {
                    note(ui, "Save a snapshot, then change something.");
                }
            });
        }
        _ => {}
    }
    ui.horizontal(|ui| {
        ui.label("Split at");
        ui.add(egui::Slider::new(&mut state.split, 0.0..=1.0).show_value(false))
            .on_hover_text("Slide the split line across the object");
        ui.checkbox(
            &mut state.show_diff,
            "Difference image right of the line (FLIP: black = equal)",
        );
    });
    let ((la, _), (lb, _)) = sides(scene, state);
    ui.label(
        RichText::new(format!(
            "Screen view: {la} left of the line, {lb} right of it (drag the line)"
        ))
        .size(16.0),
    );
    if cache.figures().is_some() {
        ui.horizontal_wrapped(|ui| {
            ui.label("images");
            quality_label(ui, cache.quality());
            if cache.quality() == Quality::Preview {
                note(
                    ui,
                    "the figures are the preview's while the view moves (FLIP only with the difference image shown); f64 at rest",
                );
            }
        });
    }
    match cache.figures() {
        Some(Ok(f)) => {
            let (max_diff, rmse, share_over_1, flip) = match f {
                CompareFigures::Full(c) => (c.max_diff, c.rmse, c.share_over_1, format!("{:.4}", c.flip_mean)),
                CompareFigures::Pixels(p) => (p.max_diff, p.rmse, p.share_over_1, "at rest".to_string()),
            };
            ui.label(
                RichText::new(format!(
                    "max difference {max_diff} steps · RMSE {rmse:.2} steps · {:.1} % of pixels more than 1 step off · FLIP mean {flip}",
                    100.0 * share_over_1,
                ))
                .strong(),
            );
        }
        Some(Err(e)) => {
            ui.label(RichText::new(e).color(theme::COMPARE_ERROR));
        }
        None => {}
    }
    note(
        ui,
        "Both halves are the screen view's own image, rendered by the f64 reference renderer; the figures compare the two whole images.",
    );
}
