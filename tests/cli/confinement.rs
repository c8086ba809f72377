//! Files from others, end to end: a lesson reads only files inside its folder (after
//! symlinks), every read is bounded and of regular files only (a FIFO or `/dev/zero` is an
//! error, at once), the OBJ lock compares files rather than spellings, and a submission's
//! `obj` may name only the exercise's own file. Every child runs with a time limit, so that a
//! read that blocks fails the test instead of hanging it.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// A guard against a hang: a refused read takes milliseconds, a blocked one forever. It is
/// never what makes a test pass.
const LIMIT: Duration = Duration::from_secs(300);

fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_lightlab"));
    c.stdin(Stdio::null());
    c
}

/// Runs `c` to its end, or kills it after [`LIMIT`] and fails.
fn run_limited(mut c: Command) -> Output {
    let mut child = c
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the lightlab binary runs");
    let t = Instant::now();
    loop {
        if child.try_wait().expect("wait").is_some() {
            return child.wait_with_output().expect("output");
        }
        if t.elapsed() > LIMIT {
            let _ = child.kill();
            let o = child.wait_with_output().expect("output");
            panic!(
                "lightlab did not finish within {LIMIT:?} (a blocked read?): {}",
                String::from_utf8_lossy(&o.stderr)
            );
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn run(args: &[&str]) -> Output {
    let mut c = bin();
    c.args(args);
    run_limited(c)
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn s(p: &Path) -> &str {
    p.to_str().expect("a UTF-8 temp path")
}

/// A small valid scene; `object` is its `[object]` table's body.
fn scene_text(diffuse: &str, object: &str) -> String {
    format!(
        "model = \"opengl\"\n[camera]\neye = [0.0, 0.0, 3.2]\n[material]\ndiffuse = {diffuse}\n[object]\n{object}\n[[light]]\ntype = \"directional\"\ndirection = [1.0, -1.0, -1.5]\ncolor = [1.0, 1.0, 1.0]\n"
    )
}

/// A one-step lesson in `dir`: its text file is named `text`, its scene `scene.toml`.
fn lesson_with_text(dir: &Path, text: &str) {
    std::fs::create_dir_all(dir).unwrap();
    std::fs::write(
        dir.join("lesson.toml"),
        format!("title = \"T\"\n[[step]]\ntitle = \"One\"\nscene = \"scene.toml\"\ntext = {text:?}\n"),
    )
    .unwrap();
    std::fs::write(
        dir.join("scene.toml"),
        scene_text("[0.5, 0.5, 0.5]", "shape = \"sphere\""),
    )
    .unwrap();
}

/// `render --lesson DIR -o OUT/` on the CPU.
fn render_lesson(lesson: &Path, out: &Path) -> Output {
    run(&[
        "render",
        "--lesson",
        s(lesson),
        "-o",
        &format!("{}/", s(out)),
        "--backend",
        "cpu",
        "--size",
        "32x32",
    ])
}

/// The lesson was refused: exit 1, the key, the rule, and nothing written (the secret above
/// all not copied into a handout).
fn assert_refused(o: &Output, out: &Path, key: &str) {
    let e = stderr(o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains(&format!("`{key}`")), "the key is not named: {e}");
    assert!(
        e.contains("lies outside the lesson folder"),
        "the rule is not named: {e}"
    );
    assert!(!e.contains("TOP-SECRET"), "the secret is quoted: {e}");
    assert!(!out.join("handout.html").exists(), "a handout was written");
}

/// A folder holding `secret.txt` beside a lesson folder `lesson/`.
fn with_secret() -> (tempfile::TempDir, PathBuf, PathBuf) {
    let d = tempfile::tempdir().unwrap();
    let secret = d.path().join("secret.txt");
    std::fs::write(&secret, "TOP-SECRET").unwrap();
    let lesson = d.path().join("lesson");
    (d, lesson, secret)
}

#[test]
fn a_lesson_text_up_and_out_of_its_folder_is_refused() {
    let (d, lesson, _) = with_secret();
    lesson_with_text(&lesson, "../secret.txt");
    let out = d.path().join("out");
    assert_refused(&render_lesson(&lesson, &out), &out, "step[0].text");
}

#[test]
fn a_lesson_text_by_absolute_path_is_refused() {
    let (d, lesson, secret) = with_secret();
    lesson_with_text(&lesson, s(&secret));
    let out = d.path().join("out");
    assert_refused(&render_lesson(&lesson, &out), &out, "step[0].text");
}

#[cfg(unix)]
#[test]
fn a_lesson_text_symlinked_out_of_its_folder_is_refused() {
    let (d, lesson, secret) = with_secret();
    lesson_with_text(&lesson, "link.md");
    std::os::unix::fs::symlink(&secret, lesson.join("link.md")).unwrap();
    let out = d.path().join("out");
    assert_refused(&render_lesson(&lesson, &out), &out, "step[0].text");
}

#[cfg(target_os = "linux")]
#[test]
fn a_lesson_text_of_proc_self_environ_is_refused() {
    let (d, lesson, _) = with_secret();
    lesson_with_text(&lesson, "/proc/self/environ");
    let out = d.path().join("out");
    let mut c = bin();
    c.args([
        "render",
        "--lesson",
        s(&lesson),
        "-o",
        &format!("{}/", s(&out)),
        "--backend",
        "cpu",
    ])
    .env("LIGHTLAB_TEST_SECRET", "TOP-SECRET");
    assert_refused(&run_limited(c), &out, "step[0].text");
}

#[test]
fn a_lesson_scene_and_target_outside_the_folder_are_refused() {
    let (d, lesson, _) = with_secret();
    lesson_with_text(&lesson, "a.md");
    std::fs::write(lesson.join("a.md"), "text").unwrap();
    std::fs::write(
        d.path().join("outside.toml"),
        scene_text("[0.5, 0.5, 0.5]", "shape = \"sphere\""),
    )
    .unwrap();
    let toml = "title = \"T\"\n[[step]]\ntitle = \"One\"\nscene = \"../outside.toml\"\ntext = \"a.md\"\n\
[[step]]\ntitle = \"Two\"\nscene = \"scene.toml\"\ntext = \"a.md\"\n[step.exercise]\ntarget = \"../outside.toml\"\n\
fields = [\"material.diffuse\"]\npass = { max_diff = 8 }\n";
    std::fs::write(lesson.join("lesson.toml"), toml).unwrap();
    let out = d.path().join("out");
    let o = render_lesson(&lesson, &out);
    assert_refused(&o, &out, "step[0].scene");
    assert!(stderr(&o).contains("`step[1].exercise.target`"), "{}", stderr(&o));
}

#[test]
fn an_obj_outside_the_lesson_folder_is_refused() {
    let (d, lesson, _) = with_secret();
    lesson_with_text(&lesson, "a.md");
    std::fs::write(lesson.join("a.md"), "text").unwrap();
    let knot = std::fs::read(Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/models/knot.obj")).unwrap();
    std::fs::write(d.path().join("knot.obj"), knot).unwrap();
    std::fs::write(
        lesson.join("scene.toml"),
        scene_text("[0.5, 0.5, 0.5]", "obj = \"../knot.obj\""),
    )
    .unwrap();
    let out = d.path().join("out");
    let o = render_lesson(&lesson, &out);
    assert_refused(&o, &out, "object.obj");
    // The same scene opened by the user themselves may name that file.
    let png = d.path().join("own.png");
    let own = run(&[
        "render",
        s(&lesson.join("scene.toml")),
        "-o",
        s(&png),
        "--backend",
        "cpu",
        "--size",
        "32x32",
    ]);
    assert!(own.status.success(), "{}", stderr(&own));
}

#[cfg(unix)]
#[test]
fn a_scene_symlinked_to_dev_zero_is_an_error_at_once() {
    let d = tempfile::tempdir().unwrap();
    let link = d.path().join("zero.toml");
    std::os::unix::fs::symlink("/dev/zero", &link).unwrap();
    let png = d.path().join("o.png");
    let pts = d.path().join("points.json");
    std::fs::write(&pts, "[]").unwrap();
    for args in [
        vec!["render", s(&link), "-o", s(&png), "--backend", "cpu"],
        vec!["code", s(&link)],
        vec!["grade", s(&link), "--target", s(&link)],
        vec!["eval", s(&link), s(&pts)],
    ] {
        let o = run(&args);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {e}");
        assert!(e.contains("a device, not a regular file"), "{args:?}: {e}");
    }
}

#[cfg(target_os = "linux")]
#[test]
fn a_scene_symlinked_to_proc_pagemap_stops_at_the_scene_limit() {
    let d = tempfile::tempdir().unwrap();
    let link = d.path().join("pagemap.toml");
    std::os::unix::fs::symlink("/proc/self/pagemap", &link).unwrap();
    let o = run(&["code", s(&link)]);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains("at most 4194304 bytes are read"), "{e}");
}

#[cfg(unix)]
#[test]
fn eval_points_and_compare_images_from_dev_zero_are_refused() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let scene = root.join("assets/scenes/three-lights.toml");
    let o = run(&["eval", s(&scene), "/dev/zero"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("points file") && stderr(&o).contains("a device"),
        "{}",
        stderr(&o)
    );
    let o = run(&["compare", "/dev/zero", "/dev/zero"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("a device, not a regular file"), "{}", stderr(&o));
}

#[cfg(unix)]
fn mkfifo(p: &Path) {
    let st = Command::new("mkfifo").arg(p).status().expect("mkfifo runs");
    assert!(st.success());
}

#[cfg(unix)]
#[test]
fn a_fifo_scene_is_an_error_at_once_for_grade_and_code() {
    let d = tempfile::tempdir().unwrap();
    let fifo = d.path().join("fifo.toml");
    mkfifo(&fifo);
    let target = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/three-lights.toml");
    for args in [vec!["grade", s(&fifo), "--target", s(&target)], vec!["code", s(&fifo)]] {
        let o = run(&args);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {e}");
        assert!(e.contains("a FIFO (named pipe), not a regular file"), "{args:?}: {e}");
    }
}

/// A one-exercise lesson on the shipped knot in `dir`: start `diffuse = 0.2`, target 0.6.
fn knot_exercise(dir: &Path) {
    std::fs::create_dir_all(dir).unwrap();
    let knot = std::fs::read(Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/models/knot.obj")).unwrap();
    std::fs::write(dir.join("knot.obj"), knot).unwrap();
    std::fs::write(dir.join("a.md"), "Find kd.").unwrap();
    std::fs::write(
        dir.join("start.toml"),
        scene_text("[0.2, 0.2, 0.2]", "obj = \"knot.obj\""),
    )
    .unwrap();
    std::fs::write(
        dir.join("target.toml"),
        scene_text("[0.6, 0.3, 0.2]", "obj = \"knot.obj\""),
    )
    .unwrap();
    std::fs::write(
        dir.join("lesson.toml"),
        "title = \"Knot\"\n[[step]]\ntitle = \"Find kd\"\nscene = \"start.toml\"\ntext = \"a.md\"\n\
[step.exercise]\ntarget = \"./target.toml\"\nfields = [\"material.diffuse\"]\nsize = [32, 32]\npass = { max_diff = 0 }\n",
    )
    .unwrap();
}

fn grade_knot(lesson: &Path, submission: &Path) -> Output {
    run(&["grade", s(submission), "--exercise", s(lesson), "--step", "1"])
}

#[test]
fn the_obj_lock_compares_files_not_spellings() {
    let d = tempfile::tempdir().unwrap();
    let lesson = d.path().join("lesson");
    knot_exercise(&lesson);
    let other = d.path().join("elsewhere");
    std::fs::create_dir(&other).unwrap();
    let abs = lesson.join("knot.obj");
    let cases = [
        (lesson.join("sub-dot.toml"), "./knot.obj".to_string()),
        (lesson.join("sub-abs.toml"), s(&abs).to_string()),
        (other.join("sub-other.toml"), "../lesson/knot.obj".to_string()),
    ];
    for (file, obj) in &cases {
        std::fs::write(file, scene_text("[0.6, 0.3, 0.2]", &format!("obj = {obj:?}"))).unwrap();
        let o = grade_knot(&lesson, file);
        assert_eq!(o.status.code(), Some(0), "obj = {obj:?}: {}", stderr(&o));
        assert!(String::from_utf8_lossy(&o.stdout).contains("result        passed"));
    }
}

#[test]
fn a_submission_obj_naming_another_file_is_refused() {
    let d = tempfile::tempdir().unwrap();
    let lesson = d.path().join("lesson");
    knot_exercise(&lesson);
    // Another model: the same knot with one vertex moved (a different file, a different image).
    let mut other = std::fs::read_to_string(lesson.join("knot.obj")).unwrap();
    let first_v = other.find("\nv ").expect("a vertex");
    other.insert_str(first_v + 3, "0.5");
    std::fs::write(d.path().join("other.obj"), other).unwrap();
    let mut names = vec!["../other.obj".to_string()];
    if cfg!(target_os = "linux") {
        names.push("/proc/self/pagemap".to_string());
    }
    for obj in names {
        let sub = lesson.join("sub.toml");
        std::fs::write(&sub, scene_text("[0.6, 0.3, 0.2]", &format!("obj = {obj:?}"))).unwrap();
        let o = grade_knot(&lesson, &sub);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "obj = {obj:?}: {e}");
        assert!(e.contains("may name only that file"), "obj = {obj:?}: {e}");
        assert!(o.stdout.is_empty(), "a refused submission printed a result");
    }
    // With --target the same rule holds: the target's own OBJ file only.
    let sub = lesson.join("sub.toml");
    std::fs::write(&sub, scene_text("[0.6, 0.3, 0.2]", "obj = \"../other.obj\"")).unwrap();
    let o = run(&["grade", s(&sub), "--target", s(&lesson.join("target.toml"))]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("may name only that file"), "{}", stderr(&o));
}
