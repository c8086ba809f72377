//! The lesson room: with a lesson open on a classroom window (1280×800, and 1920×1080 at a
//! UI scale of 150 %) the screen view, the command view and the step's text are on screen at
//! once; side-panel widths set by dragging their edges survive presentation mode, UI scale
//! changes and a restart; a hidden command view says so and offers only remedies that work;
//! Save never writes into a lesson or the shipped content; a replaced edited scene comes back
//! with one click, the step shown matching the scene; and the start-up options put the
//! explorer on a lesson's step.

use crate::common;

use egui::{Key, Rect, Vec2};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use lightlab::app::{App, StartOptions, Tab, UiState};
use lightlab::lesson;

/// The explorer on a `pixels` window at UI scale `scale` (the window is `pixels / scale`
/// points), starting from `state`.
fn room(pixels: Vec2, scale: f32, state: UiState) -> Harness<'static, App> {
    let state = UiState {
        ui_scale: scale,
        ..state
    };
    let mut h = Harness::builder()
        .with_size(pixels / scale)
        .wgpu()
        .build_eframe(move |cc| App::with_state(&cc.egui_ctx, cc.wgpu_render_state.as_ref(), state.clone()));
    h.state_mut().status_bar.show_timings = false;
    h.run();
    h
}

/// The smallest the three must be on screen: the command view (as wide as its narrowest,
/// tall enough for the material and a light), the screen view, and the lesson's text.
const COMMAND_MIN: Vec2 = Vec2::new(320.0, 400.0);
const SCREEN_MIN: Vec2 = Vec2::new(300.0, 240.0);
const TEXT_MIN: Vec2 = Vec2::new(280.0, 200.0);

fn at_least(what: &str, r: Option<Rect>, min: Vec2, win: Rect, at: &str) -> Rect {
    let r = r.unwrap_or_else(|| panic!("{at}: the {what} was not drawn"));
    assert!(
        r.width() >= min.x - 0.5 && r.height() >= min.y - 0.5,
        "{at}: the {what} is {:.0}×{:.0} points, less than {}×{}",
        r.width(),
        r.height(),
        min.x,
        min.y
    );
    assert!(
        win.expand(0.5).contains_rect(r),
        "{at}: the {what} {r:?} leaves the window {win:?}"
    );
    r
}

#[test]
fn every_shipped_step_keeps_the_command_view_the_screen_view_and_the_text_on_a_classroom_window() {
    let lessons = lesson::shipped();
    assert!(!lessons.is_empty(), "no shipped lesson");
    for (pixels, scale) in [(Vec2::new(1280.0, 800.0), 1.0), (Vec2::new(1920.0, 1080.0), 1.5)] {
        let mut h = room(pixels, scale, UiState::default());
        for dir in &lessons {
            h.state_mut().open_lesson(dir).expect("the shipped lesson opens");
            let len = h.state().lesson.session.as_ref().map_or(0, |s| s.lesson.len());
            for i in 0..len {
                h.state_mut().lesson_go(i);
                h.run();
                let at = format!("{}×{} at {scale}: {} step {}", pixels.x, pixels.y, dir.display(), i + 1);
                let win = h.ctx.content_rect();
                let app = h.state();
                assert!(!app.command.hidden, "{at}: the command view is hidden");
                let c = at_least("command view", app.command.rect, COMMAND_MIN, win, &at);
                let s = at_least("screen view", app.screen.rect, SCREEN_MIN, win, &at);
                let t = at_least("lesson text", app.lesson.text_rect, TEXT_MIN, win, &at);
                for (a, b, what) in [(c, s, "command/screen"), (c, t, "command/text"), (s, t, "screen/text")] {
                    let o = a.intersect(b);
                    assert!(
                        o.width() <= 1.0 || o.height() <= 1.0,
                        "{at}: {what} overlap: {a:?} {b:?}"
                    );
                }
                // The world view keeps a share where there is room for it.
                let w = app.world.rect.unwrap_or_else(|| panic!("{at}: no world view"));
                assert!(
                    w.height() >= 200.0 && w.width() >= 300.0,
                    "{at}: the world view is {w:?}"
                );
            }
        }
    }
}

