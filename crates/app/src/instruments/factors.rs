//! The factor maps: one factor of one light's term at a time over the object, in false
//! colour, with its colour bar and the value under the pointer: N·L, V·R (textbook) or N·H
//! (OpenGL), the spot angle φ, the distance d, f_rad and f_ang. The term images show only
//! their products; here each factor is seen on its own.
//!
//! The values are the f64 core's ([`lightlab_render::cpu::factor_map`]) on the screen view's own pixel
//! grid ([`super::render_cache`]), so a pixel here is the inspector's and the term strip's
//! pixel. Where a factor does not exist (d and f_rad of a directional light, φ and f_ang of a
//! light that is no spotlight, f_ang outside a spot's cone) the map is striped grey and says
//! why, rather than showing a 0 the eye would read as a value. The map is made once for a
//! scene, size, light and factor, and kept while they stay the same.

use egui::{Color32, Rect, RichText, Sense, Stroke, TextureHandle, Ui, Vec2};
use serde::{Deserialize, Serialize};

use super::Inputs;
use super::colour_map::{ColourMap, UNDEFINED};
use super::render_cache::RenderCache;
use super::textures::{set_texture, unit_uv};
use super::widgets::{caption, light_color, note};
use crate::theme;
use lightlab_model::mesh::Mesh;
use lightlab_model::scene::Scene;
use lightlab_model::shading::Model;
use lightlab_render::cpu::{Factor, FactorMap, FactorValue, factor_map};
use lightlab_teach::readout::NumberFormat;

/// What the colour bar's two ends are.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum BarRange {
    /// The factor's own range: `[−1, 1]` for N·L and V·R (or N·H), on the diverging map;
    /// `[0°, 180°]` for φ; `[0, 1]` for f_rad and f_ang; `[0, the largest d]` for d.
    #[default]
    Natural,
    /// N·L and V·R (or N·H) as the model uses them, `max(·, 0)` on `[0, 1]`: what is below 0
    /// takes 0's colour. The other factors: their natural range.
    Clamped,
    /// From the smallest to the largest value on the map (the natural range where they are
    /// equal or there are none).
    Data,
}

/// The factor maps' settings.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct FactorsState {
    /// The factor mapped.
    pub factor: Factor,
    /// The light (index into the scene's lights); the first one where it is out of range.
    pub light: usize,
    /// The colour bar's range.
    pub range: BarRange,
}

/// Whether the factor is a signed cosine in `[−1, 1]` (N·L, V·R or N·H).
fn is_cosine(f: Factor) -> bool {
    matches!(f, Factor::NDotL | Factor::SpecCos)
}

/// A map's colour bar: the values at its two ends and its colour map.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bar {
    /// The value at the bar's left end (0 along it).
    pub lo: f64,
    /// The value at its right end (1 along it), above `lo`.
    pub hi: f64,
    /// The colours.
    pub map: ColourMap,
}

impl Bar {
    /// The bar of `map` for `range` (see [`BarRange`]).
    pub fn for_map(map: &FactorMap, range: BarRange) -> Bar {
        let data = map.range();
        let natural = match map.factor {
            Factor::NDotL | Factor::SpecCos => (-1.0, 1.0),
            Factor::SpotAngle => (0.0, 180.0),
            Factor::Distance => (0.0, data.map_or(1.0, |(_, hi)| hi).max(1e-9)),
            Factor::FRad | Factor::FAng => (0.0, 1.0),
        };
        let viridis = |(lo, hi)| Bar {
            lo,
            hi,
            map: ColourMap::Viridis,
        };
        match range {
            BarRange::Natural if is_cosine(map.factor) => Bar {
                lo: -1.0,
                hi: 1.0,
                map: ColourMap::Diverging,
            },
            BarRange::Clamped if is_cosine(map.factor) => viridis((0.0, 1.0)),
            BarRange::Data => match data {
                Some((lo, hi)) if hi - lo > 1e-12 * hi.abs().max(lo.abs()).max(1.0) => viridis((lo, hi)),
                _ => Bar::for_map(map, BarRange::Natural),
            },
            _ => viridis(natural),
        }
    }

    /// Where `v` sits along the bar, 0 (left end) to 1 (right end), clamped.
    pub fn position(&self, v: f64) -> f64 {
        ((v - self.lo) / (self.hi - self.lo)).clamp(0.0, 1.0)
    }

    /// The colour of `v`.
    pub fn colour(&self, v: f64) -> Color32 {
        self.map.at(self.position(v))
    }

