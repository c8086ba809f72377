use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use anyhow::{Context, bail};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use lightlab::bench::{self, Config, Measurement};
use lightlab::gpu::Headless;

use super::{Size, parse_size};

/// Measure the speed-for-accuracy trade on scenes: frame time and error against the f64
/// reference for each setting (shading, mesh detail, GPU f32 vs CPU f64, specialised vs
/// all-features pipeline, multisampling, resolution scale), plus scaling with pixels, triangles and lights.
#[derive(Args, Debug)]
pub struct BenchArgs {
    /// Scene files (default: the shipped scenes, `shipped:scenes/*.toml`, the same as assets/scenes in the source tree).
    pub scenes: Vec<PathBuf>,
    /// Image size.
    #[arg(long, default_value = "256x256", value_parser = parse_size)]
    pub size: Size,
    /// Frames timed per setting (after warm-up).
    #[arg(long, default_value_t = 15)]
    pub frames: usize,
    /// Folder for bench.csv, bench.json and one plot PNG per scene.
    #[arg(long, default_value = "bench-out")]
    pub out: PathBuf,
    /// Skip the CPU renderer's timings.
    #[arg(long)]
    pub no_cpu: bool,
    /// MSAA sample counts to try, comma-separated (those the GPU lacks are skipped; 1 alone: none).
    #[arg(long, value_delimiter = ',', default_values_t = [2u32, 4, 8], value_parser = clap::value_parser!(u32).range(1..=64))]
    pub msaa: Vec<u32>,
    /// Skip the scaling measurements (pixels, triangles, lights).
    #[arg(long)]
    pub no_scaling: bool,
    /// Time only each scene's own setting (its shading and mesh, specialised pipeline, 1 sample,
    /// a frame including the readback of the RGB8 image): no reference, no other settings, no
    /// files written.
    #[arg(long)]
    pub own_setting: bool,
    /// With --own-setting: print the timings to stdout as one JSON object,
    /// {"scenes":[{"scene","triangles","size","median_ms","min_ms","first_ms","device_ms"}]}.
    #[arg(long, requires = "own_setting")]
    pub json: bool,
}

/// The shipped scenes (compiled in), sorted by name.
fn default_scenes() -> anyhow::Result<Vec<PathBuf>> {
    let v: Vec<PathBuf> = lightlab::files::shipped::list(&lightlab::files::shipped::path("scenes"))
        .into_iter()
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    if v.is_empty() {
        anyhow::bail!("no scenes given and no shipped scenes; pass scene files");
    }
    Ok(v)
}

