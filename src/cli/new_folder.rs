//! A new folder written whole (`lessons copy`, `lessons pack`): staged beside it, then renamed
//! into place.

use std::path::{Path, PathBuf};

use anyhow::Context;
use lightlab::files;

/// Writes a new folder `dir` (missing, or empty) whole: `fill` writes its files into a hidden
/// staging folder beside it, which is then renamed into place, so that a failure leaves
/// nothing half-written. Returns what `fill` returns.
pub fn write_folder<T>(dir: &Path, fill: impl FnOnce(&Path) -> anyhow::Result<T>) -> anyhow::Result<T> {
    let exists = match std::fs::symlink_metadata(dir) {
        Ok(m) if m.is_dir() => {
            let mut entries = std::fs::read_dir(dir).with_context(|| format!("{}: cannot read", files::shown(dir)))?;
            if entries.next().is_some() {
                anyhow::bail!(
                    "{}: the folder exists and is not empty; give a new or empty folder",
                    files::shown(dir)
                );
            }
            true
        }
        Ok(_) => anyhow::bail!("{}: exists and is not a folder", files::shown(dir)),
        Err(_) => false,
    };
    let parent = match dir.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    std::fs::create_dir_all(&parent).with_context(|| format!("{}: cannot create the folder", files::shown(&parent)))?;
    let staging = tempfile::Builder::new()
        .prefix(".lightlab-lesson-")
        .tempdir_in(&parent)
        .with_context(|| format!("{}: cannot write there", files::shown(&parent)))?;
    let value = fill(staging.path())?;
    if exists {
        std::fs::remove_dir(dir).with_context(|| format!("{}: cannot replace the empty folder", files::shown(dir)))?;
    }
    let staged = staging.keep();
    if let Err(e) = std::fs::rename(&staged, dir) {
        let _ = std::fs::remove_dir_all(&staged);
        return Err(e).with_context(|| format!("{}: cannot move the lesson into place", files::shown(dir)));
    }
    Ok(value)
}
