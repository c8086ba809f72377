//! The instruments in the explorer: docked below or beside the views, which they resize
//! and never cover; over-range stripes and the comparison's split drawn in the screen view
//! itself; the inspector, the term strip and the over-range view quoting the same maximum for
//! the same scene (they read the screen view's own grid); presentation mode with one
//! instrument large beside the object.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use lightlab::app::instruments::{InstrumentTab, Placement};
use lightlab::app::{App, UiState};
use lightlab::readout::{self, NumberFormat};

fn explorer(scene: &str) -> Harness<'static, App> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .wgpu()
        .build_eframe(|cc| App::with_state(&cc.egui_ctx, cc.wgpu_render_state.as_ref(), UiState::default()));
    h.state_mut().open_shipped(scene).expect("the scene ships");
    h.run();
    h
}

fn open(h: &mut Harness<'_, App>, tab: InstrumentTab, placement: Placement) {
    let st = &mut h.state_mut().instruments.state;
    st.open = true;
    st.tab = tab;
    st.placement = placement;
    h.run();
}

fn screen_rect(h: &Harness<'_, App>) -> egui::Rect {
    h.state().screen.rect.expect("the screen view was drawn")
}

#[test]
fn the_dock_resizes_the_views_and_covers_nothing() {
    let mut h = explorer("lecture-point-light");
    let (screen0, world0) = (screen_rect(&h), h.state().world.rect.expect("world view"));
    for placement in [Placement::Bottom, Placement::Right] {
        open(&mut h, InstrumentTab::Inspector, placement);
        let dock = h.state().instruments.panel_rect().expect("the dock was drawn");
        let screen = screen_rect(&h);
        let world = h.state().world.rect.expect("world view");
        for (name, r) in [("screen", screen), ("world", world)] {
            let overlap = r.intersect(dock);
            assert!(
                overlap.width() <= 0.5 || overlap.height() <= 0.5,
                "{placement:?}: the dock {dock:?} covers the {name} view {r:?}"
            );
        }
        match placement {
            Placement::Bottom => {
                assert!(dock.height() >= 150.0, "a usable dock: {dock:?}");
                assert!(screen.height() + world.height() < screen0.height() + world0.height() - 100.0);
                assert!(world.bottom() <= dock.top() + 0.5);
            }
            _ => {
                assert!(dock.width() >= 150.0, "a usable dock: {dock:?}");
                assert!(screen.width() < screen0.width() - 100.0, "{screen:?} vs {screen0:?}");
                assert!(screen.right() <= dock.left() + 0.5);
            }
        }
        // The instruments' tabs are in the dock.
        let tab = h.get_by_label("Over-range").rect();
        assert!(dock.contains_rect(tab), "{tab:?} outside the dock {dock:?}");
    }
    // Closed again, the views take the room back.
    h.state_mut().instruments.state.open = false;
    h.run();
    assert_eq!(screen_rect(&h), screen0);
    assert!(h.state().instruments.panel_rect().is_none());
}

#[test]
fn popped_out_the_instruments_leave_the_views_whole_and_dock_again() {
    use egui::accesskit::Role;
    let mut h = explorer("lecture-point-light");
    let screen0 = screen_rect(&h);
    open(&mut h, InstrumentTab::Terms, Placement::Window);
    // No dock: the views keep their room; the instruments are in a window of their own (kittest
    // embeds it, as a platform with one window does).
    assert!(h.state().instruments.panel_rect().is_none());
    assert_eq!(screen_rect(&h), screen0);
    let windows: Vec<egui::Rect> = h.query_all_by_role(Role::Window).map(|n| n.rect()).collect();
    assert_eq!(windows.len(), 1, "{windows:?}");
    let tab = h.get_by_label("Over-range").rect();
    assert!(
        windows[0].contains_rect(tab),
        "the tabs are in the window: {tab:?} {windows:?}"
    );
    assert_eq!(label_value(&h, "max ").len(), 5, "the term strip is shown in it");
    // Docked again from its own menu.
    h.state_mut().instruments.state.placement = Placement::Bottom;
    h.run();
    assert!(h.state().instruments.panel_rect().is_some());
    assert_eq!(h.query_all_by_role(Role::Window).count(), 0);
}

