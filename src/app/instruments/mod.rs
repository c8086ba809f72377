//! Teaching instruments: a pixel inspector that writes the lecture's equation with the
//! numbers put in, live plots of the attenuation functions and the specular lobe, the
//! term-by-term views, an over-range view and a split-screen comparison.
//!
//! Every instrument is a self-contained widget taking the scene (plus its mesh) and a small
//! serde state of its own ([`InstrumentsState`]); nothing here knows the explorer. The
//! explorer shows them in one window ([`Instruments::window`]); the screen view asks which
//! scene to draw ([`Instruments::screen_scene`]) and lets the pixel inspector pin and mark
//! points over it ([`Instruments::screen_overlay`]); the world view lets it mark the pinned
//! point ([`Instruments::paint_world_marker`]). Images are made by the f64 CPU reference renderer at thumbnail size and
//! cached: nothing is recomputed, and nothing repaints, while the scene stays the same.

pub mod compare;
pub mod inspector;
pub mod over_range;
pub mod plots;
pub mod terms;

use egui::{Color32, Rect, RichText, TextureHandle, TextureOptions};
use serde::{Deserialize, Serialize};

use crate::cpu::Image;
use crate::mesh::Mesh;
use crate::output::{Encoding, encode_channel};
use crate::scene::Scene;
use crate::shading::{Rgb, Term};

use super::world_camera::Projector;

pub use inspector::{Pin, pick};

/// The instruments window's tabs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum InstrumentTab {
    /// The pixel inspector: every factor of the model at the pinned point.
    #[default]
    Inspector,
    /// f_rad(d), f_ang(φ) and the specular lobe.
    Plots,
    /// Emission, ambient, diffuse, specular and the full sum side by side.
    Terms,
    /// Pixels whose unclamped intensity exceeds 1.
    OverRange,
    /// Two settings side by side, with a difference image.
    Compare,
}

impl InstrumentTab {
    /// Every tab, in display order.
    pub const ALL: [InstrumentTab; 5] = [
        InstrumentTab::Inspector,
        InstrumentTab::Plots,
        InstrumentTab::Terms,
        InstrumentTab::OverRange,
        InstrumentTab::Compare,
    ];

    /// The tab's title.
    pub fn title(self) -> &'static str {
        match self {
            InstrumentTab::Inspector => "Inspector",
            InstrumentTab::Plots => "Plots",
            InstrumentTab::Terms => "Terms",
            InstrumentTab::OverRange => "Over-range",
            InstrumentTab::Compare => "Compare",
        }
    }
}

/// The instruments window's narrowest width, points.
const MIN_WIDTH: f32 = 380.0;

/// Everything the instruments remember (plain data, serialisable).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct InstrumentsState {
    /// Whether the instruments window is open.
    pub open: bool,
    /// The open tab.
    pub tab: InstrumentTab,
    /// The pixel inspector's settings and pinned point.
    pub inspector: inspector::InspectorState,
    /// The term views' settings.
    pub terms: terms::TermsState,
    /// The over-range view's settings.
    pub over_range: over_range::OverRangeState,
    /// The comparison's settings (and saved snapshot).
    pub compare: compare::CompareState,
}

impl InstrumentsState {
    /// Checks a restored state: a pinned point must be finite, the split inside the image,
    /// the comparison preset one that exists, and the saved snapshot a scene that `check`
    /// accepts (it gets dropped otherwise).
    pub fn validated(mut self, check: impl Fn(&Scene) -> Option<Scene>) -> Self {
        if let Some(p) = self.inspector.pin
            && !(p.position.is_finite() && p.normal.is_finite())
        {
            self.inspector.pin = None;
        }
        if !(0.0..=1.0).contains(&self.compare.split) {
            self.compare.split = 0.5;
        }
        if crate::scene::presets::find(&self.compare.preset).is_none() {
            self.compare.preset = compare::CompareState::default().preset;
        }
        self.compare.snapshot = self.compare.snapshot.as_ref().and_then(check);
        self
    }
}

/// The instruments: their state and the images they cache.
#[derive(Default)]
pub struct Instruments {
    /// Persistent settings.
    pub state: InstrumentsState,
    terms_cache: terms::TermsCache,
    over_cache: over_range::OverRangeCache,
    compare_cache: compare::CompareCache,
}

