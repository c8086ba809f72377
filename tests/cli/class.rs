//! A whole class: the student pack of the shipped exercises holds no target value and grades
//! as the teacher's folder does; a generated class of 37 submissions over the five exercises
//! (correct ones, close enough, near misses, untouched starts, wrong steps, another version of
//! the lesson, another lesson, broken files, locked fields changed, a bare scene, a hostile
//! name) is graded in one command with every row's verdict checked, as a table, CSV, JSON and
//! an HTML report; the header is checked against `--step`; a folder past the limit is refused.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use lightlab::grade::submission::{self, Header};
use lightlab::lesson::{self, Lesson};
use lightlab::scene::Scene;
use lightlab::shading::LightKind;

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_lightlab"))
        .args(args)
        .output()
        .expect("the lightlab binary runs")
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

fn s(p: &Path) -> &str {
    p.to_str().expect("a UTF-8 path")
}

/// The teacher's lesson: the shipped exercises as they are in the repository.
fn teacher_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/lessons/illumination-exercises")
}

fn teacher() -> Lesson {
    lesson::load(&teacher_dir()).unwrap_or_else(|e| panic!("{e}"))
}

/// The target scene of step `step` (1-based).
fn target(l: &Lesson, step: u32) -> Scene {
    l.steps[step as usize - 1]
        .exercise
        .as_ref()
        .and_then(|e| e.target_scene())
        .expect("a teacher's exercise")
        .clone()
}

fn start(l: &Lesson, step: u32) -> Scene {
    l.steps[step as usize - 1].scene.clone()
}

/// The free field of exercise `step` moved off the target's: `near` false, by a little that
/// still passes; true, by a near miss that fails (kd 0.8 → 0.92, ns 60 → 72, the light's x
/// 2 → 2.5, a2 4 → 5, the cutoff 30° → 33°).
fn nudge(step: u32, scene: &mut Scene, near: bool) {
    let k = if near { 1.0 } else { 0.04 };
    match (step, &mut scene.lights[0].kind) {
        (1, _) => scene.material.diffuse.x += 0.12 * k,
        (2, _) => scene.material.shininess += 12.0 * k,
        (3, LightKind::Point { position, .. }) => position.x += 0.5 * k,
        (4, LightKind::Point { attenuation, .. }) => attenuation.0[2] += 1.0 * k,
        (5, LightKind::Spot { cutoff, .. }) => *cutoff += 3.0 * k,
        _ => panic!("no exercise {step} with that light"),
    }
}

fn header(l: &Lesson, step: u32, student: &str) -> Header {
    Header {
        lesson: l.title.clone(),
        fingerprint: l.fingerprint.clone(),
        step,
        student: Some(student.to_string()),
        lightlab: submission::VERSION.to_string(),
    }
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write a submission");
    p
}

