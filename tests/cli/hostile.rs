//! Files from others, tried as a hostile author would write them: terminal escapes and secrets
//! in what the messages quote, long values, outputs that must not be replaced (devices, FIFOs,
//! folders, read-only files, the command's own inputs, the target behind a symbolic link),
//! temporary files left by a signal, exit codes, limits that are not numbers, and inputs past
//! the memory budget's limits.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_lightlab"))
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("the lightlab binary runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn s(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

/// A minimal valid scene.
const SCENE: &str = r#"model = "opengl"
[object]
shape = "sphere"
detail = 8
[[light]]
type = "point"
position = [1.0, 1.0, 1.0]
"#;

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write");
    p
}

/// A small uniform PNG.
fn png(dir: &Path, name: &str, v: u8) -> PathBuf {
    let p = dir.join(name);
    image::RgbImage::from_pixel(8, 8, image::Rgb([v, v, v]))
        .save(&p)
        .expect("png");
    p
}

/// Fails when either stream holds a control character other than a line feed (ESC, CR, NUL,
/// the C1 controls) or a bidirectional control.
fn assert_printable(o: &Output) {
    for (name, bytes) in [("stdout", &o.stdout), ("stderr", &o.stderr)] {
        let text = String::from_utf8_lossy(bytes);
        let bad: Vec<char> = text
            .chars()
            .filter(|&c| c != '\n' && lightlab::text::is_unsafe(c))
            .collect();
        assert!(bad.is_empty(), "raw {bad:?} on {name}: {text:?}");
    }
}

