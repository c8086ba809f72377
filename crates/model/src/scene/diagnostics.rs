//! Located diagnostics, once for every TOML file lightlab reads (scene files and lessons):
//! collecting problems with their line, column and key path, TOML's own errors turned into such
//! problems, and the one `path:line:column: problem` format of a list of them.

use std::fmt::Display;
use std::ops::Range;
use std::path::Path;

use serde::de::DeserializeOwned;

use super::Problem;
use super::locate::{key_at, line_col};

/// The problems found in one file's text, in the order found.
pub struct Diagnostics<'a> {
    src: &'a str,
    /// Every problem so far.
    pub problems: Vec<Problem>,
}

impl<'a> Diagnostics<'a> {
    /// No problems yet in `src`.
    pub fn new(src: &'a str) -> Self {
        Diagnostics {
            src,
            problems: Vec::new(),
        }
    }

    /// Records `message` about `key` at the start of the byte range `span`.
    pub fn push(&mut self, span: Range<usize>, key: &str, message: String) {
        let (line, column) = line_col(self.src, span.start);
        self.problems.push(Problem {
            line,
            column,
            key: key.to_string(),
            message,
        });
    }

    /// Deserialises the text, or records TOML's error (syntax, type, unknown key) located at
    /// its position, with the key path found from the text, and returns None.
    pub fn parse_toml<T: DeserializeOwned>(&mut self) -> Option<T> {
        match toml::from_str::<T>(self.src) {
            Ok(t) => Some(t),
            Err(e) => {
                // toml's message without its source snippet. A file that is not TOML at all
                // (a syntax error) gets no key path: its text is never quoted back.
                let at = e.span().map(|s| s.start).unwrap_or(0);
                let message = e.message().trim().replace('\n', " ");
                let key = if self.src.parse::<toml::Table>().is_ok() {
                    key_at(self.src, at)
                } else {
                    String::new()
                };
                self.push(at..at, &key, message);
                None
            }
        }
    }
}

/// Something located in a file by line and column (1-based).
pub trait Located: Display {
    /// The line and column, 1-based.
    fn line_column(&self) -> (usize, usize);
}

impl Located for Problem {
    fn line_column(&self) -> (usize, usize) {
        (self.line, self.column)
    }
}

/// One `path:line:column: problem` line per problem.
pub fn format_invalid<P: Located>(path: &Path, problems: &[P]) -> String {
    let mut s = String::new();
    for (i, p) in problems.iter().enumerate() {
        if i > 0 {
            s.push('\n');
        }
        let (line, column) = p.line_column();
        s.push_str(&format!("{}:{line}:{column}: {p}", crate::text::path(path)));
    }
    s
}