/// The generated class: (file name, the verdict expected, a piece of the reason expected).
fn make_class(dir: &Path, l: &Lesson) -> Vec<(String, &'static str, &'static str)> {
    let mut expect = Vec::new();
    let mut add = |name: String, text: String, verdict: &'static str, why: &'static str| {
        write(dir, &name, &text);
        expect.push((name, verdict, why));
    };
    for step in 1..=5u32 {
        let t = target(l, step);
        add(
            format!("s{step}-correct.toml"),
            submission::to_text(&header(l, step, &format!("Correct {step}")), &t, None),
            "passed",
            "",
        );
        let mut close = t.clone();
        nudge(step, &mut close, false);
        add(
            format!("s{step}-close.toml"),
            submission::to_text(&header(l, step, &format!("Close {step}")), &close, None),
            "passed",
            "",
        );
        let mut near = t.clone();
        nudge(step, &mut near, true);
        add(
            format!("s{step}-near-miss.toml"),
            submission::to_text(&header(l, step, &format!("Near {step}")), &near, None),
            "failed",
            "",
        );
        add(
            format!("s{step}-start.toml"),
            submission::to_text(&header(l, step, &format!("Start {step}")), &start(l, step), None),
            "failed",
            "",
        );
        let mut locked = t.clone();
        locked.lights[0].enabled = false;
        add(
            format!("s{step}-locked.toml"),
            submission::to_text(&header(l, step, &format!("Locked {step}")), &locked, None),
            "not graded",
            "changes the locked field",
        );
    }
    // Exercise 1's answer handed in as step 2: graded as step 2, where kd is locked.
    add(
        "wrong-step-2.toml".into(),
        submission::to_text(&header(l, 2, "Wrong step"), &target(l, 1), None),
        "not graded",
        "changes the locked field",
    );
    // A step the lesson does not have.
    add(
        "wrong-step-9.toml".into(),
        submission::to_text(&header(l, 9, "Step nine"), &target(l, 1), None),
        "not graded",
        "step 9 is out of range",
    );
    let mut other_version = header(l, 3, "Old version");
    other_version.fingerprint = format!("sha256:{}", "0".repeat(64));
    add(
        "wrong-fingerprint.toml".into(),
        submission::to_text(&other_version, &target(l, 3), None),
        "not graded",
        "another version of the lesson",
    );
    let mut other_lesson = header(l, 1, "Other lesson");
    other_lesson.lesson = "Another lesson".into();
    other_lesson.fingerprint = format!("sha256:{}", "1".repeat(64));
    add(
        "wrong-lesson.toml".into(),
        submission::to_text(&other_lesson, &target(l, 1), None),
        "not graded",
        "handed in for the lesson",
    );
    add(
        "broken.toml".into(),
        format!(
            "{}[material]\ndiffuse = [0.5, 0.5\n",
            submission::to_text(&header(l, 1, "Broken"), &Scene::default(), None)
                .lines()
                .take(6)
                .map(|x| format!("{x}\n"))
                .collect::<String>()
        ),
        "not graded",
        "broken.toml",
    );
    add("empty.toml".into(), String::new(), "not graded", "bare scene file");
    add(
        "bad-header.toml".into(),
        submission::to_text(&header(l, 1, "Bad header"), &target(l, 1), None).replace("# step = 1", "# step = -4"),
        "not graded",
        "names step -4",
    );
    add(
        "bare.toml".into(),
        lightlab::scene::to_toml(&target(l, 1), None),
        "not graded",
        "give --step N",
    );
    add(
        "hostile-name.toml".into(),
        submission::to_text(&header(l, 2, "\u{1b}[2J<script>alert(1)</script>"), &target(l, 2), None),
        "passed",
        "",
    );
    add(
        "formula-name.toml".into(),
        submission::to_text(&header(l, 4, "=HYPERLINK(\"http://x\")"), &target(l, 4), None),
        "passed",
        "",
    );
    // A file far larger than a submission may be: refused unread.
    let huge = std::fs::File::create(dir.join("huge.toml")).expect("create");
    huge.set_len(64 * 1024 * 1024).expect("a sparse 64 MiB file");
    expect.push(("huge.toml".into(), "not graded", "at most 4194304 bytes"));
    // Not UTF-8.
    std::fs::write(dir.join("latin1.toml"), b"# \xe9t\xe9\nmodel = \"textbook\"\n").expect("write");
    expect.push(("latin1.toml".into(), "not graded", "not UTF-8"));
    expect
}

fn json_rows(o: &Output) -> (serde_json::Value, Vec<serde_json::Value>) {
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap_or_else(|e| panic!("{e}: {}", text(o)));
    let rows = v["rows"].as_array().expect("rows").clone();
    (v, rows)
}

fn row<'a>(rows: &'a [serde_json::Value], name: &str) -> &'a serde_json::Value {
    rows.iter()
        .find(|r| r["file"].as_str().is_some_and(|f| f.ends_with(&format!("/{name}"))))
        .unwrap_or_else(|| panic!("no row for {name}"))
}