/// Drags the edge at `x` (the middle of the window's height) by `dx` points.
fn drag_edge(h: &mut Harness<'_, App>, x: f32, dx: f32) {
    let y = h.ctx.content_rect().center().y;
    let at = egui::pos2(x, y);
    h.hover_at(at);
    h.step();
    h.drag_at(at);
    h.step();
    for k in 1..=4 {
        h.hover_at(at + egui::vec2(dx * k as f32 / 4.0, 0.0));
        h.step();
    }
    h.drop_at(at + egui::vec2(dx, 0.0));
    h.run();
    h.remove_cursor();
    h.run();
}

/// The left column's and the command view's widths on screen (`at`: when, for the message).
fn widths(h: &Harness<'_, App>, at: &str) -> (f32, f32) {
    let app = h.state();
    let text = app
        .lesson
        .text_rect
        .unwrap_or_else(|| panic!("{at}: the lesson text is not drawn"));
    let command = app.command.rect.unwrap_or_else(|| {
        panic!(
            "{at}: the command view is not drawn (hidden {}, window {:?}, zoom {}, widths {:?}, views {:?})",
            app.command.hidden,
            h.ctx.content_rect(),
            h.ctx.zoom_factor(),
            app.state.widths,
            app.state.views
        )
    });
    (text.right(), command.width())
}

#[test]
fn widths_set_by_dragging_the_edges_survive_f5_ui_scale_changes_and_a_restart() {
    let mut h = room(Vec2::new(1280.0, 800.0), 1.0, UiState::default());
    h.state_mut().open_shipped_lesson().expect("the shipped lesson");
    h.run();
    let (text_right, command_w) = widths(&h, "at first");
    // The left column's edge is just right of its contents; the command view's is its left.
    let controls = h.state().state.widths;
    assert_eq!(controls.controls, None, "nothing set yet");
    let edge = h.state().lesson.text_rect.expect("text").right() + 4.0;
    drag_edge(&mut h, edge, 50.0);
    let command_left = h.state().command.rect.expect("command").left();
    drag_edge(&mut h, command_left, -40.0);
    let set = h.state().state.widths;
    let (c, m) = (
        set.controls.expect("set by the drag"),
        set.command.expect("set by the drag"),
    );
    let after = widths(&h, "after the drags");
    assert!(
        after.0 >= text_right + 35.0,
        "the left column {after:?} from {text_right}"
    );
    assert!(
        after.1 >= command_w + 30.0,
        "the command view {after:?} from {command_w}"
    );

    // F5 and back: presentation has a lesson panel of its own, the widths stay.
    h.key_press(Key::F5);
    h.run();
    h.key_press(Key::F5);
    h.run();
    assert_eq!(widths(&h, "after F5 twice"), after, "after F5 twice");

    // UI scales at which they cannot fit, then more than fit, then back: to the panels a UI
    // scale is the window's width in points (a 1280-pixel window at 160 % is 800 points, at
    // 70 % 1829), as in `scale.rs`. They come back as set.
    for scale in [1.6, 0.7, 1.0] {
        h.set_size(Vec2::new(1280.0, 800.0) / scale);
        h.run();
        if scale == 1.6 {
            assert!(
                h.state().command.hidden,
                "at 160 % there is no room for the command view"
            );
        }
    }
    assert_eq!(h.state().state.widths, set, "the widths kept");
    let back = widths(&h, "after the scale changes");
    assert!(
        (back.0 - after.0).abs() <= 1.0 && (back.1 - after.1).abs() <= 1.0,
        "after the scale changes {back:?}, set {after:?}"
    );

    // A restart: what eframe stores brings them back.
    let mut mem = common::MemoryStorage::default();
    eframe::App::save(h.state_mut(), &mut mem);
    let saved: UiState = eframe::get_value(&mem, lightlab::app::STORAGE_KEY).expect("stored");
    assert_eq!((saved.widths.controls, saved.widths.command), (Some(c), Some(m)));
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .wgpu()
        .build_eframe(move |cc| App::restored(&cc.egui_ctx, cc.wgpu_render_state.as_ref(), saved.validated()));
    h.run();
    assert_eq!(h.state().state.tab, Tab::Lesson, "the step is shown again");
    let restarted = widths(&h, "after a restart");
    assert!(
        (restarted.0 - after.0).abs() <= 1.0 && (restarted.1 - after.1).abs() <= 1.0,
        "after a restart {restarted:?}, set {after:?}"
    );
}

