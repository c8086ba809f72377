//! The module layers inside each crate of the workspace, read from its sources
//! (`crates/*/src/**/*.rs`, test-only code left out), which the compiler does not check: each
//! top-level module of a crate sits in a layer of that crate's table in [`CRATES`] and refers
//! only to modules in layers below its own, so no arrow runs back up within the crate and its
//! top-level modules form no cycle; and within a module, no files refer to one another in a
//! circle (a file and the modules around it or inside it, `mod.rs` and its children, are not
//! counted as a circle).
//!
//! The arrows between crates are the crates' dependencies, which the compiler holds
//! (`crate_graph.rs` checks them against `docs/architecture.md`). The explorer's parts have
//! their own check (`app_graph.rs`).

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use super::source_graph::{code_without_tests, find_cycle, paths_from, rust_files};

/// A crate's layers from the top down, each with its top-level modules. A module may use the
/// modules of the layers below its own, none of its own layer or above.
type Layers = &'static [(&'static str, &'static [&'static str])];

/// The crates whose modules are layered, by their folder under `crates/`, with their layers.
const CRATES: &[(&str, Layers)] = &[
    (
        "model",
        &[
            ("meshes", &["mesh"]),
            ("the scene's fields: paths, cells, locks", &["fields"]),
            ("scenes", &["scene"]),
            (
                "other people's files read with limits, outputs written atomically, the shipped content",
                &["files"],
            ),
            ("the illumination model, text made safe to print", &["shading", "text"]),
        ],
    ),
    (
        "render",
        &[
            ("the GPU renderer", &["gpu"]),
            ("the f64 reference renderer", &["cpu"]),
            ("pixels and PNG, image comparison", &["output", "compare"]),
        ],
    ),
    (
        "teach",
        &[
            ("the benchmark, a class graded at once", &["bench", "class"]),
            ("grading, the inspector's readout", &["grade", "readout"]),
            ("lessons, the OpenGL listing", &["lesson", "gl_code"]),
        ],
    ),
];

/// The layers of the crate under test; [`problems`] and the helpers read it through this.
struct Crate {
    layers: Layers,
}

impl Crate {
    /// The layer of a top-level module, 0 at the bottom; `None` for a module not in the table.
    fn layer_of(&self, module: &str) -> Option<usize> {
        self.layers
            .iter()
            .position(|(_, modules)| modules.contains(&module))
            .map(|i| self.layers.len() - 1 - i)
    }

    /// The name of layer `i` (0 at the bottom).
    fn layer_name(&self, i: usize) -> &'static str {
        self.layers[self.layers.len() - 1 - i].0
    }
}