/// What the instruments look at.
#[derive(Clone, Copy)]
pub struct Inputs<'a> {
    /// The scene being edited.
    pub scene: &'a Scene,
    /// Its object's mesh (`None` when it could not be built).
    pub mesh: Option<&'a Mesh>,
    /// How intensities become pixels in the images.
    pub encoding: Encoding,
}

impl Instruments {
    /// The instruments resuming `state` (nothing cached yet).
    pub fn with_state(state: InstrumentsState) -> Self {
        Instruments {
            state,
            ..Default::default()
        }
    }

    /// Shows the instruments window (when open). `term` is the screen view's term: the term
    /// views set it. Returns whether the window changed something outside itself (the caller
    /// repaints then).
    pub fn window(&mut self, ctx: &egui::Context, inputs: Inputs<'_>, term: &mut Term) -> bool {
        if !self.state.open {
            return false;
        }
        // At first 660 points wide at the top right. On a narrow window (a projector at a
        // large UI scale) that would hide the screen view, so it starts narrower, over the
        // controls panel on the left, leaving the screen view free to click in.
        let content = ctx.content_rect();
        let narrow = content.width() < 1100.0;
        let width = if narrow {
            MIN_WIDTH.min(content.width() - 24.0)
        } else {
            660.0
        };
        let pos = if narrow {
            content.left_top() + egui::vec2(8.0, 56.0)
        } else {
            content.right_top() + egui::vec2(-width - 12.0, 56.0)
        };
        let mut open = true;
        let before = (*term, self.state.terms.clone());
        egui::Window::new("Instruments")
            .id(egui::Id::unique("lightlab-instruments"))
            .open(&mut open)
            .default_pos(pos)
            .default_size([width, (ctx.content_rect().height() - 70.0).clamp(300.0, 640.0)])
            .min_width(MIN_WIDTH)
            .resizable(true)
            .show(ctx, |ui| self.ui(ui, inputs, term));
        if !open {
            self.state.open = false;
        }
        before != (*term, self.state.terms.clone()) || !open
    }

    /// The instruments' contents (tab bar and the open tab), for a window or a panel.
    pub fn ui(&mut self, ui: &mut egui::Ui, inputs: Inputs<'_>, term: &mut Term) {
        ui.horizontal(|ui| {
            for t in InstrumentTab::ALL {
                ui.selectable_value(&mut self.state.tab, t, RichText::new(t.title()).size(16.0));
            }
        });
        ui.separator();
        egui::ScrollArea::vertical()
            .auto_shrink([false, false])
            .show(ui, |ui| match self.state.tab {
                InstrumentTab::Inspector => inspector::show(ui, inputs, &mut self.state.inspector),
                InstrumentTab::Plots => plots::show(ui, inputs.scene, &self.state.inspector),
                InstrumentTab::Terms => terms::show(ui, inputs, &mut self.state.terms, &mut self.terms_cache, term),
                InstrumentTab::OverRange => {
                    over_range::show(ui, inputs, &mut self.state.over_range, &mut self.over_cache)
                }
                InstrumentTab::Compare => compare::show(ui, inputs, &mut self.state.compare, &mut self.compare_cache),
            });
    }
}

impl Instruments {
    /// Marks the pinned point with its arrows in the world view (drawn by `painter`, projected
    /// by `proj`), while the instruments are open.
    pub fn paint_world_marker(&self, painter: &egui::Painter, proj: &Projector, scene: &Scene) {
        if let (true, Some(pin)) = (self.state.open, self.state.inspector.pin) {
            inspector::paint_world_marker(painter, proj, scene, &pin, &self.state.inspector);
        }
    }

    /// The scene the screen view shows: `shown` itself, or with one light alone while the
    /// term views' "one light" choice applies to the screen view and the instruments are open.
    pub fn screen_scene(&self, shown: Scene) -> Scene {
        let t = &self.state.terms;
        if self.state.open && t.solo.is_some() && t.solo_in_screen {
            solo(&shown, t.solo)
        } else {
            shown
        }
    }

