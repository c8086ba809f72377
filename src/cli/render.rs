use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use anyhow::Context;
use clap::Args;
use lightlab::cpu::{RenderOptions, render};
use lightlab::output::{Encoding, write_png_rgb8};
use lightlab::shading::{Rgb, Term};

use super::{Backend, Size, parse_size};

#[derive(Args, Debug)]
pub struct RenderArgs {
    /// Scene file (TOML).
    pub scene: PathBuf,
    /// Output PNG file.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Image size, WIDTHxHEIGHT.
    #[arg(long, default_value = "512x512", value_parser = parse_size)]
    pub size: Size,
    /// Renderer.
    #[arg(long, value_enum, default_value_t = Backend::Gpu)]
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
        return Err(format!("`{s}` is not R,G,B (three numbers from 0 to 1, for example 0.1,0.1,0.1)"));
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

pub fn run(a: RenderArgs) -> anyhow::Result<ExitCode> {
    let t0 = Instant::now();
    let scene = lightlab::scene::load(&a.scene)?;
    let mesh = lightlab::mesh::build(&scene.object)?;
    let t_load = t0.elapsed();
    let opts = RenderOptions { width: a.size.width, height: a.size.height, term: a.term.into() };
    let encoding = if a.srgb { Encoding::Srgb } else { Encoding::Linear };
    let background = a.background.unwrap_or(scene.background);
    let t1 = Instant::now();
    let mut adapter = String::new();
    let rgb = match a.backend {
        Backend::Cpu => render(&scene, &mesh, &opts).to_rgb8(background, encoding),
        Backend::Gpu => {
            let mut gpu = lightlab::gpu::Headless::new()?;
            adapter = format!(" on {}", gpu.adapter_description());
            let mut scene = scene.clone();
            scene.background = background;
            let draw = lightlab::gpu::DrawOptions { term: opts.term, encoding, specialised: true };
            gpu.render(&scene, &mesh, opts.width, opts.height, &draw, false)?.0
        }
    };
    let t_render = t1.elapsed();
    write_png_rgb8(&a.output, opts.width, opts.height, &rgb).with_context(|| "the image was not written")?;
    if a.verbose {
        eprintln!(
            "lightlab: {} triangles, load {:.1} ms, render ({:?}{adapter}) {:.1} ms, {}x{}",
            mesh.triangle_count(),
            t_load.as_secs_f64() * 1e3,
            a.backend,
            t_render.as_secs_f64() * 1e3,
            opts.width,
            opts.height
        );
    }
    Ok(ExitCode::SUCCESS)
}