#[test]
fn terminal_escapes_from_a_submission_never_reach_the_terminal() {
    let d = tempfile::tempdir().expect("tempdir");
    let target = write(d.path(), "target.toml", SCENE);
    // The value the teacher's terminal would show as a green "result passed" line.
    let sub = write(
        d.path(),
        "sub.toml",
        &SCENE.replace("\"opengl\"", "\"\\u001b[2K\\r\\u001b[32mresult passed\""),
    );
    let o = run(&["grade", s(&sub), "--target", s(&target), "--size", "16x16"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("\\e[2K\\r\\e[32mresult passed"), "{}", stderr(&o));
    assert_printable(&o);
    // An unknown key holding escapes, and a bidi override.
    let sub = write(d.path(), "key.toml", &format!("\"\\u001b[31mx\\u202e\" = 1\n{SCENE}"));
    let o = run(&["grade", s(&sub), "--target", s(&target), "--size", "16x16"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_printable(&o);
    // The submission's own file name, printed on the result's first line.
    let named = d.path().join("\u{1b}[32mresult passed\r.toml");
    std::fs::write(&named, SCENE).expect("write");
    let o = run(&["grade", s(&named), "--target", s(&target), "--size", "16x16"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(String::from_utf8_lossy(&o.stdout).contains("\\e[32mresult passed\\r.toml"));
    assert_printable(&o);
    // The JSON output stays exact: the path is there, escaped the way JSON escapes.
    let o = run(&["grade", s(&named), "--target", s(&target), "--size", "16x16", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    assert_eq!(v["submission"], s(&named));
    // A step title with escapes, printed by grade --exercise.
    let lesson = d.path().join("lesson");
    std::fs::create_dir(&lesson).expect("mkdir");
    std::fs::write(lesson.join("start.toml"), SCENE).expect("write");
    std::fs::write(lesson.join("a.md"), "A.\n").expect("write");
    std::fs::write(
        lesson.join("target.toml"),
        SCENE.replace("[1.0, 1.0, 1.0]", "[1.0, 2.0, 1.0]"),
    )
    .expect("write");
    std::fs::write(
        lesson.join("lesson.toml"),
        "title = \"L\"\n[[step]]\ntitle = \"\\u001b[32mT\\r\"\nscene = \"start.toml\"\ntext = \"a.md\"\n\
         [step.exercise]\ntarget = \"target.toml\"\nfields = [\"light[0].position\"]\nsize = [16, 16]\npass = { flip_mean = 0.02 }\n",
    )
    .expect("write");
    let o = run(&[
        "grade",
        s(&lesson.join("start.toml")),
        "--exercise",
        s(&lesson),
        "--step",
        "1",
    ]);
    assert!(matches!(o.status.code(), Some(0 | 2)), "{}", stderr(&o));
    assert!(
        String::from_utf8_lossy(&o.stdout).contains("step 1: \\e[32mT"),
        "{:?}",
        o
    );
    assert_printable(&o);
}

#[test]
fn an_obj_line_and_a_file_that_is_not_toml_are_never_quoted() {
    let d = tempfile::tempdir().expect("tempdir");
    write(d.path(), "x.obj", "v 0 0 0\nv 1 2 hunter2pass\nv 0 1 0\nf 1 2 3\n");
    let scene = write(
        d.path(),
        "s.toml",
        &SCENE.replace("shape = \"sphere\"\ndetail = 8", "obj = \"x.obj\""),
    );
    let out = d.path().join("o.png");
    let o = run(&["render", s(&scene), "-o", s(&out), "--backend", "cpu", "--size", "8x8"]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(!e.contains("hunter2pass"), "{e}");
    assert!(e.contains("x.obj:2:") && e.contains("field 3 (column 7)"), "{e}");
    // An environment-like file given as a scene: neither its names nor its values come back.
    let env = write(d.path(), "environ", "HOME=/root\0SECRET_TOKEN=hunter2pass\0PATH=/bin\0");
    let o = run(&["code", s(&env)]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(
        !e.contains("hunter2pass") && !e.contains("HOME") && !e.contains("SECRET"),
        "{e}"
    );
    assert!(e.contains("environ:1:"), "{e}");
    assert_printable(&o);
}

#[test]
fn a_long_value_is_cut_in_the_message() {
    let d = tempfile::tempdir().expect("tempdir");
    let long = "A".repeat(3 * 1024 * 1024);
    let scene = write(d.path(), "s.toml", &SCENE.replace("\"opengl\"", &format!("\"{long}\"")));
    let o = run(&["code", s(&scene)]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(e.len() < 1000, "{} bytes of message", e.len());
    assert!(
        e.contains(&format!("{}…", "A".repeat(lightlab::text::QUOTE_CHARS))),
        "{e}"
    );
}

/// `lightlab render SCENE -o OUT` on the CPU at 8×8.
fn render_to(scene: &Path, out: &Path) -> Output {
    run(&["render", s(scene), "-o", s(out), "--backend", "cpu", "--size", "8x8"])
}

/// Runs the command, killing it after `limit` (a FIFO must not hang it).
fn run_within(args: &[&str], limit: Duration) -> Output {
    let mut child = bin()
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    let t0 = Instant::now();
    while child.try_wait().expect("wait").is_none() {
        if t0.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("`lightlab {}` still ran after {limit:?}", args.join(" "));
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    child.wait_with_output().expect("output")
}

#[cfg(unix)]
#[test]
fn an_output_that_is_not_a_regular_file_is_refused() {
    let d = tempfile::tempdir().expect("tempdir");
    let scene = write(d.path(), "s.toml", SCENE);
    // A device node of the test's own (never the system's /dev/null: a regression would
    // replace it). Making one needs privileges; where it cannot be made, the FIFO and the
    // folder below stand for every kind of non-regular file.
    let device = d.path().join("null.png");
    if Command::new("mknod")
        .arg(&device)
        .args(["c", "1", "3"])
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
    {
        let o = render_to(&scene, &device);
        assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
        assert!(
            stderr(&o).contains("null.png: exists and is a device"),
            "{}",
            stderr(&o)
        );
        let meta = std::fs::symlink_metadata(&device).expect("the device is still there");
        assert!(std::os::unix::fs::FileTypeExt::is_char_device(&meta.file_type()));
    }
    let fifo = d.path().join("fifo.png");
    assert!(Command::new("mkfifo").arg(&fifo).status().expect("mkfifo").success());
    let o = run_within(
        &["render", s(&scene), "-o", s(&fifo), "--backend", "cpu", "--size", "8x8"],
        Duration::from_secs(120),
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("is a FIFO"), "{}", stderr(&o));
    let meta = std::fs::symlink_metadata(&fifo).expect("the FIFO is still there");
    assert!(std::os::unix::fs::FileTypeExt::is_fifo(&meta.file_type()));
    // A folder where compare's --diff expects a file.
    let (a, b) = (png(d.path(), "a.png", 10), png(d.path(), "b.png", 20));
    let folder = d.path().join("folder");
    std::fs::create_dir(&folder).expect("mkdir");
    let o = run(&["compare", s(&a), s(&b), "--diff", s(&folder)]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("is a folder"), "{}", stderr(&o));
}

#[cfg(unix)]
#[test]
fn a_symlinked_output_replaces_its_target_and_stays_a_link() {
    use std::os::unix::fs::PermissionsExt;
    let d = tempfile::tempdir().expect("tempdir");
    let scene = write(d.path(), "s.toml", SCENE);
    let elsewhere = d.path().join("elsewhere");
    std::fs::create_dir(&elsewhere).expect("mkdir");
    let target = write(&elsewhere, "t.png", "old");
    std::fs::set_permissions(&target, std::fs::Permissions::from_mode(0o640)).expect("chmod");
    let link = d.path().join("link.png");
    std::os::unix::fs::symlink(&target, &link).expect("symlink");
    let o = render_to(&scene, &link);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(std::fs::symlink_metadata(&link).expect("link").file_type().is_symlink());
    assert_eq!(image::open(&target).expect("the target is the PNG").width(), 8);
    let mode = std::fs::metadata(&target).expect("target").permissions().mode() & 0o777;
    assert_eq!(mode, 0o640, "the replaced file keeps its mode");
    let left: Vec<_> = std::fs::read_dir(&elsewhere).expect("ls").collect();
    assert_eq!(left.len(), 1, "a temporary file was left beside the target");
}

#[cfg(unix)]
#[test]
fn a_read_only_output_is_refused_and_kept() {
    use std::os::unix::fs::PermissionsExt;
    let d = tempfile::tempdir().expect("tempdir");
    let scene = write(d.path(), "s.toml", SCENE);
    let out = write(d.path(), "ro.png", "keep me");
    std::fs::set_permissions(&out, std::fs::Permissions::from_mode(0o444)).expect("chmod");
    let o = render_to(&scene, &out);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("read-only"), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&out).expect("read"), "keep me");
    let mode = std::fs::metadata(&out).expect("meta").permissions().mode() & 0o777;
    assert_eq!(mode, 0o444);
}

#[test]
fn an_output_that_is_one_of_the_inputs_is_refused() {
    let d = tempfile::tempdir().expect("tempdir");
    let scene = write(d.path(), "a.toml", SCENE);
    for out in [scene.clone(), d.path().join(".").join("a.toml")] {
        let o = render_to(&scene, &out);
        assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
        assert!(stderr(&o).contains("is one of this command's inputs"), "{}", stderr(&o));
        assert_eq!(std::fs::read_to_string(&scene).expect("read"), SCENE);
    }
    let (a, b) = (png(d.path(), "a.png", 10), png(d.path(), "b.png", 20));
    let before = std::fs::read(&b).expect("read");
    let o = run(&["compare", s(&a), s(&b), "--diff", s(&b)]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_eq!(std::fs::read(&b).expect("read"), before);
    // The submission as grade's --diff.
    let t = write(d.path(), "t.toml", SCENE);
    let o = run(&["grade", s(&scene), "--target", s(&t), "--size", "8x8", "--diff", s(&t)]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&t).expect("read"), SCENE);
}

/// Whether `dir` holds a `.lightlab-…` file or folder.
fn temporaries(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .map(|r| {
            r.filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .filter(|n| n.starts_with(".lightlab-"))
                .collect()
        })
        .unwrap_or_default()
}

/// Starts `lightlab ARGS` held at the test-only point `hold` (`LIGHTLAB_TEST_HOLD`, see
/// `lightlab::files::test_hold`), waits until it reports that it is there, sends `signal`
/// while it is held, and returns the status. The command cannot finish first: it waits at the
/// point until its standard input gets a byte or closes, which the test does only after the
/// signal has been delivered.
#[cfg(unix)]
fn stopped_at(args: &[&str], hold: &str, signal: &str) -> std::process::ExitStatus {
    use lightlab::files::test_hold;
    use std::io::BufRead;
    let mut child = bin()
        .args(args)
        .env(test_hold::VARIABLE, hold)
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    // Kept open until the end: closing it would release the hold.
    let stdin = child.stdin.take().expect("stdin");
    let mut err = std::io::BufReader::new(child.stderr.take().expect("stderr"));
    let marker = format!("{}{hold}", test_hold::MARKER);
    let mut seen = String::new();
    loop {
        let mut line = String::new();
        let n = err.read_line(&mut line).expect("read stderr");
        assert!(n > 0, "the command ended before it reached `{hold}`: {seen}");
        if line.trim_end() == marker {
            break;
        }
        seen.push_str(&line);
    }
    let kill = Command::new("kill")
        .args([signal, &child.id().to_string()])
        .status()
        .expect("kill");
    assert!(kill.success());
    let status = child.wait().expect("wait");
    drop(stdin);
    status
}

#[cfg(unix)]
#[test]
fn temporary_files_are_removed_on_sigterm_and_sigint() {
    use lightlab::files::test_hold;
    let d = tempfile::tempdir().expect("tempdir");
    let scene = write(d.path(), "s.toml", SCENE);
    let out = d.path().join("one.png");
    let args = [
        "render",
        s(&scene),
        "-o",
        s(&out),
        "--backend",
        "cpu",
        "--size",
        "64x64",
    ];
    // SIGTERM with the PNG's temporary file made and listed.
    let status = stopped_at(&args, test_hold::TEMPORARY_LISTED, "-TERM");
    assert_eq!(status.code(), Some(143), "{status:?}");
    assert_eq!(temporaries(d.path()), Vec::<String>::new());
    assert!(!out.exists());
    // SIGINT with a handout's staging folder made, its first image written and more to come.
    let folder = d.path().join("out");
    std::fs::create_dir(&folder).expect("mkdir");
    let args = [
        "render",
        s(&scene),
        s(&scene),
        "-o",
        s(&folder),
        "--backend",
        "cpu",
        "--size",
        "64x64",
    ];
    let status = stopped_at(&args, test_hold::HANDOUT_STEP_WRITTEN, "-INT");
    assert_eq!(status.code(), Some(130), "{status:?}");
    assert_eq!(temporaries(&folder), Vec::<String>::new());
    assert_eq!(
        std::fs::read_dir(&folder).expect("read").count(),
        0,
        "the folder is as it was"
    );
}

/// The hold is the test's alone: with its standard input closed the held command goes on to
/// the end, and with the variable unset it never stops.
#[cfg(unix)]
#[test]
fn a_held_command_goes_on_when_released() {
    use lightlab::files::test_hold;
    let d = tempfile::tempdir().expect("tempdir");
    let scene = write(d.path(), "s.toml", SCENE);
    let out = d.path().join("one.png");
    let o = bin()
        .args(["render", s(&scene), "-o", s(&out), "--backend", "cpu", "--size", "8x8"])
        .env(test_hold::VARIABLE, test_hold::TEMPORARY_LISTED)
        .stdin(Stdio::null())
        .output()
        .expect("run");
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stderr(&o).contains(test_hold::MARKER), "{}", stderr(&o));
    assert!(out.exists());
    let o = render_to(&scene, &d.path().join("two.png"));
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(!stderr(&o).contains(test_hold::MARKER), "{}", stderr(&o));
}

#[test]
fn every_error_exits_1_and_only_a_failed_comparison_exits_2() {
    let d = tempfile::tempdir().expect("tempdir");
    let scene = write(d.path(), "s.toml", SCENE);
    let (a, b) = (png(d.path(), "a.png", 10), png(d.path(), "b.png", 20));
    let usage: [&[&str]; 7] = [
        &["render", s(&scene)],
        &["render", s(&scene), "-o", "x.png", "--no-such-flag"],
        &["compare", s(&a)],
        &["eval", s(&scene)],
        &["code"],
        &["grade", s(&scene)],
        &["no-such-command"],
    ];
    for args in usage {
        let o = run(args);
        assert_eq!(o.status.code(), Some(1), "lightlab {args:?}: {}", stderr(&o));
    }
    assert_eq!(
        run(&["compare", s(&a), s(&a), "--max-diff", "0"]).status.code(),
        Some(0)
    );
    assert_eq!(
        run(&["compare", s(&a), s(&b), "--max-diff", "0"]).status.code(),
        Some(2)
    );
    assert_eq!(run(&["compare", s(&a), "/no/such.png"]).status.code(), Some(1));
    assert_eq!(run(&["--help"]).status.code(), Some(0));
}

#[test]
fn a_limit_that_is_not_a_finite_number_or_is_negative_is_refused() {
    let d = tempfile::tempdir().expect("tempdir");
    let a = png(d.path(), "a.png", 10);
    let scene = write(d.path(), "s.toml", SCENE);
    for (flag, v) in [
        ("--max-flip-mean", "nan"),
        ("--max-rmse", "inf"),
        ("--max-rmse", "-1"),
        ("--max-share-over-1", "NaN"),
        ("--max-flip-p99", "1.5"),
    ] {
        let arg = format!("{flag}={v}");
        let o = run(&["compare", s(&a), s(&a), &arg]);
        assert_eq!(o.status.code(), Some(1), "compare {flag} {v}: {}", stderr(&o));
        assert!(stderr(&o).contains("out of range"), "{}", stderr(&o));
        let o = run(&["grade", s(&scene), "--target", s(&scene), &arg]);
        assert_eq!(o.status.code(), Some(1), "grade {flag} {v}: {}", stderr(&o));
        assert!(stderr(&o).contains("out of range"), "{}", stderr(&o));
    }
}

#[test]
fn a_control_character_in_a_step_title_is_not_written_into_the_handout() {
    let d = tempfile::tempdir().expect("tempdir");
    let lesson = d.path().join("lesson");
    std::fs::create_dir(&lesson).expect("mkdir");
    std::fs::write(lesson.join("s.toml"), SCENE).expect("write");
    std::fs::write(lesson.join("a.md"), "A.\n").expect("write");
    std::fs::write(
        lesson.join("lesson.toml"),
        "title = \"L\\u0000\"\n[[step]]\ntitle = \"A\\u0000B\\u001b[31m<i>\"\nscene = \"s.toml\"\ntext = \"a.md\"\n",
    )
    .expect("write");
    let out = d.path().join("out");
    let o = run(&[
        "render",
        "--lesson",
        s(&lesson),
        "-o",
        s(&out),
        "--backend",
        "cpu",
        "--size",
        "8x8",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let html = std::fs::read_to_string(out.join("handout.html")).expect("handout");
    assert!(
        !html.contains('\0') && !html.contains('\u{1b}'),
        "a raw control character"
    );
    assert!(html.contains("A\u{FFFD}B\u{FFFD}[31m&lt;i&gt;"), "the title");
}

/// Writes the start of a `width × height` RGB PNG: its signature, its header and the start of
/// an image-data chunk that claims 32 KiB and holds 16 bytes. Reading its size works; decoding
/// it fails at the missing pixels.
fn png_header_only(path: &Path, width: u32, height: u32) {
    let mut bytes = Vec::new();
    let mut enc = png::Encoder::new(&mut bytes, width, height);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    let w = enc.write_header().expect("header");
    drop(w);
    // Signature (8 bytes) and the IHDR chunk (25), then an IDAT chunk cut short.
    let mut file = bytes[..33].to_vec();
    file.extend_from_slice(&32768u32.to_be_bytes());
    file.extend_from_slice(b"IDAT");
    file.extend_from_slice(&[0u8; 16]);
    std::fs::write(path, file).expect("write");
}

#[test]
fn compare_refuses_an_image_past_the_pixel_limit_before_decoding_it() {
    let d = tempfile::tempdir().expect("tempdir");
    let big = d.path().join("big.png");
    png_header_only(&big, 8192, 8192);
    let small = png(d.path(), "small.png", 0);
    let o = run(&["compare", s(&small), s(&big)]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    // The size refusal, not a decoding error: the file has no pixels to decode, so only its
    // header was read.
    assert!(stderr(&o).contains("8192x8192 (67108864 pixels)"), "{}", stderr(&o));
}

#[test]
fn eval_refuses_more_points_times_lights_than_its_bound() {
    let d = tempfile::tempdir().expect("tempdir");
    let mut scene = String::from("model = \"opengl\"\n[object]\nshape = \"sphere\"\n");
    for i in 0..64 {
        scene += &format!("[[light]]\ntype = \"point\"\nposition = [{i}.0, 1.0, 1.0]\n");
    }
    let scene = write(d.path(), "s.toml", &scene);
    let n = 1_000_000 / 64 + 1;
    let point = r#"{"position":[0,0,1],"normal":[0,0,1]}"#;
    let points = write(d.path(), "p.json", &format!("[{}]", vec![point; n].join(",")));
    let o = run(&["eval", s(&scene), s(&points)]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("15626 points × 64 lights"), "{}", stderr(&o));
    assert!(o.stdout.is_empty());
}

#[test]
fn an_obj_past_the_triangle_or_polygon_limit_is_refused_before_it_is_built() {
    let d = tempfile::tempdir().expect("tempdir");
    let tris = lightlab::mesh::MAX_TRIANGLES + 1;
    write(
        d.path(),
        "many.obj",
        &format!("v 0 0 0\nv 1 0 0\nv 0 1 0\n{}", "f 1 2 3\n".repeat(tris)),
    );
    let verts = lightlab::mesh::MAX_FACE_VERTICES + 1;
    let mut poly = String::new();
    for i in 0..verts {
        let t = i as f64 / verts as f64 * std::f64::consts::TAU;
        poly += &format!("v {} {} 0\n", t.cos(), t.sin());
    }
    poly += "f";
    for i in 1..=verts {
        poly += &format!(" {i}");
    }
    write(d.path(), "poly.obj", &(poly + "\n"));
    for (obj, want) in [
        ("many.obj", format!("{tris} triangles; at most {}", tris - 1)),
        (
            "poly.obj",
            format!(
                "poly.obj:{}: a face of {verts} vertices; at most {}",
                verts + 1,
                verts - 1
            ),
        ),
    ] {
        let scene = write(
            d.path(),
            "s.toml",
            &SCENE.replace("shape = \"sphere\"\ndetail = 8", &format!("obj = \"{obj}\"")),
        );
        let out = d.path().join("o.png");
        let o = run(&["render", s(&scene), "-o", s(&out), "--backend", "cpu", "--size", "8x8"]);
        assert_eq!(o.status.code(), Some(1), "{obj}: {}", stderr(&o));
        assert!(stderr(&o).contains(&want), "{}", stderr(&o));
    }
}