/// The module path of a file, from its path below the crate's `src` (`cpu/raster.rs` →
/// `[cpu, raster]`, `gpu/mod.rs` → `[gpu]`); `None` for the crate's root.
fn module_path(rel: &str) -> Option<Vec<String>> {
    let mut parts: Vec<String> = rel.split('/').map(str::to_string).collect();
    let file = parts.pop()?;
    if parts.is_empty() && file == "lib.rs" {
        return None;
    }
    if file != "mod.rs" {
        parts.push(file.trim_end_matches(".rs").to_string());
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
        // Paths into other crates (`lightlab_model::…`) are the compiler's to check.
        let mut named: Vec<Vec<String>> = paths_from(code, "crate::");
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
/// from the crate's table, a cycle among the top-level modules, a circle of files within a module.
fn problems(krate: &Crate, sources: &[(String, String)]) -> Vec<String> {
    let arrows = arrows(sources);
    let mut problems = BTreeSet::new();
    let mut tops: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let mut within: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for a in &arrows {
        let (from, to) = (&a.from[0], &a.to[0]);
        if from != to {
            tops.entry(from.clone()).or_default().insert(to.clone());
            match (krate.layer_of(from), krate.layer_of(to)) {
                (Some(f), Some(t)) if t >= f => {
                    problems.insert(format!(
                        "an arrow up: {from} → {to} ({}: {} → {}), but {to} is in layer \"{}\", {}",
                        a.file,
                        a.from.join("::"),
                        a.to.join("::"),
                        krate.layer_name(t),
                        if t == f { "the same layer" } else { "above" }
                    ));
                }
                (None, _) | (_, None) => {
                    let missing = if krate.layer_of(from).is_none() { from } else { to };
                    problems.insert(format!(
                        "the module {missing} ({}) is in no layer of its crate in tests/core/layers.rs",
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

/// Every file below `crates/NAME/src`, as `(path below src with '/', text)`.
fn crate_sources(name: &str) -> Vec<(String, String)> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("crates")
        .join(name)
        .join("src");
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
fn every_module_uses_only_the_layers_below_it_in_its_crate_and_no_files_form_a_circle() {
    for (name, layers) in CRATES {
        let krate = Crate { layers };
        let sources = crate_sources(name);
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
        // The reader finds the arrows that are there.
        let expected = match *name {
            "model" => ("scene", "shading"),
            "render" => ("cpu", "output"),
            _ => ("grade", "lesson"),
        };
        assert!(
            tops.get(expected.0).is_some_and(|t| t.contains(expected.1)),
            "{name}: {listing:#?}"
        );
        let problems = problems(&krate, &sources);
        assert!(
            problems.is_empty(),
            "crates/{name}: {}\n\nthe arrows:\n{}",
            problems.join("\n"),
            listing.join("\n")
        );
    }
}

fn sources(files: &[(&str, &str)]) -> Vec<(String, String)> {
    files.iter().map(|(p, t)| (p.to_string(), t.to_string())).collect()
}

#[test]
fn an_arrow_up_a_module_outside_the_layers_and_a_circle_of_files_are_found() {
    const LAYERS: Layers = &[
        ("top", &["cpu"]),
        ("middle", &["gpu", "grade", "scene"]),
        ("bottom", &["shading"]),
    ];
    let krate = Crate { layers: LAYERS };
    let ok = [
        ("shading/mod.rs", "pub fn f() {}"),
        (
            "scene/mod.rs",
            "use crate::shading::f;\nuse lightlab_model::mesh::Mesh;",
        ),
        ("cpu/mod.rs", "mod raster;\nuse crate::scene::Scene;"),
        (
            "cpu/raster.rs",
            "use super::super::shading;\n#[cfg(test)]\nmod t { use crate::app::App; }",
        ),
    ];
    assert!(
        problems(&krate, &sources(&ok)).is_empty(),
        "{:?}",
        problems(&krate, &sources(&ok))
    );
    let mut up = ok.to_vec();
    up.push(("shading/term.rs", "use crate::scene::Scene;"));
    let found = problems(&krate, &sources(&up));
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
    let found = problems(&krate, &sources(&sideways));
    assert!(
        found
            .iter()
            .any(|p| p.contains("gpu → grade") && p.contains("the same layer")),
        "{found:?}"
    );
    let mut unknown = ok.to_vec();
    unknown.push(("extra/mod.rs", "use crate::shading::f;"));
    let found = problems(&krate, &sources(&unknown));
    assert!(found.iter().any(|p| p.starts_with("the module extra")), "{found:?}");
    let mut circle = ok.to_vec();
    circle.push(("cpu/a.rs", "use super::b::X;"));
    circle.push(("cpu/b.rs", "use crate::cpu::{a::Y, raster};"));
    let found = problems(&krate, &sources(&circle));
    assert_eq!(found, ["a circle of files within cpu: cpu::a → cpu::b → cpu::a"]);
}

/// The modules `docs/architecture.md` draws for each crate under "The layers inside each
/// crate": a line `lightlab-NAME` starts a crate (any other line at the margin ends it), and
/// each line indented by two spaces names a module (`mesh/`, `gl_code.rs`) as its first word.
fn drawn_layers(doc: &str) -> BTreeMap<String, Vec<String>> {
    let block = super::crate_graph::fenced_block_after(doc, "## The layers inside each crate")
        .unwrap_or_else(|e| panic!("docs/architecture.md: {e}"));
    let mut out: BTreeMap<String, Vec<String>> = BTreeMap::new();
    let mut current = None;
    for line in block.lines() {
        if !line.starts_with(' ') && !line.is_empty() {
            current = line.strip_prefix("lightlab-").map(|n| n.trim().to_string());
        } else if let (Some(c), Some(rest)) = (&current, line.strip_prefix("  "))
            && !rest.starts_with(' ')
            && let Some(word) = rest.split_whitespace().next()
        {
            let module = word.trim_end_matches('/').trim_end_matches(".rs");
            out.entry(c.clone()).or_default().push(module.to_string());
        }
    }
    out
}

#[test]
fn the_architecture_drawing_has_each_crates_layers_in_order() {
    let doc = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/architecture.md"))
        .expect("docs/architecture.md");
    let drawn = drawn_layers(&doc);
    for (name, layers) in CRATES {
        let table: Vec<String> = layers
            .iter()
            .flat_map(|(_, modules)| modules.iter().map(|m| m.to_string()))
            .collect();
        assert_eq!(
            drawn.get(*name),
            Some(&table),
            "docs/architecture.md draws lightlab-{name}'s modules (left) other than tests/core/layers.rs's table (right)"
        );
    }
}
