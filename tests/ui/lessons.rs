//! Lesson and presentation mode driven through the explorer with egui_kittest (wgpu, no
//! display needed): the shipped lesson opens from the top bar, every step is reached with the
//! keys a keyboard or a presentation remote sends, a broken lesson shows its located errors and
//! keeps the scene, and 1920×1080 snapshots of a step in normal and presentation mode.

use crate::common;

use egui::Key;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use lightlab::app::App;
use lightlab::lesson;

fn harness() -> Harness<'static, App> {
    common::explorer(1920.0, 1080.0)
}

fn shipped_lesson() -> lesson::Lesson {
    let dir = lesson::shipped().into_iter().next().expect("a shipped lesson");
    lesson::load(&dir).expect("the shipped lesson loads")
}

/// The step shown is `index`: its scene is the one loaded and its number and title are on screen.
fn assert_step(h: &Harness<'_, App>, l: &lesson::Lesson, index: usize) {
    let s = h.state().lesson.session.as_ref().expect("a lesson is open");
    assert_eq!(s.index, index);
    let step = &l.steps[index];
    assert_eq!(
        h.state().state.scene,
        step.scene,
        "step {}: its scene is not the one loaded",
        index + 1
    );
    h.get_by_label(&format!("Step {} of {}", index + 1, l.len()));
    let title = lightlab::app::lesson_view::printable(&h.ctx, &step.title, &egui::FontFamily::Proportional);
    assert!(
        h.query_all_by_label(&title).next().is_some(),
        "step {}: the title {:?} is not shown",
        index + 1,
        title
    );
}

#[test]
fn the_shipped_lesson_opens_from_the_top_bar_and_every_step_is_reached_with_the_keys() {
    let l = shipped_lesson();
    assert!(l.len() >= 2);
    let mut h = harness();
    h.run();
    h.get_by_label("Lesson").click();
    h.run();
    h.get_by_label("Open illumination").click();
    h.run();
    assert_step(&h, &l, 0);
    // → and PageDown alternately through every step, then both stop on the last one.
    for i in 1..l.len() {
        h.key_press(if i % 2 == 1 { Key::ArrowRight } else { Key::PageDown });
        h.run();
        assert_step(&h, &l, i);
    }
    h.key_press(Key::PageDown);
    h.run();
    assert_step(&h, &l, l.len() - 1);
    // PageUp and ← go back.
    h.key_press(Key::PageUp);
    h.run();
    assert_step(&h, &l, l.len() - 2);
    h.key_press(Key::ArrowLeft);
    h.run();
    assert_step(&h, &l, l.len() - 3);
    // Home / End: first / last.
    h.key_press(Key::Home);
    h.run();
    assert_step(&h, &l, 0);
    h.key_press(Key::ArrowLeft);
    h.run();
    assert_step(&h, &l, 0);
    h.key_press(Key::End);
    h.run();
    assert_step(&h, &l, l.len() - 1);
    // The buttons step too.
    h.get_by_label("← Previous").click();
    h.run();
    assert_step(&h, &l, l.len() - 2);
    h.get_by_label("Next →").click();
    h.run();
    assert_step(&h, &l, l.len() - 1);
    // Esc closes the lesson; the step's scene stays.
    h.key_press(Key::Escape);
    h.run();
    assert!(h.state().lesson.session.is_none());
    assert_eq!(h.state().state.scene, l.steps[l.len() - 1].scene);
    // With no lesson the arrows do nothing.
    h.key_press(Key::ArrowLeft);
    h.run();
    assert_eq!(h.state().state.scene, l.steps[l.len() - 1].scene);
}

#[test]
fn lesson_keys_do_not_fire_while_a_text_field_has_focus() {
    let l = shipped_lesson();
    let mut h = harness();
    h.run();
    h.state_mut().open_shipped_lesson().expect("opens");
    h.run();
    h.get_by_label("Lesson").click();
    h.run();
    let field = h.get_by_role(egui::accesskit::Role::TextInput);
    field.focus();
    h.run();
    assert!(h.ctx.text_edit_focused());
    h.key_press(Key::ArrowRight);
    h.key_press(Key::PageDown);
    h.key_press(Key::F5);
    h.run();
    assert_eq!(h.state().lesson.session.as_ref().map(|s| s.index), Some(0));
    assert!(!h.state().lesson.presenting);
    assert_eq!(h.state().state.scene, l.steps[0].scene);
}

