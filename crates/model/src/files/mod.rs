//! Reading the files other people wrote: scene files, OBJ models, lessons and their texts,
//! points files and PNG images. Every such read goes through this module:
//!
//! - [`read_bounded`] reads regular files only (the opened handle is checked, not the path)
//!   and stops at a byte limit whatever size the file reports;
//! - [`read`] does the same, and also reads the content compiled into lightlab
//!   ([`shipped`]) under its `shipped:` paths;
//! - [`write_atomically`] writes an output through a temporary file renamed over it, after
//!   the rules of [`destination`] ([`atomic`]);
//! - [`resolve`] turns a path written inside a file into the file it names, and keeps a
//!   lesson's files inside the lesson's folder ([`Root`]).

pub mod atomic;
pub mod shipped;
pub mod test_hold;

use std::borrow::Cow;
use std::fmt;
use std::fs::File;
use std::io::Read;
use std::path::{Path, PathBuf};

pub use atomic::{WriteError, destination, install, new_file_builder, refuse_inputs, write_atomically};
pub use shipped::{SHIPPED_PREFIX, is_shipped};

/// Longest path quoted in a message, characters; a longer one is cut in the middle.
pub const SHOWN_PATH_CHARS: usize = 160;

/// `path` as a message shows it: control characters escaped (`\n`, `\u{1b}`), and cut in the
/// middle to at most [`SHOWN_PATH_CHARS`] characters (`…` marks the cut).
pub fn shown(path: &Path) -> String {
    let s = path.to_string_lossy();
    let mut chars: Vec<String> = s
        .chars()
        .map(|c| {
            if c.is_control() {
                c.escape_default().to_string()
            } else {
                c.to_string()
            }
        })
        .collect();
    if chars.len() > SHOWN_PATH_CHARS {
        let tail_len = (SHOWN_PATH_CHARS - 1) / 2;
        let tail = chars.split_off(chars.len() - tail_len);
        chars.truncate(SHOWN_PATH_CHARS - 1 - tail_len);
        chars.push("…".into());
        chars.extend(tail);
    }
    chars.concat()
}

/// Why a file was not read.
#[derive(Debug)]
pub enum ReadProblem {
    /// The file could not be opened or read.
    Io(std::io::Error),
    /// The path names something other than a regular file (a FIFO, a device, a folder, a
    /// socket); the word says which.
    NotRegular(&'static str),
    /// The file holds more than `limit` bytes (`size` is what it reports, where it reports
    /// more than the limit).
    TooLarge {
        /// The most bytes read, bytes.
        limit: u64,
        /// The size the file reports, bytes, when it is over the limit.
        size: Option<u64>,
    },
}

/// A file that was not read: which, what it was read as, and why.
#[derive(Debug, thiserror::Error)]
#[error("{}: cannot read the {what}: {problem}", shown(path))]
pub struct ReadError {
    /// The file.
    pub path: PathBuf,
    /// What the file was read as ("scene file", "OBJ file", ...).
    pub what: &'static str,
    /// Why not.
    pub problem: ReadProblem,
}

impl fmt::Display for ReadProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReadProblem::Io(e) => write!(f, "{e}"),
            ReadProblem::NotRegular(kind) => write!(f, "it is {kind}, not a regular file; only regular files are read"),
            ReadProblem::TooLarge {
                limit,
                size: Some(size),
            } => {
                write!(f, "the file is {size} bytes; at most {limit} bytes are read")
            }
            ReadProblem::TooLarge { limit, size: None } => {
                write!(
                    f,
                    "the file holds more than {limit} bytes; at most {limit} bytes are read"
                )
            }
        }
    }
}

/// What a file type is called in messages.
fn kind_name(t: std::fs::FileType) -> &'static str {
    if t.is_dir() {
        return "a folder";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if t.is_socket() {
            return "a socket";
        }
        if t.is_block_device() || t.is_char_device() {
            return "a device";
        }
    }
    "not a regular file"
}