    /// Whether `v` lies beyond either end (and so takes that end's colour).
    pub fn beyond(&self, v: f64) -> bool {
        v < self.lo || v > self.hi
    }
}

/// The map last made and its textures.
#[derive(Default)]
pub struct FactorsCache {
    /// What the map was made for: the scene, the grid's size, the light and the factor.
    key: Option<(Scene, [u32; 2], usize, Factor)>,
    map: Option<FactorMap>,
    /// How many maps have been made (each one a pass of the f64 core).
    made: u64,
    /// The map's texture and the `made` count and bar it was coloured for.
    texture: Option<TextureHandle>,
    texture_of: Option<(u64, Bar)>,
    /// The colour bar's texture and the colour map it shows.
    bar_texture: Option<TextureHandle>,
    bar_of: Option<ColourMap>,
    /// The screen view's pixel under the pointer (while the pointer is over it).
    screen_hover: Option<[u32; 2]>,
}

impl FactorsCache {
    /// The map of `factor` for light `light` of `scene` on a `size` grid: made now if it is
    /// not the one held.
    pub fn map_for(
        &mut self,
        scene: &Scene,
        mesh: &Mesh,
        size: [u32; 2],
        light: usize,
        factor: Factor,
    ) -> Option<&FactorMap> {
        let fresh = match &self.key {
            Some((s, z, l, f)) => s == scene && *z == size && *l == light && *f == factor,
            None => false,
        };
        if !fresh {
            self.map = factor_map(scene, mesh, size[0], size[1], light, factor);
            self.key = Some((scene.clone(), size, light, factor));
            self.made += 1;
        }
        self.map.as_ref()
    }

    /// How many maps have been made since this cache was new.
    pub fn maps_made(&self) -> u64 {
        self.made
    }

    /// The map held, if it was made for `scene` on a `size` grid (any light and factor).
    fn map_of(&self, scene: &Scene, size: [u32; 2]) -> Option<&FactorMap> {
        match &self.key {
            Some((s, z, _, _)) if s == scene && *z == size => self.map.as_ref(),
            _ => None,
        }
    }
}

/// The map as an image: each defined value in its colour on `bar`, undefined pixels striped
/// in [`UNDEFINED`]'s greys, the background transparent.
pub fn map_image(map: &FactorMap, bar: &Bar) -> egui::ColorImage {
    let w = map.width as usize;
    let pixels = map
        .values
        .iter()
        .enumerate()
        .map(|(i, v)| match v {
            None => Color32::TRANSPARENT,
            Some(FactorValue::Defined(x)) => bar.colour(*x),
            Some(FactorValue::Undefined(_)) => UNDEFINED[((i % w + i / w) / 5) % 2],
        })
        .collect();
    egui::ColorImage::new([w, map.height as usize], pixels)
}

/// What the pointer's pixel holds, written out: `pixel (x, y): N·L = 0.731`, with what the
/// model uses where the bar clamps or the factor is undefined.
pub fn describe(
    map: &FactorMap,
    bar: &Bar,
    range: BarRange,
    model: Model,
    pixel: [u32; 2],
    format: NumberFormat,
) -> String {
    let [x, y] = pixel;
    let name = map.factor.name(model);
    let at = format!("pixel ({x}, {y})");
    match map.at(x, y) {
        None => format!("{at}: background (no surface)"),
        Some(FactorValue::Undefined(why)) => format!("{at}: {name} undefined: {}", why.explain()),
        Some(FactorValue::Defined(v)) => {
            let mut s = format!("{at}: {name} = {}{}", format.num(v), map.factor.unit());
            if range == BarRange::Clamped && is_cosine(map.factor) && v < 0.0 {
                s.push_str(&format!(" (the model uses max({name}, 0) = 0)"));
            } else if bar.beyond(v) {
                s.push_str(" (beyond the bar: its end's colour)");
            }
            s
        }
    }
}

