//! The explorer's accessibility tree (what AccessKit hands a screen reader): every button,
//! slider, number field (spin button), check box, radio button, combo box and text field has
//! a name, in every state a user reaches; and "Copy as C" copies what `lightlab code` prints.

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use lightlab::app::App;
use lightlab::app::instruments::InstrumentTab;
use lightlab::app::state::Tab;

use crate::common::explorer;

/// The roles a user operates: each must have a name.
const INTERACTIVE: [Role; 9] = [
    Role::Button,
    Role::DefaultButton,
    Role::Slider,
    Role::SpinButton,
    Role::CheckBox,
    Role::RadioButton,
    Role::ComboBox,
    Role::TextInput,
    Role::Switch,
];

/// `node`'s place in the tree: the roles and names of its ancestors, outermost first.
fn path(node: &egui_kittest::Node<'_>) -> String {
    let mut parts = Vec::new();
    let mut at = node.accesskit_node().parent();
    while let Some(n) = at {
        let name = n.label().unwrap_or_default();
        parts.push(if name.is_empty() {
            format!("{:?}", n.role())
        } else {
            format!("{:?} \"{name}\"", n.role())
        });
        at = n.parent();
    }
    parts.reverse();
    parts.join(" > ")
}

/// Every interactive node of the harness's tree without a name, as "role at path (value)".
fn unnamed(h: &Harness<'_, App>) -> Vec<String> {
    h.query_all(egui_kittest::kittest::by().predicate(|n| INTERACTIVE.contains(&n.role())))
        .filter(|n| {
            let a = n.accesskit_node();
            a.label().is_none_or(|l| l.trim().is_empty())
        })
        .map(|n| {
            let a = n.accesskit_node();
            let value = a.value().map(|v| format!(" (value {v:?})")).unwrap_or_default();
            format!("{:?} at {}{value}", a.role(), path(&n))
        })
        .collect()
}

/// How many interactive nodes the tree has (the walk must see the widgets at all).
fn interactive_count(h: &Harness<'_, App>) -> usize {
    h.query_all(egui_kittest::kittest::by().predicate(|n| INTERACTIVE.contains(&n.role())))
        .count()
}

/// Runs a few frames and records the state's offenders under `state`.
fn check(h: &mut Harness<'_, App>, state: &str, offenders: &mut Vec<String>) {
    h.run_steps(3);
    let n = interactive_count(h);
    assert!(
        n >= 10,
        "{state}: only {n} interactive widgets in the accessibility tree"
    );
    offenders.extend(unnamed(h).into_iter().map(|o| format!("{state}: {o}")));
}

#[test]
fn every_interactive_widget_of_the_explorer_has_an_accessible_name() {
    let mut h = explorer(1280.0, 800.0);
    let mut offenders = Vec::new();
    check(&mut h, "default", &mut offenders);
    for tab in Tab::ALL {
        h.state_mut().state.tab = tab;
        check(&mut h, &format!("left panel {}", tab.title()), &mut offenders);
    }
    h.state_mut().state.tab = Tab::default();
    h.state_mut().instruments.state.open = true;
    for tab in InstrumentTab::ALL {
        h.state_mut().instruments.state.tab = tab;
        check(&mut h, &format!("instruments {}", tab.title()), &mut offenders);
    }
    h.state_mut().instruments.state.open = false;
    h.state_mut().open_shipped_lesson().expect("the shipped lesson opens");
    check(&mut h, "lesson open", &mut offenders);
    let exercises = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/lessons/illumination-exercises");
    h.state_mut().open_lesson(&exercises).expect("the exercises open");
    check(&mut h, "exercise open", &mut offenders);
    offenders.sort();
    offenders.dedup();
    assert!(
        offenders.is_empty(),
        "{} unnamed widgets (role at path):\n{}",
        offenders.len(),
        offenders.join("\n")
    );
}

/// The text the last frames asked egui to put on the clipboard.
fn copied(h: &Harness<'_, App>) -> Option<String> {
    h.output().platform_output.commands.iter().rev().find_map(|c| match c {
        egui::OutputCommand::CopyText(t) => Some(t.clone()),
        _ => None,
    })
}

#[test]
fn copy_as_c_copies_what_lightlab_code_prints_for_the_scene_shown() {
    let mut h = explorer(1280.0, 800.0);
    h.state_mut()
        .open_shipped("nate-lightmaterial")
        .expect("a shipped scene");
    h.run_steps(2);
    h.get_by_label("Copy as C").click();
    h.step();
    let got = copied(&h).expect("Copy as C put text on the clipboard");
    let scene = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/nate-lightmaterial.toml");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_lightlab"))
        .arg("code")
        .arg(&scene)
        .output()
        .expect("lightlab code runs");
    assert!(
        out.status.success(),
        "lightlab code failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let want = String::from_utf8(out.stdout).expect("UTF-8");
    assert_eq!(got, want);
    assert!(got.contains("lightlab scene nate-lightmaterial.toml") && got.contains("glMaterialf"));

    // The shortcut copies the same text, and an edit shows up in the copy.
    h.state_mut().state.scene.material.shininess = 77.0;
    h.run_steps(2);
    // The key's frame is the last one stepped, so its output holds the copy.
    let mods = egui::Modifiers::COMMAND | egui::Modifiers::SHIFT;
    h.event(egui::Event::ModifiersChanged(mods));
    h.event(egui::Event::Key {
        key: egui::Key::C,
        pressed: true,
        modifiers: mods,
        repeat: false,
        physical_key: None,
    });
    h.step();
    let edited = copied(&h).expect("Ctrl+Shift+C put text on the clipboard");
    h.key_up_modifiers(mods, egui::Key::C);
    h.step();
    assert_ne!(edited, want, "the edit of the shininess is in the copy");
    assert!(edited.contains("77"), "{edited}");
}
