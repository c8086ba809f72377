//! The explorer at the UI scales a projector needs, on a 1280×800 window (egui_kittest,
//! wgpu): nothing in the top bar is cut off, the screen view keeps a usable share of the
//! width (the command view steps aside, and says so, when there is no room for it), and the
//! status message is shortened rather than run into the figures beside it.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use lightlab::app::{App, UiState};

/// The window is 1280×800 pixels whatever the scale, as on a projector.
fn at_scale(scale: f32) -> Harness<'static, App> {
    let state = UiState {
        ui_scale: scale,
        ..UiState::default()
    };
    let size = egui::vec2(1280.0, 800.0) / scale;
    let mut h = Harness::builder()
        .with_size(size)
        .wgpu()
        .build_eframe(move |cc| App::with_state(&cc.egui_ctx, cc.wgpu_render_state.as_ref(), state.clone()));
    h.state_mut().status_bar.show_timings = false;
    h.run();
    h
}

fn window(h: &Harness<'_, App>) -> egui::Rect {
    h.ctx.content_rect()
}

#[test]
fn every_top_bar_control_is_on_screen_at_every_scale() {
    for scale in [1.0, 1.25, 1.5, 2.0] {
        let h = at_scale(scale);
        let win = window(&h);
        for label in ["Help", "Reset", "Present", "Instruments"] {
            let r = h.get_by_label(label).rect();
            assert!(
                win.contains_rect(r),
                "{scale}: {label} at {r:?} is outside the window {win:?}"
            );
        }
        let opengl = h.get_by_label("OpenGL").rect();
        let ui_label = h.get_by_label("UI").rect();
        assert!(
            !opengl.intersects(ui_label),
            "{scale}: OpenGL {opengl:?} and UI {ui_label:?} overlap"
        );
    }
}

#[test]
fn the_screen_view_keeps_its_room_and_the_command_view_steps_aside() {
    // 1280×800 at 100 % and 125 % (the latter is also a 1024×640 window at 100 %): the command
    // view is beside the graphics, which keep at least 300 points even though the command
    // view's default width (470) would leave them less.
    for scale in [1.0, 1.25] {
        let h = at_scale(scale);
        assert!(
            !h.state().command.hidden,
            "{scale}: the command view fits beside the graphics"
        );
        assert!(
            !h.state().command.cell_rects.is_empty(),
            "{scale}: the command view was drawn"
        );
        let screen = h.state().screen.rect.expect("the screen view was drawn");
        assert!(screen.width() >= 299.0, "{scale}: {screen:?}");
    }
    // 150 % and 200 %: no room for both; the command view steps aside, the screen view keeps
    // more than half of what the controls panel leaves.
    for scale in [1.5, 2.0] {
        let h = at_scale(scale);
        let win = window(&h);
        let screen = h.state().screen.rect.expect("the screen view was drawn");
        assert!(
            screen.width() >= 0.4 * win.width(),
            "{scale}: the screen view is {} of {} points wide",
            screen.width(),
            win.width()
        );
        assert!(h.state().command.hidden, "{scale}: the command view should step aside");
        assert!(
            h.state().command.cell_rects.is_empty(),
            "{scale}: the command view was drawn anyway"
        );
    }
}

#[test]
fn a_long_status_message_is_shortened_not_overlapped() {
    let mut h = at_scale(2.0);
    h.state_mut().status =
        "Ready. F1 or ? shows the keyboard shortcuts, and this message goes on for a good while longer".into();
    h.run();
    let figures = h.get_by_label_contains("triangles").rect();
    let status = h.get_by_label_contains("Ready.").rect();
    assert!(
        status.right() <= figures.left() + 1.0,
        "status {status:?} runs into {figures:?}"
    );
    assert!(window(&h).contains_rect(figures), "{figures:?}");
}

#[test]
fn the_help_window_and_the_instruments_dock_fit_at_150_percent() {
    use egui::accesskit::Role;
    let mut h = at_scale(1.5);
    let win = window(&h);
    h.key_press(egui::Key::F1);
    h.run();
    let help: Vec<egui::Rect> = h.query_all_by_role(Role::Window).map(|n| n.rect()).collect();
    assert_eq!(help.len(), 1, "{help:?}");
    assert!(win.contains_rect(help[0]), "help {:?} outside {win:?}", help[0]);
    h.key_press(egui::Key::Escape);
    h.state_mut().instruments.state.open = true;
    h.run();
    // The instruments are docked: inside the window, and the screen view beside them, uncovered.
    let dock = h.state().instruments.panel_rect().expect("the dock was drawn");
    assert!(win.contains_rect(dock), "the dock {dock:?} outside {win:?}");
    let screen = h.state().screen.rect.expect("the screen view was drawn");
    assert!(
        screen.intersect(dock).height() <= 0.5 || screen.intersect(dock).width() <= 0.5,
        "the dock {dock:?} covers the screen view {screen:?}"
    );
    assert!(screen.height() >= 100.0, "the screen view keeps some room: {screen:?}");
}

#[test]
fn a_lesson_at_150_percent_leaves_the_graphics_room_and_its_buttons_apart() {
    let mut h = at_scale(1.5);
    h.state_mut().open_shipped_lesson().expect("the shipped lesson");
    h.run();
    let win = window(&h);
    let screen = h.state().screen.rect.expect("the screen view was drawn");
    assert!(
        screen.width() >= 240.0,
        "the screen view beside the lesson is {screen:?}"
    );
    let next = h.get_by_label("Next →").rect();
    let close = h.get_by_label("Close lesson").rect();
    assert!(!next.intersects(close), "Next {next:?} and Close {close:?} overlap");
    assert!(
        win.contains_rect(close) && win.contains_rect(next),
        "{next:?} {close:?} outside {win:?}"
    );
    let status = h.get_by_label_contains("triangles").rect();
    assert!(
        !close.intersects(status),
        "Close {close:?} runs under the status bar {status:?}"
    );
}