pub fn run(a: BenchArgs) -> anyhow::Result<ExitCode> {
    if a.frames == 0 || a.frames > 10_000 {
        bail!("--frames {} is out of range; allowed 1 to 10000", a.frames);
    }
    let paths = if a.scenes.is_empty() {
        default_scenes()?
    } else {
        a.scenes.clone()
    };
    if a.own_setting {
        return run_own_setting(&a, &paths);
    }
    let scenes: Vec<(String, lightlab::scene::Scene)> = paths
        .iter()
        .map(|p| {
            Ok((
                p.file_stem()
                    .map(|s| s.to_string_lossy().into_owned())
                    .unwrap_or_default(),
                lightlab::scene::load(p)?,
            ))
        })
        .collect::<anyhow::Result<_>>()?;
    std::fs::create_dir_all(&a.out).with_context(|| format!("{}: cannot create the output folder", a.out.display()))?;

    let t0 = Instant::now();
    let mut gpu = Headless::new()?;
    let startup_ms = t0.elapsed().as_secs_f64() * 1e3;
    let cfg = Config {
        width: a.size.width,
        height: a.size.height,
        frames: a.frames,
        cpu: !a.no_cpu,
        msaa: a.msaa.clone(),
        ..Config::default()
    };
    let total: usize = scenes
        .iter()
        .map(|(_, s)| bench::settings_for(s, &cfg).len())
        .sum::<usize>()
        + if a.no_scaling { 0 } else { 18 };
    let bar = ProgressBar::new(total as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} {elapsed_precise} {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let mut rows: Vec<Measurement> = Vec::new();
    for (name, scene) in &scenes {
        let r = bench::measure_scene(name, scene, &cfg, Some(&mut gpu), |label| {
            bar.set_message(format!("{name}: {label}"));
            bar.inc(1);
        })?;
        let plot = a.out.join(format!("{name}.png"));
        bench::draw_tradeoff_plot(
            &plot,
            &format!("{name}: error vs frame time ({}x{})", cfg.width, cfg.height),
            &r,
        )
        .map_err(|e| anyhow::anyhow!("{}: cannot draw the plot: {e}", plot.display()))?;
        rows.extend(r);
    }
    let scaling = if a.no_scaling {
        Vec::new()
    } else {
        bench::measure_scaling(&mut gpu, a.frames, |label| {
            bar.set_message(format!("scaling: {label}"));
            bar.inc(1);
        })?
    };
    bar.finish_and_clear();

    print_table(&gpu, &cfg, startup_ms, &rows, &scaling)?;
    write_csv(&a.out.join("bench.csv"), &rows)?;
    let json = serde_json::json!({
        "adapter": gpu.adapter_description(),
        "device_startup_ms": startup_ms,
        "rows": rows,
        "scaling": scaling,
    });
    std::fs::write(a.out.join("bench.json"), serde_json::to_string_pretty(&json)?)
        .context("cannot write bench.json")?;
    outln!(
        "\nwrote {}/bench.csv, bench.json and one plot per scene",
        a.out.display()
    )?;
    Ok(ExitCode::SUCCESS)
}

/// The table of every setting measured, and the scaling fits, on standard output.
fn print_table(
    gpu: &Headless,
    cfg: &Config,
    startup_ms: f64,
    rows: &[Measurement],
    scaling: &[bench::Scaling],
) -> anyhow::Result<()> {
    outln!("adapter: {}", gpu.adapter_description())?;
    let missing: Vec<String> = cfg
        .msaa
        .iter()
        .filter(|n| **n > 1 && !gpu.renderer.sample_counts().contains(n))
        .map(|n| n.to_string())
        .collect();
    outln!(
        "multisampling: this GPU offers {:?} samples per pixel{}",
        gpu.renderer.sample_counts(),
        if missing.is_empty() {
            String::new()
        } else {
            format!("; skipped {}", missing.join(", "))
        }
    )?;
    outln!(
        "device start-up: {startup_ms:.1} ms; image {}x{}; {} frames per setting\n",
        cfg.width,
        cfg.height,
        cfg.frames
    )?;
    outln!(
        "error columns: max / rmse / FLIP against the f64 reference; f64>2: share of pixels more than 2 steps from the CPU f64 render of the same setting (precision alone)"
    )?;
    outln!(
        "{:<22} {:<34} {:>9} {:>10} {:>10} {:>5} {:>8} {:>9} {:>7} {:>6}",
        "scene",
        "setting",
        "triangles",
        "first ms",
        "median ms",
        "max",
        "rmse",
        "FLIP",
        "f64>2",
        "pareto"
    )?;
    for r in rows {
        outln!(
            "{:<22} {:<34} {:>9} {:>10.2} {:>10.3} {:>5} {:>8.3} {:>9.5} {:>7} {:>6}",
            r.scene,
            r.label,
            r.triangles,
            r.first_frame_ms,
            r.median_ms,
            r.max_diff,
            r.rmse,
            r.flip_mean,
            r.f64_share_over_2
                .map(|v| format!("{:.2}%", 100.0 * v))
                .unwrap_or_else(|| "-".into()),
            if r.pareto { "*" } else { "" }
        )?;
    }
    for s in scaling {
        outln!(
            "\nscaling with {}: {:.6} ms per unit (+{:.3} ms), R² {:.3}; points {:?}",
            s.quantity,
            s.fit.slope,
            s.fit.intercept,
            s.fit.r2,
            s.points
                .iter()
                .map(|(x, y)| (*x, (y * 1000.0).round() / 1000.0))
                .collect::<Vec<_>>()
        )?;
    }
    Ok(())
}

/// `bench.csv`: one row per setting measured.
fn write_csv(path: &std::path::Path, rows: &[Measurement]) -> anyhow::Result<()> {
    let mut w = csv::Writer::from_path(path).context("cannot write bench.csv")?;
    w.write_record([
        "scene",
        "setting",
        "knob",
        "backend",
        "shading",
        "detail",
        "specialised",
        "samples",
        "scale",
        "triangles",
        "width",
        "height",
        "first_frame_ms",
        "median_ms",
        "max_diff",
        "rmse",
        "flip_mean",
        "share_over_4",
        "f64_share_over_2",
        "f64_max_diff",
        "pareto",
    ])?;
    for r in rows {
        let s = &r.setting;
        w.write_record([
            r.scene.clone(),
            r.label.clone(),
            s.knob.to_string(),
            format!("{:?}", s.backend).to_lowercase(),
            s.shading.name().to_string(),
            s.detail.map(|d| d.to_string()).unwrap_or_default(),
            s.specialised.to_string(),
            s.samples.to_string(),
            s.scale.to_string(),
            r.triangles.to_string(),
            r.width.to_string(),
            r.height.to_string(),
            format!("{:.4}", r.first_frame_ms),
            format!("{:.4}", r.median_ms),
            r.max_diff.to_string(),
            format!("{:.5}", r.rmse),
            format!("{:.6}", r.flip_mean),
            format!("{:.6}", r.share_over_4),
            r.f64_share_over_2.map(|v| format!("{v:.6}")).unwrap_or_default(),
            r.f64_max_diff.map(|v| v.to_string()).unwrap_or_default(),
            r.pareto.to_string(),
        ])?;
    }
    w.flush()?;
    Ok(())
}

/// What `--own-setting --json` prints.
#[derive(serde::Serialize)]
struct OwnReport {
    scenes: Vec<OwnRow>,
}

/// One scene's row of `--own-setting --json`, fields in the documented order.
#[derive(serde::Serialize)]
struct OwnRow {
    /// The scene's file name.
    scene: String,
    triangles: usize,
    /// `WxH`.
    size: String,
    median_ms: f64,
    min_ms: f64,
    /// The first frame (pipeline build and mesh upload included).
    first_ms: f64,
    /// Creating the device and the renderer, once per run (the same in every row).
    device_ms: f64,
}

/// `--own-setting`: every scene is loaded (all problems reported) before the device starts;
/// then each scene's own setting is timed.
fn run_own_setting(a: &BenchArgs, paths: &[PathBuf]) -> anyhow::Result<ExitCode> {
    let scenes: Vec<(String, lightlab::scene::Scene)> = paths
        .iter()
        .map(|p| {
            let name = p
                .file_name()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default();
            Ok((name, lightlab::scene::load(p)?))
        })
        .collect::<anyhow::Result<_>>()?;
    let t0 = Instant::now();
    let mut gpu = Headless::new()?;
    let device_ms = t0.elapsed().as_secs_f64() * 1e3;
    let (w, h) = (a.size.width, a.size.height);
    let mut rows = Vec::with_capacity(scenes.len());
    for (name, scene) in &scenes {
        let t = bench::time_scene_setting(&mut gpu, scene, w, h, a.frames)
            .with_context(|| format!("{name}: the benchmark failed"))?;
        rows.push(OwnRow {
            scene: name.clone(),
            triangles: t.triangles,
            size: format!("{w}x{h}"),
            median_ms: t.median_ms,
            min_ms: t.min_ms,
            first_ms: t.first_ms,
            device_ms,
        });
        if !a.json {
            outln!(
                "{name}: {} triangles, {w}x{h}: median {:.3} ms, min {:.3} ms, first {:.2} ms",
                t.triangles,
                t.median_ms,
                t.min_ms,
                t.first_ms
            )?;
        }
    }
    if a.json {
        outln!("{}", serde_json::to_string(&OwnReport { scenes: rows })?)?;
    } else {
        outln!(
            "adapter: {}; device start-up {device_ms:.1} ms; {} timed frames after {} untimed",
            gpu.adapter_description(),
            a.frames,
            bench::SCENE_SETTING_WARMUP + 1
        )?;
    }
    Ok(ExitCode::SUCCESS)
}
