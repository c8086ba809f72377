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

/// Per-vertex (front, back) colours of a Gouraud-shaded mesh.
type VertexColours = Vec<(Rgb, Rgb)>;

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
        Self {
            width: 512,
            height: 512,
            term: Term::Full,
        }
    }
}

fn shade_point(scene: &Scene, p: DVec3, n: DVec3, facing: Facing, term: Term) -> (Rgb, Rgb) {
    let t = evaluate_with(
        &scene.lighting(),
        &scene.material,
        &SurfacePoint {
            position: p,
            normal: n,
            facing,
        },
        &scene.viewer(),
        |_| {},
    );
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
    render_with(scene, mesh, opts, false)
}

/// How the accuracy reference is made (see [`render_reference`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ReferenceOptions {
    /// Use the shape's exact normal at each pixel (sphere, torus) instead of the interpolated
    /// vertex normal, when the object is a built-in shape that has one.
    pub analytic_normals: bool,
    /// Samples per pixel side (1 = one sample at the centre; 3 = 3×3 box-filtered).
    pub supersample: u32,
}

impl Default for ReferenceOptions {
    fn default() -> Self {
        Self {
            analytic_normals: true,
            supersample: 3,
        }
    }
}

/// The accuracy reference: per-pixel f64 shading with analytic normals where the shape has
/// them, and `supersample²` samples per pixel averaged in linear light (edges antialiased,
/// the background blended in). Returns encoded RGB8, like [`Image::to_rgb8`].
pub fn render_reference(
    scene: &Scene,
    mesh: &Mesh,
    opts: &RenderOptions,
    r: &ReferenceOptions,
    encoding: crate::output::Encoding,
) -> Vec<u8> {
    let k = r.supersample.clamp(1, 8);
    let big = RenderOptions {
        width: opts.width * k,
        height: opts.height * k,
        term: opts.term,
    };
    let mut s = scene.clone();
    s.shading = Shading::Pixel;
    let img = render_with(&s, mesh, &big, r.analytic_normals);
    let (w, h) = (opts.width as usize, opts.height as usize);
    let bw = big.width as usize;
    let mut out = Vec::with_capacity(w * h * 3);
    for y in 0..h {
        for x in 0..w {
            let mut acc = Rgb::ZERO;
            for j in 0..k as usize {
                for i in 0..k as usize {
                    let idx = (y * k as usize + j) * bw + x * k as usize + i;
                    acc += if img.covered[idx] {
                        img.color[idx]
                    } else {
                        scene.background
                    };
                }
            }
            let c = acc / (k * k) as f64;
            out.extend([c.x, c.y, c.z].map(|v| crate::output::encode_channel(v, encoding)));
        }
    }
    out
}

fn render_with(scene: &Scene, mesh: &Mesh, opts: &RenderOptions, analytic: bool) -> Image {
    let analytic_shape = match (&scene.object, analytic) {
        (crate::scene::Object::Shape { shape, .. }, true) => Some(*shape),
        _ => None,
    };
    let coverage = rasterize(scene, mesh, opts.width, opts.height);
    let n = coverage.fragments.len();
    let mut img = Image::new(opts.width, opts.height);
    let term = opts.term;

    // Per-vertex colours for Gouraud shading, front and (if two-sided) back variants.
    let vertex_colors: Option<(VertexColours, VertexColours)> = (scene.shading == Shading::Vertex).then(|| {
        let shade_all = |facing: Facing| -> Vec<(Rgb, Rgb)> {
            (0..mesh.positions.len())
                .into_par_iter()
                .map(|i| shade_point(scene, mesh.positions[i], mesh.normals[i], facing, term))
                .collect()
        };
        let front = shade_all(Facing::Front);
        let back = if scene.two_sided {
            shade_all(Facing::Back)
        } else {
            front.clone()
        };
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
                    let mut nn = mesh.normals[i0] * b.x + mesh.normals[i1] * b.y + mesh.normals[i2] * b.z;
                    if let Some(exact) = analytic_shape.and_then(|s| crate::mesh::analytic_normal(s, p)) {
                        nn = exact;
                    }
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
