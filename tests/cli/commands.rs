//! The `lightlab` binary end to end: shipped scenes render, broken scene files fail with an
//! error naming file, line, key and range, `eval` prints the model's terms.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_lightlab"))
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("the lightlab binary runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn shipped_scenes() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(root().join("assets/scenes"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    v.sort();
    assert!(v.len() >= 6, "the shipped scenes are missing");
    v
}

#[test]
fn every_shipped_scene_renders_on_the_cpu() {
    let dir = tempfile::tempdir().unwrap();
    for scene in shipped_scenes() {
        let out = dir.path().join("out.png");
        let o = run(&[
            "render",
            scene.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--backend",
            "cpu",
            "--size",
            "160x120",
        ]);
        assert!(o.status.success(), "{}: {}", scene.display(), stderr(&o));
        let img = image::open(&out).unwrap().to_rgb8();
        assert_eq!(img.dimensions(), (160, 120));
        // The object covers a good part of the frame and something in it is lit.
        let lit = img.pixels().filter(|p| p.0.iter().any(|&c| c > 40)).count();
        assert!(lit > 160 * 120 / 10, "{}: only {lit} lit pixels", scene.display());
        std::fs::remove_file(&out).unwrap();
    }
}

#[test]
fn cpu_render_is_deterministic_and_encodes_linear_by_default() {
    let dir = tempfile::tempdir().unwrap();
    let scene = root().join("assets/scenes/lecture-point-light.toml");
    let a = dir.path().join("a.png");
    let b = dir.path().join("b.png");
    let s = dir.path().join("s.png");
    for (p, extra) in [(&a, None), (&b, None), (&s, Some("--srgb"))] {
        let mut args = vec![
            "render",
            scene.to_str().unwrap(),
            "-o",
            p.to_str().unwrap(),
            "--backend",
            "cpu",
            "--size",
            "96x96",
        ];
        args.extend(extra);
        assert!(run(&args).status.success());
    }
    assert_eq!(
        std::fs::read(&a).unwrap(),
        std::fs::read(&b).unwrap(),
        "two renders differ"
    );
    // sRGB encoding brightens every mid-tone pixel.
    let (la, ls) = (image::open(&a).unwrap().to_rgb8(), image::open(&s).unwrap().to_rgb8());
    let centre = (48, 48);
    assert!(ls.get_pixel(centre.0, centre.1).0[0] > la.get_pixel(centre.0, centre.1).0[0]);
}

