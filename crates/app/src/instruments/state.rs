//! What the instruments remember between runs, and the check a restored copy goes through.

use serde::{Deserialize, Serialize};

use lightlab_model::scene::Scene;
use lightlab_teach::readout::{DEFAULT_DIGITS, MAX_DIGITS};

use super::placement::Placement;
use super::tabs::InstrumentTab;
use super::{compare, energy, factors, inspector, over_range, plots, terms};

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
