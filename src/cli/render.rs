use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use anyhow::Context;
use clap::Args;
use lightlab::cpu::{RenderOptions, render_rgb8, render_rgb8_banded};
use lightlab::mesh::Mesh;
use lightlab::output::{Encoding, write_png_rgb8, write_png_rgb8_banded};
use lightlab::readout::NumberFormat;
use lightlab::scene::Scene;
use lightlab::shading::{Rgb, Term};

use super::{Backend, Size, parse_size};

#[derive(Args, Debug)]
#[command(
    after_help = "One scene and -o FILE.png writes that image. Several scenes, a lesson (--lesson), or -o naming a folder \
write numbered images (01-NAME.png, ...) and contact-sheet.png, a grid of every image with its caption, into that folder; \
a lesson also gets handout.html, one printable page per step with its text, image, parameters, the equation with the numbers \
put in at a marked point, and the try-this list."
)]
pub struct RenderArgs {
    /// Scene files (TOML).
    #[arg(required_unless_present = "lesson", conflicts_with = "lesson", value_name = "SCENE")]
    pub scenes: Vec<PathBuf>,
    /// Render every step of a lesson (a shipped lesson's name, or a lesson folder or its lesson.toml) into the folder -o names.
    #[arg(long, value_name = "NAME|DIR")]
    pub lesson: Option<PathBuf>,
    /// Output PNG file (one scene), or output folder (several scenes, or a lesson); the folder is created if needed.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Image size, WIDTHxHEIGHT.
    #[arg(long, default_value = "512x512", value_parser = parse_size)]
    pub size: Size,
    /// Renderer (the GPU where this build has it, else the CPU).
    #[arg(long, value_enum, default_value_t = Backend::DEFAULT)]
    pub backend: Backend,
    /// Store sRGB-encoded values instead of round(255·clamp(I)).
    #[arg(long)]
    pub srgb: bool,
    /// Show one term of the model only.
    #[arg(long, value_enum, default_value_t = TermArg::Full)]
    pub term: TermArg,
    /// Background colour `R,G,B` in 0..1 (overrides the scene's).
    #[arg(long, value_parser = parse_rgb)]
    pub background: Option<Rgb>,
    /// Columns of the contact sheet (folder output only; default: about as many as rows).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=64))]
    pub columns: Option<u32>,
    /// Multisample anti-aliasing: samples per pixel (GPU only; 1 = off, 4 works on every
    /// GPU, others as the GPU allows). Smooths the silhouette; lighting is still computed once
    /// per pixel.
    #[arg(long, default_value_t = 1, value_name = "SAMPLES", value_parser = clap::value_parser!(u32).range(1..=64))]
    pub msaa: u32,
    /// Print timing to stderr.
    #[arg(long)]
    pub verbose: bool,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum TermArg {
    Full,
    Emission,
    Ambient,
    Diffuse,
    Specular,
}

impl From<TermArg> for Term {
    fn from(t: TermArg) -> Term {
        match t {
            TermArg::Full => Term::Full,
            TermArg::Emission => Term::Emission,
            TermArg::Ambient => Term::Ambient,
            TermArg::Diffuse => Term::Diffuse,
            TermArg::Specular => Term::Specular,
        }
    }
}

pub fn parse_rgb(s: &str) -> Result<Rgb, String> {
    let v: Vec<&str> = s.split(',').collect();
    if v.len() != 3 {
        return Err(format!(
            "`{s}` is not R,G,B (three numbers from 0 to 1, for example 0.1,0.1,0.1)"
        ));
    }
    let mut c = [0.0; 3];
    for (i, x) in v.iter().enumerate() {
        let f: f64 = x.trim().parse().map_err(|_| format!("`{x}` is not a number"))?;
        if !(0.0..=1.0).contains(&f) {
            return Err(format!("{f} is out of range; each channel must be from 0 to 1"));
        }
        c[i] = f;
    }
    Ok(Rgb::from_array(c))
}

/// What the GPU renderer is in this build: the headless wgpu renderer, created on first use, or
/// nothing in a build without the `gpu` feature.
#[cfg(feature = "gpu")]
pub type Gpu = Option<lightlab::gpu::Headless>;
/// What the GPU renderer is in this build: nothing (the `gpu` feature is off).
#[cfg(not(feature = "gpu"))]
pub type Gpu = Option<std::convert::Infallible>;

/// The refusal of `--backend gpu` in a build without the GPU renderer.
#[cfg(not(feature = "gpu"))]
const NO_GPU: &str =
    "--backend gpu: this lightlab was built without the GPU renderer (cargo feature `gpu`); use --backend cpu";

/// ` on ADAPTER` for the verbose line, once the GPU renderer has been made.
fn adapter_of(gpu: &Gpu) -> String {
    #[cfg(feature = "gpu")]
    let adapter = gpu.as_ref().map(|g| format!(" on {}", g.adapter_description()));
    #[cfg(not(feature = "gpu"))]
    let adapter: Option<String> = (*gpu).map(|never| match never {});
    adapter.unwrap_or_default()
}

pub fn run(a: RenderArgs) -> anyhow::Result<ExitCode> {
    #[cfg(not(feature = "gpu"))]
    if a.backend == Backend::Gpu {
        anyhow::bail!(NO_GPU);
    }
    if a.msaa > 1 && a.backend == Backend::Cpu {
        anyhow::bail!(
            "--msaa {} needs the GPU renderer; the CPU renderer takes one sample per pixel (drop --backend cpu, or --msaa)",
            a.msaa
        );
    }
    let to_folder = a.lesson.is_some() || a.scenes.len() > 1 || names_a_folder(&a.output);
    if to_folder {
        return run_handout(&a);
    }
    if a.columns.is_some() {
        anyhow::bail!("--columns is for folder output only (several scenes or --lesson, -o FOLDER/)");
    }
    let Some(scene_path) = a.scenes.first() else {
        anyhow::bail!("no scene file given")
    };
    let t0 = Instant::now();
    let scene = lightlab::scene::load(scene_path)?;
    super::check_output(&a.output, &super::scene_inputs(scene_path, &scene))?;
    let mesh = lightlab::mesh::build(&scene.object)?;
    let t_load = t0.elapsed();
    let t1 = Instant::now();
    let mut gpu: Gpu = None;
    let adapter = if a.backend == Backend::Cpu {
        // The CPU renderer hands over bands of rows as they are shaded, and the PNG is
        // encoded alongside instead of after the whole image.
        let (opts, encoding, background) = render_settings(&scene, &a);
        write_png_rgb8_banded(&a.output, a.size.width, a.size.height, |sink| {
            render_rgb8_banded(&scene, &mesh, &opts, background, encoding, sink)
        })
        .with_context(|| "the image was not written")?;
        String::new()
    } else {
        let rgb = render_rgb(&scene, &mesh, &a, &mut gpu)?;
        let adapter = adapter_of(&gpu);
        write_png_rgb8(&a.output, a.size.width, a.size.height, &rgb).with_context(|| "the image was not written")?;
        adapter
    };
    let t_render = t1.elapsed();
    if a.verbose {
        eprintln!(
            "lightlab: {} triangles, load {:.1} ms, render and write ({:?}{adapter}) {:.1} ms, {}x{}",
            mesh.triangle_count(),
            t_load.as_secs_f64() * 1e3,
            a.backend,
            t_render.as_secs_f64() * 1e3,
            a.size.width,
            a.size.height
        );
    }
    Ok(ExitCode::SUCCESS)
}

/// `-o` names a folder: an existing directory, or a path ending in a separator.
fn names_a_folder(p: &Path) -> bool {
    p.is_dir()
        || p.as_os_str()
            .to_string_lossy()
            .ends_with(['/', std::path::MAIN_SEPARATOR])
}

/// The size and term, the encoding and the background `a` asks for `scene`.
fn render_settings(scene: &Scene, a: &RenderArgs) -> (RenderOptions, Encoding, Rgb) {
    let opts = RenderOptions {
        width: a.size.width,
        height: a.size.height,
        term: a.term.into(),
    };
    let encoding = if a.srgb { Encoding::Srgb } else { Encoding::Linear };
    (opts, encoding, a.background.unwrap_or(scene.background))
}

/// Renders `scene` with the options of `a` (size, term, encoding, background, backend) to
/// tightly packed RGB8. The GPU device is created on first use and kept in `gpu`.
pub fn render_rgb(scene: &Scene, mesh: &Mesh, a: &RenderArgs, gpu: &mut Gpu) -> anyhow::Result<Vec<u8>> {
    let (opts, encoding, background) = render_settings(scene, a);
    Ok(match a.backend {
        Backend::Cpu => render_rgb8(scene, mesh, &opts, background, encoding),
        #[cfg(not(feature = "gpu"))]
        Backend::Gpu => {
            let _ = gpu;
            anyhow::bail!(NO_GPU)
        }
        #[cfg(feature = "gpu")]
        Backend::Gpu => {
            let g = match gpu {
                Some(g) => g,
                None => gpu.insert(lightlab::gpu::Headless::new()?),
            };
            let mut scene = scene.clone();
            scene.background = background;
            let draw = lightlab::gpu::DrawOptions {
                term: opts.term,
                encoding,
                specialised: true,
                samples: a.msaa,
            };
            g.render(
                &scene,
                mesh,
                opts.width,
                opts.height,
                &draw,
                lightlab::gpu::UnclampedTarget::Skipped,
            )?
            .0
        }
    })
}

/// One image of a handout: the scene and what it is called.
struct Job {
    scene: Scene,
    /// File name without `.png`: `01-why-lighting`.
    stem: String,
    /// Caption on the contact sheet: `1. Why lighting?`.
    caption: String,
    /// A lesson step's text and try-this list (for the handout page).
    text: Option<String>,
    try_this: Vec<String>,
}

/// Loads every scene of the command line, or the lesson: all problems are reported before
/// any work starts. Also returns the lesson's title and every file read (for the output check).
fn jobs(a: &RenderArgs) -> anyhow::Result<(Vec<Job>, Option<String>, Vec<PathBuf>)> {
    if let Some(dir) = &a.lesson {
        let lesson = lightlab::lesson::open(dir)?;
        let jobs = (0..lesson.len())
            .filter_map(|i| lesson.step(i).map(|s| (i, s)))
            .map(|(i, s)| Job {
                scene: s.scene.clone(),
                stem: lesson.file_stem(i),
                caption: format!("{}. {}", i + 1, s.title),
                text: Some(s.text.clone()),
                try_this: s.try_this.clone(),
            })
            .collect();
        return Ok((jobs, Some(lesson.title.clone()), super::lesson_inputs(&lesson)));
    }
    let mut jobs = Vec::new();
    let mut errors = Vec::new();
    let mut inputs = Vec::new();
    for (i, p) in a.scenes.iter().enumerate() {
        if p.join(lightlab::lesson::LESSON_FILE).is_file() {
            errors.push(format!(
                "{}: is a lesson folder; render it with --lesson {}",
                p.display(),
                p.display()
            ));
            continue;
        }
        match lightlab::scene::load(p) {
            Ok(scene) => {
                inputs.extend(super::scene_inputs(p, &scene));
                let name = p
                    .file_name()
                    .map(|n| n.to_string_lossy().into_owned())
                    .unwrap_or_else(|| p.display().to_string());
                let stem = p
                    .file_stem()
                    .map(|n| n.to_string_lossy().into_owned())
                    .unwrap_or_default();
                let stem = lightlab::lesson::numbered_stem(i, a.scenes.len(), &stem);
                jobs.push(Job {
                    scene,
                    stem,
                    caption: format!("{}. {name}", i + 1),
                    text: None,
                    try_this: Vec::new(),
                });
            }
            Err(e) => errors.push(e.to_string()),
        }
    }
    if !errors.is_empty() {
        anyhow::bail!("{}", errors.join("\n"));
    }
    Ok((jobs, None, inputs))
}

/// Renders every job into a staging folder inside `out`, then the contact sheet and (for a
/// lesson) the handout, and moves them all into `out`; the names written, in order.
fn write_handout(
    a: &RenderArgs,
    jobs: &[Job],
    title: Option<&str>,
    layout: &lightlab::output::contact_sheet::Layout,
    columns: u32,
    out: &Path,
) -> anyhow::Result<Vec<String>> {
    use lightlab::output::contact_sheet::{self, Tile};

    let staging = tempfile::Builder::new()
        .prefix(".lightlab-handout-")
        .tempdir_in(out)
        .with_context(|| format!("{}: cannot write into the output folder", out.display()))?;
    let _listed = lightlab::files::atomic::temporary::Listed::new(staging.path());
    let bar = indicatif::ProgressBar::new(jobs.len() as u64 + 1);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:30} {pos}/{len} {msg}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let mut gpu = None;
    let mut tiles = Vec::with_capacity(jobs.len());
    let mut names = Vec::with_capacity(jobs.len() + 2);
    let mut pages = Vec::new();
    for job in jobs {
        bar.set_message(lightlab::text::escape(&job.stem));
        let t0 = Instant::now();
        let mesh =
            lightlab::mesh::build(&job.scene.object).with_context(|| format!("{}: the scene's object", job.caption))?;
        let rgb = render_rgb(&job.scene, &mesh, a, &mut gpu)?;
        let name = format!("{}.png", job.stem);
        write_png_rgb8(&staging.path().join(&name), a.size.width, a.size.height, &rgb)
            .with_context(|| format!("{}: the image was not written", out.join(&name).display()))?;
        if names.is_empty() {
            lightlab::files::test_hold::point(lightlab::files::test_hold::HANDOUT_STEP_WRITTEN);
        }
        if a.verbose {
            let line = format!(
                "lightlab: {}: {} triangles, {:.1} ms",
                lightlab::text::escape(&name),
                mesh.triangle_count(),
                t0.elapsed().as_secs_f64() * 1e3
            );
            if bar.is_hidden() {
                eprintln!("{line}")
            } else {
                bar.println(line)
            }
        }
        if let Some(text) = &job.text {
            let size = [a.size.width, a.size.height];
            let png = std::fs::read(staging.path().join(&name))
                .with_context(|| format!("{}: the image was not read back", out.join(&name).display()))?;
            pages.push(super::handout::Page {
                title: job.caption.clone(),
                text: text.clone(),
                try_this: job.try_this.clone(),
                png,
                size,
                params: super::handout::params(&job.scene, NumberFormat::default()),
                marked: super::handout::mark(&job.scene, &mesh, &rgb, size, NumberFormat::default()),
            });
        }
        let tile = Tile {
            width: a.size.width,
            height: a.size.height,
            rgb,
            caption: job.caption.clone(),
        };
        tiles.push(tile.scaled(layout.tile_w, layout.tile_h));
        names.push(name);
        bar.inc(1);
    }
    bar.set_message("contact-sheet.png");
    let sheet_name = "contact-sheet.png".to_string();
    contact_sheet::write(&staging.path().join(&sheet_name), &tiles, columns, title)
        .with_context(|| format!("{}: the contact sheet was not written", out.join(&sheet_name).display()))?;
    names.push(sheet_name);
    if a.lesson.is_some() {
        let html_name = "handout.html".to_string();
        let html = super::handout::html(title.unwrap_or("Lesson"), &pages);
        std::fs::write(staging.path().join(&html_name), html)
            .with_context(|| format!("{}: the handout was not written", out.join(&html_name).display()))?;
        names.push(html_name);
    }
    for name in &names {
        lightlab::files::install(&staging.path().join(name), &out.join(name))?;
    }
    bar.finish_and_clear();
    Ok(names)
}