/// Opens `path` for reading without waiting: on unix with `O_NONBLOCK`, so that opening a
/// FIFO with no writer returns at once (regular files ignore the flag).
fn open(path: &Path) -> std::io::Result<File> {
    let mut o = std::fs::OpenOptions::new();
    o.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        o.custom_flags(libc::O_NONBLOCK);
    }
    o.open(path)
}

/// Reads the regular file at `path`, at most `limit` bytes of it. `what` names the kind of
/// file in messages ("scene file").
///
/// The type is checked on the opened handle, so nothing can change between the check and the
/// read: FIFOs, devices, folders and sockets are refused. The read stops after `limit` bytes
/// and a probe of 8 more, whatever the file reports as its size (`/proc` files report 0), and
/// more than `limit` bytes is an error.
pub fn read_bounded(path: &Path, limit: u64, what: &'static str) -> Result<Vec<u8>, ReadError> {
    let err = |problem| ReadError {
        path: path.to_path_buf(),
        what,
        problem,
    };
    let file = open(path).map_err(|e| err(ReadProblem::Io(e)))?;
    let meta = file.metadata().map_err(|e| err(ReadProblem::Io(e)))?;
    if !meta.file_type().is_file() {
        return Err(err(ReadProblem::NotRegular(kind_name(meta.file_type()))));
    }
    if meta.len() > limit {
        return Err(err(ReadProblem::TooLarge {
            limit,
            size: Some(meta.len()),
        }));
    }
    let mut file = file;
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    (&mut file)
        .take(limit)
        .read_to_end(&mut bytes)
        .map_err(|e| err(ReadProblem::Io(e)))?;
    if bytes.len() as u64 == limit {
        // Is there more? An 8-byte probe (files such as /proc/self/pagemap only give whole
        // 8-byte records).
        let mut probe = [0u8; 8];
        let more = loop {
            match file.read(&mut probe) {
                Ok(n) => break n > 0,
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                Err(e) => return Err(err(ReadProblem::Io(e))),
            }
        };
        if more {
            return Err(err(ReadProblem::TooLarge { limit, size: None }));
        }
    }
    Ok(bytes)
}

/// Reads the file at `path` as [`read_bounded`] does, or, for a `shipped:` path, the file
/// compiled into lightlab (the same limit holds).
pub fn read(path: &Path, limit: u64, what: &'static str) -> Result<Cow<'static, [u8]>, ReadError> {
    if is_shipped(path) {
        let err = |problem| ReadError {
            path: path.to_path_buf(),
            what,
            problem,
        };
        let bytes = shipped::file(path).ok_or_else(|| {
            err(ReadProblem::Io(std::io::Error::new(
                std::io::ErrorKind::NotFound,
                "no such file among the shipped files",
            )))
        })?;
        if bytes.len() as u64 > limit {
            return Err(err(ReadProblem::TooLarge {
                limit,
                size: Some(bytes.len() as u64),
            }));
        }
        return Ok(Cow::Borrowed(bytes));
    }
    read_bounded(path, limit, what).map(Cow::Owned)
}

/// Whether `path` names a regular file (on disk, or among the shipped files).
pub fn is_file(path: &Path) -> bool {
    if is_shipped(path) {
        shipped::file(path).is_some()
    } else {
        path.is_file()
    }
}

/// Whether `path` names a folder (on disk, or among the shipped files).
pub fn is_dir(path: &Path) -> bool {
    if is_shipped(path) {
        shipped::is_dir(path)
    } else {
        path.is_dir()
    }
}

/// Which files a file may name.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Root {
    /// Any file: the user opened this one themselves.
    Any,
    /// Only files inside this folder, after symlinks: a lesson folder. The path is the
    /// folder's canonical path (or, for a shipped lesson, its normalised `shipped:` path).
    Inside(PathBuf),
}

