//! What flat shading lights a triangle with: its centroid and its face normal, computed once
//! here in f64 for both renderers (the CPU reference uses them as they are, the GPU renderer
//! casts them to f32 per vertex).

use glam::DVec3;

use super::Mesh;
use crate::shading::safe_normalize;

/// Where and how flat shading evaluates the model for one triangle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Face {
    /// The mean of the three vertex positions, world units.
    pub centroid: DVec3,
    /// The unit normal of the triangle's plane, `(b − a) × (c − a)` normalised (the outside of
    /// a counter-clockwise triangle), turned to the side of the summed vertex normals where
    /// those point the other way (an OBJ file wound against its own normals). Zero for a
    /// triangle of no area.
    pub normal: DVec3,
}

/// The face of triangle `t` (indices `3t..3t+3`). An index past the vertex list (never produced
/// by `mesh::build`) reads vertex 0, as the GPU upload does.
pub fn face(mesh: &Mesh, t: usize) -> Face {
    let corner = |k: usize| {
        let i = mesh.indices[3 * t + k] as usize;
        let i = if i < mesh.positions.len() { i } else { 0 };
        (mesh.positions[i], mesh.normals.get(i).copied().unwrap_or_default())
    };
    let [(a, na), (b, nb), (c, nc)] = [corner(0), corner(1), corner(2)];
    let mut normal = safe_normalize((b - a).cross(c - a));
    if normal.dot(na + nb + nc) < 0.0 {
        normal = -normal;
    }
    Face {
        centroid: (a + b + c) / 3.0,
        normal,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one(positions: [DVec3; 3], normal: DVec3) -> Mesh {
        Mesh {
            positions: positions.to_vec(),
            normals: vec![normal; 3],
            indices: vec![0, 1, 2],
        }
    }

    /// A right triangle in the z = 2 plane: centroid (1/3, 1/3, 2) by hand, normal +z (exact:
    /// the cross product is (0, 0, 1) and needs no rounding).
    #[test]
    fn centroid_and_normal_of_a_right_triangle() {
        let m = one(
            [
                DVec3::new(0.0, 0.0, 2.0),
                DVec3::new(1.0, 0.0, 2.0),
                DVec3::new(0.0, 1.0, 2.0),
            ],
            DVec3::Z,
        );
        let f = face(&m, 0);
        assert!((f.centroid - DVec3::new(1.0 / 3.0, 1.0 / 3.0, 2.0)).length() < 1e-15);
        assert_eq!(f.normal, DVec3::Z);
    }

    #[test]
    fn the_normal_follows_the_vertex_normals_and_is_zero_without_area() {
        let p = [DVec3::ZERO, DVec3::X, DVec3::Y];
        assert_eq!(
            face(&one(p, -DVec3::Z), 0).normal,
            -DVec3::Z,
            "wound against its normals"
        );
        let flat = [DVec3::ZERO, DVec3::X, 2.0 * DVec3::X];
        assert_eq!(face(&one(flat, DVec3::Z), 0).normal, DVec3::ZERO);
    }
}