/// The `--verbose` line of what a handout render wrote into `out`.
fn report_written(names: &[String], out: &Path) {
    let images = names.iter().filter(|n| n.ends_with(".png")).count();
    let others: Vec<&str> = names
        .iter()
        .filter(|n| !n.ends_with(".png"))
        .map(String::as_str)
        .collect();
    eprintln!(
        "lightlab: wrote {images} images (contact-sheet.png among them){} into {}",
        if others.is_empty() {
            String::new()
        } else {
            format!(" and {}", others.join(", "))
        },
        lightlab::text::path(out)
    );
}

/// The output folder, created if missing. Returns whether it was created (so that a failed
/// run can remove it again).
fn output_folder(out: &Path) -> anyhow::Result<bool> {
    if out.is_dir() {
        return Ok(false);
    }
    if out.exists() {
        anyhow::bail!(
            "{}: exists and is not a folder; with several scenes or a lesson, -o names a folder",
            out.display()
        );
    }
    std::fs::create_dir_all(out).with_context(|| format!("{}: cannot create the output folder", out.display()))?;
    Ok(true)
}

/// Several scenes or a lesson: numbered images and a contact sheet, into a folder. Everything
/// is written to a hidden staging folder inside it first and moved into place at the end, so a
/// failure leaves nothing half-done behind.
fn run_handout(a: &RenderArgs) -> anyhow::Result<ExitCode> {
    use lightlab::output::contact_sheet::{self, Layout, TitleRow};

    let (jobs, title, inputs) = jobs(a)?;
    let columns = a.columns.unwrap_or_else(|| contact_sheet::default_columns(jobs.len()));
    let layout = Layout::fit(
        jobs.len(),
        a.size.width,
        a.size.height,
        columns,
        TitleRow::of(title.as_deref()),
    )?;
    let out = a.output.as_path();
    let created = output_folder(out)?;
    // Every file the folder will get is checked before any work starts.
    let mut planned: Vec<String> = jobs.iter().map(|j| format!("{}.png", j.stem)).collect();
    planned.push("contact-sheet.png".into());
    if a.lesson.is_some() {
        planned.push("handout.html".into());
    }
    if let Err(e) = planned
        .iter()
        .try_for_each(|name| super::check_output(&out.join(name), &inputs))
    {
        if created {
            let _ = std::fs::remove_dir(out);
        }
        return Err(e);
    }
    let result = write_handout(a, &jobs, title.as_deref(), &layout, columns, out);
    match result {
        Ok(names) => {
            if a.verbose {
                report_written(&names, out);
            }
            Ok(ExitCode::SUCCESS)
        }
        Err(e) => {
            if created {
                let _ = std::fs::remove_dir(out);
            }
            Err(e)
        }
    }
}