/// One sentence on what the factor is and where the model uses it.
fn about(factor: Factor, model: Model) -> &'static str {
    match (factor, model) {
        (Factor::NDotL, _) => {
            "N·L: the cosine of the angle of incidence. The diffuse term uses max(N·L, 0); below 0 the light is behind the surface."
        }
        (Factor::SpecCos, Model::Textbook) => {
            "V·R: how close the viewer is to the mirror direction R = 2(N·L)N − L. The specular term uses max(V·R, 0)^ns, where N·L > 0."
        }
        (Factor::SpecCos, Model::OpenGl) => {
            "N·H: how close the normal is to the half vector H = normalize(L + V). OpenGL's specular term uses max(N·H, 0)^s, where N·L > 0."
        }
        (Factor::SpotAngle, _) => {
            "φ: the angle between the spotlight's axis and the ray from the light to the point, in degrees. The point is lit where φ ≤ the cutoff."
        }
        (Factor::Distance, _) => {
            "d: the distance from the light to the point, in scene units; f_rad is a function of it."
        }
        (Factor::FRad, _) => {
            "f_rad = 1/(a0 + a1·d + a2·d²): the radial attenuation, which scales the light's whole term."
        }
        (Factor::FAng, _) => "f_ang = cos^al φ inside the spotlight's cone: the angular attenuation.",
    }
}

/// The range buttons' text for `factor`.
fn range_title(factor: Factor, range: BarRange) -> String {
    match (range, factor) {
        (BarRange::Natural, Factor::NDotL | Factor::SpecCos) => "natural [−1, 1]".into(),
        (BarRange::Natural, Factor::SpotAngle) => "natural [0°, 180°]".into(),
        (BarRange::Natural, Factor::Distance) => "natural [0, largest d]".into(),
        (BarRange::Natural, _) => "natural [0, 1]".into(),
        (BarRange::Clamped, _) => "clamped [0, 1]: the model's max(·, 0)".into(),
        (BarRange::Data, _) => "from the data [min, max]".into(),
    }
}

/// Draws the factor maps.
pub fn show(
    ui: &mut Ui,
    inputs: Inputs<'_>,
    state: &mut FactorsState,
    renders: &RenderCache,
    cache: &mut FactorsCache,
    pin: Option<[u32; 2]>,
    format: NumberFormat,
) {
    let model = inputs.scene.model;
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new("Factor").strong());
        for f in Factor::ALL {
            ui.selectable_value(&mut state.factor, f, f.name(model))
                .on_hover_text(about(f, model));
        }
    });
    let lights = &inputs.scene.lights;
    if lights.is_empty() {
        note(ui, "The scene has no lights: no factor to map.");
        return;
    }
    if state.light >= lights.len() {
        state.light = 0;
    }
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new("Light").strong());
        for (i, l) in lights.iter().enumerate() {
            let text = RichText::new(format!("light {i} · {}", l.kind.name())).color(light_color(inputs.scene, i));
            ui.selectable_value(&mut state.light, i, text);
        }
    });
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new("Colour bar").strong());
        let choices: &[BarRange] = if is_cosine(state.factor) {
            &[BarRange::Natural, BarRange::Clamped, BarRange::Data]
        } else {
            &[BarRange::Natural, BarRange::Data]
        };
        if !choices.contains(&state.range) {
            state.range = BarRange::Natural;
        }
        for r in choices {
            ui.selectable_value(&mut state.range, *r, range_title(state.factor, *r));
        }
    });
    let Some(mesh) = inputs.mesh else {
        note(ui, "The object has no mesh.");
        return;
    };
    let Some(g) = renders.grid() else {
        note(ui, "Switch the screen view on: the map is made on its pixel grid.");
        return;
    };
    // The map is made on the grid the other instruments read now: the preview's while the
    // scene moves, the screen view's own at rest.
    let (scene, size) = (&g.scene, renders.image_size().unwrap_or(g.size));
    cache.map_for(scene, mesh, size, state.light, state.factor);
    let Some(map) = cache.map.as_ref() else {
        return;
    };
    let bar = Bar::for_map(map, state.range);
    if cache.texture.is_none() || cache.texture_of != Some((cache.made, bar)) {
        set_texture(
            ui.ctx(),
            &mut cache.texture,
            "lightlab-factor-map",
            map_image(map, &bar),
        );
        cache.texture_of = Some((cache.made, bar));
    }
    if cache.bar_texture.is_none() || cache.bar_of != Some(bar.map) {
        let strip = (0..256).map(|i| bar.map.at(i as f64 / 255.0)).collect();
        set_texture(
            ui.ctx(),
            &mut cache.bar_texture,
            "lightlab-factor-bar",
            egui::ColorImage::new([256, 1], strip),
        );
        cache.bar_of = Some(bar.map);
    }
    let (Some(tex), Some(bar_tex)) = (cache.texture.clone(), cache.bar_texture.clone()) else {
        return;
    };
    let name = state.factor.name(model);
    let light_name = format!("light {}", state.light);
    ui.add_space(4.0);
    let mut hovered = None;
    ui.horizontal_top(|ui| {
        let avail = ui.available_width();
        let aspect = size[1] as f32 / size[0].max(1) as f32;
        let side = (avail * 0.5).clamp(120.0_f32.min(avail), 420.0);
        ui.vertical(|ui| {
            ui.set_width(side);
            ui.horizontal(|ui| {
                caption(ui, &format!("{name} of {light_name}"));
                super::widgets::quality_label(ui, renders.quality());
            });
            let (rect, resp) = ui.allocate_exact_size(Vec2::new(side, side * aspect), Sense::hover());
            resp.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Image, true, "factor map"));
            ui.painter().image(tex.id(), rect, unit_uv(), Color32::WHITE);
            ui.painter()
                .rect_stroke(rect, 2.0, Stroke::new(1.0, theme::FACTOR_IMAGE_OUTLINE), egui::StrokeKind::Outside);
            if let Some(pos) = resp.hover_pos() {
                let local = (pos - rect.min) / rect.size();
                let px = (local.x * size[0] as f32).floor();
                let py = (local.y * size[1] as f32).floor();
                if px >= 0.0 && py >= 0.0 && (px as u32) < size[0] && (py as u32) < size[1] {
                    hovered = Some([px as u32, py as u32]);
                }
            }
        });
        ui.add_space(12.0);
        ui.vertical(|ui| {
            // The pointer's pixel, in the map or the screen view; else the Inspector's pin.
            let pointed = hovered.or(cache.screen_hover.map(|p| renders.image_pixel(p)));
            let pinned = pin.filter(|_| pointed.is_none()).map(|p| renders.image_pixel(p));
            let pixel = pointed.or(pinned);
            colour_bar(ui, &bar, bar_tex.id(), map, pixel, name, state.factor.unit(), format);
            ui.add_space(6.0);
            let text = match pixel {
                Some(p) if pinned.is_some() => {
                    format!("{} (the pinned pixel)", describe(map, &bar, state.range, model, p, format))
                }
                Some(p) => describe(map, &bar, state.range, model, p, format),
                None => "Hover the map or the screen view to read the value under the pointer.".into(),
            };
            ui.label(RichText::new(text).monospace().size(15.0));
            ui.add_space(6.0);
            legend(ui, map);
            ui.add_space(6.0);
            note(ui, about(state.factor, model));
            if !lights[state.light].enabled {
                note(ui, "This light is switched off: its factors are shown as if it were on.");
            }
            if scene.shading != lightlab_model::scene::Shading::Pixel {
                note(
                    ui,
                    "Each pixel's factor is at its interpolated point and normal; Gouraud and flat shading evaluate the model at the vertices or faces instead.",
                );
            }
        });
    });
}

