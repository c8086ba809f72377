//! Colours lit at points ahead of the fragments: the vertices of per-vertex shading and the
//! triangles of flat shading, each front-facing and back-facing.

use glam::DVec3;
use rayon::prelude::*;

use lightlab_model::mesh::Mesh;
use lightlab_model::scene::Scene;
use lightlab_model::shading::{Facing, Material, PreparedLighting, Term};

use super::clamp::with_clamped;
use super::point::{VertexColours, ViewOf, evaluate_point};

/// Lights `count` points (position and normal of point `i` from `at`): term `term`'s
/// (unclamped, clamped) colour of each, front-facing and back-facing (for a scene that is not
/// two-sided, the front colours again).
pub(super) fn light_points(
    lighting: &PreparedLighting,
    viewer: &ViewOf,
    material: &Material,
    two_sided: bool,
    term: Term,
    count: usize,
    at: &(dyn Fn(usize) -> (DVec3, DVec3) + Sync),
) -> (VertexColours, VertexColours) {
    let shade_all = |facing: Facing| -> VertexColours {
        (0..count)
            .into_par_iter()
            .map(|i| {
                let (p, n) = at(i);
                with_clamped(evaluate_point(lighting, viewer, material, p, n, facing).term(term))
            })
            .collect()
    };
    let front = shade_all(Facing::Front);
    let back = if two_sided {
        shade_all(Facing::Back)
    } else {
        front.clone()
    };
    (front, back)
}

/// What per-vertex shading lights ahead of the fragments: for each vertex of `mesh` (in
/// `scene`), term `term`'s (unclamped, clamped) colour, front-facing and back-facing (for a
/// scene that is not two-sided, the front colours again).
pub fn light_vertices(scene: &Scene, mesh: &Mesh, term: Term) -> (VertexColours, VertexColours) {
    let scene = &*scene.in_world();
    let lighting = PreparedLighting::new(&scene.lighting());
    let viewer = ViewOf::new(scene.viewer());
    let at = |i: usize| (mesh.positions[i], mesh.normals[i]);
    light_points(
        &lighting,
        &viewer,
        &scene.material,
        scene.two_sided,
        term,
        mesh.positions.len(),
        &at,
    )
}
