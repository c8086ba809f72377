//! Teaching instruments: a pixel inspector that writes the lecture's equation with the
//! numbers put in, live plots of the attenuation functions and the specular lobe, the share
//! of a beam each term sends back (energy), the term-by-term views, maps of one factor at a
//! time (factors), an over-range view and a split-screen comparison.
//!
//! Every instrument is a self-contained widget taking the scene (plus its mesh) and a small
//! serde state of its own ([`InstrumentsState`]); nothing here knows the explorer. The
//! explorer shows them in a dock below or beside the views, which it resizes
//! ([`Instruments::dock`]), or popped out in a window of their own ([`Instruments::pop_out`]),
//! or large beside the object in presentation mode ([`Instruments::presentation_panel`]). The
//! screen view asks which scene to draw ([`Instruments::screen_scene`]) and hands over its
//! pixel grid; over it the instruments pin and mark points, stripe the over-range pixels and
//! draw the comparison's split ([`Instruments::screen_overlay`]); the world view lets them
//! mark the pinned point ([`Instruments::paint_world_marker`]).
//!
//! Every number and image is made by the f64 reference renderer on the screen view's own
//! pixel grid ([`render_cache`]): the inspector, the term strip and the over-range view read the same
//! unclamped values, so they agree to the digit. Images are cached: nothing is recomputed, and
//! nothing repaints, while the scene and the view's size stay the same. While the scene moves
//! they are previews on a coarser grid, labelled so on the image, and 0.15 s after the last
//! change they are the f64 image again ([`render_cache::Quality`]).

pub mod colour_map;
pub mod compare;
pub mod energy;
pub mod factors;
pub mod incidence;
pub mod inspector;
pub mod over_range;
pub mod plots;
pub mod quality;
pub mod render_cache;
pub mod split;
pub mod terms;

use egui::{Color32, Rect, RichText, TextureHandle, TextureOptions};
use serde::{Deserialize, Serialize};

use lightlab_model::mesh::Mesh;
use lightlab_model::scene::Scene;
use lightlab_model::shading::{Rgb, Term};
use lightlab_render::cpu::Image;
use lightlab_render::output::{Encoding, encode_channel};
use lightlab_teach::readout::{DEFAULT_DIGITS, MAX_DIGITS, NumberFormat};

use super::world_camera::Projector;

pub use lightlab_teach::readout::{Pin, pick};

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
    /// The share of a beam each term sends back, against θi and against ns.
    Energy,
    /// One factor of one light (N·L, V·R or N·H, φ, d, f_rad, f_ang) over the object in false
    /// colour, with its colour bar and the value under the pointer.
    Factors,
}

impl InstrumentTab {
    /// Every tab, in display order.
    pub const ALL: [InstrumentTab; 7] = [
        InstrumentTab::Inspector,
        InstrumentTab::Plots,
        InstrumentTab::Energy,
        InstrumentTab::Terms,
        InstrumentTab::Factors,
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
            InstrumentTab::Energy => "Energy",
            InstrumentTab::Factors => "Factors",
        }
    }
}

/// Where the instruments are shown.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Placement {
    /// Docked below the views, which get shorter.
    #[default]
    Bottom,
    /// Docked right of the views, which get narrower.
    Right,
    /// Popped out into a window of their own (a second window on the desktop, for a second
    /// screen; inside the main window where the platform has only one).
    Window,
}

impl Placement {
    /// Every placement, in display order.
    pub const ALL: [Placement; 3] = [Placement::Bottom, Placement::Right, Placement::Window];

    /// The placement's button text.
    pub fn title(self) -> &'static str {
        match self {
            Placement::Bottom => "Dock below",
            Placement::Right => "Dock right",
            Placement::Window => "Pop out",
        }
    }
}

/// The dock's smallest and first size (height below, width at the right), points.
const DOCK_MIN: f32 = 170.0;
const DOCK_DEFAULT: [f32; 2] = [330.0, 460.0];
/// What the dock always leaves to the views, points.
const VIEWS_MIN: f32 = 220.0;