#[test]
fn a_generated_class_of_37_is_graded_in_one_command_with_every_verdict_checked() {
    let l = teacher();
    let tmp = tempfile::tempdir().expect("temp");
    let class = tmp.path().join("class");
    std::fs::create_dir(&class).expect("mkdir");
    let expect = make_class(&class, &l);
    assert!(expect.len() >= 30, "{} submissions", expect.len());
    // A file that is not a .toml, and a hidden one, are not submissions.
    std::fs::write(class.join("notes.txt"), "not a submission").expect("write");
    std::fs::write(class.join(".hidden.toml"), "x").expect("write");

    let report = tmp.path().join("report.html");
    let o = run(&[
        "grade",
        "--exercise",
        s(&teacher_dir()),
        s(&class),
        "--json",
        "--html",
        s(&report),
    ]);
    assert_eq!(o.status.code(), Some(1), "some are not graded: {}", text(&o));
    let (v, rows) = json_rows(&o);
    assert_eq!(v["schema"], "lightlab-class/1");
    assert_eq!(v["fingerprint"], l.fingerprint.as_str());
    assert_eq!(rows.len(), expect.len(), "one row per submission, nothing else");
    assert_eq!(expect.len(), 37);
    let wrong: Vec<String> = expect
        .iter()
        .filter(|(name, verdict, _)| row(&rows, name)["verdict"] != *verdict)
        .map(|(name, verdict, _)| format!("{name}: {verdict} expected, got {}", row(&rows, name)))
        .collect();
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
    for (name, verdict, why) in &expect {
        let r = row(&rows, name);
        assert_eq!(r["verdict"], *verdict, "{name}: {r}");
        if !why.is_empty() {
            let reason = r["reason"]
                .as_str()
                .unwrap_or_else(|| panic!("{name} has no reason: {r}"));
            assert!(reason.contains(why), "{name}: {reason}");
        }
        match *verdict {
            "passed" | "failed" => {
                assert!(r["metrics"]["flip_mean"].is_number(), "{name}: {r}");
                assert!(r["reason"].is_null(), "{name}: {r}");
            }
            _ => assert!(r["metrics"].is_null(), "{name}: {r}"),
        }
        if *verdict == "failed" {
            assert!(!r["hints"].as_array().unwrap().is_empty(), "{name} has no hint: {r}");
        }
    }
    assert_eq!(row(&rows, "s3-start.toml")["step"], 3);
    assert_eq!(row(&rows, "s4-correct.toml")["student"], "Correct 4");
    // The summary per step: step 1 has its correct and close answers passed, its near miss
    // and start failed (and its locked one and the other lesson's not graded).
    let summary = v["summary"].as_array().expect("summary");
    let step1 = summary.iter().find(|x| x["step"] == 1).expect("step 1");
    assert_eq!(
        (step1["passed"].as_u64(), step1["failed"].as_u64()),
        (Some(2), Some(2)),
        "{step1}"
    );
    let step2 = summary.iter().find(|x| x["step"] == 2).expect("step 2");
    assert_eq!(step2["passed"], 3, "correct, close and the hostile name: {step2}");

    // The report: one row per submission, both images of each graded one, the names escaped.
    let html = std::fs::read_to_string(&report).expect("the report");
    assert_eq!(html.matches("<tr class=\"row ").count(), expect.len());
    let graded = expect.iter().filter(|(_, v, _)| *v != "not graded").count();
    assert_eq!(html.matches("<figcaption>yours</figcaption>").count(), graded);
    assert_eq!(html.matches("<figcaption>target</figcaption>").count(), graded);
    assert!(!html.contains("<script>"), "a name reached the page raw");
    assert!(html.contains("&lt;script&gt;alert(1)&lt;/script&gt;"));
    assert!(!html.contains('\u{1b}'));
    assert!(
        !html.contains("src=\"http") && !html.contains("url(http"),
        "the report fetches nothing"
    );
    assert!(html.contains("@page"), "the report is styled for print");

    // The text table: every row, the name escaped for the terminal, the summary per step.
    let o = run(&["grade", "--exercise", s(&teacher_dir()), s(&class)]);
    assert_eq!(o.status.code(), Some(1));
    let t = String::from_utf8_lossy(&o.stdout).into_owned();
    assert!(!t.contains('\u{1b}'), "a name reached the terminal raw: {t}");
    assert!(t.contains("\\e[2J"), "{t}");
    assert!(t.contains("summary       step 1: 2 passed, 2 failed"), "{t}");
    for (name, verdict, _) in &expect {
        let line = t
            .lines()
            .find(|x| x.starts_with(name.as_str()))
            .unwrap_or_else(|| panic!("no line for {name}: {t}"));
        assert!(line.contains(verdict), "{name}: {line}");
    }

    // CSV: one record per submission, a formula-like name made text.
    let o = run(&["grade", "--exercise", s(&teacher_dir()), s(&class), "--csv"]);
    let mut r = csv::Reader::from_reader(&o.stdout[..]);
    let records: Vec<csv::StringRecord> = r.records().map(|x| x.expect("a CSV record")).collect();
    assert_eq!(records.len(), expect.len());
    let heads = r.headers().expect("headers").clone();
    let first: Vec<&str> = heads.iter().take(4).collect();
    assert_eq!(first, ["file", "student", "step", "verdict"]);
    for rec in &records {
        assert!(!rec[1].starts_with(['=', '+', '@']), "{:?}", &rec[1]);
    }
}

