//! Whether a mesh bounds a solid seen from outside (what lets a renderer skip back faces), and
//! whether that solid is convex (what lets it skip the depth test too).

use super::Mesh;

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
        let Some(id) = self.welded() else { return false };
        let mut edges: Vec<u64> = Vec::with_capacity(self.indices.len());
        let mut volume = 0.0;
        for t in self.indices.chunks_exact(3) {
            let [a, b, c] = [id[t[0] as usize], id[t[1] as usize], id[t[2] as usize]];
            if a == b || b == c || c == a {
                continue;
            }
            for (p, q) in [(a, b), (b, c), (c, a)] {
                edges.push(edge_key(p, q));
            }
            let [pa, pb, pc] = [t[0], t[1], t[2]].map(|i| self.positions[i as usize]);
            volume += pa.dot(pb.cross(pc));
        }
        if edges.is_empty() || !volume.is_finite() || volume <= 0.0 {
            return false;
        }
        edges.sort_unstable();
        let reverse = |e: u64| e.rotate_left(32);
        edges.windows(2).all(|w| w[0] != w[1]) && edges.iter().all(|&e| edges.binary_search(&reverse(e)).is_ok())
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
        if !self.encloses_volume() {
            return false;
        }
        let Some(id) = self.welded() else { return false };
        let (_, radius) = self.bounds();
        // Each directed edge with the triangle it belongs to and that triangle's third corner.
        let mut edges: Vec<(u64, u32, u32)> = Vec::with_capacity(self.indices.len());
        for (f, t) in self.indices.chunks_exact(3).enumerate() {
            let w = [id[t[0] as usize], id[t[1] as usize], id[t[2] as usize]];
            if w[0] == w[1] || w[1] == w[2] || w[2] == w[0] {
                continue;
            }
            for k in 0..3 {
                edges.push((edge_key(w[k], w[(k + 1) % 3]), f as u32, t[(k + 2) % 3]));
            }
        }
        edges.sort_unstable_by_key(|e| e.0);
        let find = |key: u64| edges.binary_search_by_key(&key, |e| e.0).ok().map(|i| edges[i]);
        // Faces joined across their edges: one component.
        let faces = self.triangle_count();
        let mut parent: Vec<u32> = (0..faces as u32).collect();
        fn root(parent: &mut [u32], mut f: u32) -> u32 {
            while parent[f as usize] != f {
                parent[f as usize] = parent[parent[f as usize] as usize];
                f = parent[f as usize];
            }
            f
        }
        for &(key, face, _) in &edges {
            let Some((_, other, far)) = find(key.rotate_left(32)) else {
                return false;
            };
            let t = &self.indices[3 * face as usize..3 * face as usize + 3];
            let [a, b, c] = [t[0], t[1], t[2]].map(|i| self.positions[i as usize]);
            let n = (b - a).cross(c - a);
            let len = n.length();
            if len.is_nan() || len <= 0.0 || n.dot(self.positions[far as usize] - a) > 1e-9 * radius * len {
                return false;
            }
            let (r1, r2) = (root(&mut parent, face), root(&mut parent, other));
            parent[r1 as usize] = r2;
        }
        let first = edges[0].1;
        let r = root(&mut parent, first);
        edges.iter().all(|e| root(&mut parent, e.1) == r)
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
        let key = |i: usize| {
            let q = ((self.positions[i] - centre) / cell).round();
            [q.x as i64, q.y as i64, q.z as i64]
        };
        let mut order: Vec<u32> = (0..n as u32).collect();
        order.sort_unstable_by_key(|&i| key(i as usize));
        let mut id = vec![0u32; n];
        let mut current = 0u32;
        for w in 0..n {
            if w > 0 && key(order[w] as usize) != key(order[w - 1] as usize) {
                current += 1;
            }
            id[order[w] as usize] = current;
        }
        Some(id)
    }
}

fn edge_key(p: u32, q: u32) -> u64 {
    (p as u64) << 32 | q as u64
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
