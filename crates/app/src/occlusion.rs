//! What the object hides in the world view. The painter has no depth buffer, so the object's
//! coarse mesh is rasterised once (by the f64 CPU rasteriser, at a few hundred pixels across)
//! from the outside camera, and each gizmo point is tested against the nearest surface at its
//! pixel. Hidden parts of the axes, grid, lights and camera are then drawn faintly, as seen
//! through the object, instead of on top of it.

use std::sync::Arc;

use egui::{Color32, Pos2, Rect, Stroke};
use glam::DVec3;

use lightlab_model::mesh::Mesh;
use lightlab_model::scene::{Camera, Scene};
use lightlab_render::cpu::{Coverage, rasterize};

/// Widest occlusion image, pixels (its height follows the view's aspect).
const MAX_SIDE: f32 = 384.0;
/// How much of a hidden line or point's opacity is kept.
pub const HIDDEN_ALPHA: f32 = 0.25;

/// The nearest surface of the object at each pixel of a small image of the world view.
pub struct Occlusion {
    coverage: Coverage,
    mesh: Arc<Mesh>,
    eye: DVec3,
    rect: Rect,
    /// A point on the surface lies behind a nearer part of it, for [`Occlusion::covered`], when
    /// it is farther from the eye by more than this (world units: 2 % of the mesh's radius).
    tolerance: f64,
    /// What the image was made for: eye, target, up, vertical field of view, view size and
    /// mesh identity.
    key: ([u64; 10], [u32; 2], usize),
}

impl Occlusion {
    /// The occlusion image of `mesh` seen by `camera` (the outside camera) in `rect`.
    pub fn new(camera: &Camera, mesh: Arc<Mesh>, rect: Rect) -> Self {
        let w = rect.width().clamp(1.0, MAX_SIDE);
        let h = (w * rect.height() / rect.width().max(1.0)).clamp(1.0, MAX_SIDE * 4.0);
        let scene = Scene {
            camera: *camera,
            ..Scene::default()
        };
        let coverage = rasterize(&scene, &mesh, w.round() as u32, h.round() as u32);
        let key = Self::key_of(camera, &mesh, rect);
        let (_, radius) = mesh.bounds();
        Occlusion {
            coverage,
            mesh,
            eye: camera.eye,
            rect,
            tolerance: 0.02 * radius.max(1e-9),
            key,
        }
    }

    fn key_of(camera: &Camera, mesh: &Arc<Mesh>, rect: Rect) -> ([u64; 10], [u32; 2], usize) {
        let [e, t, u] = [camera.eye, camera.target, camera.up];
        let v = [e.x, e.y, e.z, t.x, t.y, t.z, u.x, u.y, u.z, camera.fov_y];
        (
            v.map(f64::to_bits),
            [rect.width().to_bits(), rect.height().to_bits()],
            Arc::as_ptr(mesh) as usize,
        )
    }

    /// Whether this image is still the one for `camera`, `mesh` and `rect`.
    pub fn is_for(&self, camera: &Camera, mesh: &Arc<Mesh>, rect: Rect) -> bool {
        self.key == Self::key_of(camera, mesh, rect) && self.rect == rect
    }

    /// Whether the object hides world point `p`, drawn at `screen` in the view. The pixel and
    /// its eight neighbours are asked, so that a line passing behind the silhouette does not
    /// show through it where the small image and the screen disagree by a pixel.
    pub fn hidden(&self, p: DVec3, screen: Pos2) -> bool {
        let dp = p.distance(self.eye);
        // A point on the surface itself (a light placed on the object) counts as visible.
        let d = dp - 0.02 * (1.0 + dp * 0.01);
        self.neighbours(screen).any(|(x, y)| self.nearer_at(x, y, d))
    }

    /// Whether a nearer part of the surface covers `p` (a point of the surface itself, drawn at
    /// `screen`): the surface is nearer to the eye than `p` by more than the tolerance at the
    /// pixel and at each of its eight neighbours (so that a point near a silhouette, where the
    /// small image and the screen disagree by a pixel, stays seen). The screen view's
    /// wireframe and normals ask this.
    pub fn covered(&self, p: DVec3, screen: Pos2) -> bool {
        let d = p.distance(self.eye) - self.tolerance;
        self.neighbours(screen).all(|(x, y)| self.nearer_at(x, y, d))
    }

    /// The image's pixel under `screen` and its eight neighbours (some may lie off the image).
    fn neighbours(&self, screen: Pos2) -> impl Iterator<Item = (f32, f32)> {
        let (w, h) = (self.coverage.width as f32, self.coverage.height as f32);
        let x = ((screen.x - self.rect.left()) / self.rect.width().max(1.0) * w).floor();
        let y = ((screen.y - self.rect.top()) / self.rect.height().max(1.0) * h).floor();
        (-1..=1).flat_map(move |dy| (-1..=1).map(move |dx| (x + dx as f32, y + dy as f32)))
    }

