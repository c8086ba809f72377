//! Frame time of the explorer at 1280×800 (not a test; nothing is asserted), measured headless
//! with egui_kittest on wgpu (a software adapter such as lavapipe works): with the default
//! scene and with 8 lights, all views or the screen view alone, at full and half resolution.
//! Each frame orbits the camera, so the GPU renderer draws the scene anew, and the whole window
//! is rendered and read back. `cargo bench --bench ui_frame`.
//!
//! `cargo bench --bench ui_frame -- instruments` measures each instrument tab instead (8
//! lights, all views, the dock below them), frames 1/30 s apart in egui's time so that the
//! instruments read their preview while the camera orbits, as in a real window.
//!
//! `cargo bench --bench ui_frame -- coverage` prints instead which pixels egui's own pass
//! covers in the default window, to see where a software rasteriser's time goes.

use std::time::Instant;

use egui_kittest::Harness;
use lightlab::app::App;
use lightlab::app::instruments::InstrumentTab;

fn measure(
    lights: usize,
    frames: usize,
    views: lightlab::app::Views,
    render_scale: f32,
    tab: Option<InstrumentTab>,
) -> (f64, f64, f64) {
    let mut h: Harness<'static, App> = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .with_step_dt(1.0 / 30.0)
        .wgpu()
        .build_eframe(|cc| App::new(cc));
    if let Some(tab) = tab {
        h.state_mut().instruments.state.open = true;
        h.state_mut().instruments.state.tab = tab;
    }
    if lights > 1 {
        h.state_mut().state.scene.lights = (0..lights).map(lightlab::app::panels::lights::new_light).collect();
    }
    h.state_mut().state.views = views;
    h.state_mut().state.render_scale = render_scale;
    h.run();
    let _ = h.render();
    let mut times = Vec::with_capacity(frames);
    let mut step_ms = 0.0;
    for _ in 0..frames {
        let t0 = Instant::now();
        lightlab::app::views::screen::orbit(&mut h.state_mut().state.scene.camera, egui::vec2(2.0, 0.0));
        h.step();
        step_ms += t0.elapsed().as_secs_f64() * 1e3;
        let _ = h.render().expect("render");
        times.push(t0.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(f64::total_cmp);
    (
        times.iter().sum::<f64>() / frames as f64,
        times[frames / 2],
        step_ms / frames as f64,
    )
}

fn frame_time_1280x800() {
    use lightlab::app::Views;
    let all = Views::default();
    let screen_only = Views {
        screen: true,
        world: false,
        command: false,
    };
    for (lights, views, scale, name) in [
        (1, all, 1.0, "all views"),
        (8, all, 1.0, "all views"),
        (1, all, 0.5, "all views, 50 % resolution"),
        (8, all, 0.5, "all views, 50 % resolution"),
        (1, screen_only, 1.0, "screen only"),
        (8, screen_only, 1.0, "screen only"),
    ] {
        let (mean, median, step) = measure(lights, 40, views, scale, None);
        println!(
            "ui_bench: {lights} light(s), {name}: frame (ui pass + GPU scene + egui paint + readback) mean {mean:.1} ms, median {median:.1} ms; ui pass alone {step:.1} ms"
        );
    }
}

/// Which pixels egui's own pass covers in the default window as the real window draws it
/// (panels on the cleared background): triangle area of solid fills, glyphs and images, and
/// the eight meshes with the most solid area, to see where a software rasteriser's time goes.
fn egui_coverage_1280x800() {
    let mut h: Harness<'static, App> = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .wgpu()
        .build_eframe(|cc| {
            let app = App::new(cc);
            lightlab::app::theme::panels_on_cleared_window(&cc.egui_ctx);
            app
        });
    h.run();
    let out = h.output().clone();
    let mut big: Vec<(f64, String)> = Vec::new();
    let prims = h.ctx.tessellate(out.shapes, out.pixels_per_point);
    let (mut font_solid, mut font_glyph, mut user, mut tris) = (0.0f64, 0.0f64, 0.0f64, 0usize);
    for p in prims {
        if let egui::epaint::Primitive::Mesh(m) = p.primitive {
            let mut solid = 0.0;
            for t in m.indices.chunks(3) {
                let [a, b, c] = [t[0], t[1], t[2]].map(|i| m.vertices[i as usize]);
                let area =
                    ((b.pos - a.pos).x * (c.pos - a.pos).y - (b.pos - a.pos).y * (c.pos - a.pos).x).abs() as f64 / 2.0;
                tris += 1;
                if m.texture_id != egui::TextureId::default() {
                    user += area;
                } else if a.uv == b.uv && b.uv == c.uv {
                    font_solid += area;
                    solid += area;
                } else {
                    font_glyph += area;
                }
            }
            big.push((
                solid,
                format!("clip {:?}, {} triangles", p.clip_rect, m.indices.len() / 3),
            ));
        }
    }
    big.sort_by(|a, b| b.0.total_cmp(&a.0));
    for (a, what) in big.iter().take(8) {
        println!("solid {a:.0} px in {what}");
    }
    println!("triangles {tris}; solid {font_solid:.0} px, glyphs {font_glyph:.0} px, images {user:.0} px");
}

/// Each instrument tab open in the dock, 8 lights, all views, orbiting.
fn instruments_1280x800() {
    for tab in [None].into_iter().chain(InstrumentTab::ALL.map(Some)) {
        let (mean, median, step) = measure(8, 40, lightlab::app::Views::default(), 1.0, tab);
        let name = tab.map_or("closed", |t| t.title());
        println!(
            "ui_bench: 8 lights, instruments {name}: frame mean {mean:.1} ms, median {median:.1} ms; ui pass alone {step:.1} ms"
        );
    }
}

fn main() {
    // `cargo bench` passes `--bench`; this bench's own arguments are `coverage` and
    // `instruments`.
    if std::env::args().skip(1).any(|a| a == "coverage") {
        egui_coverage_1280x800();
    } else if std::env::args().skip(1).any(|a| a == "instruments") {
        instruments_1280x800();
    } else {
        frame_time_1280x800();
    }
}