#[test]
fn only_the_submissions_of_a_step_and_a_class_without_failures_exit_0_or_2() {
    let l = teacher();
    let tmp = tempfile::tempdir().expect("temp");
    let good = [1u32, 2, 3].map(|step| {
        write(
            tmp.path(),
            &format!("g{step}.toml"),
            &submission::to_text(&header(&l, step, "G"), &target(&l, step), None),
        )
    });
    let args = |extra: &[&str]| {
        let mut v = vec!["grade".to_string(), "--exercise".into(), s(&teacher_dir()).into()];
        v.extend(good.iter().map(|p| s(p).to_string()));
        v.extend(extra.iter().map(|x| x.to_string()));
        v
    };
    let o = Command::new(env!("CARGO_BIN_EXE_lightlab"))
        .args(args(&[]))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    // --step 1 over submissions for steps 1 to 3: the other two said plainly, not graded.
    let o = Command::new(env!("CARGO_BIN_EXE_lightlab"))
        .args(args(&["--step", "1", "--json"]))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    let (_, rows) = json_rows(&o);
    assert_eq!(row(&rows, "g1.toml")["verdict"], "passed");
    for n in ["g2.toml", "g3.toml"] {
        let why = row(&rows, n)["reason"].as_str().unwrap().to_string();
        assert!(
            why.contains("handed in for step") && why.contains("not step 1"),
            "{why}"
        );
    }
    // A failed one, none ungraded: 2.
    let mut near = target(&l, 2);
    nudge(2, &mut near, true);
    write(
        tmp.path(),
        "g2.toml",
        &submission::to_text(&header(&l, 2, "G"), &near, None),
    );
    let o = Command::new(env!("CARGO_BIN_EXE_lightlab"))
        .args(args(&[]))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
}

#[test]
fn one_submission_checks_its_header_and_a_bare_scene_grades_with_a_warning() {
    let l = teacher();
    let tmp = tempfile::tempdir().expect("temp");
    let sub = write(
        tmp.path(),
        "one.toml",
        &submission::to_text(&header(&l, 3, "Ada"), &target(&l, 3), None),
    );
    // The step comes from the header.
    let o = run(&["grade", s(&sub), "--exercise", s(&teacher_dir())]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(text(&o).contains("result        passed"), "{}", text(&o));
    // Another step: said plainly, no grade.
    let o = run(&["grade", s(&sub), "--exercise", s(&teacher_dir()), "--step", "2"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        text(&o).contains("handed in for step 3, not step 2; not graded"),
        "{}",
        text(&o)
    );
    assert!(!text(&o).contains("result"), "{}", text(&o));
    // The lesson changed after it was handed out.
    let copy = tmp.path().join("changed");
    let o = run(&["lessons", "copy", "illumination-exercises", s(&copy)]);
    assert!(o.status.success(), "{}", text(&o));
    let o = run(&["grade", s(&sub), "--exercise", s(&copy)]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "an unchanged copy has the same fingerprint: {}",
        text(&o)
    );
    let md = copy.join("03-place-the-light.md");
    let mut t = std::fs::read_to_string(&md).unwrap();
    t.push_str("\nOne more line.\n");
    std::fs::write(&md, t).unwrap();
    let o = run(&["grade", s(&sub), "--exercise", s(&copy)]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).contains("another version of the lesson"), "{}", text(&o));
    // Line ends turned into CR LF by a checkout do not change the fingerprint.
    let crlf = tmp.path().join("crlf");
    std::fs::create_dir(&crlf).unwrap();
    for e in std::fs::read_dir(teacher_dir()).unwrap() {
        let p = e.unwrap().path();
        let t = std::fs::read_to_string(&p).unwrap().replace('\n', "\r\n");
        std::fs::write(crlf.join(p.file_name().unwrap()), t).unwrap();
    }
    assert_eq!(lesson::load(&crlf).unwrap().fingerprint, l.fingerprint);
    // The shipped lesson is the same lesson: a submission made in the explorer from it
    // grades against the teacher's folder.
    assert_eq!(
        lesson::open(Path::new("illumination-exercises")).unwrap().fingerprint,
        l.fingerprint
    );
    // A bare scene file: graded with a warning, given --step.
    let bare = write(tmp.path(), "bare.toml", &lightlab::scene::to_toml(&target(&l, 3), None));
    let o = run(&["grade", s(&bare), "--exercise", s(&teacher_dir()), "--step", "3"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("warning") && err.contains("bare scene file"), "{err}");
    let o = run(&["grade", s(&bare), "--exercise", s(&teacher_dir())]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).contains("give --step N"), "{}", text(&o));
}

/// Every number in `text`, as written (`-2.0`, `35`, `1e-3`), with its value.
fn numbers(text: &str) -> Vec<(String, f64)> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let starts = b[i].is_ascii_digit() || (b[i] == b'-' && b.get(i + 1).is_some_and(u8::is_ascii_digit));
        let after_word = i > 0 && (b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_' || b[i - 1] == b'.');
        if !starts || after_word {
            i += 1;
            continue;
        }
        let mut j = i + 1;
        while j < b.len()
            && (b[j].is_ascii_digit()
                || b[j] == b'.'
                || b[j] == b'e'
                || b[j] == b'E'
                || ((b[j] == b'-' || b[j] == b'+') && matches!(b[j - 1], b'e' | b'E')))
        {
            j += 1;
        }
        let mut tok = &text[i..j];
        while tok.ends_with(['.', 'e', 'E', '-', '+']) {
            tok = &tok[..tok.len() - 1];
        }
        if let Ok(v) = tok.parse::<f64>() {
            out.push((tok.to_string(), v));
        }
        i = j;
    }
    out
}

