//! The panels' widgets of scene fields write through the table of fields and only where the
//! locks let them: dragged, a free field's widget changes that field alone and a locked one's
//! changes nothing, in the Material tab on its own (no shell to put a locked field back) and
//! in the explorer with an exercise open (where no locked write is even attempted: the shell
//! reports any it has to put back). A colour the loader takes above 1 is shown, not clamped,
//! and a preset chosen writes every one of its values.

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use lightlab::app::Tab;
use lightlab::app::panels::material;
use lightlab::fields::{FieldPath, Locks, MaterialField};
use lightlab::lesson;
use lightlab::scene::Scene;
use lightlab::shading::Rgb;

use crate::common;

/// The scene and the locks the Material tab is drawn with.
struct Tab1 {
    scene: Scene,
    locks: Locks,
}

/// The Material tab alone, with only `free` free.
fn material_tab(free: Vec<FieldPath>) -> Harness<'static, Tab1> {
    let state = Tab1 {
        scene: Scene::default(),
        locks: Locks::new(Some(free)),
    };
    Harness::builder()
        .with_size(egui::vec2(420.0, 520.0))
        .build_ui_state(|ui, t: &mut Tab1| material::show(ui, &mut t.scene, &t.locks), state)
}

/// Presses at `at`, moves `dx` points right in steps of 4, drops; runs `each` after each step.
fn drag_right<S>(h: &mut Harness<'_, S>, at: egui::Pos2, dx: f32, mut each: impl FnMut(&Harness<'_, S>)) {
    h.hover_at(at);
    h.step();
    h.drag_at(at);
    h.step();
    let steps = (dx / 4.0).ceil() as usize;
    for k in 1..=steps {
        h.hover_at(at + egui::vec2(4.0 * k as f32, 0.0));
        h.step();
        each(h);
    }
    h.drop_at(at + egui::vec2(dx, 0.0));
    h.run();
}

#[test]
fn a_locked_field_row_writes_nothing_when_dragged_and_a_free_one_writes_its_field_alone() {
    let kd = FieldPath::Material(MaterialField::Diffuse);
    let mut h = material_tab(vec![kd]);
    h.run();
    let start = h.state().scene.clone();
    // ns is locked: its slider and its number stay put through a drag.
    let mut moved = false;
    for role in [Role::Slider, Role::SpinButton] {
        let at = h.get_by_role_and_label(role, "ns").rect().center();
        drag_right(&mut h, at, 60.0, |h| moved |= h.state().scene != start);
    }
    assert!(!moved, "a locked widget wrote the scene during its drag");
    assert_eq!(h.state().scene, start, "a locked widget wrote the scene");
    // ks is locked too; kd is free.
    let at = h.get_by_label("ks R").rect().center();
    drag_right(&mut h, at, 40.0, |_| {});
    assert_eq!(h.state().scene, start, "ks moved");
    let at = h.get_by_label("kd R").rect().center();
    drag_right(&mut h, at, 40.0, |_| {});
    let s = &h.state().scene;
    assert_ne!(s.material.diffuse, start.material.diffuse, "the free kd did not move");
    assert_eq!(
        lightlab::fields::locked_changes(&start, s, &[]),
        vec![kd],
        "the drag of kd wrote another field"
    );
}

#[test]
fn a_locked_slider_in_an_exercise_does_not_move_and_no_locked_write_is_attempted() {
    let mut h = common::explorer(1280.0, 800.0);
    let dir = lesson::shipped_dir().join("illumination-exercises");
    h.state_mut().open_lesson(&dir).expect("the exercises open");
    h.state_mut().lesson_go(0); // Exercise 1: only kd is free.
    h.state_mut().state.tab = Tab::Material;
    h.run();
    h.state_mut().status.clear();
    let start = h.state().state.scene.clone();
    let at = h.get_by_role_and_label(Role::Slider, "ns").rect().center();
    drag_right(&mut h, at, 80.0, |_| {});
    assert_eq!(h.state().state.scene, start, "the locked ns moved");
    assert!(
        !h.state().status.contains("is locked"),
        "the panel wrote a locked field (the shell put it back): {}",
        h.state().status
    );
}

#[test]
fn a_colour_above_one_is_shown_as_it_is_not_clamped_by_its_widget() {
    // The loader and the command view take channels to 1000; so does the Material tab.
    let mut h = material_tab(Vec::new());
    h.state_mut().locks = Locks::default();
    h.state_mut().scene.material.diffuse = Rgb::new(2.0, 0.5, 0.5);
    h.run();
    assert_eq!(h.state().scene.material.diffuse, Rgb::new(2.0, 0.5, 0.5));
    h.get_by_label("kd R");
}

#[test]
fn a_preset_chosen_in_the_material_tab_writes_its_every_value_and_its_name() {
    let mut h = material_tab(Vec::new());
    h.state_mut().locks = Locks::default();
    h.run();
    h.get_by_role(Role::ComboBox).click();
    h.run();
    let preset = lightlab::scene::presets::find("brass").expect("brass is a preset");
    h.get_by_label("brass").click();
    h.run();
    let s = &h.state().scene;
    assert_eq!(s.material, preset.material, "the preset's values were not all written");
    assert_eq!(s.material_preset.as_deref(), Some("brass"));
}
