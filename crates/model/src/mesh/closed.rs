//! Whether a mesh bounds a solid seen from outside (what lets a renderer skip back faces), and
//! whether that solid is convex (what lets it skip the depth test too).

use super::Mesh;

/// What kind of solid a mesh bounds, as [`Mesh::solid`] finds it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Solid {
    /// Not a closed, consistently wound, outward-facing surface: back faces may show.
    Open,
    /// A closed surface seen from outside ([`Mesh::encloses_volume`]).
    Closed,
    /// A closed surface bounding a convex solid ([`Mesh::is_convex_solid`]).
    Convex,
}

impl Mesh {
    /// True when the mesh is a closed surface, consistently wound, counter-clockwise seen from
    /// outside (positive signed volume): then, for an eye outside it, every back face lies
    /// behind a front face and drawing back faces changes no pixel.
    ///
    /// Vertices within about 1e-9 of the mesh's radius of each other count as one (they are
    /// snapped to a grid that fine; two that fall on either side of a grid line only make the
    /// answer a safe false), so the UV seams and poles of the built-in shapes, whose positions
    /// differ by sin/cos rounding, are closed; triangles with two corners at one position (the
    /// poles' slivers) are left out. Closed means every remaining edge is used
    /// exactly once in each direction. An open, inconsistently wound, inside-out or
    /// non-manifold mesh gives false, as do non-finite positions and out-of-range indices.
    pub fn encloses_volume(&self) -> bool {
        self.solid() != Solid::Open
    }

    /// True when the mesh [encloses a volume](Self::encloses_volume) that is convex: one
    /// connected surface that bends outwards (or stays flat) across every edge. Then, with back
    /// faces culled and the eye outside it, no two drawn triangles cover the same pixel, so a
    /// renderer needs no depth test. The sphere, cube and cylinder are; the torus is not.
    ///
    /// Across each edge, the far corner of the neighbouring triangle must lie behind this
    /// triangle's plane or within 1e-9 of the mesh's radius of it (rounding in flat or nearly
    /// flat parts; a dent that small changes no pixel). A closed, connected surface that is
    /// convex at every edge bounds a convex solid.
    pub fn is_convex_solid(&self) -> bool {
        self.solid() == Solid::Convex
    }

    /// Both questions at once: one weld of the vertices and one sort of the edges, so the cost
    /// grows as n log n in the triangles.
    pub fn solid(&self) -> Solid {
        let Some(id) = self.welded() else { return Solid::Open };
        // Each edge of each remaining triangle, keyed by its two welded ends (lower first), with
        // its direction, its triangle and that triangle's third corner.
        let mut edges: Vec<(u64, bool, u32, u32)> = Vec::with_capacity(self.indices.len());
        let mut volume = 0.0;
        for (f, t) in self.indices.chunks_exact(3).enumerate() {
            let w = [id[t[0] as usize], id[t[1] as usize], id[t[2] as usize]];
            if w[0] == w[1] || w[1] == w[2] || w[2] == w[0] {
                continue;
            }
            for k in 0..3 {
                let (p, q) = (w[k], w[(k + 1) % 3]);
                edges.push((
                    (p.min(q) as u64) << 32 | p.max(q) as u64,
                    p < q,
                    f as u32,
                    t[(k + 2) % 3],
                ));
            }
            let [pa, pb, pc] = [t[0], t[1], t[2]].map(|i| self.positions[i as usize]);
            volume += pa.dot(pb.cross(pc));
        }
        if edges.is_empty() || !volume.is_finite() || volume <= 0.0 || !edges.len().is_multiple_of(2) {
            return Solid::Open;
        }
        edges.sort_unstable_by_key(|e| (e.0, e.1));
        // Closed: each edge exactly twice, once in each direction.
        let pairs = edges.chunks_exact(2);
        let closed = pairs.clone().all(|p| p[0].0 == p[1].0 && !p[0].1 && p[1].1)
            && edges
                .chunks_exact(2)
                .zip(edges.chunks_exact(2).skip(1))
                .all(|(a, b)| a[0].0 != b[0].0);
        if !closed {
            return Solid::Open;
        }
        // Convex across each edge, and every triangle reached from the first across edges.
        let (_, radius) = self.bounds();
        let behind = |face: u32, far: u32| {
            let t = &self.indices[3 * face as usize..3 * face as usize + 3];
            let [a, b, c] = [t[0], t[1], t[2]].map(|i| self.positions[i as usize]);
            let n = (b - a).cross(c - a);
            let len = n.length();
            len > 0.0 && n.dot(self.positions[far as usize] - a) <= 1e-9 * radius * len
        };
        let mut parent: Vec<u32> = (0..self.triangle_count() as u32).collect();
        fn root(parent: &mut [u32], mut f: u32) -> u32 {
            while parent[f as usize] != f {
                parent[f as usize] = parent[parent[f as usize] as usize];
                f = parent[f as usize];
            }
            f
        }
        for p in pairs {
            let ((_, _, fa, far_a), (_, _, fb, far_b)) = (p[0], p[1]);
            if !behind(fa, far_b) || !behind(fb, far_a) {
                return Solid::Closed;
            }
            let (ra, rb) = (root(&mut parent, fa), root(&mut parent, fb));
            parent[ra as usize] = rb;
        }
        let r = root(&mut parent, edges[0].2);
        if edges.iter().all(|e| root(&mut parent, e.2) == r) {
            Solid::Convex
        } else {
            Solid::Closed
        }
    }

