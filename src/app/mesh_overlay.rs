//! The screen view's mesh overlays: the wireframe (the triangles' edges) and the vertex
//! normals, drawn over the lit image so that the points per-vertex (Gouraud) shading lights
//! and the triangles flat shading fills can be seen. A view option (app state), not a scene
//! key: what the overlays show does not change the lighting.
//!
//! Narrow inputs: the painter and rect of the view, the camera frame the image was drawn with,
//! the eye, the mesh and what kind of solid it is. What the object hides is left out:
//! - on a closed mesh what faces away from the eye (the triangles whose corners run clockwise
//!   on screen, the vertices whose normal points away), which on a convex one is exactly what
//!   is hidden;
//! - on any other mesh (a torus, an open OBJ, a plane) also what a nearer part of the surface
//!   covers, asked of a [`Visibility`] image: the object's coarse mesh (at most a few
//!   thousand triangles) rasterised once per camera by the f64 CPU rasteriser.

use std::collections::HashSet;
use std::sync::Arc;

use egui::{Color32, Painter, Pos2, Rect, Stroke};
use glam::{DMat4, DVec3};
use serde::{Deserialize, Serialize};

use crate::cpu::{Coverage, rasterize};
use crate::mesh::{Mesh, Solid};
use crate::scene::Scene;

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
    /// What kind of solid `mesh` is ([`Mesh::solid`]): closed, only what faces the eye is
    /// drawn.
    pub solid: Solid,
    /// What the surface hides, for a mesh that is not convex (`None`: nothing is tested).
    pub visibility: Option<&'a Visibility>,
}

/// The most triangles a [`Visibility`] image is made from: a larger mesh (an OBJ) is drawn
/// with back faces left out only, as a convex one, rather than costing a frame's time.
pub const VISIBILITY_MAX_TRIANGLES: usize = 10_000;

/// Widest visibility image, pixels (its height follows the view's aspect).
const VISIBILITY_SIDE: f32 = 480.0;

/// The nearest surface at each pixel of a small image of the screen view, to leave out the
/// edges and normals that a nearer part of a non-convex or open mesh covers. Made from a mesh
/// of at most [`VISIBILITY_MAX_TRIANGLES`] (the explorer's coarse mesh of the object: 2,304
/// triangles for the finest torus, whose surface lies within 0.3 % of its radius of the full
/// mesh's), in 2 to 5 ms.
pub struct Visibility {
    coverage: Coverage,
    eye: DVec3,
    rect: Rect,
    /// A point lies behind the surface when it is farther from the eye than the surface by
    /// more than this (world units: 2 % of the mesh's radius).
    tolerance: f64,
    /// The mesh it was made for (kept, so that its identity stays its own).
    mesh: Arc<Mesh>,
    /// What the image was made for: eye, target, up, vertical field of view and view size.
    key: ([u64; 10], [u32; 2]),
}

impl Visibility {
    /// Whether a `solid` drawn with the wireframe or normals needs one (only a convex solid's
    /// hidden parts all face away) and `coarse` (what it would be made from) is small enough.
    pub fn needed(solid: Solid, coarse: &Mesh) -> bool {
        solid != Solid::Convex && coarse.indices.len() / 3 <= VISIBILITY_MAX_TRIANGLES
    }

    /// The image of `mesh` as `scene`'s camera (the one the screen image was drawn with) sees
    /// it in `rect`.
    pub fn new(scene: &Scene, mesh: &Arc<Mesh>, rect: Rect) -> Self {
        let w = rect.width().clamp(1.0, VISIBILITY_SIDE);
        let h = (w * rect.height() / rect.width().max(1.0)).clamp(1.0, VISIBILITY_SIDE * 4.0);
        let coverage = rasterize(scene, mesh, w.round() as u32, h.round() as u32);
        let (_, radius) = mesh.bounds();
        Visibility {
            coverage,
            eye: scene.camera.eye,
            rect,
            tolerance: 0.02 * radius.max(1e-9),
            mesh: mesh.clone(),
            key: Self::key_of(scene, rect),
        }
    }

    fn key_of(scene: &Scene, rect: Rect) -> ([u64; 10], [u32; 2]) {
        let c = &scene.camera;
        let [e, t, u] = [c.eye, c.target, c.up];
        let v = [e.x, e.y, e.z, t.x, t.y, t.z, u.x, u.y, u.z, c.fov_y];
        (v.map(f64::to_bits), [rect.width().to_bits(), rect.height().to_bits()])
    }

    /// Whether this image is still the one for `scene`'s camera, `mesh` and `rect`.
    pub fn is_for(&self, scene: &Scene, mesh: &Arc<Mesh>, rect: Rect) -> bool {
        Arc::ptr_eq(&self.mesh, mesh) && self.key == Self::key_of(scene, rect) && self.rect == rect
    }

