//! The straightforward scan the fast one is checked against: the same clipping and triangle
//! set-up ([`super::bin`]), none of the scan's row spans, lanes or runs.

use glam::DVec2;

use lightlab_model::mesh::Mesh;
use lightlab_model::scene::Scene;

use super::{Fragment, Setup, bin, edge};

/// [`rasterize`]'s fragments found the straightforward way, for tests: the triangles in mesh
/// order, one pixel at a time over each one's whole box (no row spans, no lanes), each pixel's
/// edge functions `edge(b, c, p)`, `edge(c, a, p)`, `edge(a, b, p)`, the top-left rule, the
/// weights, the depth and the depth test, and the winner's barycentrics; row-major, top row
/// first.
pub(crate) fn fragments_straightforward(scene: &Scene, mesh: &Mesh, width: u32, height: u32) -> Vec<Option<Fragment>> {
    let w = width as usize;
    let binned = bin(scene, mesh, width, height);
    let mut best: Vec<Option<(f64, [f64; 3], &Setup)>> = vec![None; w * height as usize];
    for s in &binned.setups {
        let [a, b, c] = s.pts;
        for py in s.y0..=s.y1 {
            for px in s.x0..=s.x1 {
                let p = DVec2::new(px as f64 + 0.5, py as f64 + 0.5);
                let e = [edge(b, c, p), edge(c, a, p), edge(a, b, p)];
                if !(0..3).all(|i| e[i] > 0.0 || (e[i] == 0.0 && s.top_left[i])) {
                    continue;
                }
                let l = [e[0] / s.area, e[1] / s.area, e[2] / s.area];
                let z = l[0] * s.z[0] + l[1] * s.z[1] + l[2] * s.z[2];
                let hit = &mut best[py * w + px];
                if !(0.0..=1.0).contains(&z) || hit.is_some_and(|(near, _, _)| z >= near) {
                    continue;
                }
                *hit = Some((z, l, s));
            }
        }
    }
    best.into_iter()
        .map(|hit| {
            hit.map(|(z, l, s)| {
                let q = [l[0] * s.inv_w[0], l[1] * s.inv_w[1], l[2] * s.inv_w[2]];
                let sum = q[0] + q[1] + q[2];
                let bary = (s.weights[0] * q[0] + s.weights[1] * q[1] + s.weights[2] * q[2]) / sum;
                Fragment {
                    triangle: s.triangle,
                    bary,
                    facing: s.facing,
                    depth: z,
                }
            })
        })
        .collect()
}
