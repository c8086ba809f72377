//! Helpers shared by the UI tests.

use egui_kittest::Harness;
use lightlab::app::App;

/// The explorer as it starts, in a `width`×`height` window on wgpu, with the status bar's
/// render time hidden (it varies from run to run: kept out of the snapshots).
pub fn explorer(width: f32, height: f32) -> Harness<'static, App> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(width, height))
        .wgpu()
        .build_eframe(|cc| App::new(cc));
    h.state_mut().status_bar.show_timings = false;
    h
}

/// An in-memory `eframe::Storage`: what the explorer saves between runs, without a file.
#[derive(Default)]
pub struct MemoryStorage(std::collections::HashMap<String, String>);

impl eframe::Storage for MemoryStorage {
    fn get_string(&self, key: &str) -> Option<String> {
        self.0.get(key).cloned()
    }
    fn set_string(&mut self, key: &str, value: String) {
        self.0.insert(key.to_string(), value);
    }
    fn remove_string(&mut self, key: &str) {
        self.0.remove(key);
    }
    fn flush(&mut self) {}
}

/// The explorer started from the default state at 1280×800 with only the screen view and the
/// instruments shown, the dock open on `tab`.
pub fn screen_and_instruments(tab: lightlab::app::instruments::InstrumentTab) -> Harness<'static, App> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .wgpu()
        .build_eframe(|cc| {
            App::with_state(
                &cc.egui_ctx,
                cc.wgpu_render_state.as_ref(),
                lightlab::app::UiState::default(),
            )
        });
    let app = h.state_mut();
    app.state.views.command = false;
    app.state.views.world = false;
    app.instruments.state.open = true;
    app.instruments.state.tab = tab;
    h
}

/// The instruments dock alone, open on a tab, with the scene, mesh and grid it reads.
pub struct DockBench {
    pub inst: lightlab::app::instruments::Instruments,
    pub scene: lightlab::scene::Scene,
    pub mesh: lightlab::mesh::Mesh,
    pub term: lightlab::shading::Term,
}

/// The grid a dock bench's instruments read, as a 400×300 screen view would hand it over.
pub const DOCK_GRID: [u32; 2] = [400, 300];

/// A dock bench for `scene` open on `tab`, its grid [`DOCK_GRID`].
pub fn dock_bench(scene: lightlab::scene::Scene, tab: lightlab::app::instruments::InstrumentTab) -> DockBench {
    use lightlab::app::instruments::{self, Instruments};
    let mesh = lightlab::mesh::build(&scene.object).expect("mesh");
    let mut inst = Instruments::default();
    inst.state.open = true;
    inst.state.tab = tab;
    inst.set_grid(instruments::render_cache::Grid {
        scene: scene.clone(),
        all_lights: scene.clone(),
        size: DOCK_GRID,
    });
    DockBench {
        inst,
        scene,
        mesh,
        term: lightlab::shading::Term::Full,
    }
}

/// A `size` window drawing the bench's dock on wgpu, with the instruments' theme.
pub fn dock_harness(b: DockBench, size: egui::Vec2) -> Harness<'static, DockBench> {
    use lightlab::app::instruments::{self, Inputs};
    Harness::builder()
        .with_size(size)
        .wgpu()
        .with_context_setup(instruments::apply_theme)
        .build_ui_state(
            |ui, b: &mut DockBench| {
                egui::Frame::central_panel(ui.style()).show(ui, |ui| {
                    ui.set_min_size(ui.available_size());
                    let inputs = Inputs {
                        scene: &b.scene,
                        mesh: Some(&b.mesh),
                        encoding: lightlab::output::Encoding::Linear,
                    };
                    b.inst.ui(ui, inputs, &mut b.term, false);
                });
            },
            b,
        )
}