/// Each free field's target values of the teacher's exercises (1-based step, field, values).
fn target_values(l: &Lesson) -> Vec<(usize, String, Vec<f64>)> {
    use lightlab::fields::FieldValue;
    let mut out = Vec::new();
    for (i, st) in l.steps.iter().enumerate() {
        let Some(ex) = &st.exercise else { continue };
        for f in &ex.fields {
            let v = match f.get(ex.target_scene().expect("a target scene")) {
                Some(FieldValue::Number(x)) => vec![x],
                Some(FieldValue::Triple(t)) => t.to_vec(),
                _ => continue,
            };
            out.push((i + 1, f.to_string(), v));
        }
    }
    out
}

/// The PNG's chunk names and their data.
fn png_chunks(bytes: &[u8]) -> Vec<(String, Vec<u8>)> {
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let mut out = Vec::new();
    let mut i = 8;
    while i + 8 <= bytes.len() {
        let n = u32::from_be_bytes(bytes[i..i + 4].try_into().unwrap()) as usize;
        let name = String::from_utf8_lossy(&bytes[i + 4..i + 8]).into_owned();
        out.push((name, bytes[i + 8..i + 8 + n].to_vec()));
        i += 12 + n;
    }
    out
}

#[test]
fn the_pack_holds_no_target_value_and_grades_as_the_teachers_folder() {
    let l = teacher();
    let tmp = tempfile::tempdir().expect("temp");
    let pack = tmp.path().join("pack");
    let o = run(&["lessons", "pack", s(&teacher_dir()), "-o", s(&pack)]);
    assert!(o.status.success(), "{}", text(&o));
    let mut names: Vec<String> = std::fs::read_dir(&pack)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert!(names.iter().all(|n| !n.ends_with("-target.toml")), "{names:?}");
    assert_eq!(
        names.iter().filter(|n| n.ends_with("-target.png")).count(),
        5,
        "{names:?}"
    );
    assert_eq!(names.len(), 16, "lesson.toml, 5 scenes, 5 texts, 5 images: {names:?}");

    // The student-facing files of the teacher's lesson (all but the targets): what the pack
    // may hold a number of as often as they do, since they are what a student sees anyway.
    let mut seen_by_students = String::new();
    for n in &names {
        if n.ends_with(".png") {
            continue;
        }
        seen_by_students.push_str(&std::fs::read_to_string(teacher_dir().join(n)).unwrap());
    }
    let mut in_pack = String::new();
    let fingerprint_line = format!("fingerprint = \"{}\"", l.fingerprint);
    let version_line = format!("lightlab = \"{}\"", submission::VERSION);
    for n in &names {
        let bytes = std::fs::read(pack.join(n)).unwrap();
        if n.ends_with(".png") {
            // A PNG: no text chunk at all (nothing of the scene rides along), and its pixels
            // are the target exactly as the grader renders it.
            for (chunk, data) in png_chunks(&bytes) {
                assert!(
                    !["tEXt", "zTXt", "iTXt"].contains(&chunk.as_str()),
                    "{n} has a {chunk} chunk: {:?}",
                    String::from_utf8_lossy(&data)
                );
            }
            continue;
        }
        let t = String::from_utf8(bytes).unwrap();
        if n == "lesson.toml" {
            assert_eq!(t.matches(&fingerprint_line).count(), 1, "{t}");
            assert_eq!(t.matches(&version_line).count(), 1, "{t}");
            in_pack.push_str(&t.replace(&fingerprint_line, "").replace(&version_line, ""));
        } else {
            in_pack.push_str(&t);
        }
    }
    let count = |hay: &str, v: f64| numbers(hay).iter().filter(|(_, x)| *x == v).count();
    for (step, field, values) in target_values(&l) {
        let written = lightlab::scene::to_toml(&target(&l, step as u32), None);
        for v in &values {
            // Every form the scene writer prints and the teacher wrote is a number token.
            assert!(numbers(&written).iter().any(|(_, x)| x == v), "{v} of {field}");
            assert!(
                count(&in_pack, *v) <= count(&seen_by_students, *v),
                "step {step}: {field}'s target value {v} is in the pack more often ({}) than in what students see anyway ({})",
                count(&in_pack, *v),
                count(&seen_by_students, *v)
            );
        }
        // A whole vector, as the writer prints it, appears nowhere.
        if values.len() == 3 {
            let shown = written
                .lines()
                .find(|x| numbers(x).iter().map(|(_, v)| *v).collect::<Vec<_>>() == values)
                .and_then(|x| x.split_once(" = ").map(|(_, r)| r.to_string()));
            if let Some(shown) = shown {
                assert!(
                    !in_pack.contains(&shown),
                    "step {step}: {field} = {shown} is in the pack"
                );
            }
        }
    }

    // The pack loads as a pack, with the teacher's fingerprint and the images as grading
    // renders them.
    let p = lesson::load(&pack).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(p.fingerprint, l.fingerprint);
    assert!(p.pack.is_some());
    for (a, b) in l.steps.iter().zip(&p.steps) {
        let (Some(ea), Some(eb)) = (&a.exercise, &b.exercise) else {
            continue;
        };
        assert_eq!(
            lightlab::grade::target_image(ea).unwrap(),
            lightlab::grade::target_image(eb).unwrap()
        );
        assert!(eb.target_scene().is_none());
        assert_eq!((ea.size, ea.pass, &ea.fields), (eb.size, eb.pass, &eb.fields));
        assert_eq!(a.scene, b.scene, "the locked values are the start's");
    }

    // The same class graded against the pack and against the teacher's folder: the same
    // verdicts and figures on all five exercises.
    let class = tmp.path().join("class");
    std::fs::create_dir(&class).unwrap();
    make_class(&class, &l);
    let a = run(&["grade", "--exercise", s(&teacher_dir()), s(&class), "--json"]);
    let b = run(&["grade", "--exercise", s(&pack), s(&class), "--json"]);
    let (_, ra) = json_rows(&a);
    let (_, rb) = json_rows(&b);
    assert_eq!(ra.len(), rb.len());
    let mut steps = std::collections::BTreeSet::new();
    for (x, y) in ra.iter().zip(&rb) {
        assert_eq!(x["file"], y["file"]);
        assert_eq!(x["verdict"], y["verdict"], "{x} / {y}");
        assert_eq!(x["metrics"], y["metrics"], "{}", x["file"]);
        if x["verdict"] != "not graded" {
            steps.insert(x["step"].as_u64().unwrap());
        }
    }
    assert_eq!(steps.len(), 5, "graded on all five exercises");
    // A pack is not packed again.
    let o = run(&["lessons", "pack", s(&pack), "-o", s(&tmp.path().join("again"))]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).contains("student pack already"), "{}", text(&o));
}

#[test]
fn a_folder_past_the_limit_is_refused_before_any_is_graded() {
    let tmp = tempfile::tempdir().expect("temp");
    for i in 0..1001 {
        std::fs::write(tmp.path().join(format!("{i:04}.toml")), "").unwrap();
    }
    let o = run(&["grade", "--exercise", s(&teacher_dir()), s(tmp.path())]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).contains("more than 1000 submissions"), "{}", text(&o));
    // Refused before any was read: no row, and no word of any file (each is an empty,
    // invalid submission that grading would name).
    assert!(!text(&o).contains(".toml"), "{}", text(&o));
}