/// Everything the instruments remember (plain data, serialisable).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct InstrumentsState {
    /// Whether the instruments are shown.
    pub open: bool,
    /// Where they are shown.
    pub placement: Placement,
    /// Presentation mode shows the open tab large beside the object (while open).
    pub in_presentation: bool,
    /// Significant digits asked for beyond the 3 every number gets (0 to 7).
    pub extra_digits: usize,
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
    /// The energy instrument's settings.
    pub energy: energy::EnergyState,
    /// The factor maps' settings.
    pub factors: factors::FactorsState,
    /// The world view's attenuation spheres (set in the Plots tab).
    pub falloff: plots::FalloffGizmo,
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
        self.extra_digits = self.extra_digits.min(MAX_DIGITS - DEFAULT_DIGITS);
        if !plots::FALLOFF_LEVELS.contains(&self.falloff.level) {
            self.falloff.level = lightlab_model::shading::FALLOFF_LEVEL_DEFAULT;
        }
        if !(0.0..=1.0).contains(&self.compare.split) {
            self.compare.split = 0.5;
        }
        if lightlab_model::scene::presets::find(&self.compare.preset).is_none() {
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
    renders: render_cache::RenderCache,
    /// Where the dock or the presentation panel was drawn last (`None` while neither is).
    panel_rect: Option<Rect>,
    /// The parts of the open tab that Export PNG saves, as drawn this frame.
    shot_parts: Vec<(String, Rect)>,
    /// Export PNG was clicked.
    export_asked: bool,
    terms_cache: terms::TermsCache,
    over_cache: over_range::OverRangeCache,
    compare_cache: compare::CompareCache,
    energy_cache: energy::EnergyCache,
    factors_cache: factors::FactorsCache,
    /// egui's time at the last frame the instruments saw, seconds.
    now: f64,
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

    /// The dock (when open and docked): a resizable panel below or right of what is left of
    /// `ui`, which the views then fill. `term` is the screen view's term: the term strip sets
    /// it. Returns whether something outside the instruments changed (the caller repaints).
    pub fn dock(&mut self, ui: &mut egui::Ui, inputs: Inputs<'_>, term: &mut Term) -> bool {
        if !self.state.open || self.state.placement == Placement::Window {
            self.panel_rect = None;
            return false;
        }
        let before = (*term, self.state.placement);
        let avail = ui.available_rect_before_wrap();
        let frame = egui::Frame::NONE
            .fill(ui.visuals().panel_fill)
            .inner_margin(egui::Margin::symmetric(10, 6));
        let panel = match self.state.placement {
            Placement::Right => egui::Panel::right("instruments-dock")
                .default_size(DOCK_DEFAULT[1])
                .size_range(DOCK_MIN..=(avail.width() - VIEWS_MIN).max(DOCK_MIN)),
            _ => egui::Panel::bottom("instruments-dock")
                .default_size(DOCK_DEFAULT[0])
                .size_range(DOCK_MIN..=(avail.height() - VIEWS_MIN).max(DOCK_MIN)),
        };
        let shown = panel.resizable(true).frame(frame).show(ui, |ui| {
            self.ui(ui, inputs, term, true);
        });
        self.panel_rect = Some(shown.response.rect);
        before != (*term, self.state.placement)
    }

    /// The instruments popped out (when open and so placed): a window of their own, or, where
    /// the platform has one window only, a window inside it. Closing it docks them again.
    /// Returns as [`Instruments::dock`].
    pub fn pop_out(&mut self, ctx: &egui::Context, inputs: Inputs<'_>, term: &mut Term) -> bool {
        if !self.state.open || self.state.placement != Placement::Window {
            return false;
        }
        let before = (*term, self.state.placement);
        let builder = egui::ViewportBuilder::default()
            .with_title("lightlab — instruments")
            .with_inner_size([720.0, 640.0]);
        let id = egui::ViewportId::from_hash_of("lightlab-instruments");
        ctx.show_viewport_immediate(id, builder, |ui, _class| {
            // A window of its own is not cleared to the panels' colour: the panel fills itself.
            let frame = egui::Frame::central_panel(ui.style()).fill(super::theme::PANEL);
            egui::CentralPanel::default()
                .frame(frame)
                .show(ui, |ui| self.ui(ui, inputs, term, true));
            if ui.input(|i| i.viewport().close_requested()) {
                self.state.placement = Placement::Bottom;
            }
        });
        before != (*term, self.state.placement)
    }

    /// Presentation mode's instrument: the open tab alone, large, in a panel taking `share`
    /// (0.3–0.7) of the width right of the screen view (when open and asked for). Returns as
    /// [`Instruments::dock`].
    pub fn presentation_panel(&mut self, ui: &mut egui::Ui, inputs: Inputs<'_>, term: &mut Term, share: f32) -> bool {
        if !(self.state.open && self.state.in_presentation) {
            self.panel_rect = None;
            return false;
        }
        let before = *term;
        let w = ui.available_rect_before_wrap().width() * share.clamp(0.3, 0.7);
        let frame = egui::Frame::NONE
            .fill(ui.visuals().panel_fill)
            .inner_margin(egui::Margin::symmetric(16, 12));
        let shown = egui::Panel::right("instruments-presentation")
            .exact_size(w)
            .resizable(false)
            .frame(frame)
            .show(ui, |ui| {
                ui.label(RichText::new(self.state.tab.title()).size(26.0).strong());
                ui.separator();
                egui::ScrollArea::vertical()
                    .auto_shrink([false, false])
                    .show(ui, |ui| self.tab_ui(ui, inputs, term));
            });
        self.panel_rect = Some(shown.response.rect);
        before != *term
    }

    /// The instruments' contents (tab bar and the open tab), for the dock, a window or a
    /// test; `placing` adds the buttons that dock or pop them out.
    pub fn ui(&mut self, ui: &mut egui::Ui, inputs: Inputs<'_>, term: &mut Term, placing: bool) {
        ui.horizontal_wrapped(|ui| {
            for t in InstrumentTab::ALL {
                ui.selectable_value(&mut self.state.tab, t, RichText::new(t.title()).size(16.0));
            }
            if placing {
                ui.separator();
                let placement = &mut self.state.placement;
                egui::ComboBox::from_id_salt("instruments-placement")
                    .selected_text(placement.title())
                    .show_ui(ui, |ui| {
                        for p in Placement::ALL {
                            ui.selectable_value(placement, p, p.title());
                        }
                    })
                    .response
                    .on_hover_text(
                        "Where the instruments are: docked below or right of the views, or in a window of their own",
                    );
                ui.checkbox(&mut self.state.in_presentation, "in F5")
                    .on_hover_text("Presentation mode (F5) shows this tab large beside the object");
            }
            if matches!(
                self.state.tab,
                InstrumentTab::Inspector | InstrumentTab::Plots | InstrumentTab::Energy
            ) && ui
                .button("Export PNG")
                .on_hover_text(
                    "Save this tab as shown (the diagram with its equation; each plot) beside the screen view's PNG",
                )
                .clicked()
            {
                self.export_asked = true;
            }
            ui.separator();
            let mut d = DEFAULT_DIGITS + self.state.extra_digits;
            let label = ui.label("digits");
            ui.add(egui::DragValue::new(&mut d).range(DEFAULT_DIGITS..=MAX_DIGITS))
                .on_hover_text("Significant digits of every number (3 unless you ask for more)")
                .labelled_by(label.id);
            self.state.extra_digits = d.saturating_sub(DEFAULT_DIGITS);
        });
        ui.separator();
        // What is taller than the dock scrolls inside it, with a solid bar that shows there is
        // more (egui's floating bar shows only under the pointer); the tabs fit their width.
        ui.spacing_mut().scroll = egui::style::ScrollStyle::solid();
        egui::ScrollArea::vertical()
            .auto_shrink([false, false])
            .show(ui, |ui| self.tab_ui(ui, inputs, term));
    }

    /// How the instruments write numbers: the digits asked for.
    pub fn number_format(&self) -> NumberFormat {
        NumberFormat::new(DEFAULT_DIGITS + self.state.extra_digits)
    }

    /// At this frame's time: refines a preview whose scene has stayed still long enough, and
    /// while the images are a preview asks egui for the frame that will find it still (so that
    /// an idle explorer still gets its f64 images).
    fn settle(&mut self, ctx: &egui::Context) {
        self.now = ctx.input(|i| i.time);
        let before = self.renders.quality();
        match self.renders.settle(self.now) {
            Some(wait) => ctx.request_repaint_after(wait),
            // Refined now: what was drawn this frame from the preview is drawn again.
            None if before != self.renders.quality() => ctx.request_repaint(),
            None => {}
        }
    }

    /// Which images the instruments read now: f64, or a preview while the scene moves.
    pub fn quality(&self) -> render_cache::Quality {
        self.renders.quality()
    }

    /// The open tab's contents.
    fn tab_ui(&mut self, ui: &mut egui::Ui, inputs: Inputs<'_>, term: &mut Term) {
        self.shot_parts.clear();
        self.settle(ui.ctx());
        let format = self.number_format();
        match self.state.tab {
            InstrumentTab::Inspector => {
                let facts = self.grid_facts(inputs.mesh);
                let r = ui
                    .scope(|ui| inspector::show(ui, inputs, &mut self.state.inspector, facts.as_ref(), format))
                    .response
                    .rect;
                self.shot_parts.push(("inspector".into(), r.intersect(ui.clip_rect())));
            }
            InstrumentTab::Plots => {
                let parts = plots::show(ui, inputs.scene, &self.state.inspector, &mut self.state.falloff, format);
                let clip = ui.clip_rect();
                self.shot_parts
                    .extend(parts.into_iter().map(|(n, r)| (n, r.intersect(clip))));
            }
            InstrumentTab::Terms => {
                let strip = terms::Strip {
                    renders: &mut self.renders,
                    cache: &mut self.terms_cache,
                };
                terms::show(ui, inputs, &mut self.state.terms, strip, term, format)
            }
            InstrumentTab::OverRange => {
                let s = inputs.mesh.and_then(|m| self.renders.stats(m));
                let figures = s.map(|s| over_range::Figures {
                    stats: s,
                    size: self.renders.grid().map_or([0, 0], |g| g.size),
                    image_size: self.renders.image_size().unwrap_or([0, 0]),
                    brightest: s.max_pixel.map(|p| self.renders.grid_pixel(p)),
                    quality: self.renders.quality(),
                });
                over_range::show(ui, &mut self.state.over_range, figures, format)
            }
            InstrumentTab::Compare => compare::show(ui, inputs, &mut self.state.compare, &self.compare_cache),
            InstrumentTab::Energy => {
                let parts = energy::show(
                    ui,
                    inputs.scene,
                    &self.state.inspector,
                    &mut self.state.energy,
                    &mut self.energy_cache,
                    format,
                );
                let clip = ui.clip_rect();
                self.shot_parts
                    .extend(parts.into_iter().map(|(n, r)| (n, r.intersect(clip))));
            }
            InstrumentTab::Factors => factors::show(
                ui,
                inputs,
                &mut self.state.factors,
                &self.renders,
                &mut self.factors_cache,
                self.state.inspector.pin.map(|p| p.pixel),
                format,
            ),
        }
    }

    /// The parts of the open tab that Export PNG saves (`inspector`, `plot-radial`, …) and
    /// where they were drawn this frame, points (visible part only).
    pub fn shot_parts(&self) -> &[(String, Rect)] {
        &self.shot_parts
    }

    /// Whether Export PNG was clicked since the last call.
    pub fn take_export_request(&mut self) -> bool {
        std::mem::take(&mut self.export_asked)
    }

    /// Where the dock (or presentation mode's instrument panel) was drawn last frame.
    pub fn panel_rect(&self) -> Option<Rect> {
        self.panel_rect
    }

    /// Hands over the screen view's pixel grid without drawing over it (the screen view does
    /// this through [`Instruments::screen_overlay`]; a test showing an instrument on its own
    /// gives it a grid this way), at the time of the last frame the instruments saw. Returns
    /// whether it differs from the one held.
    pub fn set_grid(&mut self, grid: render_cache::Grid) -> bool {
        self.renders.set_grid_at(grid, self.now)
    }

    /// [`Instruments::set_grid`] at `now` (egui's time, seconds): a scene handed over again
    /// within [`render_cache::REST_SECONDS`] of its last change is moving, and the instruments
    /// show previews until it rests.
    pub fn set_grid_at(&mut self, grid: render_cache::Grid, now: f64) -> bool {
        self.now = now;
        self.renders.set_grid_at(grid, now)
    }

    /// What the inspector reads from the screen view's grid: the brightest pixel as a pin and
    /// the grid's values at the pinned pixel.
    fn grid_facts(&mut self, mesh: Option<&Mesh>) -> Option<inspector::GridFacts> {
        let mesh = mesh?;
        let stats = self.renders.stats(mesh)?;
        let g = self.renders.grid()?.clone();
        let brightest = stats
            .max_pixel
            .map(|p| self.renders.grid_pixel(p))
            .and_then(|[x, y]| pick(&g.scene, mesh, g.size[0], g.size[1], x, y));
        let quality = self.renders.quality();
        let image_pixel = |p: [u32; 2]| self.renders.image_pixel(p);
        // The pin's pixel is this grid's only if picking it here finds the same point.
        let on_grid = self.state.inspector.pin.filter(|p| {
            let [x, y] = p.pixel;
            pick(&g.scene, mesh, g.size[0], g.size[1], x, y).is_some_and(|q| (q.position - p.position).length() < 1e-9)
        });
        let at = on_grid.map(|p| image_pixel(p.pixel));
        let img = self.renders.shown(mesh, Term::Full)?;
        let at_pin = at.and_then(|[x, y]| {
            let i = (y as usize) * img.width as usize + x as usize;
            img.covered.get(i).copied().unwrap_or(false).then(|| img.unclamped[i])
        });
        Some(inspector::GridFacts {
            size: g.size,
            max: stats.max.max_element(),
            brightest,
            at_pin,
            quality,
        })
    }
}

