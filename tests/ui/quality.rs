//! The explorer's speed-for-accuracy control: pressing Measure on the coarse Gouraud sphere
//! lists the current setting and its alternatives, and the figures say that per-pixel shading
//! gets the highlight back (lower error) and what finer meshes cost. Needs a GPU adapter.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use lightlab::app::panels::quality::quick_measure;
use lightlab::app::{App, Tab};
use lightlab::scene::Shading;

/// Scrolls the `i`-th Use button into view (the table is below the fold) and clicks it.
fn click_use(h: &mut Harness<'_, App>, i: usize) {
    h.query_all_by_label("Use").nth(i).expect("a Use button").scroll_to_me();
    h.run();
    h.query_all_by_label("Use").nth(i).expect("a Use button").click();
    h.run();
}

#[test]
fn measure_lists_the_settings_and_their_cost() {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .wgpu()
        .build_eframe(|cc| App::new(cc));
    h.state_mut().status_bar.show_timings = false;
    h.run();
    h.state_mut().open_shipped("gouraud-coarse").expect("scene");
    h.state_mut().state.tab = Tab::LightModel;
    h.run();
    h.get_by_label("Measure").click();
    let start = std::time::Instant::now();
    loop {
        // The spinner repaints while the measurement runs: step instead of run.
        h.step();
        if h.query_by_label("Measure").is_some() && h.query_all_by_label_contains("seg").count() > 0 {
            break;
        }
        assert!(
            start.elapsed().as_secs() < 600,
            "the measurement did not finish in 10 minutes (a hang?)"
        );
        std::thread::sleep(std::time::Duration::from_millis(100));
    }
    h.run();
    // The current setting (vertex, the scene's 12 segments) and the alternatives are listed.
    assert!(
        h.query_all_by_label_contains("vertex").count() >= 3,
        "vertex rows missing"
    );
    assert!(
        h.query_all_by_label_contains("pixel").count() >= 3,
        "pixel rows missing"
    );
    assert_eq!(
        h.query_all_by_label_contains("48 seg").count(),
        2,
        "the ×4 detail rows (vertex and pixel) are missing"
    );
    assert_eq!(
        h.query_all_by_label_contains("4× MSAA").count(),
        2,
        "the multisampled row (and the Edges control) are missing"
    );

    // Use switches the explorer to a row's setting. The rows run: the scene's own (current,
    // no button), per-pixel, six detail rows, the all-features pipeline (same image, no
    // button), 4× MSAA: the last button is MSAA's, the one before it 48 segments per-vertex.
    let before = h.state().viewport.read_rgb8().expect("the screen view's pixels");
    let uses: Vec<_> = h.query_all_by_label("Use").collect();
    assert_eq!(
        uses.len(),
        8,
        "one Use per row but the current one and the all-features pipeline"
    );
    click_use(&mut h, 7);
    assert_eq!(h.state().state.samples, 4);
    assert_eq!(
        h.state().state.scene.shading,
        Shading::Vertex,
        "MSAA changes no scene setting"
    );
    let after = h.state().viewport.read_rgb8().expect("the screen view's pixels");
    assert_ne!(before.2, after.2, "4× MSAA changed the screen view's silhouette");
    assert_eq!(h.query_all_by_label("current").count(), 1);
    // Now the scene's own row has a button and MSAA's has none: 48 segments per-vertex is last.
    assert_eq!(h.query_all_by_label("Use").count(), 8);
    click_use(&mut h, 7);
    assert_eq!(
        h.state().state.samples,
        1,
        "the 48-segment row is measured with 1 sample"
    );
    assert!(matches!(
        h.state().state.scene.object,
        lightlab::scene::Object::Shape { detail: 48, .. }
    ));
    assert_eq!(h.state().state.scene.shading, Shading::Vertex);
}

#[test]
fn the_edges_control_turns_multisampling_on_and_off() {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .wgpu()
        .build_eframe(|cc| App::new(cc));
    h.state_mut().status_bar.show_timings = false;
    h.state_mut().state.tab = Tab::LightModel;
    h.run();
    let counts = h.state().viewport.sample_counts();
    assert!(counts.contains(&4), "the explorer's GPU offers 4 samples: {counts:?}");
    let one = h.state().viewport.read_rgb8().expect("pixels");
    h.get_by_label("4× MSAA").click();
    h.run();
    assert_eq!(h.state().state.samples, 4);
    let four = h.state().viewport.read_rgb8().expect("pixels");
    assert_ne!(one.2, four.2, "the silhouette is smoothed");
    h.get_by_label("1 sample").click();
    h.run();
    assert_eq!(h.state().state.samples, 1);
    assert_eq!(
        h.state().viewport.read_rgb8().expect("pixels").2,
        one.2,
        "off again: the same pixels as before"
    );
}

#[test]
fn the_figures_show_what_per_pixel_shading_buys() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/gouraud-coarse.toml");
    let scene = lightlab::scene::load(path.as_ref()).expect("scene");
    let rows = quick_measure(&scene).unwrap_or_else(|e| panic!("needs a GPU adapter: {e}"));
    let own = rows
        .iter()
        .find(|r| r.setting.knob == "scene")
        .expect("current setting");
    assert_eq!(own.setting.shading, Shading::Vertex);
    let pixel = rows
        .iter()
        .find(|r| r.setting.knob == "shading")
        .expect("per-pixel row");
    assert_eq!(pixel.setting.shading, Shading::Pixel);
    assert!(
        pixel.flip_mean < 0.8 * own.flip_mean,
        "pixel {} vs vertex {}",
        pixel.flip_mean,
        own.flip_mean
    );
    // Finer meshes cost triangles: the ×4 row has 16× the triangles.
    let fine = rows
        .iter()
        .find(|r| r.setting.detail == Some(48) && r.setting.shading == Shading::Vertex)
        .expect("48 segments");
    assert_eq!(fine.triangles, 16 * own.triangles);
}
