//! Undo and redo in the explorer, driven through its widgets and keys with egui_kittest
//! (wgpu): each edit is a step, the screen view follows, Reset and opening a scene can be
//! undone, a new edit drops the redo steps, and a text field keeps Ctrl+Z to itself.

use crate::common;
use egui::accesskit::Role;
use egui::{Key, Modifiers};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use lightlab::app::App;
use lightlab::shading::LightKind;

fn harness() -> Harness<'static, App> {
    let mut h = common::explorer(1280.0, 800.0);
    h.run();
    h
}

/// Lets the scene stay put for a second of simulated time (4 steps of 0.25 s), longer than
/// `history::STABLE_SECONDS`, so the last change becomes an undo point.
fn settle(h: &mut Harness<'_, App>) {
    h.run_steps(4);
    h.run();
}

fn press(h: &mut Harness<'_, App>, modifiers: Modifiers, key: Key) {
    h.key_press_modifiers(modifiers, key);
    h.run();
}

fn pixels(h: &Harness<'_, App>) -> Vec<u8> {
    h.state()
        .viewport
        .read_rgb8()
        .expect("the viewport was rendered on the GPU")
        .2
}

fn is_point(h: &Harness<'_, App>) -> bool {
    matches!(h.state().state.scene.lights[0].kind, LightKind::Point { .. })
}

#[test]
fn undo_and_redo_walk_through_the_edits_and_the_view_follows() {
    let mut h = harness();
    let ns0 = h.state().state.scene.material.shininess;
    let px0 = pixels(&h);
    h.get_by_role_and_label(Role::SpinButton, "ns").set_value_accesskit(4.0);
    settle(&mut h);
    let px1 = pixels(&h);
    assert_ne!(px0, px1, "the edit changed nothing on screen");
    h.get_by_label("Lights").click();
    h.run();
    h.get_by_label("Directional").click();
    settle(&mut h);
    assert!(!is_point(&h));
    assert!(h.state().history.can_undo(&h.state().state));

    press(&mut h, Modifiers::COMMAND, Key::Z);
    assert!(is_point(&h), "the light kind came back");
    assert_eq!(
        h.state().state.scene.material.shininess,
        4.0,
        "only the last edit was undone"
    );
    assert_eq!(pixels(&h), px1, "the screen view shows the undone scene");
    assert!(h.state().status.starts_with("Undone"), "{}", h.state().status);

    press(&mut h, Modifiers::COMMAND, Key::Z);
    assert_eq!(h.state().state.scene.material.shininess, ns0);
    assert_eq!(pixels(&h), px0);
    assert!(!h.state().history.can_undo(&h.state().state));
    press(&mut h, Modifiers::COMMAND, Key::Z);
    assert_eq!(h.state().status, "Nothing to undo");
    assert_eq!(h.state().state.scene.material.shininess, ns0);

    press(&mut h, Modifiers::COMMAND | Modifiers::SHIFT, Key::Z);
    assert_eq!(h.state().state.scene.material.shininess, 4.0);
    assert!(is_point(&h));
    press(&mut h, Modifiers::COMMAND, Key::Y);
    assert!(!is_point(&h), "Ctrl+Y redoes as well");
    press(&mut h, Modifiers::COMMAND, Key::Y);
    assert_eq!(h.state().status, "Nothing to redo");

    // After undoing, a new edit takes the place of the steps that were undone.
    press(&mut h, Modifiers::COMMAND, Key::Z);
    h.get_by_label("Spot").click();
    settle(&mut h);
    assert!(!h.state().history.can_redo(&h.state().state));
    press(&mut h, Modifiers::COMMAND | Modifiers::SHIFT, Key::Z);
    assert!(
        matches!(h.state().state.scene.lights[0].kind, LightKind::Spot { .. }),
        "the undone directional step is gone"
    );
}

#[test]
fn reset_and_opening_a_scene_are_steps_that_can_be_undone() {
    let mut h = harness();
    // An edit followed at once by `r` (no time to settle) is still kept.
    h.get_by_role_and_label(Role::SpinButton, "ns").set_value_accesskit(7.0);
    h.step();
    assert_eq!(h.state().state.scene.material.shininess, 7.0);
    press(&mut h, Modifiers::NONE, Key::R);
    assert_ne!(h.state().state.scene.material.shininess, 7.0, "r resets");
    assert!(h.state().status.contains("Ctrl+Z undoes"), "{}", h.state().status);
    press(&mut h, Modifiers::COMMAND, Key::Z);
    assert_eq!(
        h.state().state.scene.material.shininess,
        7.0,
        "the edit lost to the reset is back"
    );

    let edited = h.state().state.scene.clone();
    h.state_mut().open_shipped("three-lights").expect("three-lights");
    h.state_mut().state.selected_light = 2;
    settle(&mut h);
    assert_eq!(h.state().state.scene.lights.len(), 3);
    press(&mut h, Modifiers::COMMAND, Key::Z);
    assert_eq!(
        h.state().state.scene,
        edited,
        "the scene before opening, edits included"
    );
    assert_eq!(h.state().state.scene_name, "default");
    assert_eq!(
        h.state().state.selected_light,
        0,
        "the selection is clamped to the lights there are"
    );
    press(&mut h, Modifiers::COMMAND | Modifiers::SHIFT, Key::Z);
    assert_eq!(h.state().state.scene_name, "three-lights");
    assert_eq!(
        h.state().state.home_scene.lights.len(),
        3,
        "r resets to the reopened scene"
    );
}

#[test]
fn ctrl_z_in_a_text_field_leaves_the_scene_alone() {
    let mut h = harness();
    h.get_by_role_and_label(Role::SpinButton, "ns").set_value_accesskit(9.0);
    settle(&mut h);
    h.get_by_label("Files").click();
    h.run();
    let field = h
        .get_all_by_role(Role::TextInput)
        .next()
        .expect("a text field in the Files tab");
    field.focus();
    h.run();
    assert!(h.state().history.can_undo(&h.state().state));
    press(&mut h, Modifiers::COMMAND, Key::Z);
    assert_eq!(
        h.state().state.scene.material.shininess,
        9.0,
        "Ctrl+Z went to the text field"
    );
}
