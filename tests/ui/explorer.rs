//! The explorer driven through its widgets with egui_kittest (wgpu, no display needed):
//! edits change the scene and the rendered pixels, shipped scenes load, a broken file shows
//! its errors and keeps the scene, and whole-window snapshots of every panel and view.

use crate::common;

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use lightlab::app::{App, Tab, UiState, shipped_scenes};
use lightlab::fields::Cell;
use lightlab::shading::{LightKind, Model};

fn harness() -> Harness<'static, App> {
    common::explorer(1280.0, 800.0)
}

/// `tests/output/ui` (relative, so that the paths shown in snapshots do not vary).
fn out_dir() -> std::path::PathBuf {
    let d = std::path::PathBuf::from("tests/output/ui");
    std::fs::create_dir_all(&d).expect("tests/output/ui");
    d
}

/// The screen view's pixels as rendered by the GPU renderer.
fn pixels(h: &Harness<'_, App>) -> Vec<u8> {
    let (w, ht, rgb) = h
        .state()
        .viewport
        .read_rgb8()
        .expect("the viewport was rendered on the GPU");
    assert!(w > 100 && ht > 100, "{w}x{ht}");
    rgb
}

fn differing(a: &[u8], b: &[u8]) -> usize {
    if a.len() != b.len() {
        return usize::MAX;
    }
    a.chunks(3).zip(b.chunks(3)).filter(|(x, y)| x != y).count()
}

/// The window shows the renderer's own bytes: the screen view's image is drawn into egui's
/// pass texel for texel (`app::view_blit`), so the window's pixels over the view equal the
/// renderer's RGB8 image exactly (the middle half of its rows, away from the view's labels),
/// at 100 % and at 150 % UI scale; at a 50 % render resolution the image is filtered up to
/// fill the view: within 2 steps of the nearest texel on average (edges blend), and lit.
#[test]
fn the_screen_view_shows_the_renderers_bytes() {
    for (zoom, scale) in [(1.0, 1.0), (1.5, 1.0), (1.0, 0.5)] {
        let mut h = harness();
        h.state_mut().state.render_scale = scale;
        h.ctx.set_zoom_factor(zoom);
        h.run();
        h.run();
        let window = h.render().expect("render");
        let (w, ht, rgb) = h.state().viewport.read_rgb8().expect("rendered on the GPU");
        let r = h.state().screen.rect.expect("the screen view was drawn");
        let ppp = h.ctx.pixels_per_point();
        // The first pixel whose centre lies in the view (as the screen view snaps its rect).
        let (x0, y0) = (
            (r.left() * ppp - 0.5).ceil() as u32,
            (r.top() * ppp - 0.5).ceil() as u32,
        );
        let (vw, vh) = (
            (r.right() * ppp - 0.5).ceil() as u32 - x0,
            (r.bottom() * ppp - 0.5).ceil() as u32 - y0,
        );
        let label = format!("UI ×{zoom}, render ×{scale}");
        if scale == 1.0 {
            assert_eq!((w, ht), (vw, vh), "{label}: the image has the view's size");
        }
        let (mut compared, mut worst, mut total, mut bright) = (0usize, 0u8, 0u64, 0u8);
        for y in vh / 4..vh * 3 / 4 {
            for x in 0..vw {
                let shown = window.get_pixel(x0 + x, y0 + y).0;
                let (ix, iy) = (x * w / vw, y * ht / vh);
                let i = 3 * (iy * w + ix) as usize;
                for c in 0..3 {
                    let d = shown[c].abs_diff(rgb[i + c]);
                    (worst, total, bright) = (worst.max(d), total + d as u64, bright.max(shown[c]));
                }
                compared += 1;
            }
        }
        assert!(compared > 10_000, "{label}: {compared} pixels");
        if scale == 1.0 {
            assert_eq!(worst, 0, "{label}: the window differs from the renderer's image");
        } else {
            let mean = total as f64 / (3 * compared) as f64;
            assert!(
                mean < 2.0,
                "{label}: filtered image {mean:.2} steps from the renderer's on average"
            );
            assert!(bright > 150, "{label}: the view is not lit");
        }
    }
}

