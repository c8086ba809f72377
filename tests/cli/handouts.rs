//! Handouts: `lightlab render` of several scenes or of a lesson writes every image, numbered,
//! and a contact sheet of the documented size into a folder; failures are clear and leave
//! nothing behind; one scene with `-o FILE.png` is unchanged.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use lightlab::output::contact_sheet::{self, Layout, TitleRow};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_lightlab"))
        .args(args)
        .output()
        .expect("the lightlab binary runs")
}

/// `lightlab render --lesson LESSON -o OUT --backend cpu --size SIZE`.
fn render_lesson(lesson: &str, out: &str, size: &str) -> Output {
    run(&[
        "render",
        "--lesson",
        lesson,
        "-o",
        out,
        "--backend",
        "cpu",
        "--size",
        size,
    ])
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn s(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

fn dims(p: &Path) -> (u32, u32) {
    image::open(p)
        .unwrap_or_else(|e| panic!("{}: {e}", p.display()))
        .to_rgb8()
        .dimensions()
}

/// The folder's file names, sorted; fails if a staging folder or temporary file was left.
fn listing(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .expect("read output")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    assert!(
        v.iter().all(|n| !n.starts_with('.')),
        "temporary files left in {}: {v:?}",
        dir.display()
    );
    v
}

const SCENES: [&str; 3] = [
    "lecture-point-light.toml",
    "three-lights.toml",
    "spotlight-attenuation.toml",
];

fn scene_paths() -> Vec<PathBuf> {
    SCENES.iter().map(|n| root().join("assets/scenes").join(n)).collect()
}

#[test]
fn several_scenes_give_numbered_images_and_a_contact_sheet() {
    let d = tempfile::tempdir().expect("tempdir");
    let out = d.path().join("handout");
    let paths = scene_paths();
    let mut args = vec!["render"];
    args.extend(paths.iter().map(|p| s(p)));
    args.extend(["-o", s(&out), "--backend", "cpu", "--size", "120x90"]);
    let o = run(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        listing(&out),
        [
            "01-lecture-point-light.png",
            "02-three-lights.png",
            "03-spotlight-attenuation.png",
            "contact-sheet.png"
        ]
    );
    for n in [
        "01-lecture-point-light.png",
        "02-three-lights.png",
        "03-spotlight-attenuation.png",
    ] {
        assert_eq!(dims(&out.join(n)), (120, 90), "{n}");
    }
    // Default columns: ceil(√3) = 2; no title row for plain scenes.
    let l = Layout::fit(3, 120, 90, contact_sheet::default_columns(3), TitleRow::Omitted).expect("layout");
    assert_eq!((l.columns, l.rows), (2, 2));
    assert_eq!(dims(&out.join("contact-sheet.png")), (l.width, l.height));
    assert_eq!(l.width, 2 * l.margin + 2 * 120 + l.gap);
    // The image on the sheet is the rendered image (same size, so copied exactly).
    let sheet = image::open(out.join("contact-sheet.png")).expect("sheet").to_rgb8();
    let first = image::open(out.join("01-lecture-point-light.png"))
        .expect("image")
        .to_rgb8();
    let (x0, y0) = l.tile_origin(0);
    assert_eq!(sheet.get_pixel(x0 + 60, y0 + 45), first.get_pixel(60, 45));

    // Again with --columns 3, into the existing folder: one row, files replaced.
    args.extend(["--columns", "3"]);
    let o = run(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let l3 = Layout::fit(3, 120, 90, 3, TitleRow::Omitted).expect("layout");
    assert_eq!(l3.rows, 1);
    assert_eq!(dims(&out.join("contact-sheet.png")), (l3.width, l3.height));
    assert_eq!(listing(&out).len(), 4);
}

#[test]
fn a_lesson_gives_one_image_per_step_and_a_titled_contact_sheet() {
    let lesson_dir = lightlab::lesson::shipped_dir().join("illumination");
    let lesson = lightlab::lesson::load(&lesson_dir).unwrap_or_else(|e| panic!("{e}"));
    let d = tempfile::tempdir().expect("tempdir");
    let out = d.path().join("lesson-out");
    let o = render_lesson(s(&lesson_dir), s(&out), "96x96");
    assert!(o.status.success(), "{}", stderr(&o));
    let mut expected: Vec<String> = (0..lesson.len())
        .map(|i| format!("{}.png", lesson.file_stem(i)))
        .collect();
    expected.push("contact-sheet.png".into());
    expected.push("handout.html".into());
    expected.sort();
    assert_eq!(listing(&out), expected);
    for i in 0..lesson.len() {
        assert_eq!(dims(&out.join(format!("{}.png", lesson.file_stem(i)))), (96, 96));
    }
    let l = Layout::fit(
        lesson.len(),
        96,
        96,
        contact_sheet::default_columns(lesson.len()),
        TitleRow::Shown,
    )
    .expect("layout");
    assert!(l.title_h > 0);
    assert_eq!(dims(&out.join("contact-sheet.png")), (l.width, l.height));
    // The lesson file itself may be given instead of its folder.
    let out2 = d.path().join("by-file");
    let o = render_lesson(s(&lesson_dir.join("lesson.toml")), s(&out2), "32x32");
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(listing(&out2).len(), lesson.len() + 2);
}

#[test]
fn one_scene_into_a_folder_is_a_handout_and_one_scene_to_a_file_is_unchanged() {
    let d = tempfile::tempdir().expect("tempdir");
    let scene = &scene_paths()[0];
    let folder = format!("{}/", s(&d.path().join("one")));
    let o = run(&["render", s(scene), "-o", &folder, "--backend", "cpu", "--size", "40x30"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        listing(Path::new(&folder)),
        ["01-lecture-point-light.png", "contact-sheet.png"]
    );
    let file = d.path().join("one.png");
    let o = run(&[
        "render",
        s(scene),
        "-o",
        s(&file),
        "--backend",
        "cpu",
        "--size",
        "40x30",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(dims(&file), (40, 30));
    let o = run(&["render", s(scene), "-o", s(&file), "--backend", "cpu", "--columns", "2"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("--columns"), "{}", stderr(&o));
}

#[test]
fn a_broken_scene_or_lesson_writes_nothing() {
    let d = tempfile::tempdir().expect("tempdir");
    let bad = d.path().join("bad.toml");
    std::fs::write(&bad, "[material]\nshininess = \"high\"\n").expect("write");
    let out = d.path().join("out");
    let good = &scene_paths()[0];
    let o = run(&[
        "render",
        s(good),
        s(&bad),
        "-o",
        s(&out),
        "--backend",
        "cpu",
        "--size",
        "16x16",
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("bad.toml:2:13: `material.shininess`"),
        "{}",
        stderr(&o)
    );
    assert!(!out.exists(), "the output folder was created");

    // A lesson whose step scene is broken: the lesson's location and the scene's.
    let lesson = d.path().join("lesson");
    std::fs::create_dir(&lesson).expect("mkdir");
    std::fs::copy(&bad, lesson.join("bad.toml")).expect("copy");
    std::fs::write(
        lesson.join("lesson.toml"),
        "title = \"L\"\n[[step]]\ntitle = \"A\"\nscene = \"bad.toml\"\ntext = \"a.md\"\n",
    )
    .expect("write");
    std::fs::write(lesson.join("a.md"), "A.\n").expect("write");
    let o = render_lesson(s(&lesson), s(&out), "16x16");
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(
        e.contains("lesson.toml:4:9: `step[0].scene`") && e.contains("bad.toml:2:13:"),
        "{e}"
    );
    assert!(!out.exists());

    // A lesson folder given as a scene.
    let o = run(&["render", s(good), s(&lesson), "-o", s(&out), "--backend", "cpu"]);
    assert!(stderr(&o).contains("--lesson"), "{}", stderr(&o));
    assert!(!out.exists());
}

#[test]
fn an_unusable_output_folder_is_a_clear_error() {
    let d = tempfile::tempdir().expect("tempdir");
    let paths = scene_paths();
    // -o is an existing file.
    let file = d.path().join("file.png");
    std::fs::write(&file, b"keep").expect("write");
    let o = run(&[
        "render",
        s(&paths[0]),
        s(&paths[1]),
        "-o",
        s(&file),
        "--backend",
        "cpu",
        "--size",
        "16x16",
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("is not a folder"), "{}", stderr(&o));
    assert_eq!(std::fs::read(&file).expect("read"), b"keep");
    // -o cannot be created.
    let o = run(&[
        "render",
        s(&paths[0]),
        s(&paths[1]),
        "-o",
        "/proc/lightlab-handout",
        "--backend",
        "cpu",
        "--size",
        "16x16",
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("/proc/lightlab-handout: cannot create the output folder"),
        "{}",
        stderr(&o)
    );
    assert!(!stderr(&o).contains("panicked"));
    // A read-only folder (skipped as root, who may write anywhere).
    let ro = d.path().join("ro");
    std::fs::create_dir(&ro).expect("mkdir");
    let mut perm = std::fs::metadata(&ro).expect("meta").permissions();
    perm.set_readonly(true);
    std::fs::set_permissions(&ro, perm).expect("chmod");
    if std::fs::write(ro.join("probe"), b"x").is_err() {
        let o = run(&[
            "render",
            s(&paths[0]),
            s(&paths[1]),
            "-o",
            s(&ro),
            "--backend",
            "cpu",
            "--size",
            "16x16",
        ]);
        assert_eq!(o.status.code(), Some(1));
        assert!(
            stderr(&o).contains("cannot write into the output folder"),
            "{}",
            stderr(&o)
        );
        assert!(listing(&ro).is_empty());
    }
}

#[cfg(feature = "gpu")]
#[test]
fn gpu_handout_matches_the_cpu_one() {
    // Runs on whatever adapter wgpu finds; fails (never skips) without one.
    let d = tempfile::tempdir().expect("tempdir");
    let paths = scene_paths();
    let mut outs = Vec::new();
    for backend in ["gpu", "cpu"] {
        let out = d.path().join(backend);
        let mut args = vec!["render"];
        args.extend(paths.iter().map(|p| s(p)));
        args.extend(["-o", s(&out), "--backend", backend, "--size", "64x48"]);
        let o = run(&args);
        assert!(o.status.success(), "{backend}: {}", stderr(&o));
        outs.push(out);
    }
    assert_eq!(listing(&outs[0]), listing(&outs[1]));
    for name in listing(&outs[0]) {
        let (g, c) = (
            image::open(outs[0].join(&name)).expect("gpu").to_rgb8(),
            image::open(outs[1].join(&name)).expect("cpu").to_rgb8(),
        );
        assert_eq!(g.dimensions(), c.dimensions(), "{name}");
        let diff: u64 = g
            .as_raw()
            .iter()
            .zip(c.as_raw())
            .map(|(a, b)| a.abs_diff(*b) as u64)
            .sum();
        let mean = diff as f64 / g.as_raw().len() as f64;
        assert!(mean < 2.0, "{name}: GPU and CPU differ by {mean:.2} steps on average");
    }
}

/// The text between `from` and the next `to` in `s`, after `at`.
fn between<'a>(s: &'a str, at: usize, from: &str, to: &str) -> Option<&'a str> {
    let i = s[at..].find(from)? + at + from.len();
    let j = s[i..].find(to)? + i;
    Some(&s[i..j])
}

#[test]
fn the_lesson_handout_holds_every_steps_title_numbers_and_equation() {
    use lightlab::readout::{self, NumberFormat};
    let lesson_dir = lightlab::lesson::shipped_dir().join("illumination");
    let lesson = lightlab::lesson::load(&lesson_dir).unwrap_or_else(|e| panic!("{e}"));
    let d = tempfile::tempdir().expect("tempdir");
    let out = d.path().join("handout");
    let size = 120u32;
    let o = render_lesson(s(&lesson_dir), s(&out), &format!("{size}x{size}"));
    assert!(o.status.success(), "{}", stderr(&o));
    let html = std::fs::read_to_string(out.join("handout.html")).expect("handout.html");
    // Self-contained: nothing is fetched (no URL other than inline data).
    for bad in ["http://", "https://", "src=\"/", "<link", "<script"] {
        assert!(!html.contains(bad), "the handout refers to something outside it: {bad}");
    }
    let sections: Vec<usize> = html.match_indices("<section class=\"step").map(|(i, _)| i).collect();
    assert_eq!(sections.len(), lesson.len(), "one page per step");
    let esc = |t: &str| t.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;");
    for (i, &at) in sections.iter().enumerate() {
        let step = lesson.step(i).expect("step");
        let end = sections.get(i + 1).copied().unwrap_or(html.len());
        let page = &html[at..end];
        assert!(
            page.contains(&format!("<h2>{}. {}</h2>", i + 1, esc(&step.title))),
            "step {i}: title"
        );
        assert!(page.contains("data:image/png;base64,"), "step {i}: the image inline");
        for t in &step.try_this {
            // Inline code is marked up; the words are all there.
            let plain = t.replace('`', "");
            let words = plain.split_whitespace().next().expect("a word");
            assert!(page.contains(&esc(words)), "step {i}: try-this {t:?}");
        }
        assert_eq!(
            page.matches("<li>").count(),
            step.try_this.len() + step.text.matches("\n- ").count(),
            "step {i}: every try-this item"
        );
        // The numbers: the material's shininess and each light's colour are in the table.
        let m = &step.scene.material;
        assert!(
            page.contains(&format!("<td>{}</td>", NumberFormat::default().num(m.shininess))),
            "step {i}: ns"
        );
        assert!(page.contains(&NumberFormat::default().num(m.diffuse.x)), "step {i}: kd");
        assert_eq!(
            page.matches("<th colspan=\"2\">Light ").count(),
            step.scene.lights.len(),
            "step {i}"
        );
        // The equation at the marked point is the inspector's at that pixel.
        let cap = between(page, 0, "The ringed point: pixel (", ")").expect("a marked point");
        let xy: Vec<u32> = cap.split(", ").map(|v| v.parse().expect("pixel")).collect();
        let mesh = lightlab::mesh::build(&step.scene.object).expect("mesh");
        let pin = readout::pick(&step.scene, &mesh, size, size, xy[0], xy[1]).expect("the point is on the object");
        let r = readout::readout(&step.scene, &pin, NumberFormat::default());
        for (label, eq) in readout::equations_shown(&r) {
            assert!(
                page.contains(&esc(&format!("{label}{eq}"))),
                "step {i}: equation {label}{eq}"
            );
        }
        let total = NumberFormat::default().num(r.evaluation.point.unclamped.x);
        assert!(page.contains(&format!("= {total}")), "step {i}: the total {total}");
    }
}
