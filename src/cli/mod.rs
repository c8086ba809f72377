//! Command-line interface: argument definitions and dispatch.

/// `println!` that hands back the write's error instead of panicking: standard output may be
/// a pipe the reader has closed (`lightlab code | head`). Used as `outln!(...)?`.
macro_rules! outln {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        writeln!(std::io::stdout().lock(), $($t)*)
    }};
}

/// `print!` as [`outln`] is `println!`.
macro_rules! out {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        write!(std::io::stdout().lock(), $($t)*)
    }};
}

/// Whether `e` comes from writing to a pipe whose reader has gone (`| head`): not a failure
/// to report, only a reason to stop.
pub fn is_broken_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
    })
}

#[cfg(feature = "gpu")]
mod bench;
mod class;
mod code;
mod compare;
mod eval;
mod generate;
mod grade;
mod handout;
mod lessons;
mod new_folder;
mod pack;
mod render;

use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

/// lightlab — explore the classic illumination model (ambient, diffuse, specular, attenuation,
/// spotlights; textbook and OpenGL 1.x) interactively or headless.
#[derive(Parser, Debug)]
#[command(
    version,
    about,
    long_about = "Explore the classic illumination model (ambient, Lambert diffuse, Phong specular, \
attenuation, spotlights; the textbook form and OpenGL 1.x) interactively and headless.\n\n\
With no command, lightlab opens the explorer: a window with the lit scene, every term of the model \
at the pixel under the pointer, and the OpenGL 1.x code of the scene. The commands render, evaluate, \
compare and grade scene files without a display."
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Open the explorer on this lesson: a shipped lesson's name (e.g. `illumination`) or a
    /// lesson folder (or its lesson.toml).
    #[arg(long, value_name = "NAME|DIR")]
    pub lesson: Option<String>,
    /// With --lesson: the step to show, 1 for the first.
    #[arg(long, value_name = "N", requires = "lesson")]
    pub step: Option<usize>,
    /// Start in presentation mode (full screen, large type).
    #[arg(long)]
    pub present: bool,
}

/// The lesson a `--lesson` argument names: a folder or `lesson.toml` as given, else the
/// shipped lesson of that name ([`lightlab::lesson::locate`], as every `--lesson` resolves).
#[cfg(feature = "app")]
pub fn resolve_lesson(arg: &str) -> anyhow::Result<std::path::PathBuf> {
    Ok(lightlab::lesson::locate(std::path::Path::new(arg))?)
}

/// The explorer's start-up options from the command line's `--lesson`, `--step` and
/// `--present`; the lesson is loaded once here, so that a broken lesson or a step it does not
/// have is reported before a window opens.
#[cfg(feature = "app")]
pub fn start_options(cli: &Cli) -> anyhow::Result<lightlab::app::StartOptions> {
    let Some(arg) = &cli.lesson else {
        return Ok(lightlab::app::StartOptions {
            present: cli.present,
            ..Default::default()
        });
    };
    let path = resolve_lesson(arg)?;
    let lesson = lightlab::lesson::load(&path).map_err(|e| anyhow::anyhow!("--lesson {arg}: {e}"))?;
    let step = match cli.step {
        None => None,
        Some(n) if (1..=lesson.len()).contains(&n) => Some(n - 1),
        Some(n) => anyhow::bail!(
            "--step {n}: out of range; the lesson \"{}\" has steps 1 to {}",
            lesson.title,
            lesson.len()
        ),
    };
    Ok(lightlab::app::StartOptions {
        lesson: Some(path),
        step,
        present: cli.present,
    })
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Render a scene file to a PNG image, or several scenes or a lesson to a folder of images and a contact sheet (no display needed).
    Render(render::RenderArgs),
    /// Evaluate the model at world-space points and print every term as JSON.
    Eval(eval::EvalArgs),
    /// Print a scene's lights, material and camera as OpenGL 1.x C code (the command view's listing).
    Code(code::CodeArgs),
    /// Compare two PNG images (8-bit differences, RMSE, FLIP) and optionally fail past thresholds.
    Compare(compare::CompareArgs),
    /// Grade a submitted scene against an exercise's target (or a target scene) on the f64 CPU reference: exit 0 passed, 2 failed.
    Grade(grade::GradeArgs),
    /// Measure frame time and error against the f64 reference for each speed/accuracy setting.
    #[cfg(feature = "gpu")]
    Bench(bench::BenchArgs),
    /// List the lessons shipped inside lightlab, or copy one out (`lessons copy NAME DIR`) as the start of your own.
    Lessons(lessons::LessonsArgs),
    /// Write man pages or shell completions generated from these definitions (for packaging).
    #[command(hide = true)]
    Generate(generate::GenerateArgs),
}

/// Which renderer draws the image.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Backend {
    /// The wgpu renderer (f32 shaders; a software adapter such as Mesa's lavapipe works). A
    /// build without the `gpu` feature refuses it with a message that says so.
    Gpu,
    /// The double-precision CPU reference renderer.
    Cpu,
}

