//! `lightlab --lesson NAME|DIR [--step N] [--present]`: what it cannot open is reported before
//! any window opens (exit 1, naming the lesson, the step and the steps there are), and the
//! flags belong to the explorer, not to a subcommand.

use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_lightlab"))
        .args(args)
        // No display: were a window to open, it would fail differently.
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .expect("the lightlab binary runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn a_lesson_that_is_neither_a_folder_nor_a_shipped_name_is_refused_naming_the_shipped_ones() {
    let o = run(&["--lesson", "no-such-lesson-here"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.contains("no-such-lesson-here") && e.contains("illumination"), "{e}");
}

#[test]
fn a_step_the_lesson_does_not_have_is_refused_naming_its_steps() {
    let dir = format!("{}/assets/lessons/illumination", env!("CARGO_MANIFEST_DIR"));
    let len = lightlab::lesson::load(std::path::Path::new(&dir)).expect("loads").len();
    for step in ["0".to_string(), (len + 1).to_string()] {
        let o = run(&["--lesson", &dir, "--step", &step]);
        assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
        let e = stderr(&o);
        assert!(
            e.contains(&format!("--step {step}")) && e.contains(&format!("steps 1 to {len}")),
            "{e}"
        );
    }
    // By name, the same.
    let o = run(&["--lesson", "illumination", "--step", "99"]);
    assert!(stderr(&o).contains("steps 1 to"), "{}", stderr(&o));
}

#[test]
fn a_broken_lesson_folder_is_reported_with_its_file_and_line() {
    let tmp = tempfile::tempdir().expect("temp dir");
    std::fs::write(tmp.path().join("lesson.toml"), "title = \"Broken\"\n[[step]\n").expect("write");
    let o = run(&["--lesson", tmp.path().to_str().expect("utf-8")]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("lesson.toml:2"), "{}", stderr(&o));
}

#[test]
fn the_explorer_flags_do_not_go_with_a_subcommand_and_step_needs_a_lesson() {
    let o = run(&["--lesson", "illumination", "code", "assets/scenes/three-lights.toml"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("without a subcommand"), "{}", stderr(&o));
    let o = run(&["--step", "2"]);
    assert_eq!(
        o.status.code(),
        Some(1),
        "a usage error (2 is only \"compared and failed\")"
    );
    assert!(stderr(&o).contains("--lesson"), "{}", stderr(&o));
}
