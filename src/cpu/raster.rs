//! Visibility: which triangle covers each pixel centre, and where.
//!
//! Conventions, shared with the GPU renderer: pixel centres at `(x + 0.5, y + 0.5)`, image y
//! down, clip space with depth `0..1` (near..far), triangles clipped to the near and far
//! planes, depth test "less" (the first of two equal depths wins), the top-left fill rule,
//! and front faces counter-clockwise on screen.

use glam::{DVec2, DVec3, DVec4};

use crate::mesh::Mesh;
use crate::scene::{Frame, Scene};
use crate::shading::Facing;

/// The visible surface at one pixel centre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fragment {
    /// Index of the triangle in the mesh.
    pub triangle: u32,
    /// Perspective-correct barycentric weights of the triangle's three vertices.
    pub bary: DVec3,
    /// Which side of the triangle faces the camera.
    pub facing: Facing,
    /// Depth in `[0, 1]`.
    pub depth: f64,
}

/// The visibility of a whole image.
#[derive(Clone, Debug)]
pub struct Coverage {
    pub width: u32,
    pub height: u32,
    /// Row-major, top row first; `None` where the background shows.
    pub fragments: Vec<Option<Fragment>>,
    pub frame: Frame,
}

#[derive(Clone, Copy)]
struct ClipVertex {
    clip: DVec4,
    /// Weights of the original triangle's vertices.
    weights: DVec3,
}

fn lerp(a: ClipVertex, b: ClipVertex, t: f64) -> ClipVertex {
    ClipVertex {
        clip: a.clip + (b.clip - a.clip) * t,
        weights: a.weights + (b.weights - a.weights) * t,
    }
}

/// Sutherland–Hodgman against one plane `d(v) ≥ 0`.
fn clip_plane(poly: &[ClipVertex], d: impl Fn(DVec4) -> f64) -> Vec<ClipVertex> {
    let mut out = Vec::with_capacity(poly.len() + 2);
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        let (da, db) = (d(a.clip), d(b.clip));
        if da >= 0.0 {
            out.push(a);
        }
        if (da >= 0.0) != (db >= 0.0) {
            out.push(lerp(a, b, da / (da - db)));
        }
    }
    out
}

fn edge(a: DVec2, b: DVec2, p: DVec2) -> f64 {
    (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)
}

/// The camera frame a scene is drawn with at this size (shared with the GPU renderer).
pub fn scene_frame(scene: &Scene, mesh: &Mesh, width: u32, height: u32) -> Frame {
    let (c, r) = mesh.bounds();
    scene.camera.frame(width as f64 / height as f64, c, r)
}

/// Finds the visible triangle at every pixel centre.
pub fn rasterize(scene: &Scene, mesh: &Mesh, width: u32, height: u32) -> Coverage {
    let frame = scene_frame(scene, mesh, width, height);
    let (w, h) = (width as usize, height as usize);
    let mut fragments: Vec<Option<Fragment>> = vec![None; w * h];
    let mut depth = vec![f64::INFINITY; w * h];
    let clip: Vec<DVec4> = mesh
        .positions
        .iter()
        .map(|p| frame.view_projection * p.extend(1.0))
        .collect();
    let (wf, hf) = (width as f64, height as f64);

    for (t, tri) in mesh.indices.chunks_exact(3).enumerate() {
        let poly = [
            ClipVertex {
                clip: clip[tri[0] as usize],
                weights: DVec3::X,
            },
            ClipVertex {
                clip: clip[tri[1] as usize],
                weights: DVec3::Y,
            },
            ClipVertex {
                clip: clip[tri[2] as usize],
                weights: DVec3::Z,
            },
        ];
        let inside = |v: &ClipVertex| v.clip.z >= 0.0 && v.clip.z <= v.clip.w;
        let clipped: Vec<ClipVertex> = if poly.iter().all(inside) {
            poly.to_vec()
        } else {
            let p = clip_plane(&poly, |c| c.z);
            clip_plane(&p, |c| c.w - c.z)
        };
        if clipped.len() < 3 {
            continue;
        }
        // Screen positions, depth and 1/w of the clipped polygon.
        let scr: Vec<(DVec2, f64, f64)> = clipped
            .iter()
            .map(|v| {
                let inv_w = 1.0 / v.clip.w;
                let ndc = v.clip.truncate() * inv_w;
                (
                    DVec2::new((ndc.x + 1.0) * 0.5 * wf, (1.0 - ndc.y) * 0.5 * hf),
                    ndc.z,
                    inv_w,
                )
            })
            .collect();
        for k in 1..clipped.len() - 1 {
            let mut ids = [0, k, k + 1];
            let area = edge(scr[0].0, scr[k].0, scr[k + 1].0);
            if !area.is_finite() || area == 0.0 {
                continue;
            }
            // On-screen counter-clockwise (y down) has negative area: front face.
            let facing = if area < 0.0 { Facing::Front } else { Facing::Back };
            if area < 0.0 {
                ids.swap(1, 2);
            }
            let area = area.abs();
            let [a, b, c] = ids.map(|i| scr[i].0);
            let lo = a.min(b).min(c);
            let hi = a.max(b).max(c);
            let x0 = (lo.x - 0.5).ceil().max(0.0) as usize;
            let y0 = (lo.y - 0.5).ceil().max(0.0) as usize;
            let x1 = ((hi.x - 0.5).floor().min(wf - 1.0)).max(-1.0);
            let y1 = ((hi.y - 0.5).floor().min(hf - 1.0)).max(-1.0);
            if x1 < 0.0 || y1 < 0.0 {
                continue;
            }
            let (x1, y1) = (x1 as usize, y1 as usize);
            // Top-left rule for this (positive-area, y-down) orientation: a top edge is
            // horizontal going right, a left edge goes up.
            let top_left = |p: DVec2, q: DVec2| (q.y == p.y && q.x > p.x) || q.y < p.y;
            let tl = [top_left(b, c), top_left(c, a), top_left(a, b)];
            for py in y0..=y1 {
                for px in x0..=x1 {
                    let p = DVec2::new(px as f64 + 0.5, py as f64 + 0.5);
                    let e = [edge(b, c, p), edge(c, a, p), edge(a, b, p)];
                    if !(0..3).all(|i| e[i] > 0.0 || (e[i] == 0.0 && tl[i])) {
                        continue;
                    }
                    let l = [e[0] / area, e[1] / area, e[2] / area];
                    let z = l[0] * scr[ids[0]].1 + l[1] * scr[ids[1]].1 + l[2] * scr[ids[2]].1;
                    let idx = py * w + px;
                    if !(0.0..=1.0).contains(&z) || z >= depth[idx] {
                        continue;
                    }
                    // Perspective-correct weights over the clipped vertices, then over the
                    // original triangle.
                    let q = [l[0] * scr[ids[0]].2, l[1] * scr[ids[1]].2, l[2] * scr[ids[2]].2];
                    let s = q[0] + q[1] + q[2];
                    let bary = (clipped[ids[0]].weights * q[0]
                        + clipped[ids[1]].weights * q[1]
                        + clipped[ids[2]].weights * q[2])
                        / s;
                    depth[idx] = z;
                    fragments[idx] = Some(Fragment {
                        triangle: t as u32,
                        bary,
                        facing,
                        depth: z,
                    });
                }
            }
        }
    }
    Coverage {
        width,
        height,
        fragments,
        frame,
    }
}
