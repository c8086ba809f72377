//! What the instruments do in the views: the scene the screen view draws, what they draw over
//! it (the over-range stripes, the comparison's split, a factor map, the pinned point and its
//! arrows), the pin a click there sets, and the pinned point's marker in the world view.

use egui::{Color32, Rect};

use lightlab_model::mesh::Mesh;
use lightlab_model::scene::Scene;
use lightlab_model::shading::Term;
use lightlab_render::output::Encoding;
use lightlab_teach::readout::pick;

use super::instrument_set::Instruments;
use super::tabs::InstrumentTab;
use super::textures::unit_uv;
use super::widgets::paint_quality_tag;
use super::{compare, factors, inspector, render_cache, split};
use crate::world_camera::Projector;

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
        let g = self.renders.grid().cloned()?;
        let shown = &g.scene;
        let painter = ui.painter_at(rect);
        let generation = self.renders.generation();
        let over = ScreenOverlay {
            ui,
            response,
            painter: &painter,
            rect,
            size,
        };
        self.paint_tab_overlay(&over, shown, mesh, encoding);
        if self.renders.generation() != generation {
            ui.ctx().request_repaint();
        }
        let status = self.pin_on_click(&over, shown, mesh);
        self.paint_screen_notes(&over, shown, mesh);
        status
    }

    /// The open tab's drawing over the screen view: the over-range stripes, the comparison's
    /// split (dragged to move it), or the factor map.
    fn paint_tab_overlay(&mut self, over: &ScreenOverlay<'_>, shown: &Scene, mesh: &Mesh, encoding: Encoding) {
        let ScreenOverlay {
            ui,
            response,
            painter,
            rect,
            size,
        } = *over;
        let quality = self.renders.quality();
        match self.state.tab {
            InstrumentTab::OverRange if self.state.over_range.mark => {
                let made = self.renders.shown(mesh, Term::Full).is_some();
                let key = (self.renders.generation(), encoding);
                if made
                    && let Some(img) = self.renders.shown(mesh, Term::Full)
                    && let Some(t) = self.over_cache.stripes(ui.ctx(), key, img, encoding, quality)
                {
                    painter.image(t, rect, unit_uv(), Color32::WHITE);
                    paint_quality_tag(painter, rect, quality);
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
                    split::paint_split(painter, rect, l, r, c.split, [&la, &lb]);
                    paint_quality_tag(painter, rect, quality);
                    if split::drag_split(ui, rect, ui.scope_id().with("compare-split"), &mut c.split) {
                        ui.ctx().request_repaint();
                    }
                }
            }
            InstrumentTab::Factors => {
                let (state, format) = (&self.state.factors, self.number_format());
                if factors::screen_overlay(
                    painter,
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
    }

    /// A click on the screen view pins the point under the pointer (or unpins, off the
    /// object) and, for a tab that does not read the pin, opens the inspector. Returns what the
    /// status line says.
    fn pin_on_click(&mut self, over: &ScreenOverlay<'_>, shown: &Scene, mesh: &Mesh) -> Option<String> {
        let ScreenOverlay {
            response, rect, size, ..
        } = *over;
        if !response.clicked() {
            return None;
        }
        let pos = response.interact_pointer_pos()?;
        let ppp = size[0] as f32 / rect.width().max(1.0);
        let local = (pos - rect.min) * ppp;
        if local.x < 0.0 || local.y < 0.0 {
            return None;
        }
        let (px, py) = (local.x.floor() as u32, local.y.floor() as u32);
        let pin = pick(shown, mesh, size[0], size[1], px, py);
        let status = match &pin {
            Some(p) => format!(
                "Pinned pixel ({px}, {py}): P = {}",
                self.number_format().vec(p.position)
            ),
            None => format!("Pixel ({px}, {py}) shows the background: nothing pinned"),
        };
        self.state.inspector.pin = pin;
        if pin.is_some()
            && !matches!(
                self.state.tab,
                InstrumentTab::Inspector | InstrumentTab::Plots | InstrumentTab::Energy | InstrumentTab::Factors
            )
        {
            self.state.tab = InstrumentTab::Inspector;
        }
        Some(status)
    }

    /// What the screen view always shows while the instruments are open: which light alone it
    /// draws (the term views' "one light"), and the pinned point with its arrows.
    fn paint_screen_notes(&self, over: &ScreenOverlay<'_>, shown: &Scene, mesh: &Mesh) {
        let ScreenOverlay {
            painter, rect, size, ..
        } = *over;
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
                crate::theme::ACCENT,
            );
        }
        if let Some(pin) = self.state.inspector.pin {
            let ppp = size[0] as f32 / rect.width().max(1.0);
            inspector::paint_screen_marker(painter, rect, ppp, shown, mesh, size, &pin, &self.state.inspector);
        }
    }
}

/// Where the instruments draw over the screen view: its `ui`, its response, a painter clipped
/// to `rect`, and its image's size in pixels.
#[derive(Clone, Copy)]
struct ScreenOverlay<'a> {
    ui: &'a egui::Ui,
    response: &'a egui::Response,
    painter: &'a egui::Painter,
    rect: Rect,
    size: [u32; 2],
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
