//! The screen view's mesh overlays: the wireframe (the triangles' edges) and the vertex
//! normals, drawn over the lit image so that the points per-vertex (Gouraud) shading lights
//! and the triangles flat shading fills can be seen. A view option (app state), not a scene
//! key: what the overlays show does not change the lighting.
//!
//! Narrow inputs: the painter and rect of the view, the camera frame the image was drawn with,
//! the eye and the mesh. On a closed mesh only what faces the eye is drawn (the triangles whose
//! corners run counter-clockwise on screen, the vertices whose normal points towards the
//! eye), which on a convex object is exactly what is visible; on an open mesh (a plane, an
//! OBJ sheet) everything is drawn, as either side may be seen.

use std::collections::HashSet;

use egui::{Color32, Painter, Pos2, Rect, Stroke};
use glam::{DMat4, DVec3};
use serde::{Deserialize, Serialize};

use crate::mesh::Mesh;

/// Which overlays the screen view draws.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct MeshOverlay {
    /// The edges of the triangles, a thin light line.
    pub wireframe: bool,
    /// A dot at each vertex and its normal as a short yellow line.
    pub normals: bool,
}

impl MeshOverlay {
    /// Whether any overlay is on.
    pub fn any(&self) -> bool {
        self.wireframe || self.normals
    }
}

/// The most edges or normals drawn; a mesh with more draws none of that overlay (the painter
/// would take longer than the image: the built-in shapes stay far below it).
pub const MAX_LINES: usize = 200_000;

/// Colour of the wireframe's lines.
pub const WIRE_COLOUR: Color32 = Color32::from_rgba_premultiplied(150, 150, 150, 150);
/// Colour of the normals and vertex dots.
pub const NORMAL_COLOUR: Color32 = Color32::from_rgb(255, 205, 60);

/// What the overlays are drawn with.
pub struct OverlayInputs<'a> {
    /// The screen view's area: the image covers it.
    pub rect: Rect,
    /// World → clip space of the image (`cpu::scene_frame` at the image's size).
    pub view_projection: DMat4,
    /// The camera's eye, world units.
    pub eye: DVec3,
    /// The object's mesh.
    pub mesh: &'a Mesh,
    /// Whether `mesh` encloses a volume ([`Mesh::encloses_volume`]): then only what faces the
    /// eye is drawn.
    pub closed: bool,
}

/// Where `p` (world) lands in `rect`, or `None` behind the near plane.
fn project(vp: &DMat4, rect: Rect, p: DVec3) -> Option<Pos2> {
    let c = *vp * p.extend(1.0);
    if !(c.w > 1e-9 && c.z >= 0.0) {
        return None;
    }
    let (x, y) = (c.x / c.w, c.y / c.w);
    let pos = Pos2::new(
        rect.left() + ((x + 1.0) * 0.5) as f32 * rect.width(),
        rect.top() + ((1.0 - y) * 0.5) as f32 * rect.height(),
    );
    (pos.x.is_finite() && pos.y.is_finite()).then_some(pos)
}

/// Draws the overlays `on` with `painter` (clipped to the view). Returns how many lines it
/// drew (edges plus normals).
pub fn draw(painter: &Painter, on: MeshOverlay, inputs: &OverlayInputs<'_>) -> usize {
    if !on.any() {
        return 0;
    }
    let OverlayInputs {
        rect,
        view_projection: vp,
        eye,
        mesh,
        closed,
    } = *inputs;
    let screen: Vec<Option<Pos2>> = mesh.positions.iter().map(|&p| project(&vp, rect, p)).collect();
    let mut lines = 0;
    if on.wireframe && mesh.indices.len() / 3 * 3 <= MAX_LINES {
        let stroke = Stroke::new(1.0, WIRE_COLOUR);
        let mut drawn = HashSet::new();
        for t in mesh.indices.chunks_exact(3) {
            let ids = [t[0] as usize, t[1] as usize, t[2] as usize];
            let pt = |i: usize| screen.get(i).copied().flatten();
            let (Some(a), Some(b), Some(c)) = (pt(ids[0]), pt(ids[1]), pt(ids[2])) else {
                continue;
            };
            // Counter-clockwise on screen (y down: negative area) is the front.
            let area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
            if closed && area >= 0.0 {
                continue;
            }
            for (i, j) in [(0, 1), (1, 2), (2, 0)] {
                let key = (ids[i].min(ids[j]), ids[i].max(ids[j]));
                if drawn.insert(key) {
                    painter.line_segment([[a, b, c][i], [a, b, c][j]], stroke);
                    lines += 1;
                }
            }
        }
    }
    if on.normals && mesh.positions.len() <= MAX_LINES {
        let (_, radius) = mesh.bounds();
        let length = 0.06 * radius.max(1e-6);
        let stroke = Stroke::new(1.0, NORMAL_COLOUR);
        for (i, (&p, &n)) in mesh.positions.iter().zip(&mesh.normals).enumerate() {
            if closed && n.dot(eye - p) <= 0.0 {
                continue;
            }
            let (Some(a), Some(b)) = (screen[i], project(&vp, rect, p + n * length)) else {
                continue;
            };
            painter.circle_filled(a, 1.5, NORMAL_COLOUR);
            painter.line_segment([a, b], stroke);
            lines += 1;
        }
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The identity view-projection maps clip (x, y) ∈ [−1, 1] onto the rect, y up.
    #[test]
    fn projection_maps_clip_space_onto_the_rect() {
        let rect = Rect::from_min_size(Pos2::new(10.0, 20.0), egui::vec2(100.0, 50.0));
        let at = |x, y| project(&DMat4::IDENTITY, rect, DVec3::new(x, y, 0.5));
        assert_eq!(at(-1.0, 1.0), Some(Pos2::new(10.0, 20.0)));
        assert_eq!(at(1.0, -1.0), Some(Pos2::new(110.0, 70.0)));
        assert_eq!(at(0.0, 0.0), Some(Pos2::new(60.0, 45.0)));
        assert_eq!(
            project(&DMat4::IDENTITY, rect, DVec3::new(0.0, 0.0, -0.5)),
            None,
            "behind near"
        );
    }
}