/// The colour bar: the gradient, its ends and middle written under it, and a mark at the
/// pointer's value.
#[allow(clippy::too_many_arguments)]
fn colour_bar(
    ui: &mut Ui,
    bar: &Bar,
    texture: egui::TextureId,
    map: &FactorMap,
    pixel: Option<[u32; 2]>,
    name: &str,
    unit: &str,
    format: NumberFormat,
) {
    ui.label(RichText::new(format!("Colour bar: {name}")).strong());
    let width = ui.available_width().clamp(120.0, 360.0);
    let (rect, resp) = ui.allocate_exact_size(Vec2::new(width, 20.0), Sense::hover());
    let (lo, hi) = (format.num(bar.lo), format.num(bar.hi));
    resp.widget_info(|| {
        egui::WidgetInfo::labeled(
            egui::Role::Image,
            true,
            format!("colour bar from {lo}{unit} to {hi}{unit}"),
        )
    });
    let painter = ui.painter();
    painter.image(texture, rect, unit_uv(), Color32::WHITE);
    painter.rect_stroke(
        rect,
        0.0,
        Stroke::new(1.0, theme::FACTOR_BAR_OUTLINE),
        egui::StrokeKind::Outside,
    );
    if let Some([x, y]) = pixel
        && let Some(FactorValue::Defined(v)) = map.at(x, y)
    {
        let t = bar.position(v) as f32;
        let at = rect.left() + t * rect.width();
        let accent = super::super::theme::ACCENT;
        painter.line_segment(
            [egui::pos2(at, rect.top() - 4.0), egui::pos2(at, rect.bottom() + 4.0)],
            Stroke::new(2.5, accent),
        );
        let tip = egui::pos2(at, rect.top() - 4.0);
        painter.add(egui::Shape::convex_polygon(
            vec![tip, tip + egui::vec2(-6.0, -8.0), tip + egui::vec2(6.0, -8.0)],
            bar.colour(v),
            Stroke::new(1.5, accent),
        ));
    }
    let ticks = Rect::from_min_size(rect.left_bottom() + egui::vec2(0.0, 4.0), Vec2::new(width, 16.0));
    ui.allocate_rect(ticks, Sense::hover());
    let font = egui::FontId::monospace(13.0);
    let colour = ui.visuals().text_color();
    let mid = 0.5 * (bar.lo + bar.hi);
    for (v, align, x) in [
        (bar.lo, egui::Align2::LEFT_TOP, ticks.left()),
        (mid, egui::Align2::CENTER_TOP, ticks.center().x),
        (bar.hi, egui::Align2::RIGHT_TOP, ticks.right()),
    ] {
        let text = format!("{}{unit}", format.num(v));
        ui.painter()
            .text(egui::pos2(x, ticks.top()), align, text, font.clone(), colour);
    }
}

