//! Scene files (open, save: the same TOML `lightlab render` reads), the shipped scenes, and
//! PNG export: plain functions that answer with an [`Outcome`] for the shell to apply. The
//! files tab ([`super::panels::files`]) is a thin UI over them.

use std::path::{Path, PathBuf};

use super::action::{Loaded, Outcome};
use super::meshes::MeshCache;
use super::viewport::Viewport;
use lightlab_model::scene::{self, Scene, SceneError};
use lightlab_render::gpu::DrawOptions;

/// The folder of the shipped scenes, compiled into the binary (`shipped:scenes`; relative OBJ
/// paths in them resolve against it, among the shipped files).
pub fn scenes_dir() -> PathBuf {
    lightlab_model::files::shipped::path("scenes")
}

/// The order the explorer lists the shipped scenes in, by name; a shipped scene not named here
/// comes after these, by name.
const LISTED_FIRST: [&str; 6] = [
    "lecture-point-light",
    "nate-lightmaterial",
    "three-lights",
    "spotlight-attenuation",
    "gouraud-coarse",
    "knot-model",
];

/// The shipped scenes as the explorer lists them: name and TOML text of each `NAME.toml` in
/// the shipped files' `scenes` folder (compiled in), in the order of [`LISTED_FIRST`].
pub fn shipped_scenes() -> impl Iterator<Item = (&'static str, &'static str)> {
    static SCENES: std::sync::LazyLock<Vec<(String, &'static str)>> = std::sync::LazyLock::new(|| {
        let mut scenes: Vec<(String, &'static str)> = lightlab_model::files::shipped::files_under(&scenes_dir())
            .into_iter()
            .filter_map(|(place, bytes)| {
                let name = place.strip_suffix(".toml").filter(|n| !n.contains('/'))?;
                Some((name.to_string(), std::str::from_utf8(bytes).ok()?))
            })
            .collect();
        let rank = |name: &str| {
            LISTED_FIRST
                .iter()
                .position(|n| *n == name)
                .unwrap_or(LISTED_FIRST.len())
        };
        scenes.sort_by(|(a, _), (b, _)| rank(a).cmp(&rank(b)).then_with(|| a.cmp(b)));
        scenes
    });
    SCENES.iter().map(|(name, text)| (name.as_str(), *text))
}

/// Loads the shipped scene `name` from the shipped files (`shipped:scenes/NAME.toml`).
pub fn shipped(name: &str) -> Result<Scene, SceneError> {
    scene::load(&scenes_dir().join(format!("{name}.toml")))
}

/// The first line of a scene file's comment header, as a description.
pub fn description(text: &str) -> String {
    text.lines()
        .take_while(|l| l.starts_with('#'))
        .map(|l| l.trim_start_matches('#').trim())
        .collect::<Vec<_>>()
        .join(" ")
}

/// Why a scene did not open, one `file:line:column: key: message` per problem.
pub fn error_lines(e: &SceneError) -> Vec<String> {
    e.to_string().lines().map(str::to_string).collect()
}

/// Opens the scene file at `path` (its file stem becomes its name).
pub fn open(path: &Path) -> Outcome {
    match scene::load(path) {
        Ok(s) => Outcome::Opened(Loaded {
            scene: s,
            name: path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default(),
            path: Some(path.display().to_string()),
            status: Some(format!("Opened {}", path.display())),
        }),
        Err(e) => Outcome::Problems {
            file: path.display().to_string(),
            lines: error_lines(&e),
            status: Some(format!("{} not opened: it has errors", path.display())),
        },
    }
}

/// Loads the shipped scene `name`.
pub fn open_shipped(name: &str) -> Outcome {
    match shipped(name) {
        Ok(s) => Outcome::Opened(Loaded {
            scene: s,
            name: name.to_string(),
            path: None,
            status: Some(format!("Loaded the shipped scene {name}")),
        }),
        Err(e) => Outcome::Problems {
            file: name.to_string(),
            lines: error_lines(&e),
            status: None,
        },
    }
}

/// Saves `scene` to `path` atomically (never a half-written file).
pub fn save(scene: &Scene, path: &Path) -> Outcome {
    match scene::save_atomic(scene, path) {
        Ok(()) => Outcome::Done(format!("Saved {}", path.display())),
        Err(e) => Outcome::Failed(e.to_string()),
    }
}

/// Saves `scene` as a submission to `path` (atomically): the header, then the scene (see
/// [`lightlab_teach::grade::submission`]).
pub fn hand_in(scene: &Scene, header: &lightlab_teach::grade::submission::Header, path: &Path) -> Outcome {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let text = lightlab_teach::grade::submission::to_text(header, scene, Some(&dir));
    let written = lightlab_model::files::write_atomically(path, ".toml", |out| {
        use std::io::Write as _;
        out.write_all(text.as_bytes()).map_err(|e| e.to_string())
    });
    match written {
        Ok(()) => Outcome::Done(format!(
            "Handed in step {} as {}: give this file to your teacher",
            header.step,
            path.display()
        )),
        Err(e) => Outcome::Failed(format!("Not handed in: {e}")),
    }
}

