//! Editing as a teacher does: linked colour channels, exponents that drag on a
//! logarithmic scale to 1e4 and beyond, and values OpenGL refuses kept through a switch of
//! model and back.

use crate::common;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use lightlab::app::App;
use lightlab::fields::Cell;
use lightlab::shading::{Model, Rgb};

fn harness() -> Harness<'static, App> {
    common::explorer(1280.0, 800.0)
}

/// Presses the command view's cell `cell` and drags it `up` points upwards, 10 points a step.
fn drag_cell(h: &mut Harness<'static, App>, cell: Cell, up: f32) {
    let start = h
        .state()
        .command
        .cell_rects
        .get(&cell)
        .expect("the cell is shown")
        .center();
    h.hover_at(start);
    h.step();
    h.drag_at(start);
    h.step();
    let steps = (up.abs() / 10.0).ceil().max(1.0) as usize;
    for k in 1..=steps {
        h.hover_at(start - egui::vec2(0.0, up * k as f32 / steps as f32));
        h.step();
    }
    h.drop_at(start - egui::vec2(0.0, up));
    h.run();
}

/// Presses and releases the pointer at `pos`.
fn click_at(h: &mut Harness<'static, App>, pos: egui::Pos2) {
    h.hover_at(pos);
    h.step();
    h.drag_at(pos);
    h.step();
    h.drop_at(pos);
    h.run();
}

#[test]
fn linked_channels_move_together_and_unlinked_ones_alone() {
    let mut h = harness();
    h.run();
    assert_eq!(h.state().state.scene.material.diffuse, Rgb::splat(0.8));
    // Grey, so linked by default: 10 points up at Nate's 0.01 moves all three channels.
    drag_cell(&mut h, Cell::MatDiffuse(1), 10.0);
    let kd = h.state().state.scene.material.diffuse;
    assert!((kd - Rgb::splat(0.9)).abs().max_element() < 1e-9, "{kd}");
    // Unlinked: the red channel alone.
    let switch = h
        .state()
        .command
        .link_rects
        .get(&Cell::MatDiffuse(0))
        .expect("kd's link")
        .center();
    click_at(&mut h, switch);
    drag_cell(&mut h, Cell::MatDiffuse(0), -20.0);
    let kd = h.state().state.scene.material.diffuse;
    assert!((kd - Rgb::new(0.7, 0.9, 0.9)).abs().max_element() < 1e-9, "{kd}");
    // Linked again, a tint stays a tint: each channel moves by the same amount.
    click_at(&mut h, switch);
    drag_cell(&mut h, Cell::MatDiffuse(2), 10.0);
    let kd = h.state().state.scene.material.diffuse;
    assert!((kd - Rgb::new(0.8, 1.0, 1.0)).abs().max_element() < 1e-9, "{kd}");
}

#[test]
fn a_textbook_shininess_of_150_survives_a_switch_to_opengl_and_back() {
    let mut h = harness();
    h.state_mut().state.scene.material.shininess = 150.0;
    h.run();
    h.get_by_label("OpenGL").click();
    // A few frames with the material tab's widgets (0 to 128 in OpenGL) and the command view drawn.
    for _ in 0..3 {
        h.run();
    }
    assert_eq!(h.state().state.scene.model, Model::OpenGl);
    assert_eq!(h.state().state.scene.material.shininess, 150.0);
    // Said where it is shown: beyond OpenGL's range, and what OpenGL would do.
    h.get_by_label_contains("150 is beyond OpenGL's 0 to 128");
    h.get_by_label("Textbook").click();
    h.run();
    assert_eq!(h.state().state.scene.model, Model::Textbook);
    assert_eq!(h.state().state.scene.material.shininess, 150.0);
}

#[test]
fn exponents_drag_on_a_log_scale_past_1e4() {
    let mut h = harness();
    h.state_mut().state.scene.material.shininess = 100.0;
    h.run();
    // ln(1 + ns) grows by 0.03 a point: 160 points from 100 give about 12,000.
    drag_cell(&mut h, Cell::Shininess, 160.0);
    let ns = h.state().state.scene.material.shininess;
    assert!(ns >= 1e4, "{ns}");
    let want = (101f64.ln() + 160.0 * lightlab::fields::LOG_STEP).exp() - 1.0;
    assert!((ns - want).abs() <= 0.005, "{ns} vs {want}");
}
