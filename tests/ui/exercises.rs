//! The exercise part driven through the explorer (egui_kittest, wgpu): a drag of ns that
//! reaches the target's highlight turns "Solved" on, the score on screen follows the value
//! while it is dragged, and a locked field does not move (dragged in the command view, or
//! changed behind the widgets' back); Reset goes back to the exercise's start. Hand in saves a
//! submission whose header names the lesson's fingerprint, the step and the student, and a
//! student pack scores against its stored image as the teacher's lesson does.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use lightlab::app::App;
use lightlab::fields::Cell;
use lightlab::lesson;

/// The shipped exercises open at step `index` (0-based) in a 1920×1080 window.
fn at_exercise(index: usize) -> Harness<'static, App> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1920.0, 1080.0))
        .wgpu()
        .build_eframe(|cc| App::new(cc));
    h.state_mut().status_bar.show_timings = false;
    h.run();
    let dir = lesson::shipped_dir().join("illumination-exercises");
    h.state_mut().open_lesson(&dir).expect("the exercises open");
    h.state_mut().lesson_go(index);
    h.run();
    h
}

/// The score's mean FLIP error as the panel shows it (4 decimals).
fn flip_shown(h: &Harness<'_, App>) -> String {
    let g = h.state().exercise.grade().expect("the exercise is scored");
    let c = g
        .checks
        .iter()
        .find(|c| c.name == "flip_mean")
        .expect("flip_mean is checked");
    format!("{:.4}", c.value)
}

