//! The instruments' preview while the scene moves and their f64 image at rest
//! (`lightlab::app::instruments::render_cache`):
//! * on every shipped scene a preview is the f64 reference at its own sample points, bit for
//!   bit, every term; its nearest-pixel upsampling against the f64 image is reported per term,
//!   and the bound the help states (over-range share within 1 percentage point, brightest
//!   value within 5 %) holds;
//! * after the refine, the figures are the f64 image's;
//! * the label says `preview ¼ res` while the scene moves and `f64` at rest, and an idle
//!   explorer refines without further input (egui is asked for the frame).

use std::path::Path;
use std::time::Duration;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use lightlab::app::instruments::render_cache::{Grid, PREVIEW_STEP, Quality, REST_SECONDS, RenderCache, preview_size};
use lightlab::app::instruments::{self, Inputs, InstrumentTab, Instruments, over_range};
use lightlab::cpu::{Image, RenderOptions, render};
use lightlab::mesh::{self, Mesh};
use lightlab::output::Encoding;
use lightlab::readout::NumberFormat;
use lightlab::scene::Scene;
use lightlab::shading::Term;

fn shipped_scenes() -> Vec<(String, Scene)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes");
    let mut out: Vec<(String, Scene)> = std::fs::read_dir(&dir)
        .expect("assets/scenes")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .map(|p| {
            let name = p.file_stem().unwrap_or_default().to_string_lossy().into_owned();
            let s = lightlab::scene::load(&p).unwrap_or_else(|e| panic!("{name}: {e}"));
            (name, s)
        })
        .collect();
    out.sort_by(|a, b| a.0.cmp(&b.0));
    assert!(out.len() >= 6, "the shipped scenes: {}", out.len());
    out
}

fn grid(scene: &Scene, size: [u32; 2]) -> Grid {
    Grid {
        scene: scene.clone(),
        all_lights: scene.clone(),
        size,
    }
}

/// `scene` a little turned (the camera's eye moved by `k` hundredths along x).
fn turned(scene: &Scene, k: f64) -> Scene {
    let mut s = scene.clone();
    s.camera.eye.x += 0.01 * k;
    s
}

/// A render cache that has seen `scene` handed over as the last of three frames 1/60 s apart
/// (the camera turning), so that it holds previews.
fn moving_cache(scene: &Scene, size: [u32; 2]) -> RenderCache {
    let mut c = RenderCache::default();
    c.set_grid_at(grid(&turned(scene, 2.0), size), 0.0);
    c.set_grid_at(grid(&turned(scene, 1.0), size), 1.0 / 60.0);
    c.set_grid_at(grid(scene, size), 2.0 / 60.0);
    assert_eq!(c.quality(), Quality::Preview);
    c
}

fn render_term(scene: &Scene, mesh: &Mesh, size: [u32; 2], term: Term) -> Image {
    render(
        scene,
        mesh,
        &RenderOptions {
            width: size[0],
            height: size[1],
            term,
        },
    )
}

fn same_bits(a: &Image, b: &Image) -> bool {
    let bits = |v: &lightlab::shading::Rgb| v.to_array().map(f64::to_bits);
    a.width == b.width
        && a.height == b.height
        && a.covered == b.covered
        && a.unclamped.iter().map(bits).eq(b.unclamped.iter().map(bits))
        && a.color.iter().map(bits).eq(b.color.iter().map(bits))
}

/// The over-range share of `img`, percent of its covered pixels.
fn share(img: &Image) -> f64 {
    let s = over_range::stats(img);
    100.0 * s.over as f64 / s.covered.max(1) as f64
}