impl Backend {
    /// The renderer used when none is named: the GPU where this build has it, else the CPU.
    pub const DEFAULT: Backend = if cfg!(feature = "gpu") {
        Backend::Gpu
    } else {
        Backend::Cpu
    };
}

/// `WIDTHxHEIGHT`, each 1 to 8192, at most [`MAX_PIXELS`] (12 megapixels) in all.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Size {
    pub width: u32,
    pub height: u32,
}

/// Largest image side, pixels (WebGPU's default texture limit).
pub const MAX_SIDE: u32 = 8192;
/// Largest image, pixels: for `render` and for each image `compare` reads. Set from the memory
/// budget (1 GiB): `compare` was measured at about 82 bytes a pixel (both images, FLIP's
/// working images and the heat map), the largest of the commands that take an image size.
pub const MAX_PIXELS: u64 = 12_000_000;

pub fn parse_size(s: &str) -> Result<Size, String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("`{s}` is not WIDTHxHEIGHT (for example 512x512)"))?;
    let side = |v: &str, what: &str| -> Result<u32, String> {
        let n: u64 = v
            .trim()
            .parse()
            .map_err(|_| format!("{what} `{v}` is not a whole number"))?;
        if n == 0 || n > MAX_SIDE as u64 {
            return Err(format!("{what} {n} is out of range; allowed 1 to {MAX_SIDE}"));
        }
        Ok(n as u32)
    };
    let (width, height) = (side(w, "width")?, side(h, "height")?);
    if width as u64 * height as u64 > MAX_PIXELS {
        return Err(format!(
            "{width}x{height} is {} pixels; at most {MAX_PIXELS} are allowed",
            width as u64 * height as u64
        ));
    }
    Ok(Size { width, height })
}

/// A comparison limit (`--max-rmse`): a finite number, 0 or more. NaN, infinities and
/// negative numbers are refused while the arguments are read.
pub fn parse_limit(s: &str) -> Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("`{}` is not a number", lightlab::text::quote(s)))?;
    if !v.is_finite() || v < 0.0 {
        return Err(format!("{v} is out of range; allowed a finite number, 0 or more"));
    }
    Ok(v)
}

/// A limit on a share of pixels or on a FLIP error (`--max-flip-mean`): a number from 0 to 1.
pub fn parse_unit_limit(s: &str) -> Result<f64, String> {
    let v = parse_limit(s)?;
    if v > 1.0 {
        return Err(format!("{v} is out of range; allowed 0 to 1"));
    }
    Ok(v)
}

/// Refuses `output` before any work starts when it may not be written (see
/// [`lightlab::files::atomic`]) or is one of `inputs`.
pub fn check_output<P: AsRef<std::path::Path>>(output: &std::path::Path, inputs: &[P]) -> anyhow::Result<()> {
    lightlab::files::destination(output)?;
    lightlab::files::refuse_inputs(output, inputs)?;
    Ok(())
}

/// The files `scene` was made from: its own file and the OBJ it names, if any.
pub fn scene_inputs(scene_path: &std::path::Path, scene: &lightlab::scene::Scene) -> Vec<std::path::PathBuf> {
    let mut v = vec![scene_path.to_path_buf()];
    if let lightlab::scene::Object::Obj { path } = &scene.object {
        v.push(path.clone());
    }
    v
}

/// Every file a lesson was read from: `lesson.toml`, each step's scene (and its OBJ), text and
/// exercise target.
pub fn lesson_inputs(l: &lightlab::lesson::Lesson) -> Vec<std::path::PathBuf> {
    let mut v = vec![l.file.clone()];
    for s in &l.steps {
        v.extend(scene_inputs(&s.scene_path, &s.scene));
        v.push(s.text_path.clone());
        if let Some(ex) = &s.exercise {
            match ex.target_scene() {
                Some(t) => v.extend(scene_inputs(&ex.target_path, t)),
                None => v.push(ex.target_path.clone()),
            }
        }
    }
    v
}

pub fn run(cli: Cli) -> anyhow::Result<ExitCode> {
    if cli.command.is_some() && (cli.lesson.is_some() || cli.present) {
        anyhow::bail!("--lesson, --step and --present open the explorer: give them without a subcommand");
    }
    match cli.command {
        #[cfg(feature = "app")]
        None => {
            let options = start_options(&cli)?;
            lightlab::app::run(options).map_err(|e| anyhow::anyhow!("the explorer failed: {e}"))?;
            Ok(ExitCode::SUCCESS)
        }
        #[cfg(not(feature = "app"))]
        None => anyhow::bail!(
            "this lightlab was built without the explorer (cargo feature `app`); \
             `lightlab --help` lists the headless subcommands"
        ),
        Some(Command::Render(a)) => render::run(a),
        Some(Command::Eval(a)) => eval::run(a),
        Some(Command::Code(a)) => code::run(a),
        Some(Command::Compare(a)) => compare::run(a),
        #[cfg(feature = "gpu")]
        Some(Command::Bench(a)) => bench::run(a),
        Some(Command::Grade(a)) => grade::run(a),
        Some(Command::Lessons(a)) => lessons::run(a),
        Some(Command::Generate(a)) => generate::run(a),
    }
}