#[test]
fn a_hidden_command_view_says_so_on_its_button_and_offers_only_remedies_that_work() {
    // 1280×800 at 150 %: 853 points, too narrow for the controls, the graphics and the command view.
    let mut h = room(Vec2::new(1280.0, 800.0), 1.5, UiState::default());
    assert!(h.state().command.hidden);
    h.run();
    let hint = h.state().command.hidden_hint.clone().expect("the view says why");
    h.get_by_label("Command (hidden)");
    assert!(h.query_by_label("Command").is_none(), "the button still reads as shown");
    // The left column cannot give the 127 points missing (it is 360 wide, 300 at least).
    assert!(!hint.contains("narrower"), "{hint}");
    assert!(hint.contains("keys 1 and 2"), "{hint}");
    // The UI scale it names brings the view back.
    let percent: f32 = hint
        .split("UI scale ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no UI scale offered: {hint}"));
    let z = percent / 100.0;
    h.state_mut().state.ui_scale = z;
    h.set_size(Vec2::new(1280.0, 800.0) / z);
    h.run();
    assert!(
        !h.state().command.hidden,
        "at {percent} % the command view is still hidden"
    );
    h.get_by_label("Command");
    // Back at 150 %: keys 1 and 2 leave the command view alone, shown.
    h.state_mut().state.ui_scale = 1.5;
    h.set_size(Vec2::new(1280.0, 800.0) / 1.5);
    h.run();
    assert!(h.state().command.hidden);
    h.key_press(Key::Num1);
    h.key_press(Key::Num2);
    h.run();
    assert!(!h.state().command.hidden);
    assert!(
        !h.state().command.cell_rects.is_empty(),
        "the command view is drawn alone"
    );
}

#[test]
fn a_narrower_left_column_is_offered_where_it_is_enough_and_then_brings_the_command_view_back() {
    // 1000×800 at 100 %: 1000 − 400 (a left column set wide) leaves 600 of the 620 needed.
    let state = UiState {
        widths: lightlab::app::state::Widths {
            controls: Some(400.0),
            command: None,
        },
        ..UiState::default()
    };
    let mut h = room(Vec2::new(1000.0, 800.0), 1.0, state);
    h.run();
    let hint = h.state().command.hidden_hint.clone().expect("hidden");
    assert!(hint.contains("left column 20 points narrower"), "{hint}");
    h.state_mut().state.widths.controls = Some(380.0);
    h.run();
    h.run();
    assert!(!h.state().command.hidden, "20 points narrower and still hidden");
}

/// A copy of the first shipped lesson (from the checkout's `assets/lessons`) in a folder of its
/// own (what Save must not overwrite).
fn lesson_copy() -> (tempfile::TempDir, std::path::PathBuf) {
    let name = lesson::shipped_names().into_iter().next().expect("a shipped lesson");
    let src = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/lessons")
        .join(&name);
    let tmp = tempfile::tempdir().expect("temp dir");
    let dir = tmp.path().join(src.file_name().expect("name"));
    std::fs::create_dir_all(&dir).expect("mkdir");
    for e in std::fs::read_dir(&src).expect("read the lesson") {
        let e = e.expect("entry");
        if e.path().is_file() {
            std::fs::copy(e.path(), dir.join(e.file_name())).expect("copy");
        }
    }
    (tmp, dir)
}