#[test]
fn default_state_renders_on_the_gpu_and_settles() {
    let mut h = harness();
    h.run();
    assert!(h.state().viewport.is_gpu(), "{}", h.state().viewport.backend_name());
    assert!(h.state().viewport.error.is_none(), "{:?}", h.state().viewport.error);
    // A first start picks the multisampling for the device: 1 sample on a software one.
    assert_eq!(h.state().state.samples, h.state().viewport.default_samples());
    let px = pixels(&h);
    // The lit sphere is there: some pixels are bright, the corners are background.
    assert!(px.chunks(3).any(|p| p[0] > 150), "nothing bright in the viewport");
    assert_eq!(&px[..3], &[0, 0, 0]);
    // No continuous repaint: with nothing changing, a run settles in a few steps.
    let renders = h.state().viewport.renders;
    let steps = h.run();
    assert!(steps <= 3, "the app kept repainting ({steps} steps)");
    assert_eq!(h.state().viewport.renders, renders, "re-rendered with nothing changed");
    h.snapshot("ui/default");
}

#[test]
fn material_drag_value_changes_scene_and_pixels() {
    let mut h = harness();
    h.run();
    let before = pixels(&h);
    h.get_by_role_and_label(Role::SpinButton, "ns").set_value_accesskit(4.0);
    h.run();
    assert_eq!(h.state().state.scene.material.shininess, 4.0);
    let after = pixels(&h);
    assert!(
        differing(&before, &after) > 500,
        "the highlight did not change ({} pixels)",
        differing(&before, &after)
    );
}

#[test]
fn light_kind_switch_changes_scene_and_pixels() {
    let mut h = harness();
    h.run();
    h.get_by_label("Lights").click();
    h.run();
    let before = pixels(&h);
    h.get_by_label("Directional").click();
    h.run();
    assert!(matches!(
        h.state().state.scene.lights[0].kind,
        LightKind::Directional { .. }
    ));
    let after = pixels(&h);
    assert!(differing(&before, &after) > 500, "{}", differing(&before, &after));
    h.get_by_label("Spot").click();
    h.run();
    assert!(matches!(h.state().state.scene.lights[0].kind, LightKind::Spot { cutoff, .. } if cutoff == 30.0));
    h.snapshot("ui/lights-panel");
}

#[test]
fn command_view_drag_changes_scene_and_pixels() {
    let mut h = harness();
    h.run();
    let before = pixels(&h);
    let rect = *h
        .state()
        .command
        .cell_rects
        .get(&Cell::Shininess)
        .expect("ns is in the command view");
    let start = rect.center();
    let ns0 = h.state().state.scene.material.shininess;
    h.hover_at(start);
    h.step();
    h.drag_at(start);
    h.step();
    for k in 1..=10 {
        h.hover_at(start - egui::vec2(0.0, 2.0 * k as f32));
        h.step();
    }
    // While dragging, the number is highlighted and explained.
    h.get_by_label_contains("Phong exponent of (V·R)^ns");
    h.drop_at(start - egui::vec2(0.0, 20.0));
    h.run();
    let ns = h.state().state.scene.material.shininess;
    // The textbook exponent drags on a log scale: ln(1 + ns) + 20 points · 0.03, snapped to 0.01.
    let want = (ns0.ln_1p() + 20.0 * lightlab::fields::LOG_STEP).exp_m1();
    assert!((ns - want).abs() <= 0.005, "20 points up: {ns}, not {want}");
    let after = pixels(&h);
    assert!(differing(&before, &after) > 200, "{}", differing(&before, &after));
}

