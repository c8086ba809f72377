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
mod generate;
mod grade;
mod handout;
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
    /// Write man pages or shell completions generated from these definitions (for packaging).
    #[command(hide = true)]
    Generate(generate::GenerateArgs),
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
    match cli.command {
        None => {
            lightlab::app::run().map_err(|e| anyhow::anyhow!("the explorer failed: {e}"))?;
            Ok(ExitCode::SUCCESS)
        }
        Some(Command::Render(a)) => render::run(a),
        Some(Command::Eval(a)) => eval::run(a),
        Some(Command::Code(a)) => code::run(a),
        Some(Command::Compare(a)) => compare::run(a),
        Some(Command::Bench(a)) => bench::run(a),
        Some(Command::Grade(a)) => grade::run(a),
        Some(Command::Generate(a)) => generate::run(a),
    }
}
