//! Flat shading and the screen view's wireframe and vertex-normal overlays, driven through the
//! light-model tab's widgets: the Flat button makes the scene flat-shaded and the image
//! piecewise constant; the Wireframe and Normals boxes draw over the screen view without
//! touching the scene (a view setting, not a scene key).

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use lightlab::app::{App, Tab, UiState};
use lightlab::scene::Shading;

fn harness() -> Harness<'static, App> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .wgpu()
        .build_eframe(|cc| App::with_state(&cc.egui_ctx, cc.wgpu_render_state.as_ref(), UiState::default()));
    h.state_mut().status_bar.show_timings = false;
    h.state_mut().state.tab = Tab::LightModel;
    h.run();
    h
}

/// Of the horizontally adjacent pairs of lit (non-background) pixels of the screen view's
/// image, the fraction whose colours are equal.
fn equal_neighbours(h: &Harness<'_, App>) -> f64 {
    let (w, _, rgb) = h
        .state()
        .viewport
        .read_rgb8()
        .expect("the viewport was rendered on the GPU");
    let px: Vec<&[u8]> = rgb.chunks_exact(3).collect();
    let (mut pairs, mut equal) = (0usize, 0usize);
    for row in px.chunks_exact(w as usize) {
        for p in row.windows(2) {
            if p[0] != [0, 0, 0] && p[1] != [0, 0, 0] {
                pairs += 1;
                equal += (p[0] == p[1]) as usize;
            }
        }
    }
    assert!(pairs > 10_000, "the sphere covers the view: {pairs} pairs");
    equal as f64 / pairs as f64
}

#[test]
fn the_flat_button_lights_each_triangle_once() {
    let mut h = harness();
    h.get_by_label("Per-vertex").click();
    h.run();
    assert_eq!(h.state().state.scene.shading, Shading::Vertex);
    let gouraud = equal_neighbours(&h);
    h.get_by_label("Flat").click();
    h.run();
    assert_eq!(h.state().state.scene.shading, Shading::Flat);
    let flat = equal_neighbours(&h);
    // One colour per triangle: all pairs but those across an edge are equal (the default
    // sphere's triangles are tens of pixels wide); Gouraud's interpolated colours change
    // from pixel to pixel wherever the light varies.
    println!("equal neighbours: per-vertex {gouraud:.3}, flat {flat:.3}");
    assert!(flat > 0.85, "flat shading is not piecewise constant: {flat:.3}");
    assert!(flat > gouraud + 0.2, "flat {flat:.3} vs per-vertex {gouraud:.3}");
}

/// The screen view's part of the whole window's image, as RGB triples.
fn screen_pixels(h: &mut Harness<'_, App>) -> Vec<[u8; 3]> {
    let r = h.state().screen.rect.expect("the screen view was drawn");
    let img = h.render().expect("render");
    let mut out = Vec::new();
    for y in r.top().ceil() as u32..(r.bottom().floor() as u32).min(img.height()) {
        for x in r.left().ceil() as u32..(r.right().floor() as u32).min(img.width()) {
            let p = img.get_pixel(x, y).0;
            out.push([p[0], p[1], p[2]]);
        }
    }
    out
}

fn yellow(p: &[u8; 3]) -> bool {
    let c = lightlab::app::mesh_overlay::NORMAL_COLOUR;
    p[0].abs_diff(c.r()) <= 12 && p[1].abs_diff(c.g()) <= 12 && p[2].abs_diff(c.b()) <= 12
}

#[test]
fn the_wireframe_and_normals_boxes_draw_over_the_screen_view() {
    let mut h = harness();
    let scene = h.state().state.scene.clone();
    let plain = screen_pixels(&mut h);
    h.get_by_label("Wireframe").click();
    h.run();
    assert!(h.state().state.overlay.wireframe);
    let wire = screen_pixels(&mut h);
    let changed = plain.iter().zip(&wire).filter(|(a, b)| a != b).count();
    assert!(changed > 3000, "the wireframe changed {changed} pixels");
    h.get_by_label("Wireframe").click();
    h.get_by_label("Normals").click();
    h.run();
    assert!(h.state().state.overlay.normals && !h.state().state.overlay.wireframe);
    let normals = screen_pixels(&mut h);
    let (before, after) = (
        plain.iter().filter(|p| yellow(p)).count(),
        normals.iter().filter(|p| yellow(p)).count(),
    );
    assert!(
        after > before + 1000,
        "normals drawn in yellow: {before} → {after} pixels"
    );
    assert_eq!(h.state().state.scene, scene, "the overlays are not part of the scene");
    // Off again, the view is the plain image once more.
    h.get_by_label("Normals").click();
    h.run();
    assert_eq!(screen_pixels(&mut h), plain);
}
