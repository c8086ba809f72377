//! Triangle meshes: the built-in shapes and OBJ files, with per-vertex normals.

mod closed;
mod faces;
mod obj;
mod shapes;

use glam::DVec3;

pub use closed::Solid;
pub use faces::{Face, face};
pub use obj::{MAX_FACE_VERTICES, MAX_OBJ_BYTES, MAX_TRIANGLES, MeshError, load_obj, parse_obj};
pub use shapes::{analytic_normal, build_shape};

use crate::scene::Object;

/// An indexed triangle list. Triangles are counter-clockwise seen from outside (front faces).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// Vertex positions, world units.
    pub positions: Vec<DVec3>,
    /// Per-vertex normals, unit length (zero only for degenerate geometry).
    pub normals: Vec<DVec3>,
    /// Three indices per triangle.
    pub indices: Vec<u32>,
}

impl Mesh {
    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// Centre and radius of a sphere that holds every vertex (centre of the bounding box); the
    /// radius is 0 when all vertices coincide.
    pub fn bounds(&self) -> (DVec3, f64) {
        if self.positions.is_empty() {
            return (DVec3::ZERO, 1.0);
        }
        let (lo, hi) = self
            .positions
            .iter()
            .fold((DVec3::splat(f64::MAX), DVec3::splat(f64::MIN)), |(lo, hi), p| {
                (lo.min(*p), hi.max(*p))
            });
        let c = 0.5 * (lo + hi);
        let r = self.positions.iter().map(|p| (*p - c).length()).fold(0.0, f64::max);
        (c, r)
    }

    /// Replaces the normals by area-weighted averages of the faces around each vertex.
    pub fn generate_normals(&mut self) {
        let mut acc = vec![DVec3::ZERO; self.positions.len()];
        for t in self.indices.chunks_exact(3) {
            let [a, b, c] = [t[0] as usize, t[1] as usize, t[2] as usize];
            // The cross product's length is twice the area: weighting by area is free.
            let n = (self.positions[b] - self.positions[a]).cross(self.positions[c] - self.positions[a]);
            acc[a] += n;
            acc[b] += n;
            acc[c] += n;
        }
        self.normals = acc.into_iter().map(crate::shading::safe_normalize).collect();
    }
}

/// Builds the mesh of a scene's object (reading the OBJ file if it is one).
pub fn build(object: &Object) -> Result<Mesh, MeshError> {
    match object {
        Object::Shape { shape, detail } => Ok(build_shape(*shape, *detail)),
        Object::Obj { path } => load_obj(path),
    }
}
