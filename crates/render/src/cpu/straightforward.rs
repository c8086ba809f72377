//! The straightforward evaluation the fast renderer is checked against: the coverage found one
//! pixel at a time over each triangle's box (`raster::fragments_straightforward`: the same
//! clipping and triangle set-up as the renderer, none of its row spans, lanes or planes), then
//! one [`lightlab_model::shading::evaluate_with`] per covered pixel (per-pixel shading), per vertex or
//! per triangle (Gouraud, flat), on one thread, with nothing prepared ahead but those lit
//! vertices. Slow; for tests.

use lightlab_model::mesh::Mesh;
use lightlab_model::scene::{Scene, Shading};
use lightlab_model::shading::{Facing, SurfacePoint, evaluate_with};

use super::clamp::with_clamped;
use super::image::Image;
use super::raster::fragments_straightforward;
use super::render::RenderOptions;

/// [`super::render`]'s image made the straightforward way (see the module's head): what the
/// renderer must equal bit for bit.
#[doc(hidden)]
pub fn render_straightforward(scene: &Scene, mesh: &Mesh, opts: &RenderOptions) -> Image {
    let scene = &*scene.in_world();
    let (lighting, viewer) = (scene.lighting(), scene.viewer());
    let term = |position, normal, facing| {
        let point = SurfacePoint {
            position,
            normal,
            facing,
        };
        with_clamped(evaluate_with(&lighting, &scene.material, &point, &viewer, |_| {}).term(opts.term))
    };
    let lit = |count: usize, at: &dyn Fn(usize) -> (glam::DVec3, glam::DVec3)| {
        [Facing::Front, Facing::Back].map(|facing| {
            (0..count)
                .map(|i| {
                    let (p, n) = at(i);
                    term(p, n, facing)
                })
                .collect::<Vec<_>>()
        })
    };
    let vertices = match scene.shading {
        Shading::Vertex => lit(mesh.positions.len(), &|i| (mesh.positions[i], mesh.normals[i])),
        _ => [Vec::new(), Vec::new()],
    };
    let faces = match scene.shading {
        Shading::Flat => lit(mesh.triangle_count(), &|t| {
            let face = lightlab_model::mesh::face(mesh, t);
            (face.centroid, face.normal)
        }),
        _ => [Vec::new(), Vec::new()],
    };
    let fragments = fragments_straightforward(scene, mesh, opts.width, opts.height);
    let mut img = Image::new(opts.width, opts.height);
    for (k, f) in fragments.iter().enumerate() {
        let Some(f) = f else { continue };
        let t = f.triangle as usize;
        let [i0, i1, i2] = [0, 1, 2].map(|c| mesh.indices[3 * t + c] as usize);
        let b = f.bary;
        let side = (f.facing == Facing::Back) as usize;
        let (un, cl) = match scene.shading {
            Shading::Pixel => {
                let p = mesh.positions[i0] * b.x + mesh.positions[i1] * b.y + mesh.positions[i2] * b.z;
                let n = mesh.normals[i0] * b.x + mesh.normals[i1] * b.y + mesh.normals[i2] * b.z;
                term(p, n, f.facing)
            }
            Shading::Vertex => {
                let vc = &vertices[side];
                let cl = vc[i0].1 * b.x + vc[i1].1 * b.y + vc[i2].1 * b.z;
                let un = vc[i0].0 * b.x + vc[i1].0 * b.y + vc[i2].0 * b.z;
                (un, cl)
            }
            Shading::Flat => faces[side][t],
        };
        img.covered[k] = true;
        img.color[k] = cl;
        img.unclamped[k] = un;
    }
    img
}