    /// Whether the surface at pixel (`x`, `y`) of the image is nearer to the eye than `d`;
    /// false off the image and where no surface is.
    fn nearer_at(&self, x: f32, y: f32, d: f64) -> bool {
        let (w, h) = (self.coverage.width as f32, self.coverage.height as f32);
        if !(0.0..w).contains(&x) || !(0.0..h).contains(&y) {
            return false;
        }
        let Some(Some(f)) = self
            .coverage
            .fragments
            .get(y as usize * self.coverage.width as usize + x as usize)
        else {
            return false;
        };
        let i = f.triangle as usize * 3;
        let (Some(&a), Some(&b), Some(&c)) = (
            self.mesh.indices.get(i),
            self.mesh.indices.get(i + 1),
            self.mesh.indices.get(i + 2),
        ) else {
            return false;
        };
        let (Some(pa), Some(pb), Some(pc)) = (
            self.mesh.positions.get(a as usize),
            self.mesh.positions.get(b as usize),
            self.mesh.positions.get(c as usize),
        ) else {
            return false;
        };
        let surface = *pa * f.bary.x + *pb * f.bary.y + *pc * f.bary.z;
        surface.distance(self.eye) < d
    }
}

/// Draws world segment `a`–`b` (each with its screen position) in pieces: as `stroke` where it
/// is seen, and where `occ` says the object hides it as `hidden` (`None`: not at all).
pub fn segment(
    painter: &egui::Painter,
    occ: Option<&Occlusion>,
    a: (DVec3, Pos2),
    b: (DVec3, Pos2),
    stroke: Stroke,
    hidden: Option<Stroke>,
) {
    let Some(occ) = occ else {
        painter.line_segment([a.1, b.1], stroke);
        return;
    };
    segment_by(painter, a, b, 6.0, [stroke, hidden.unwrap_or(Stroke::NONE)], |p, s| {
        occ.hidden(p, s)
    });
}

/// Draws `a`–`b` (world, with screen positions) in pieces of about `piece` points, each as
/// `strokes[0]` where `is_hidden` says its middle is seen and as `strokes[1]` where hidden
/// (not drawn when that stroke is empty); equal neighbours are joined into one line.
pub fn segment_by(
    painter: &egui::Painter,
    a: (DVec3, Pos2),
    b: (DVec3, Pos2),
    piece: f32,
    strokes: [Stroke; 2],
    is_hidden: impl Fn(DVec3, Pos2) -> bool,
) {
    let n = ((a.1.distance(b.1) / piece).ceil() as usize).clamp(1, 64);
    let hidden_at = |k: usize| {
        let t = (k as f64 + 0.5) / n as f64;
        is_hidden(a.0.lerp(b.0, t), a.1.lerp(b.1, t as f32))
    };
    for (start, end, hidden) in runs(n, hidden_at) {
        let stroke = strokes[usize::from(hidden)];
        if !stroke.is_empty() {
            let (t0, t1) = (start as f32 / n as f32, end as f32 / n as f32);
            painter.line_segment([a.1.lerp(b.1, t0), a.1.lerp(b.1, t1)], stroke);
        }
    }
}

/// Pieces `0..n` grouped into runs of equal `state(k)`: (first, end, state), in order.
pub fn runs(n: usize, state: impl Fn(usize) -> bool) -> Vec<(usize, usize, bool)> {
    let mut out: Vec<(usize, usize, bool)> = Vec::new();
    for k in 0..n {
        let s = state(k);
        match out.last_mut() {
            Some(last) if last.2 == s => last.1 = k + 1,
            _ => out.push((k, k + 1, s)),
        }
    }
    out
}

/// `c` as it is drawn when hidden behind the object.
pub fn faint(c: Color32) -> Color32 {
    c.gamma_multiply(HIDDEN_ALPHA)
}

#[cfg(test)]
mod tests {
    use super::*;
    use lightlab_model::scene::Shape;

    #[test]
    fn the_sphere_hides_what_is_behind_it_and_nothing_else() {
        let camera = Camera {
            eye: DVec3::new(0.0, 0.0, 8.0),
            target: DVec3::ZERO,
            up: DVec3::Y,
            fov_y: 40.0,
            local_viewer: false,
        };
        let rect = Rect::from_min_size(egui::pos2(100.0, 50.0), egui::vec2(400.0, 300.0));
        let mesh = Arc::new(lightlab_model::mesh::build_shape(Shape::Sphere, 32));
        let occ = Occlusion::new(&camera, mesh.clone(), rect);
        let frame = camera.frame(400.0 / 300.0, DVec3::ZERO, 8.0);
        let screen = |p: DVec3| {
            let c = frame.view_projection * p.extend(1.0);
            egui::pos2(
                rect.left() + ((c.x / c.w + 1.0) * 0.5) as f32 * 400.0,
                rect.top() + ((1.0 - c.y / c.w) * 0.5) as f32 * 300.0,
            )
        };
        let cases = [
            (DVec3::new(0.0, 0.0, -1.5), true, "behind the sphere"),
            (DVec3::new(0.3, 0.2, -3.0), true, "further behind, off centre"),
            (DVec3::new(0.0, 0.0, 0.0), true, "its centre"),
            (DVec3::new(0.0, 0.0, 1.5), false, "in front of it"),
            (DVec3::new(0.0, 0.0, 1.0), false, "on its surface"),
            (DVec3::new(2.0, 0.0, -1.0), false, "beside it"),
            (DVec3::new(0.0, 1.4, -2.0), false, "above it, behind"),
        ];
        for (p, hidden, what) in cases {
            assert_eq!(occ.hidden(p, screen(p)), hidden, "{what}: {p}");
        }
        assert!(occ.is_for(&camera, &mesh, rect));
        assert!(!occ.is_for(
            &Camera {
                eye: DVec3::new(0.0, 1.0, 8.0),
                ..camera
            },
            &mesh,
            rect
        ));
    }
}