fn write_lesson(dir: &std::path::Path, toml: &str) {
    std::fs::write(dir.join("lesson.toml"), toml).expect("write lesson.toml");
    std::fs::write(dir.join("a.md"), "Some text.\n").expect("write a.md");
}

#[test]
fn a_broken_lesson_shows_its_errors_and_keeps_the_scene() {
    let mut h = harness();
    h.run();
    h.state_mut().state.scene.material.shininess = 77.0;
    h.run();
    let before = h.state().state.scene.clone();

    // A step whose scene file is missing.
    let missing = tempfile::tempdir().expect("temp dir");
    write_lesson(
        missing.path(),
        "title = \"Broken\"\n\n[[step]]\ntitle = \"One\"\nscene = \"nowhere.toml\"\ntext = \"a.md\"\n",
    );
    h.state_mut().lesson.path = missing.path().display().to_string();
    h.get_by_label("Lesson").click();
    h.run();
    h.get_by_label("Open").click();
    h.run();
    assert!(h.state().lesson.session.is_none());
    assert_eq!(h.state().state.scene, before, "the scene changed");
    let (_, lines) = h.state().overlays.load_errors.clone().expect("the errors are shown");
    assert!(
        lines
            .iter()
            .any(|l| l.contains("lesson.toml:5:") && l.contains("nowhere.toml")),
        "{lines:?}"
    );
    h.get_by_label_contains("nothing was opened");
    h.get_by_label_contains("nowhere.toml");
    h.get_by_label("Close").click();
    h.run();
    assert!(h.state().overlays.load_errors.is_none());

    // Bad TOML, with a lesson open: the error shows, the lesson and its scene stay.
    h.state_mut().open_shipped_lesson().expect("opens");
    h.run();
    let shown = h.state().state.scene.clone();
    let bad = tempfile::tempdir().expect("temp dir");
    write_lesson(bad.path(), "title = \"Broken\"\n[[step]\ntitle = \"One\"\n");
    let err = h.state_mut().open_lesson(bad.path()).expect_err("bad TOML");
    assert!(err.iter().any(|l| l.contains("lesson.toml:2:")), "{err:?}");
    h.run();
    h.get_by_label_contains("nothing was opened");
    assert_eq!(h.state().state.scene, shown);
    assert_eq!(h.state().lesson.session.as_ref().map(|s| s.index), Some(0));
    // Esc closes the error list first, then the lesson.
    h.key_press(Key::Escape);
    h.run();
    assert!(h.state().overlays.load_errors.is_none());
    assert!(h.state().lesson.session.is_some());
    h.key_press(Key::Escape);
    h.run();
    assert!(h.state().lesson.session.is_none());
}

#[test]
fn lesson_snapshots_in_normal_and_presentation_mode() {
    let l = shipped_lesson();
    let mut h = harness();
    h.run();
    h.state_mut().open_shipped_lesson().expect("opens");
    h.run();
    // Step 3 (diffuse): a formula, inline code and a "Try this" list.
    h.key_press(Key::ArrowRight);
    h.key_press(Key::ArrowRight);
    h.run();
    assert_step(&h, &l, 2);
    h.snapshot("ui/lesson-step");

    // F5: presentation — the top bar, status bar and controls are gone.
    h.key_press(Key::F5);
    h.run();
    assert!(h.state().lesson.presenting);
    assert!(h.query_by_label("Reset").is_none(), "the top bar is still shown");
    assert_step(&h, &l, 2);
    h.snapshot("ui/lesson-presentation");
    // The remote still steps.
    h.key_press(Key::PageDown);
    h.run();
    assert_step(&h, &l, 3);
    // Tab shows the panels, and again hides them.
    h.key_press(Key::Tab);
    h.run();
    assert!(h.query_by_label("Reset").is_some());
    h.key_press(Key::H);
    h.run();
    assert!(h.query_by_label("Reset").is_none());
    // F5 leaves presentation; the lesson stays.
    h.key_press(Key::F5);
    h.run();
    assert!(!h.state().lesson.presenting);
    assert!(h.query_by_label("Reset").is_some());
    assert_step(&h, &l, 3);
}

/// A harness whose app starts from `state`, as `App::new` does with a restored state.
fn restored_harness(state: lightlab::app::UiState) -> Harness<'static, App> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1920.0, 1080.0))
        .wgpu()
        .build_eframe(move |cc| App::restored(&cc.egui_ctx, cc.wgpu_render_state.as_ref(), state.validated()));
    h.state_mut().status_bar.show_timings = false;
    h
}

