//! `Scene::set_model`: switching models keeps every value. Shininess, spot exponents and
//! cutoffs that OpenGL refuses stay as they are (listed by `ranges::beyond_opengl`), so that
//! switching back restores the scene exactly; a scene file keeps them too.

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
fn switching_to_opengl_and_back_keeps_every_value() {
    let mut s = Scene {
        model: Model::Textbook,
        lights: vec![spot(120.0, 300.0), spot(180.0, 5.0), spot(45.0, 128.0)],
        ..Scene::default()
    };
    s.material.shininess = 500.0;
    let textbook = s.clone();
    s.set_model(Model::OpenGl);
    assert_eq!(s.model, Model::OpenGl);
    assert_eq!(s.material.shininess, 500.0);
    let cones: Vec<(f64, f64)> = s.lights.iter().map(cone).collect();
    assert_eq!(cones, vec![(120.0, 300.0), (180.0, 5.0), (45.0, 128.0)]);
    // What OpenGL would refuse: the shininess, light 0's exponent and cutoff; 180 and 128 are its own.
    let beyond: Vec<(Option<usize>, &str)> = ranges::beyond_opengl(&s).iter().map(|b| (b.light, b.gl_name)).collect();
    assert_eq!(
        beyond,
        vec![
            (None, "GL_SHININESS"),
            (Some(0), "GL_SPOT_EXPONENT"),
            (Some(0), "GL_SPOT_CUTOFF")
        ]
    );
    // Saved and loaded as an OpenGL scene, nothing is lost either.
    let back = lightlab::scene::parse(
        &lightlab::scene::to_toml(&s, None),
        std::path::Path::new("s.toml"),
        None,
    )
    .unwrap();
    assert_eq!(back, s);
    s.set_model(Model::Textbook);
    assert_eq!(s, textbook);
}
