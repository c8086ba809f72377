//! The world view's spotlight handles, dragged with the pointer: the axis tip turns the spot,
//! the cone's rim widens its cutoff, Shift-dragging the light moves it in depth; each changes
//! the scene while the drag is still going (the numbers update live).

use egui_kittest::Harness;
use glam::DVec3;
use lightlab::app::views::light_handles::Part;
use lightlab::app::{App, UiState, Views};
use lightlab::shading::{Attenuation, Light, LightKind};

fn harness() -> Harness<'static, App> {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .wgpu()
        .build_eframe(|cc| App::with_state(&cc.egui_ctx, cc.wgpu_render_state.as_ref(), UiState::default()));
    h.state_mut().state.views = Views {
        screen: false,
        world: true,
        command: false,
    };
    h.state_mut().state.scene.lights = vec![Light::white(LightKind::Spot {
        position: DVec3::new(-1.5, 2.0, 1.5),
        direction: DVec3::new(1.5, -2.0, -1.5),
        cutoff: 25.0,
        exponent: 2.0,
        attenuation: Attenuation::default(),
    })];
    h.run();
    h
}

fn spot(h: &Harness<'_, App>) -> (DVec3, DVec3, f64) {
    match h.state().state.scene.lights[0].kind {
        LightKind::Spot {
            position,
            direction,
            cutoff,
            ..
        } => (position, direction, cutoff),
        _ => panic!("still a spotlight"),
    }
}

/// Presses at `part`'s handle and moves the pointer by `by` in 5 steps; returns the spot as it
/// is before the button is released, and drops.
fn drag(h: &mut Harness<'_, App>, part: Part, by: egui::Vec2) -> (DVec3, DVec3, f64) {
    let at = h.state().world_light_handle(0, part).expect("handle on screen");
    h.hover_at(at);
    h.step();
    h.drag_at(at);
    h.step();
    for k in 1..=5 {
        h.hover_at(at + by * (k as f32 / 5.0));
        h.step();
    }
    let during = spot(h);
    h.drop_at(at + by);
    h.run();
    assert_eq!(h.state().world.drag, None);
    during
}

#[test]
fn the_aim_handle_turns_the_spot() {
    let mut h = harness();
    let (p0, d0, c0) = spot(&h);
    let (p1, d1, c1) = drag(&mut h, Part::Aim, egui::vec2(60.0, 0.0));
    let turned = d0.normalize().dot(d1.normalize()).acos().to_degrees();
    assert!(turned > 5.0, "the spot turned {turned:.2}° ({d0} → {d1})");
    assert_eq!((p1, c1), (p0, c0), "only the aim changes");
}

#[test]
fn the_cone_handle_changes_the_cutoff() {
    let mut h = harness();
    let (p0, d0, c0) = spot(&h);
    // Outwards: from the axis tip through the rim handle.
    let tip = h.state().world_light_handle(0, Part::Aim).expect("tip");
    let rim = h.state().world_light_handle(0, Part::Cone).expect("rim");
    let out = (rim - tip).normalized();
    let (p1, d1, c1) = drag(&mut h, Part::Cone, out * 40.0);
    assert!(c1 > c0 + 5.0, "the cutoff widened: {c0} → {c1}");
    assert_eq!((p1, d1), (p0, d0), "only the cutoff changes");
    let (_, _, c2) = drag(&mut h, Part::Cone, -out * 60.0);
    let c_end = spot(&h).2;
    assert!(c2 < c1 - 5.0 && c_end == c2, "the cutoff narrowed: {c1} → {c2}");
}

#[test]
fn shift_drags_the_light_in_depth() {
    let mut h = harness();
    let (p0, ..) = spot(&h);
    let eye = |h: &Harness<'_, App>| {
        let wc = &h.state().state.world_camera;
        DVec3::new(
            wc.pitch.cos() * wc.yaw.sin(),
            wc.pitch.sin(),
            wc.pitch.cos() * wc.yaw.cos(),
        ) * wc.distance
    };
    let e = eye(&h);
    let at = h
        .state()
        .world_light_handle(0, Part::Position)
        .expect("light on screen");
    h.hover_at(at);
    h.step();
    h.drag_at(at);
    h.step();
    h.event(egui::Event::ModifiersChanged(egui::Modifiers::SHIFT));
    for k in 1..=5 {
        h.hover_at(at + egui::vec2(0.0, -8.0 * k as f32));
        h.step();
    }
    h.drop_at(at + egui::vec2(0.0, -40.0));
    h.event(egui::Event::ModifiersChanged(egui::Modifiers::NONE));
    h.run();
    let (p1, ..) = spot(&h);
    let (d0, d1) = ((p0 - e).length(), (p1 - e).length());
    assert!(
        d1 > d0 + 0.2,
        "pushed away from the world camera: {d0:.3} → {d1:.3} ({p0} → {p1})"
    );
    // Along the line of sight: where the light is drawn hardly moves.
    let now = h
        .state()
        .world_light_handle(0, Part::Position)
        .expect("light on screen");
    assert!(now.distance(at) < 12.0, "{at:?} → {now:?}");
}

/// With the attenuation spheres on (Plots tab), a point light's sphere is where f_rad = ½
/// (a = [1, 0.5, 0]: d = 2); dragging its outline outwards solves for a1 only (the sphere grows,
/// so a1 falls), a0 and a2 kept bit for bit, and the new sphere is where f_rad = ½ again.
/// Without the spheres there is nothing to grab there.
#[test]
fn dragging_the_attenuation_sphere_solves_for_a1_and_keeps_the_others() {
    use lightlab::shading::{falloff_radius, radial_attenuation};
    let mut h = harness();
    h.state_mut().state.scene.lights = vec![Light::white(LightKind::Point {
        position: DVec3::new(-1.0, 1.0, 1.0),
        attenuation: Attenuation([1.0, 0.5, 0.0]),
    })];
    h.run();
    assert!(
        h.state().world_falloff_handle(0).is_some(),
        "the handle's place is known"
    );
    let a = |h: &Harness<'_, App>| match h.state().state.scene.lights[0].kind {
        LightKind::Point { attenuation, .. } => attenuation.0,
        _ => panic!("still a point light"),
    };
    let pull = |h: &mut Harness<'_, App>| {
        let at = h.state().world_falloff_handle(0).expect("handle");
        h.hover_at(at);
        h.step();
        h.drag_at(at);
        h.step();
        for k in 1..=5 {
            h.hover_at(at + egui::vec2(8.0 * k as f32, 0.0));
            h.step();
        }
        h.drop_at(at + egui::vec2(40.0, 0.0));
        h.run();
    };
    // Off: the drag orbits the outside camera and leaves the light alone.
    pull(&mut h);
    assert_eq!(a(&h), [1.0, 0.5, 0.0]);
    h.state_mut().instruments.state.falloff.show = true;
    h.run();
    assert_eq!(falloff_radius(a(&h), 0.5), Some(2.0));
    pull(&mut h);
    let b = a(&h);
    assert_eq!(
        (b[0].to_bits(), b[2].to_bits()),
        (1f64.to_bits(), 0f64.to_bits()),
        "{b:?}"
    );
    assert!(b[1] < 0.5 && b[1] > 0.0, "a1 solved for a larger sphere: {b:?}");
    let r = falloff_radius(b, 0.5).expect("a sphere");
    assert!(
        r > 2.0 && (radial_attenuation(b, r) / 0.5 - 1.0).abs() < 1e-12,
        "{b:?}: r = {r}"
    );
}