/// Pixels of the rendered window inside `r` (points = pixels here) equal to `c` within 8.
fn count_colour(img: &image::RgbaImage, r: egui::Rect, c: [u8; 3]) -> usize {
    let mut n = 0;
    for y in r.top().ceil() as u32..(r.bottom().floor() as u32).min(img.height()) {
        for x in r.left().ceil() as u32..(r.right().floor() as u32).min(img.width()) {
            let p = img.get_pixel(x, y).0;
            if (0..3).all(|k| p[k].abs_diff(c[k]) <= 8) {
                n += 1;
            }
        }
    }
    n
}

#[test]
fn over_range_stripes_and_the_compare_split_are_drawn_in_the_screen_view() {
    const MAGENTA: [u8; 3] = [255, 0, 220];
    let accent = lightlab::app::theme::ACCENT;
    let accent = [accent.r(), accent.g(), accent.b()];
    let mut h = explorer("three-lights");
    h.state_mut().state.views.world = false;
    open(&mut h, InstrumentTab::Inspector, Placement::Bottom);
    let img = h.render().expect("render");
    let screen = screen_rect(&h);
    assert_eq!(
        count_colour(&img, screen, MAGENTA),
        0,
        "no stripes outside the over-range tab"
    );
    h.state_mut().instruments.state.tab = InstrumentTab::OverRange;
    h.run();
    let img = h.render().expect("render");
    let striped = count_colour(&img, screen, MAGENTA);
    assert!(
        striped > 300,
        "the three highlights are striped in the screen view: {striped} pixels"
    );
    // The dock holds no image of its own: no stripes there.
    let dock = h.state().instruments.panel_rect().expect("dock");
    assert_eq!(count_colour(&img, dock, MAGENTA), 0);

    // The comparison: the split line is drawn across the screen view where the split says.
    for split in [0.3f32, 0.7] {
        {
            let st = &mut h.state_mut().instruments.state;
            st.tab = InstrumentTab::Compare;
            st.compare.split = split;
        }
        h.run();
        let img = h.render().expect("render");
        let x = screen.left() + screen.width() * split;
        let column = egui::Rect::from_min_max(egui::pos2(x - 2.0, screen.top()), egui::pos2(x + 2.0, screen.bottom()));
        let on_line = count_colour(&img, column, accent);
        assert!(
            on_line as f32 > screen.height() * 0.8,
            "split {split}: the line at x = {x} ({on_line} accent pixels)"
        );
        assert!(
            h.query_all_by_label_contains("textbook left of the line")
                .next()
                .is_some()
        );
    }
}

/// The texts of the labels starting with `prefix`, without it.
fn label_value(h: &Harness<'_, App>, prefix: &str) -> Vec<String> {
    h.query_all_by_label_contains(prefix)
        .filter_map(|n| n.value())
        .filter_map(|l| l.strip_prefix(prefix).map(|v| v.trim().to_string()))
        .collect()
}

#[test]
fn inspector_terms_and_over_range_give_the_same_maximum() {
    let mut h = explorer("three-lights");
    open(&mut h, InstrumentTab::OverRange, Placement::Bottom);
    let over = label_value(&h, "max ");
    assert_eq!(over.len(), 1, "one maximum in the over-range view: {over:?}");
    let over = over[0].clone();

    h.state_mut().instruments.state.tab = InstrumentTab::Terms;
    h.run();
    let strip = label_value(&h, "max ");
    assert_eq!(strip.len(), 5, "a maximum under each of the five images: {strip:?}");
    assert_eq!(strip[4], over, "the full sum's maximum in the strip");

    h.state_mut().instruments.state.tab = InstrumentTab::Inspector;
    h.run();
    h.get_by_label("Pin the brightest pixel").click();
    h.run();
    let pin = h
        .state()
        .instruments
        .state
        .inspector
        .pin
        .expect("the brightest pixel pinned");
    let r = readout::readout(&h.state().state.scene, &pin, NumberFormat::default());
    let total = r.evaluation.point.unclamped.max_element();
    assert_eq!(
        NumberFormat::default().num(total),
        over,
        "the inspector's total at the brightest pixel"
    );
    // And the inspector shows it.
    assert!(
        h.query_all_by_label_contains(&format!("= {over}")).next().is_some(),
        "the equation ends with = {over}"
    );
    assert_eq!(
        label_value(&h, "screen pixel max I = ").first().map(String::as_str),
        Some(over.as_str())
    );
}