#[test]
fn save_on_a_lesson_step_writes_the_users_own_copy_and_leaves_the_lesson_untouched() {
    let (_tmp, dir) = lesson_copy();
    let own = tempfile::tempdir().expect("own folder");
    let mut h = common::explorer(1280.0, 800.0);
    h.state_mut().run.own_dir = own.path().join("lightlab");
    h.run();
    h.state_mut().open_lesson(&dir).expect("the copy opens");
    h.state_mut().lesson_go(1);
    h.run();
    let step_file = std::path::PathBuf::from(h.state().state.scene_path.clone());
    assert!(
        step_file.starts_with(&dir),
        "the path shown is the step's file: {step_file:?}"
    );
    let before = std::fs::read(&step_file).expect("the step's file");
    h.state_mut().state.scene.material.shininess = 77.0;
    h.run();
    // Ctrl+S, as a student would.
    h.key_press_modifiers(egui::Modifiers::COMMAND, Key::S);
    h.run();
    assert_eq!(
        std::fs::read(&step_file).expect("still there"),
        before,
        "Ctrl+S wrote the lesson"
    );
    // The Files tab's Save button too.
    h.state_mut().state.scene_path = step_file.display().to_string();
    h.state_mut().save_scene(&step_file).expect("refused without an error");
    assert_eq!(
        std::fs::read(&step_file).expect("still there"),
        before,
        "Save wrote the lesson"
    );
    let status = h.state().status.clone();
    assert!(
        status.contains("Not saved") && status.contains("belongs to the open lesson"),
        "{status}"
    );
    // The path is now the user's own copy; saving again writes it there.
    let copy = std::path::PathBuf::from(h.state().state.scene_path.clone());
    assert!(copy.starts_with(own.path()), "{copy:?}");
    assert!(status.contains(&copy.display().to_string()), "{status}");
    h.key_press_modifiers(egui::Modifiers::COMMAND, Key::S);
    h.run();
    let saved = lightlab::scene::load(&copy).expect("the copy is written");
    assert_eq!(saved.material.shininess, 77.0);
    assert_eq!(std::fs::read(&step_file).expect("still there"), before);
}

#[test]
fn save_onto_a_shipped_scene_is_refused_and_nothing_is_written() {
    // The shipped scene lives inside the binary (`shipped:scenes/...`): Save must neither
    // refuse with an error nor write a file of that name anywhere.
    let shipped = lightlab::app::scenes_dir().join("three-lights.toml");
    let own = tempfile::tempdir().expect("own folder");
    let mut h = common::explorer(1280.0, 800.0);
    h.state_mut().run.own_dir = own.path().to_path_buf();
    h.run();
    h.state_mut().state.scene.material.shininess = 3.0;
    h.state_mut().save_scene(&shipped).expect("refused without an error");
    assert!(!shipped.exists(), "Save wrote a file named {shipped:?}");
    assert!(
        h.state().status.contains("shipped with lightlab"),
        "{}",
        h.state().status
    );
    assert_eq!(
        std::path::PathBuf::from(h.state().state.scene_path.clone()),
        own.path().join("three-lights.toml")
    );
}

/// Clicks the notice's Undo.
fn undo_from_notice(h: &mut Harness<'_, App>) {
    let notice = h.state().notice.replaced.clone().expect("the notice is shown");
    assert!(!notice.what.is_empty());
    h.get_by_label_contains("your edited scene was replaced");
    h.get_by_label("Undo").click();
    h.run();
    assert!(h.state().notice.replaced.is_none(), "the notice stays after Undo");
}

#[test]
fn replacing_edited_work_offers_undo_and_the_step_shown_matches_the_scene() {
    let l = lesson::load(&lesson::shipped()[0]).expect("loads");
    let mut h = common::explorer(1280.0, 800.0);
    h.run();
    // An edited scene, then a lesson opened over it.
    h.state_mut().state.scene.material.shininess = 77.0;
    h.run();
    let edited = h.state().state.scene.clone();
    h.state_mut().open_shipped_lesson().expect("opens");
    h.run();
    assert_eq!(h.state().state.scene, l.steps[0].scene);
    undo_from_notice(&mut h);
    assert_eq!(h.state().state.scene, edited, "Undo brings the edited scene back");
    assert!(
        h.state().lesson.session.is_none(),
        "the lesson claims the restored scene"
    );
    assert!(
        h.query_by_label_contains("Step 1 of").is_none(),
        "\"Step 1\" over the restored scene"
    );

    // Inside the lesson: step 2 edited, then → replaces it; Undo goes back to step 2 as edited.
    h.state_mut().open_shipped_lesson().expect("opens");
    h.state_mut().lesson_go(1);
    h.run();
    h.state_mut().state.scene.material.shininess = 33.0;
    h.run();
    let edited = h.state().state.scene.clone();
    h.key_press(Key::ArrowRight);
    h.run();
    assert_eq!(h.state().lesson.session.as_ref().map(|s| s.index), Some(2));
    undo_from_notice(&mut h);
    assert_eq!(h.state().state.scene, edited);
    assert_eq!(h.state().lesson.session.as_ref().map(|s| s.index), Some(1));
    h.get_by_label(&format!("Step 2 of {}", l.len()));
    // Ctrl+Z the same way: back past the opening, to no lesson at all.
    h.key_press_modifiers(egui::Modifiers::COMMAND, Key::Z);
    h.run();
    let shown = h.state().lesson.session.as_ref().map(|s| s.index);
    let scene = h.state().state.scene.clone();
    match shown {
        Some(i) => assert_eq!(scene, l.steps[i].scene, "step {} over another scene", i + 1),
        None => assert!(h.query_by_label_contains("Step 1 of").is_none()),
    }

    // A shipped scene chosen over an edited one, and Reset: the notice, and Undo.
    h.state_mut().state.scene.material.shininess = 5.0;
    h.run();
    let edited = h.state().state.scene.clone();
    h.state_mut().open_shipped("three-lights").expect("opens");
    h.run();
    undo_from_notice(&mut h);
    assert_eq!(h.state().state.scene, edited);
    h.key_press(Key::R);
    h.run();
    assert_ne!(h.state().state.scene, edited);
    undo_from_notice(&mut h);
    assert_eq!(h.state().state.scene, edited);
    // Nothing edited: nothing to announce.
    h.state_mut().open_shipped("three-lights").expect("opens");
    h.run();
    h.state_mut().open_shipped("knot-model").expect("opens");
    h.run();
    assert!(h.state().notice.replaced.is_none(), "an unedited scene was announced");
}

