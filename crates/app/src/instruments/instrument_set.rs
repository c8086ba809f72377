//! The instruments as one value: their settings, the images they cache, what Export PNG
//! saves, and the clock that tells a moving scene from one at rest.

use egui::Rect;

use lightlab_model::mesh::Mesh;
use lightlab_model::scene::Scene;
use lightlab_render::output::Encoding;
use lightlab_teach::readout::{DEFAULT_DIGITS, NumberFormat};

use super::state::InstrumentsState;
use super::{compare, energy, factors, over_range, render_cache, terms};

/// The instruments: their state and the images they cache.
#[derive(Default)]
pub struct Instruments {
    /// Persistent settings.
    pub state: InstrumentsState,
    pub(super) renders: render_cache::RenderCache,
    /// Where the dock or the presentation panel was drawn last (`None` while neither is).
    pub(super) panel_rect: Option<Rect>,
    /// The parts of the open tab that Export PNG saves, as drawn this frame.
    pub(super) shot_parts: Vec<(String, Rect)>,
    /// Export PNG was clicked.
    pub(super) export_asked: bool,
    pub(super) terms_cache: terms::TermsCache,
    pub(super) over_cache: over_range::OverRangeCache,
    pub(super) compare_cache: compare::CompareCache,
    pub(super) energy_cache: energy::EnergyCache,
    pub(super) factors_cache: factors::FactorsCache,
    /// egui's time at the last frame the instruments saw, seconds.
    pub(super) now: f64,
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

    /// How the instruments write numbers: the digits asked for.
    pub fn number_format(&self) -> NumberFormat {
        NumberFormat::new(DEFAULT_DIGITS + self.state.extra_digits)
    }

    /// At this frame's time: refines a preview whose scene has stayed still long enough, and
    /// while the images are a preview asks egui for the frame that will find it still (so that
    /// an idle explorer still gets its f64 images).
    pub(super) fn settle(&mut self, ctx: &egui::Context) {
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
}