#[test]
fn the_preview_is_the_f64_reference_at_its_own_samples_and_keeps_the_stated_bound_on_every_shipped_scene() {
    for size in [[400, 300], [333, 211]] {
        for (name, scene) in shipped_scenes() {
            let mesh = mesh::build(&scene.object).expect("mesh");
            let mut cache = moving_cache(&scene, size);
            let small = preview_size(size);
            assert_eq!(cache.image_size(), Some(small));
            cache.strip_all(&mesh, &scene);
            for term in Term::ALL {
                let preview = cache.shown(&mesh, term).expect("a preview").clone();
                let reference = render_term(&scene, &mesh, small, term);
                assert!(
                    same_bits(&preview, &reference),
                    "{name} {size:?} {term:?}: the preview is not the f64 reference at its own samples"
                );
                // The preview shown on the screen view's grid (each pixel the nearest preview
                // pixel) against the f64 image there.
                let full = render_term(&scene, &mesh, size, term);
                let (mut max, mut sum, mut n, mut edge) = (0.0f64, 0.0, 0usize, 0usize);
                for y in 0..size[1] {
                    for x in 0..size[0] {
                        let i = (y * size[0] + x) as usize;
                        let j = ((y / PREVIEW_STEP) * small[0] + x / PREVIEW_STEP) as usize;
                        if full.covered[i] != preview.covered[j] {
                            edge += 1;
                        } else if full.covered[i] {
                            let d = (full.unclamped[i] - preview.unclamped[j]).abs().max_element();
                            max = max.max(d);
                            sum += d;
                            n += 1;
                        }
                    }
                }
                println!(
                    "{name} {}x{} {term:?}: upsampled preview vs f64, |Δ| max {max:.4} mean {:.5} over {n} pixels; coverage differs at {edge}",
                    size[0],
                    size[1],
                    sum / n.max(1) as f64
                );
                if term == Term::Full {
                    let (a, b) = (share(&full), share(&preview));
                    let (ma, mb) = (
                        over_range::stats(&full).max.max_element(),
                        over_range::stats(&preview).max.max_element(),
                    );
                    println!(
                        "{name} {}x{}: over-range share f64 {a:.2} % preview {b:.2} %; brightest f64 {ma:.4} preview {mb:.4}",
                        size[0], size[1]
                    );
                    assert!((a - b).abs() <= 1.0, "{name} {size:?}: over-range share {a} % vs {b} %");
                    assert!(
                        (ma - mb).abs() <= 0.05 * ma.max(1e-12),
                        "{name} {size:?}: brightest {ma} vs {mb}"
                    );
                }
            }
        }
    }
}

#[test]
fn after_the_refine_the_figures_are_the_f64_images() {
    let size = [400, 300];
    for (name, scene) in shipped_scenes() {
        let mesh = mesh::build(&scene.object).expect("mesh");
        let mut cache = moving_cache(&scene, size);
        let preview = cache.stats(&mesh).expect("stats");
        // The next frame hands the same grid over.
        cache.set_grid_at(grid(&scene, size), 3.0 / 60.0);
        assert!(cache.settle(3.0 / 60.0 + REST_SECONDS / 2.0).is_some());
        assert_eq!(cache.settle(2.0 / 60.0 + 2.0 * REST_SECONDS), None, "{name}: refined");
        assert_eq!(cache.quality(), Quality::Full);
        let full = render_term(&scene, &mesh, size, Term::Full);
        let stats = cache.stats(&mesh).expect("stats");
        assert_eq!(stats, over_range::stats(&full), "{name}");
        assert_ne!(
            stats.covered, preview.covered,
            "{name}: the preview's figures were another image's"
        );
        assert!(
            same_bits(cache.shown(&mesh, Term::Full).expect("image"), &full),
            "{name}"
        );
    }
}

// ---- The label, and the refine in the explorer -------------------------------------------

struct Bench {
    inst: Instruments,
    scene: Scene,
    mesh: Mesh,
    term: Term,
    /// Change the scene every frame (as an orbit or a dragged value does).
    moving: bool,
    frame: u32,
}