#[test]
fn the_open_lesson_and_step_come_back_after_a_restart_with_the_edited_scene() {
    let l = shipped_lesson();
    let mut h = harness();
    h.run();
    h.state_mut().open_shipped_lesson().expect("the shipped lesson opens");
    h.state_mut().lesson_go(2);
    h.run();
    // The student edits the step's scene: that work must survive the restart.
    h.state_mut().state.scene.material.shininess = 77.0;
    h.run();
    let mut mem = common::MemoryStorage::default();
    eframe::App::save(h.state_mut(), &mut mem);
    let saved: lightlab::app::UiState = eframe::get_value(&mem, lightlab::app::STORAGE_KEY).expect("stored");
    let place = saved.lesson.clone().expect("the open lesson is saved");
    assert_eq!(place.step, 2);
    // Saved as a path that does not depend on the working folder: absolute, or shipped.
    let saved_path = std::path::Path::new(&place.path);
    assert!(
        saved_path.is_absolute() || lightlab::files::is_shipped(saved_path),
        "{}",
        place.path
    );

    let mut h = restored_harness(saved.clone());
    h.run();
    let s = h.state().lesson.session.as_ref().expect("the lesson is open again");
    assert_eq!((s.index, s.lesson.title.as_str()), (2, l.title.as_str()));
    assert_eq!(
        h.state().state.scene.material.shininess,
        77.0,
        "the edited scene, not the step's file"
    );
    assert!(h.state().status.contains("Reopened the lesson"), "{}", h.state().status);
    h.get_by_label(&format!("Step 3 of {}", l.len()));
    // Stepping on works as before.
    h.key_press(Key::ArrowRight);
    h.run();
    assert_step(&h, &l, 3);

    // A lesson that has gone away since: nothing is reopened, the scene stays, the status says why.
    let mut gone = saved;
    gone.lesson = Some(lightlab::app::LessonPlace {
        path: "/no/such/lesson".into(),
        step: 4,
    });
    let mut h = restored_harness(gone);
    h.run();
    assert!(h.state().lesson.session.is_none());
    assert_eq!(h.state().state.scene.material.shininess, 77.0);
    assert!(
        h.state().status.contains("not reopened") && h.state().status.contains("/no/such/lesson"),
        "{}",
        h.state().status
    );
}

#[test]
fn lesson_text_arrows_are_drawn_as_arrows() {
    // The theme adds the monospace font as the proportional family's last fallback, so the
    // arrows lessons use need no ASCII stand-in; a glyph no font has still gets one.
    let mut h = harness();
    h.run();
    let text = "ns = 1 → broad; ← back; a ⇒ b; ↑ ↓";
    assert_eq!(
        lightlab::app::lesson_view::printable(&h.ctx, text, &egui::FontFamily::Proportional),
        text
    );
    assert_eq!(
        lightlab::app::lesson_view::printable(&h.ctx, "done ✓", &egui::FontFamily::Proportional),
        "done ?"
    );
}

#[test]
fn a_lesson_and_the_model_shipped_inside_the_binary_open_from_the_menus() {
    let on_disk = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/lessons/illumination-exercises");
    let disk = lesson::load(&on_disk).expect("the lesson on disk loads");
    let mut h = harness();
    h.run();
    h.get_by_label("Lesson").click();
    h.run();
    h.get_by_label("Open illumination-exercises").click();
    h.run();
    let s = h.state().lesson.session.as_ref().expect("a lesson is open");
    assert!(
        lightlab::files::is_shipped(&s.lesson.file),
        "{}",
        s.lesson.file.display()
    );
    assert_eq!(s.lesson.title, disk.title);
    assert_eq!(h.state().state.scene, disk.steps[0].scene, "the first step's scene");
    // The model, in a fresh explorer (no lesson locks the object).
    let mut h = harness();
    h.run();
    h.state_mut().state.tab = lightlab::app::Tab::Object;
    h.run();
    h.get_by_label("knot.obj").click();
    h.run();
    let knot = std::path::PathBuf::from("shipped:models/knot.obj");
    assert_eq!(
        h.state().state.scene.object,
        lightlab::scene::Object::Obj { path: knot.clone() }
    );
    h.get_by_label_contains("Showing shipped:models/knot.obj");
    let mesh = lightlab::mesh::build(&h.state().state.scene.object).expect("the shipped knot builds");
    assert!(mesh.triangle_count() > 1000);
}
