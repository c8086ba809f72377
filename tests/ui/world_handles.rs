//! The world view's light handles, dragged with the pointer: the axis tip aims the spot
//! through the point under the pointer, the cone's rim moves the cutoff about 1° a point,
//! Shift-dragging the light moves it in depth; each changes the scene while the drag is still
//! going (the numbers update live). A press beside the disc grabs the light; a light the
//! exercise locks stays put and says so; the drag label names the light's space.

use egui_kittest::Harness;
use glam::DVec3;
use lightlab::app::views::light_handles::{Grab, LightPart};
use lightlab::app::world_camera::Projector;
use lightlab::app::{App, UiState, Views};
use lightlab::shading::{Attenuation, Light, LightKind, LightSpace};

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
fn drag(h: &mut Harness<'_, App>, part: LightPart, by: egui::Vec2) -> (DVec3, DVec3, f64) {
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

/// The world view's projection as last drawn.
fn projector(h: &Harness<'_, App>) -> Projector {
    let rect = h.state().world.rect.expect("the world view is drawn");
    Projector::new(&h.state().state.world_camera, rect)
}

/// Presses at `at` and moves the pointer to `to` in 5 steps; returns the spot before the
/// button is released, and drops.
fn drag_to(h: &mut Harness<'_, App>, at: egui::Pos2, to: egui::Pos2) -> (DVec3, DVec3, f64) {
    h.hover_at(at);
    h.step();
    h.drag_at(at);
    h.step();
    for k in 1..=5 {
        h.hover_at(at.lerp(to, k as f32 / 5.0));
        h.step();
    }
    let during = spot(h);
    h.drop_at(to);
    h.run();
    during
}

#[test]
fn the_aim_tip_puts_the_axis_through_the_point_under_the_pointer_on_the_object_or_in_the_lights_view_plane() {
    let mut h = harness();
    let (p0, _, c0) = spot(&h);
    let proj = projector(&h);
    // Over the sphere (the unit sphere at the origin), right of and below its centre.
    let to = proj.project(DVec3::ZERO).expect("origin").0 + egui::vec2(14.0, 10.0);
    let tip = h
        .state()
        .world_light_handle(0, LightPart::Aim)
        .expect("the tip is drawn");
    let (p1, d1, c1) = drag_to(&mut h, tip, to);
    assert_eq!((p1, c1), (p0, c0), "only the aim changes");
    // Where the ray through the pointer meets the sphere: t = b − sqrt(b² − (|o|² − 1)), b = −o·d.
    let (o, d) = proj.ray(to).expect("a ray");
    let b = -o.dot(d);
    let surface = o + d * (b - (b * b - (o.length_squared() - 1.0)).sqrt());
    assert!(surface.is_finite(), "the pointer at {to:?} is over the sphere");
    let angle = d1.angle_between(surface - p1).to_degrees();
    assert!(
        angle < 1.0,
        "the axis passes {angle:.2}° from the point under the pointer"
    );

    // Off the object, up and left of the light: the axis lies in the plane through the light
    // facing the view, and is drawn through the pointer (within 0.5° seen from the light).
    let tip = h
        .state()
        .world_light_handle(0, LightPart::Aim)
        .expect("the tip is drawn");
    let light = h.state().world_gizmo(0).expect("the light is drawn");
    let to = light + egui::vec2(-70.0, -45.0);
    let (p2, d2, _) = drag_to(&mut h, tip, to);
    let forward = (proj.camera.target - proj.camera.eye).normalize();
    assert!(
        d2.normalize().dot(forward).abs() < 1e-6,
        "in the light's view plane: {d2}"
    );
    let drawn = proj.project(p2 + d2.normalize() * 0.5).expect("axis").0 - light;
    let turn = drawn.angle() - (to - light).angle();
    let turn = turn.sin().atan2(turn.cos()).to_degrees().abs();
    assert!(turn < 0.5, "the axis is drawn {turn:.2}° off the pointer");
}

#[test]
fn the_cone_handle_moves_the_cutoff_about_a_degree_a_point() {
    let mut h = harness();
    let (p0, d0, c0) = spot(&h);
    // Outwards: from the axis tip through the rim handle.
    let tip = h.state().world_light_handle(0, LightPart::Aim).expect("tip");
    let rim = h.state().world_light_handle(0, LightPart::Cone).expect("rim");
    let out = (rim - tip).normalized();
    let (p1, d1, c1) = drag(&mut h, LightPart::Cone, out * 30.0);
    assert!((c1 - (c0 + 30.0)).abs() <= 3.0, "30 points outwards: {c0}° → {c1}°");
    assert_eq!((p1, d1), (p0, d0), "only the cutoff changes");
    let (_, _, c2) = drag(&mut h, LightPart::Cone, -out * 20.0);
    assert!((c2 - (c1 - 20.0)).abs() <= 3.0, "20 points inwards: {c1}° → {c2}°");
    assert_eq!(spot(&h).2, c2, "the cutoff stays where the drag left it");
}

#[test]
fn a_press_beside_the_disc_grabs_the_light() {
    let mut h = harness();
    let (p0, ..) = spot(&h);
    let disc = h.state().world_gizmo(0).expect("the light is drawn");
    // 12 points below-left of the disc's centre: outside the 7-point disc, inside the grab area.
    let at = disc + egui::vec2(-8.5, 8.5);
    assert!(at.distance(disc) > lightlab::app::views::world::DISC_RADIUS + 4.0);
    let camera = h.state().state.world_camera;
    drag_to(&mut h, at, at + egui::vec2(-40.0, 0.0));
    assert_ne!(spot(&h).0, p0, "the light did not move");
    assert_eq!(h.state().state.world_camera, camera, "the view orbited");
}

#[test]
fn the_drag_label_names_the_space_the_light_is_fixed_to_and_gives_its_numbers_in_it() {
    let mut h = harness();
    // Fixed to the eye, where it is now.
    let scene = h.state().state.scene.clone();
    let world = scene.lights[0];
    h.state_mut().state.scene.lights[0] = scene.light_from_world(&world, LightSpace::Eye);
    h.run();
    let at = h.state().world_gizmo(0).expect("the light is drawn");
    h.hover_at(at);
    h.step();
    h.drag_at(at);
    h.step();
    for k in 1..=3 {
        h.hover_at(at + egui::vec2(6.0 * k as f32, 0.0));
        h.step();
    }
    let label = h.state().world.label.clone().expect("a label beside the light");
    let LightKind::Spot { position: q, .. } = h.state().state.scene.lights[0].kind else {
        panic!("a spotlight")
    };
    assert_eq!(
        label,
        format!("Eye position ({:.2}, {:.2}, {:.2})", q.x, q.y, q.z),
        "the Lights tab's numbers, named"
    );
    h.drop_at(at + egui::vec2(18.0, 0.0));
    h.run();
    assert_eq!(h.state().world.label, None, "the label stays after the drag");
}

#[test]
fn a_light_the_exercise_locks_stays_put_says_locked_where_it_is_dragged_and_the_view_does_not_orbit() {
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .wgpu()
        .build_eframe(|cc| App::with_state(&cc.egui_ctx, cc.wgpu_render_state.as_ref(), UiState::default()));
    h.run();
    // Exercise 1 frees only material.diffuse: the light's position is locked.
    let dir = lightlab::lesson::shipped_dir().join("illumination-exercises");
    h.state_mut().open_lesson(&dir).expect("the exercises open");
    h.run();
    h.run();
    let (light, camera) = (h.state().state.scene.lights[0], h.state().state.world_camera);
    let at = h.state().world_gizmo(0).expect("the light is drawn");
    h.hover_at(at);
    h.step();
    h.drag_at(at);
    h.step();
    for k in 1..=4 {
        h.hover_at(at + egui::vec2(15.0 * k as f32, -5.0 * k as f32));
        h.step();
    }
    assert!(
        matches!(
            h.state().world.drag,
            Some(Grab {
                light: 0,
                locked: true,
                ..
            })
        ),
        "{:?}",
        h.state().world.drag
    );
    let label = h.state().world.label.clone().unwrap_or_default();
    assert!(label.starts_with("Locked") && label.contains("position"), "{label:?}");
    h.drop_at(at + egui::vec2(60.0, -20.0));
    h.run();
    assert_eq!(h.state().state.scene.lights[0], light, "the locked light moved");
    assert_eq!(h.state().state.world_camera, camera, "the view orbited");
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
        .world_light_handle(0, LightPart::Position)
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
        .world_light_handle(0, LightPart::Position)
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