#[test]
fn the_start_up_options_open_the_lesson_at_its_step_in_presentation() {
    let dir = lesson::shipped().into_iter().next().expect("a shipped lesson");
    let l = lesson::load(&dir).expect("loads");
    let options = StartOptions {
        lesson: Some(dir.clone()),
        step: Some(2),
        present: true,
    };
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .wgpu()
        .build_eframe(move |cc| {
            let mut app = App::with_state(&cc.egui_ctx, cc.wgpu_render_state.as_ref(), UiState::default());
            app.run.start = Some(options.clone());
            app
        });
    h.run();
    let s = h.state().lesson.session.as_ref().expect("the lesson is open");
    assert_eq!(s.index, 2);
    assert!(h.state().lesson.presenting);
    assert_eq!(h.state().state.scene, l.steps[2].scene);
    h.get_by_label(&format!("Step 3 of {}", l.len()));

    // A step the lesson does not have: said, naming the steps it has; nothing else changes.
    let mut h = common::explorer(1280.0, 800.0);
    h.run();
    let err = h
        .state_mut()
        .start(&StartOptions {
            lesson: Some(dir),
            step: Some(99),
            present: false,
        })
        .expect_err("no step 100");
    assert!(err[0].contains(&format!("steps 1 to {}", l.len())), "{err:?}");
}

#[test]
fn a_command_view_number_is_reached_with_tab_stepped_with_the_arrows_and_typed_in() {
    use lightlab::fields::Cell;
    let mut h = common::explorer(1280.0, 800.0);
    h.run();
    h.state_mut().state.scene.material.shininess = 40.0;
    h.run();
    let mut presses = 0;
    while h.state().command.focused != Some(Cell::Shininess) {
        h.key_press(Key::Tab);
        h.run();
        presses += 1;
        assert!(presses < 400, "Tab never reached ns");
    }
    let step = |from: f64, n: f64| {
        let s = Cell::Shininess.spec(lightlab::shading::Model::Textbook);
        let p = 10f64.powi(s.decimals as i32 + 2);
        (s.dragged(from, n) * p).round() / p
    };
    h.key_press(Key::ArrowUp);
    h.run();
    let one = step(40.0, 1.0);
    assert_eq!(h.state().state.scene.material.shininess, one, "↑: one of Nate's steps");
    assert_ne!(one, 40.0);
    h.key_press_modifiers(egui::Modifiers::SHIFT, Key::ArrowDown);
    h.run();
    assert_eq!(
        h.state().state.scene.material.shininess,
        step(one, -10.0),
        "Shift+↓: ten"
    );
    assert_eq!(
        h.state().command.focused,
        Some(Cell::Shininess),
        "the arrows kept the focus"
    );
    // Enter, then a value typed in and Enter.
    h.key_press(Key::Enter);
    h.run();
    assert!(h.ctx.text_edit_focused(), "Enter opens the number for typing");
    h.key_press_modifiers(egui::Modifiers::COMMAND, Key::A);
    h.event(egui::Event::Text("12.5".into()));
    h.run();
    h.key_press(Key::Enter);
    h.run();
    h.run();
    assert_eq!(h.state().state.scene.material.shininess, 12.5);
    assert_eq!(
        h.state().command.focused,
        Some(Cell::Shininess),
        "the focus is back on ns"
    );
    // Out of range: clamped to the number's range.
    h.key_press(Key::Enter);
    h.run();
    h.key_press_modifiers(egui::Modifiers::COMMAND, Key::A);
    h.event(egui::Event::Text("-5".into()));
    h.key_press(Key::Enter);
    h.run();
    h.run();
    let min = Cell::Shininess.spec(lightlab::shading::Model::Textbook).min;
    assert_eq!(h.state().state.scene.material.shininess, min);
    // The keys are in the help.
    assert!(
        lightlab::app::HELP_SHORTCUTS
            .iter()
            .any(|(k, v)| k.contains("Tab") && v.contains("Nate's steps")),
        "the help lists the command view's keys"
    );
}

