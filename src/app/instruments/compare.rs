//! Compare: one image split in two halves with different settings (textbook vs OpenGL,
//! per-pixel vs per-vertex, the current material vs a preset, the current scene vs a saved
//! snapshot), and the FLIP difference heat map with [`crate::compare::compare`]'s figures.

use egui::{Align2, Color32, FontId, RichText, Stroke, TextureHandle, Ui, Vec2};
use image::RgbImage;
use serde::{Deserialize, Serialize};

use super::{Inputs, note, set_texture};
use crate::cpu::{RenderOptions, render};
use crate::mesh::Mesh;
use crate::output::Encoding;
use crate::scene::{Scene, Shading, presets};
use crate::shading::{Model, Term};

/// Pixel size of the compared images (square).
pub const SIZE: u32 = 300;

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
}

impl CompareMode {
    /// Every mode in display order.
    pub const ALL: [CompareMode; 4] = [
        CompareMode::Model,
        CompareMode::Shading,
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
    /// Show the FLIP difference heat map beside the split image.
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
            show_diff: true,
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

/// Both sides rendered by the CPU renderer as RGB8 images.
pub fn render_sides(
    a: &Scene,
    b: &Scene,
    mesh_a: &Mesh,
    mesh_b: &Mesh,
    size: u32,
    encoding: Encoding,
) -> (RgbImage, RgbImage) {
    let opts = RenderOptions {
        width: size,
        height: size,
        term: Term::Full,
    };
    let img = |s: &Scene, m: &Mesh| {
        let rgb = render(s, m, &opts).to_rgb8(s.background, encoding);
        RgbImage::from_raw(size, size, rgb).unwrap_or_else(|| RgbImage::new(size, size))
    };
    (img(a, mesh_a), img(b, mesh_b))
}

fn to_color_image(img: &RgbImage) -> egui::ColorImage {
    egui::ColorImage::from_rgb([img.width() as usize, img.height() as usize], img.as_raw())
}

/// The images and figures last made.
#[derive(Default)]
pub struct CompareCache {
    key: Option<(Scene, Scene, Encoding)>,
    left: Option<TextureHandle>,
    right: Option<TextureHandle>,
    diff: Option<TextureHandle>,
    figures: Option<Result<crate::compare::Comparison, String>>,
}

/// Draws the comparison.
pub fn show(ui: &mut Ui, inputs: Inputs<'_>, state: &mut CompareState, cache: &mut CompareCache) {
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
        ui.checkbox(&mut state.show_diff, "Difference image (FLIP: black = equal)");
    });
    let ((la, a), (lb, b)) = sides(scene, state);
    let Some(mesh) = inputs.mesh else {
        note(ui, "The object has no mesh.");
        return;
    };
    let key = (a.clone(), b.clone(), inputs.encoding);
    if cache.key.as_ref() != Some(&key) || cache.left.is_none() || cache.right.is_none() {
        // The snapshot may hold another object.
        let other = if b.object != scene.object {
            crate::mesh::build(&b.object).ok()
        } else {
            None
        };
        let mesh_b = other.as_ref().unwrap_or(mesh);
        let (ia, ib) = render_sides(&a, &b, mesh, mesh_b, SIZE, inputs.encoding);
        set_texture(ui.ctx(), &mut cache.left, "lightlab-compare-left", to_color_image(&ia));
        set_texture(
            ui.ctx(),
            &mut cache.right,
            "lightlab-compare-right",
            to_color_image(&ib),
        );
        let cmp = crate::compare::compare(&ia, &ib).map_err(|e| e.to_string());
        if let Ok(c) = &cmp {
            set_texture(
                ui.ctx(),
                &mut cache.diff,
                "lightlab-compare-diff",
                to_color_image(&c.diff_image()),
            );
        }
        cache.figures = Some(cmp);
        cache.key = Some(key);
    }
    let side = ((ui.available_width() - 16.0) / if state.show_diff { 2.0 } else { 1.0 }).clamp(120.0, 420.0);
    ui.horizontal(|ui| {
        if let (Some(l), Some(r)) = (&cache.left, &cache.right) {
            let (rect, _) = ui.allocate_exact_size(Vec2::splat(side), egui::Sense::hover());
            let p = ui.painter_at(rect);
            let f = state.split.clamp(0.0, 1.0);
            let x = rect.left() + rect.width() * f;
            let uv = |u0: f32, u1: f32| egui::Rect::from_min_max(egui::pos2(u0, 0.0), egui::pos2(u1, 1.0));
            p.image(
                l.id(),
                egui::Rect::from_min_max(rect.min, egui::pos2(x, rect.bottom())),
                uv(0.0, f),
                Color32::WHITE,
            );
            p.image(
                r.id(),
                egui::Rect::from_min_max(egui::pos2(x, rect.top()), rect.max),
                uv(f, 1.0),
                Color32::WHITE,
            );
            p.line_segment(
                [egui::pos2(x, rect.top()), egui::pos2(x, rect.bottom())],
                Stroke::new(2.0, super::super::theme::ACCENT),
            );
            let font = FontId::proportional(16.0);
            for (pos, align, text) in [
                (rect.left_top() + Vec2::new(6.0, 4.0), Align2::LEFT_TOP, &la),
                (rect.right_top() + Vec2::new(-6.0, 4.0), Align2::RIGHT_TOP, &lb),
            ] {
                let r = p.text(pos, align, text, font.clone(), Color32::WHITE);
                p.rect_filled(r.expand(3.0), 3.0, Color32::from_black_alpha(160));
                p.text(pos, align, text, font.clone(), Color32::WHITE);
            }
        }
        if state.show_diff
            && let Some(t) = &cache.diff
        {
            let (rect, _) = ui.allocate_exact_size(Vec2::splat(side), egui::Sense::hover());
            ui.painter().image(
                t.id(),
                rect,
                egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0)),
                Color32::WHITE,
            );
            ui.painter().text(
                rect.left_top() + Vec2::new(6.0, 4.0),
                Align2::LEFT_TOP,
                "FLIP difference",
                FontId::proportional(16.0),
                Color32::WHITE,
            );
        }
    });
    match &cache.figures {
        Some(Ok(c)) => {
            ui.label(
                RichText::new(format!(
                    "max difference {} steps · RMSE {:.2} steps · {:.1} % of pixels more than 1 step off · FLIP mean {:.4}",
                    c.max_diff,
                    c.rmse,
                    100.0 * c.share_over_1,
                    c.flip_mean
                ))
                .strong(),
            );
        }
        Some(Err(e)) => {
            ui.label(RichText::new(e).color(Color32::from_rgb(255, 120, 100)));
        }
        None => {}
    }
    note(
        ui,
        "Both halves are the same view rendered by the f64 reference renderer; the figures compare the two whole images.",
    );
}
