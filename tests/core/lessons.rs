//! The shipped lessons: every one loads, every step's scene renders on the CPU and shows
//! something, the illumination lesson walks the lecture in order, and broken lesson files
//! are refused with located messages.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use lightlab::cpu::{RenderOptions, render};
use lightlab::files;
use lightlab::lesson::{self, LESSON_FILE, Lesson, LessonError};
use lightlab::output::Encoding;
use lightlab::shading::{LightKind, Term};

fn illumination() -> Lesson {
    lesson::load(&lesson::shipped_dir().join("illumination")).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn every_shipped_lesson_loads_and_every_step_renders() {
    let dirs = lesson::shipped();
    assert!(!dirs.is_empty(), "no lessons in {}", lesson::shipped_dir().display());
    for dir in dirs {
        let l = lesson::load(&dir).unwrap_or_else(|e| panic!("{e}"));
        assert!(!l.title.is_empty());
        for (i, step) in l.steps.iter().enumerate() {
            let what = format!("{} step {}", dir.display(), i + 1);
            assert!(
                step.text.split_whitespace().count() >= 30,
                "{what}: the text is too short"
            );
            assert!(
                (2..=4).contains(&step.try_this.len()),
                "{what}: {} things to try",
                step.try_this.len()
            );
            let mesh = lightlab::mesh::build(&step.scene.object).unwrap_or_else(|e| panic!("{what}: {e}"));
            let img = render(
                &step.scene,
                &mesh,
                &RenderOptions {
                    width: 96,
                    height: 96,
                    term: Term::Full,
                },
            );
            assert!(
                img.color.iter().chain(&img.unclamped).all(|c| c.is_finite()),
                "{what}: NaN or inf"
            );
            let rgb = img.to_rgb8(step.scene.background, Encoding::Linear);
            let lit = rgb.chunks_exact(3).filter(|p| p.iter().any(|&c| c > 40)).count();
            assert!(lit > 96 * 96 / 8, "{what}: only {lit} lit pixels");
        }
        // Every scene and text file in the folder belongs to a step, as its scene, text or
        // exercise target (no forgotten files).
        let used: BTreeSet<PathBuf> = l
            .steps
            .iter()
            .flat_map(|s| [s.scene_path.clone(), s.text_path.clone()])
            .chain(
                l.steps
                    .iter()
                    .filter_map(|s| Some(s.exercise.as_ref()?.target_path.clone())),
            )
            .collect();
        let used: BTreeSet<PathBuf> = used.iter().map(|p| files::identity(p)).collect();
        for (rel, _) in files::shipped::files_under(&dir) {
            if rel == LESSON_FILE {
                continue;
            }
            let p = files::identity(&dir.join(&rel));
            assert!(used.contains(&p), "{} is not used by any step", p.display());
        }
    }
}

/// The lesson at `dir` with the paths it was read from left out: what a lesson is, wherever
/// it was read from.
fn content(l: &Lesson) -> String {
    let steps: Vec<String> = l
        .steps
        .iter()
        .map(|s| {
            let exercise = s.exercise.clone().map(|mut e| {
                e.target_path = PathBuf::new();
                e
            });
            format!("{}\n{:?}\n{}\n{:?}\n{exercise:?}", s.title, s.scene, s.text, s.try_this)
        })
        .collect();
    format!("{}\n{}", l.title, steps.join("\n---\n"))
}

#[test]
fn every_shipped_lesson_loads_from_the_binary_as_from_its_folder_on_disk() {
    let on_disk = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/lessons");
    let mut names: Vec<String> = std::fs::read_dir(&on_disk)
        .expect("assets/lessons")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        lesson::shipped_names(),
        "the shipped lessons are the folders of assets/lessons"
    );
    for name in names {
        let disk = lesson::load(&on_disk.join(&name)).unwrap_or_else(|e| panic!("{e}"));
        let shipped = lesson::open(Path::new(&name)).unwrap_or_else(|e| panic!("{e}"));
        assert!(files::is_shipped(&shipped.file), "{name}: {}", shipped.file.display());
        assert_eq!(content(&shipped), content(&disk), "{name}");
        // Every file, byte for byte.
        for (rel, bytes) in files::shipped::files_under(&lesson::shipped_dir().join(&name)) {
            let disk_bytes = std::fs::read(on_disk.join(&name).join(&rel)).expect("the file on disk");
            assert_eq!(bytes, &disk_bytes[..], "{name}/{rel}");
        }
    }
}

