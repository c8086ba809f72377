//! Whether a mesh bounds a solid seen from outside: what lets a renderer skip back faces.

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
        let n = self.positions.len();
        if n == 0 || self.indices.len() < 12 || self.indices.iter().any(|&i| i as usize >= n) {
            return false;
        }
        if self.positions.iter().any(|p| !p.is_finite()) {
            return false;
        }
        // Weld: sort vertex indices by snapped position; equal runs share one id.
        let (centre, radius) = self.bounds();
        if !radius.is_finite() || radius <= 0.0 {
            return false;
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
        let mut edges: Vec<u64> = Vec::with_capacity(self.indices.len());
        let mut volume = 0.0;
        for t in self.indices.chunks_exact(3) {
            let [a, b, c] = [id[t[0] as usize], id[t[1] as usize], id[t[2] as usize]];
            if a == b || b == c || c == a {
                continue;
            }
            for (p, q) in [(a, b), (b, c), (c, a)] {
                edges.push((p as u64) << 32 | q as u64);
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
