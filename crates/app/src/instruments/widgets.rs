//! Small pieces the instruments share: a caption, a dim note, the label of the image an
//! instrument reads, a light's colour, and parts of a tab side by side (each saved by Export
//! PNG).

use egui::{Color32, Rect, RichText};

use lightlab_model::scene::Scene;

use super::render_cache;
use crate::theme;

/// A bold caption over a thumbnail.
pub(super) fn caption(ui: &mut egui::Ui, text: &str) {
    ui.label(RichText::new(text).strong().size(15.0));
}

/// A dim explanatory line.
pub(super) fn note(ui: &mut egui::Ui, text: &str) {
    ui.label(RichText::new(text).color(ui.visuals().weak_text_color()));
}

/// The label saying which image is shown (`f64` or `preview ¼ res`), painted in the top right
/// corner of `rect` on a dark ground.
pub fn paint_quality_tag(painter: &egui::Painter, rect: Rect, quality: render_cache::Quality) {
    let text = quality.label();
    let color = match quality {
        render_cache::Quality::Full => theme::QUALITY_FULL,
        render_cache::Quality::Preview => theme::QUALITY_PREVIEW,
    };
    let galley = painter.layout_no_wrap(text.to_string(), egui::FontId::proportional(12.0), color);
    let at = egui::pos2(rect.right() - galley.size().x - 6.0, rect.top() + 4.0);
    painter.rect_filled(
        Rect::from_min_size(at, galley.size()).expand2(egui::vec2(3.0, 1.0)),
        3.0,
        Color32::from_black_alpha(180),
    );
    painter.galley(at, galley, color);
}

/// A label widget saying which image the instrument reads, with the bound between a preview
/// and the f64 image on hover.
pub(super) fn quality_label(ui: &mut egui::Ui, quality: render_cache::Quality) -> egui::Response {
    let text = RichText::new(quality.label()).monospace().size(13.0);
    let text = match quality {
        render_cache::Quality::Full => text,
        render_cache::Quality::Preview => text.color(theme::QUALITY_PREVIEW),
    };
    ui.label(text).on_hover_text(quality.help())
}

/// The colour of light `i` in the instruments (the world view's gizmo colour).
pub(super) fn light_color(scene: &Scene, i: usize) -> Color32 {
    scene
        .lights
        .get(i)
        .map(crate::theme::light_color)
        .unwrap_or(Color32::LIGHT_GRAY)
}

/// A named part of a tab, drawn by a function (a plot and its legend).
pub(super) type Part<'a> = (&'static str, &'a dyn Fn(&mut egui::Ui));

/// Draws `parts` side by side in equal columns when the width available is at least
/// `min_width` points, else one below the other; appends each part's name and the rect it
/// took (what Export PNG saves) to `out`.
pub(super) fn side_by_side(ui: &mut egui::Ui, min_width: f32, parts: &[Part<'_>], out: &mut Vec<(String, Rect)>) {
    let mut draw = |ui: &mut egui::Ui, (name, f): &Part<'_>| {
        let r = ui.scope(|ui| f(ui)).response.rect;
        out.push((name.to_string(), r));
    };
    if ui.available_width() >= min_width {
        ui.columns(parts.len(), |c| {
            for (col, part) in c.iter_mut().zip(parts) {
                draw(col, part);
            }
        });
    } else {
        for part in parts {
            draw(ui, part);
        }
    }
}

/// The explorer's theme, for tests that show one instrument on its own.
pub fn apply_theme(ctx: &egui::Context) {
    crate::theme::apply(ctx);
}