#[test]
fn a_shipped_scene_names_its_model_among_the_shipped_files() {
    let s = lightlab::scene::load(&files::shipped::path("scenes/knot-model.toml")).unwrap_or_else(|e| panic!("{e}"));
    let lightlab::scene::Object::Obj { path } = &s.object else {
        panic!("the knot scene names an OBJ file")
    };
    assert_eq!(path, Path::new("shipped:models/knot.obj"));
    let shipped = lightlab::mesh::build(&s.object).unwrap_or_else(|e| panic!("{e}"));
    let disk = lightlab::mesh::load_obj(&Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/models/knot.obj")).unwrap();
    assert_eq!(shipped, disk);
}

#[test]
fn the_illumination_lesson_walks_the_lecture() {
    let l = illumination();
    let titles: Vec<&str> = l.steps.iter().map(|s| s.title.as_str()).collect();
    assert_eq!(titles.len(), 10, "{titles:?}");
    let s = |i: usize| &l.steps[i].scene;
    let enabled = |i: usize| s(i).lights.iter().filter(|l| l.enabled).count();
    // 1. Why lighting: no light at work, the sphere only glows.
    assert_eq!(enabled(0), 0);
    assert!(s(0).material.emission.max_element() > 0.0);
    // 2. Ambient only.
    assert_eq!(enabled(1), 0);
    assert!(s(1).ambient.min_element() > 0.0 && s(1).material.ambient.min_element() > 0.0);
    // 3. Diffuse only: no ambient, no specular.
    assert_eq!(
        (s(2).ambient.max_element(), s(2).material.specular.max_element()),
        (0.0, 0.0)
    );
    // 4, 5. The same specular sphere with a low and a high ns.
    assert!(s(3).material.shininess < 20.0 && s(4).material.shininess > 100.0);
    assert_eq!(s(3).material.specular, s(4).material.specular);
    // 6. All three terms.
    let m = &s(5).material;
    assert!(m.ambient.min_element() > 0.0 && m.diffuse.min_element() > 0.0 && m.specular.min_element() > 0.0);
    // 7. Several lights.
    assert!(enabled(6) >= 2);
    // 8. Radial attenuation, no spot.
    assert!(
        s(7).lights
            .iter()
            .any(|l| matches!(l.kind, LightKind::Point { attenuation, .. } if attenuation.0[2] > 0.0))
    );
    // 9. A spotlight with angular attenuation.
    assert!(
        s(8).lights
            .iter()
            .any(|l| matches!(l.kind, LightKind::Spot { exponent, cutoff, .. } if exponent > 0.0 && cutoff < 90.0))
    );
    // 10. Colour: a light or the material is not grey.
    let grey = |c: lightlab::shading::Rgb| c.max_element() - c.min_element() < 1e-9;
    assert!(!grey(s(9).material.diffuse) || s(9).lights.iter().any(|l| !grey(l.diffuse)));
    // The steps' file names in handouts.
    assert_eq!(l.file_stem(0), "01-why-lighting");
    assert_eq!(l.file_stem(7), "08-radial-attenuation");
}

#[test]
fn the_step_images_differ_where_the_lesson_says_they_should() {
    // Step 1 is flat: one colour over the whole disc. Step 3 is shaded: many levels.
    let l = illumination();
    let levels = |i: usize| {
        let s = &l.steps[i].scene;
        let mesh = lightlab::mesh::build(&s.object).expect("mesh");
        let img = render(
            s,
            &mesh,
            &RenderOptions {
                width: 64,
                height: 64,
                term: Term::Full,
            },
        );
        let rgb = img.to_rgb8(s.background, Encoding::Linear);
        let covered: BTreeSet<[u8; 3]> = rgb
            .chunks_exact(3)
            .zip(&img.covered)
            .filter(|(_, c)| **c)
            .map(|(p, _)| [p[0], p[1], p[2]])
            .collect();
        covered.len()
    };
    assert_eq!(levels(0), 1, "the unlit sphere is not flat");
    assert_eq!(levels(1), 1, "the ambient-only cube is not flat");
    assert!(levels(2) > 50, "the diffuse sphere is not shaded");
}

fn write(dir: &Path, name: &str, text: &str) {
    std::fs::write(dir.join(name), text).expect("write");
}

#[test]
fn broken_lesson_files_give_located_errors() {
    let scene = "[[light]]\ntype = \"point\"\nposition = [0.0, 2.0, 2.0]\n";
    let good = "title = \"T\"\n[[step]]\ntitle = \"S\"\nscene = \"s.toml\"\ntext = \"s.md\"\ntry = [\"a\"]\n";
    let cases: Vec<(&str, String, Vec<&str>)> = vec![
        ("syntax", "title = \"T\n".into(), vec!["lesson.toml:1:"]),
        (
            "unknown key",
            good.replace("try", "tyr"),
            vec!["lesson.toml:6:1:", "`step[0].tyr`", "unknown field"],
        ),
        (
            "wrong type",
            good.replace("title = \"S\"", "title = 5"),
            vec!["lesson.toml:3:9:", "`step[0].title`", "expected"],
        ),
        (
            "missing scene",
            good.replace("s.toml", "nope.toml"),
            vec!["lesson.toml:4:9:", "`step[0].scene`", "nope.toml does not exist"],
        ),
        (
            "missing text",
            good.replace("s.md", "nope.md"),
            vec!["lesson.toml:5:8:", "`step[0].text`", "nope.md"],
        ),
        (
            "broken scene",
            good.replace("s.toml", "bad.toml"),
            vec!["lesson.toml:4:9:", "bad.toml:2:1:", "`camera.zoom`"],
        ),
        ("no steps", "title = \"T\"\n".into(), vec!["`step`", "no steps"]),
        (
            "no title",
            good.replace("title = \"T\"\n", ""),
            vec!["lesson.toml:1:1:", "`title`: missing"],
        ),
    ];
    for (name, text, expect) in cases {
        let d = tempfile::tempdir().expect("tempdir");
        write(d.path(), "s.toml", scene);
        write(d.path(), "s.md", "Text.\n");
        write(d.path(), "bad.toml", "[camera]\nzoom = 2.0\n");
        write(d.path(), LESSON_FILE, &text);
        let e = lesson::load(d.path())
            .err()
            .unwrap_or_else(|| panic!("{name}: accepted"));
        assert!(matches!(e, LessonError::Invalid { .. }), "{name}: {e}");
        let msg = e.to_string();
        for x in expect {
            assert!(msg.contains(x), "{name}: the message lacks `{x}`:\n{msg}");
        }
    }
}
