//! In the real window eframe clears every frame to the panels' colour and the panels draw no
//! background of their own (`theme::panels_on_cleared_window`: on a software rasteriser each
//! window-sized fill costs ~40 ms at 1280×800). The picture must not change. kittest clears to
//! transparent, so the cleared-window render, composited over the panels' colour, must equal
//! the ordinary render; and the ordinary render must be opaque everywhere (no view or panel
//! left without a background). Tolerance: 2 steps per channel (8-bit blending rounds once more
//! in the composite), on every pixel.

use egui_kittest::Harness;
use lightlab::app::{App, theme};

fn render(cleared: bool) -> image::RgbaImage {
    let mut h: Harness<'static, App> = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .wgpu()
        .build_eframe(move |cc| {
            let app = App::new(cc);
            if cleared {
                theme::panels_on_cleared_window(&cc.egui_ctx);
            }
            app
        });
    h.state_mut().status_bar.show_timings = false;
    h.run();
    h.render().expect("render")
}

#[test]
fn a_cleared_window_looks_the_same_as_filled_panels() {
    let filled = render(false);
    let cleared = render(true);
    assert_eq!(filled.dimensions(), cleared.dimensions());
    let holes = filled.pixels().filter(|p| p[3] != 255).count();
    assert_eq!(holes, 0, "{holes} pixels of the ordinary render are not opaque");
    let bg = theme::PANEL.to_array();
    let transparent = cleared.pixels().filter(|p| p[3] == 0).count();
    assert!(
        transparent > 100_000,
        "the cleared-window render should leave the panels to the clear ({transparent} transparent pixels)"
    );
    let mut worst = 0u8;
    let mut off = 0usize;
    for (f, c) in filled.pixels().zip(cleared.pixels()) {
        // Premultiplied colour over the opaque clear colour.
        let a = c[3] as f32 / 255.0;
        for k in 0..3 {
            let over = (c[k] as f32 + bg[k] as f32 * (1.0 - a)).round().min(255.0) as u8;
            let d = over.abs_diff(f[k]);
            worst = worst.max(d);
            if d > 2 {
                off += 1;
            }
        }
    }
    assert_eq!(off, 0, "{off} channels differ by more than 2 steps (worst {worst})");
}