impl Root {
    /// The root of the lesson folder `dir`: its canonical path on disk, its normalised path
    /// among the shipped files. Fails when the folder cannot be resolved.
    pub fn folder(dir: &Path) -> std::io::Result<Root> {
        if is_shipped(dir) {
            return shipped::normalise(dir)
                .map(Root::Inside)
                .ok_or_else(|| std::io::Error::new(std::io::ErrorKind::NotFound, "no such shipped folder"));
        }
        std::fs::canonicalize(dir).map(Root::Inside)
    }
}

/// Why a path written in a file was not accepted.
#[derive(Debug)]
pub enum Refused {
    /// Nothing is there (or it cannot be resolved).
    Missing(std::io::Error),
    /// It lies outside the folder its file is confined to (after symlinks).
    Outside {
        /// The folder, canonical.
        root: PathBuf,
    },
}

impl fmt::Display for Refused {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Refused::Missing(e) => write!(f, "does not exist ({e})"),
            Refused::Outside { root } => write!(
                f,
                "lies outside the lesson folder {} (after symlinks); a lesson may only read files inside its own folder",
                shown(root)
            ),
        }
    }
}

/// The file that `written`, a path written in a file whose folder is `base` (`None`: the
/// current folder), names under `root`.
///
/// - A `shipped:` path names a shipped file wherever it is written (normalised: `..` is
///   applied); a relative path written in a shipped file stays among the shipped files.
/// - Under [`Root::Any`] the path is `base` joined with `written` (absolute paths as they
///   are); whether the file exists is for the caller to find.
/// - Under [`Root::Inside`] symlinks are resolved and the file must exist and lie inside the
///   root: the answer is its canonical path.
pub fn resolve(root: &Root, base: Option<&Path>, written: &str) -> Result<PathBuf, Refused> {
    let rel = Path::new(written);
    let joined = match base {
        Some(dir) if rel.is_relative() && !written.starts_with(SHIPPED_PREFIX) => dir.join(rel),
        _ => rel.to_path_buf(),
    };
    let not_found = || Refused::Missing(std::io::Error::new(std::io::ErrorKind::NotFound, "no such file"));
    if is_shipped(&joined) {
        let norm = shipped::normalise(&joined).ok_or_else(not_found)?;
        return match root {
            Root::Inside(r) if !shipped::lies_in(&norm, r) => Err(Refused::Outside { root: r.clone() }),
            _ => Ok(norm),
        };
    }
    match root {
        Root::Any => Ok(joined),
        Root::Inside(r) if is_shipped(r) => Err(Refused::Outside { root: r.clone() }),
        Root::Inside(r) => {
            let canonical = std::fs::canonicalize(&joined).map_err(Refused::Missing)?;
            if canonical.starts_with(r) {
                Ok(canonical)
            } else {
                Err(Refused::Outside { root: r.clone() })
            }
        }
    }
}

/// A file's identity: its normalised `shipped:` path, or its canonical path on disk (the path
/// as given when it cannot be resolved).
pub fn identity(path: &Path) -> PathBuf {
    if is_shipped(path) {
        return shipped::normalise(path).unwrap_or_else(|| path.to_path_buf());
    }
    std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf())
}

/// Whether `a` and `b` name the same file: the same [`identity`], or two regular files of at
/// most `limit` bytes with the same content (a shipped file and a copy of it on disk).
pub fn same_file(a: &Path, b: &Path, limit: u64) -> bool {
    if identity(a) == identity(b) {
        return true;
    }
    let size = |p: &Path| -> Option<u64> {
        if is_shipped(p) {
            shipped::file(p).map(|f| f.len() as u64)
        } else {
            std::fs::metadata(p).ok().filter(|m| m.is_file()).map(|m| m.len())
        }
    };
    // Files whose reported sizes differ are not read at all.
    match (size(a), size(b)) {
        (Some(x), Some(y)) if x == y && x <= limit => {}
        _ => return false,
    }
    match (read(a, limit, "file"), read(b, limit, "file")) {
        (Ok(x), Ok(y)) => x == y,
        _ => false,
    }
}

#[cfg(test)]
mod tests;
