//! Text that came from a file or a command line, made safe to print on a terminal: control
//! characters (C0, DEL, C1) and Unicode's bidirectional controls are written as visible escapes,
//! and a quoted value is cut to [`QUOTE_CHARS`] characters.
//!
//! Every error message and every text-mode line that holds a user-controlled string (a path, a
//! TOML key or value, a step title, an OBJ line) goes through [`escape`] or [`quote`]; JSON
//! output does not (serde escapes control characters itself, and JSON stays exact).
//!
//! Backslashes are left as they are, so escaping is idempotent: an escaped text holds no
//! control character, and escaping it again changes nothing.
//!
//! Text for an HTML page (the lesson handout, the class report) goes through [`html`], the
//! one HTML escape of the workspace; [`base64`] inlines an image's bytes there.

use std::fmt::Write as _;
use std::path::Path;

/// The most characters of a quoted value shown; a longer value is cut and ends in `…`.
pub const QUOTE_CHARS: usize = 60;

/// Whether `c` would change what a terminal shows beyond printing a glyph: the C0 controls
/// (NUL, BEL, BS, TAB, LF, CR, ESC, …), DEL, the C1 controls (U+0080 to U+009F, CSI among them),
/// and the bidirectional formatting characters (U+061C, U+200E, U+200F, U+202A to U+202E,
/// U+2066 to U+2069), which reorder what follows them.
pub fn is_unsafe(c: char) -> bool {
    c.is_control()
        || matches!(c, '\u{061C}' | '\u{200E}' | '\u{200F}' | '\u{202A}'..='\u{202E}' | '\u{2066}'..='\u{2069}')
}

/// `c` as a visible escape: `\n`, `\r`, `\t`, `\0`, `\e` (ESC) for the common ones, `\x7f` for
/// other one-byte controls, `\u{202e}` for the rest.
fn push_escaped(out: &mut String, c: char) {
    match c {
        '\n' => out.push_str("\\n"),
        '\r' => out.push_str("\\r"),
        '\t' => out.push_str("\\t"),
        '\0' => out.push_str("\\0"),
        '\u{1b}' => out.push_str("\\e"),
        c if (c as u32) < 0x100 => {
            let _ = write!(out, "\\x{:02x}", c as u32);
        }
        c => {
            let _ = write!(out, "\\u{{{:x}}}", c as u32);
        }
    }
}

/// `s` with every [`is_unsafe`] character escaped (line breaks included): one line of text
/// that prints as it reads.
pub fn escape(s: &str) -> String {
    if !s.chars().any(is_unsafe) {
        return s.to_string();
    }
    let mut out = String::with_capacity(s.len() + 8);
    for c in s.chars() {
        if is_unsafe(c) {
            push_escaped(&mut out, c);
        } else {
            out.push(c);
        }
    }
    out
}

/// [`escape`] for text of several lines (an error message that lists problems one a line):
/// line feeds are kept, every other unsafe character is escaped.
pub fn escape_lines(s: &str) -> String {
    s.split('\n').map(escape).collect::<Vec<_>>().join("\n")
}

/// A path as [`escape`] writes it (lossy for names that are not UTF-8).
pub fn path(p: &Path) -> String {
    escape(&p.to_string_lossy())
}

/// A value from a file, for quoting in a message: cut to [`QUOTE_CHARS`] characters (then
/// ending in `…`) and escaped.
pub fn quote(s: &str) -> String {
    match s.char_indices().nth(QUOTE_CHARS) {
        Some((at, _)) => format!("{}…", escape(&s[..at])),
        None => escape(s),
    }
}

/// A message from a parser that quotes what it read (toml's "invalid type: string \"…\""),
/// made printable: every quoted stretch (between `"`, or between backticks) is cut as
/// [`quote`] cuts, and the whole is escaped.
pub fn clip_quoted(message: &str) -> String {
    let mut out = String::with_capacity(message.len().min(4 * QUOTE_CHARS));
    let mut rest = message;
    while let Some(open) = rest.find(['"', '`']) {
        let delim = rest[open..].chars().next().unwrap_or('"');
        out.push_str(&escape(&rest[..=open]));
        let after = &rest[open + 1..];
        match after.find(delim) {
            Some(close) => {
                out.push_str(&quote(&after[..close]));
                out.push(delim);
                rest = &after[close + 1..];
            }
            None => {
                out.push_str(&quote(after));
                rest = "";
            }
        }
    }
    out.push_str(&escape(rest));
    out
}

/// Text for an HTML page: `&`, `<`, `>` and `"` as entities, and the C0 and C1 controls (other
/// than line feed and tab) and DEL replaced by U+FFFD, so that nothing a file holds reaches the
/// page raw.
pub fn html(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\n' | '\t' => o.push(c),
            c if c.is_control() => o.push('\u{FFFD}'),
            c => o.push(c),
        }
    }
    o
}

/// Standard base64 (RFC 4648, with padding): the bytes of an image inlined in an HTML page
/// (`data:image/png;base64,…`).
pub fn base64(bytes: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut o = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for c in bytes.chunks(3) {
        let n = (c[0] as u32) << 16 | (*c.get(1).unwrap_or(&0) as u32) << 8 | *c.get(2).unwrap_or(&0) as u32;
        for k in 0..4 {
            if k <= c.len() {
                o.push(A[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                o.push('=');
            }
        }
    }
    o
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn controls_and_bidi_are_escaped_and_plain_text_is_kept() {
        assert_eq!(
            escape("\u{1b}[2K\r\u{1b}[32mresult passed"),
            "\\e[2K\\r\\e[32mresult passed"
        );
        assert_eq!(escape("a\0b\u{7}c\u{7f}\u{9b}"), "a\\0b\\x07c\\x7f\\x9b");
        assert_eq!(escape("x\u{202e}y\u{2066}"), "x\\u{202e}y\\u{2066}");
        assert_eq!(escape("N·L ≥ 0 ünïcode \\e"), "N·L ≥ 0 ünïcode \\e");
        assert_eq!(escape_lines("a\nb\u{1b}"), "a\nb\\e");
        for s in ["\u{1b}]0;x\u{7}", "\r\n\t", "\u{202d}"] {
            let once = escape(s);
            assert!(!once.chars().any(is_unsafe), "{once:?}");
            assert_eq!(escape(&once), once);
        }
    }

    #[test]
    fn quotes_are_cut_to_a_fixed_length() {
        let long = "x".repeat(4 * 1024 * 1024);
        let q = quote(&long);
        assert_eq!(q.chars().count(), QUOTE_CHARS + 1);
        assert!(q.ends_with('…'));
        assert_eq!(quote("short"), "short");
        let m = clip_quoted(&format!("invalid type: string \"{long}\", expected `a\u{1b}b`"));
        assert!(m.len() < 200, "{m}");
        assert!(
            m.starts_with("invalid type: string \"xxx") && m.ends_with("…\", expected `a\\eb`"),
            "{m}"
        );
        assert_eq!(clip_quoted("unclosed \"ab\rc"), "unclosed \"ab\\rc");
    }

    #[test]
    fn html_text_has_no_raw_controls() {
        assert_eq!(html("<b>a\0b\u{1b}</b>\n"), "&lt;b&gt;a\u{FFFD}b\u{FFFD}&lt;/b&gt;\n");
    }

    #[test]
    fn base64_matches_rfc_4648_examples() {
        for (i, o) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(base64(i.as_bytes()), o, "{i:?}");
        }
    }
}
