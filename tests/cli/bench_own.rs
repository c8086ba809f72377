//! `lightlab bench --own-setting [--json]`: the shape of what it prints and its errors (never
//! its timings). Needs a GPU adapter (lavapipe is enough); fails, never skips, without one.

use std::path::PathBuf;
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_lightlab"))
        .args(args)
        .output()
        .expect("the lightlab binary runs")
}

fn scene(name: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("assets/scenes")
        .join(name)
        .to_string_lossy()
        .into_owned()
}

#[test]
fn own_setting_json_has_one_row_per_scene_with_every_field() {
    let (a, b) = (scene("gouraud-coarse.toml"), scene("three-lights.toml"));
    let o = run(&[
        "bench",
        "--own-setting",
        "--json",
        "--frames",
        "2",
        "--size",
        "40x30",
        &a,
        &b,
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8(o.stdout).unwrap();
    // Nothing but the one JSON object on stdout, its fields in the documented order.
    let json: serde_json::Value = serde_json::from_str(stdout.trim()).expect("stdout is one JSON object");
    assert_eq!(json.as_object().unwrap().len(), 1, "{stdout}");
    let rows = json["scenes"].as_array().expect("a scenes array");
    assert_eq!(rows.len(), 2);
    let keys = [
        "scene",
        "triangles",
        "size",
        "median_ms",
        "min_ms",
        "first_ms",
        "device_ms",
    ];
    let mut at = 0;
    for k in keys {
        let i = stdout[at..]
            .find(&format!("\"{k}\":"))
            .unwrap_or_else(|| panic!("{k} in order: {stdout}"));
        at += i;
    }
    for (row, name) in rows.iter().zip(["gouraud-coarse.toml", "three-lights.toml"]) {
        assert_eq!(row.as_object().unwrap().len(), keys.len(), "{row}");
        assert_eq!(row["scene"], name);
        assert_eq!(row["size"], "40x30");
        assert!(row["triangles"].as_u64().unwrap() > 0, "{row}");
        let ms = |k: &str| row[k].as_f64().unwrap_or_else(|| panic!("{k} is a number: {row}"));
        for k in ["median_ms", "min_ms", "first_ms", "device_ms"] {
            assert!(ms(k).is_finite() && ms(k) > 0.0, "{k}: {row}");
        }
        assert!(ms("min_ms") <= ms("median_ms"), "{row}");
    }
    assert_eq!(rows[0]["device_ms"], rows[1]["device_ms"], "one device per run");
    let tris_a = rows[0]["triangles"].as_u64().unwrap();
    let tris_b = rows[1]["triangles"].as_u64().unwrap();
    assert_ne!(tris_a, tris_b, "each scene's own mesh");
}

#[test]
fn own_setting_without_json_prints_a_line_per_scene() {
    let o = run(&[
        "bench",
        "--own-setting",
        "--frames",
        "1",
        "--size",
        "16x16",
        &scene("three-lights.toml"),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8(o.stdout).unwrap();
    assert!(stdout.starts_with("three-lights.toml: "), "{stdout}");
    assert!(stdout.contains("median") && stdout.contains("adapter:"), "{stdout}");
}

#[test]
fn own_setting_errors_are_clear_and_write_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("missing.toml");
    let o = run(&["bench", "--own-setting", "--json", missing.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("missing.toml") && err.contains("cannot read"), "{err}");
    assert!(o.stdout.is_empty(), "no JSON for a failed run");

    let broken = dir.path().join("broken.toml");
    std::fs::write(&broken, "[material]\nshininess = -3\n").unwrap();
    let o = run(&[
        "bench",
        "--own-setting",
        "--json",
        &scene("three-lights.toml"),
        broken.to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("broken.toml") && err.contains("shininess"), "{err}");
    assert!(o.stdout.is_empty(), "every scene is checked before any is timed");

    // A usage error: status 1, as every error (2 is only "compared and failed").
    let o = run(&["bench", "--json", &scene("three-lights.toml")]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--own-setting"));

    for (flag, value, says) in [("--frames", "0", "out of range"), ("--size", "0x10", "out of range")] {
        let o = run(&[
            "bench",
            "--own-setting",
            "--json",
            flag,
            value,
            &scene("three-lights.toml"),
        ]);
        assert!(!o.status.success(), "{flag} {value}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(says), "{flag} {value}: {err}");
        assert!(o.stdout.is_empty());
    }
}