#[test]
fn command_view_opengl_cutoff_makes_a_spotlight() {
    let mut h = harness();
    h.state_mut().state.scene.model = Model::OpenGl;
    h.run();
    assert_eq!(h.state().state.scene.lights[0].kind.name(), "point");
    let rect = *h
        .state()
        .command
        .cell_rects
        .get(&Cell::SpotCutoff(0))
        .expect("GL_SPOT_CUTOFF cell");
    let start = rect.center();
    h.hover_at(start);
    h.step();
    h.drag_at(start);
    h.step();
    for k in 1..=8 {
        h.hover_at(start + egui::vec2(0.0, 8.0 * k as f32));
        h.step();
    }
    h.drop_at(start + egui::vec2(0.0, 64.0));
    h.run();
    // 91 (= 180) dragged down 64 points at step 1: 27 degrees.
    match h.state().state.scene.lights[0].kind {
        LightKind::Spot { cutoff, .. } => assert_eq!(cutoff, 27.0),
        k => panic!("not a spot: {k:?}"),
    }
    h.snapshot("ui/command-opengl");
}

#[test]
fn every_shipped_scene_loads_and_renders() {
    let mut h = harness();
    h.run();
    for (name, _) in shipped_scenes() {
        let expected = lightlab::app::shipped(name).unwrap_or_else(|e| panic!("{name}: {e}"));
        h.state_mut()
            .open_shipped(name)
            .unwrap_or_else(|e| panic!("{name}: {e:?}"));
        h.run();
        let app = h.state();
        assert_eq!(app.state.scene, expected, "{name}");
        assert!(app.viewport.error.is_none(), "{name}: {:?}", app.viewport.error);
        assert!(
            pixels(&h).chunks(3).any(|p| p.iter().any(|c| *c > 40)),
            "{name}: black image"
        );
    }
    h.state_mut().open_shipped("three-lights").expect("three-lights");
    h.run();
    h.snapshot("ui/scene-three-lights");
}

#[test]
fn broken_file_shows_the_errors_and_keeps_the_scene() {
    // A fixed relative path: it is shown in the snapshot.
    let path = out_dir().join("broken.toml");
    std::fs::write(
        &path,
        "model = \"opengl\"\n[material]\nshininess = -500.0\n[[light]]\ntype = \"laser\"\n",
    )
    .expect("write");
    let mut h = harness();
    h.run();
    h.state_mut().state.scene.material.shininess = 77.0;
    h.run();
    let before = h.state().state.scene.clone();
    let err = h.state_mut().open_scene(&path).expect_err("the file is broken");
    assert!(
        err.iter()
            .any(|l| l.contains("broken.toml:3:") && l.contains("material.shininess")),
        "{err:?}"
    );
    assert!(
        err.iter().any(|l| l.contains("broken.toml:5:") && l.contains("laser")),
        "{err:?}"
    );
    h.run();
    assert_eq!(h.state().state.scene, before, "the scene changed");
    h.get_by_label_contains("nothing was opened");
    h.get_by_label_contains("material.shininess");
    h.snapshot("ui/broken-file");
    h.get_by_label("Close").click();
    h.run();
    assert!(h.state().overlays.load_errors.is_none());
}

#[test]
fn save_then_open_round_trips_through_the_files_tab() {
    let path = out_dir().join("saved.toml");
    let _ = std::fs::remove_file(&path);
    let mut h = harness();
    h.run();
    h.state_mut().state.scene.material.shininess = 12.5;
    h.state_mut().state.scene.lights[0].diffuse = glam::DVec3::new(0.3, 0.6, 0.9);
    h.state_mut().state.scene_path = path.display().to_string();
    h.state_mut().state.tab = Tab::Files;
    h.run();
    h.get_by_label("Save").click();
    h.run();
    assert!(path.is_file(), "{}", h.state().status);
    let saved = h.state().state.scene.clone();
    // The file is the one `lightlab render` reads.
    assert_eq!(lightlab::scene::load(&path).expect("saved file loads"), saved);
    h.state_mut().state.scene.material.shininess = 99.0;
    h.get_by_label("Open").click();
    h.run();
    assert_eq!(h.state().state.scene, saved);
    h.snapshot("ui/files-panel");
    let png = out_dir().join("view.png");
    h.state_mut().export_png(&png, 320, 240).expect("export");
    let img = image::open(&png).expect("png");
    assert_eq!((img.width(), img.height()), (320, 240));
}

