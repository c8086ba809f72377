//! `lightlab grade`: the target itself passes (exit 0), each exercise's start fails (exit 2),
//! a submission that changes a locked field is refused naming it (exit 1), and the JSON is
//! stable (the same bytes every run, a fixed set of keys, the schema named).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_lightlab"))
        .args(args)
        .output()
        .expect("the lightlab binary runs")
}

fn lesson_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/lessons/illumination-exercises")
}

/// (step number, start scene, target scene) of each shipped exercise.
fn exercises() -> Vec<(u32, PathBuf, PathBuf)> {
    let l = lightlab::lesson::load(&lesson_dir()).unwrap_or_else(|e| panic!("{e}"));
    let v: Vec<_> = l
        .steps
        .iter()
        .enumerate()
        .filter_map(|(i, s)| {
            let e = s.exercise.as_ref()?;
            Some((i as u32 + 1, s.scene_path.clone(), e.target_path.clone()))
        })
        .collect();
    assert_eq!(v.len(), 5, "the five exercises");
    v
}

fn grade(submission: &Path, step: u32, json: bool) -> Output {
    let dir = lesson_dir();
    let step = step.to_string();
    let mut args = vec![
        "grade",
        submission.to_str().unwrap(),
        "--exercise",
        dir.to_str().unwrap(),
        "--step",
        &step,
    ];
    if json {
        args.push("--json");
    }
    run(&args)
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

#[test]
fn the_target_passes_and_the_start_fails_for_every_exercise() {
    for (step, start, target) in exercises() {
        let o = grade(&target, step, false);
        assert_eq!(o.status.code(), Some(0), "step {step}, target: {}", text(&o));
        assert!(text(&o).contains("result        passed"), "{}", text(&o));
        let o = grade(&start, step, false);
        assert_eq!(o.status.code(), Some(2), "step {step}, start: {}", text(&o));
        let t = text(&o);
        assert!(t.contains("result        failed") && t.contains("FAIL"), "{t}");
        assert!(t.contains("hint "), "no hint for a failed start: {t}");
    }
}

#[test]
fn a_locked_field_is_refused_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    let (step, _, target) = &exercises()[0];
    // The target (which passes) with its light switched off: a locked field.
    let text_in = std::fs::read_to_string(target).unwrap();
    let changed = text_in.replace("type = \"point\"", "type = \"point\"\nenabled = false");
    assert_ne!(changed, text_in);
    let sub = dir.path().join("sub.toml");
    std::fs::write(&sub, changed).unwrap();
    for json in [false, true] {
        let o = grade(&sub, *step, json);
        assert_eq!(o.status.code(), Some(1), "{}", text(&o));
        let t = text(&o);
        assert!(t.contains("`light[0].enabled`"), "the field is not named: {t}");
        assert!(t.contains("locked"), "{t}");
        assert!(t.contains("material.diffuse only"), "the free field is not named: {t}");
        assert!(o.stdout.is_empty(), "a refused submission printed a result: {t}");
    }
}

