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

mod bench;
mod code;
mod compare;
mod eval;
mod grade;
mod handout;
mod render;

use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

/// lightlab — explore the classic illumination model (ambient, diffuse, specular, attenuation,
/// spotlights; textbook and OpenGL 1.x) interactively or headless.
#[derive(Parser, Debug)]
#[command(version, about, long_about = None)]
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
/// shipped lesson of that name. The one place the explorer's `--lesson` is resolved.
pub fn resolve_lesson(arg: &str) -> anyhow::Result<std::path::PathBuf> {
    let p = std::path::Path::new(arg);
    if p.exists() {
        return Ok(p.to_path_buf());
    }
    let shipped = lightlab::lesson::shipped();
    if let Some(dir) = shipped.iter().find(|d| d.file_name().is_some_and(|n| n == arg)) {
        return Ok(dir.clone());
    }
    let names: Vec<String> = shipped
        .iter()
        .filter_map(|d| Some(d.file_name()?.to_string_lossy().into_owned()))
        .collect();
    anyhow::bail!(
        "--lesson {arg}: no such lesson folder, and no shipped lesson of that name (shipped: {})",
        if names.is_empty() {
            "none found".into()
        } else {
            names.join(", ")
        }
    )
}

/// The explorer's start-up options from the command line's `--lesson`, `--step` and
/// `--present`; the lesson is loaded once here, so that a broken lesson or a step it does not
/// have is reported before a window opens.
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
    Bench(bench::BenchArgs),
}

/// Which renderer draws the image.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Backend {
    /// The wgpu renderer (f32 shaders; a software adapter such as Mesa's lavapipe works).
    Gpu,
    /// The double-precision CPU reference renderer.
    Cpu,
}

/// `WIDTHxHEIGHT`, each 1 to 8192, at most 40 megapixels in all.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Size {
    pub width: u32,
    pub height: u32,
}

/// Largest image side, pixels (WebGPU's default texture limit).
pub const MAX_SIDE: u32 = 8192;
/// Largest image, pixels.
pub const MAX_PIXELS: u64 = 40_000_000;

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

pub fn run(cli: Cli) -> anyhow::Result<ExitCode> {
    if cli.command.is_some() && (cli.lesson.is_some() || cli.present) {
        anyhow::bail!("--lesson, --step and --present open the explorer: give them without a subcommand");
    }
    match cli.command {
        None => {
            let options = start_options(&cli)?;
            lightlab::app::run(options).map_err(|e| anyhow::anyhow!("the explorer failed: {e}"))?;
            Ok(ExitCode::SUCCESS)
        }
        Some(Command::Render(a)) => render::run(a),
        Some(Command::Eval(a)) => eval::run(a),
        Some(Command::Code(a)) => code::run(a),
        Some(Command::Compare(a)) => compare::run(a),
        Some(Command::Bench(a)) => bench::run(a),
        Some(Command::Grade(a)) => grade::run(a),
    }
}
