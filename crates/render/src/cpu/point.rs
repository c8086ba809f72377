//! One surface point shaded: the viewer with its view vector where that is the same at every
//! point, the model evaluated at a point, and the lit colours of points ahead of the
//! fragments. What the fragment shader and the vertex lighting share.

use glam::DVec3;

use lightlab_model::shading::{Facing, Material, PointTerms, PreparedLighting, Rgb, SurfacePoint, Viewer, view_vector};

/// Per-vertex or per-triangle `(unclamped, clamped)` colours of a Gouraud- or flat-shaded mesh.
pub type VertexColours = Vec<(Rgb, Rgb)>;

/// The viewer, and its view vector where it is the same at every point (an infinite viewer).
pub(super) struct ViewOf {
    pub(super) viewer: Viewer,
    fixed: Option<DVec3>,
}

impl ViewOf {
    pub(super) fn new(viewer: Viewer) -> Self {
        let fixed = (!viewer.local).then(|| view_vector(&viewer, DVec3::ZERO));
        ViewOf { viewer, fixed }
    }
}

/// The model at one point, every term (unclamped).
#[inline(always)]
pub(super) fn evaluate_point(
    lighting: &PreparedLighting,
    viewer: &ViewOf,
    material: &Material,
    p: DVec3,
    n: DVec3,
    facing: Facing,
) -> PointTerms {
    let point = SurfacePoint {
        position: p,
        normal: n,
        facing,
    };
    // An infinite viewer's V is the same at every point: computed once per image.
    let view = match viewer.fixed {
        Some(v) => v,
        None => view_vector(&viewer.viewer, p),
    };
    lighting.evaluate(material, &point, view)
}
