//! The instruments in a narrow dock (the lesson room's middle column, a dock at the right):
//! the term strip wraps onto more rows, and the inspector's factors stand in a column per
//! light, so that every image, maximum, heading and number lies inside the dock's width
//! instead of being cut off at its edge.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use lightlab::app::instruments::{self, Inputs, InstrumentTab, Instruments, Pin};
use lightlab::mesh::Mesh;
use lightlab::output::Encoding;
use lightlab::scene::Scene;
use lightlab::shading::Term;

struct Dock {
    inst: Instruments,
    scene: Scene,
    mesh: Mesh,
    term: Term,
}

/// The instruments on `tab` alone in a `width`-point wide window, over the shipped
/// three-lights scene on a 400×300 grid, a point on the sphere's lit side pinned.
fn dock(tab: InstrumentTab, width: f32) -> Harness<'static, Dock> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/three-lights.toml");
    let scene = lightlab::scene::load(&path).expect("the shipped scene");
    let mesh = lightlab::mesh::build(&scene.object).expect("its mesh");
    let mut inst = Instruments::default();
    inst.state.open = true;
    inst.state.tab = tab;
    inst.set_grid(instruments::render_cache::Grid {
        scene: scene.clone(),
        all_lights: scene.clone(),
        size: [400, 300],
    });
    // The pixel a third of the way across the middle row: on the sphere, lit by every light.
    let pin: Option<Pin> = instruments::pick(&scene, &mesh, 400, 300, 150, 130);
    assert!(pin.is_some(), "a point on the object");
    inst.state.inspector.pin = pin;
    let mut h = Harness::builder()
        .with_size(egui::vec2(width, 1400.0))
        .wgpu()
        .with_context_setup(instruments::apply_theme)
        .build_ui_state(
            |ui, d: &mut Dock| {
                egui::Frame::central_panel(ui.style()).show(ui, |ui| {
                    ui.set_min_size(ui.available_size());
                    let inputs = Inputs {
                        scene: &d.scene,
                        mesh: Some(&d.mesh),
                        encoding: Encoding::Linear,
                    };
                    d.inst.ui(ui, inputs, &mut d.term, true);
                });
            },
            Dock {
                inst,
                scene,
                mesh,
                term: Term::Full,
            },
        );
    h.run();
    h
}

/// Every node whose label contains `text` lies inside the window's width.
fn inside(h: &Harness<'_, Dock>, text: &str, count: usize, width: f32) {
    let nodes: Vec<_> = h.query_all_by_label_contains(text).collect();
    assert!(nodes.len() >= count, "{count} × {text:?} drawn, found {}", nodes.len());
    for n in nodes {
        let r = n.rect();
        assert!(
            r.left() >= -0.5 && r.right() <= width + 0.5,
            "{text:?} at {r:?} is cut off by the {width}-point dock"
        );
    }
}

#[test]
fn the_term_strip_wraps_in_a_narrow_dock_and_keeps_every_image_and_maximum_inside_it() {
    for width in [300.0, 460.0, 640.0] {
        let h = dock(InstrumentTab::Terms, width);
        inside(&h, "max ", 5, width);
        for caption in ["emission ke", "ambient ka·Ia", "diffuse", "specular", "full sum"] {
            inside(&h, caption, 1, width);
        }
    }
}

#[test]
fn the_inspectors_factors_stand_in_a_column_per_light_in_a_narrow_dock_with_every_heading_inside_it() {
    for width in [360.0, 460.0, 900.0] {
        let h = dock(InstrumentTab::Inspector, width);
        for heading in ["N·L", "θ", "V·R", "φ", "f_rad", "f_ang"] {
            inside(&h, heading, 1, width);
        }
        for light in ["light 0", "light 1", "light 2"] {
            inside(&h, light, 1, width);
        }
    }
}