    /// Whether a nearer part of the surface covers `p` (world), drawn at `at` in the view:
    /// the surface is nearer to the eye than `p` by more than the tolerance at `at`'s pixel
    /// and at each of its neighbours in the image (so that a point near a silhouette, where
    /// the small image and the screen disagree by a pixel, stays seen).
    pub fn hides(&self, p: DVec3, at: Pos2) -> bool {
        let (w, h) = (self.coverage.width as f32, self.coverage.height as f32);
        let x = ((at.x - self.rect.left()) / self.rect.width().max(1.0) * w).floor();
        let y = ((at.y - self.rect.top()) / self.rect.height().max(1.0) * h).floor();
        let dp = p.distance(self.eye) - self.tolerance;
        (-1..=1).all(|dy| (-1..=1).all(|dx| self.nearer_at(x + dx as f32, y + dy as f32, dp)))
    }

    /// Whether the surface at pixel (`x`, `y`) is nearer to the eye than `d`; false off the
    /// image and where no surface is.
    fn nearer_at(&self, x: f32, y: f32, d: f64) -> bool {
        let (w, h) = (self.coverage.width as f32, self.coverage.height as f32);
        if !(0.0..w).contains(&x) || !(0.0..h).contains(&y) {
            return false;
        }
        let Some(Some(f)) = self.coverage.fragments.get(y as usize * w as usize + x as usize) else {
            return false;
        };
        let corner = |k: usize| {
            self.mesh
                .indices
                .get(f.triangle as usize * 3 + k)
                .and_then(|&i| self.mesh.positions.get(i as usize))
                .copied()
        };
        let (Some(a), Some(b), Some(c)) = (corner(0), corner(1), corner(2)) else {
            return false;
        };
        (a * f.bary.x + b * f.bary.y + c * f.bary.z).distance(self.eye) < d
    }
}

/// The runs of pieces `0..n` that are shown (`shown(k)`), as half-open ranges of pieces.
fn shown_runs(n: usize, shown: impl Fn(usize) -> bool) -> Vec<(usize, usize)> {
    let mut runs = Vec::new();
    let mut start: Option<usize> = None;
    for k in 0..=n {
        match (k < n && shown(k), start) {
            (true, None) => start = Some(k),
            (false, Some(s)) => {
                runs.push((s, k));
                start = None;
            }
            _ => {}
        }
    }
    runs
}

