//! The instruments' tabs: which there are, the bar that picks one (with the digits and, where
//! the instruments are placed, the buttons that place them), and the open tab's contents.

use egui::RichText;
use serde::{Deserialize, Serialize};

use lightlab_model::mesh::Mesh;
use lightlab_model::shading::Term;
use lightlab_teach::readout::{DEFAULT_DIGITS, MAX_DIGITS, pick};

use super::instrument_set::{Inputs, Instruments};
use super::placement::Placement;
use super::{compare, energy, factors, inspector, over_range, plots, terms};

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

impl Instruments {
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

    /// The open tab's contents.
    pub(super) fn tab_ui(&mut self, ui: &mut egui::Ui, inputs: Inputs<'_>, term: &mut Term) {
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

    /// What the inspector reads from the screen view's grid: the brightest pixel as a pin and
    /// the grid's values at the pinned pixel.
    pub(super) fn grid_facts(&mut self, mesh: Option<&Mesh>) -> Option<inspector::GridFacts> {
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
