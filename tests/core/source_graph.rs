//! Reading the crate's module graph from its sources, for the layering tests: which file
//! refers to which module, with comments, string literals and test-only code left out.
//!
//! A reference is a path in code that starts with `crate::`, `lightlab::`, `super::` or
//! `self::`, also inside `use … {…}` groups (nested ones too); `super::` and `self::` are
//! resolved from the file's own module.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Every `.rs` file under `dir`, sorted.
pub fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap_or_else(|e| panic!("{}: {e}", d.display())) {
            let p = e.expect("directory entry").path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// `text` with every comment and the contents of every string and character literal turned
/// into spaces (line breaks kept), so that only code is left to search.
pub fn blank_comments_and_strings(text: &str) -> String {
    let c: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let blank = |out: &mut String, ch: char| out.push(if ch == '\n' { '\n' } else { ' ' });
    let mut i = 0;
    while i < c.len() {
        let next = c.get(i + 1).copied();
        if c[i] == '/' && next == Some('/') {
            while i < c.len() && c[i] != '\n' {
                blank(&mut out, c[i]);
                i += 1;
            }
        } else if c[i] == '/' && next == Some('*') {
            let mut depth = 0;
            while i < c.len() {
                if c[i] == '/' && c.get(i + 1) == Some(&'*') {
                    depth += 1;
                    out.push_str("  ");
                    i += 2;
                } else if c[i] == '*' && c.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    out.push_str("  ");
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    blank(&mut out, c[i]);
                    i += 1;
                }
            }
        } else if c[i] == 'r'
            && matches!(next, Some('"' | '#'))
            && !(i > 0 && (c[i - 1].is_alphanumeric() || c[i - 1] == '_'))
        {
            // A raw string r"…" or r#"…"#: it ends at the quote followed by as many hashes.
            let mut j = i + 1;
            let mut hashes = 0;
            while c.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if c.get(j) != Some(&'"') {
                out.push(c[i]);
                i += 1;
                continue;
            }
            let end = (j + 1..c.len())
                .find(|&k| c[k] == '"' && (1..=hashes).all(|h| c.get(k + h) == Some(&'#')))
                .map_or(c.len(), |k| k + 1 + hashes);
            for &ch in &c[i..end] {
                blank(&mut out, ch);
            }
            i = end;
        } else if c[i] == '"' {
            out.push(' ');
            i += 1;
            while i < c.len() && c[i] != '"' {
                if c[i] == '\\' {
                    blank(&mut out, c[i]);
                    i += 1;
                }
                if i < c.len() {
                    blank(&mut out, c[i]);
                    i += 1;
                }
            }
            out.push(' ');
            i += 1;
        } else if c[i] == '\'' {
            // A character literal ('a', '\n', '\u{..}'), not a lifetime ('a without a closing quote).
            let end = if next == Some('\\') {
                (i + 2..c.len()).find(|&k| c[k] == '\'').map(|k| k + 1)
            } else if c.get(i + 2) == Some(&'\'') {
                Some(i + 3)
            } else {
                None
            };
            match end {
                Some(end) => {
                    for &ch in &c[i..end] {
                        blank(&mut out, ch);
                    }
                    i = end;
                }
                None => {
                    out.push(c[i]);
                    i += 1;
                }
            }
        } else {
            out.push(c[i]);
            i += 1;
        }
    }
    out
}

pub fn ident_at(s: &str) -> &str {
    let end = s.find(|c: char| !(c.is_alphanumeric() || c == '_')).unwrap_or(s.len());
    &s[..end]
}

/// The end (exclusive) of the item starting at `s[0]`: after its first `;` at depth 0, or
/// after the `}` that closes its first `{`.
fn item_end(s: &str) -> usize {
    let mut depth = 0usize;
    for (i, c) in s.char_indices() {
        match c {
            '{' | '(' | '[' => depth += 1,
            '}' | ')' | ']' => {
                depth = depth.saturating_sub(1);
                if depth == 0 && c == '}' {
                    return i + 1;
                }
            }
            ';' if depth == 0 => return i + 1,
            _ => {}
        }
    }
    s.len()
}

/// The code of a file (comments and literals blanked, [`blank_comments_and_strings`]) without
/// its test-only items (each `#[cfg(test)]` item removed), and the names of the modules it
/// declares test-only (`#[cfg(test)] mod tests;`), whose files are test code too.
pub fn code_without_tests(text: &str) -> (String, Vec<String>) {
    let mut code = blank_comments_and_strings(text);
    let mut test_mods = Vec::new();
    while let Some(at) = code.find("#[cfg(test)]") {
        let rest = &code[at + "#[cfg(test)]".len()..];
        let body = rest.trim_start();
        if let Some(m) = body.strip_prefix("mod ") {
            let name = ident_at(m.trim_start());
            if m.trim_start()[name.len()..].trim_start().starts_with(';') {
                test_mods.push(name.to_string());
            }
        }
        let end = at + "#[cfg(test)]".len() + (rest.len() - body.len()) + item_end(body);
        code.replace_range(at..end, &" ".repeat(end - at));
    }
    (code, test_mods)
}

