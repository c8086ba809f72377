//! The explorer's module graph, read from its sources: the parts of the `lightlab-app` crate
//! (`crates/app/src`, its top-level modules) may depend on one another only without a cycle,
//! none of them may reach up into the shell (`lib.rs` and `apply.rs`, where `App` lives), and
//! nothing under `instruments/` names `App` at all. These are module layers inside one crate,
//! which the compiler does not check; the layers between crates are the crates' own
//! dependencies (`crate_graph.rs`).
//!
//! A reference is a path in code (comments, literals and test-only items left out) that starts
//! with `crate::` or `super::`, also inside `use … {…}` groups; `super::` is resolved
//! from the file's own module. A name in the root that is not a module (an item of the shell
//! or one of its re-exports) counts as the shell.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use super::source_graph::{code_without_tests, find_cycle, ident_at, paths_from, rust_files};

/// The files that make up the shell: they may name any part.
const SHELL_FILES: [&str; 2] = ["lib.rs", "apply.rs"];
const SHELL: &str = "(shell)";

/// The module path of a file below the crate's `src` (`views/world.rs` → `[views, world]`,
/// `views/mod.rs` → `[views]`, `lib.rs` → `[]`).
fn module_path(rel: &Path) -> Vec<String> {
    let mut parts: Vec<String> = rel.iter().map(|c| c.to_string_lossy().into_owned()).collect();
    let file = parts.pop().unwrap_or_default();
    if file != "mod.rs" && !(parts.is_empty() && file == "lib.rs") {
        parts.push(file.trim_end_matches(".rs").to_string());
    }
    parts
}

/// Which part `target` (a module path from the crate's root, its last segment possibly an
/// item) belongs to; `None` outside the explorer.
fn part_of(target: &[String], parts: &BTreeSet<String>) -> Option<String> {
    let first = target.first()?;
    if first == "self" || first == "super" || first.is_empty() {
        return None;
    }
    Some(if parts.contains(first) {
        first.clone()
    } else {
        SHELL.to_string()
    })
}

/// The parts that `code` (of the file whose module path is `module`) refers to.
fn references(code: &str, module: &[String], parts: &BTreeSet<String>) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for p in paths_from(code, "crate::") {
        out.extend(part_of(&p, parts));
    }
    for p in paths_from(code, "super::") {
        let ups = 1 + p.iter().take_while(|s| *s == "super").count();
        if ups > module.len() {
            continue; // above the explorer
        }
        let target = [&module[..module.len() - ups], &p[ups - 1..]].concat();
        out.extend(part_of(&target, parts));
    }
    out
}

/// The explorer's part graph: part → the parts it refers to (the shell's own references left
/// out), and the files that name `App`.
fn graph(app_dir: &Path) -> (BTreeMap<String, BTreeSet<String>>, Vec<String>) {
    let files = rust_files(app_dir);
    let parts: BTreeSet<String> = files
        .iter()
        .filter_map(|f| {
            let rel = f.strip_prefix(app_dir).ok()?;
            let m = module_path(rel);
            let name = rel.to_string_lossy();
            (!SHELL_FILES.contains(&name.as_ref()))
                .then(|| m.first().cloned())
                .flatten()
        })
        .collect();
    let mut edges: BTreeMap<String, BTreeSet<String>> = parts.iter().map(|p| (p.clone(), BTreeSet::new())).collect();
    let mut naming_app = Vec::new();
    for f in &files {
        let rel = f.strip_prefix(app_dir).expect("below crates/app/src");
        let name = rel.to_string_lossy().replace('\\', "/");
        if SHELL_FILES.contains(&name.as_str()) {
            continue;
        }
        let text = std::fs::read_to_string(f).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        let (code, _) = code_without_tests(&text);
        let module = module_path(rel);
        let part = module[0].clone();
        if code.match_indices("App").any(|(i, _)| {
            ident_at(&code[i..]) == "App" && !code[..i].ends_with(|c: char| c.is_alphanumeric() || c == '_')
        }) {
            naming_app.push(name.clone());
        }
        for r in references(&code, &module, &parts) {
            if r != part {
                edges.entry(part.clone()).or_default().insert(r);
            }
        }
    }
    (edges, naming_app)
}

fn app_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("crates/app/src")
}

#[test]
fn the_explorers_parts_form_no_cycle_and_none_reaches_into_the_shell() {
    let (edges, _) = graph(&app_dir());
    let listing: Vec<String> = edges
        .iter()
        .map(|(p, to)| format!("{p} -> {}", to.iter().cloned().collect::<Vec<_>>().join(", ")))
        .collect();
    eprintln!("lightlab-app parts:\n{}", listing.join("\n"));
    assert!(edges.len() >= 10, "too few parts found: {listing:?}");
    let mut problems = Vec::new();
    if let Some(c) = find_cycle(&edges) {
        problems.push(format!("a cycle among lightlab-app's parts: {}", c.join(" -> ")));
    }
    let up: Vec<&String> = edges
        .iter()
        .filter(|(_, to)| to.contains(SHELL))
        .map(|(p, _)| p)
        .collect();
    if !up.is_empty() {
        problems.push(format!("parts that reach into the shell: {up:?}"));
    }
    assert!(problems.is_empty(), "{}\n{}", problems.join("\n"), listing.join("\n"));
}

#[test]
fn nothing_under_instruments_names_app() {
    let (_, naming) = graph(&app_dir());
    let bad: Vec<&String> = naming.iter().filter(|f| f.starts_with("instruments/")).collect();
    assert!(bad.is_empty(), "these instrument files name App: {bad:?}");
}

#[test]
fn the_reference_reader_resolves_super_and_groups() {
    let parts: BTreeSet<String> = ["views", "state", "theme"].iter().map(|s| s.to_string()).collect();
    let module = vec!["views".to_string(), "world".to_string()];
    let code = "use super::occlusion;\nuse super::super::{state::Ui, theme};\nlet a = crate::App::new();";
    let r = references(code, &module, &parts);
    let expect: BTreeSet<String> = ["views", "state", "theme", SHELL]
        .iter()
        .map(|s| s.to_string())
        .collect();
    assert_eq!(r, expect);
}