/// Draws `a`–`b` (world, with screen positions) in pieces of about 4 points, leaving out the
/// pieces whose middle `hidden` says is covered.
fn seen_pieces(
    painter: &Painter,
    a: (DVec3, Pos2),
    b: (DVec3, Pos2),
    stroke: Stroke,
    hidden: impl Fn(DVec3, Pos2) -> bool,
) {
    let n = ((a.1.distance(b.1) / 4.0).ceil() as usize).clamp(1, 64);
    let shown = |k: usize| {
        let t = (k as f64 + 0.5) / n as f64;
        !hidden(a.0.lerp(b.0, t), a.1.lerp(b.1, t as f32))
    };
    for (s, e) in shown_runs(n, shown) {
        let (t0, t1) = (s as f32 / n as f32, e as f32 / n as f32);
        painter.line_segment([a.1.lerp(b.1, t0), a.1.lerp(b.1, t1)], stroke);
    }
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
        solid,
        visibility,
    } = *inputs;
    let closed = solid != Solid::Open;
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
            let at = [a, b, c];
            for (i, j) in [(0, 1), (1, 2), (2, 0)] {
                let key = (ids[i].min(ids[j]), ids[i].max(ids[j]));
                if drawn.insert(key) {
                    match visibility {
                        None => {
                            painter.line_segment([at[i], at[j]], stroke);
                        }
                        Some(vis) => {
                            let ends = [mesh.positions[ids[i]], mesh.positions[ids[j]]];
                            seen_pieces(painter, (ends[0], at[i]), (ends[1], at[j]), stroke, |p, s| {
                                vis.hides(p, s)
                            });
                        }
                    }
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
            if visibility.is_some_and(|vis| vis.hides(p, a)) {
                continue;
            }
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
    use crate::scene::{Camera, Shape};

    /// Line segments `draw` paints for `on` on `mesh` seen from `scene`'s camera in a
    /// 400×300 view, with the visibility image made from `coarse` or without one.
    fn painted_segments(scene: &Scene, mesh: &Arc<Mesh>, coarse: &Arc<Mesh>, on: MeshOverlay, tested: bool) -> usize {
        let rect = Rect::from_min_size(Pos2::ZERO, egui::vec2(400.0, 300.0));
        let vis = Visibility::new(scene, coarse, rect);
        let inputs = OverlayInputs {
            rect,
            view_projection: crate::cpu::scene_frame(scene, mesh, 400, 300).view_projection,
            eye: scene.camera.eye,
            mesh,
            solid: mesh.solid(),
            visibility: tested.then_some(&vis),
        };
        let ctx = egui::Context::default();
        let mut out = ctx.run_ui(egui::RawInput::default(), |ui| {
            draw(&ui.ctx().layer_painter(egui::LayerId::background()), on, &inputs);
        });
        out.textures_delta.clear();
        out.shapes
            .iter()
            .filter(|s| matches!(s.shape, egui::Shape::LineSegment { .. }))
            .count()
    }

    /// Through `draw`: seen obliquely, the torus's wireframe and normals lose what the near
    /// ring covers (but keep most of the rest), while a plane seen from above loses nothing.
    #[test]
    fn draw_leaves_out_what_the_surface_covers() {
        let camera = Camera {
            eye: DVec3::new(0.0, 2.4, 1.3),
            target: DVec3::ZERO,
            up: DVec3::Z,
            fov_y: 40.0,
            local_viewer: false,
        };
        let scene = Scene {
            camera,
            ..Scene::default()
        };
        let torus = Arc::new(crate::mesh::build_shape(Shape::Torus, 96));
        let coarse = Arc::new(crate::mesh::build_shape(Shape::Torus, 48));
        for on in [
            MeshOverlay {
                wireframe: true,
                normals: false,
            },
            MeshOverlay {
                wireframe: false,
                normals: true,
            },
        ] {
            let (all, seen) = (
                painted_segments(&scene, &torus, &coarse, on, false),
                painted_segments(&scene, &torus, &coarse, on, true),
            );
            assert!(
                seen < all * 97 / 100 && seen > all / 2,
                "{on:?}: {all} segments, {seen} seen"
            );
        }
        let plane = Arc::new(crate::mesh::build_shape(Shape::Plane, 8));
        let above = Scene {
            camera: Camera {
                eye: DVec3::new(0.3, 3.0, 0.5),
                ..camera
            },
            ..Scene::default()
        };
        let wire = MeshOverlay {
            wireframe: true,
            normals: false,
        };
        assert_eq!(
            painted_segments(&above, &plane, &plane, wire, true),
            painted_segments(&above, &plane, &plane, wire, false)
        );
    }

    #[test]
    fn runs_join_the_shown_pieces() {
        assert_eq!(shown_runs(5, |_| true), vec![(0, 5)]);
        assert_eq!(shown_runs(5, |_| false), vec![]);
        assert_eq!(shown_runs(6, |k| k != 2 && k != 3), vec![(0, 2), (4, 6)]);
        assert_eq!(shown_runs(4, |k| k == 3), vec![(3, 4)]);
    }

    /// A torus seen edge-on (its ring in the xy plane, the eye on +y just above the plane): the
    /// far ring's inner side faces the eye, so back-face culling keeps it, but the near ring
    /// covers it; the near ring's own surface (outer, and 45° up it), the outside of the ring at 45°
    /// and a point in front of it are not covered. A sphere is convex and needs no image.
    #[test]
    fn the_near_ring_of_a_torus_hides_the_far_ring() {
        let mesh = Arc::new(crate::mesh::build_shape(Shape::Torus, 48));
        assert!(Visibility::needed(mesh.solid(), &mesh));
        let sphere = crate::mesh::build_shape(Shape::Sphere, 32);
        assert!(!Visibility::needed(sphere.solid(), &sphere));
        let big = crate::mesh::build_shape(Shape::Torus, 142);
        assert!(
            !Visibility::needed(big.solid(), &big),
            "{} triangles",
            big.indices.len() / 3
        );
        let scene = Scene {
            camera: Camera {
                eye: DVec3::new(0.0, 5.0, 0.3),
                target: DVec3::ZERO,
                up: DVec3::Z,
                fov_y: 40.0,
                local_viewer: false,
            },
            ..Scene::default()
        };
        let rect = Rect::from_min_size(Pos2::new(30.0, 20.0), egui::vec2(400.0, 300.0));
        let vis = Visibility::new(&scene, &mesh, rect);
        let vp = crate::cpu::scene_frame(&scene, &mesh, 400, 300).view_projection;
        let at = |p: DVec3| project(&vp, rect, p).expect("in view");
        let (ring, tube) = (
            0.7,
            0.7 - mesh.positions.iter().map(|p| p.length()).fold(f64::MAX, f64::min),
        );
        let far_inner = DVec3::new(0.0, -(ring - tube), 0.0);
        let near_outer = DVec3::new(0.0, ring + tube, 0.0);
        let near_top = DVec3::new(0.0, ring + tube * 0.5f64.sqrt(), tube * 0.5f64.sqrt());
        let side = DVec3::new(1.0, 1.0, 0.0).normalize() * (ring + tube);
        let in_front = DVec3::new(0.0, 2.0, 0.0);
        assert!(vis.hides(far_inner, at(far_inner)), "the far ring's inner side");
        for (p, what) in [
            (near_outer, "near ring, outer"),
            (near_top, "near ring, top"),
            (side, "the side"),
            (in_front, "in front"),
        ] {
            assert!(!vis.hides(p, at(p)), "{what}: {p}");
        }
        assert!(vis.is_for(&scene, &mesh, rect));
        let moved = Scene {
            camera: Camera {
                eye: DVec3::new(0.1, 5.0, 0.3),
                ..scene.camera
            },
            ..scene.clone()
        };
        assert!(!vis.is_for(&moved, &mesh, rect));
        assert!(!vis.is_for(&scene, &Arc::new((*mesh).clone()), rect), "another mesh");
    }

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
