//! `Scene::set_model`: switching to OpenGL brings shininess, spot exponents and cutoffs into
//! OpenGL's ranges (`scene::ranges`), keeps what is already allowed, and switching back to
//! the textbook model changes nothing but the model.

use glam::DVec3;
use lightlab::scene::{Scene, ranges};
use lightlab::shading::{Attenuation, Light, LightKind, Model};

fn spot(cutoff: f64, exponent: f64) -> Light {
    Light::white(LightKind::Spot {
        position: DVec3::new(0.0, 3.0, 0.0),
        direction: DVec3::NEG_Y,
        cutoff,
        exponent,
        attenuation: Attenuation::default(),
    })
}

fn cone(l: &Light) -> (f64, f64) {
    match l.kind {
        LightKind::Spot { cutoff, exponent, .. } => (cutoff, exponent),
        _ => panic!("not a spotlight"),
    }
}

#[test]
fn switching_to_opengl_clamps_to_its_ranges_and_back_changes_nothing_else() {
    let mut s = Scene {
        model: Model::Textbook,
        lights: vec![spot(120.0, 300.0), spot(180.0, 5.0), spot(45.0, 128.0)],
        ..Scene::default()
    };
    s.material.shininess = 500.0;
    s.set_model(Model::OpenGl);
    assert_eq!(s.model, Model::OpenGl);
    assert_eq!(s.material.shininess, ranges::EXPONENT_MAX_OPENGL);
    let cones: Vec<(f64, f64)> = s.lights.iter().map(cone).collect();
    // 120° has no cone in OpenGL: it becomes 90°; 180 ("no spotlight") and 45° stay.
    assert_eq!(cones, vec![(90.0, 128.0), (180.0, 5.0), (45.0, 128.0)]);
    let before = s.clone();
    s.set_model(Model::Textbook);
    assert_eq!(s.model, Model::Textbook);
    assert_eq!(
        Scene {
            model: Model::OpenGl,
            ..s
        },
        before
    );
}
