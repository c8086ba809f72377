//! The Factors tab (`lightlab::app::instruments::factors`): the map of one factor of one
//! light, its colour bar, and the value under the pointer, hovered in the map or in the
//! explorer's screen view; undefined regions are named, not drawn as 0. The values written
//! are `cpu::factor_map`'s at the hovered pixel. Snapshot: `tests/snapshots/ui/instruments/factors.png`.

use std::path::Path;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use lightlab::app::instruments::InstrumentTab;
use lightlab::cpu::{Factor, FactorValue, factor_map};
use lightlab::mesh;
use lightlab::readout::NumberFormat;
use lightlab::scene::Scene;

fn scene(name: &str) -> Scene {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/scenes")
        .join(format!("{name}.toml"));
    lightlab::scene::load(&p).unwrap_or_else(|e| panic!("{name}: {e}"))
}

use crate::common::{DOCK_GRID as GRID, DockBench as Bench, dock_harness as harness};

fn bench(scene: Scene, factor: Factor) -> Bench {
    let mut b = crate::common::dock_bench(scene, InstrumentTab::Factors);
    b.inst.state.factors.factor = factor;
    b
}

/// Hovers the map at `fraction` (of its width, of its height); returns the grid pixel there.
fn hover_map(h: &mut Harness<'_, Bench>, fraction: [f32; 2]) -> [u32; 2] {
    let rect = h.get_by_label("factor map").rect();
    let at = rect.min + egui::vec2(rect.width() * fraction[0], rect.height() * fraction[1]);
    h.hover_at(at);
    h.run();
    let local = (at - rect.min) / rect.size();
    [
        (local.x * GRID[0] as f32).floor() as u32,
        (local.y * GRID[1] as f32).floor() as u32,
    ]
}

#[test]
fn the_factors_tab_shows_the_map_its_colour_bar_and_the_value_under_the_pointer() {
    let s = scene("spotlight-attenuation");
    let mut h = harness(bench(s.clone(), Factor::NDotL), egui::vec2(900.0, 560.0));
    h.run();
    for label in [
        "Colour bar: N·L",
        "natural [−1, 1]",
        "clamped [0, 1]: the model's max(·, 0)",
        "-1.00",
        "1.00",
    ] {
        assert!(
            h.query_by_label_contains(label).is_some(),
            "the tab does not show {label:?}"
        );
    }
    assert!(h.query_by_label_contains("Hover the map").is_some());
    let m = mesh::build(&s.object).unwrap();
    for (factor, name) in [
        (Factor::NDotL, "N·L"),
        (Factor::SpotAngle, "φ"),
        (Factor::FRad, "f_rad"),
    ] {
        h.state_mut().inst.state.factors.factor = factor;
        h.run();
        let [x, y] = hover_map(&mut h, [0.5, 0.55]);
        let map = factor_map(&s, &m, GRID[0], GRID[1], 0, factor).unwrap();
        let Some(FactorValue::Defined(v)) = map.at(x, y) else {
            panic!("{name}: no value at the centre pixel ({x}, {y})");
        };
        let want = format!(
            "pixel ({x}, {y}): {name} = {}{}",
            NumberFormat::default().num(v),
            factor.unit()
        );
        assert!(
            h.query_by_label_contains(&want).is_some(),
            "the tab does not say {want:?}"
        );
    }
    let steps = h.run();
    assert!(steps <= 3, "the tab kept repainting ({steps} steps)");
}

#[test]
fn with_no_pointer_the_tab_reads_the_inspectors_pinned_pixel() {
    let s = scene("spotlight-attenuation");
    let m = mesh::build(&s.object).unwrap();
    let [x, y] = [200, 170];
    let mut b = bench(s.clone(), Factor::NDotL);
    b.inst.state.inspector.pin = lightlab::readout::pick(&s, &m, GRID[0], GRID[1], x, y);
    assert!(b.inst.state.inspector.pin.is_some(), "no surface at ({x}, {y})");
    let mut h = harness(b, egui::vec2(900.0, 560.0));
    h.run();
    let map = factor_map(&s, &m, GRID[0], GRID[1], 0, Factor::NDotL).unwrap();
    let Some(FactorValue::Defined(v)) = map.at(x, y) else {
        panic!("no N·L at the pinned pixel ({x}, {y})");
    };
    let want = format!(
        "pixel ({x}, {y}): N·L = {} (the pinned pixel)",
        NumberFormat::default().num(v)
    );
    assert!(
        h.query_by_label_contains(&want).is_some(),
        "the tab does not say {want:?}"
    );
    assert!(h.query_by_label_contains("Hover the map").is_none());
}

#[test]
fn where_a_light_has_no_such_factor_the_map_says_why() {
    // gouraud-coarse's only light is directional: no d.
    let s = scene("gouraud-coarse");
    let mut h = harness(bench(s, Factor::Distance), egui::vec2(900.0, 560.0));
    h.run();
    assert!(
        h.query_by_label_contains("striped grey: undefined here, not 0")
            .is_some()
    );
    assert!(
        h.query_by_label_contains("a directional light has no position")
            .is_some()
    );
    hover_map(&mut h, [0.5, 0.5]);
    assert!(
        h.query_by_label_contains("d undefined: a directional light has no position")
            .is_some(),
        "the pointer's readout does not name the reason"
    );
}

#[test]
fn snapshot_factors() {
    // The spotlight's f_ang: cos^al φ inside the cone, striped outside it, the pointer on
    // the lit part with its value marked on the bar.
    let mut h = harness(
        bench(scene("spotlight-attenuation"), Factor::FAng),
        egui::vec2(900.0, 560.0),
    );
    h.run();
    hover_map(&mut h, [0.45, 0.5]);
    h.snapshot("ui/instruments/factors");
}

#[test]
fn hovering_the_screen_view_reads_the_factor_there() {
    let mut h = crate::common::screen_and_instruments(InstrumentTab::Factors);
    h.run();
    let rect = h.state().screen.rect.expect("the screen view was drawn");
    h.hover_at(rect.center());
    h.run();
    // The default scene's sphere covers the view's centre; its point light is in front of it.
    assert!(
        h.query_by_label_contains("): N·L = ").is_some(),
        "the dock does not read N·L at the screen view's pixel under the pointer"
    );
    // Off the view again: the readout goes back to its hint.
    h.hover_at(egui::pos2(2.0, 2.0));
    h.run();
    assert!(h.query_by_label_contains("Hover the map or the screen view").is_some());
}
