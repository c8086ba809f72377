//! Wavefront OBJ loading through `tobj`, with limits checked before anything large is
//! allocated and errors that name the file and, where it can be found, the line.

use std::io::Cursor;
use std::path::{Path, PathBuf};

use glam::DVec3;

use super::Mesh;

/// Largest OBJ file read, bytes.
pub const MAX_OBJ_BYTES: u64 = 256 * 1024 * 1024;
/// Most triangles a mesh may have (after polygons are split into triangles). Set from the
/// memory budget (1 GiB): a triangle with three vertices of its own was measured at about
/// 500 bytes from file to image (see `docs/files-from-others.md`).
pub const MAX_TRIANGLES: usize = 1_500_000;
/// Most vertices one face (polygon) may have. Set from the memory budget as [`MAX_TRIANGLES`]:
/// about 1 KB a vertex was measured for one large polygon.
pub const MAX_FACE_VERTICES: usize = 500_000;

/// Why an OBJ file could not be used.
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    #[error("{}: cannot read the OBJ file: {reason}", crate::text::path(path))]
    Read { path: PathBuf, reason: std::io::Error },
    #[error("{}{}: {}", crate::text::path(path), line.map(|l| format!(":{l}")).unwrap_or_default(), crate::text::clip_quoted(message))]
    Invalid {
        path: PathBuf,
        line: Option<usize>,
        message: String,
    },
}

fn invalid(path: &Path, line: Option<usize>, message: impl Into<String>) -> MeshError {
    MeshError::Invalid {
        path: path.to_path_buf(),
        line,
        message: message.into(),
    }
}

/// What a quick pass over the text finds: counts, and the first line that is plainly wrong.
struct Scan {
    vertices: usize,
    normals: usize,
    triangles: usize,
    first_bad: Option<(usize, String)>,
}

fn scan(text: &str) -> Scan {
    let mut s = Scan {
        vertices: 0,
        normals: 0,
        triangles: 0,
        first_bad: None,
    };
    // First pass: counts (OBJ indices may refer to any vertex of the file).
    for line in text.lines() {
        let mut it = line.split_whitespace();
        match it.next() {
            Some("v") => s.vertices += 1,
            Some("vn") => s.normals += 1,
            Some("f") => s.triangles += it.count().saturating_sub(2),
            _ => {}
        }
    }
    let bad = |n: usize, msg: String, s: &mut Scan| {
        if s.first_bad.is_none() {
            s.first_bad = Some((n, msg));
        }
    };
    for (i, line) in text.lines().enumerate() {
        let n = i + 1;
        let mut it = line.split_whitespace();
        match it.next() {
            Some(kind @ ("v" | "vn")) => {
                // The line itself is never quoted (the file may not be an OBJ at all): the
                // message names the field and its column instead.
                let vals: Vec<&str> = it.collect();
                if vals.len() < 3 {
                    bad(
                        n,
                        format!("`{kind}` needs three finite numbers, found {} fields", vals.len()),
                        &mut s,
                    );
                } else if let Some(k) = vals
                    .iter()
                    .take(3)
                    .position(|v| !v.parse::<f32>().map(f32::is_finite).unwrap_or(false))
                {
                    let column = column_of(line, vals[k]);
                    bad(
                        n,
                        format!(
                            "`{kind}` needs three finite numbers; its field {} (column {column}) is not one",
                            k + 1
                        ),
                        &mut s,
                    );
                }
            }
            Some("f") => {
                let verts: Vec<&str> = it.collect();
                if verts.len() > MAX_FACE_VERTICES {
                    bad(
                        n,
                        format!(
                            "a face of {} vertices; at most {MAX_FACE_VERTICES} are allowed",
                            verts.len()
                        ),
                        &mut s,
                    );
                    continue;
                }
                if verts.len() < 3 {
                    bad(
                        n,
                        format!("a face needs at least 3 vertices, found {}", verts.len()),
                        &mut s,
                    );
                }
                for v in verts {
                    let mut parts = v.split('/');
                    let idx = parts.next().unwrap_or("");
                    match idx.parse::<i64>() {
                        Ok(k) if k > 0 && (k as usize) <= s.vertices => {}
                        Ok(k) if k < 0 && ((-k) as usize) <= s.vertices => {}
                        Ok(k) => bad(
                            n,
                            format!(
                                "face vertex index {k} does not exist (the file has {} vertices)",
                                s.vertices
                            ),
                            &mut s,
                        ),
                        Err(_) => bad(
                            n,
                            format!(
                                "the face vertex at column {} is not one (expected v, v/vt, v//vn or v/vt/vn)",
                                column_of(line, v)
                            ),
                            &mut s,
                        ),
                    }
                    if let Some(nk) = parts.nth(1).filter(|x| !x.is_empty()) {
                        match nk.parse::<i64>() {
                            Ok(k) if k != 0 && (k.unsigned_abs() as usize) <= s.normals => {}
                            _ => bad(
                                n,
                                format!(
                                    "the face normal index at column {} does not exist (the file has {} normals)",
                                    column_of(line, v),
                                    s.normals
                                ),
                                &mut s,
                            ),
                        }
                    }
                }
            }
            _ => {}
        }
    }
    s
}

/// The column (1-based, in characters) where `field`, a slice of `line`, starts.
fn column_of(line: &str, field: &str) -> usize {
    let at = (field.as_ptr() as usize)
        .saturating_sub(line.as_ptr() as usize)
        .min(line.len());
    line[..at].chars().count() + 1
}