/// What the stripes mean: each reason the factor is undefined on this map, with its pixels.
fn legend(ui: &mut Ui, map: &FactorMap) {
    let counts = map.undefined_counts();
    if counts.is_empty() {
        return;
    }
    ui.horizontal(|ui| {
        let (r, _) = ui.allocate_exact_size(Vec2::splat(14.0), Sense::hover());
        ui.painter().rect_filled(r, 0.0, UNDEFINED[1]);
        ui.painter()
            .rect_filled(Rect::from_min_size(r.min, Vec2::splat(7.0)), 0.0, UNDEFINED[0]);
        ui.label(RichText::new("striped grey: undefined here, not 0").strong());
    });
    for (why, n) in counts {
        ui.label(format!("  {n} px: {}", why.explain()));
    }
}

/// The screen view's part while the Factors tab is open: the value of the pixel under the
/// pointer, written beside it, from the map held for `scene` on a `size` grid (the screen
/// view's own). Returns whether the pixel under the pointer changed (the dock, drawn before
/// the screen view, then draws again to mark it on the bar).
#[allow(clippy::too_many_arguments)]
pub fn screen_overlay(
    painter: &egui::Painter,
    response: &egui::Response,
    rect: Rect,
    scene: &Scene,
    size: [u32; 2],
    state: &FactorsState,
    cache: &mut FactorsCache,
    renders: &RenderCache,
    format: NumberFormat,
) -> bool {
    let pixel = response.hover_pos().and_then(|pos| {
        let ppp = size[0] as f32 / rect.width().max(1.0);
        let local = (pos - rect.min) * ppp;
        let (x, y) = (local.x.floor(), local.y.floor());
        (x >= 0.0 && y >= 0.0 && (x as u32) < size[0] && (y as u32) < size[1]).then_some(([x as u32, y as u32], pos))
    });
    let changed = cache.screen_hover != pixel.map(|(p, _)| p);
    cache.screen_hover = pixel.map(|(p, _)| p);
    let map_size = renders.image_size().unwrap_or(size);
    if let (Some((p, pos)), Some(map)) = (pixel, cache.map_of(scene, map_size))
        && map.light == state.light
        && map.factor == state.factor
    {
        let bar = Bar::for_map(map, state.range);
        let name = map.factor.name(scene.model);
        let q = renders.image_pixel(p);
        let (text, swatch) = match map.at(q[0], q[1]) {
            None => return changed,
            Some(FactorValue::Defined(v)) => (
                format!("{name} = {}{}", format.num(v), map.factor.unit()),
                bar.colour(v),
            ),
            Some(FactorValue::Undefined(_)) => (format!("{name} undefined"), UNDEFINED[1]),
        };
        let font = egui::FontId::monospace(15.0);
        let galley = painter.layout_no_wrap(text, font, Color32::WHITE);
        let at = pos + egui::vec2(16.0, 12.0);
        let bg = Rect::from_min_size(at, galley.size() + egui::vec2(30.0, 8.0));
        painter.rect_filled(bg, 4.0, Color32::from_black_alpha(200));
        painter.rect_filled(
            Rect::from_min_size(at + egui::vec2(5.0, 4.0), Vec2::splat(galley.size().y)),
            2.0,
            swatch,
        );
        painter.galley(at + egui::vec2(24.0, 4.0), galley, Color32::WHITE);
    }
    changed
}