#[test]
fn the_json_is_stable() {
    let (step, start, target) = &exercises()[1];
    let a = grade(start, *step, true);
    let b = grade(start, *step, true);
    assert_eq!(a.status.code(), Some(2));
    assert_eq!(a.stdout, b.stdout, "two runs differ");
    let v: serde_json::Value = serde_json::from_slice(&a.stdout).expect("JSON");
    let keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
    assert_eq!(
        keys,
        vec![
            "checks",
            "exercise",
            "height",
            "hints",
            "metrics",
            "passed",
            "renderer",
            "schema",
            "submission",
            "target",
            "width"
        ]
    );
    assert_eq!(v["schema"], "lightlab-grade/1");
    assert_eq!(v["passed"], false);
    let metrics: Vec<&str> = v["metrics"].as_object().unwrap().keys().map(String::as_str).collect();
    assert_eq!(
        metrics,
        vec![
            "flip_mean",
            "flip_p95",
            "flip_p99",
            "max_diff",
            "rmse",
            "share_over_1",
            "share_over_4"
        ]
    );
    let check = &v["checks"][0];
    let check_keys: Vec<&str> = check.as_object().unwrap().keys().map(String::as_str).collect();
    assert_eq!(check_keys, vec!["limit", "metric", "over", "passed", "value"]);
    assert_eq!(v["exercise"]["fields"], serde_json::json!(["material.shininess"]));
    assert_eq!(v["exercise"]["step"], 2);

    // The target against itself: every figure exactly zero, so the whole text is known.
    let o = grade(target, *step, true);
    assert_eq!(o.status.code(), Some(0));
    let expected = format!(
        r#"{{
  "checks": [
    {{
      "limit": 8.0,
      "metric": "max_diff",
      "over": 0.0,
      "passed": true,
      "value": 0.0
    }},
    {{
      "limit": 0.02,
      "metric": "flip_mean",
      "over": 0.0,
      "passed": true,
      "value": 0.0
    }}
  ],
  "exercise": {{
    "fields": [
      "material.shininess"
    ],
    "lesson": "{lesson}",
    "step": 2,
    "title": "Exercise 2: ns from the size of the highlight"
  }},
  "height": 160,
  "hints": [],
  "metrics": {{
    "flip_mean": 0.0,
    "flip_p95": 0.0,
    "flip_p99": 0.0,
    "max_diff": 0,
    "rmse": 0.0,
    "share_over_1": 0.0,
    "share_over_4": 0.0
  }},
  "passed": true,
  "renderer": "cpu-f64",
  "schema": "lightlab-grade/1",
  "submission": "{target}",
  "target": "{target}",
  "width": 160
}}
"#,
        lesson = lesson_dir().display(),
        target = target.display()
    );
    assert_eq!(String::from_utf8_lossy(&o.stdout), expected);
}

#[test]
fn a_target_scene_with_rule_options() {
    let (_, start, target) = &exercises()[0];
    let (s, t) = (start.to_str().unwrap(), target.to_str().unwrap());
    // The default rule (flip_mean 0.02, max_diff 8) fails the start ...
    let o = run(&["grade", s, "--target", t]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    // ... a rule it meets passes it, the size is the one asked for, and --diff writes the
    // heat map.
    let dir = tempfile::tempdir().unwrap();
    let diff = dir.path().join("diff.png");
    let o = run(&[
        "grade",
        s,
        "--target",
        t,
        "--max-diff",
        "255",
        "--size",
        "40x30",
        "--json",
        "--diff",
        diff.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let heat = image::open(&diff).expect("the heat map is a PNG").to_rgb8();
    assert_eq!(heat.dimensions(), (40, 30));
    assert!(
        heat.pixels().any(|p| p.0 != [0, 0, 0]),
        "the heat map shows no difference"
    );
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!((v["width"].as_u64(), v["height"].as_u64()), (Some(40), Some(30)));
    assert_eq!(v["exercise"], serde_json::Value::Null);
    assert_eq!(v["checks"].as_array().unwrap().len(), 1);
    // Rule options belong to --target; a step that is no exercise is named.
    let o = run(&[
        "grade",
        s,
        "--exercise",
        lesson_dir().to_str().unwrap(),
        "--step",
        "1",
        "--max-diff",
        "3",
    ]);
    assert_eq!(
        o.status.code(),
        Some(1),
        "a usage error is not a failed submission: {}",
        text(&o)
    );
    assert!(text(&o).contains("--max-diff"), "{}", text(&o));
    let illumination = lesson_dir().with_file_name("illumination");
    let o = run(&["grade", s, "--exercise", illumination.to_str().unwrap(), "--step", "3"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).contains("is not an exercise"), "{}", text(&o));
    let o = run(&["grade", s, "--target", t, "--max-flip-mean", "3"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).contains("--max-flip-mean"), "{}", text(&o));
}