fn bench_harness(scene: Scene, tab: InstrumentTab, pin: bool) -> Harness<'static, Bench> {
    let mesh = mesh::build(&scene.object).expect("mesh");
    let mut inst = Instruments::default();
    inst.state.open = true;
    inst.state.tab = tab;
    if pin {
        inst.state.inspector.pin = lightlab::readout::pick(&scene, &mesh, 400, 300, 170, 130);
        assert!(inst.state.inspector.pin.is_some(), "a pin on the object");
    }
    let b = Bench {
        inst,
        scene,
        mesh,
        term: Term::Full,
        moving: false,
        frame: 0,
    };
    let mut h = Harness::builder()
        .with_size(egui::vec2(1100.0, 700.0))
        .wgpu()
        .with_context_setup(instruments::apply_theme)
        .build_ui_state(
            |ui, b: &mut Bench| {
                if b.moving {
                    // A value dragged: the diffuse colour changes a little every frame.
                    b.frame += 1;
                    b.scene.material.diffuse.x = 0.3 + 0.01 * (b.frame % 20) as f64;
                }
                let now = ui.input(|i| i.time);
                b.inst.set_grid_at(grid(&b.scene, [400, 300]), now);
                let inputs = Inputs {
                    scene: &b.scene,
                    mesh: Some(&b.mesh),
                    encoding: Encoding::Linear,
                };
                b.inst.ui(ui, inputs, &mut b.term, false);
            },
            b,
        );
    h.input_mut().time = Some(0.0);
    h
}

/// One frame 1/60 s after the last one.
fn frame<S>(h: &mut Harness<'_, S>, t: &mut f64) {
    *t += 1.0 / 60.0;
    h.input_mut().time = Some(*t);
    h.step();
}

/// How long egui was asked to wait before the next frame (`Duration::MAX`: no frame asked for).
fn repaint_delay<S>(h: &Harness<'_, S>) -> Duration {
    h.output()
        .viewport_output
        .get(&egui::ViewportId::ROOT)
        .map_or(Duration::MAX, |v| v.repaint_delay)
}

/// Runs `h` as an event loop does with no input: a frame only when egui asks for one, at the
/// time it asks for it; returns when it asks for none (or after `max` frames) with the frames
/// run.
fn idle<S>(h: &mut Harness<'_, S>, t: &mut f64, max: usize) -> usize {
    for n in 0..max {
        let delay = repaint_delay(h);
        if delay == Duration::MAX {
            return n;
        }
        *t += delay.as_secs_f64().max(1.0 / 60.0);
        h.input_mut().time = Some(*t);
        h.step();
    }
    max
}

