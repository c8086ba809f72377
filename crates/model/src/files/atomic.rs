//! Where an output file may go, and replacing it atomically.
//!
//! The rules for a destination path (`-o`, `--diff`, a file of a handout folder):
//! - a path that does not exist yet is created;
//! - an existing regular file is replaced, keeping its permissions, if the user may write it
//!   (it is opened for writing, without truncating, to find out) and it is not marked
//!   read-only (no write permission for anyone);
//! - a symbolic link is followed, and its target is replaced, in the target's own folder, so
//!   that the link stays a link; a link to a missing file is refused;
//! - anything else that exists (a folder, a FIFO, a device, a socket) is refused;
//! - a file that is one of the command's own inputs (the same file, by identity, whatever
//!   name reaches it) is refused ([`refuse_inputs`]).
//!
//! Temporary files and folders are named `.lightlab-…` and listed in [`temporary`] while they
//! exist, so that a program stopped by a signal can remove them.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use crate::text;

/// Why an output file could not be written.
#[derive(Debug, thiserror::Error)]
pub enum WriteError {
    /// Writing failed (no room, no such folder, ...); the destination is as it was.
    #[error(
        "{}: cannot write the file: {}",
        crate::text::path(path),
        crate::text::escape(message)
    )]
    Write {
        /// The output path as given.
        path: std::path::PathBuf,
        /// What went wrong.
        message: String,
    },
    /// The destination may not be replaced (a folder, a device, a read-only file, one of the
    /// command's inputs); nothing was written.
    #[error("{}: {}", crate::text::path(path), crate::text::escape(reason))]
    Refused {
        /// The output path as given.
        path: std::path::PathBuf,
        /// Which rule refuses it.
        reason: String,
    },
}

/// A temporary-file builder for atomic saves: hidden name in the target folder, and (on Unix)
/// the ordinary `rw-r--r--` mode rather than tempfile's private `rw-------`, so a saved
/// image or scene can be shared like any other file.
pub fn new_file_builder(suffix: &str) -> tempfile::Builder<'_, '_> {
    let mut b = tempfile::Builder::new();
    b.prefix(".lightlab-").suffix(suffix);
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        b.permissions(std::fs::Permissions::from_mode(0o644));
    }
    b
}

/// Why a destination is refused, or a write failed, for `path`.
fn refused(path: &Path, reason: impl Into<String>) -> WriteError {
    WriteError::Refused {
        path: path.to_path_buf(),
        reason: reason.into(),
    }
}

