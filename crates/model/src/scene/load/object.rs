//! The `[object]` table: a built-in shape and its detail, or an OBJ file (confined to a root).

use std::path::{Path, PathBuf};

use toml::Spanned;

use super::raw::RawObject;
use crate::files::{self, Root};
use crate::scene::diagnostics::Diagnostics;
use crate::scene::{Object, Shape};

impl Diagnostics<'_> {
    pub(super) fn object(&mut self, raw: Option<&Spanned<RawObject>>, base_dir: Option<&Path>, root: &Root) -> Object {
        let Some(raw) = raw else { return Object::default() };
        let r = raw.get_ref();
        if let Some(p) = &r.obj {
            if let Some(s) = &r.shape {
                self.push(
                    s.span(),
                    "object.shape",
                    "give either `shape` or `obj`, not both".into(),
                );
            }
            if let Some(d) = &r.detail {
                self.push(
                    d.span(),
                    "object.detail",
                    "`detail` applies to built-in shapes, not to `obj` files".into(),
                );
            }
            let path = match files::resolve(root, base_dir, p.get_ref()) {
                Ok(path) => path,
                Err(why) => {
                    self.push(
                        p.span(),
                        "object.obj",
                        format!("OBJ file {} {why}", files::shown(Path::new(p.get_ref()))),
                    );
                    return Object::Obj {
                        path: PathBuf::from(p.get_ref()),
                    };
                }
            };
            if !files::is_file(&path) {
                self.push(
                    p.span(),
                    "object.obj",
                    format!("OBJ file {} does not exist or is not a file", files::shown(&path)),
                );
            }
            return Object::Obj { path };
        }
        let names: Vec<(&str, Shape)> = Shape::ALL.iter().map(|s| (s.name(), *s)).collect();
        let shape = match &r.shape {
            Some(s) => self.choice(s, "object.shape", &names).unwrap_or(Shape::Sphere),
            None => Shape::Sphere,
        };
        let (lo, hi) = shape.detail_range();
        let detail = match &r.detail {
            Some(d) => {
                let v = *d.get_ref();
                if v < lo as i64 || v > hi as i64 {
                    self.push(
                        d.span(),
                        "object.detail",
                        format!("{v} is out of range; allowed for a {}: {lo} to {hi}", shape.name()),
                    );
                    shape.default_detail()
                } else {
                    v as u32
                }
            }
            None => shape.default_detail(),
        };
        Object::Shape { shape, detail }
    }
}
