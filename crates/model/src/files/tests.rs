use std::path::Path;
use std::time::Duration;

use super::*;

#[test]
fn a_regular_file_is_read_whole_up_to_its_limit() {
    let d = tempfile::tempdir().unwrap();
    let p = d.path().join("a.txt");
    std::fs::write(&p, b"12345").unwrap();
    assert_eq!(read_bounded(&p, 5, "test file").unwrap(), b"12345");
    let e = read_bounded(&p, 4, "test file").unwrap_err();
    assert!(
        matches!(
            e.problem,
            ReadProblem::TooLarge {
                limit: 4,
                size: Some(5)
            }
        ),
        "{e}"
    );
    let text = e.to_string();
    assert!(
        text.contains("a.txt: cannot read the test file") && text.contains("at most 4 bytes"),
        "{text}"
    );
}

#[test]
fn a_folder_is_refused_by_its_handle() {
    let d = tempfile::tempdir().unwrap();
    let e = read_bounded(d.path(), 100, "scene file").unwrap_err();
    // Unix opens a folder and its handle says so; Windows refuses to open one at all.
    #[cfg(unix)]
    assert!(matches!(e.problem, ReadProblem::NotRegular("a folder")), "{e}");
    #[cfg(not(unix))]
    assert!(
        matches!(e.problem, ReadProblem::Io(_) | ReadProblem::NotRegular(_)),
        "{e}"
    );
}

#[cfg(unix)]
#[test]
fn dev_zero_stops_at_the_limit_whatever_it_claims() {
    // /dev/zero is a device: refused by its handle. Through a symlink too.
    let d = tempfile::tempdir().unwrap();
    let link = d.path().join("scene.toml");
    std::os::unix::fs::symlink("/dev/zero", &link).unwrap();
    let e = read_bounded(&link, 1024, "scene file").unwrap_err();
    assert!(matches!(e.problem, ReadProblem::NotRegular("a device")), "{e}");
}

#[cfg(target_os = "linux")]
#[test]
fn a_proc_file_reporting_size_zero_is_cut_at_the_limit() {
    // /proc/self/pagemap is a "regular" file of reported size 0 that yields gigabytes.
    let e = read_bounded(Path::new("/proc/self/pagemap"), 4096, "scene file").unwrap_err();
    assert!(
        matches!(
            e.problem,
            ReadProblem::TooLarge {
                limit: 4096,
                size: None
            }
        ),
        "{e}"
    );
}

#[cfg(unix)]
#[test]
fn a_fifo_with_no_writer_is_refused_at_once() {
    let d = tempfile::tempdir().unwrap();
    let fifo = d.path().join("fifo.toml");
    let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
    // SAFETY: mkfifo reads the NUL-terminated path and touches nothing else.
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
    let (tx, rx) = std::sync::mpsc::channel();
    let f = fifo.clone();
    std::thread::spawn(move || {
        let _ = tx.send(read_bounded(&f, 1024, "scene file").map(|_| ()));
    });
    let r = rx
        .recv_timeout(Duration::from_secs(120))
        .expect("reading a FIFO blocked: it must be refused at once");
    let e = r.unwrap_err();
    assert!(
        matches!(e.problem, ReadProblem::NotRegular("a FIFO (named pipe)")),
        "{e}"
    );
}

#[test]
fn shipped_paths_normalise_inside_the_tree_only() {
    let p = Path::new("shipped:scenes/../models/./knot.obj");
    assert_eq!(shipped::normalise(p).unwrap(), Path::new("shipped:models/knot.obj"));
    assert!(shipped::normalise(Path::new("shipped:../etc/passwd")).is_none());
    assert!(shipped::file(Path::new("shipped:models/knot.obj")).is_some_and(|b| !b.is_empty()));
    assert!(shipped::file(Path::new("shipped:models")).is_none());
    assert!(shipped::is_dir(Path::new("shipped:lessons/illumination")));
    assert!(!is_shipped(Path::new("scenes/shipped:x")));
}

#[test]
fn a_relative_path_in_a_shipped_scene_stays_among_the_shipped_files() {
    let base = shipped::path("scenes");
    let p = resolve(&Root::Any, Some(&base), "../models/knot.obj").unwrap();
    assert_eq!(p, Path::new("shipped:models/knot.obj"));
    assert!(read(&p, 1 << 20, "OBJ file").is_ok());
}

#[test]
fn a_shipped_lesson_is_confined_to_its_own_folder() {
    let root = Root::folder(&shipped::path("lessons/illumination")).unwrap();
    let base = shipped::path("lessons/illumination");
    assert!(resolve(&root, Some(&base), "01-why-lighting.md").is_ok());
    for bad in [
        "../shading-and-viewing/lesson.toml",
        "../../models/knot.obj",
        "/etc/passwd",
    ] {
        assert!(
            matches!(resolve(&root, Some(&base), bad), Err(Refused::Outside { .. })),
            "{bad}"
        );
    }
}

#[test]
fn a_disk_lesson_is_confined_to_its_folder_after_symlinks() {
    let d = tempfile::tempdir().unwrap();
    let lesson = d.path().join("lesson");
    std::fs::create_dir(&lesson).unwrap();
    std::fs::write(lesson.join("a.md"), "x").unwrap();
    std::fs::write(d.path().join("secret.txt"), "secret").unwrap();
    let root = Root::folder(&lesson).unwrap();
    assert!(resolve(&root, Some(&lesson), "a.md").is_ok());
    assert!(resolve(&root, Some(&lesson), "./a.md").is_ok());
    let outside = |w: &str| matches!(resolve(&root, Some(&lesson), w), Err(Refused::Outside { .. }));
    assert!(outside("../secret.txt"));
    assert!(outside(d.path().join("secret.txt").to_str().unwrap()));
    assert!(outside("shipped:lessons/illumination/lesson.toml"));
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink(d.path().join("secret.txt"), lesson.join("link.md")).unwrap();
        assert!(outside("link.md"));
    }
    assert!(matches!(
        resolve(&root, Some(&lesson), "missing.md"),
        Err(Refused::Missing(_))
    ));
}

#[test]
fn the_same_file_by_any_spelling_or_by_content() {
    let d = tempfile::tempdir().unwrap();
    let a = d.path().join("knot.obj");
    std::fs::write(&a, "v 0 0 0\n").unwrap();
    let sub = d.path().join("sub");
    std::fs::create_dir(&sub).unwrap();
    assert!(same_file(&a, &sub.join("../knot.obj"), 1024));
    assert!(same_file(&a, &d.path().join("./knot.obj"), 1024));
    let copy = sub.join("copy.obj");
    std::fs::write(&copy, "v 0 0 0\n").unwrap();
    assert!(same_file(&a, &copy, 1024), "same content");
    std::fs::write(&copy, "v 0 0 1\n").unwrap();
    assert!(!same_file(&a, &copy, 1024), "other content");
    let shipped_knot = shipped::path("models/knot.obj");
    let disk_knot = d.path().join("disk-knot.obj");
    std::fs::write(&disk_knot, shipped::file(&shipped_knot).unwrap()).unwrap();
    assert!(same_file(&shipped_knot, &disk_knot, 1 << 20));
    assert!(!same_file(&shipped_knot, &a, 1 << 20));
}

#[test]
fn shown_paths_escape_control_characters_and_are_cut() {
    assert_eq!(shown(Path::new("a\u{1b}[2Kb\n")), "a\\u{1b}[2Kb\\n");
    let long = "x".repeat(1000);
    let s = shown(Path::new(&long));
    assert_eq!(s.chars().count(), SHOWN_PATH_CHARS);
    assert!(s.contains('…'));
}
