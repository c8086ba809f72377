//! What the packages install beside the binary: the icons (a render of `assets/icon/icon.toml`
//! that must not drift from the scene), the man pages and shell completions that `lightlab
//! generate` makes from the clap definitions, the desktop entry and the AppStream metainfo.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_lightlab"))
        .args(args)
        .output()
        .expect("the lightlab binary runs")
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn s(p: &Path) -> &str {
    p.to_str().expect("a UTF-8 path")
}

/// The icon sizes `scripts/make-icons.sh` renders (its `for n in ...` line), so that the test
/// follows the script.
fn icon_sizes() -> Vec<u32> {
    let script = std::fs::read_to_string(root().join("scripts/make-icons.sh")).unwrap();
    let line = script
        .lines()
        .find_map(|l| l.trim().strip_prefix("for n in "))
        .expect("make-icons.sh has a `for n in SIZES; do` line");
    let sizes: Vec<u32> = line
        .trim_end_matches("; do")
        .split_whitespace()
        .map(|n| n.parse().unwrap())
        .collect();
    assert_eq!(
        sizes,
        [16, 32, 48, 64, 128, 256, 512],
        "the hicolor sizes the package installs"
    );
    sizes
}

/// The subcommands `lightlab --help` lists (clap's `help` left out).
fn subcommands() -> Vec<String> {
    let o = run(&["--help"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let help = String::from_utf8(o.stdout).unwrap();
    let names: Vec<String> = help
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| !l.trim().is_empty())
        .filter_map(|l| l.split_whitespace().next())
        .filter(|&n| n != "help")
        .map(str::to_owned)
        .collect();
    // `bench` needs the GPU renderer (feature `gpu`); the headless build has no such subcommand.
    let known: &[&str] = if cfg!(feature = "gpu") {
        &["render", "eval", "code", "compare", "grade", "lessons", "bench"]
    } else {
        &["render", "eval", "code", "compare", "grade", "lessons"]
    };
    for &known in known {
        assert!(
            names.iter().any(|n| n == known),
            "`{known}` missing from --help's list {names:?}"
        );
    }
    names
}

/// Whether `text` has `word` standing alone (`generate`, not `generated` or `regenerate`).
fn has_word(text: &str, word: &str) -> bool {
    let is_word = |c: Option<char>| c.is_some_and(|c| c.is_alphanumeric() || c == '_');
    text.match_indices(word)
        .any(|(i, _)| !is_word(text[..i].chars().next_back()) && !is_word(text[i + word.len()..].chars().next()))
}

/// Each committed icon is, pixel for pixel, what `lightlab render --backend cpu` makes of the
/// icon scene at that size today: the f64 renderer is deterministic, so any difference means
/// the scene or the renderer changed and `scripts/make-icons.sh` was not rerun.
#[test]
fn committed_icons_match_a_fresh_render_of_the_icon_scene() {
    let dir = tempfile::tempdir().unwrap();
    let scene = root().join("assets/icon/icon.toml");
    for n in icon_sizes() {
        let committed = root().join(format!("assets/icon/hicolor/{n}x{n}/apps/lightlab.png"));
        let fresh = dir.path().join(format!("{n}.png"));
        let size = format!("{n}x{n}");
        let o = run(&[
            "render",
            "--backend",
            "cpu",
            s(&scene),
            "--size",
            &size,
            "-o",
            s(&fresh),
        ]);
        assert!(o.status.success(), "{size}: {}", stderr(&o));
        let want = image::open(&fresh).unwrap().to_rgb8();
        let have = image::open(&committed)
            .unwrap_or_else(|e| panic!("{}: {e}", committed.display()))
            .to_rgb8();
        assert_eq!(have.dimensions(), (n, n), "{}", committed.display());
        let differing = want.pixels().zip(have.pixels()).filter(|(a, b)| a != b).count();
        assert_eq!(
            differing,
            0,
            "{}: {differing} of {} pixels differ from a fresh render; rerun scripts/make-icons.sh",
            committed.display(),
            n * n
        );
    }
}

/// Readable at 16 px means contrast: the sphere's brightest pixel stands far above the
/// background (a corner), and the sphere covers most of the square.
#[test]
fn the_smallest_icon_is_a_bright_sphere_on_a_dark_ground() {
    let img = image::open(root().join("assets/icon/hicolor/16x16/apps/lightlab.png"))
        .unwrap()
        .to_luma8();
    let corner = img.get_pixel(0, 0).0[0];
    let brightest = img.pixels().map(|p| p.0[0]).max().unwrap();
    assert!(corner < 40, "background luma {corner}");
    assert!(brightest > 200, "brightest luma {brightest}");
    let off_ground = img.pixels().filter(|p| p.0[0].abs_diff(corner) > 12).count();
    assert!(
        off_ground > 16 * 16 / 2,
        "the sphere covers only {off_ground} of 256 pixels"
    );
}

/// The explorer's window icon is the embedded 256 px render, decoded to RGBA.
#[cfg(feature = "app")]
#[test]
fn the_window_icon_is_the_256_px_render() {
    let icon = lightlab::app::window_icon();
    assert_eq!((icon.width, icon.height), (256, 256));
    let png = image::open(root().join("assets/icon/hicolor/256x256/apps/lightlab.png"))
        .unwrap()
        .to_rgba8();
    assert!(
        icon.rgba == png.into_raw(),
        "the window icon is not the committed 256 px icon"
    );
}

/// `lightlab generate man DIR` writes lightlab.1 and one lightlab-NAME.1 for every subcommand
/// `--help` lists, each a roff page titled with its name, and none for the hidden `generate`.
#[test]
fn generated_man_pages_cover_every_subcommand() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("man");
    let o = run(&["generate", "man", s(&out)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let subs = subcommands();
    let mut want: Vec<String> = subs.iter().map(|n| format!("lightlab-{n}.1")).collect();
    want.push("lightlab.1".into());
    // The nested subcommands, `lessons copy` and `lessons pack`, have pages of their own.
    want.push("lightlab-lessons-copy.1".into());
    want.push("lightlab-lessons-pack.1".into());
    want.sort();
    let mut have: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    have.sort();
    assert_eq!(have, want);
    let top = std::fs::read_to_string(out.join("lightlab.1")).unwrap();
    assert!(top.contains(".TH lightlab 1 "), "lightlab.1 has no title line:\n{top}");
    for n in &subs {
        assert!(
            top.contains(&format!("lightlab\\-{n}(1)")),
            "lightlab.1 does not list `{n}`:\n{top}"
        );
        let page = std::fs::read_to_string(out.join(format!("lightlab-{n}.1"))).unwrap();
        assert!(
            page.contains(&format!(".TH lightlab-{n} 1 ")),
            "lightlab-{n}.1 has no title line"
        );
        assert!(page.contains(".SH OPTIONS"), "lightlab-{n}.1 has no options");
    }
    assert!(!has_word(&top, "generate"), "the hidden `generate` is in lightlab.1");
    // The listing on stdout is the files written.
    let listed = String::from_utf8(o.stdout).unwrap();
    assert_eq!(listed.lines().count(), want.len(), "{listed}");
}

/// `lightlab generate completions SHELL DIR` writes bash, zsh and fish scripts that complete
/// every subcommand and not the hidden `generate`.
#[test]
fn generated_completions_cover_every_subcommand() {
    let dir = tempfile::tempdir().unwrap();
    let subs = subcommands();
    for (shell, file) in [
        ("bash", "lightlab.bash"),
        ("zsh", "_lightlab"),
        ("fish", "lightlab.fish"),
    ] {
        let o = run(&["generate", "completions", shell, s(dir.path())]);
        assert!(o.status.success(), "{shell}: {}", stderr(&o));
        let text = std::fs::read_to_string(dir.path().join(file)).unwrap_or_else(|e| panic!("{shell}: {file}: {e}"));
        for n in &subs {
            assert!(has_word(&text, n), "the {shell} completions do not offer `{n}`");
        }
        // A flag of `render`, so the scripts go below the top level.
        assert!(
            text.contains("backend"),
            "the {shell} completions lack `render --backend`"
        );
        assert!(
            !has_word(&text, "generate"),
            "the {shell} completions offer the hidden `generate`"
        );
    }
}

/// A shell the generator does not know is a usage error naming the allowed ones.
#[test]
fn generate_completions_names_the_shells_it_knows() {
    let dir = tempfile::tempdir().unwrap();
    let o = run(&["generate", "completions", "tcsh", s(dir.path())]);
    assert_eq!(
        o.status.code(),
        Some(1),
        "a usage error (2 is only \"compared and failed\")"
    );
    let err = stderr(&o);
    for shell in ["bash", "zsh", "fish"] {
        assert!(err.contains(shell), "{err}");
    }
}

/// The desktop entry starts the installed binary, shows the installed icon, and names the
/// launcher the metainfo points at; `scripts/check-installed.sh` runs the validators on the
/// installed copies.
#[test]
fn desktop_entry_and_metainfo_agree() {
    let desktop = std::fs::read_to_string(root().join("assets/desktop/lightlab.desktop")).unwrap();
    for line in [
        "Exec=lightlab",
        "Icon=lightlab",
        "Type=Application",
        "Categories=Education;Science;Graphics;",
    ] {
        assert!(desktop.lines().any(|l| l == line), "lightlab.desktop lacks `{line}`");
    }
    let meta = std::fs::read_to_string(root().join("assets/desktop/org.lightlab.lightlab.metainfo.xml")).unwrap();
    assert!(meta.contains("<id>org.lightlab.lightlab</id>"));
    assert!(meta.contains(r#"<launchable type="desktop-id">lightlab.desktop</launchable>"#));
    assert!(
        meta.contains(&format!(r#"<release version="{}""#, env!("CARGO_PKG_VERSION"))),
        "the metainfo's release is not the crate's version"
    );
}