impl Instruments {
    /// Marks the pinned point with its arrows in the world view (drawn by `painter`, projected
    /// by `proj`), while the instruments are open.
    pub fn paint_world_marker(&self, painter: &egui::Painter, proj: &Projector, scene: &Scene) {
        if let (true, Some(pin)) = (self.state.open, self.state.inspector.pin) {
            inspector::paint_world_marker(painter, proj, scene, &pin, &self.state.inspector, self.number_format());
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

    /// The screen view's part, drawn over it, while the instruments are open: the view hands
    /// over its pixel grid (`grid`: the scene exactly as rendered into `rect`, and the image
    /// size); the over-range pixels are striped (Over-range tab), the comparison's two sides
    /// are drawn split across the view (Compare tab), a click on the object pins the point
    /// under the pointer, and the pinned point is marked with its N, L, V and R (or H) arrows.
    /// `mesh` is the object's mesh. Returns what the status line should say after a click.
    pub fn screen_overlay(
        &mut self,
        ui: &egui::Ui,
        response: &egui::Response,
        rect: Rect,
        grid: render_cache::Grid,
        mesh: &Mesh,
        encoding: Encoding,
    ) -> Option<String> {
        if !self.state.open {
            return None;
        }
        let size = grid.size;
        let now = ui.ctx().input(|i| i.time);
        if self.set_grid_at(grid, now) {
            // The dock drew from last frame's grid: draw it again from this one.
            ui.ctx().request_repaint();
        }
        self.settle(ui.ctx());
        let quality = self.renders.quality();
        let g = self.renders.grid().cloned()?;
        let shown = &g.scene;
        let painter = ui.painter_at(rect);
        let generation = self.renders.generation();
        match self.state.tab {
            InstrumentTab::OverRange if self.state.over_range.mark => {
                let made = self.renders.shown(mesh, Term::Full).is_some();
                let key = (self.renders.generation(), encoding);
                if made
                    && let Some(img) = self.renders.shown(mesh, Term::Full)
                    && let Some(t) = self.over_cache.stripes(ui.ctx(), key, img, encoding, quality)
                {
                    painter.image(t, rect, unit_uv(), Color32::WHITE);
                    paint_quality_tag(&painter, rect, quality);
                }
            }
            InstrumentTab::Compare => {
                let c = &mut self.state.compare;
                let render_size = self.renders.image_size().unwrap_or(size);
                if let Some((l, r)) =
                    self.compare_cache
                        .update(ui.ctx(), shown, mesh, render_size, c, encoding, quality)
                {
                    let ((la, _), (lb, _)) = compare::sides(shown, c);
                    let lb = if c.show_diff { "FLIP difference".to_string() } else { lb };
                    split::paint_split(&painter, rect, l, r, c.split, [&la, &lb]);
                    paint_quality_tag(&painter, rect, quality);
                    if split::drag_split(ui, rect, ui.scope_id().with("compare-split"), &mut c.split) {
                        ui.ctx().request_repaint();
                    }
                }
            }
            InstrumentTab::Factors => {
                let (state, format) = (&self.state.factors, self.number_format());
                if factors::screen_overlay(
                    &painter,
                    response,
                    rect,
                    shown,
                    size,
                    state,
                    &mut self.factors_cache,
                    &self.renders,
                    format,
                ) {
                    ui.ctx().request_repaint();
                }
            }
            _ => {}
        }
        if self.renders.generation() != generation {
            ui.ctx().request_repaint();
        }
        let mut status = None;
        if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            let ppp = size[0] as f32 / rect.width().max(1.0);
            let local = (pos - rect.min) * ppp;
            if local.x >= 0.0 && local.y >= 0.0 {
                let (px, py) = (local.x.floor() as u32, local.y.floor() as u32);
                let pin = pick(shown, mesh, size[0], size[1], px, py);
                status = Some(match &pin {
                    Some(p) => format!(
                        "Pinned pixel ({px}, {py}): P = {}",
                        self.number_format().vec(p.position)
                    ),
                    None => format!("Pixel ({px}, {py}) shows the background: nothing pinned"),
                });
                self.state.inspector.pin = pin;
                if pin.is_some()
                    && !matches!(
                        self.state.tab,
                        InstrumentTab::Inspector
                            | InstrumentTab::Plots
                            | InstrumentTab::Energy
                            | InstrumentTab::Factors
                    )
                {
                    self.state.tab = InstrumentTab::Inspector;
                }
            }
        }
        let t = &self.state.terms;
        if let (Some(i), true) = (t.solo, t.solo_in_screen)
            && i < shown.lights.len()
        {
            let text = format!("light {i} only (instruments · terms)");
            painter.text(
                rect.left_bottom() + egui::vec2(8.0, -8.0),
                egui::Align2::LEFT_BOTTOM,
                text,
                egui::FontId::proportional(15.0),
                super::theme::ACCENT,
            );
        }
        if let Some(pin) = self.state.inspector.pin {
            let ppp = size[0] as f32 / rect.width().max(1.0);
            inspector::paint_screen_marker(&painter, rect, ppp, shown, mesh, size, &pin, &self.state.inspector);
        }
        status
    }
}

/// The label saying which image is shown (`f64` or `preview ¼ res`), painted in the top right
/// corner of `rect` on a dark ground.
pub fn paint_quality_tag(painter: &egui::Painter, rect: Rect, quality: render_cache::Quality) {
    let text = quality.label();
    let color = match quality {
        render_cache::Quality::Full => Color32::from_gray(225),
        render_cache::Quality::Preview => Color32::from_rgb(255, 200, 90),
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
fn quality_label(ui: &mut egui::Ui, quality: render_cache::Quality) -> egui::Response {
    let text = RichText::new(quality.label()).monospace().size(13.0);
    let text = match quality {
        render_cache::Quality::Full => text,
        render_cache::Quality::Preview => text.color(Color32::from_rgb(255, 200, 90)),
    };
    ui.label(text).on_hover_text(quality.help())
}

/// The whole of a texture.
fn unit_uv() -> Rect {
    Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0))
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

/// A named part of a tab, drawn by a function (a plot and its legend).
type Part<'a> = (&'static str, &'a dyn Fn(&mut egui::Ui));

/// Draws `parts` side by side in equal columns when the width available is at least
/// `min_width` points, else one below the other; appends each part's name and the rect it
/// took (what Export PNG saves) to `out`.
fn side_by_side(ui: &mut egui::Ui, min_width: f32, parts: &[Part<'_>], out: &mut Vec<(String, Rect)>) {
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
