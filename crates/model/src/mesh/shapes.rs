use std::f64::consts::{PI, TAU};

use glam::DVec3;

use super::Mesh;
use crate::scene::Shape;

/// Builds a shape with analytic normals; `detail` is clamped to the shape's range.
pub fn build_shape(shape: Shape, detail: u32) -> Mesh {
    let (lo, hi) = shape.detail_range();
    let n = detail.clamp(lo, hi);
    match shape {
        Shape::Sphere => sphere(n),
        Shape::Torus => torus(n, TORUS_RING, TORUS_TUBE),
        Shape::Cube => cube(n, 0.6),
        Shape::Plane => plane(n),
        Shape::Cylinder => cylinder(n),
    }
}

/// A (u, v) grid of `(nu+1)·(nv+1)` vertices from `f(u, v) -> (position, normal)` with u, v in
/// [0, 1], triangulated counter-clockwise when `f`'s ∂/∂u × ∂/∂v points outward.
fn grid(mesh: &mut Mesh, nu: u32, nv: u32, f: impl Fn(f64, f64) -> (DVec3, DVec3)) {
    let base = mesh.positions.len() as u32;
    for j in 0..=nv {
        for i in 0..=nu {
            let (p, n) = f(i as f64 / nu as f64, j as f64 / nv as f64);
            mesh.positions.push(p);
            mesh.normals.push(n);
        }
    }
    let row = nu + 1;
    for j in 0..nv {
        for i in 0..nu {
            let a = base + j * row + i;
            let (b, c, d) = (a + 1, a + row, a + row + 1);
            mesh.indices.extend_from_slice(&[a, b, d, a, d, c]);
        }
    }
}

/// The exact surface normal of `shape` at (or near) `p`, for shapes whose curved surface has
/// one that the mesh only approximates: the sphere and the torus. `None` for the others
/// (their flat faces already carry exact normals).
pub fn analytic_normal(shape: Shape, p: DVec3) -> Option<DVec3> {
    match shape {
        Shape::Sphere => Some(crate::shading::safe_normalize(p)),
        Shape::Torus => {
            let ring = crate::shading::safe_normalize(DVec3::new(p.x, p.y, 0.0)) * TORUS_RING;
            Some(crate::shading::safe_normalize(p - ring))
        }
        _ => None,
    }
}

const TORUS_RING: f64 = 0.7;
const TORUS_TUBE: f64 = 0.3;

fn sphere(segments: u32) -> Mesh {
    let mut m = Mesh::default();
    let rings = (segments / 2).max(2);
    // u runs around (longitude, counter-clockwise seen from +y), v from the north pole down.
    grid(&mut m, segments, rings, |u, v| {
        let (theta, phi) = (TAU * u, PI * v);
        let n = DVec3::new(phi.sin() * theta.sin(), phi.cos(), phi.sin() * theta.cos());
        (n, n)
    });
    // Orientation: ∂/∂u × ∂/∂v must point outward. With this parametrisation it points inward,
    // so flip every triangle.
    flip(&mut m);
    m
}

fn torus(segments: u32, major: f64, minor: f64) -> Mesh {
    let mut m = Mesh::default();
    let sides = (segments / 2).max(3);
    grid(&mut m, segments, sides, |u, v| {
        let (theta, phi) = (TAU * u, TAU * v);
        let ring = DVec3::new(theta.cos(), theta.sin(), 0.0);
        let n = ring * phi.cos() + DVec3::Z * phi.sin();
        (ring * major + n * minor, n)
    });
    m
}

fn plane(n: u32) -> Mesh {
    let mut m = Mesh::default();
    grid(&mut m, n, n, |u, v| {
        (DVec3::new(2.0 * u - 1.0, 0.0, 2.0 * v - 1.0), DVec3::Y)
    });
    flip(&mut m);
    m
}

fn cube(n: u32, h: f64) -> Mesh {
    let mut m = Mesh::default();
    // Each face: normal and two in-plane axes (a, b) with a × b = normal.
    let faces = [
        (DVec3::X, DVec3::NEG_Z, DVec3::Y),
        (DVec3::NEG_X, DVec3::Z, DVec3::Y),
        (DVec3::Y, DVec3::X, DVec3::NEG_Z),
        (DVec3::NEG_Y, DVec3::X, DVec3::Z),
        (DVec3::Z, DVec3::X, DVec3::Y),
        (DVec3::NEG_Z, DVec3::NEG_X, DVec3::Y),
    ];
    for (normal, a, b) in faces {
        grid(&mut m, n, n, |u, v| {
            (h * (normal + a * (2.0 * u - 1.0) + b * (2.0 * v - 1.0)), normal)
        });
    }
    m
}

fn cylinder(segments: u32) -> Mesh {
    let (r, h) = (0.6, 0.7);
    let mut m = Mesh::default();
    grid(&mut m, segments, 1, |u, v| {
        let t = TAU * u;
        let n = DVec3::new(t.sin(), 0.0, t.cos());
        (n * r + DVec3::Y * (h - 2.0 * h * v), n)
    });
    flip(&mut m);
    for (y, normal) in [(h, DVec3::Y), (-h, DVec3::NEG_Y)] {
        let centre = m.positions.len() as u32;
        m.positions.push(DVec3::new(0.0, y, 0.0));
        m.normals.push(normal);
        for i in 0..=segments {
            let t = TAU * i as f64 / segments as f64;
            m.positions.push(DVec3::new(r * t.sin(), y, r * t.cos()));
            m.normals.push(normal);
        }
        for i in 0..segments {
            let (a, b) = (centre + 1 + i, centre + 2 + i);
            if normal.y > 0.0 {
                m.indices.extend_from_slice(&[centre, a, b]);
            } else {
                m.indices.extend_from_slice(&[centre, b, a]);
            }
        }
    }
    m
}

fn flip(m: &mut Mesh) {
    for t in m.indices.chunks_exact_mut(3) {
        t.swap(1, 2);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every triangle's geometric normal must agree with its vertex normals (counter-clockwise
    /// seen from outside), for every shape.
    #[test]
    fn triangles_face_outward() {
        for shape in Shape::ALL {
            let m = build_shape(shape, shape.default_detail());
            let mut checked = 0;
            for t in m.indices.chunks_exact(3) {
                let p: Vec<DVec3> = t.iter().map(|&i| m.positions[i as usize]).collect();
                let g = (p[1] - p[0]).cross(p[2] - p[0]);
                if g.length() < 1e-12 {
                    continue; // degenerate pole triangles
                }
                let n: DVec3 = t.iter().map(|&i| m.normals[i as usize]).sum();
                assert!(g.dot(n) > 0.0, "{:?} has an inward triangle", shape);
                checked += 1;
            }
            assert!(checked > 10, "{shape:?}");
            assert!(m.normals.iter().all(|n| (n.length() - 1.0).abs() < 1e-12));
            let (_, r) = m.bounds();
            assert!(r <= 1.5, "{shape:?} radius {r}");
            // Analytic normals agree with the vertex normals at the vertices.
            for (p, n) in m.positions.iter().zip(&m.normals) {
                if let Some(a) = analytic_normal(shape, *p) {
                    assert!((a - *n).length() < 1e-9, "{shape:?} at {p}");
                }
            }
        }
    }
}