#[cfg(test)]
mod tests {
    use super::*;
    use lightlab_render::cpu::Undefined;

    fn map_of(factor: Factor, values: Vec<Option<FactorValue>>) -> FactorMap {
        FactorMap {
            width: values.len() as u32,
            height: 1,
            factor,
            light: 0,
            values,
        }
    }

    #[test]
    fn the_bar_of_a_cosine_is_signed_diverging_or_the_models_clamped_range() {
        let m = map_of(
            Factor::NDotL,
            vec![Some(FactorValue::Defined(-0.5)), Some(FactorValue::Defined(0.25)), None],
        );
        let natural = Bar::for_map(&m, BarRange::Natural);
        assert_eq!((natural.lo, natural.hi, natural.map), (-1.0, 1.0, ColourMap::Diverging));
        assert_eq!(natural.position(0.0), 0.5);
        let clamped = Bar::for_map(&m, BarRange::Clamped);
        assert_eq!((clamped.lo, clamped.hi, clamped.map), (0.0, 1.0, ColourMap::Viridis));
        assert_eq!(clamped.colour(-0.5), clamped.colour(0.0), "below 0 is 0's colour");
        let data = Bar::for_map(&m, BarRange::Data);
        assert_eq!((data.lo, data.hi), (-0.5, 0.25));
        let text = describe(
            &m,
            &clamped,
            BarRange::Clamped,
            Model::Textbook,
            [0, 0],
            NumberFormat::default(),
        );
        assert_eq!(text, "pixel (0, 0): N·L = -0.500 (the model uses max(N·L, 0) = 0)");
        let bg = describe(
            &m,
            &clamped,
            BarRange::Clamped,
            Model::Textbook,
            [2, 0],
            NumberFormat::default(),
        );
        assert_eq!(bg, "pixel (2, 0): background (no surface)");
    }

    #[test]
    fn undefined_pixels_are_striped_grey_and_explained() {
        let m = map_of(
            Factor::FAng,
            vec![
                Some(FactorValue::Defined(1.0)),
                Some(FactorValue::Undefined(Undefined::OutsideCone)),
                None,
            ],
        );
        let bar = Bar::for_map(&m, BarRange::Natural);
        let img = map_image(&m, &bar);
        assert_eq!(img.pixels[0], ColourMap::Viridis.at(1.0));
        assert!(UNDEFINED.contains(&img.pixels[1]));
        assert_eq!(img.pixels[2], Color32::TRANSPARENT);
        let text = describe(
            &m,
            &bar,
            BarRange::Natural,
            Model::Textbook,
            [1, 0],
            NumberFormat::default(),
        );
        assert!(text.contains("f_ang undefined: outside the spotlight's cone"), "{text}");
        assert_eq!(m.undefined_counts(), vec![(Undefined::OutsideCone, 1)]);
    }

    #[test]
    fn a_constant_map_keeps_its_natural_bar_from_the_data() {
        let m = map_of(Factor::FRad, vec![Some(FactorValue::Defined(0.3)); 3]);
        let b = Bar::for_map(&m, BarRange::Data);
        assert_eq!((b.lo, b.hi), (0.0, 1.0));
        let m = map_of(
            Factor::Distance,
            vec![Some(FactorValue::Defined(2.0)), Some(FactorValue::Defined(4.0))],
        );
        assert_eq!(Bar::for_map(&m, BarRange::Natural).hi, 4.0);
    }

    #[test]
    fn the_map_is_made_once_while_scene_size_light_and_factor_stay_the_same() {
        let scene = Scene::default();
        let mesh = lightlab_model::mesh::build(&scene.object).unwrap();
        let mut cache = FactorsCache::default();
        for _ in 0..3 {
            assert!(cache.map_for(&scene, &mesh, [32, 24], 0, Factor::NDotL).is_some());
        }
        assert_eq!(cache.maps_made(), 1);
        cache.map_for(&scene, &mesh, [32, 24], 0, Factor::Distance);
        assert_eq!(cache.maps_made(), 2, "another factor");
        let mut moved = scene.clone();
        moved.camera.eye.x += 0.5;
        cache.map_for(&moved, &mesh, [32, 24], 0, Factor::Distance);
        cache.map_for(&moved, &mesh, [32, 24], 0, Factor::Distance);
        assert_eq!(cache.maps_made(), 3, "another scene, then the same again");
        cache.map_for(&moved, &mesh, [40, 24], 0, Factor::Distance);
        assert_eq!(cache.maps_made(), 4, "another size");
    }
}
