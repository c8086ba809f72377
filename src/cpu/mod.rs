//! The double-precision CPU reference renderer: the ground truth every other path is
//! measured against. Deterministic (a serial visibility pass, then a parallel shading pass
//! whose result does not depend on scheduling).

mod image;
mod raster;

pub use image::Image;
pub use raster::{Coverage, Fragment, rasterize, scene_frame};

use glam::DVec3;
use rayon::prelude::*;

use crate::mesh::Mesh;
use crate::scene::{Scene, Shading};
use crate::shading::{Facing, Rgb, SurfacePoint, Term, evaluate_with};

/// What to render: size and which term.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderOptions {
    /// Image size in pixels, each 1 to 16384.
    pub width: u32,
    pub height: u32,
    /// Which term of the model the image shows.
    pub term: Term,
}

impl Default for RenderOptions {
    fn default() -> Self {
        Self { width: 512, height: 512, term: Term::Full }
    }
}

fn shade_point(scene: &Scene, p: DVec3, n: DVec3, facing: Facing, term: Term) -> (Rgb, Rgb) {
    let t = evaluate_with(&scene.lighting(), &scene.material, &SurfacePoint { position: p, normal: n, facing }, &scene.viewer(), |_| {});
    let v = t.term(term);
    (v, v.clamp(Rgb::ZERO, Rgb::ONE))
}

/// Renders `scene` (whose mesh is `mesh`) in f64.
///
/// Per-pixel shading interpolates position and normal perspective-correctly, renormalises the
/// normal and evaluates the model at the pixel centre. Per-vertex shading evaluates at the
/// vertices, clamps, and interpolates the colours (the unclamped values are interpolated
/// alongside for the over-range view).
pub fn render(scene: &Scene, mesh: &Mesh, opts: &RenderOptions) -> Image {
    let coverage = rasterize(scene, mesh, opts.width, opts.height);
    let n = coverage.fragments.len();
    let mut img = Image::new(opts.width, opts.height);
    let term = opts.term;

    // Per-vertex colours for Gouraud shading, front and (if two-sided) back variants.
    let vertex_colors: Option<(Vec<(Rgb, Rgb)>, Vec<(Rgb, Rgb)>)> = (scene.shading == Shading::Vertex).then(|| {
        let shade_all = |facing: Facing| -> Vec<(Rgb, Rgb)> {
            (0..mesh.positions.len())
                .into_par_iter()
                .map(|i| shade_point(scene, mesh.positions[i], mesh.normals[i], facing, term))
                .collect()
        };
        let front = shade_all(Facing::Front);
        let back = if scene.two_sided { shade_all(Facing::Back) } else { front.clone() };
        (front, back)
    });

    let results: Vec<Option<(Rgb, Rgb)>> = (0..n)
        .into_par_iter()
        .map(|i| {
            let f = coverage.fragments[i]?;
            let tri = &mesh.indices[3 * f.triangle as usize..3 * f.triangle as usize + 3];
            let [i0, i1, i2] = [tri[0] as usize, tri[1] as usize, tri[2] as usize];
            let b = f.bary;
            match &vertex_colors {
                None => {
                    let p = mesh.positions[i0] * b.x + mesh.positions[i1] * b.y + mesh.positions[i2] * b.z;
                    let nn = mesh.normals[i0] * b.x + mesh.normals[i1] * b.y + mesh.normals[i2] * b.z;
                    let (un, cl) = shade_point(scene, p, nn, f.facing, term);
                    Some((cl, un))
                }
                Some((front, back)) => {
                    let vc = if f.facing == Facing::Front { front } else { back };
                    let cl = vc[i0].1 * b.x + vc[i1].1 * b.y + vc[i2].1 * b.z;
                    let un = vc[i0].0 * b.x + vc[i1].0 * b.y + vc[i2].0 * b.z;
                    Some((cl, un))
                }
            }
        })
        .collect();
    for (i, r) in results.into_iter().enumerate() {
        if let Some((cl, un)) = r {
            img.covered[i] = true;
            img.color[i] = cl;
            img.unclamped[i] = un;
        }
    }
    img
}
