//! The submissions a class is graded from: files as named, and the `.toml` files of folders.

use std::path::{Path, PathBuf};

use lightlab_model::files::shown;

use super::error::ClassError;
use super::{MAX_FOLDER_ENTRIES, MAX_SUBMISSIONS};

/// The submissions that `args` names: files as given, and the `.toml` files of each folder
/// (hidden files and folders left out), sorted by name within their folder; refused past
/// [`MAX_SUBMISSIONS`] or a folder of more than [`MAX_FOLDER_ENTRIES`] entries. `empty` is
/// called, in order, with each folder that holds no `.toml` file.
pub fn collect(args: &[PathBuf], mut empty: impl FnMut(&Path)) -> Result<Vec<PathBuf>, ClassError> {
    let mut out = Vec::new();
    for a in args {
        if !a.is_dir() {
            out.push(a.clone());
            if out.len() > MAX_SUBMISSIONS {
                return Err(ClassError::TooManySubmissions);
            }
            continue;
        }
        let mut found = Vec::new();
        let entries = std::fs::read_dir(a).map_err(|e| ClassError::read_folder(a, e))?;
        for (seen, e) in entries.enumerate() {
            if seen >= MAX_FOLDER_ENTRIES {
                return Err(ClassError::TooManyEntries { folder: shown(a) });
            }
            let Ok(e) = e else { continue };
            let name = e.file_name();
            let name = name.to_string_lossy();
            if name.starts_with('.') || !name.to_ascii_lowercase().ends_with(".toml") {
                continue;
            }
            if e.file_type().is_ok_and(|t| t.is_dir()) {
                continue;
            }
            found.push(e.path());
            if out.len() + found.len() > MAX_SUBMISSIONS {
                return Err(ClassError::TooManySubmissions);
            }
        }
        if found.is_empty() {
            empty(a);
        }
        found.sort();
        out.extend(found);
    }
    Ok(out)
}
