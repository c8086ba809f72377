//! The Lights tab: World ↔ Eye keeps the light where it is (its numbers converted to the other
//! space), and Add light places each new light in the world view's sight, clear of the camera
//! gizmo, its label and the other lights.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use glam::DVec3;
use lightlab::app::world_camera::Projector;
use lightlab::app::{App, Tab};
use lightlab::shading::{Attenuation, Light, LightKind, LightSpace};

use crate::common;

/// The explorer on the Lights tab with `light` alone in a scene whose camera is turned and
/// moved off the axes (so that eye coordinates differ from world ones in every component).
fn lights_tab(light: Light) -> Harness<'static, App> {
    let mut h = common::explorer(1280.0, 800.0);
    let s = &mut h.state_mut().state;
    s.tab = Tab::Lights;
    s.scene.camera.eye = DVec3::new(2.0, 1.5, 3.0);
    s.scene.camera.target = DVec3::new(0.2, -0.1, 0.3);
    s.scene.lights = vec![light];
    s.selected_light = 0;
    h.run();
    h
}

/// The light's position (point, spot) and direction (spot, directional), world coordinates.
fn where_in_world(h: &Harness<'_, App>) -> (Option<DVec3>, Option<DVec3>) {
    let scene = &h.state().state.scene;
    match scene.light_in_world(&scene.lights[0]).kind {
        LightKind::Point { position, .. } => (Some(position), None),
        LightKind::Spot {
            position, direction, ..
        } => (Some(position), Some(direction)),
        LightKind::Directional { direction } => (None, Some(direction)),
    }
}

fn close(a: Option<DVec3>, b: Option<DVec3>) -> bool {
    match (a, b) {
        (Some(a), Some(b)) => (a - b).length() < 1e-9,
        (None, None) => true,
        _ => false,
    }
}

#[test]
fn world_to_eye_and_back_keeps_each_kind_of_light_where_it_is() {
    let attenuation = Attenuation::default();
    let kinds = [
        LightKind::Point {
            position: DVec3::new(-1.5, 2.0, 1.0),
            attenuation,
        },
        LightKind::Spot {
            position: DVec3::new(1.0, 2.5, -0.5),
            direction: DVec3::new(-0.4, -1.0, 0.3),
            cutoff: 30.0,
            exponent: 2.0,
            attenuation,
        },
        LightKind::Directional {
            direction: DVec3::new(0.3, -1.0, -0.6),
        },
    ];
    for kind in kinds {
        let mut h = lights_tab(Light::white(kind));
        let world = where_in_world(&h);
        let numbers = h.state().state.scene.lights[0].kind;
        for (to, name) in [(LightSpace::Eye, "Eye"), (LightSpace::World, "World")] {
            h.get_by_label(&format!("L0 fixed to {name}")).click();
            h.run();
            let light = h.state().state.scene.lights[0];
            assert_eq!(light.space, to, "{} → {name}", kind.name());
            let now = where_in_world(&h);
            assert!(
                close(now.0, world.0) && close(now.1, world.1),
                "{} → {name}: the light moved in the world from {world:?} to {now:?}",
                kind.name()
            );
            if to == LightSpace::Eye {
                assert_ne!(light.kind, numbers, "{}: the numbers are the eye's", kind.name());
            }
        }
    }
}

#[test]
fn add_light_places_each_new_light_in_the_world_views_sight_clear_of_the_camera_and_the_other_lights() {
    for lesson in [false, true] {
        let mut h = common::explorer(1280.0, 800.0);
        h.run();
        if lesson {
            // The lesson room: the world view shares the middle column with the screen view.
            h.state_mut().open_shipped_lesson().expect("the shipped lesson");
            h.run();
        }
        h.state_mut().state.tab = Tab::Lights;
        h.run();
        let at = if lesson { "in a lesson" } else { "by default" };
        for n in h.state().state.scene.lights.len()..lightlab::app::panels::lights::MAX_UI_LIGHTS {
            h.get_by_label("Add light").click();
            h.run();
            let app = h.state();
            assert_eq!(app.state.scene.lights.len(), n + 1, "{at}: light {n} added");
            assert_eq!(app.state.selected_light, n, "{at}: the new light is selected");
            let rect = app.world.rect.expect("the world view is drawn");
            let proj = Projector::new(&app.state.world_camera, rect);
            let disc = app.world_gizmo(n).expect("the new light is drawn");
            assert!(
                rect.shrink(24.0).contains(disc),
                "{at}: L{n} at {disc:?} is not well inside the world view {rect:?}"
            );
            let eye = proj.project(app.state.scene.camera.eye).expect("the eye is drawn").0;
            assert!(
                disc.distance(eye) >= 50.0,
                "{at}: L{n} is drawn {:.0} points from the camera's eye (its label is within 30)",
                disc.distance(eye)
            );
            for k in 0..n {
                let other = app.world_gizmo(k).expect("drawn");
                assert!(
                    disc.distance(other) >= 30.0,
                    "{at}: L{n} is drawn {:.0} points from L{k}",
                    disc.distance(other)
                );
            }
            // It lights the side of the object the camera sees.
            let LightKind::Point { position, .. } = app.state.scene.lights[n].kind else {
                panic!("a point light")
            };
            let cam = app.state.scene.camera;
            assert!(
                (position - cam.target).dot(cam.eye - cam.target) > 0.0,
                "{at}: L{n} at {position} is behind the object"
            );
        }
        h.get_by_label("Add light").click();
        h.run();
        assert_eq!(
            h.state().state.scene.lights.len(),
            8,
            "{at}: a ninth light from the tab"
        );
    }
}
