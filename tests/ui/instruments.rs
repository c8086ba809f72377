//! The explorer's teaching instruments (`lightlab::app::instruments`):
//! * the pixel inspector's formatted numbers equal `lightlab eval`'s JSON at the same point
//!   (the binary is run), and its pick equals the CPU rasterizer's fragment;
//! * the term images add up to the full image before clamping: f64 CPU renderer within
//!   1e-12, GPU unclamped Rgba32Float target within 1e-5 (both relative to max(1, |full|));
//! * each plot's curve is the shading core's function at every sample;
//! * egui_kittest snapshots of each instrument (`tests/snapshots/ui/instruments/`), and a
//!   click in the explorer's screen view pins a point.

use crate::common;

use std::path::Path;
use std::process::Command;

use egui_kittest::Harness;
use lightlab::app::instruments::{self, Inputs, InstrumentTab, Pin, plots, terms};
use lightlab::app::{App, UiState};
use lightlab::mesh::{self, Mesh};
use lightlab::output::Encoding;
use lightlab::readout::{self, NumberFormat};
use lightlab::scene::{Scene, Shading};
use lightlab::shading::{Model, Term, radial_attenuation, specular_lobe, spot_factor, versine_deg};
use serde_json::Value;

fn scene(name: &str) -> Scene {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/scenes")
        .join(format!("{name}.toml"));
    lightlab::scene::load(&p).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn mesh_of(s: &Scene) -> Mesh {
    mesh::build(&s.object).expect("mesh")
}

/// Pins on a grid of pixels of a `size`² image (those that hit the object).
fn pins(s: &Scene, m: &Mesh, size: u32, grid: u32) -> Vec<Pin> {
    let mut out = Vec::new();
    for j in 1..grid {
        for i in 1..grid {
            if let Some(p) = readout::pick(s, m, size, size, size * i / grid, size * j / grid) {
                out.push(p);
            }
        }
    }
    out
}

/// Runs `lightlab eval` on `s` (written to a temporary TOML) at the pins' points.
fn cli_eval(s: &Scene, pins: &[Pin]) -> Vec<Value> {
    let dir = tempfile::tempdir().expect("tempdir");
    let scene_path = dir.path().join("scene.toml");
    std::fs::write(&scene_path, lightlab::scene::to_toml(s, Some(dir.path()))).expect("write scene");
    let points: Vec<Value> = pins
        .iter()
        .map(|p| serde_json::json!({"position": p.position.to_array(), "normal": p.normal.to_array()}))
        .collect();
    let points_path = dir.path().join("points.json");
    std::fs::write(&points_path, serde_json::to_string(&points).expect("json")).expect("write points");
    let out = Command::new(env!("CARGO_BIN_EXE_lightlab"))
        .arg("eval")
        .arg(&scene_path)
        .arg(&points_path)
        .output()
        .expect("run lightlab eval");
    assert!(
        out.status.success(),
        "lightlab eval failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).expect("eval prints JSON");
    v["samples"].as_array().expect("samples").clone()
}

#[test]
fn inspector_numbers_equal_lightlab_eval() {
    let mut checked = 0;
    for name in [
        "lecture-point-light",
        "spotlight-attenuation",
        "three-lights",
        "nate-lightmaterial",
    ] {
        let s = scene(name);
        let m = mesh_of(&s);
        let pins = pins(&s, &m, 240, 6);
        assert!(pins.len() >= 5, "{name}: only {} pins hit the object", pins.len());
        let samples = cli_eval(&s, &pins);
        assert_eq!(samples.len(), pins.len());
        for (pin, sample) in pins.iter().zip(&samples) {
            // The CLI takes the facing from the geometry; the inspector from the triangle.
            let cli_front = sample["facing"] == "front";
            if cli_front != pin.front {
                continue;
            }
            let r = readout::readout(&s, pin, NumberFormat::default());
            assert!(r.rows.len() > 20, "{name}: {} rows", r.rows.len());
            for row in &r.rows {
                let v = sample
                    .pointer(&row.pointer)
                    .and_then(Value::as_f64)
                    .unwrap_or_else(|| panic!("{name}: eval has no {} ({})", row.pointer, row.label));
                assert_eq!(
                    row.value,
                    NumberFormat::default().num(v),
                    "{name} pixel {:?}: {} ({})",
                    pin.pixel,
                    row.label,
                    row.pointer
                );
                checked += 1;
            }
            // The equation ends with the total the CLI prints.
            for (c, eq) in r.equations.iter().enumerate() {
                let total = sample["unclamped"][c].as_f64().expect("unclamped");
                let last = eq.lines().last().expect("equation");
                assert!(
                    last.contains(&format!("= {}", NumberFormat::default().num(total))),
                    "{name}: {eq}"
                );
            }
        }
    }
    assert!(checked > 1000, "only {checked} numbers checked");
}

#[test]
fn pick_equals_the_rasterizer() {
    for (name, size) in [
        ("lecture-point-light", 64u32),
        ("spotlight-attenuation", 48),
        ("knot-model", 48),
    ] {
        let s = scene(name);
        let m = mesh_of(&s);
        let cov = lightlab::cpu::rasterize(&s, &m, size, size);
        let (mut both, mut disagree) = (0, 0);
        for y in 0..size {
            for x in 0..size {
                let f = cov.fragments[(y * size + x) as usize];
                let p = readout::pick(&s, &m, size, size, x, y);
                match (f, p) {
                    (Some(f), Some(p)) => {
                        let tri = &m.indices[3 * f.triangle as usize..3 * f.triangle as usize + 3];
                        let [a, b, c] = [tri[0] as usize, tri[1] as usize, tri[2] as usize];
                        let pos = m.positions[a] * f.bary.x + m.positions[b] * f.bary.y + m.positions[c] * f.bary.z;
                        let nor = m.normals[a] * f.bary.x + m.normals[b] * f.bary.y + m.normals[c] * f.bary.z;
                        assert!(
                            (pos - p.position).length() < 1e-9,
                            "{name} ({x},{y}): {pos} vs {}",
                            p.position
                        );
                        // Adjacent triangles share smooth normals; the knot's may crease at an edge.
                        if (nor - p.normal).length() > 1e-9 {
                            disagree += 1;
                        }
                        assert_eq!(
                            p.front,
                            f.facing == lightlab::shading::Facing::Front,
                            "{name} ({x},{y})"
                        );
                        both += 1;
                    }
                    (None, None) => {}
                    _ => disagree += 1, // a pixel centre exactly on the silhouette
                }
            }
        }
        assert!(both > 100, "{name}: {both}");
        assert!(disagree * 200 <= both, "{name}: {disagree} of {both} pixels disagree");
    }
}

fn sum_check_scenes() -> Vec<(String, Scene)> {
    let mut v: Vec<(String, Scene)> = [
        "lecture-point-light",
        "spotlight-attenuation",
        "three-lights",
        "nate-lightmaterial",
        "gouraud-coarse",
    ]
    .iter()
    .map(|n| (n.to_string(), scene(n)))
    .collect();
    // Emission, per-vertex shading and OpenGL per-light ambient in one scene.
    let mut s = scene("three-lights");
    s.material.emission = lightlab::shading::Rgb::new(0.1, 0.05, 0.0);
    s.shading = Shading::Vertex;
    s.set_model(Model::OpenGl);
    for l in &mut s.lights {
        l.ambient = lightlab::shading::Rgb::splat(0.1);
    }
    v.push(("three-lights, opengl, vertex, emission".into(), s));
    v
}

#[test]
fn term_images_sum_to_the_full_image_cpu() {
    // f64: emission + ambient + diffuse + specular == full within 1e-12·max(1, |full|).
    for (name, s) in sum_check_scenes() {
        let m = mesh_of(&s);
        let imgs = terms::render_terms(&s, &m, 96, 96);
        let idx = |t: Term| t.index() as usize;
        let full = &imgs[idx(Term::Full)];
        let mut over = 0;
        for i in 0..full.unclamped.len() {
            assert_eq!(full.covered[i], imgs[idx(Term::Diffuse)].covered[i]);
            let sum = imgs[idx(Term::Emission)].unclamped[i]
                + imgs[idx(Term::Ambient)].unclamped[i]
                + imgs[idx(Term::Diffuse)].unclamped[i]
                + imgs[idx(Term::Specular)].unclamped[i];
            let f = full.unclamped[i];
            let tol = 1e-12 * f.max_element().max(1.0);
            assert!((sum - f).abs().max_element() <= tol, "{name} pixel {i}: {sum} vs {f}");
            if f.max_element() > 1.0 {
                over += 1;
            }
        }
        let _ = over;
    }
}

#[test]
fn term_images_sum_to_the_full_image_gpu() {
    // On the GPU's unclamped target, with the values read from the uniforms (the explorer's
    // pipelines, which the instruments read): within 1e-5·max(1, |full|) in f32 (Vulkan,
    // Metal, DX12); OpenGL ES devices that only render to Rgba16Float store each term rounded
    // to 11 bits, so four terms and the full value may differ by 5 half-ulps:
    // 3e-3·max(1, |full|).
    // With the values baked in as constants (the headless default) each term's pipeline is
    // compiled, and its constants folded, on its own, so the terms agree with the full image
    // only as a baked pipeline agrees with a uniform-fed one (tests/gpu/baked.rs): 1e-4
    // relative, the specular power multiplying the cosine's rounding by the exponent.
    let mut gpu = lightlab::gpu::Headless::new().expect("a wgpu adapter (install mesa-vulkan-drivers)");
    let rel: f32 = match gpu.renderer.unclamped_format() {
        wgpu::TextureFormat::Rgba32Float => 1e-5,
        wgpu::TextureFormat::Rgba16Float => 3e-3,
        other => panic!("this check needs a float unclamped target, the device gave {other:?}"),
    };
    for (bake, rel) in [(false, rel), (true, rel.max(1e-4))] {
        gpu.renderer.set_bake_values(if bake {
            lightlab::gpu::BakeValues::Always
        } else {
            lightlab::gpu::BakeValues::Never
        });
        for (name, s) in sum_check_scenes() {
            let m = mesh_of(&s);
            let mut images = Vec::new();
            for t in Term::ALL {
                let opts = lightlab::gpu::DrawOptions {
                    term: t,
                    ..Default::default()
                };
                let img = gpu
                    .render_image(&s, &m, 96, 96, &opts, lightlab::gpu::UnclampedTarget::Drawn)
                    .unwrap_or_else(|e| panic!("{name}: {e}"));
                images.push(img.unclamped.expect("unclamped"));
            }
            let [full, em, am, di, sp] = [0, 1, 2, 3, 4].map(|k| &images[k]);
            for i in 0..full.len() {
                for c in 0..3 {
                    let sum = em[i][c] + am[i][c] + di[i][c] + sp[i][c];
                    let tol = rel * full[i][c].abs().max(1.0);
                    assert!(
                        (sum - full[i][c]).abs() <= tol,
                        "{name} (baked {bake}) pixel {i} channel {c}: {sum} vs {}",
                        full[i][c]
                    );
                }
            }
        }
    }
}

#[test]
fn plot_curves_are_the_core_functions() {
    for a in [[1.0, 0.0, 0.0], [1.0, 0.35, 0.44], [0.0, 0.0, 1.0], [0.2, 1.5, 0.0]] {
        let c = plots::radial_curve(a, 12.0, plots::SAMPLES);
        assert_eq!(c.len(), plots::SAMPLES);
        assert_eq!(c[0][0], 0.0);
        assert_eq!(c[c.len() - 1][0], 12.0);
        for [d, y] in c {
            assert_eq!(y, radial_attenuation(a, d), "a = {a:?}, d = {d}");
        }
    }
    for model in [Model::Textbook, Model::OpenGl] {
        for (cutoff, e) in [(35.0, 6.0), (90.0, 0.0), (12.5, 128.0), (180.0, 2.0)] {
            let c = plots::angular_curve(model, cutoff, e, 110.0, plots::SAMPLES);
            assert!(c.len() >= plots::SAMPLES);
            assert!(c.windows(2).all(|w| w[0][0] <= w[1][0]));
            for [phi, y] in &c {
                assert_eq!(
                    *y,
                    spot_factor(model, versine_deg(*phi), cutoff, e),
                    "{model:?} θ = {cutoff} e = {e} φ = {phi}"
                );
            }
            if cutoff < 110.0 {
                // The cutoff itself is sampled, and the curve drops to 0 just past it.
                assert!(c.iter().any(|p| p[0] == cutoff));
                assert!(c.iter().any(|p| p[0] > cutoff && p[0] < cutoff + 1e-6 && p[1] == 0.0));
            }
        }
    }
    for ns in [0.0, 1.0, 10.0, 32.0, 50.0, 200.0, 1e4] {
        let c = plots::lobe_curve(ns, plots::SAMPLES);
        assert_eq!(c[0][0], -90.0);
        assert_eq!(c[c.len() - 1][0], 90.0);
        for [phi, y] in c {
            assert_eq!(y, specular_lobe(phi, ns), "ns = {ns}, φ = {phi}");
        }
    }
}

#[test]
fn over_range_finds_the_saturated_highlight() {
    let s = scene("three-lights");
    let m = mesh_of(&s);
    let img = lightlab::cpu::render(
        &s,
        &m,
        &lightlab::cpu::RenderOptions {
            width: 64,
            height: 64,
            term: Term::Full,
        },
    );
    let st = instruments::over_range::stats(&img);
    let manual = img
        .unclamped
        .iter()
        .zip(&img.covered)
        .filter(|(v, c)| **c && v.max_element() > 1.0)
        .count();
    assert_eq!(st.over, manual);
    assert!(st.over > 10, "the three highlights exceed 1: {}", st.over);
    let max = img
        .unclamped
        .iter()
        .zip(&img.covered)
        .filter(|(_, c)| **c)
        .map(|(v, _)| v.max_element())
        .fold(0.0, f64::max);
    assert_eq!(st.max.max_element(), max);
}

// ---- Snapshots of each instrument on its own ----------------------------------------------

use crate::common::{DockBench as Bench, dock_bench as bench};

fn snapshot(name: &str, b: Bench, size: egui::Vec2) {
    let mut b = b;
    // Pin the centre-left of the object as the explorer would.
    b.inst.state.inspector.pin = pick_some(&b.scene, &b.mesh);
    let mut h = common::dock_harness(b, size);
    h.run();
    h.snapshot(format!("ui/instruments/{name}"));
    let steps = h.run();
    assert!(steps <= 3, "{name}: the instrument kept repainting ({steps} steps)");
}

/// A pinned point on the lit side of the object (pixel grid of a 400² image, picked so that
/// every light reaches it where possible).
fn pick_some(s: &Scene, m: &Mesh) -> Option<Pin> {
    let candidates = pins(s, m, 400, 10);
    candidates
        .iter()
        .max_by(|a, b| {
            let score = |p: &Pin| {
                let r = readout::readout(s, p, NumberFormat::default());
                r.evaluation
                    .lights
                    .iter()
                    .filter(|t| t.n_dot_l > 0.0 && t.f_ang > 0.0 && t.spec_cos > 0.5)
                    .count() as f64
                    + r.evaluation.point.specular.max_element().min(0.3)
            };
            score(a).total_cmp(&score(b))
        })
        .copied()
}

#[test]
fn snapshot_inspector() {
    snapshot(
        "inspector",
        bench(scene("lecture-point-light"), InstrumentTab::Inspector),
        egui::vec2(760.0, 720.0),
    );
}

#[test]
fn snapshot_inspector_spot() {
    snapshot(
        "inspector-spot",
        bench(scene("spotlight-attenuation"), InstrumentTab::Inspector),
        egui::vec2(760.0, 720.0),
    );
}

#[test]
fn snapshot_inspector_opengl() {
    snapshot(
        "inspector-opengl",
        bench(scene("nate-lightmaterial"), InstrumentTab::Inspector),
        egui::vec2(760.0, 760.0),
    );
}

#[test]
fn snapshot_inspector_three_lights() {
    snapshot(
        "inspector-three-lights",
        bench(scene("three-lights"), InstrumentTab::Inspector),
        egui::vec2(760.0, 900.0),
    );
}

#[test]
fn inspector_follows_edits_live() {
    use egui_kittest::kittest::Queryable;
    let s = scene("lecture-point-light");
    let mut b = bench(s.clone(), InstrumentTab::Inspector);
    let pin = pick_some(&b.scene, &b.mesh).expect("a pin");
    b.inst.state.inspector.pin = Some(pin);
    let mut h = Harness::builder()
        .with_size(egui::vec2(760.0, 720.0))
        .wgpu()
        .build_ui_state(
            |ui, b: &mut Bench| {
                let inputs = Inputs {
                    scene: &b.scene,
                    mesh: Some(&b.mesh),
                    encoding: Encoding::Linear,
                };
                b.inst.ui(ui, inputs, &mut b.term, false);
            },
            b,
        );
    h.run();
    let n_dot_l = |s: &Scene| {
        NumberFormat::default().num(readout::readout(s, &pin, NumberFormat::default()).evaluation.lights[0].n_dot_l)
    };
    let before = n_dot_l(&h.state().scene);
    h.get_by_label(&before);
    // Move the light: the numbers shown follow without a click.
    if let lightlab::shading::LightKind::Point { position, .. } = &mut h.state_mut().scene.lights[0].kind {
        *position += glam::DVec3::new(1.5, -0.5, 0.0);
    }
    h.run();
    let after = n_dot_l(&h.state().scene);
    assert_ne!(before, after);
    h.get_by_label(&after);
    assert!(
        h.query_by_label(&before).is_none(),
        "the old N·L {before} is still shown"
    );
}

#[test]
fn snapshot_plots() {
    snapshot(
        "plots",
        bench(scene("spotlight-attenuation"), InstrumentTab::Plots),
        egui::vec2(760.0, 820.0),
    );
}

#[test]
fn snapshot_terms() {
    snapshot(
        "terms",
        bench(scene("three-lights"), InstrumentTab::Terms),
        egui::vec2(900.0, 420.0),
    );
}

#[test]
fn snapshot_terms_one_light() {
    let mut b = bench(scene("three-lights"), InstrumentTab::Terms);
    b.inst.state.terms.solo = Some(1);
    snapshot("terms-one-light", b, egui::vec2(900.0, 420.0));
}

#[test]
fn snapshot_over_range() {
    snapshot(
        "over-range",
        bench(scene("three-lights"), InstrumentTab::OverRange),
        egui::vec2(760.0, 440.0),
    );
}

#[test]
fn snapshot_compare_model() {
    let mut b = bench(scene("lecture-point-light"), InstrumentTab::Compare);
    b.inst.state.compare.mode = instruments::compare::CompareMode::Model;
    snapshot("compare-model", b, egui::vec2(760.0, 520.0));
}

#[test]
fn snapshot_compare_shading() {
    let mut b = bench(scene("gouraud-coarse"), InstrumentTab::Compare);
    b.inst.state.compare.mode = instruments::compare::CompareMode::Shading;
    snapshot("compare-shading", b, egui::vec2(760.0, 520.0));
}

// ---- The hook in the explorer -------------------------------------------------------------

/// Clicks the screen view at `fraction` of its width from the left, halfway down.
fn click_screen_view(h: &mut Harness<'_, App>, fraction: f32) {
    let rect = h.state().screen.rect.expect("the screen view was drawn");
    let at = egui::pos2(rect.left() + rect.width() * fraction, rect.center().y);
    h.hover_at(at);
    h.step();
    h.drag_at(at);
    h.step();
    h.drop_at(at);
    h.run();
}

#[test]
fn clicking_the_screen_view_pins_a_point() {
    let mut h = crate::common::screen_and_instruments(InstrumentTab::Inspector);
    h.run();
    // Left of the middle of the sphere (the dock below makes the view wide and low).
    click_screen_view(&mut h, 0.42);
    let pin = h.state().instruments.state.inspector.pin.expect("a point was pinned");
    assert!(pin.front);
    assert!(
        (pin.position.length() - 1.0).abs() < 0.01,
        "on the unit sphere: {}",
        pin.position
    );
    assert!(pin.position.x < -0.2, "left half of the sphere: {}", pin.position);
    // Idle again afterwards.
    let steps = h.run();
    assert!(steps <= 3, "kept repainting ({steps} steps)");
}

#[test]
fn the_instruments_come_back_after_a_restart_as_they_were_left() {
    use lightlab::app::instruments::compare::CompareMode;
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .wgpu()
        .build_eframe(|cc| App::with_state(&cc.egui_ctx, cc.wgpu_render_state.as_ref(), UiState::default()));
    h.state_mut().state.views.world = false;
    h.state_mut().instruments.state.open = true;
    h.run();
    // Pin a point by clicking, as a user would, then set up the other instruments.
    click_screen_view(&mut h, 0.3);
    assert!(
        h.state().instruments.state.inspector.pin.is_some(),
        "a point was pinned"
    );
    {
        let st = &mut h.state_mut().instruments.state;
        st.tab = InstrumentTab::Compare;
        st.compare.mode = CompareMode::Snapshot;
        st.compare.split = 0.3;
        st.compare.snapshot = Some(Scene {
            shading: Shading::Vertex,
            ..Scene::default()
        });
        st.terms.solo = Some(0);
        st.over_range.mark = false;
    }
    h.run();
    let left = h.state().instruments.state.clone();
    let mut mem = common::MemoryStorage::default();
    eframe::App::save(h.state_mut(), &mut mem);
    drop(h);

    let restored: UiState = eframe::get_value(&mem, lightlab::app::STORAGE_KEY).expect("stored");
    let restored = restored.validated();
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .wgpu()
        .build_eframe(move |cc| App::restored(&cc.egui_ctx, cc.wgpu_render_state.as_ref(), restored));
    h.run();
    assert_eq!(h.state().instruments.state, left, "the instruments as they were left");
    {
        use egui_kittest::kittest::Queryable;
        assert!(
            h.query_all_by_label_contains("snapshot").next().is_some(),
            "the window is open on the comparison with the snapshot"
        );
    }

    // What a file edited by hand (or an older version) could hold is checked on the way in.
    let mut bad = UiState::default();
    bad.instruments.inspector.pin = Some(Pin {
        pixel: [1, 1],
        position: glam::DVec3::NAN,
        normal: glam::DVec3::Y,
        front: true,
    });
    bad.instruments.compare.split = 7.0;
    bad.instruments.compare.preset = "unobtainium".into();
    let mut broken = Scene::default();
    broken.material.shininess = f64::NAN;
    bad.instruments.compare.snapshot = Some(broken);
    let ok = bad.validated().instruments;
    assert_eq!(ok.inspector.pin, None);
    assert_eq!(ok.compare.split, 0.5);
    assert_eq!(ok.compare.preset, "polished_gold");
    assert_eq!(ok.compare.snapshot, None);
}

#[test]
fn one_light_term_view_applies_to_the_screen_view() {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .wgpu()
        .build_eframe(|cc| App::with_state(&cc.egui_ctx, cc.wgpu_render_state.as_ref(), UiState::default()));
    h.state_mut().open_shipped("three-lights").expect("three-lights ships");
    h.run();
    let closed = h.state().viewport.read_rgb8().expect("GPU viewport").2;
    {
        let app = h.state_mut();
        app.instruments.state.open = true;
        app.instruments.state.tab = InstrumentTab::Terms;
    }
    h.run();
    // The dock makes the screen view shorter: every light, at that size.
    let all = h.state().viewport.read_rgb8().expect("GPU viewport").2;
    h.state_mut().instruments.state.terms.solo = Some(1);
    h.run();
    let one = h.state().viewport.read_rgb8().expect("GPU viewport").2;
    assert_eq!(all.len(), one.len());
    // Light 1 is green: alone, the red channel is nearly gone.
    let red = |px: &[u8]| px.chunks(3).map(|p| p[0] as u64).sum::<u64>();
    assert!(red(&one) * 3 < red(&all), "red {} vs {}", red(&one), red(&all));
    // The scene itself is unchanged (a copy is drawn), and closing the instruments restores it.
    assert!(h.state().state.scene.lights.iter().all(|l| l.enabled));
    h.state_mut().instruments.state.open = false;
    h.run();
    assert_eq!(h.state().viewport.read_rgb8().expect("GPU viewport").2, closed);
}

// ---- The energy instrument ----------------------------------------------------------------

/// Its curves are the shading core's directional albedo at every sample (the mean of R, G, B),
/// against θi from 0 to 85° and against ns from 0.
#[test]
fn energy_curves_are_the_core_albedo() {
    use instruments::energy;
    use lightlab::shading::{SpecularNormalisation, directional_albedo};
    let s = scene("lecture-point-light");
    let mean = |v: lightlab::shading::Rgb| (v.x + v.y + v.z) / 3.0;
    for model in [Model::Textbook, Model::OpenGl] {
        for norm in SpecularNormalisation::ALL {
            let [d, sp, t] = energy::theta_curves(model, norm, &s.material, energy::SAMPLES);
            assert_eq!(d.len(), energy::SAMPLES);
            assert_eq!(d[d.len() - 1][0], energy::THETA_MAX_DEG);
            for i in 0..d.len() {
                let a = directional_albedo(model, norm, &s.material, d[i][0].to_radians());
                assert_eq!(
                    [d[i][1], sp[i][1], t[i][1]],
                    [mean(a.diffuse), mean(a.specular), mean(a.total())]
                );
            }
            let c = energy::ns_curve(model, norm, &s.material, 30.0, 250.0, 51);
            assert_eq!((c[0][0], c[50][0]), (0.0, 250.0));
            for [ns, y] in c {
                let m = lightlab::shading::Material {
                    shininess: ns,
                    ..s.material
                };
                assert_eq!(
                    y,
                    mean(directional_albedo(model, norm, &m, 30f64.to_radians()).specular)
                );
            }
        }
    }
}

/// The Energy tab opens with both plots, the current θi (the pinned point's) and the
/// material's ns named under them, the share at that θi written out, and the pinned point's
/// plane of incidence with the viewer's direction named.
#[test]
fn the_energy_tab_shows_both_plots() {
    use egui_kittest::kittest::Queryable;
    let mut b = bench(scene("lecture-point-light"), InstrumentTab::Energy);
    b.inst.state.inspector.pin = pick_some(&b.scene, &b.mesh);
    let mut h = Harness::builder()
        .with_size(egui::vec2(760.0, 1200.0))
        .with_context_setup(instruments::apply_theme)
        .build_ui_state(
            |ui, b: &mut Bench| {
                let inputs = Inputs {
                    scene: &b.scene,
                    mesh: Some(&b.mesh),
                    encoding: Encoding::Linear,
                };
                b.inst.ui(ui, inputs, &mut b.term, false);
            },
            b,
        );
    h.run();
    for label in [
        "Share of a collimated beam sent back against θi",
        "The specular term's share against ns",
        "material ns = ",
        "ns = 200",
        "The plane of incidence",
        "from N (projected)",
        "log scale",
    ] {
        assert!(
            h.query_by_label_contains(label).is_some(),
            "the Energy tab does not show {label:?}"
        );
    }
    assert!(h.query_by_label_contains("of what arrives").is_some());
}

#[test]
fn snapshot_energy() {
    snapshot(
        "energy",
        bench(scene("lecture-point-light"), InstrumentTab::Energy),
        egui::vec2(760.0, 1150.0),
    );
}

/// The plane-of-incidence plot's samples: in the textbook model the specular lobe peaks at the
/// mirror direction θo = θi (within one 0.5° sample), the diffuse term is the same towards
/// every direction (Lambert), and the light lies at −θi (its side): the plane is N and L's.
#[test]
fn the_plane_of_incidence_peaks_at_the_mirror_direction() {
    use instruments::incidence;
    use lightlab::shading::SpecularNormalisation;
    let s = scene("lecture-point-light");
    let m = mesh_of(&s);
    let st = instruments::inspector::InspectorState {
        pin: pick_some(&s, &m),
        ..Default::default()
    };
    let plane = incidence::plane(&s, &st).expect("a lit pin");
    let pts = incidence::samples(&s, &st, &plane, Model::Textbook, SpecularNormalisation::None);
    assert_eq!(pts.len(), incidence::SAMPLES);
    let peak = pts.iter().max_by(|a, b| a[3].total_cmp(&b[3])).expect("samples");
    assert!(
        (peak[0] - plane.theta_i_deg).abs() <= 0.5,
        "peak at {} for θi {}",
        peak[0],
        plane.theta_i_deg
    );
    assert!(pts.iter().all(|p| (p[2] - pts[0][2]).abs() < 1e-12 && p[2] > 0.0));
    let scene = s.in_world();
    let e = lightlab::readout::evaluate_at(&scene, &st.pin.unwrap());
    let l = e.lights.iter().find(|t| t.index == plane.light).unwrap().l;
    assert!((incidence::direction(&plane, -plane.theta_i_deg) - l).length() < 1e-9);
}
