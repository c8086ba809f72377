//! The workspace's crates and their arrows, as `docs/architecture.md` draws them, are the
//! crates and arrows of `cargo metadata`: the drawing cannot drift from the manifests. And the
//! model crate, the bottom layer, builds without wgpu, egui or eframe.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;
use std::process::Command;

/// Crate → the workspace crates it depends on (normal dependencies, optional ones included).
type Graph = BTreeMap<String, BTreeSet<String>>;

/// The crates that must never be a dependency of the model crate.
const NOT_IN_THE_MODEL: [&str; 6] = ["wgpu", "egui", "eframe", "egui-wgpu", "rfd", "winit"];

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// `cargo metadata --no-deps` of the workspace.
fn metadata() -> serde_json::Value {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(cargo)
        .args(["metadata", "--format-version", "1", "--no-deps", "--offline"])
        .current_dir(root())
        .output()
        .expect("cargo metadata runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).expect("cargo metadata prints JSON")
}

/// The arrows between the workspace's crates, from the manifests.
fn manifest_graph(meta: &serde_json::Value) -> Graph {
    let packages = meta["packages"].as_array().expect("packages");
    let names: BTreeSet<String> = packages
        .iter()
        .map(|p| p["name"].as_str().expect("name").to_string())
        .collect();
    packages
        .iter()
        .map(|p| {
            let to = p["dependencies"]
                .as_array()
                .expect("dependencies")
                .iter()
                .filter(|d| d["kind"].is_null())
                .filter_map(|d| d["name"].as_str())
                .filter(|d| names.contains(*d))
                .map(str::to_string)
                .collect();
            (p["name"].as_str().expect("name").to_string(), to)
        })
        .collect()
}

/// The drawing: the fenced block after the heading `## The crates` of `text`, one line a
/// crate, `NAME → A, B` or `NAME (uses no other crate)`; the text after two spaces following
/// the arrows is a comment.
fn drawn_graph(text: &str) -> Result<Graph, String> {
    let block = fenced_block_after(text, "## The crates")?;
    let mut graph = Graph::new();
    for line in block.lines().filter(|l| !l.trim().is_empty()) {
        let (name, rest) = line.split_once(char::is_whitespace).unwrap_or((line, ""));
        let rest = rest.trim();
        let to: BTreeSet<String> = if rest.starts_with("(uses no other crate)") {
            BTreeSet::new()
        } else {
            let arrows = rest
                .strip_prefix('→')
                .ok_or_else(|| format!("`{line}`: neither `→ A, B` nor `(uses no other crate)`"))?;
            let arrows = arrows.split("  ").next().unwrap_or_default();
            arrows
                .split(',')
                .map(|s| s.trim().to_string())
                .filter(|s| !s.is_empty())
                .collect()
        };
        if graph.insert(name.to_string(), to).is_some() {
            return Err(format!("{name} is drawn twice"));
        }
    }
    Ok(graph)
}

/// The first fenced block after the heading line `heading` of the Markdown `text`.
pub fn fenced_block_after<'a>(text: &'a str, heading: &str) -> Result<&'a str, String> {
    let after = text
        .split_once(&format!("\n{heading}\n"))
        .ok_or_else(|| format!("no heading `{heading}`"))?
        .1;
    let block = after
        .split_once("```\n")
        .ok_or_else(|| format!("no fenced block after `{heading}`"))?
        .1;
    Ok(block
        .split_once("```")
        .ok_or_else(|| format!("the fenced block after `{heading}` does not end"))?
        .0)
}

#[test]
fn the_architecture_drawing_is_the_manifests_graph() {
    let meta = metadata();
    let from_manifests = manifest_graph(&meta);
    let doc = std::fs::read_to_string(root().join("docs/architecture.md")).expect("docs/architecture.md");
    let drawn = drawn_graph(&doc).unwrap_or_else(|e| panic!("docs/architecture.md: {e}"));
    assert_eq!(
        drawn, from_manifests,
        "docs/architecture.md's crates (left) are not cargo metadata's (right)"
    );
    // The layers hold: the model at the bottom, the explorer above teaching above rendering.
    assert!(from_manifests["lightlab-model"].is_empty());
    assert!(from_manifests["lightlab-app"].contains("lightlab-teach"));
    assert!(from_manifests["lightlab-teach"].contains("lightlab-render"));
}

#[test]
fn the_model_crate_has_no_renderer_or_window_crate() {
    let meta = metadata();
    let model = meta["packages"]
        .as_array()
        .expect("packages")
        .iter()
        .find(|p| p["name"] == "lightlab-model")
        .expect("the model crate is a member");
    let deps: Vec<&str> = model["dependencies"]
        .as_array()
        .expect("dependencies")
        .iter()
        .filter_map(|d| d["name"].as_str())
        .collect();
    for banned in NOT_IN_THE_MODEL {
        assert!(!deps.contains(&banned), "lightlab-model depends on {banned}: {deps:?}");
    }
}

#[test]
fn a_drawing_that_differs_from_the_manifests_is_found() {
    let doc = "# A\n\n## The crates\n\n```\nlightlab-render → lightlab-model  the renderers\nlightlab-model (uses no other crate)\n```\n";
    let g = drawn_graph(doc).expect("reads");
    assert_eq!(g["lightlab-render"], BTreeSet::from(["lightlab-model".to_string()]));
    assert!(g["lightlab-model"].is_empty());
    let wrong = doc.replace("→ lightlab-model", "→ lightlab-model, lightlab-app");
    assert_ne!(drawn_graph(&wrong).expect("reads"), g);
    assert!(drawn_graph("## The crates\n```\nx y\n```\n").is_err());
}