#[test]
fn presentation_mode_shows_one_instrument_large_beside_the_object() {
    let mut h = explorer("three-lights");
    open(&mut h, InstrumentTab::Terms, Placement::Bottom);
    h.state_mut().instruments.state.in_presentation = true;
    h.key_press(egui::Key::F5);
    h.run();
    assert!(h.state().lesson.presenting);
    let panel = h
        .state()
        .instruments
        .panel_rect()
        .expect("the instrument beside the object");
    let screen = screen_rect(&h);
    assert!(panel.width() >= 400.0, "large: {panel:?}");
    assert!(
        screen.right() <= panel.left() + 0.5,
        "beside, not over: {screen:?} {panel:?}"
    );
    assert!(screen.width() >= 400.0, "the object keeps its room: {screen:?}");
    // One instrument, no tab bar: the term strip's images are there, the other tabs are not.
    assert_eq!(label_value(&h, "max ").len(), 5);
    assert!(h.query_by_label("Compare").is_none(), "the tab bar is shown");
    // Switched off, the screen view fills the window again.
    h.state_mut().instruments.state.in_presentation = false;
    h.run();
    assert!(h.state().instruments.panel_rect().is_none());
    assert!(screen_rect(&h).width() > screen.width() + 300.0);
}

/// The PNG's size and how many different colours it holds.
fn png_facts(p: &std::path::Path) -> ((u32, u32), usize) {
    let img = image::open(p)
        .unwrap_or_else(|e| panic!("{}: {e}", p.display()))
        .to_rgb8();
    let colours: std::collections::BTreeSet<[u8; 3]> = img.pixels().map(|p| p.0).collect();
    (img.dimensions(), colours.len())
}

/// Whether an image of `size` pixels is `r` (points = pixels here), give or take the pixel a
/// fractional edge rounds to.
fn about(size: (u32, u32), r: egui::Rect) -> bool {
    (size.0 as f32 - r.width()).abs() <= 1.0 && (size.1 as f32 - r.height()).abs() <= 1.0
}

#[test]
fn the_world_view_the_inspector_and_each_plot_export_as_png() {
    let d = tempfile::tempdir().expect("tempdir");
    let base = d.path().join("shot.png");
    let mut h = explorer("spotlight-attenuation");
    h.state_mut().state.export_path = base.display().to_string();
    open(&mut h, InstrumentTab::Inspector, Placement::Right);
    h.get_by_label("Pin the brightest pixel").click();
    h.run();
    h.get_by_label("Export PNG").click();
    h.run();
    let part = |h: &Harness<'_, App>, name: &str| {
        h.state()
            .instruments
            .shot_parts()
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, r)| *r)
            .unwrap_or_else(|| panic!("{name} was not drawn"))
    };
    let r = part(&h, "inspector");
    let (size, colours) = png_facts(&d.path().join("shot-inspector.png"));
    assert!(about(size, r), "the inspector as drawn: {size:?} vs {r:?}");
    assert!(
        colours > 20,
        "the diagram and the equation, not a blank: {colours} colours"
    );
    assert!(h.state().status.starts_with("Exported"), "{}", h.state().status);

    h.state_mut().instruments.state.tab = InstrumentTab::Plots;
    h.run();
    h.get_by_label("Export PNG").click();
    h.run();
    for name in ["plot-radial", "plot-angular", "plot-lobe"] {
        let (size, colours) = png_facts(&d.path().join(format!("shot-{name}.png")));
        let r = part(&h, name);
        assert!(about(size, r), "{name}: {size:?} vs {r:?}");
        assert!(colours > 10, "{name}: {colours} colours");
    }

    h.state_mut()
        .apply(lightlab::app::Action::ExportWorld(base.clone()))
        .expect("export");
    h.run();
    let w = h.state().world.rect.expect("world view");
    let (size, colours) = png_facts(&d.path().join("shot-world.png"));
    assert!(about(size, w), "the world view: {size:?} vs {w:?}");
    assert!(colours > 20, "the world view's drawing: {colours} colours");
}
