use std::path::{Path, PathBuf};

use super::*;

const SCENE: &str = "[[light]]\ntype = \"point\"\nposition = [-2.0, 2.0, 2.0]\n";

/// A lesson folder with `lesson.toml` = `toml` and, for each `(name, text)`, a file.
fn folder(toml: &str, files: &[(&str, &str)]) -> tempfile::TempDir {
    let d = tempfile::tempdir().expect("temp dir");
    std::fs::write(d.path().join(LESSON_FILE), toml).expect("write");
    for (name, text) in files {
        std::fs::write(d.path().join(name), text).expect("write");
    }
    d
}

const GOOD: &str = "title = \"Test\"\n\n[[step]]\ntitle = \"One\"\nscene = \"a.toml\"\ntext = \"a.md\"\ntry = [\"x\", \"y\"]\n\n\
                    [[step]]\ntitle = \"Two: more\"\nscene = \"a.toml\"\ntext = \"a.md\"\n";

fn good_files() -> Vec<(&'static str, &'static str)> {
    vec![("a.toml", SCENE), ("a.md", "Some *text*.\n")]
}

/// Loads a broken lesson and returns its one problem's formatted message.
fn one_problem(toml: &str, files: &[(&str, &str)]) -> (LessonError, String) {
    let d = folder(toml, files);
    let e = load(d.path()).expect_err("a broken lesson was accepted");
    let s = e.to_string();
    assert!(s.contains("lesson.toml:"), "the message lacks the file: {s}");
    (e, s)
}

#[test]
fn a_good_lesson_loads() {
    let d = folder(GOOD, &good_files());
    for p in [d.path().to_path_buf(), d.path().join(LESSON_FILE)] {
        let l = load(&p).expect("loads");
        assert_eq!(l.title, "Test");
        assert_eq!(l.len(), 2);
        assert_eq!(l.steps[0].title, "One");
        assert_eq!(l.steps[1].title, "Two: more");
        assert_eq!(l.steps[0].try_this, vec!["x".to_string(), "y".to_string()]);
        assert!(l.steps[1].try_this.is_empty());
        assert_eq!(l.steps[0].text, "Some *text*.\n");
        assert_eq!(l.steps[0].scene_path, d.path().join("a.toml"));
        assert_eq!(l.steps[0].scene.lights.len(), 1);
        assert_eq!(l.dir, d.path());
        assert_eq!(
            (
                l.next_index(0),
                l.next_index(1),
                l.previous_index(0),
                l.previous_index(1)
            ),
            (1, 1, 0, 0)
        );
        assert_eq!(l.file_stem(1), "02-two");
    }
}

#[test]
fn slugs_and_stems() {
    assert_eq!(slug("Specular & ns"), "specular-ns");
    assert_eq!(slug("  Why lighting?  "), "why-lighting");
    assert_eq!(slug("Ünïcode!"), "n-code");
    assert_eq!(slug("???"), "");
    assert_eq!(numbered_stem(0, 9, "A b"), "01-a-b");
    assert_eq!(numbered_stem(4, 120, "x"), "005-x");
    assert_eq!(numbered_stem(2, 3, "!!"), "03");
}

#[test]
fn malformed_toml() {
    let (_, s) = one_problem("title = \"T\"\n[[step]\n", &[]);
    assert!(s.contains("lesson.toml:2:"), "{s}");
}

#[test]
fn unknown_top_level_key() {
    let (_, s) = one_problem(&format!("colour = 1\n{GOOD}"), &good_files());
    assert!(
        s.contains(":1:1:") && s.contains("colour") && s.contains("unknown field"),
        "{s}"
    );
}

#[test]
fn unknown_step_key() {
    let text = GOOD.replace("text = \"a.md\"\ntry", "text = \"a.md\"\nhint = \"h\"\ntry");
    let (_, s) = one_problem(&text, &good_files());
    assert!(
        s.contains(":7:") && s.contains("`step[0].hint`") && s.contains("unknown field"),
        "{s}"
    );
}

#[test]
fn wrong_type() {
    let text = GOOD.replace("try = [\"x\", \"y\"]", "try = \"x\"");
    let (_, s) = one_problem(&text, &good_files());
    assert!(
        s.contains(":7:") && s.contains("`step[0].try`") && s.contains("expected"),
        "{s}"
    );
}

#[test]
fn missing_title() {
    let (e, s) = one_problem(&GOOD.replacen("title = \"Test\"\n", "", 1), &good_files());
    assert_eq!(e.problems().len(), 1, "{s}");
    assert!(s.contains(":1:1: `title`: missing"), "{s}");
}