#[test]
fn term_images_add_up_to_the_full_image() {
    // With nothing over 1, emission + ambient + diffuse + specular = full (within rounding:
    // each term is rounded to 8 bits on its own, so up to 2 steps apart).
    let dir = tempfile::tempdir().unwrap();
    let scene = root().join("assets/scenes/lecture-point-light.toml");
    let mut imgs = Vec::new();
    for term in ["full", "emission", "ambient", "diffuse", "specular"] {
        let p = dir.path().join(format!("{term}.png"));
        let o = run(&[
            "render",
            scene.to_str().unwrap(),
            "-o",
            p.to_str().unwrap(),
            "--backend",
            "cpu",
            "--size",
            "64x64",
            "--term",
            term,
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        imgs.push(image::open(&p).unwrap().to_rgb8());
    }
    let mut worst = 0i32;
    for (i, full) in imgs[0].pixels().enumerate() {
        let sum: i32 = imgs[1..].iter().map(|im| im.as_raw()[3 * i] as i32).sum();
        if full.0[0] < 250 {
            worst = worst.max((sum - full.0[0] as i32).abs());
        }
    }
    assert!(worst <= 2, "terms do not add up: worst {worst} steps");
}

fn write_scene(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// A minimal valid scene, into which each broken case splices its mistake.
const BASE: &str = r#"model = "opengl"
[object]
shape = "sphere"
[[light]]
type = "point"
position = [1.0, 1.0, 1.0]
"#;

#[test]
fn broken_scene_files_name_file_line_key_and_range() {
    let dir = tempfile::tempdir().unwrap();
    // (file text, expected fragments of the message)
    let cases: Vec<(&str, String, Vec<&str>)> = vec![
        ("syntax", "model = \"opengl\"\n[object\nshape = \"sphere\"\n".into(), vec![":2:"]),
        ("unknown-key", format!("{BASE}brightness = 2\n"), vec![":7:", "brightness"]),
        ("wrong-type", format!("{BASE}[material]\nshininess = \"high\"\n"), vec![":8:", "shininess"]),
        ("nan", format!("{BASE}[material]\nshininess = nan\n"), vec![":8:", "material.shininess", "finite"]),
        ("out-of-range", format!("{BASE}[material]\nshininess = -2.0\n"), vec![":8:", "material.shininess", "0 to 1e30", "OpenGL itself takes 0 to 128"]),
        (
            "cutoff",
            "model = \"opengl\"\n[[light]]\ntype = \"spot\"\nposition = [0.0, 1.0, 0.0]\ndirection = [0.0, -1.0, 0.0]\ncutoff = 195.0\n".into(),
            vec![":6:", "light[0].cutoff", "0 to 180", "OpenGL itself takes 0 to 90"],
        ),
        ("light-type", "[[light]]\ntype = \"laser\"\n".into(), vec![":2:", "light[0].type", "\"spot\""]),
        (
            "unused-key",
            "[[light]]\ntype = \"point\"\nposition = [0.0, 1.0, 0.0]\ncutoff = 30.0\n".into(),
            vec![":4:", "light[0].cutoff", "point light has no `cutoff`"],
        ),
        ("missing-position", "[[light]]\ntype = \"point\"\n".into(), vec![":1:", "light[0].position", "missing"]),
        (
            "negative-attenuation",
            "[[light]]\ntype = \"point\"\nposition = [0.0, 1.0, 0.0]\nattenuation = [1.0, -0.5, 0.0]\n".into(),
            vec![":4:", "light[0].attenuation", "negative"],
        ),
        ("preset", format!("{BASE}[material]\npreset = \"unobtainium\"\n"), vec![":8:", "material.preset", "pewter"]),
        ("obj-missing", "[object]\nobj = \"nowhere.obj\"\n".into(), vec![":2:", "object.obj", "does not exist"]),
        ("eye-at-target", "[camera]\neye = [0.0, 0.0, 0.0]\n".into(), vec![":2:", "camera.eye", "target"]),
        ("zero-direction", "[[light]]\ntype = \"directional\"\ndirection = [0.0, 0.0, 0.0]\n".into(), vec![":3:", "zero vector"]),
        ("colour", format!("{BASE}color = [1.0, 2.0, -1.0]\n"), vec![":7:", "light[0].color", "blue", "0 to 1000"]),
        ("detail", "[object]\nshape = \"torus\"\ndetail = 2\n".into(), vec![":3:", "object.detail", "4 to 1024"]),
        ("array-length", "[ambient]\ncolor = [0.1, 0.2]\n".into(), vec![":2:", "length"]),
    ];
    for (name, text, expect) in cases {
        let scene = write_scene(dir.path(), &format!("{name}.toml"), &text);
        let out = dir.path().join(format!("{name}.png"));
        let o = run(&[
            "render",
            scene.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--backend",
            "cpu",
            "--size",
            "32x32",
        ]);
        let err = stderr(&o);
        assert!(!o.status.success(), "{name}: accepted");
        assert_eq!(o.status.code(), Some(1), "{name}: {err}");
        assert!(
            err.contains(&format!("{name}.toml:")),
            "{name}: message lacks the file: {err}"
        );
        for e in expect {
            assert!(err.contains(e), "{name}: message lacks `{e}`: {err}");
        }
        assert!(!err.contains("panicked"), "{name}: {err}");
        assert!(!out.exists(), "{name}: an image was written");
    }
}

#[test]
fn bad_arguments_are_refused_before_work_starts() {
    let dir = tempfile::tempdir().unwrap();
    let scene = root().join("assets/scenes/lecture-point-light.toml");
    let out = dir.path().join("x.png");
    let o = run(&[
        "render",
        scene.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--size",
        "100000x100000",
    ]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("1 to 8192"), "{}", stderr(&o));
    let o = run(&[
        "render",
        scene.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--size",
        "8192x8192",
    ]);
    assert!(stderr(&o).contains("at most 12000000"), "{}", stderr(&o));
    let o = run(&[
        "render",
        scene.to_str().unwrap(),
        "-o",
        "/nonexistent-dir/x.png",
        "--backend",
        "cpu",
        "--size",
        "8x8",
    ]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("/nonexistent-dir/x.png"), "{}", stderr(&o));
    let o = run(&[
        "render",
        "/no/such/scene.toml",
        "-o",
        out.to_str().unwrap(),
        "--backend",
        "cpu",
    ]);
    assert!(
        stderr(&o).contains("/no/such/scene.toml: cannot read"),
        "{}",
        stderr(&o)
    );
    assert!(!out.exists());
}

#[test]
fn a_failed_render_keeps_the_previous_image() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("keep.png");
    std::fs::write(&out, b"previous").unwrap();
    let bad = write_scene(dir.path(), "bad.toml", "model = \"nope\"\n");
    let o = run(&[
        "render",
        bad.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--backend",
        "cpu",
    ]);
    assert!(!o.status.success());
    assert_eq!(std::fs::read(&out).unwrap(), b"previous");
}

#[test]
fn eval_prints_the_lectures_terms() {
    // Textbook, Ia = 0.5, ka 0.1, kd 0.6, ks 0.3, ns 10, light at (0,0,2) with [1,0.5,0.25]:
    // at P = 0 with N = z: f_rad = 1/3, N·L = 1, V·R = 1, I = 0.05 + (0.6 + 0.3)/3 = 0.35.
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(
        dir.path(),
        "s.toml",
        "[camera]\neye = [0.0, 0.0, 5.0]\n[ambient]\ncolor = [0.5, 0.5, 0.5]\n[material]\nambient = [0.1, 0.1, 0.1]\n\
         diffuse = [0.6, 0.6, 0.6]\nspecular = [0.3, 0.3, 0.3]\nshininess = 10.0\n[[light]]\ntype = \"point\"\n\
         position = [0.0, 0.0, 2.0]\nattenuation = [1.0, 0.5, 0.25]\n",
    );
    let pts = dir.path().join("p.json");
    std::fs::write(
        &pts,
        r#"[{"position":[0,0,0],"normal":[0,0,1]}, {"position":[0,0,0],"normal":[0,0,-1]}]"#,
    )
    .unwrap();
    let o = run(&["eval", scene.to_str().unwrap(), pts.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let s0 = &v["samples"][0];
    let c = s0["color"][0].as_f64().unwrap();
    assert!((c - 0.35).abs() < 1e-12, "{c}");
    let l = &s0["terms"]["lights"][0];
    assert!((l["f_rad"].as_f64().unwrap() - 1.0 / 3.0).abs() < 1e-12);
    assert_eq!(l["distance"].as_f64(), Some(2.0));
    assert!((l["v_dot_r"].as_f64().unwrap() - 1.0).abs() < 1e-12);
    // The second point faces away from the eye: back facing, lit by ambient only.
    assert_eq!(v["samples"][1]["facing"], "back");
    assert!((v["samples"][1]["color"][0].as_f64().unwrap() - 0.05).abs() < 1e-12);

    std::fs::write(&pts, "[{\"position\":[0,0,0]}]").unwrap();
    let o = run(&["eval", scene.to_str().unwrap(), pts.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("p.json:1:"), "{}", stderr(&o));
}

#[test]
fn compare_reports_and_fails_past_thresholds() {
    let dir = tempfile::tempdir().unwrap();
    let a = dir.path().join("a.png");
    let b = dir.path().join("b.png");
    image::RgbImage::from_pixel(32, 32, image::Rgb([100, 100, 100]))
        .save(&a)
        .unwrap();
    let mut img = image::RgbImage::from_pixel(32, 32, image::Rgb([100, 100, 100]));
    img.put_pixel(3, 3, image::Rgb([110, 100, 100]));
    img.save(&b).unwrap();
    let o = run(&["compare", a.to_str().unwrap(), a.to_str().unwrap(), "--max-diff", "0"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let diff = dir.path().join("d.png");
    let o = run(&[
        "compare",
        a.to_str().unwrap(),
        b.to_str().unwrap(),
        "--max-diff",
        "4",
        "--json",
        "--diff",
        diff.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["max_diff"], 10);
    assert_eq!(v["pass"], false);
    assert!(diff.exists());
}

#[cfg(feature = "gpu")]
#[test]
fn msaa_renders_smoother_edges_and_bad_counts_are_refused() {
    // Needs a GPU adapter (lavapipe is enough); fails, never skips, without one.
    let dir = tempfile::tempdir().unwrap();
    let scene = root().join("assets/scenes/lecture-point-light.toml");
    let scene = scene.to_str().unwrap();
    let png = |name: &str| dir.path().join(name).to_str().unwrap().to_string();
    let (one, four, bad) = (png("one.png"), png("four.png"), png("bad.png"));
    for (out, n) in [(&one, "1"), (&four, "4")] {
        let o = run(&["render", scene, "-o", out, "--size", "64x64", "--msaa", n]);
        assert!(o.status.success(), "--msaa {n}: {}", stderr(&o));
    }
    assert_ne!(
        std::fs::read(&one).unwrap(),
        std::fs::read(&four).unwrap(),
        "4 samples change the silhouette"
    );
    let o = run(&["render", scene, "-o", &bad, "--size", "64x64", "--msaa", "3"]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("3 samples per pixel is not available") && stderr(&o).contains("allowed: 1, "),
        "{}",
        stderr(&o)
    );
    let o = run(&["render", scene, "-o", &bad, "--msaa", "4", "--backend", "cpu"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("--msaa 4 needs the GPU renderer"), "{}", stderr(&o));
    let o = run(&["render", scene, "-o", &bad, "--msaa", "0"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("0 is not in 1..=64"), "{}", stderr(&o));
    assert!(!Path::new(&bad).exists());
}

#[cfg(feature = "gpu")]
#[test]
fn bench_writes_its_table_csv_json_and_plot() {
    // Needs a GPU adapter (lavapipe is enough); fails, never skips, without one.
    let dir = tempfile::tempdir().unwrap();
    let scene = root().join("assets/scenes/gouraud-coarse.toml");
    let out = dir.path().join("bench");
    let o = run(&[
        "bench",
        scene.to_str().unwrap(),
        "--size",
        "48x48",
        "--frames",
        "1",
        "--no-scaling",
        "--no-cpu",
        "--msaa",
        "3,4",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("skipped 3"), "{stdout}");
    assert!(stdout.contains("msaa4"), "{stdout}");
    let csv = std::fs::read_to_string(out.join("bench.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = header.iter().position(|h| *h == "samples").expect("a samples column");
    let samples: Vec<&str> = csv.lines().skip(1).map(|l| l.split(',').nth(col).unwrap()).collect();
    assert!(
        samples.contains(&"4") && samples.contains(&"1") && !samples.contains(&"3"),
        "{samples:?}"
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("bench.json")).unwrap()).unwrap();
    assert_eq!(json["rows"].as_array().unwrap().len(), csv.lines().count() - 1);
    let plot = image::open(out.join("gouraud-coarse.png")).unwrap();
    assert_eq!((plot.width(), plot.height()), (900, 560));
}

/// A reader that stops early (`lightlab code scene.toml | head`) ends the command quietly
/// with SIGPIPE's status (141), not a panic; checked for `code`, `eval` and `compare`.
#[test]
fn a_closed_pipe_on_stdout_stops_quietly() {
    let scene = root().join("assets/scenes/three-lights.toml");
    let snap = root().join("tests/snapshots/three-lights.png");
    let dir = tempfile::tempdir().unwrap();
    let pts = dir.path().join("points.json");
    std::fs::write(&pts, r#"[{"position":[0,0,1],"normal":[0,0,1]}]"#).unwrap();
    let (scene, snap, pts) = (scene.to_str().unwrap(), snap.to_str().unwrap(), pts.to_str().unwrap());
    let cases: [&[&str]; 3] = [&["code", scene], &["eval", scene, pts], &["compare", snap, snap]];
    for args in cases {
        // Standard output is a pipe whose reading end is closed before the command starts,
        // so its first write fails whatever the scheduling.
        let (reader, writer) = std::io::pipe().unwrap();
        drop(reader);
        let child = bin()
            .args(args)
            .stdout(std::process::Stdio::from(writer))
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        let o = child.wait_with_output().unwrap();
        let err = stderr(&o);
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        assert_eq!(o.status.code(), Some(141), "{args:?}: {err}");
    }
}

/// A build without the GPU renderer renders on the CPU when no backend is named, refuses
/// `--backend gpu` with a message naming the missing feature, writes nothing then, and has no
/// `bench`; without the explorer, no arguments is an error that points to `--help`.
#[cfg(not(feature = "gpu"))]
#[test]
fn a_headless_build_renders_on_the_cpu_and_says_what_it_lacks() {
    let dir = tempfile::tempdir().unwrap();
    let scene = root().join("assets/scenes/lecture-point-light.toml");
    let render = |name: &str, backend: &[&str]| {
        let out = dir.path().join(name);
        let mut args = vec![
            "render",
            scene.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--size",
            "16x16",
        ];
        args.extend(backend);
        (run(&args), out)
    };
    let (o, default) = render("default.png", &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (o, cpu) = render("cpu.png", &["--backend", "cpu"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        std::fs::read(&default).unwrap(),
        std::fs::read(&cpu).unwrap(),
        "the default is the CPU"
    );
    let (o, gpu) = render("gpu.png", &["--backend", "gpu"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("built without the GPU renderer (cargo feature `gpu`); use --backend cpu"),
        "{}",
        stderr(&o)
    );
    assert!(!gpu.exists());
    let o = run(&["bench", scene.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("unrecognized subcommand 'bench'"), "{}", stderr(&o));
}

#[cfg(not(feature = "app"))]
#[test]
fn a_build_without_the_explorer_says_so_when_started_without_arguments() {
    let o = run(&[]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("built without the explorer (cargo feature `app`)") && stderr(&o).contains("--help"),
        "{}",
        stderr(&o)
    );
}
