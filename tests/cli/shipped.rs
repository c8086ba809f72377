//! The content shipped inside the binary: `lightlab lessons` lists it, `lessons copy` writes a
//! lesson out, `--lesson NAME` renders and grades a shipped lesson, all from a folder that is
//! not the source tree; and nothing in the sources finds files through the build's source folder.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The binary run in `cwd`, a folder with no `assets/` in it.
fn run_in(cwd: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_lightlab"))
        .current_dir(cwd)
        .args(args)
        .output()
        .expect("the lightlab binary runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn lessons_lists_every_shipped_lesson_with_its_title_and_steps() {
    let cwd = tempfile::tempdir().unwrap();
    let o = run_in(cwd.path(), &["lessons"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let mut listed = 0;
    for dir in std::fs::read_dir(root().join("assets/lessons")).unwrap() {
        let dir = dir.unwrap().path();
        let l = lightlab::lesson::load(&dir).unwrap_or_else(|e| panic!("{e}"));
        let name = dir.file_name().unwrap().to_str().unwrap();
        let line = text
            .lines()
            .find(|l| l.split_whitespace().next() == Some(name))
            .unwrap_or_else(|| panic!("{name} is not listed: {text}"));
        assert!(line.contains(&format!("{} steps", l.len())), "{line}");
        assert!(line.ends_with(&l.title), "{line}");
        listed += 1;
    }
    assert_eq!(text.lines().count(), listed, "{text}");
    assert!(listed >= 3);
}

#[test]
fn render_lesson_by_name_works_away_from_the_source_tree() {
    let cwd = tempfile::tempdir().unwrap();
    let o = run_in(
        cwd.path(),
        &[
            "render",
            "--lesson",
            "illumination",
            "-o",
            "out/",
            "--backend",
            "cpu",
            "--size",
            "32x32",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let html = std::fs::read_to_string(cwd.path().join("out/handout.html")).expect("the handout");
    let l = lightlab::lesson::load(&root().join("assets/lessons/illumination")).unwrap();
    assert!(
        html.contains("The illumination model") || html.contains(&l.title),
        "no title"
    );
    let pngs = std::fs::read_dir(cwd.path().join("out"))
        .unwrap()
        .filter(|e| e.as_ref().unwrap().path().extension().is_some_and(|x| x == "png"))
        .count();
    assert_eq!(pngs, l.len() + 1, "one image per step and the contact sheet");
}

#[test]
fn an_unknown_lesson_name_lists_the_shipped_ones() {
    let cwd = tempfile::tempdir().unwrap();
    let o = run_in(
        cwd.path(),
        &["render", "--lesson", "no-such-lesson", "-o", "out/", "--backend", "cpu"],
    );
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(
        e.contains("no-such-lesson") && e.contains("illumination-exercises"),
        "{e}"
    );
}

#[test]
fn grade_exercise_by_name_works_away_from_the_source_tree() {
    let cwd = tempfile::tempdir().unwrap();
    let target = root().join("assets/lessons/illumination-exercises/01-find-kd-target.toml");
    let sub = cwd.path().join("sub.toml");
    std::fs::copy(&target, &sub).unwrap();
    let o = run_in(
        cwd.path(),
        &[
            "grade",
            "sub.toml",
            "--exercise",
            "illumination-exercises",
            "--step",
            "1",
        ],
    );
    assert_eq!(o.status.code(), Some(0), "{}{}", stdout(&o), stderr(&o));
}

#[test]
fn lessons_copy_writes_a_lesson_that_loads_as_the_shipped_one_does() {
    let cwd = tempfile::tempdir().unwrap();
    let o = run_in(cwd.path(), &["lessons", "copy", "illumination-exercises", "mine"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let copied = lightlab::lesson::load(&cwd.path().join("mine")).unwrap_or_else(|e| panic!("{e}"));
    let shipped = lightlab::lesson::open(Path::new("illumination-exercises")).unwrap();
    assert_eq!(copied.title, shipped.title);
    assert_eq!(copied.len(), shipped.len());
    for (a, b) in copied.steps.iter().zip(&shipped.steps) {
        assert_eq!(a.scene, b.scene);
        assert_eq!(a.text, b.text);
        assert_eq!(
            a.exercise.as_ref().map(|e| &e.target),
            b.exercise.as_ref().map(|e| &e.target)
        );
    }
    // Byte for byte the files of assets/lessons.
    let src = root().join("assets/lessons/illumination-exercises");
    for e in std::fs::read_dir(&src).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap();
        assert_eq!(
            std::fs::read(&p).unwrap(),
            std::fs::read(cwd.path().join("mine").join(name)).unwrap()
        );
    }
    // A folder that is not empty is left alone; an empty one is filled.
    let o = run_in(cwd.path(), &["lessons", "copy", "illumination", "mine"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("not empty"), "{}", stderr(&o));
    assert_eq!(
        lightlab::lesson::load(&cwd.path().join("mine")).unwrap().title,
        shipped.title
    );
    std::fs::create_dir(cwd.path().join("empty")).unwrap();
    let o = run_in(cwd.path(), &["lessons", "copy", "illumination", "empty"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(cwd.path().join("empty/lesson.toml").is_file());
    let o = run_in(cwd.path(), &["lessons", "copy", "nope", "x"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(!cwd.path().join("x").exists());
    // Nothing staged is left behind.
    let left: Vec<_> = std::fs::read_dir(cwd.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with(".lightlab"))
        .collect();
    assert!(left.is_empty(), "{left:?}");
}

/// The sources (`src/` and every crate's `crates/*/src/`) name the source folder only at
/// compile time (`include_dir!` through the model crate's build script), never as a path the
/// program reads at run time.
#[test]
fn no_source_file_finds_files_through_the_build_folder() {
    let mut stack = vec![root().join("src")];
    for e in std::fs::read_dir(root().join("crates")).unwrap() {
        stack.push(e.unwrap().path().join("src"));
    }
    assert!(stack.len() >= 5, "{stack:?}");
    let mut offenders = Vec::new();
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                let text = std::fs::read_to_string(&p).unwrap();
                for (i, line) in text.lines().enumerate() {
                    let runtime = line.contains("env!(\"CARGO_MANIFEST_DIR\")")
                        || line.contains("option_env!(\"CARGO_MANIFEST_DIR\")")
                        || line.contains("var(\"CARGO_MANIFEST_DIR\")");
                    if runtime {
                        offenders.push(format!("{}:{}: {}", p.display(), i + 1, line.trim()));
                    }
                }
            }
        }
    }
    assert!(offenders.is_empty(), "{}", offenders.join("\n"));
}