#[test]
fn empty_title() {
    let (_, s) = one_problem(&GOOD.replace("title = \"One\"", "title = \"  \""), &good_files());
    assert!(s.contains(":4:9: `step[0].title`: must not be empty"), "{s}");
}

#[test]
fn no_steps() {
    let (_, s) = one_problem("title = \"T\"\n", &[]);
    assert!(s.contains("`step`") && s.contains("no steps"), "{s}");
}

#[test]
fn step_without_scene_key() {
    let (_, s) = one_problem(&GOOD.replacen("scene = \"a.toml\"\n", "", 1), &good_files());
    assert!(s.contains("`step[0].scene`: missing"), "{s}");
    // Located at the step's table.
    assert!(s.contains("lesson.toml:3:") || s.contains("lesson.toml:4:"), "{s}");
}

#[test]
fn missing_scene_file() {
    let text = GOOD.replacen("scene = \"a.toml\"", "scene = \"gone.toml\"", 1);
    let (_, s) = one_problem(&text, &good_files());
    assert!(
        s.contains(":5:9: `step[0].scene`: scene file gone.toml does not exist"),
        "{s}"
    );
}

#[test]
fn broken_scene_carries_its_own_located_errors() {
    let mut files = good_files();
    files.push(("bad.toml", "[material]\nshininess = -3.0\n"));
    let text = GOOD.replace(
        "title = \"Two: more\"\nscene = \"a.toml\"",
        "title = \"Two: more\"\nscene = \"bad.toml\"",
    );
    let (e, s) = one_problem(&text, &files);
    assert!(
        s.contains(":11:9: `step[1].scene`: scene file bad.toml has an error:"),
        "{s}"
    );
    assert!(s.contains("bad.toml:2:13: `material.shininess`"), "{s}");
    let p = &e.problems()[0];
    assert!(p.scene_error.as_ref().is_some_and(|se| se.problems().len() == 1));
}

#[test]
fn missing_text_file() {
    let text = GOOD.replacen("text = \"a.md\"", "text = \"nope.md\"", 1);
    let (_, s) = one_problem(&text, &good_files());
    assert!(
        s.contains(":6:8: `step[0].text`: text file nope.md cannot be read"),
        "{s}"
    );
}

#[test]
fn text_not_utf8() {
    let d = folder(GOOD, &[("a.toml", SCENE)]);
    std::fs::write(d.path().join("a.md"), [0x66u8, 0xff, 0xfe]).expect("write");
    let s = load(d.path()).expect_err("accepted").to_string();
    assert!(s.contains("`step[0].text`: text file a.md is not UTF-8"), "{s}");
}

#[test]
fn empty_try_entry() {
    let text = GOOD.replace("try = [\"x\", \"y\"]", "try = [\"x\", \"\"]");
    let (_, s) = one_problem(&text, &good_files());
    assert!(s.contains(":7:13: `step[0].try[1]`: must not be empty"), "{s}");
}

#[test]
fn every_mistake_is_reported() {
    let text = GOOD.replacen("scene = \"a.toml\"", "scene = \"gone.toml\"", 1).replace(
        "title = \"Two: more\"\nscene = \"a.toml\"\ntext = \"a.md\"",
        "title = \"Two: more\"\nscene = \"a.toml\"\ntext = \"x.md\"",
    );
    let (e, s) = one_problem(&text, &good_files());
    assert_eq!(e.problems().len(), 2, "{s}");
}

#[test]
fn lesson_file_not_utf8_or_missing() {
    let d = tempfile::tempdir().expect("temp dir");
    std::fs::write(d.path().join(LESSON_FILE), [0xffu8, 0x00]).expect("write");
    let s = load(d.path()).expect_err("accepted").to_string();
    assert!(s.contains("lesson.toml:1:1: the file is not UTF-8"), "{s}");
    let missing: PathBuf = d.path().join("nowhere");
    let e = load(&missing).expect_err("accepted");
    assert!(matches!(e, LessonError::Read { .. }), "{e}");
    assert!(e.to_string().contains("nowhere: cannot read the lesson file"), "{e}");
}

#[test]
fn shipped_lessons_exist() {
    let v = shipped();
    assert!(v.iter().any(|p| p.ends_with(Path::new("illumination"))), "{v:?}");
}