/// Where Hand in offers to save a submission: `handed-in/NN-STEP[-NAME].toml` in the user's
/// own folder for the lesson (see [`own_copy`]).
pub fn hand_in_path(own: &Path, lesson: Option<&str>, step: usize, title: &str, student: &str) -> PathBuf {
    let head = title.split(':').next().unwrap_or(title);
    let mut name = lightlab_teach::lesson::numbered_stem(step, step + 1, head);
    let who = lightlab_teach::lesson::slug(student);
    if !who.is_empty() {
        name = format!("{name}-{who}");
    }
    let base = match lesson.filter(|l| !l.is_empty()) {
        Some(l) => own.join(l),
        None => own.to_path_buf(),
    };
    base.join("handed-in").join(format!("{name}.toml"))
}

/// Renders `scene` as the screen view does (`options`) at `width`×`height` with the viewport's
/// renderer and writes it to `path` as PNG (atomically).
pub fn export_png(
    viewport: &mut Viewport,
    meshes: &mut MeshCache,
    scene: &Scene,
    options: &DrawOptions,
    path: &Path,
    [width, height]: [u32; 2],
) -> Outcome {
    let result = (|| {
        if width == 0 || height == 0 || width > 8192 || height > 8192 {
            return Err(format!("{width}x{height}: each side must be 1 to 8192 pixels"));
        }
        let mesh = meshes.full(&scene.object)?;
        let rgb = viewport.render_offscreen(scene, &mesh, options, width, height)?;
        lightlab_render::output::write_png_rgb8(path, width, height, &rgb).map_err(|e| e.to_string())
    })();
    match result {
        Ok(()) => Outcome::Done(format!("Exported {} ({width}x{height})", path.display())),
        Err(e) => Outcome::Failed(format!("Export failed: {e}")),
    }
}

/// The folder where the explorer offers to keep the user's own copies of lesson and shipped
/// scenes: `lightlab` in the home folder (`HOME`, or `USERPROFILE` on Windows), else in the
/// current folder.
pub fn own_dir() -> PathBuf {
    std::env::var_os("HOME")
        .or_else(|| std::env::var_os("USERPROFILE"))
        .map(PathBuf::from)
        .filter(|p| p.is_absolute())
        .or_else(|| std::env::current_dir().ok())
        .unwrap_or_default()
        .join("lightlab")
}

/// `path` made absolute with its links resolved as far as it exists (a file not written yet
/// is resolved through its folder).
fn resolved(path: &Path) -> PathBuf {
    if let Ok(p) = path.canonicalize() {
        return p;
    }
    let abs = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    match (abs.parent(), abs.file_name()) {
        (Some(dir), Some(name)) => dir.canonicalize().map(|d| d.join(name)).unwrap_or(abs),
        _ => abs,
    }
}

/// Why saving to `path` would overwrite something that is not the user's: a file of the open
/// lesson (its folder is `lesson_dir`) or of the content shipped with lightlab (its lessons
/// and scenes). `None` when `path` is the user's to write.
pub fn read_only_reason(path: &Path, lesson_dir: Option<&Path>) -> Option<String> {
    // A shipped lesson's or scene's `shipped:` path is inside the binary: never a file to write.
    let shipped =
        |p: &Path| lightlab_model::files::is_shipped(p).then(|| format!("{} is shipped with lightlab", p.display()));
    if let Some(dir) = lesson_dir
        && lightlab_model::files::is_shipped(dir)
        && path.starts_with(dir)
    {
        return Some(format!("{} belongs to the open lesson", path.display()));
    }
    if let Some(why) = shipped(path) {
        return Some(why);
    }
    let p = resolved(path);
    let inside = |dir: &Path| dir.canonicalize().is_ok_and(|d| p.starts_with(d));
    if let Some(dir) = lesson_dir
        && inside(dir)
    {
        return Some(format!("{} belongs to the open lesson", path.display()));
    }
    None
}

/// Where the user's own copy of the lesson or shipped file `path` goes: the same file name in
/// `own` (see [`own_dir`]), in a folder named after the lesson when there is one.
pub fn own_copy(own: &Path, path: &Path, lesson: Option<&str>) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_os_string())
        .unwrap_or_else(|| "scene.toml".into());
    match lesson.filter(|l| !l.is_empty()) {
        Some(l) => own.join(l).join(name),
        None => own.join(name),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_scenes_are_listed_in_the_explorers_order() {
        let names: Vec<&str> = shipped_scenes().map(|(name, _)| name).collect();
        assert_eq!(
            names[..LISTED_FIRST.len()],
            LISTED_FIRST,
            "every name listed first is shipped"
        );
        for (name, text) in shipped_scenes() {
            assert!(text.contains("model ="), "{name} is a scene file");
        }
    }
}