#[test]
fn a_solved_exercise_marks_its_step_and_offers_the_next_and_every_figure_is_explained() {
    for name in lightlab::compare::Check::NAMES {
        let why = lightlab::app::exercise_view::explain_figure(name);
        assert!(!why.starts_with("A figure of"), "{name} has no explanation of its own");
    }
    let dir = lesson::shipped_dir().join("illumination-exercises");
    let l = lesson::load(&dir).expect("the exercises load");
    let target = l.steps[1]
        .exercise
        .as_ref()
        .expect("step 2 is an exercise")
        .target_scene()
        .expect("a target scene")
        .clone();
    let mut h = common::explorer(1280.0, 800.0);
    h.run();
    h.state_mut().open_lesson(&dir).expect("opens");
    h.state_mut().lesson_go(1);
    h.run();
    // Each figure's name tells what it measures on hover.
    let figure = h.get_by_label("max_diff");
    figure.hover();
    h.run();
    h.get_by_label_contains("largest difference between the two images");
    assert!(h.query_by_label("solved").is_none(), "marked before it is solved");
    h.state_mut().state.scene = target;
    h.run();
    h.run();
    assert!(h.state().exercise.solved());
    h.get_by_label("Solved");
    h.get_by_label("solved");
    h.get_by_label("Next step →").click();
    h.run();
    assert_eq!(h.state().lesson.session.as_ref().map(|s| s.index), Some(2));
    assert!(h.state().lesson.solved.contains(&1), "the step is remembered as solved");
}

#[test]
fn the_ns_slider_spans_the_row_and_moves_a_little_a_pixel_without_snapping_to_round_values() {
    use egui::accesskit::Role;
    let mut h = common::explorer(1280.0, 800.0);
    h.state_mut().state.tab = Tab::Material;
    h.run();
    let slider = h.get_by_role_and_label(Role::Slider, "ns").rect();
    assert!(slider.width() >= 180.0, "the ns slider is {slider:?}");
    let at = slider.center();
    h.hover_at(at);
    h.step();
    h.drag_at(at);
    h.run();
    let mut values = vec![h.state().state.scene.material.shininess];
    for k in 1..=3 {
        h.hover_at(at + egui::vec2(k as f32, 0.0));
        h.run();
        values.push(h.state().state.scene.material.shininess);
    }
    h.drop_at(at + egui::vec2(3.0, 0.0));
    h.run();
    // Once the drag is under way (the first move starts it), each pixel moves ns by less
    // than 12 % (a 100-point log slider over 0 to 1e5 moved it by 14 % a pixel).
    assert!(values[1] > 1.0, "{values:?}");
    for w in values[1..].windows(2) {
        assert!(
            w[1] > w[0] && w[1] / w[0] < 1.12,
            "one pixel moved ns from {} to {}: {values:?}",
            w[0],
            w[1]
        );
    }
    // No aiming at round values: each pixel gives a value of its own, not a whole number.
    for v in &values {
        assert!((v - v.round()).abs() > 1e-6, "ns snapped to {v}: {values:?}");
    }
}

