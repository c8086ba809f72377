//! Writing a scene back as the same TOML that [`super::load`] reads, and saving it atomically.

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use glam::DVec3;

use super::{Object, Scene, SceneError};
use crate::shading::LightKind;

/// A float as TOML: Rust's shortest round-trip form, which TOML reads back to the same bits.
fn toml_float(x: f64) -> String {
    let s = format!("{x:?}");
    if s.contains(['.', 'e', 'n', 'i']) {
        s
    } else {
        format!("{s}.0")
    }
}

fn v3(v: DVec3) -> String {
    format!("[{}, {}, {}]", toml_float(v.x), toml_float(v.y), toml_float(v.z))
}

fn quote(s: &str) -> String {
    // TOML basic string: escape backslash, quote and control characters.
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if c.is_control() => {
                let _ = write!(out, "\\u{:04X}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// The scene as scene-file TOML. Every value is written (nothing left to defaults), so the
/// file means the same whatever later versions choose as defaults. An OBJ path is written
/// relative to `dir` (the folder the file will be saved in) when it lies below it.
pub fn to_toml(scene: &Scene, dir: Option<&Path>) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "# lightlab scene (format: docs/scene-files.md)");
    let _ = writeln!(o, "model = {}", quote(scene.model.name()));
    let _ = writeln!(
        o,
        "specular_normalisation = {}",
        quote(scene.specular_normalisation.name())
    );
    let _ = writeln!(o, "shading = {}", quote(scene.shading.name()));
    let _ = writeln!(o, "two_sided = {}", scene.two_sided);
    let _ = writeln!(o, "background = {}", v3(scene.background));
    let c = &scene.camera;
    let _ = writeln!(o, "\n[camera]");
    let _ = writeln!(o, "eye = {}\ntarget = {}\nup = {}", v3(c.eye), v3(c.target), v3(c.up));
    let _ = writeln!(o, "fov_y = {}\nlocal_viewer = {}", toml_float(c.fov_y), c.local_viewer);
    let _ = writeln!(o, "\n[ambient]\ncolor = {}", v3(scene.ambient));
    let m = &scene.material;
    let _ = writeln!(o, "\n[material]");
    if let Some(p) = &scene.material_preset {
        // The numbers below override every value of the preset; it is kept as a label.
        let _ = writeln!(o, "preset = {}", quote(p));
    }
    let _ = writeln!(
        o,
        "ambient = {}\ndiffuse = {}\nspecular = {}",
        v3(m.ambient),
        v3(m.diffuse),
        v3(m.specular)
    );
    let _ = writeln!(
        o,
        "emission = {}\nshininess = {}",
        v3(m.emission),
        toml_float(m.shininess)
    );
    let _ = writeln!(o, "\n[object]");
    match &scene.object {
        Object::Shape { shape, detail } => {
            let _ = writeln!(o, "shape = {}\ndetail = {detail}", quote(shape.name()));
        }
        Object::Obj { path } => {
            let p = relative_to(path, dir);
            let _ = writeln!(o, "obj = {}", quote(&p.to_string_lossy().replace('\\', "/")));
        }
    }
    for l in &scene.lights {
        let _ = writeln!(o, "\n[[light]]\ntype = {}", quote(l.kind.name()));
        let _ = writeln!(o, "space = {}", quote(l.space.name()));
        if !l.enabled {
            let _ = writeln!(o, "enabled = false");
        }
        if l.diffuse == l.specular {
            let _ = writeln!(o, "color = {}", v3(l.diffuse));
        } else {
            let _ = writeln!(o, "diffuse = {}\nspecular = {}", v3(l.diffuse), v3(l.specular));
        }
        if l.ambient != DVec3::ZERO {
            let _ = writeln!(o, "ambient = {}", v3(l.ambient));
        }
        match l.kind {
            LightKind::Directional { direction } => {
                let _ = writeln!(o, "direction = {}", v3(direction));
            }
            LightKind::Point { position, attenuation } => {
                let _ = writeln!(o, "position = {}", v3(position));
                let a = attenuation.0;
                let _ = writeln!(
                    o,
                    "attenuation = [{}, {}, {}]",
                    toml_float(a[0]),
                    toml_float(a[1]),
                    toml_float(a[2])
                );
            }
            LightKind::Spot {
                position,
                direction,
                cutoff,
                exponent,
                attenuation,
            } => {
                let _ = writeln!(o, "position = {}\ndirection = {}", v3(position), v3(direction));
                let _ = writeln!(
                    o,
                    "cutoff = {}\nexponent = {}",
                    toml_float(cutoff),
                    toml_float(exponent)
                );
                let a = attenuation.0;
                let _ = writeln!(
                    o,
                    "attenuation = [{}, {}, {}]",
                    toml_float(a[0]),
                    toml_float(a[1]),
                    toml_float(a[2])
                );
            }
        }
    }
    o
}

fn relative_to(path: &Path, dir: Option<&Path>) -> PathBuf {
    let abs = |p: &Path| std::fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf());
    if let Some(dir) = dir {
        let (p, d) = (abs(path), abs(dir));
        if let Ok(rel) = p.strip_prefix(&d) {
            return rel.to_path_buf();
        }
        // One level up is common (assets/scenes → assets/models).
        if let Some(parent) = d.parent()
            && let Ok(rel) = p.strip_prefix(parent)
        {
            return Path::new("..").join(rel);
        }
        return p;
    }
    path.to_path_buf()
}

/// Writes `scene` to `path` atomically: the TOML goes to a temporary file in the same folder,
/// is flushed to disk, and then renamed over `path`. On any failure `path` is untouched.
pub fn save_atomic(scene: &Scene, path: &Path) -> Result<(), SceneError> {
    let err = |reason| SceneError::Write {
        path: path.to_path_buf(),
        reason,
    };
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let text = to_toml(scene, Some(&dir));
    let mut tmp = crate::files::new_file_builder(".toml").tempfile_in(&dir).map_err(err)?;
    tmp.write_all(text.as_bytes()).map_err(err)?;
    tmp.as_file().sync_all().map_err(err)?;
    tmp.persist(path).map_err(|e| err(e.error))?;
    Ok(())
}
