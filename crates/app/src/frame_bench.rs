//! Frame-time measurement driven by `LIGHTLAB_BENCH_FRAMES` (see [`super::run`], which calls
//! [`configure`] on the app it made): the camera orbits a little every frame so that each frame
//! renders anew, and after N frames the statistics go to stderr and the window closes.
//! `LIGHTLAB_BENCH_LIGHTS=K` replaces the scene's lights with K point lights.
//!
//! To see where a frame goes, `LIGHTLAB_BENCH_VIEWS=screen,world,command` (any of them) shows
//! only those views, `LIGHTLAB_BENCH_INSTRUMENTS=Inspector` (or another tab's title) opens the
//! instruments' dock on that tab, and `LIGHTLAB_BENCH_STILL=1` keeps the camera still (the screen view's
//! image is then not rendered again; egui still draws the whole window every frame).

use std::time::Instant;

use super::instruments::{InstrumentTab, InstrumentsState};
use super::state::{UiState, Views};
use lightlab_model::scene::Camera;

/// The measurement in progress.
pub struct FrameBench {
    frames: usize,
    /// The views to show, when `LIGHTLAB_BENCH_VIEWS` names them.
    views: Option<Views>,
    /// The instruments' tab to open, when `LIGHTLAB_BENCH_INSTRUMENTS` names one by its title.
    instruments: Option<InstrumentTab>,
    /// Whether the camera orbits (`LIGHTLAB_BENCH_STILL` unset).
    orbit: bool,
    times: Vec<f64>,
    last: Option<Instant>,
}

/// The benchmark the `LIGHTLAB_BENCH_*` variables ask for, set up on the explorer's `state`
/// and `instruments`: `LIGHTLAB_BENCH_LIGHTS` replaces the lights (with or without a
/// measurement); with `LIGHTLAB_BENCH_FRAMES`, the views and the instruments' tab it names are
/// shown, and the measurement is returned for the frame loop to step.
pub fn configure(state: &mut UiState, instruments: &mut InstrumentsState) -> Option<FrameBench> {
    if let Some(n) = std::env::var("LIGHTLAB_BENCH_LIGHTS")
        .ok()
        .and_then(|s| s.parse::<usize>().ok())
    {
        state.scene.lights = (0..n.min(lightlab_model::scene::MAX_LIGHTS))
            .map(super::panels::lights::new_light)
            .collect();
    }
    let bench = FrameBench::from_env()?;
    if let Some(views) = bench.views {
        state.views = views;
    }
    if let Some(tab) = bench.instruments {
        instruments.open = true;
        instruments.tab = tab;
    }
    Some(bench)
}

/// What the report names besides the frame times.
pub struct About<'a> {
    /// Lights in the scene.
    pub lights: usize,
    /// The renderer's name.
    pub backend: &'a str,
    /// The last render's CPU time, milliseconds.
    pub render_ms: f64,
}

impl FrameBench {
    /// The measurement `LIGHTLAB_BENCH_FRAMES` asks for, if any.
    pub fn from_env() -> Option<Self> {
        let frames = std::env::var("LIGHTLAB_BENCH_FRAMES").ok()?.parse::<usize>().ok()?;
        let views = std::env::var("LIGHTLAB_BENCH_VIEWS").ok().map(|v| {
            let has = |name: &str| v.split(',').any(|x| x.trim() == name);
            Views {
                screen: has("screen"),
                world: has("world"),
                command: has("command"),
            }
        });
        let instruments = std::env::var("LIGHTLAB_BENCH_INSTRUMENTS").ok().and_then(|t| {
            let tab = InstrumentTab::ALL
                .into_iter()
                .find(|tab| tab.title().eq_ignore_ascii_case(t.trim()));
            if tab.is_none() {
                let titles: Vec<&str> = InstrumentTab::ALL.iter().map(|t| t.title()).collect();
                eprintln!(
                    "lightlab bench: LIGHTLAB_BENCH_INSTRUMENTS names no tab (one of {}): measuring with the instruments closed",
                    titles.join(", ")
                );
            }
            tab
        });
        Some(Self {
            frames,
            views,
            instruments,
            orbit: std::env::var_os("LIGHTLAB_BENCH_STILL").is_none(),
            times: Vec::new(),
            last: None,
        })
    }

    /// Records a frame and orbits `camera`; true when the measurement is done (the report is
    /// printed and the window asked to close).
    pub fn step(&mut self, ctx: &egui::Context, camera: &mut Camera, about: About<'_>) -> bool {
        let now = Instant::now();
        if let Some(last) = self.last {
            self.times.push((now - last).as_secs_f64() * 1e3);
        }
        self.last = Some(now);
        if self.times.len() >= self.frames {
            let mut t = self.times.clone();
            t.sort_by(f64::total_cmp);
            let mean = t.iter().sum::<f64>() / t.len().max(1) as f64;
            let pick = |q: f64| {
                t.get(((t.len() as f64 - 1.0) * q).round() as usize)
                    .copied()
                    .unwrap_or(0.0)
            };
            eprintln!(
                "lightlab bench: {} frames, {} lights, {}{} — frame time mean {:.2} ms, median {:.2} ms, p95 {:.2} ms (render CPU side {:.2} ms)",
                t.len(),
                about.lights,
                about.backend,
                self.instruments
                    .map_or(String::new(), |t| format!(", instruments {}", t.title())),
                mean,
                pick(0.5),
                pick(0.95),
                about.render_ms
            );
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            return true;
        }
        // Orbit a little so that every frame renders the scene anew.
        if self.orbit {
            super::views::screen::orbit(camera, egui::vec2(2.0, 0.0));
        }
        ctx.request_repaint();
        false
    }
}