/// Loads an OBJ file (a regular file of at most [`MAX_OBJ_BYTES`], or a shipped model's
/// `shipped:` path) into one mesh (all its objects merged), centred and scaled to fit the
/// unit sphere. Polygons are triangulated; normals come from the file when every vertex has
/// one, and are generated (area-weighted) otherwise.
pub fn load_obj(path: &Path) -> Result<Mesh, MeshError> {
    let bytes = crate::files::read(path, MAX_OBJ_BYTES, "OBJ file").map_err(|e| match e.problem {
        crate::files::ReadProblem::Io(reason) => MeshError::Read {
            path: path.to_path_buf(),
            reason,
        },
        other => invalid(path, None, other.to_string()),
    })?;
    parse_obj(&bytes, path)
}

/// Parses OBJ text already in memory (`path` names it in messages); see [`load_obj`].
pub fn parse_obj(bytes: &[u8], path: &Path) -> Result<Mesh, MeshError> {
    if bytes.len() as u64 > MAX_OBJ_BYTES {
        return Err(invalid(
            path,
            None,
            format!("the file is {} bytes; at most {MAX_OBJ_BYTES} are read", bytes.len()),
        ));
    }
    let text = std::str::from_utf8(bytes).map_err(|e| {
        let line = bytes[..e.valid_up_to()].iter().filter(|&&b| b == b'\n').count() + 1;
        invalid(path, Some(line), "the file is not UTF-8 text")
    })?;
    let s = scan(text);
    if s.triangles > MAX_TRIANGLES {
        return Err(invalid(
            path,
            None,
            format!("{} triangles; at most {MAX_TRIANGLES} are allowed", s.triangles),
        ));
    }
    if let Some((line, msg)) = s.first_bad {
        return Err(invalid(path, Some(line), msg));
    }
    let opts = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ignore_points: true,
        ignore_lines: true,
    };
    let (models, _materials) = tobj::load_obj_buf(&mut Cursor::new(text.as_bytes()), &opts, |_| {
        // Materials are not used: lightlab's material comes from the scene.
        Err(tobj::LoadError::OpenFileFailed)
    })
    .map_err(|e| invalid(path, None, format!("not a valid OBJ file: {e}")))?;

    let mut mesh = Mesh::default();
    let mut all_have_normals = true;
    for m in &models {
        let tm = &m.mesh;
        let base = mesh.positions.len() as u32;
        let count = tm.positions.len() / 3;
        for p in tm.positions.chunks_exact(3) {
            mesh.positions.push(DVec3::new(p[0] as f64, p[1] as f64, p[2] as f64));
        }
        if tm.normals.len() == tm.positions.len() {
            for n in tm.normals.chunks_exact(3) {
                mesh.normals.push(DVec3::new(n[0] as f64, n[1] as f64, n[2] as f64));
            }
        } else {
            all_have_normals = false;
            mesh.normals.extend(std::iter::repeat_n(DVec3::ZERO, count));
        }
        for &i in &tm.indices {
            if i as usize >= count {
                return Err(invalid(
                    path,
                    None,
                    format!("face vertex index {} does not exist", i + 1),
                ));
            }
            mesh.indices.push(base + i);
        }
    }
    if mesh.indices.is_empty() {
        return Err(invalid(
            path,
            None,
            "the file has no faces (an empty mesh cannot be lit)",
        ));
    }
    if mesh.positions.iter().any(|p| !p.is_finite()) {
        return Err(invalid(path, None, "a vertex position is not finite"));
    }
    // Fit into the unit sphere.
    let (c, r) = mesh.bounds();
    if !r.is_finite() || r <= 0.0 {
        return Err(invalid(
            path,
            None,
            "every vertex is at the same point (the mesh has no extent)",
        ));
    }
    for p in &mut mesh.positions {
        *p = (*p - c) / r;
    }
    if all_have_normals {
        mesh.normals = mesh
            .normals
            .iter()
            .map(|n| crate::shading::safe_normalize(*n))
            .collect();
    } else {
        mesh.generate_normals();
    }
    Ok(mesh)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(text: &str) -> tempfile::NamedTempFile {
        let mut f = tempfile::Builder::new().suffix(".obj").tempfile().unwrap();
        std::io::Write::write_all(&mut f, text.as_bytes()).unwrap();
        f
    }

    #[test]
    fn quad_without_normals_gets_generated_ones() {
        let f = write("v 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 0\nf 1 2 3 4\n");
        let m = load_obj(f.path()).unwrap();
        assert_eq!(m.triangle_count(), 2);
        for n in &m.normals {
            assert!((*n - DVec3::Z).length() < 1e-12, "{n}");
        }
        let (_, r) = m.bounds();
        assert!((r - 1.0).abs() < 1e-9);
    }

    #[test]
    fn bad_index_names_the_line() {
        let f = write("v 0 0 0\nv 1 0 0\nv 0 1 0\n# comment\nf 1 2 9\n");
        let e = load_obj(f.path()).unwrap_err().to_string();
        assert!(e.contains(":5:") && e.contains("index 9"), "{e}");
    }

    #[test]
    fn empty_and_garbage() {
        let f = write("# nothing\n");
        assert!(load_obj(f.path()).unwrap_err().to_string().contains("no faces"));
        let f = write("v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        assert!(load_obj(f.path()).unwrap_err().to_string().contains(":1:"));
        let f = write("v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3\n");
        assert!(load_obj(f.path()).unwrap_err().to_string().contains("no extent"));
    }
}
