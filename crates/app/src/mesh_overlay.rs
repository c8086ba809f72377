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
//!   covers, asked of an [`Occlusion`] image (the world view's kind): the object's coarse
//!   mesh (at most a few thousand triangles) rasterised once per camera by the f64 CPU
//!   rasteriser, in 2 to 5 ms.

use std::collections::HashSet;

use egui::{Color32, Painter, Pos2, Rect, Stroke};
use glam::{DMat4, DVec3};
use serde::{Deserialize, Serialize};

use crate::occlusion::{Occlusion, segment_by};
use crate::theme;
use lightlab_model::mesh::{Mesh, Solid};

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
pub const WIRE_COLOUR: Color32 = theme::MESH_WIRE;
/// Colour of the normals and vertex dots.
pub const NORMAL_COLOUR: Color32 = theme::MESH_NORMALS;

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
    /// What the surface covers, for a mesh that is not convex (`None`: nothing is tested):
    /// the coarse mesh seen by the image's camera in `rect` ([`needs_occlusion`]).
    pub occlusion: Option<&'a Occlusion>,
}

/// The most triangles an occlusion image for the overlays is made from: a larger mesh (an
/// OBJ) is drawn with back faces left out only, as a convex one, rather than costing a
/// frame's time.
pub const OCCLUSION_MAX_TRIANGLES: usize = 10_000;

/// Whether a `solid` drawn with the wireframe or normals needs an occlusion image to leave out
/// what a nearer part covers (only a convex solid's hidden parts all face away), made from
/// `coarse`: the explorer's coarse mesh of the object (2,304 triangles for the finest torus,
/// whose surface lies within 0.3 % of its radius of the full mesh's), when it is small enough.
pub fn needs_occlusion(solid: Solid, coarse: &Mesh) -> bool {
    solid != Solid::Convex && coarse.indices.len() / 3 <= OCCLUSION_MAX_TRIANGLES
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
        occlusion,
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
                    match occlusion {
                        None => {
                            painter.line_segment([at[i], at[j]], stroke);
                        }
                        Some(occ) => {
                            let ends = [mesh.positions[ids[i]], mesh.positions[ids[j]]];
                            let (a, b) = ((ends[0], at[i]), (ends[1], at[j]));
                            segment_by(painter, a, b, 4.0, [stroke, Stroke::NONE], |p, s| occ.covered(p, s));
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
            if occlusion.is_some_and(|occ| occ.covered(p, a)) {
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
    use crate::occlusion::runs;
    use lightlab_model::scene::{Camera, Scene, Shape};
    use std::sync::Arc;

    /// The shown pieces' runs, as the overlays draw them (`runs` with the hidden ones left out).
    fn shown_runs(n: usize, shown: impl Fn(usize) -> bool) -> Vec<(usize, usize)> {
        runs(n, |k| !shown(k))
            .into_iter()
            .filter(|r| !r.2)
            .map(|(a, b, _)| (a, b))
            .collect()
    }

    /// Line segments `draw` paints for `on` on `mesh` seen from `scene`'s camera in a
    /// 400×300 view, with the occlusion image made from `coarse` or without one.
    fn painted_segments(scene: &Scene, mesh: &Arc<Mesh>, coarse: &Arc<Mesh>, on: MeshOverlay, tested: bool) -> usize {
        let rect = Rect::from_min_size(Pos2::ZERO, egui::vec2(400.0, 300.0));
        let occ = Occlusion::new(&scene.camera, coarse.clone(), rect);
        let inputs = OverlayInputs {
            rect,
            view_projection: lightlab_render::cpu::scene_frame(scene, mesh, 400, 300).view_projection,
            eye: scene.camera.eye,
            mesh,
            solid: mesh.solid(),
            occlusion: tested.then_some(&occ),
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
        let torus = Arc::new(lightlab_model::mesh::build_shape(Shape::Torus, 96));
        let coarse = Arc::new(lightlab_model::mesh::build_shape(Shape::Torus, 48));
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
        let plane = Arc::new(lightlab_model::mesh::build_shape(Shape::Plane, 8));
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
        let mesh = Arc::new(lightlab_model::mesh::build_shape(Shape::Torus, 48));
        assert!(needs_occlusion(mesh.solid(), &mesh));
        let sphere = lightlab_model::mesh::build_shape(Shape::Sphere, 32);
        assert!(!needs_occlusion(sphere.solid(), &sphere));
        let big = lightlab_model::mesh::build_shape(Shape::Torus, 142);
        assert!(
            !needs_occlusion(big.solid(), &big),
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
        let vis = Occlusion::new(&scene.camera, mesh.clone(), rect);
        let vp = lightlab_render::cpu::scene_frame(&scene, &mesh, 400, 300).view_projection;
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
        assert!(vis.covered(far_inner, at(far_inner)), "the far ring's inner side");
        for (p, what) in [
            (near_outer, "near ring, outer"),
            (near_top, "near ring, top"),
            (side, "the side"),
            (in_front, "in front"),
        ] {
            assert!(!vis.covered(p, at(p)), "{what}: {p}");
        }
        assert!(vis.is_for(&scene.camera, &mesh, rect));
        let moved = Scene {
            camera: Camera {
                eye: DVec3::new(0.1, 5.0, 0.3),
                ..scene.camera
            },
            ..scene.clone()
        };
        assert!(!vis.is_for(&moved.camera, &mesh, rect));
        assert!(
            !vis.is_for(&scene.camera, &Arc::new((*mesh).clone()), rect),
            "another mesh"
        );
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