fn scene(name: &str) -> Scene {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/scenes")
        .join(format!("{name}.toml"));
    lightlab::scene::load(&p).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// A tab's images say "preview" (and not "f64") while a value moves, and "f64" (and not
/// "preview") within a few idle frames once it rests.
fn says_preview_while_moving_and_f64_at_rest(tab: InstrumentTab) {
    let mut h = bench_harness(scene("three-lights"), tab, false);
    let mut t = 0.0;
    h.run();
    h.get_by_label(Quality::Full.label());
    assert!(h.query_by_label(Quality::Preview.label()).is_none());
    h.state_mut().moving = true;
    for _ in 0..4 {
        frame(&mut h, &mut t);
    }
    assert_eq!(h.state().inst.quality(), Quality::Preview);
    h.get_by_label(Quality::Preview.label());
    assert!(
        h.query_by_label(Quality::Full.label()).is_none(),
        "{tab:?}: f64 still shown while moving"
    );
    h.state_mut().moving = false;
    let frames = idle(&mut h, &mut t, 20);
    assert!(frames <= 6, "{tab:?}: the refine took {frames} frames");
    assert_eq!(h.state().inst.quality(), Quality::Full);
    h.get_by_label(Quality::Full.label());
    assert!(
        h.query_by_label(Quality::Preview.label()).is_none(),
        "{tab:?}: still a preview at rest"
    );
}

#[test]
fn the_term_strip_says_preview_while_a_value_moves_and_f64_once_it_rests() {
    says_preview_while_moving_and_f64_at_rest(InstrumentTab::Terms);
}

#[test]
fn the_factor_map_says_preview_while_a_value_moves_and_f64_once_it_rests() {
    says_preview_while_moving_and_f64_at_rest(InstrumentTab::Factors);
}

#[test]
fn the_inspector_shows_the_f64_digits_once_the_scene_rests() {
    let s = scene("three-lights");
    let mut h = bench_harness(s, InstrumentTab::Inspector, true);
    let mut t = 0.0;
    h.run();
    h.state_mut().moving = true;
    for _ in 0..4 {
        frame(&mut h, &mut t);
    }
    h.get_by_label(Quality::Preview.label());
    h.state_mut().moving = false;
    idle(&mut h, &mut t, 20);
    assert_eq!(h.state().inst.quality(), Quality::Full);
    h.get_by_label(Quality::Full.label());
    // The numbers read from the image are the f64 image's: the brightest value and the value
    // at the pinned pixel.
    let (scene, mesh) = (h.state().scene.clone(), h.state().mesh.clone());
    let pin = h.state().inst.state.inspector.pin.expect("pinned");
    let full = render_term(&scene, &mesh, [400, 300], Term::Full);
    let f = NumberFormat::default();
    let max = over_range::stats(&full).max.max_element();
    let [x, y] = pin.pixel;
    let at = full.unclamped[(y * 400 + x) as usize].max_element();
    h.get_by_label(&format!("screen view 400×300 px · brightest I = {}", f.num(max)));
    h.get_by_label(&format!("screen pixel max I = {}", f.num(at)));
}

#[test]
fn an_idle_explorer_refines_the_over_range_preview_without_further_input() {
    let mut h = crate::common::screen_and_instruments(InstrumentTab::OverRange);
    let mut t = 0.0;
    h.input_mut().time = Some(t);
    h.run();
    assert_eq!(h.state().instruments.quality(), Quality::Full);
    // Orbit the camera, a frame every 1/60 s.
    for _ in 0..4 {
        lightlab::app::views::screen::orbit(&mut h.state_mut().state.scene.camera, egui::vec2(2.0, 0.0));
        frame(&mut h, &mut t);
    }
    assert_eq!(h.state().instruments.quality(), Quality::Preview);
    h.get_by_label(Quality::Preview.label());
    // No input from here on: only the frames egui was asked for.
    let frames = idle(&mut h, &mut t, 20);
    assert_eq!(
        h.state().instruments.quality(),
        Quality::Full,
        "no frame refined the preview ({frames} frames asked for)"
    );
    h.get_by_label(Quality::Full.label());
    assert!(frames <= 6, "kept repainting: {frames} frames");
}

/// The Compare tab's figures line: whether it gives a FLIP mean (digits) or says "at rest".
fn compare_flip<S>(h: &Harness<'_, S>) -> String {
    use egui_kittest::kittest::NodeT;
    let node = h.get(egui_kittest::kittest::by().label_contains("FLIP mean"));
    let a = node.accesskit_node();
    let text = a.value().or(a.label()).unwrap_or_default();
    text.rsplit("FLIP mean ").next().unwrap_or_default().to_string()
}

#[test]
fn the_compare_tab_runs_flip_at_rest_and_while_moving_only_with_the_difference_image_shown() {
    let mut h = crate::common::screen_and_instruments(InstrumentTab::Compare);
    let mut t = 0.0;
    h.input_mut().time = Some(t);
    h.run();
    let digits = |s: &str| s.parse::<f64>().is_ok();
    assert!(digits(&compare_flip(&h)), "at rest: {:?}", compare_flip(&h));
    let orbit = |h: &mut Harness<'_, lightlab::app::App>, t: &mut f64| {
        for _ in 0..4 {
            lightlab::app::views::screen::orbit(&mut h.state_mut().state.scene.camera, egui::vec2(2.0, 0.0));
            frame(h, t);
        }
    };
    orbit(&mut h, &mut t);
    assert_eq!(h.state().instruments.quality(), Quality::Preview);
    assert_eq!(compare_flip(&h), "at rest", "moving with the difference image hidden");
    h.state_mut().instruments.state.compare.show_diff = true;
    orbit(&mut h, &mut t);
    assert_eq!(h.state().instruments.quality(), Quality::Preview);
    assert!(
        digits(&compare_flip(&h)),
        "moving with the difference image shown: {:?}",
        compare_flip(&h)
    );
    h.state_mut().instruments.state.compare.show_diff = false;
    orbit(&mut h, &mut t);
    assert_eq!(compare_flip(&h), "at rest");
    idle(&mut h, &mut t, 20);
    assert_eq!(h.state().instruments.quality(), Quality::Full);
    assert!(digits(&compare_flip(&h)), "refined: {:?}", compare_flip(&h));
}
