//! A lesson's fingerprint: which version of a teacher's lesson a student pack was made from, and
//! so which version a submission was made against.
//!
//! The fingerprint is SHA-256 over the lesson's files in a defined order, written
//! `sha256:` and 64 lower-case hex digits:
//!
//! 1. the line `lightlab-lesson-fingerprint/1`;
//! 2. `lesson.toml`, then for each step in order its scene file, its text file, its exercise's
//!    target scene and the OBJ files its scenes name, each file once (the first time it is
//!    named);
//! 3. for each file: its place in the lesson folder written with `/` (the file name for a file
//!    outside it), a NUL byte, its length in bytes as 8 bytes little-endian, then its bytes,
//!    with every CR LF read as LF (so a checkout that turned line ends into CR LF gives the same
//!    fingerprint).
//!
//! Any change to any of those files (a target's value, a step's text, the pass rule) changes
//! the fingerprint; copying the folder elsewhere does not.

use std::path::{Path, PathBuf};

use sha2::{Digest, Sha256};

use super::Lesson;
use lightlab_model::files;
use lightlab_model::scene::{Object, Scene};

/// What a fingerprint starts with.
pub const PREFIX: &str = "sha256:";
/// The most bytes read of a scene or text file of the lesson (as a scene file is loaded).
const TEXT_LIMIT: u64 = 4 * 1024 * 1024;
/// The most bytes read of an OBJ file the lesson names (as an OBJ file is loaded: the mesh
/// module's limit, which this layer does not reach).
const OBJ_LIMIT: u64 = 256 * 1024 * 1024;
/// The first line hashed, naming this way of hashing.
const VERSION_LINE: &[u8] = b"lightlab-lesson-fingerprint/1\n";

/// Whether `s` is written as a fingerprint is: [`PREFIX`] then 64 lower-case hex digits.
pub fn is_well_formed(s: &str) -> bool {
    s.strip_prefix(PREFIX)
        .is_some_and(|h| h.len() == 64 && h.bytes().all(|b| matches!(b, b'0'..=b'9' | b'a'..=b'f')))
}

/// The short form shown to people: the first 12 hex digits (`sha256:3f1a…` → `3f1a09c2b7de`).
pub fn short(fingerprint: &str) -> String {
    fingerprint
        .strip_prefix(PREFIX)
        .unwrap_or(fingerprint)
        .chars()
        .take(12)
        .collect()
}

/// The files of `lesson` in fingerprint order (see the module's head), each once.
pub fn files_in_order(lesson: &Lesson) -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = vec![lesson.file.clone()];
    let mut push = |p: &Path| {
        if !out.iter().any(|q| q == p) {
            out.push(p.to_path_buf());
        }
    };
    let obj = |s: &Scene| match &s.object {
        Object::Obj { path } => Some(path.clone()),
        Object::Shape { .. } => None,
    };
    for s in &lesson.steps {
        push(&s.scene_path);
        push(&s.text_path);
        if let Some(ex) = &s.exercise {
            push(&ex.target_path);
            if let Some(o) = ex.target_scene().and_then(obj) {
                push(&o);
            }
        }
        if let Some(o) = obj(&s.scene) {
            push(&o);
        }
    }
    out
}

/// The place of `file` in the lesson folder `dir` written with `/`; its file name when it lies
/// elsewhere.
fn place(file: &Path, dir: &Path) -> String {
    let (f, d) = (files::identity(file), files::identity(dir));
    let s = |p: &Path| p.to_string_lossy().replace('\\', "/");
    let (f, d) = (s(&f), s(&d));
    match f
        .strip_prefix(d.trim_end_matches('/'))
        .and_then(|r| r.strip_prefix('/'))
    {
        Some(rel) => rel.to_string(),
        None => Path::new(&f)
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or(f),
    }
}

/// `bytes` with every CR LF as LF.
fn lf(bytes: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'\r' && bytes.get(i + 1) == Some(&b'\n') {
            i += 1;
            continue;
        }
        out.push(bytes[i]);
        i += 1;
    }
    out
}

/// The fingerprint of the teacher's lesson `lesson` (see the module's head), reading each of
/// its files again with the limit it was loaded with; the error names a file that can no
/// longer be read.
pub fn of(lesson: &Lesson) -> Result<String, files::ReadError> {
    let mut h = Sha256::new();
    h.update(VERSION_LINE);
    for f in files_in_order(lesson) {
        let limit = if f.extension().is_some_and(|e| e.eq_ignore_ascii_case("obj")) {
            OBJ_LIMIT
        } else {
            TEXT_LIMIT
        };
        let bytes = lf(&files::read(&f, limit, "lesson file")?);
        h.update(place(&f, &lesson.dir).as_bytes());
        h.update([0u8]);
        h.update((bytes.len() as u64).to_le_bytes());
        h.update(&bytes);
    }
    let digest = h.finalize();
    let mut out = String::from(PREFIX);
    for b in digest {
        out.push_str(&format!("{b:02x}"));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_ends_are_read_as_lf_and_the_form_is_checked() {
        assert_eq!(lf(b"a\r\nb\rc\r\n"), b"a\nb\rc\n");
        assert!(is_well_formed(&format!("sha256:{}", "0a".repeat(32))));
        assert!(!is_well_formed(&format!("sha256:{}", "0A".repeat(32))));
        assert!(!is_well_formed("sha256:00"));
        assert!(!is_well_formed(&"0a".repeat(32)));
        assert_eq!(short(&format!("sha256:{}", "ab".repeat(32))), "abababababab");
    }
}
