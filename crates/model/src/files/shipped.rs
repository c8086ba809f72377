//! The content shipped with lightlab, compiled into the binary: the lessons
//! (`assets/lessons`), the scenes (`assets/scenes`) and the OBJ models (`assets/models`).
//!
//! A shipped file has a path of its own, `shipped:` followed by its place in the tree
//! (`shipped:lessons/illumination/lesson.toml`, `shipped:models/knot.obj`). Such a path goes
//! wherever a path on disk goes ([`super::read`], [`super::resolve`], a scene's `obj`), so a
//! shipped lesson loads, renders and grades exactly as its folder on disk does; the binary
//! needs no source tree.

use std::path::{Component, Path, PathBuf};

use include_dir::{Dir, DirEntry, include_dir};

/// The start of every shipped path.
pub const SHIPPED_PREFIX: &str = "shipped:";

/// The shipped tree: the lessons, scenes and models folders of `assets` (`LIGHTLAB_ASSETS`, set
/// by `build.rs` at compile time).
static LESSONS: Dir<'static> = include_dir!("$LIGHTLAB_ASSETS/lessons");
static SCENES: Dir<'static> = include_dir!("$LIGHTLAB_ASSETS/scenes");
static MODELS: Dir<'static> = include_dir!("$LIGHTLAB_ASSETS/models");

/// The top-level shipped folders, by name.
const TOP: [(&str, &Dir<'static>); 3] = [("lessons", &LESSONS), ("scenes", &SCENES), ("models", &MODELS)];

/// Whether `path` is a `shipped:` path.
pub fn is_shipped(path: &Path) -> bool {
    path.to_str().is_some_and(|s| s.starts_with(SHIPPED_PREFIX))
}

/// The shipped path of `rel`, a place in the tree written with `/` (`"models/knot.obj"`).
pub fn path(rel: &str) -> PathBuf {
    PathBuf::from(format!("{SHIPPED_PREFIX}{rel}"))
}

/// The parts of the place in the tree that `path` names, with `.` and `..` applied (`None`
/// when `..` would leave the tree, or `path` is not a shipped path).
fn parts(path: &Path) -> Option<Vec<String>> {
    let s = path.to_str()?.strip_prefix(SHIPPED_PREFIX)?;
    let mut out: Vec<String> = Vec::new();
    for c in Path::new(&s.replace('\\', "/")).components() {
        match c {
            Component::Normal(n) => out.push(n.to_str()?.to_string()),
            Component::CurDir | Component::RootDir => {}
            Component::ParentDir => {
                out.pop()?;
            }
            Component::Prefix(_) => return None,
        }
    }
    Some(out)
}

/// `path` with `.` and `..` applied and `/` between its parts (`shipped:scenes/../models/knot.obj`
/// → `shipped:models/knot.obj`); `None` when it leaves the tree.
pub fn normalise(path: &Path) -> Option<PathBuf> {
    parts(path).map(|p| self::path(&p.join("/")))
}

/// Whether the normalised shipped path `path` lies inside the normalised shipped folder `root`.
pub fn lies_in(path: &Path, root: &Path) -> bool {
    match (parts(path), parts(root)) {
        (Some(p), Some(r)) => p.len() > r.len() && p.starts_with(&r),
        _ => false,
    }
}

/// The shipped entry at `path`; the top of the tree itself is not an entry.
fn entry(path: &Path) -> Option<Entry> {
    let p = parts(path)?;
    let (top, rest) = p.split_first()?;
    let dir = TOP.iter().find(|(n, _)| n == top).map(|(_, d)| *d)?;
    if rest.is_empty() {
        return Some(Entry::Dir(dir));
    }
    match dir.get_entry(rest.join("/"))? {
        DirEntry::Dir(d) => Some(Entry::Dir(d)),
        DirEntry::File(f) => Some(Entry::File(f.contents())),
    }
}

enum Entry {
    Dir(&'static Dir<'static>),
    File(&'static [u8]),
}

/// The content of the shipped file at `path`, if there is one.
pub fn file(path: &Path) -> Option<&'static [u8]> {
    match entry(path)? {
        Entry::File(b) => Some(b),
        Entry::Dir(_) => None,
    }
}

/// Whether `path` is a shipped folder (`shipped:` itself included).
pub fn is_dir(path: &Path) -> bool {
    if parts(path).is_some_and(|p| p.is_empty()) {
        return true;
    }
    matches!(entry(path), Some(Entry::Dir(_)))
}

/// The entries of the shipped folder `path`, as shipped paths sorted by name (empty when it is
/// not a folder).
pub fn list(path: &Path) -> Vec<PathBuf> {
    let Some(base) = normalise(path) else { return Vec::new() };
    let base = base.to_string_lossy().trim_end_matches('/').to_string();
    let sep = if base == SHIPPED_PREFIX { "" } else { "/" };
    let mut names: Vec<String> = match entry(path) {
        Some(Entry::Dir(d)) => d
            .entries()
            .iter()
            .filter_map(|e| e.path().file_name().and_then(|n| n.to_str()).map(str::to_string))
            .collect(),
        None if parts(path).is_some_and(|p| p.is_empty()) => TOP.iter().map(|(n, _)| n.to_string()).collect(),
        _ => Vec::new(),
    };
    names.sort();
    names
        .into_iter()
        .map(|n| PathBuf::from(format!("{base}{sep}{n}")))
        .collect()
}

/// Every shipped file under the folder `path`, as (place relative to `path` written with `/`,
/// content), sorted by place.
pub fn files_under(path: &Path) -> Vec<(String, &'static [u8])> {
    fn walk(d: &'static Dir<'static>, strip: &Path, out: &mut Vec<(String, &'static [u8])>) {
        for e in d.entries() {
            match e {
                DirEntry::Dir(sub) => walk(sub, strip, out),
                DirEntry::File(f) => {
                    let rel = f.path().strip_prefix(strip).unwrap_or(f.path());
                    let rel: Vec<String> = rel
                        .components()
                        .filter_map(|c| c.as_os_str().to_str().map(str::to_string))
                        .collect();
                    out.push((rel.join("/"), f.contents()));
                }
            }
        }
    }
    let mut out = Vec::new();
    if let Some(Entry::Dir(d)) = entry(path) {
        walk(d, d.path(), &mut out);
    }
    out.sort();
    out
}