/// What kind of thing `meta` describes, in words, for a refusal.
fn kind_of(meta: &std::fs::Metadata) -> &'static str {
    let t = meta.file_type();
    if t.is_dir() {
        return "a folder";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if t.is_char_device() || t.is_block_device() {
            return "a device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    "not a regular file"
}

/// The file that writing to `path` replaces or creates, after the rules of this module: `path`
/// itself, or the target of the symbolic link `path` is. Refuses what may not be written.
pub fn destination(path: &Path) -> Result<PathBuf, WriteError> {
    let link = match std::fs::symlink_metadata(path) {
        Ok(m) => m,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(path.to_path_buf()),
        Err(e) => return Err(refused(path, e.to_string())),
    };
    let target = if link.file_type().is_symlink() {
        match std::fs::canonicalize(path) {
            Ok(t) => t,
            Err(_) => return Err(refused(path, "is a symbolic link to a file that does not exist")),
        }
    } else {
        path.to_path_buf()
    };
    let meta = std::fs::metadata(&target).map_err(|e| refused(path, e.to_string()))?;
    if !meta.is_file() {
        return Err(refused(
            path,
            format!("exists and is {}; only a regular file is replaced", kind_of(&meta)),
        ));
    }
    if meta.permissions().readonly() {
        return Err(refused(path, "is read-only; it is left as it is"));
    }
    // Whether this user may write it: open it for writing (no truncation, no creation).
    if let Err(e) = std::fs::OpenOptions::new().write(true).open(&target) {
        return Err(refused(path, format!("may not be written ({e}); it is left as it is")));
    }
    Ok(target)
}

/// Refuses `output` when it is the same file as one of `inputs` (by identity: the same device
/// and file, through any name, link or relative path). Inputs that do not exist are skipped.
pub fn refuse_inputs<P: AsRef<Path>>(output: &Path, inputs: &[P]) -> Result<(), WriteError> {
    for input in inputs {
        let input = input.as_ref();
        if same_file::is_same_file(output, input).unwrap_or(false) {
            return Err(refused(
                output,
                format!(
                    "is one of this command's inputs ({}); choose another output",
                    text::path(input)
                ),
            ));
        }
    }
    Ok(())
}

/// Runs `write` on a temporary file in the folder of `path`'s [`destination`], then syncs it and
/// renames it over that file, keeping the permissions of a file it replaces. On any failure the
/// temporary file is removed and the destination is left as it was. `suffix` ends the
/// temporary file's name (`.png`).
pub fn write_atomically(
    path: &Path,
    suffix: &str,
    write: impl FnOnce(&mut BufWriter<&mut File>) -> Result<(), String>,
) -> Result<(), WriteError> {
    let target = destination(path)?;
    let err = |m: String| WriteError::Write {
        path: path.to_path_buf(),
        message: m,
    };
    let dir = match target.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let mut tmp = new_file_builder(suffix)
        .tempfile_in(&dir)
        .map_err(|e| err(e.to_string()))?;
    let _listed = temporary::Listed::new(tmp.path());
    {
        let mut out = BufWriter::new(tmp.as_file_mut());
        write(&mut out).map_err(err)?;
        out.flush().map_err(|e| err(e.to_string()))?;
    }
    if let Ok(meta) = std::fs::metadata(&target) {
        std::fs::set_permissions(tmp.path(), meta.permissions()).map_err(|e| err(e.to_string()))?;
    }
    tmp.as_file().sync_all().map_err(|e| err(e.to_string()))?;
    tmp.persist(&target).map_err(|e| err(e.error.to_string()))?;
    Ok(())
}

/// Moves the finished file `staged` to `path` after the rules of [`destination`]: renamed when
/// `path` is a plain name in the same folder, copied atomically into the target's folder when
/// `path` is a symbolic link.
pub fn install(staged: &Path, path: &Path) -> Result<(), WriteError> {
    let target = destination(path)?;
    if target == path {
        if let Ok(meta) = std::fs::metadata(&target) {
            std::fs::set_permissions(staged, meta.permissions()).map_err(|e| refused(path, e.to_string()))?;
        }
        return std::fs::rename(staged, &target).map_err(|e| WriteError::Write {
            path: path.to_path_buf(),
            message: e.to_string(),
        });
    }
    let suffix = path
        .extension()
        .map(|e| format!(".{}", e.to_string_lossy()))
        .unwrap_or_default();
    write_atomically(path, &suffix, |out| {
        let mut from = File::open(staged).map_err(|e| e.to_string())?;
        std::io::copy(&mut from, out).map(|_| ()).map_err(|e| e.to_string())
    })
}

/// The temporary files and folders that exist now, for removal when the program is stopped
/// by a signal ([`remove_all`](temporary::remove_all)).
pub mod temporary {
    use std::path::{Path, PathBuf};
    use std::sync::Mutex;

    static LISTED: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

    /// A path on the list while this value lives.
    pub struct Listed(PathBuf);

    impl Listed {
        /// Puts `path` on the list.
        pub fn new(path: &Path) -> Listed {
            if let Ok(mut l) = LISTED.lock() {
                l.push(path.to_path_buf());
            }
            crate::files::test_hold::point(crate::files::test_hold::TEMPORARY_LISTED);
            Listed(path.to_path_buf())
        }
    }

    impl Drop for Listed {
        fn drop(&mut self) {
            if let Ok(mut l) = LISTED.lock()
                && let Some(i) = l.iter().rposition(|p| *p == self.0)
            {
                l.swap_remove(i);
            }
        }
    }

    /// Removes every listed file and folder (with what a folder holds) and empties the list.
    /// For a signal handler's thread, just before the program exits.
    pub fn remove_all() {
        let paths = match LISTED.lock() {
            Ok(mut l) => std::mem::take(&mut *l),
            Err(_) => return,
        };
        for p in paths {
            match std::fs::symlink_metadata(&p) {
                Ok(m) if m.is_dir() => {
                    let _ = std::fs::remove_dir_all(&p);
                }
                Ok(_) => {
                    let _ = std::fs::remove_file(&p);
                }
                Err(_) => {}
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write_text(path: &Path, text: &str) -> Result<(), WriteError> {
        write_atomically(path, ".txt", |out| {
            out.write_all(text.as_bytes()).map_err(|e| e.to_string())
        })
    }

    #[test]
    fn a_new_file_and_a_writable_file_are_written() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.txt");
        write_text(&p, "one").unwrap();
        write_text(&p, "two").unwrap();
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "two");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    #[test]
    fn a_folder_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let e = write_text(dir.path(), "x").unwrap_err().to_string();
        assert!(e.contains("is a folder"), "{e}");
    }

    #[test]
    fn the_same_file_by_another_name_is_an_input() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.toml");
        std::fs::write(&p, "x").unwrap();
        let other = dir.path().join(".").join("a.toml");
        let e = refuse_inputs(&other, &[&p]).unwrap_err().to_string();
        assert!(e.contains("inputs"), "{e}");
        refuse_inputs(&dir.path().join("b.png"), &[&p]).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn a_symlink_keeps_pointing_at_its_replaced_target_with_its_mode() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let sub = dir.path().join("sub");
        std::fs::create_dir(&sub).unwrap();
        let target = sub.join("t.txt");
        std::fs::write(&target, "old").unwrap();
        std::fs::set_permissions(&target, std::fs::Permissions::from_mode(0o600)).unwrap();
        let link = dir.path().join("link.txt");
        std::os::unix::fs::symlink(&target, &link).unwrap();
        write_text(&link, "new").unwrap();
        assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
        assert_eq!(std::fs::read_to_string(&target).unwrap(), "new");
        let mode = std::fs::metadata(&target).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, 0o600);
    }

    #[cfg(unix)]
    #[test]
    fn a_read_only_file_is_refused_and_kept() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("ro.txt");
        std::fs::write(&p, "keep").unwrap();
        std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o444)).unwrap();
        let e = write_text(&p, "x").unwrap_err().to_string();
        assert!(e.contains("read-only"), "{e}");
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "keep");
    }
}
