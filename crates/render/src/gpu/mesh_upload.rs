//! The mesh on the GPU: vertex and index buffers, the flat-shaded vertex buffer (made when
//! first drawn flat), and the content hash that tells whether a mesh has to be uploaded again.

use wgpu::util::DeviceExt;

use super::GpuError;
use super::uniforms::{FlatVertex, Vertex};
use lightlab_model::mesh::Mesh;

/// A mesh's vertex and index buffers, and its flat-shaded vertices once made.
#[derive(Debug)]
pub(super) struct GpuMesh {
    pub vertices: wgpu::Buffer,
    pub indices: wgpu::Buffer,
    pub index_count: u32,
    /// Three [`FlatVertex`]es per triangle ([`GpuMesh::upload_flat`]), drawn without indices.
    pub flat: Option<wgpu::Buffer>,
}

impl GpuMesh {
    /// Uploads `mesh`; `None` when it has no whole triangle or no vertex (nothing to draw).
    pub fn upload(device: &wgpu::Device, mesh: &Mesh) -> Result<Option<GpuMesh>, GpuError> {
        let index_count = (mesh.indices.len() / 3 * 3) as u32;
        if index_count == 0 || mesh.positions.is_empty() {
            return Ok(None);
        }
        let max = device.limits().max_buffer_size;
        let vbytes = (mesh.positions.len() * std::mem::size_of::<Vertex>()) as u64;
        let ibytes = index_count as u64 * 4;
        if vbytes.max(ibytes) > max {
            return Err(GpuError::MeshTooLarge {
                bytes: vbytes.max(ibytes),
                max,
            });
        }
        let nv = mesh.positions.len() as u32;
        let vertices: Vec<Vertex> = mesh
            .positions
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let n = mesh.normals.get(i).copied().unwrap_or_default();
                Vertex {
                    position: p.as_vec3().to_array(),
                    normal: n.as_vec3().to_array(),
                }
            })
            .collect();
        // An index past the vertex list (never produced by mesh::build) would read out of
        // bounds: point it at vertex 0 instead.
        let indices: Vec<u32> = mesh.indices[..index_count as usize]
            .iter()
            .map(|&i| if i < nv { i } else { 0 })
            .collect();
        let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("lightlab vertices"),
            contents: bytemuck::cast_slice(&vertices),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let indices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("lightlab indices"),
            contents: bytemuck::cast_slice(&indices),
            usage: wgpu::BufferUsages::INDEX,
        });
        Ok(Some(GpuMesh {
            vertices,
            indices,
            index_count,
            flat: None,
        }))
    }

    /// Makes the flat-shaded vertex buffer of `mesh` (the mesh this was uploaded from) if it is
    /// not there yet: each triangle's corners with its centroid and face normal.
    pub fn upload_flat(&mut self, device: &wgpu::Device, mesh: &Mesh) -> Result<(), GpuError> {
        if self.flat.is_some() {
            return Ok(());
        }
        let triangles = self.index_count as usize / 3;
        let bytes = (triangles * 3 * std::mem::size_of::<FlatVertex>()) as u64;
        let max = device.limits().max_buffer_size;
        if bytes > max {
            return Err(GpuError::MeshTooLarge { bytes, max });
        }
        let nv = mesh.positions.len();
        let mut vertices = Vec::with_capacity(triangles * 3);
        for t in 0..triangles {
            let face = lightlab_model::mesh::face(mesh, t);
            for &i in &mesh.indices[3 * t..3 * t + 3] {
                let i = if (i as usize) < nv { i as usize } else { 0 };
                vertices.push(FlatVertex {
                    position: mesh.positions[i].as_vec3().to_array(),
                    centroid: face.centroid.as_vec3().to_array(),
                    normal: face.normal.as_vec3().to_array(),
                });
            }
        }
        self.flat = Some(device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("lightlab flat vertices"),
            contents: bytemuck::cast_slice(&vertices),
            usage: wgpu::BufferUsages::VERTEX,
        }));
        Ok(())
    }
}

/// A cheap content hash of a mesh (every bit of every position, normal and index), used to
/// skip re-uploading unchanged geometry. Three independent lanes (one per coordinate, or per
/// index of a triangle) keep the multiplications from waiting on each other.
pub(super) fn mesh_fingerprint(mesh: &Mesh) -> u64 {
    const K: u64 = 0x517c_c1b7_2722_0a95;
    let mix = |h: u64, x: u64| (h.rotate_left(5) ^ x).wrapping_mul(K);
    let mut lanes = [
        mesh.positions.len() as u64,
        mesh.normals.len() as u64,
        mesh.indices.len() as u64,
    ];
    for v in mesh.positions.iter().chain(&mesh.normals) {
        lanes = [
            mix(lanes[0], v.x.to_bits()),
            mix(lanes[1], v.y.to_bits()),
            mix(lanes[2], v.z.to_bits()),
        ];
    }
    let mut tris = mesh.indices.chunks_exact(3);
    for t in &mut tris {
        lanes = [
            mix(lanes[0], t[0] as u64),
            mix(lanes[1], t[1] as u64),
            mix(lanes[2], t[2] as u64),
        ];
    }
    for (i, &x) in tris.remainder().iter().enumerate() {
        lanes[i] = mix(lanes[i], x as u64 | 1 << 40);
    }
    mix(mix(lanes[0], lanes[1]), lanes[2])
}

#[cfg(test)]
mod tests {
    use super::mesh_fingerprint;
    use lightlab_model::mesh::build_shape;
    use lightlab_model::scene::Shape;

    #[test]
    fn the_fingerprint_sees_every_kind_of_change() {
        let m = build_shape(Shape::Torus, 16);
        let h = mesh_fingerprint(&m);
        assert_eq!(mesh_fingerprint(&m.clone()), h, "equal content, equal fingerprint");
        let mut a = m.clone();
        a.positions[7].y = f64::from_bits(a.positions[7].y.to_bits() ^ 1);
        let mut b = m.clone();
        b.normals[3].z = -b.normals[3].z;
        let mut c = m.clone();
        c.indices.swap(0, 1);
        let mut d = m.clone();
        d.indices.truncate(d.indices.len() - 3);
        let mut e = m.clone();
        e.positions.swap(1, 2);
        for (name, x) in [
            ("one bit of a position", a),
            ("a normal", b),
            ("winding", c),
            ("a triangle less", d),
            ("two vertices swapped", e),
        ] {
            assert_ne!(mesh_fingerprint(&x), h, "{name}");
        }
    }
}