#[test]
fn panel_and_view_snapshots() {
    let mut h = harness();
    h.run();
    for (tab, name) in [
        (Tab::Material, "material-panel"),
        (Tab::LightModel, "light-model-panel"),
        (Tab::Object, "object-panel"),
    ] {
        h.state_mut().state.tab = tab;
        h.run();
        h.snapshot(format!("ui/{name}"));
    }
    h.state_mut().state.tab = Tab::Lights;
    h.state_mut().state.views.world = true;
    h.run();
    h.snapshot("ui/world-screen-command");
    h.state_mut().state.views.screen = false;
    h.state_mut().state.views.command = false;
    h.run();
    h.snapshot("ui/world-view");
    h.key_press(egui::Key::F1);
    h.run();
    assert!(h.state().overlays.help_open);
    h.get_by_label_contains("reset the scene");
    h.snapshot("ui/help");
}

#[test]
fn world_view_drag_moves_the_light() {
    let mut h = harness();
    h.state_mut().state.views = lightlab::app::Views {
        screen: false,
        world: true,
        command: false,
    };
    h.run();
    let p0 = h.state().state.scene.lights[0].kind.position().expect("point light");
    // Find the light's gizmo: the label "L0" is painted next to it, so project it ourselves.
    let gizmo = h.state().world_gizmo(0).expect("gizmo on screen");
    h.hover_at(gizmo);
    h.step();
    h.drag_at(gizmo);
    h.step();
    for k in 1..=5 {
        h.hover_at(gizmo + egui::vec2(8.0 * k as f32, 0.0));
        h.step();
    }
    h.drop_at(gizmo + egui::vec2(40.0, 0.0));
    h.run();
    let p1 = h.state().state.scene.lights[0].kind.position().expect("point light");
    assert!((p1 - p0).length() > 0.2, "{p0} → {p1}");
    assert_eq!(h.state().world.drag, None);
}

#[test]
fn state_persists_between_runs() {
    let mut h = harness();
    h.run();
    h.state_mut().open_shipped("spotlight-attenuation").expect("scene");
    h.state_mut().state.tab = Tab::Object;
    h.state_mut().state.ui_scale = 1.25;
    let mut mem = common::MemoryStorage::default();
    eframe::App::save(h.state_mut(), &mut mem);
    let restored: UiState = eframe::get_value(&mem, lightlab::app::STORAGE_KEY).expect("stored");
    let restored = restored.validated();
    assert_eq!(restored.scene, h.state().state.scene);
    assert_eq!(restored.tab, Tab::Object);
    assert_eq!(restored.ui_scale, 1.25);
}

/// An edit re-renders the screen view only when it changes what the screen view shows: the
/// world view's own camera, the pointer moving over the panels and the command view, and a
/// tab switch draw no new 3D image; a material edit draws exactly one.
#[test]
fn an_edit_redraws_only_what_it_changed() {
    let mut h = harness();
    h.run();
    let renders = h.state().viewport.renders;
    h.state_mut().state.world_camera.yaw += 0.4;
    h.run();
    assert_eq!(
        h.state().viewport.renders,
        renders,
        "the world view's camera re-rendered the screen view"
    );
    for p in [
        egui::pos2(100.0, 300.0),
        egui::pos2(1000.0, 200.0),
        egui::pos2(600.0, 600.0),
    ] {
        h.hover_at(p);
        h.run();
    }
    assert_eq!(
        h.state().viewport.renders,
        renders,
        "moving the pointer re-rendered the screen view"
    );
    h.state_mut().state.tab = Tab::Lights;
    h.run();
    assert_eq!(
        h.state().viewport.renders,
        renders,
        "a tab switch re-rendered the screen view"
    );
    h.state_mut().state.scene.material.diffuse *= 0.5;
    h.run();
    assert_eq!(
        h.state().viewport.renders,
        renders + 1,
        "a material edit draws one new image"
    );
}
