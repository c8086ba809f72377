//! The documents' links: every relative link and image in `README.md`, `CHANGELOG.md` and
//! `docs/*.md` names a file of the repository that exists, an `#anchor` names a heading of the
//! file it points into, and no link leaves the repository.

use std::collections::BTreeSet;
use std::path::{Component, Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The Markdown documents checked: the README, the changelog and every `docs/*.md`.
fn documents() -> Vec<PathBuf> {
    let mut docs = vec![root().join("README.md"), root().join("CHANGELOG.md")];
    let mut more: Vec<PathBuf> = std::fs::read_dir(root().join("docs"))
        .expect("docs/ is readable")
        .map(|e| e.expect("a docs/ entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    more.sort();
    docs.extend(more);
    docs
}

/// The targets of `[text](target)` and `![alt](target)` in `text`, outside code spans and
/// fenced code blocks, with their line numbers.
fn links(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    let mut fenced = false;
    for (n, line) in text.lines().enumerate() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
            continue;
        }
        if fenced || line.starts_with("    ") {
            continue;
        }
        // Code spans hold example syntax, not links.
        let mut plain = String::new();
        for (i, part) in line.split('`').enumerate() {
            if i % 2 == 0 {
                plain.push_str(part);
            }
        }
        let mut rest = plain.as_str();
        while let Some(at) = rest.find("](") {
            let after = &rest[at + 2..];
            let Some(close) = after.find(')') else { break };
            out.push((n + 1, after[..close].trim().to_string()));
            rest = &after[close..];
        }
    }
    out
}

/// GitHub's anchor of a heading: lower case, spaces to `-`, punctuation dropped.
fn slug(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            '-' | '_' => Some(c),
            c if c.is_alphanumeric() => Some(c),
            _ => None,
        })
        .collect()
}

/// The anchors of a Markdown file's headings.
fn anchors(text: &str) -> BTreeSet<String> {
    let mut fenced = false;
    let mut out = BTreeSet::new();
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
        } else if !fenced && line.starts_with('#') {
            out.insert(slug(line.trim_start_matches('#').replace('`', "").as_str()));
        }
    }
    out
}

/// `path` with `.` and `..` resolved lexically; `None` when it climbs above the root.
fn normalise(path: &Path) -> Option<PathBuf> {
    let mut out = PathBuf::new();
    for c in path.components() {
        match c {
            Component::ParentDir => {
                if !out.pop() {
                    return None;
                }
            }
            Component::CurDir => {}
            other => out.push(other),
        }
    }
    Some(out)
}

/// Every problem with the links of the document at `doc` (relative to the root), one line each.
fn problems(doc: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(root().join(doc)).expect("the document is readable");
    let dir = doc.parent().unwrap_or(Path::new(""));
    let mut bad = Vec::new();
    for (line, target) in links(&text) {
        let at = format!("{}:{line}: `{target}`", doc.display());
        if target.contains("://") || target.starts_with("mailto:") {
            continue;
        }
        let (file, anchor) = target.split_once('#').unwrap_or((&target, ""));
        let file_rel = if file.is_empty() {
            doc.to_path_buf()
        } else {
            dir.join(file)
        };
        let Some(file_rel) = normalise(&file_rel) else {
            bad.push(format!("{at}: points outside the repository"));
            continue;
        };
        let path = root().join(&file_rel);
        if !path.exists() {
            bad.push(format!("{at}: {} does not exist", file_rel.display()));
            continue;
        }
        if !anchor.is_empty() {
            let heads = anchors(&std::fs::read_to_string(&path).unwrap_or_default());
            if !heads.contains(anchor) {
                bad.push(format!("{at}: {} has no heading #{anchor}", file_rel.display()));
            }
        }
    }
    bad
}

#[test]
fn every_relative_link_of_the_documents_resolves_inside_the_repository() {
    let mut bad = Vec::new();
    let mut checked = 0;
    for doc in documents() {
        let rel = doc.strip_prefix(root()).expect("under the root").to_path_buf();
        checked += links(&std::fs::read_to_string(&doc).expect("readable")).len();
        bad.extend(problems(&rel));
    }
    assert!(checked > 20, "only {checked} links found: the link scanner is broken");
    assert!(bad.is_empty(), "broken links:\n{}", bad.join("\n"));
}

#[test]
fn the_link_check_finds_a_missing_file_an_unknown_anchor_and_a_link_out_of_the_repository() {
    let text = "See [a](docs/nowhere.md), [b](README.md#no-such-heading), [c](../outside.md) \
                and `[d](not-a-link.md)`.\n\n```\n[e](inside-a-fence.md)\n```\n";
    let found: Vec<String> = links(text).into_iter().map(|(_, t)| t).collect();
    assert_eq!(found, ["docs/nowhere.md", "README.md#no-such-heading", "../outside.md"]);
    assert_eq!(slug("Exercises and grading"), "exercises-and-grading");
    assert_eq!(slug("`lesson.toml`"), "lessontoml");
    assert_eq!(
        slug("Against the classic tutor's OpenGL"),
        "against-the-classic-tutors-opengl"
    );
    assert_eq!(
        normalise(Path::new("docs/../README.md")),
        Some(PathBuf::from("README.md"))
    );
    assert_eq!(normalise(Path::new("../outside.md")), None);
}