/// The paths that continue at `s` (just after `prefix::`): one path, or each path of a
/// `{…}` group, nested groups expanded; each as its segments (a glob ends in `*`).
pub fn paths_after(s: &str) -> Vec<Vec<String>> {
    struct Cursor<'a> {
        s: &'a str,
        at: usize,
    }
    impl Cursor<'_> {
        fn eat(&mut self, token: &str) -> bool {
            let rest = &self.s[self.at..];
            let trimmed = rest.trim_start();
            if trimmed.starts_with(token) {
                self.at += rest.len() - trimmed.len() + token.len();
                true
            } else {
                false
            }
        }
        fn ident(&mut self) -> Option<String> {
            let rest = &self.s[self.at..];
            let trimmed = rest.trim_start();
            let name = ident_at(trimmed);
            (!name.is_empty()).then(|| {
                self.at += rest.len() - trimmed.len() + name.len();
                name.to_string()
            })
        }
        /// Past what is left of a group's item (`as NAME`): to its `,` or `}`.
        fn skip_to_separator(&mut self) {
            let mut depth = 0usize;
            for (i, c) in self.s[self.at..].char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => return self.at += i,
                    '}' => depth -= 1,
                    ',' if depth == 0 => return self.at += i,
                    _ => {}
                }
            }
            self.at = self.s.len();
        }
        fn path(&mut self, mut segments: Vec<String>, out: &mut Vec<Vec<String>>) {
            loop {
                if self.eat("{") {
                    while !self.eat("}") && self.at < self.s.len() {
                        self.path(segments.clone(), out);
                        self.skip_to_separator();
                        self.eat(",");
                    }
                    return;
                }
                if self.eat("*") {
                    segments.push("*".into());
                    break;
                }
                let Some(name) = self.ident() else { break };
                segments.push(name);
                if !self.s[self.at..].starts_with("::") {
                    break;
                }
                self.at += 2;
            }
            if !segments.is_empty() {
                out.push(segments);
            }
        }
    }
    let mut out = Vec::new();
    Cursor { s, at: 0 }.path(Vec::new(), &mut out);
    out
}

/// Every path in `code` that starts with `prefix` (`crate::`, `super::` …) at the start of a
/// path (not in the middle of a longer one), as the segments after it.
pub fn paths_from(code: &str, prefix: &str) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    for (i, _) in code.match_indices(prefix) {
        let before = code[..i].chars().next_back();
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == ':') {
            continue;
        }
        out.extend(paths_after(&code[i + prefix.len()..]));
    }
    out
}

/// A cycle of `edges`, as the nodes along it (the first again at the end), if there is one.
pub fn find_cycle(edges: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        n: &str,
        edges: &BTreeMap<String, BTreeSet<String>>,
        done: &mut BTreeSet<String>,
        path: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        if let Some(i) = path.iter().position(|p| p == n) {
            let mut cycle = path[i..].to_vec();
            cycle.push(n.to_string());
            return Some(cycle);
        }
        if !done.insert(n.to_string()) {
            return None;
        }
        path.push(n.to_string());
        for m in edges.get(n).into_iter().flatten() {
            if let Some(c) = visit(m, edges, done, path) {
                return Some(c);
            }
        }
        path.pop();
        None
    }
    let mut done = BTreeSet::new();
    edges.keys().find_map(|n| visit(n, edges, &mut done, &mut Vec::new()))
}

#[test]
fn comments_strings_and_test_items_are_left_out() {
    let text = "use crate::a; // crate::b\nlet s = \"crate::c\"; let r = r#\"crate::d\"#;\n/* crate::e /* nested */ crate::f */ let c = '\"'; let l: &'static str = x;\n#[cfg(test)]\nmod tests;\n#[cfg(test)]\nmod more { use crate::g; }\nuse crate::h;\n";
    let (code, test_mods) = code_without_tests(text);
    let heads: Vec<String> = paths_from(&code, "crate::").into_iter().map(|p| p[0].clone()).collect();
    assert_eq!(heads, ["a", "h"]);
    assert_eq!(test_mods, ["tests"]);
    assert!(
        code.contains("&'static str"),
        "a lifetime is not a character literal: {code}"
    );
}

#[test]
fn groups_are_expanded_into_whole_paths() {
    let p = paths_after("{a::{b, c::D as E}, e, f::*}; x");
    let want: Vec<Vec<String>> = [&["a", "b"][..], &["a", "c", "D"], &["e"], &["f", "*"]]
        .iter()
        .map(|v| v.iter().map(|s| s.to_string()).collect())
        .collect();
    assert_eq!(p, want);
    assert_eq!(
        paths_after("app::views::world::paint(x)"),
        [["app", "views", "world", "paint"]]
    );
    let mut edges = BTreeMap::new();
    edges.insert("a".to_string(), BTreeSet::from(["b".to_string()]));
    edges.insert("b".to_string(), BTreeSet::from(["a".to_string()]));
    assert_eq!(
        find_cycle(&edges),
        Some(vec!["a".to_string(), "b".to_string(), "a".to_string()])
    );
}