/// Starts a drag at `at` (the command view's cell), moves it `dy` points per step (negative:
/// up) until `until` holds or `max_steps` pass, calling `each` after every step; then drops.
fn drag(
    h: &mut Harness<'_, App>,
    at: egui::Pos2,
    dy: f32,
    max_steps: usize,
    mut until: impl FnMut(&App) -> bool,
    mut each: impl FnMut(&Harness<'_, App>),
) -> egui::Pos2 {
    h.hover_at(at);
    h.step();
    h.drag_at(at);
    h.step();
    let mut p = at;
    for _ in 0..max_steps {
        p += egui::vec2(0.0, dy);
        h.hover_at(p);
        h.step();
        each(h);
        if until(h.state()) {
            break;
        }
    }
    h.drop_at(p);
    h.run();
    p
}

#[test]
fn a_drag_of_ns_that_matches_the_highlight_turns_solved_on_and_the_score_follows_it() {
    let mut h = at_exercise(1); // Exercise 2: ns from the size of the highlight (start ns = 8).
    assert_eq!(h.state().state.scene.material.shininess, 8.0);
    assert!(!h.state().exercise.solved(), "solved at the start");
    h.get_by_label("Not yet");
    assert!(h.query_by_label("Solved").is_none());
    let start_flip = flip_shown(&h);
    h.get_by_label(&start_flip);
    assert!(!h.state().exercise.hints().is_empty(), "no hint at the start");
    h.get_by_label("- The highlight is too wide and soft: raise ns");

    let cell = *h
        .state()
        .command
        .cell_rects
        .get(&Cell::Shininess)
        .expect("ns is in the command view");
    // Up raises ns; stop once it is inside the target's window (60 ± a few).
    let mut seen = vec![start_flip.clone()];
    drag(
        &mut h,
        cell.center(),
        -2.0,
        200,
        |app| app.state.scene.material.shininess >= 57.0,
        |h| {
            // The score on screen is the score of the scene as it is now.
            let shown = flip_shown(h);
            h.get_by_label(&shown);
            if seen.last() != Some(&shown) {
                seen.push(shown);
            }
        },
    );
    let ns = h.state().state.scene.material.shininess;
    assert!((56.0..=66.0).contains(&ns), "the drag ended at ns = {ns}");
    assert!(
        seen.len() >= 5,
        "the score did not follow the drag: {} distinct values {seen:?}",
        seen.len()
    );
    assert!(
        h.state().exercise.solved(),
        "ns = {ns} does not solve it: {}",
        flip_shown(&h)
    );
    h.get_by_label("Solved");
    assert!(h.query_by_label("Not yet").is_none());
    assert!(h.state().exercise.hints().is_empty());
    h.snapshot("ui/exercise-solved");

    // Reset goes back to the exercise's start.
    h.get_by_label("Reset the exercise").click();
    h.run();
    assert_eq!(h.state().state.scene.material.shininess, 8.0);
    assert!(!h.state().exercise.solved());
    h.get_by_label("Not yet");
}

#[test]
fn a_locked_field_does_not_move() {
    let mut h = at_exercise(1); // Only material.shininess is free.
    let start = h.state().state.scene.clone();
    let cell = *h
        .state()
        .command
        .cell_rects
        .get(&Cell::MatDiffuse(0))
        .expect("kd's red is in the command view");
    let mut moved_in_frame = false;
    drag(
        &mut h,
        cell.center(),
        -2.0,
        15,
        |_| false,
        |h| moved_in_frame |= h.state().state.scene.material.diffuse != start.material.diffuse,
    );
    assert_eq!(h.state().state.scene, start, "a locked field moved");
    assert!(!moved_in_frame, "kd moved during the drag");
    // Changed behind the widgets' back (as a shortcut or the world view's gizmo would): put back.
    h.state_mut().state.scene.lights[0].enabled = false;
    h.state_mut().state.scene.material.shininess = 20.0;
    h.run();
    assert!(h.state().state.scene.lights[0].enabled, "the light stayed off");
    assert!(
        h.state().status.contains("light[0].enabled is locked"),
        "the status line does not say so: {}",
        h.state().status
    );
    assert_eq!(
        h.state().state.scene.material.shininess,
        20.0,
        "the free field was put back too"
    );
    h.snapshot("ui/exercise-in-progress");
}

#[test]
fn the_attempt_is_saved_with_the_state_and_resumed() {
    let dir = lesson::shipped_dir().join("illumination-exercises");
    let l = lesson::load(&dir).expect("the exercises load");
    let mut state = lightlab::app::UiState {
        scene: l.steps[1].scene.clone(),
        lesson: Some(lightlab::app::LessonPlace {
            path: dir.display().to_string(),
            step: 1,
        }),
        ..Default::default()
    };
    state.scene.material.shininess = 30.0;
    // Through the stored form, as between two runs.
    let stored: lightlab::app::UiState =
        serde_json::from_str(&serde_json::to_string(&state).expect("serialises")).expect("reads back");
    let mut h = Harness::builder()
        .with_size(egui::vec2(1920.0, 1080.0))
        .wgpu()
        .build_eframe(move |cc| App::restored(&cc.egui_ctx, cc.wgpu_render_state.as_ref(), stored.validated()));
    h.run();
    assert_eq!(
        h.state().state.scene.material.shininess,
        30.0,
        "the attempt was not kept"
    );
    assert!(h.state().exercise.grade().is_some(), "the exercise did not resume");
    assert!(!h.state().exercise.solved());
    h.get_by_label("- The highlight is too wide and soft: raise ns");
    // The locks resume with it.
    h.state_mut().state.scene.material.diffuse *= 0.5;
    h.run();
    assert_eq!(
        h.state().state.scene.material.diffuse,
        l.steps[1].scene.material.diffuse
    );
}

#[test]
fn leaving_an_exercise_and_coming_back_resumes_the_attempt() {
    let mut h = at_exercise(1); // ns starts at 8.
    h.state_mut().state.scene.material.shininess = 33.0;
    h.run();
    h.state_mut().lesson_go(2); // Exercise 3 (its own start, ns = 30).
    h.run();
    assert_eq!(h.state().state.scene.material.shininess, 30.0);
    h.state_mut().lesson_go(1);
    h.run();
    assert_eq!(
        h.state().state.scene.material.shininess,
        33.0,
        "the attempt was not resumed"
    );
    assert!(h.state().exercise.grade().is_some());
    // The attempts are part of the stored state.
    let stored = serde_json::to_string(&h.state().state).expect("serialises");
    let back: lightlab::app::UiState = serde_json::from_str(&stored).expect("reads back");
    let file = lesson::shipped_dir().join("illumination-exercises").join("lesson.toml");
    let attempt = back.validated().attempt(&file.display().to_string(), 1).cloned();
    assert_eq!(attempt.map(|s| s.material.shininess), Some(33.0));
    // Reset is the start again, and stays so across a step away and back.
    h.get_by_label("Reset the exercise").click();
    h.run();
    h.state_mut().lesson_go(0);
    h.run();
    h.state_mut().lesson_go(1);
    h.run();
    assert_eq!(h.state().state.scene.material.shininess, 8.0);
}

#[test]
fn hand_in_saves_a_submission_with_its_header_that_grades_for_its_step() {
    let mut h = at_exercise(1); // Exercise 2: ns.
    let own = tempfile::tempdir().expect("own folder");
    h.state_mut().run.own_dir = own.path().to_path_buf();
    h.state_mut().exercise.student = "Ada <b>\u{1b}[31m".into();
    h.state_mut().state.scene.material.shininess = 60.0; // the target's ns
    h.run();
    h.get_by_label("Hand in…").click();
    h.run();
    let file = own
        .path()
        .join("illumination-exercises/handed-in/02-exercise-2-ada-b-31m.toml");
    let status = h.state().status.clone();
    assert!(status.contains("Handed in step 2"), "{status}");
    let sub = lightlab::grade::submission::load(&file).unwrap_or_else(|e| panic!("{e} ({status})"));
    let l = lesson::open(std::path::Path::new("illumination-exercises")).expect("the lesson");
    let header = sub.header.expect("a header");
    assert_eq!(header.step, 2);
    assert_eq!(header.fingerprint, l.fingerprint);
    assert_eq!(header.lesson, l.title);
    assert_eq!(header.student.as_deref(), Some("Ada <b>\u{1b}[31m"));
    assert_eq!(header.lightlab, env!("CARGO_PKG_VERSION"));
    let step = &l.steps[1];
    let g = lightlab::grade::grade_exercise(step.exercise.as_ref().unwrap(), &step.scene, &sub.scene).expect("graded");
    assert!(g.passed(), "the handed-in answer passes");
}

#[test]
fn a_student_pack_scores_live_against_its_stored_image_as_the_teachers_lesson_does() {
    // A pack of exercise 2 alone, written by hand: the step's scene and text, the target's
    // image as grading renders it, and the teacher's fingerprint; no target scene.
    let teacher = lesson::open(std::path::Path::new("illumination-exercises")).expect("the lesson");
    let step = &teacher.steps[1];
    let ex = step.exercise.as_ref().expect("an exercise");
    let tmp = tempfile::tempdir().expect("temp");
    let dir = tmp.path().join("pack");
    std::fs::create_dir(&dir).expect("mkdir");
    std::fs::write(dir.join("start.toml"), lightlab::scene::to_toml(&step.scene, None)).expect("write");
    std::fs::write(dir.join("text.md"), &step.text).expect("write");
    let img = lightlab::grade::target_image(ex).expect("the target");
    lightlab::output::write_png_rgb8(&dir.join("target.png"), img.width(), img.height(), img.as_raw()).expect("write");
    std::fs::write(
        dir.join("lesson.toml"),
        format!(
            "title = \"{}\"\n[pack]\nfingerprint = \"{}\"\n[[step]]\ntitle = \"{}\"\nscene = \"start.toml\"\ntext = \"text.md\"\n\
             [step.exercise]\ntarget_image = \"target.png\"\nfields = [\"material.shininess\"]\nsize = [{}, {}]\npass = {{ flip_mean = 0.02, max_diff = 8 }}\n",
            teacher.title, teacher.fingerprint, step.title, ex.size[0], ex.size[1]
        ),
    )
    .expect("write");
    let mut h = Harness::builder()
        .with_size(egui::vec2(1920.0, 1080.0))
        .wgpu()
        .build_eframe(|cc| App::new(cc));
    h.run();
    h.state_mut().open_lesson(&dir).expect("the pack opens");
    h.run();
    let start = flip_shown(&h);
    assert!(!h.state().exercise.solved(), "solved at the start");
    h.state_mut().state.scene.material.shininess = 60.0; // the target's ns
    h.run();
    assert!(
        h.state().exercise.solved(),
        "the target's ns does not solve it from the pack"
    );
    h.get_by_label("Solved");
    // The same figures as the teacher's lesson gives.
    let mut t = at_exercise(1);
    assert_eq!(flip_shown(&t), start);
    t.state_mut().state.scene.material.shininess = 60.0;
    t.run();
    assert_eq!(flip_shown(&t), flip_shown(&h));
}
