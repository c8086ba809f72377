//! Picking: the surface point under a pixel of a rendered image, found by a ray through the
//! pixel centre.

use glam::{DVec3, DVec4};
use serde::{Deserialize, Serialize};

use lightlab_model::mesh::Mesh;
use lightlab_model::scene::Scene;
use lightlab_model::shading::{Facing, SurfacePoint};

/// A pinned surface point, world space.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pin {
    /// The image pixel that was clicked (column, row).
    pub pixel: [u32; 2],
    /// The surface point under the pixel centre.
    pub position: DVec3,
    /// The vertex normals interpolated there (not normalised: the model normalises).
    pub normal: DVec3,
    /// Whether the front of the triangle faces the camera.
    pub front: bool,
}

impl Pin {
    /// The pin as the shading core's surface point.
    pub fn surface_point(&self) -> SurfacePoint {
        SurfacePoint {
            position: self.position,
            normal: self.normal,
            facing: if self.front { Facing::Front } else { Facing::Back },
        }
    }
}

/// The surface point under pixel (`px`, `py`) of a `width`×`height` image of `scene`: the
/// nearest triangle hit by the ray through the pixel centre (between the near and far
/// planes), with the barycentric weights there (in world space, so perspective-correct: the
/// weights [`lightlab_render::cpu::rasterize`] gives at that pixel). `None` on the background.
pub fn pick(scene: &Scene, mesh: &Mesh, width: u32, height: u32, px: u32, py: u32) -> Option<Pin> {
    if px >= width || py >= height || width == 0 || height == 0 {
        return None;
    }
    let frame = lightlab_render::cpu::scene_frame(scene, mesh, width, height);
    let inv = frame.view_projection.inverse();
    let ndc_x = (px as f64 + 0.5) / width as f64 * 2.0 - 1.0;
    let ndc_y = 1.0 - (py as f64 + 0.5) / height as f64 * 2.0;
    let unproject = |z: f64| {
        let p: DVec4 = inv * DVec4::new(ndc_x, ndc_y, z, 1.0);
        p.truncate() / p.w
    };
    let (near, far) = (unproject(0.0), unproject(1.0));
    let dir = far - near;
    if !dir.is_finite() || dir.length_squared() == 0.0 {
        return None;
    }
    let (_, t, bary) = nearest_hit(mesh, near, dir, 1.0)?;
    let tri = &mesh.indices[3 * t..3 * t + 3];
    let [i0, i1, i2] = [tri[0] as usize, tri[1] as usize, tri[2] as usize];
    let position = mesh.positions[i0] * bary.x + mesh.positions[i1] * bary.y + mesh.positions[i2] * bary.z;
    let n = |i: usize| mesh.normals.get(i).copied().unwrap_or(DVec3::ZERO);
    let normal = n(i0) * bary.x + n(i1) * bary.y + n(i2) * bary.z;
    // Counter-clockwise on screen (the front) is the side the geometric normal points to.
    let geometric = (mesh.positions[i1] - mesh.positions[i0]).cross(mesh.positions[i2] - mesh.positions[i0]);
    let front = geometric.dot(scene.camera.eye - position) > 0.0;
    Some(Pin {
        pixel: [px, py],
        position,
        normal,
        front,
    })
}

/// The nearest point where the ray from `origin` along `dir` (world space, any length) meets
/// `mesh`'s triangles, either side; `None` where it meets none.
pub fn ray_hit(mesh: &Mesh, origin: DVec3, dir: DVec3) -> Option<DVec3> {
    if !(origin.is_finite() && dir.is_finite()) || dir.length_squared() == 0.0 {
        return None;
    }
    let (s, _, _) = nearest_hit(mesh, origin, dir, f64::INFINITY)?;
    Some(origin + dir * s)
}

/// The nearest triangle the ray `origin + s·dir` (0 ≤ s ≤ `max_s`) hits: `s`, the triangle's
/// index and the barycentric weights there (Möller–Trumbore).
fn nearest_hit(mesh: &Mesh, origin: DVec3, dir: DVec3, max_s: f64) -> Option<(f64, usize, DVec3)> {
    let mut best: Option<(f64, usize, DVec3)> = None;
    for (t, tri) in mesh.indices.chunks_exact(3).enumerate() {
        let get = |i: u32| mesh.positions.get(i as usize).copied();
        let (Some(a), Some(b), Some(c)) = (get(tri[0]), get(tri[1]), get(tri[2])) else {
            continue;
        };
        let (e1, e2) = (b - a, c - a);
        let p = dir.cross(e2);
        let det = e1.dot(p);
        if det == 0.0 || !det.is_finite() {
            continue;
        }
        let inv_det = 1.0 / det;
        let s0 = origin - a;
        let u = s0.dot(p) * inv_det;
        if !(0.0..=1.0).contains(&u) {
            continue;
        }
        let q = s0.cross(e1);
        let v = dir.dot(q) * inv_det;
        if v < 0.0 || u + v > 1.0 {
            continue;
        }
        let s = e2.dot(q) * inv_det;
        if !(0.0..=max_s).contains(&s) || best.is_some_and(|(bs, _, _)| s >= bs) {
            continue;
        }
        best = Some((s, t, DVec3::new(1.0 - u - v, u, v)));
    }
    best
}
