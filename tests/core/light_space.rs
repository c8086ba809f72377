//! Eye-fixed lights move with the camera: a point light at the eye (eye coordinates
//! `(0, 0, 0)`) lights a sphere the same from every orbit angle, while the same light fixed to
//! the world does not; and `space` survives a save and a load.

use glam::DVec3;
use lightlab::cpu::{RenderOptions, render};
use lightlab::scene::{self, Object, Scene, Shape};
use lightlab::shading::{Attenuation, Light, LightKind, LightSpace};

/// The sphere seen from `yaw` degrees around the y axis (the sphere's own axis, so the mesh
/// looks the same from every multiple of 360/64 degrees), lit by one point light at `at`.
fn sphere_scene(yaw: f64, space: LightSpace, at: DVec3) -> Scene {
    let mut s = Scene {
        object: Object::Shape {
            shape: Shape::Sphere,
            detail: 64,
        },
        lights: vec![Light {
            space,
            ..Light::white(LightKind::Point {
                position: at,
                attenuation: Attenuation::default(),
            })
        }],
        ..Scene::default()
    };
    let a = yaw.to_radians();
    s.camera.eye = DVec3::new(3.5 * a.sin(), 1.2, 3.5 * a.cos());
    s
}

/// (pixels differing by more than 1e-9 in any channel, by more than 0.05) between two images.
fn differing(a: &Scene, b: &Scene) -> (usize, usize, usize) {
    let mesh = lightlab::mesh::build(&a.object).unwrap();
    let opts = RenderOptions {
        width: 96,
        height: 96,
        ..Default::default()
    };
    let (ia, ib) = (render(a, &mesh, &opts), render(b, &mesh, &opts));
    let covered = ia.covered.iter().filter(|c| **c).count();
    let d = |t: f64| {
        ia.color
            .iter()
            .zip(&ib.color)
            .filter(|(p, q)| (**p - **q).abs().max_element() > t)
            .count()
    };
    (d(1e-9), d(0.05), covered)
}

/// Pixels brighter than the ambient part alone (0.2 · 0.8 ≈ 0.16): lit by the light.
fn lit(s: &Scene) -> usize {
    let mesh = lightlab::mesh::build(&s.object).unwrap();
    let opts = RenderOptions {
        width: 96,
        height: 96,
        ..Default::default()
    };
    render(s, &mesh, &opts).color.iter().filter(|c| c.x > 0.3).count()
}

#[test]
fn a_light_at_the_eye_lights_the_sphere_the_same_from_every_orbit_angle() {
    // At the eye, and beside it (up and to the right of the eye, in eye coordinates).
    for at in [DVec3::ZERO, DVec3::new(1.5, 1.0, 0.0)] {
        let base = sphere_scene(0.0, LightSpace::Eye, at);
        // It lights the sphere (read as world coordinates, at the origin, it would be inside it).
        let (_, _, covered) = differing(&base, &base);
        assert!(
            lit(&base) * 3 >= covered,
            "{at}: only {} of {covered} pixels lit",
            lit(&base)
        );
        for yaw in [45.0, 135.0, 270.0] {
            let (tiny, _, covered) = differing(&base, &sphere_scene(yaw, LightSpace::Eye, at));
            // Only pixels on a triangle edge may round the other way.
            assert!(
                tiny * 100 <= covered,
                "{at}, yaw {yaw}: {tiny} of {covered} pixels differ"
            );
            // The same light fixed to the world where the eye-fixed one first was stays there
            // as the camera orbits.
            let first = base.light_in_world(&base.lights[0]).kind.position().unwrap();
            let world = |yaw| sphere_scene(yaw, LightSpace::World, first);
            let (_, big, covered) = differing(&world(0.0), &world(yaw));
            assert!(
                big * 5 >= covered,
                "{at}, yaw {yaw}: only {big} of {covered} pixels differ (world-fixed)"
            );
        }
    }
}

#[test]
fn space_is_saved_and_loaded() {
    let mut s = sphere_scene(30.0, LightSpace::Eye, DVec3::new(0.5, 0.2, -1.0));
    s.lights.push(Light::white(LightKind::Directional {
        direction: DVec3::NEG_Y,
    }));
    let text = scene::to_toml(&s, None);
    assert!(
        text.contains("space = \"eye\"") && text.contains("space = \"world\""),
        "{text}"
    );
    let back = scene::parse(&text, std::path::Path::new("saved.toml"), None).unwrap();
    assert_eq!(back, s);
    let bad = text.replacen("space = \"eye\"", "space = \"camera\"", 1);
    let e = scene::parse(&bad, std::path::Path::new("bad.toml"), None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("light[0].space") && e.contains("\"world\", \"eye\""), "{e}");
}