    /// Each vertex's id after welding: vertices within about 1e-9 of the mesh's radius of each
    /// other share one. `None` for an empty or non-finite mesh or an index past the vertices.
    fn welded(&self) -> Option<Vec<u32>> {
        let n = self.positions.len();
        if n == 0 || self.indices.len() < 12 || self.indices.iter().any(|&i| i as usize >= n) {
            return None;
        }
        if self.positions.iter().any(|p| !p.is_finite()) {
            return None;
        }
        // Sort vertex indices by snapped position; equal runs share one id.
        let (centre, radius) = self.bounds();
        if !radius.is_finite() || radius <= 0.0 {
            return None;
        }
        let cell = radius * 1e-9;
        let mut keyed: Vec<([i64; 3], u32)> = (0..n)
            .map(|i| {
                let q = ((self.positions[i] - centre) / cell).round();
                ([q.x as i64, q.y as i64, q.z as i64], i as u32)
            })
            .collect();
        keyed.sort_unstable();
        let mut id = vec![0u32; n];
        let mut current = 0u32;
        for w in 0..n {
            if w > 0 && keyed[w].0 != keyed[w - 1].0 {
                current += 1;
            }
            id[keyed[w].1 as usize] = current;
        }
        Some(id)
    }
}

#[cfg(test)]
mod tests {
    use crate::mesh::build_shape;
    use crate::scene::Shape;

    #[test]
    fn closed_shapes_are_closed_and_the_plane_is_open() {
        for shape in [Shape::Sphere, Shape::Torus, Shape::Cube, Shape::Cylinder] {
            for detail in [4, 16, 33] {
                assert!(build_shape(shape, detail).encloses_volume(), "{shape:?} {detail}");
            }
        }
        assert!(!build_shape(Shape::Plane, 8).encloses_volume());
    }

    #[test]
    fn sphere_cube_and_cylinder_are_convex_and_the_torus_and_plane_are_not() {
        for shape in [Shape::Sphere, Shape::Cube, Shape::Cylinder] {
            for detail in [3, 4, 16, 33, 142] {
                assert!(build_shape(shape, detail).is_convex_solid(), "{shape:?} {detail}");
            }
        }
        for detail in [4, 16, 33] {
            assert!(!build_shape(Shape::Torus, detail).is_convex_solid(), "torus {detail}");
        }
        assert!(!build_shape(Shape::Plane, 8).is_convex_solid());
    }

    /// One vertex pushed in makes a dent; two spheres side by side are closed but not one
    /// convex solid; an open or inside-out sphere is not either.
    #[test]
    fn a_dent_two_pieces_a_hole_or_inside_out_is_not_convex() {
        let m = build_shape(Shape::Sphere, 16);
        assert!(m.is_convex_solid());
        let mut dent = m.clone();
        let v = dent.indices[dent.indices.len() / 2] as usize;
        dent.positions[v] *= 0.9;
        assert!(!dent.is_convex_solid(), "a dent");
        let mut two = m.clone();
        let base = m.positions.len() as u32;
        two.positions
            .extend(m.positions.iter().map(|p| *p + glam::DVec3::new(3.0, 0.0, 0.0)));
        two.normals.extend_from_slice(&m.normals);
        two.indices.extend(m.indices.iter().map(|i| i + base));
        assert!(two.encloses_volume() && !two.is_convex_solid(), "two spheres");
        let mut hole = m.clone();
        let mid = hole.indices.len() / 2 / 3 * 3;
        hole.indices.drain(mid..mid + 3);
        assert!(!hole.is_convex_solid(), "a hole");
        let mut inside_out = m;
        for t in inside_out.indices.chunks_exact_mut(3) {
            t.swap(0, 1);
        }
        assert!(!inside_out.is_convex_solid(), "inside out");
    }

    #[test]
    fn a_hole_a_flipped_triangle_or_inside_out_is_not_closed() {
        let m = build_shape(Shape::Sphere, 16);
        let mut hole = m.clone();
        let mid = hole.indices.len() / 2 / 3 * 3;
        hole.indices.drain(mid..mid + 3);
        assert!(!hole.encloses_volume(), "a missing triangle");
        let mut flipped = m.clone();
        flipped.indices.swap(mid, mid + 1);
        assert!(!flipped.encloses_volume(), "one triangle wound the other way");
        let mut inside_out = m.clone();
        for t in inside_out.indices.chunks_exact_mut(3) {
            t.swap(0, 1);
        }
        assert!(!inside_out.encloses_volume(), "every triangle wound inwards");
        let mut doubled = m.clone();
        doubled.indices.extend_from_slice(&m.indices[mid..mid + 3]);
        assert!(!doubled.encloses_volume(), "a triangle drawn twice");
        let mut bad = m;
        bad.indices[0] = u32::MAX;
        assert!(!bad.encloses_volume(), "an index past the vertices");
    }
}
