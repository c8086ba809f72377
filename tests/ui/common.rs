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
