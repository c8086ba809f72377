//! The crate's layers, read from its sources (`src/**/*.rs`, test-only code left out): each
//! top-level module sits in a layer of [`LAYERS`] and refers only to modules in layers below
//! its own, so no arrow runs back up and the top-level modules form no cycle; and within a
//! module, no files refer to one another in a circle (a file and the modules around it or
//! inside it, `mod.rs` and its children, are not counted as a circle).
//!
//! The binary (`main.rs` and `cli/`) is one module on top; it names the library as
//! `lightlab::`. `docs/architecture.md` draws the same map.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use super::source_graph::{code_without_tests, find_cycle, paths_from, rust_files};

/// The binary's module: `main.rs` and `src/cli`.
const BIN: &str = "(main.rs, cli)";

/// The layers from the top down, each with its top-level modules. A module may use the
/// modules of the layers below its own, none of its own layer or above.
const LAYERS: &[(&str, &[&str])] = &[
    ("the command line", &[BIN]),
    ("the explorer", &["app"]),
    ("the speed-for-accuracy benchmark", &["bench"]),
    (
        "the GPU renderer, grading, the inspector's readout",
        &["gpu", "grade", "readout"],
    ),
    ("the f64 reference renderer, the OpenGL listing", &["cpu", "gl_code"]),
    ("meshes, lessons", &["mesh", "lesson"]),
    ("the scene's fields: paths, cells, locks", &["fields"]),
    ("scenes", &["scene"]),
    ("pixels and PNG, image comparison", &["output", "compare"]),
    ("other people's files read with limits, the shipped content", &["files"]),
    ("the illumination model, text made safe to print", &["shading", "text"]),
];

/// The layer of a top-level module, 0 at the bottom; `None` for a module not in [`LAYERS`].
fn layer_of(module: &str) -> Option<usize> {
    LAYERS
        .iter()
        .position(|(_, modules)| modules.contains(&module))
        .map(|i| LAYERS.len() - 1 - i)
}

/// The module path of a file, from its path below `src` (`app/views/world.rs` →
/// `[app, views, world]`, `gpu/mod.rs` → `[gpu]`, `cli/render.rs` → `[BIN, cli, render]`);
/// `None` for the library's root.
fn module_path(rel: &str) -> Option<Vec<String>> {
    let mut parts: Vec<String> = rel.split('/').map(str::to_string).collect();
    let file = parts.pop()?;
    if parts.is_empty() && file == "lib.rs" {
        return None;
    }
    if parts.is_empty() && file == "main.rs" {
        return Some(vec![BIN.to_string()]);
    }
    if file != "mod.rs" {
        parts.push(file.trim_end_matches(".rs").to_string());
    }
    if parts[0] == "cli" {
        parts.insert(0, BIN.to_string());
    }
    Some(parts)
}

/// A dependency found in the sources: from one file's module to another's.
struct Arrow {
    from: Vec<String>,
    to: Vec<String>,
    file: String,
}

/// Every arrow between the files of `sources` (`(path below src, text)`), each to the file
/// whose module is the longest prefix of the path named.
fn arrows(sources: &[(String, String)]) -> Vec<Arrow> {
    let mut test_files = BTreeSet::new();
    let mut code_of = BTreeMap::new();
    for (rel, text) in sources {
        let (code, test_mods) = code_without_tests(text);
        let dir = match rel.rsplit_once('/') {
            Some((d, "mod.rs")) => d.to_string(),
            Some((d, f)) => format!("{d}/{}", f.trim_end_matches(".rs")),
            None if rel == "lib.rs" || rel == "main.rs" => String::new(),
            None => rel.trim_end_matches(".rs").to_string(),
        };
        for m in test_mods {
            let base = if dir.is_empty() { m } else { format!("{dir}/{m}") };
            test_files.insert(format!("{base}.rs"));
            test_files.insert(format!("{base}/mod.rs"));
        }
        code_of.insert(rel.clone(), code);
    }
    let files: BTreeMap<Vec<String>, String> = sources
        .iter()
        .filter(|(rel, _)| !test_files.contains(rel))
        .filter_map(|(rel, _)| Some((module_path(rel)?, rel.clone())))
        .collect();
    let resolve = |path: Vec<String>| -> Option<Vec<String>> {
        (1..=path.len())
            .rev()
            .map(|n| path[..n].to_vec())
            .find(|p| files.contains_key(p))
    };
    let mut out = Vec::new();
    for (module, rel) in &files {
        let code = &code_of[rel];
        let in_bin = module[0] == BIN;
        let mut named: Vec<Vec<String>> = paths_from(code, "lightlab::");
        for p in paths_from(code, "crate::") {
            named.push(if in_bin { [vec![BIN.to_string()], p].concat() } else { p });
        }
        for p in paths_from(code, "self::") {
            named.push([module.clone(), p].concat());
        }
        for p in paths_from(code, "super::") {
            let ups = 1 + p.iter().take_while(|s| *s == "super").count();
            if ups <= module.len() {
                named.push([module[..module.len() - ups].to_vec(), p[ups - 1..].to_vec()].concat());
            }
        }
        for to in named.into_iter().filter_map(&resolve) {
            if &to != module {
                out.push(Arrow {
                    from: module.clone(),
                    to,
                    file: rel.clone(),
                });
            }
        }
    }
    out
}