/// A lesson of one exercise step, `[step.exercise]` = `exercise`, starting from `SCENE` and
/// aiming at `TARGET` (the same scene with another kd).
fn exercise_lesson(exercise: &str) -> String {
    format!(
        "title = \"E\"\n\n[[step]]\ntitle = \"Find kd\"\nscene = \"a.toml\"\ntext = \"a.md\"\n\n[step.exercise]\n{exercise}"
    )
}

const TARGET: &str =
    "[material]\ndiffuse = [0.7, 0.3, 0.2]\n\n[[light]]\ntype = \"point\"\nposition = [-2.0, 2.0, 2.0]\n";

fn exercise_files() -> Vec<(&'static str, &'static str)> {
    vec![("a.toml", SCENE), ("a.md", "Text.\n"), ("t.toml", TARGET)]
}

const GOOD_EXERCISE: &str =
    "target = \"t.toml\"\nfields = [\"material.diffuse\"]\npass = { flip_mean = 0.02, max_diff = 8 }\n";

#[test]
fn an_exercise_step_loads_with_its_target_fields_rule_and_size() {
    let d = folder(&exercise_lesson(GOOD_EXERCISE), &exercise_files());
    let l = load(d.path()).unwrap_or_else(|e| panic!("{e}"));
    let e = l.steps[0].exercise.as_ref().expect("the step has an exercise");
    assert_eq!(e.fields, vec![FieldPath::parse("material.diffuse").unwrap()]);
    assert_eq!(e.pass.flip_mean, Some(0.02));
    assert_eq!(e.pass.max_diff, Some(8));
    assert_eq!(e.pass.rmse, None);
    assert_eq!(e.size, [exercise::DEFAULT_SIZE; 2]);
    assert_eq!(
        e.target_scene().expect("a scene").material.diffuse.to_array(),
        [0.7, 0.3, 0.2]
    );
    let sized = format!("{GOOD_EXERCISE}size = [64, 48]\n");
    let d = folder(&exercise_lesson(&sized), &exercise_files());
    assert_eq!(
        load(d.path()).unwrap().steps[0].exercise.as_ref().unwrap().size,
        [64, 48]
    );
}

#[test]
fn exercise_mistakes_are_located_and_named() {
    let cases: [(&str, &str, &str); 8] = [
        (
            "target = \"t.toml\"\nfields = [\"material.kd\"]\npass = { flip_mean = 0.02 }\n",
            "step[0].exercise.fields[0]",
            "`material.kd` is not a scene field",
        ),
        (
            "target = \"t.toml\"\nfields = [\"object\"]\npass = { flip_mean = 0.02 }\n",
            "step[0].exercise.fields[0]",
            "cannot be free",
        ),
        (
            "target = \"t.toml\"\nfields = [\"light[3].position\"]\npass = { flip_mean = 0.02 }\n",
            "step[0].exercise.fields[0]",
            "has no `light[3].position`",
        ),
        (
            "target = \"t.toml\"\nfields = [\"material.shininess\"]\npass = { flip_mean = 0.02 }\n",
            "step[0].exercise.target",
            "differs from the step's scene in `material.diffuse`",
        ),
        (
            "target = \"t.toml\"\nfields = [\"material.diffuse\"]\npass = { flip_mean = 2.0 }\n",
            "step[0].exercise.pass.flip_mean",
            "from 0 to 1",
        ),
        (
            "target = \"t.toml\"\nfields = [\"material.diffuse\"]\npass = { sharpness = 1.0 }\n",
            "step[0].exercise.pass.sharpness",
            "is not a figure of the comparison",
        ),
        (
            "target = \"t.toml\"\nfields = [\"material.diffuse\"]\npass = { max_diff = 8 }\nsize = [8, 2000]\n",
            "step[0].exercise.size",
            "each 16 to 1024",
        ),
        (
            "target = \"missing.toml\"\nfields = [\"material.diffuse\"]\npass = { max_diff = 8 }\n",
            "step[0].exercise.target",
            "does not exist",
        ),
    ];
    for (exercise, key, words) in cases {
        let (e, s) = one_problem(&exercise_lesson(exercise), &exercise_files());
        assert_eq!(e.problems().len(), 1, "{s}");
        assert_eq!(e.problems()[0].key, key, "{s}");
        assert!(s.contains(words), "{s}");
        assert!(e.problems()[0].line >= 8, "not located in the exercise table: {s}");
    }
    let (e, s) = one_problem(&exercise_lesson("fields = [\"material.diffuse\"]\n"), &exercise_files());
    let keys: Vec<&str> = e.problems().iter().map(|p| p.key.as_str()).collect();
    assert_eq!(keys, vec!["step[0].exercise.target", "step[0].exercise.pass"], "{s}");
}