    /// The screen view's part, drawn over it: while the instruments are open a click on the
    /// object pins the point under the pointer, and the pinned point is marked with its N, L,
    /// V and R (or H) arrows. `shown` is the scene exactly as the view rendered it into `rect`,
    /// `mesh` its object's mesh and `size` the image size in pixels. Returns what the status
    /// line should say after a click.
    pub fn screen_overlay(
        &mut self,
        ui: &egui::Ui,
        response: &egui::Response,
        rect: Rect,
        shown: &Scene,
        mesh: &Mesh,
        size: [u32; 2],
    ) -> Option<String> {
        if !self.state.open {
            return None;
        }
        let mut status = None;
        if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            let ppp = ui.ctx().pixels_per_point();
            let local = (pos - rect.min) * ppp;
            if local.x >= 0.0 && local.y >= 0.0 {
                let (px, py) = (local.x.floor() as u32, local.y.floor() as u32);
                let pin = pick(shown, mesh, size[0], size[1], px, py);
                status = Some(match &pin {
                    Some(p) => format!("Pinned pixel ({px}, {py}): P = {}", inspector::fmt_vec(p.position)),
                    None => format!("Pixel ({px}, {py}) shows the background: nothing pinned"),
                });
                self.state.inspector.pin = pin;
                if pin.is_some() && !matches!(self.state.tab, InstrumentTab::Inspector | InstrumentTab::Plots) {
                    self.state.tab = InstrumentTab::Inspector;
                }
            }
        }
        let t = &self.state.terms;
        if let (Some(i), true) = (t.solo, t.solo_in_screen)
            && i < shown.lights.len()
        {
            let text = format!("light {i} only (instruments · terms)");
            ui.painter_at(rect).text(
                rect.left_bottom() + egui::vec2(8.0, -8.0),
                egui::Align2::LEFT_BOTTOM,
                text,
                egui::FontId::proportional(15.0),
                super::theme::ACCENT,
            );
        }
        if let Some(pin) = self.state.inspector.pin {
            let painter = ui.painter_at(rect);
            inspector::paint_screen_marker(
                &painter,
                rect,
                ui.ctx().pixels_per_point(),
                shown,
                mesh,
                size,
                &pin,
                &self.state.inspector,
            );
        }
        status
    }
}

/// The explorer's theme, for tests that show one instrument on its own.
pub fn apply_theme(ctx: &egui::Context) {
    super::theme::apply(ctx);
}

/// The scene with only light `index` enabled (the others switched off), or the scene itself
/// when `index` is `None` or out of range.
pub fn solo(scene: &Scene, index: Option<usize>) -> Scene {
    let mut s = scene.clone();
    if let Some(i) = index
        && i < s.lights.len()
    {
        for (k, l) in s.lights.iter_mut().enumerate() {
            l.enabled = l.enabled && k == i;
        }
    }
    s
}

/// An RGBA egui image of `img` (background where nothing is covered), encoded like the screen
/// view.
pub fn color_image(img: &Image, background: Rgb, encoding: Encoding) -> egui::ColorImage {
    let rgb = img.to_rgb8(background, encoding);
    egui::ColorImage::from_rgb([img.width as usize, img.height as usize], &rgb)
}

/// Loads or replaces a cached texture.
fn set_texture(ctx: &egui::Context, slot: &mut Option<TextureHandle>, name: &str, image: egui::ColorImage) {
    match slot {
        Some(t) => t.set(image, TextureOptions::LINEAR),
        None => *slot = Some(ctx.load_texture(name, image, TextureOptions::LINEAR)),
    }
}

/// One 8-bit channel of a linear value as the screen shows it.
fn to_u8(v: f64, encoding: Encoding) -> u8 {
    encode_channel(v, encoding)
}

/// A bold caption over a thumbnail.
fn caption(ui: &mut egui::Ui, text: &str) {
    ui.label(RichText::new(text).strong().size(15.0));
}

/// A dim explanatory line.
fn note(ui: &mut egui::Ui, text: &str) {
    ui.label(RichText::new(text).color(ui.visuals().weak_text_color()));
}

/// The colour of light `i` in the instruments (the world view's gizmo colour).
fn light_color(scene: &Scene, i: usize) -> Color32 {
    scene
        .lights
        .get(i)
        .map(super::theme::light_color)
        .unwrap_or(Color32::LIGHT_GRAY)
}