/// What is wrong with the layers of `sources`: arrows up or within a layer, modules missing
/// from [`LAYERS`], a cycle among the top-level modules, a circle of files within a module.
fn problems(sources: &[(String, String)]) -> Vec<String> {
    let arrows = arrows(sources);
    let mut problems = BTreeSet::new();
    let mut tops: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let mut within: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for a in &arrows {
        let (from, to) = (&a.from[0], &a.to[0]);
        if from != to {
            tops.entry(from.clone()).or_default().insert(to.clone());
            match (layer_of(from), layer_of(to)) {
                (Some(f), Some(t)) if t >= f => {
                    problems.insert(format!(
                        "an arrow up: {from} → {to} ({}: {} → {}), but {to} is in layer \"{}\", {}",
                        a.file,
                        a.from.join("::"),
                        a.to.join("::"),
                        LAYERS[LAYERS.len() - 1 - t].0,
                        if t == f { "the same layer" } else { "above" }
                    ));
                }
                (None, _) | (_, None) => {
                    let missing = if layer_of(from).is_none() { from } else { to };
                    problems.insert(format!(
                        "the module {missing} ({}) is in no layer of tests/core/layers.rs",
                        a.file
                    ));
                }
                _ => {}
            }
        } else {
            let nested = a.from.starts_with(&a.to) || a.to.starts_with(&a.from);
            if !nested {
                within.entry(a.from.join("::")).or_default().insert(a.to.join("::"));
            }
        }
    }
    if let Some(c) = find_cycle(&tops) {
        problems.insert(format!("a cycle among the top-level modules: {}", c.join(" → ")));
    }
    for top in tops.keys().chain(within.keys()).cloned().collect::<BTreeSet<_>>() {
        let inside: BTreeMap<String, BTreeSet<String>> = within
            .iter()
            .filter(|(f, _)| f.split("::").next() == Some(top.as_str()))
            .map(|(f, t)| (f.clone(), t.clone()))
            .collect();
        if let Some(c) = find_cycle(&inside) {
            problems.insert(format!("a circle of files within {top}: {}", c.join(" → ")));
        }
    }
    problems.into_iter().collect()
}

/// Every file below `src`, as `(path below src with '/', text)`.
fn crate_sources() -> Vec<(String, String)> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    rust_files(&src)
        .into_iter()
        .map(|f| {
            let rel = f
                .strip_prefix(&src)
                .expect("below src")
                .to_string_lossy()
                .replace('\\', "/");
            let text = std::fs::read_to_string(&f).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
            (rel, text)
        })
        .collect()
}

#[test]
fn every_module_uses_only_the_layers_below_it_and_no_files_form_a_circle() {
    let sources = crate_sources();
    let arrows = arrows(&sources);
    let mut tops: BTreeMap<&str, BTreeSet<&str>> = BTreeMap::new();
    for a in &arrows {
        if a.from[0] != a.to[0] {
            tops.entry(&a.from[0]).or_default().insert(&a.to[0]);
        }
    }
    let listing: Vec<String> = tops
        .iter()
        .map(|(f, t)| format!("{f} → {}", t.iter().copied().collect::<Vec<_>>().join(", ")))
        .collect();
    // The reader finds the arrows that are there: the explorer's, the command line's.
    assert!(
        tops.get("app")
            .is_some_and(|t| t.contains("gpu") && t.contains("readout")),
        "{listing:#?}"
    );
    assert!(
        tops.get(BIN)
            .is_some_and(|t| t.contains("gl_code") && t.contains("cpu")),
        "{listing:#?}"
    );
    let problems = problems(&sources);
    assert!(
        problems.is_empty(),
        "{}\n\nthe arrows:\n{}",
        problems.join("\n"),
        listing.join("\n")
    );
}

fn sources(files: &[(&str, &str)]) -> Vec<(String, String)> {
    files.iter().map(|(p, t)| (p.to_string(), t.to_string())).collect()
}

#[test]
fn an_arrow_up_a_module_outside_the_layers_and_a_circle_of_files_are_found() {
    let ok = [
        ("shading/mod.rs", "pub fn f() {}"),
        ("scene/mod.rs", "use crate::shading::f;"),
        ("cpu/mod.rs", "mod raster;\nuse crate::scene::Scene;"),
        (
            "cpu/raster.rs",
            "use super::super::shading;\n#[cfg(test)]\nmod t { use crate::app::App; }",
        ),
        ("main.rs", "mod cli;\nuse lightlab::cpu;"),
        (
            "cli/mod.rs",
            "use crate::cli::render;\nuse lightlab::{scene::Scene, app::run};",
        ),
    ];
    assert!(problems(&sources(&ok)).is_empty(), "{:?}", problems(&sources(&ok)));
    let mut up = ok.to_vec();
    up.push(("shading/term.rs", "use crate::scene::Scene;"));
    let found = problems(&sources(&up));
    assert!(
        found
            .iter()
            .any(|p| p.starts_with("an arrow up: shading → scene (shading/term.rs")),
        "{found:?}"
    );
    assert!(
        found
            .iter()
            .any(|p| p.starts_with("a cycle among the top-level modules")),
        "{found:?}"
    );
    let mut sideways = ok.to_vec();
    sideways.push(("gpu/mod.rs", "use crate::grade::x;"));
    sideways.push(("grade/mod.rs", ""));
    let found = problems(&sources(&sideways));
    assert!(
        found
            .iter()
            .any(|p| p.contains("gpu → grade") && p.contains("the same layer")),
        "{found:?}"
    );
    let mut unknown = ok.to_vec();
    unknown.push(("extra/mod.rs", "use crate::shading::f;"));
    let found = problems(&sources(&unknown));
    assert!(found.iter().any(|p| p.starts_with("the module extra")), "{found:?}");
    let mut circle = ok.to_vec();
    circle.push(("cpu/a.rs", "use super::b::X;"));
    circle.push(("cpu/b.rs", "use crate::cpu::{a::Y, raster};"));
    let found = problems(&sources(&circle));
    assert_eq!(found, ["a circle of files within cpu: cpu::a → cpu::b → cpu::a"]);
}