#[test]
fn the_views_show_no_hover_tip_while_a_drag_is_under_way() {
    let mut h = common::explorer(1280.0, 800.0);
    h.run();
    let screen = h.state().screen.rect.expect("the screen view");
    let world = h.state().world.rect.expect("the world view");
    let tip = "The lit object as the scene camera sees it";
    // Resting on the screen view shows its tip.
    h.hover_at(screen.center());
    // The harness's clock moves a quarter of a second a step (egui_kittest's step_dt), not
    // with the wall clock: three steps are past egui's half-second tooltip delay.
    for _ in 0..3 {
        h.step();
    }
    h.run();
    assert!(
        h.query_all_by_label_contains(tip).next().is_some(),
        "the tip shows on a rest"
    );
    h.remove_cursor();
    h.run();
    // A drag from an empty part of the world view over the screen view: no tip on the way.
    let from = world.left_bottom() + egui::vec2(40.0, -40.0);
    h.hover_at(from);
    h.step();
    h.drag_at(from);
    h.step();
    for k in 1..=6 {
        h.hover_at(from.lerp(screen.center(), k as f32 / 6.0));
        h.step();
    }
    h.run();
    assert!(
        h.query_all_by_label_contains(tip).next().is_none(),
        "the screen view's tip shows during a drag"
    );
    assert!(
        h.query_all_by_label_contains("The scene from outside").next().is_none(),
        "the world view's tip shows during a drag"
    );
    h.drop_at(screen.center());
    h.run();
}

#[test]
fn a_quick_drag_that_starts_on_a_lights_disc_moves_the_light_not_the_view() {
    let mut h = common::explorer(1280.0, 800.0);
    h.run();
    let at = h.state().world_gizmo(0).expect("the light's disc is drawn");
    let before = (h.state().state.scene.lights[0], h.state().state.world_camera);
    h.hover_at(at);
    h.step();
    h.drag_at(at);
    h.step();
    // The first move is a long one: the drag is recognised 30 points from the disc.
    for k in 1..=3 {
        h.hover_at(at + egui::vec2(30.0 * k as f32, 0.0));
        h.step();
    }
    h.drop_at(at + egui::vec2(90.0, 0.0));
    h.run();
    let after = (h.state().state.scene.lights[0], h.state().state.world_camera);
    assert_eq!(after.1, before.1, "the world view orbited");
    assert_ne!(after.0, before.0, "the light did not move");
}

#[test]
fn in_presentation_at_1280_by_800_try_this_is_on_screen_or_more_below_scrolls_to_it() {
    let mut h = room(Vec2::new(1280.0, 800.0), 1.0, UiState::default());
    let mut scrolled = 0;
    for dir in lesson::shipped() {
        h.state_mut().open_lesson(&dir).expect("the shipped lesson opens");
        h.key_press(Key::F5);
        h.run();
        assert!(h.state().lesson.presenting);
        let steps = lesson::load(&dir).expect("loads").steps;
        for (i, step) in steps.iter().enumerate() {
            h.state_mut().lesson_go(i);
            h.run();
            let at = format!("{} step {}", dir.display(), i + 1);
            if step.try_this.is_empty() {
                continue;
            }
            let seen = |h: &Harness<'_, App>| {
                let text = h.state().lesson.text_rect.expect("the text is drawn");
                let heading = h
                    .query_all_by_label("Try this")
                    .last()
                    .unwrap_or_else(|| panic!("{at}: no \"Try this\""))
                    .rect();
                text.contains_rect(heading)
            };
            let mut presses = 0;
            while !seen(&h) {
                assert!(
                    h.state().lesson.more_below,
                    "{at}: \"Try this\" is below the fold and nothing says there is more"
                );
                let button = h.get_by_label("More below ↓");
                assert!(
                    h.ctx.content_rect().contains_rect(button.rect()),
                    "{at}: the button is off screen"
                );
                button.click();
                h.run();
                presses += 1;
                assert!(presses <= 12, "{at}: More below never reached \"Try this\"");
            }
            scrolled += usize::from(presses > 0);
            // Scrolled to the end, the button goes.
            while h.state().lesson.more_below {
                h.get_by_label("More below ↓").click();
                h.run();
                presses += 1;
                assert!(presses <= 24, "{at}: More below never reached the end");
            }
            assert!(
                h.query_by_label("More below ↓").is_none(),
                "{at}: More below at the end"
            );
        }
        h.key_press(Key::Escape);
        h.run();
    }
    assert!(scrolled > 0, "no step needed scrolling: the test shows nothing");
}
