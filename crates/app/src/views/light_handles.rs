//! The world view's light handles: what of a light can be grabbed (its position, a spotlight's
//! aim and the edge of its cone) and what a drag of each does, and where a new light goes.
//! Pure geometry on one light, in world coordinates: the view converts an eye-fixed light to
//! the world and back.

use egui::{Pos2, Vec2};
use glam::DVec3;

use crate::world_camera::Projector;
use lightlab_model::fields::FieldPath;
use lightlab_model::fields::LightField;
use lightlab_model::mesh::Mesh;
use lightlab_model::shading::{FalloffSolve, Light, LightKind, falloff_radius, solve_falloff};

/// Distance from the origin at which a directional light's gizmo is drawn.
pub const DIRECTIONAL_HANDLE: f64 = 3.0;

/// Where a light's gizmo is grabbed: its position, or for a directional light the point at
/// [`DIRECTIONAL_HANDLE`] it shines from.
pub fn handle(light: &Light) -> DVec3 {
    match light.kind {
        LightKind::Directional { direction } => -direction.try_normalize().unwrap_or(DVec3::NEG_Z) * DIRECTIONAL_HANDLE,
        LightKind::Point { position, .. } | LightKind::Spot { position, .. } => position,
    }
}

/// Moves light `light`'s handle by `delta` (world units).
pub fn move_light(light: &mut Light, delta: DVec3) {
    let limit = 1e6;
    match &mut light.kind {
        LightKind::Directional { direction } => {
            let h = -direction.try_normalize().unwrap_or(DVec3::NEG_Z) * DIRECTIONAL_HANDLE + delta;
            if let Some(n) = h.try_normalize() {
                *direction = -n * direction.length().max(1e-6);
            }
        }
        LightKind::Point { position, .. } | LightKind::Spot { position, .. } => {
            *position = (*position + delta).clamp(DVec3::splat(-limit), DVec3::splat(limit));
        }
    }
}

/// Length of a spotlight's drawn axis, world units: its aim handle is at its tip, and its cone
/// is drawn as the ring at this distance.
pub const SPOT_AXIS: f64 = 1.0;
/// The largest cutoff a cone drag gives, degrees: the ring is drawn below 89°.
pub const CONE_MAX: f64 = 88.0;
/// The smallest cutoff a cone drag gives, degrees.
pub const CONE_MIN: f64 = 0.5;
/// How much a cone drag changes the cutoff, degrees per point the pointer moves outwards
/// (from the axis tip towards the rim handle, as drawn).
pub const CONE_DEGREES_PER_POINT: f64 = 1.0;

/// A grabbable part of a light.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightPart {
    /// The light itself (a directional light's handle at its distance): a drag moves it in
    /// the view plane, with Shift in depth (pointer up: away from the outside camera).
    Position,
    /// The tip of a spotlight's axis: a drag turns the spot so that its axis passes through
    /// the point under the pointer (see [`aim_target`]).
    Aim,
    /// A point on the rim of a spotlight's cone: a drag widens or narrows the cutoff,
    /// [`CONE_DEGREES_PER_POINT`] a point.
    Cone,
    /// The outline of a positional light's attenuation sphere (where `f_rad` is the chosen
    /// level): a drag solves for `a1` or `a2` so that the level lies at the dragged distance.
    Falloff,
}

impl LightPart {
    /// The field of light `light` that a drag of this part changes (a directional light's
    /// handle changes its direction).
    pub fn field(self, light: usize, kind: &LightKind) -> FieldPath {
        FieldPath::Light(
            light,
            match (self, kind) {
                (LightPart::Position, LightKind::Directional { .. }) | (LightPart::Aim, _) => LightField::Direction,
                (LightPart::Position, _) => LightField::Position,
                (LightPart::Cone, _) => LightField::Cutoff,
                (LightPart::Falloff, _) => LightField::Attenuation,
            },
        )
    }
}

/// The light being dragged and by which part.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Grab {
    /// Index of the light in the scene.
    pub light: usize,
    /// What of it is dragged.
    pub part: LightPart,
    /// The open exercise locks what this part changes: the drag changes nothing and says so.
    pub locked: bool,
}

/// The pointer during a drag, in the world view.
#[derive(Clone, Copy)]
pub struct Pointer<'a> {
    /// Where it is, points.
    pub at: Pos2,
    /// How far it moved since the last frame, points.
    pub delta: Vec2,
    /// Shift is held: a position moves along the line of sight.
    pub depth: bool,
    /// The object's mesh, world coordinates (what the aim tip aims at under the pointer).
    pub object: Option<&'a Mesh>,
}

/// The spot axis (unit) and a unit vector across it, for a spot's aim and cone handles.
fn spot_frame(direction: DVec3) -> (DVec3, DVec3) {
    let axis = direction.try_normalize().unwrap_or(DVec3::NEG_Z);
    (axis, axis.any_orthonormal_vector())
}

/// Where each part of `light` (world space) is grabbed.
pub fn handles(light: &Light) -> Vec<(LightPart, DVec3)> {
    let mut out = vec![(LightPart::Position, handle(light))];
    if let LightKind::Spot {
        position,
        direction,
        cutoff,
        ..
    } = light.kind
    {
        let (axis, across) = spot_frame(direction);
        out.push((LightPart::Aim, position + axis * SPOT_AXIS));
        if cutoff < 89.0 {
            let r = SPOT_AXIS * cutoff.to_radians().tan();
            out.push((LightPart::Cone, position + axis * SPOT_AXIS + across * r));
        }
    }
    out
}

/// The point a spotlight at `position` aims through when its tip is dragged to the view point
/// `at`: where the ray through `at` first meets `object` (world coordinates) when it does,
/// otherwise where it crosses the plane through the light that faces the view. `None` where
/// neither is in front of the outside camera.
pub fn aim_target(proj: &Projector, at: Pos2, position: DVec3, object: Option<&Mesh>) -> Option<DVec3> {
    let on_object = object.and_then(|m| {
        let (origin, dir) = proj.ray(at)?;
        lightlab_teach::readout::ray_hit(m, origin, dir)
    });
    on_object.or_else(|| proj.on_view_plane(at, position))
}

/// Turns spotlight `light` so that its axis passes through `target` (world coordinates),
/// keeping the length of its direction; nothing changes where `target` is at its position or
/// the light is not a spotlight.
pub fn aim_at(light: &mut Light, target: DVec3) {
    if let LightKind::Spot {
        position, direction, ..
    } = &mut light.kind
        && let Some(n) = (target - *position).try_normalize()
    {
        *direction = n * direction.length().max(1e-6);
    }
}

/// Applies the pointer's move (`pointer`) on `part` of `light` (world space), seen through
/// `proj`: the position follows the pointer in the view plane (with Shift along the line of
/// sight), the aim tip turns the axis through the point under the pointer, the rim changes
/// the cutoff by [`CONE_DEGREES_PER_POINT`] for each point moved outwards.
pub fn drag(light: &mut Light, part: LightPart, proj: &Projector, pointer: &Pointer<'_>) {
    let Some(&(_, at)) = handles(light).iter().find(|(p, _)| *p == part) else {
        return;
    };
    let d = pointer.delta;
    match part {
        LightPart::Position => {
            let delta = if pointer.depth {
                proj.depth_delta(at, d.y)
            } else {
                proj.unproject_delta(at, d)
            };
            move_light(light, delta);
        }
        LightPart::Aim => {
            if let LightKind::Spot { position, .. } = light.kind
                && let Some(target) = aim_target(proj, pointer.at, position, pointer.object)
            {
                aim_at(light, target);
            }
        }
        LightPart::Cone => {
            if let LightKind::Spot {
                position,
                direction,
                cutoff,
                ..
            } = &mut light.kind
            {
                let (axis, _) = spot_frame(*direction);
                let tip = proj.project(*position + axis * SPOT_AXIS).map(|(p, _)| p);
                let rim = proj.project(at).map(|(p, _)| p);
                // Outwards as drawn; along x where the rim is drawn on the tip.
                let out = match (tip, rim) {
                    (Some(t), Some(r)) if t.distance(r) > 2.0 => (r - t).normalized(),
                    _ => Vec2::X,
                };
                let change = d.dot(out) as f64 * CONE_DEGREES_PER_POINT;
                *cutoff = (cutoff.clamp(CONE_MIN, CONE_MAX) + change).clamp(CONE_MIN, CONE_MAX);
            }
        }
        // The sphere's drag needs its level and what it solves for: see drag_falloff.
        LightPart::Falloff => {}
    }
}

/// A positional light's attenuation sphere at `level`: its centre and radius (world units),
/// where [`lightlab_model::shading::radial_attenuation`] equals `level` ([`falloff_radius`]); `None` for
/// a directional light and where `f_rad` never falls to `level`.
pub fn falloff_sphere(light: &Light, level: f64) -> Option<(DVec3, f64)> {
    let position = light.kind.position()?;
    let a = light.kind.attenuation()?;
    Some((position, falloff_radius(a.0, level)?))
}

/// Where the attenuation sphere is grabbed: on its outline, `right` (the view's unit right
/// vector) of its centre.
pub fn falloff_handle(light: &Light, level: f64, right: DVec3) -> Option<DVec3> {
    let (c, r) = falloff_sphere(light, level)?;
    Some(c + right * r)
}

/// A pointer move `d` (points) of the attenuation sphere's handle, seen through `proj`: the
/// sphere's new radius is the distance from the light to the moved handle, and `solve`'s
/// coefficient is solved for it ([`solve_falloff`], at most `max`), the other two kept. Nothing
/// changes where no coefficient in range gives that radius.
pub fn drag_falloff(light: &mut Light, level: f64, solve: FalloffSolve, proj: &Projector, d: egui::Vec2, max: f64) {
    let Some(at) = falloff_handle(light, level, proj.right()) else {
        return;
    };
    let Some(position) = light.kind.position() else {
        return;
    };
    let r = (at + proj.unproject_delta(at, d) - position).length();
    if let LightKind::Point { attenuation, .. } | LightKind::Spot { attenuation, .. } = &mut light.kind
        && let Some(a) = solve_falloff(attenuation.0, level, r, solve, max)
    {
        attenuation.0 = a;
    }
}

/// How far inside the world view a new light's gizmo is drawn, points (its label is on its
/// upper right).
pub const NEW_LIGHT_MARGIN: f32 = 36.0;
/// How far a new light's gizmo is drawn from the camera's eye, its label and frustum and the
/// other lights' handles when there is room, points.
pub const NEW_LIGHT_CLEAR: f32 = 70.0;

/// Where a new light of `scene` goes, seen through `proj`: around the scene camera's target,
/// on the side the camera sees (so that it lights what the screen view shows), drawn at least
/// [`NEW_LIGHT_MARGIN`] points inside the view and [`NEW_LIGHT_CLEAR`] points from the scene
/// camera's eye, its label and its frustum and from every other light's handles. The first
/// candidate (2 units up, 45° round the target from the camera's side, then others round it)
/// that is that clear;
/// where none is, the clearest one inside the view; where none is inside the view, the first.
/// `scene`'s lights are read in world coordinates.
pub fn new_light_position(scene: &lightlab_model::scene::Scene, proj: &Projector) -> DVec3 {
    let cam = &scene.camera;
    let target = cam.target;
    let back = (cam.eye - target).try_normalize().unwrap_or(DVec3::Z);
    let azimuth = back.x.atan2(back.z);
    let mut candidates = Vec::new();
    for (height, radius) in [(2.0, 3.0), (1.2, 2.6), (2.8, 3.6), (0.6, 3.2), (3.4, 2.4)] {
        for turn in [45.0f64, -45.0, 80.0, -80.0, 20.0, -20.0, 120.0, -120.0] {
            let a = azimuth + turn.to_radians();
            candidates.push(target + DVec3::new(radius * a.sin(), height, radius * a.cos()));
        }
    }
    // What a new light's gizmo should keep clear of, on screen.
    let mut obstacles: Vec<Pos2> = Vec::new();
    let eye = proj.project(cam.eye).map(|(p, _)| p);
    if let Some(e) = eye {
        obstacles.push(e);
        // The label sits behind the eye, away from the frustum; the frustum before it.
        if let Some((t, _)) = proj.project(target) {
            let d = if (t - e).length() > 1.0 {
                (t - e).normalized()
            } else {
                egui::vec2(1.0, -1.0).normalized()
            };
            obstacles.push(e - d * 20.0);
        }
        if let Some(f) = (target - cam.eye).try_normalize()
            && let Some((p, _)) = proj.project(cam.eye + f * 0.7)
        {
            obstacles.push(p);
        }
    }
    for l in &scene.lights {
        let l = scene.light_in_world(l);
        obstacles.extend(
            handles(&l)
                .into_iter()
                .filter_map(|(_, at)| proj.project(at).map(|(p, _)| p)),
        );
    }
    let inside = proj.rect().shrink(NEW_LIGHT_MARGIN);
    let clearance = |p: Pos2| obstacles.iter().map(|o| o.distance(p)).fold(f32::INFINITY, f32::min);
    let seen_side = |c: &DVec3| (*c - target).dot(back) > 0.0;
    let mut best: Option<(f32, DVec3)> = None;
    for c in &candidates {
        let Some((p, _)) = proj.project(*c) else { continue };
        if !inside.contains(p) {
            continue;
        }
        let clear = clearance(p).min(NEW_LIGHT_CLEAR) + if seen_side(c) { 0.0 } else { -NEW_LIGHT_CLEAR };
        if clear >= NEW_LIGHT_CLEAR {
            return *c;
        }
        if best.is_none_or(|(b, _)| clear > b) {
            best = Some((clear, *c));
        }
    }
    best.map_or(candidates[0], |(_, c)| c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world_camera::WorldCamera;
    use lightlab_model::shading::Attenuation;

    fn spot() -> Light {
        Light::white(LightKind::Spot {
            position: DVec3::new(0.0, 2.0, 0.0),
            direction: DVec3::NEG_Y,
            cutoff: 30.0,
            exponent: 2.0,
            attenuation: Attenuation::default(),
        })
    }

    fn proj() -> Projector {
        let rect = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(400.0, 300.0));
        Projector::new(&WorldCamera::default(), rect)
    }

    /// The cone handle lies on the rim: at the axis tip plus tan(cutoff) across.
    #[test]
    fn the_cone_handle_is_on_the_rim() {
        let h = handles(&spot());
        let (_, cone) = h
            .iter()
            .find(|(p, _)| *p == LightPart::Cone)
            .copied()
            .expect("cone handle");
        let (axis, across) = spot_frame(DVec3::NEG_Y);
        let want = DVec3::new(0.0, 1.0, 0.0) + across * 30f64.to_radians().tan();
        assert!((cone - want).length() < 1e-12 && axis == DVec3::NEG_Y, "{cone}");
    }

    fn pointer(at: Pos2, delta: Vec2, object: Option<&Mesh>) -> Pointer<'_> {
        Pointer {
            at,
            delta,
            depth: false,
            object,
        }
    }

    fn spot_parts(l: &Light) -> (DVec3, DVec3, f64) {
        match l.kind {
            LightKind::Spot {
                position,
                direction,
                cutoff,
                ..
            } => (position, direction, cutoff),
            _ => unreachable!("a spotlight"),
        }
    }

    /// 20 points outwards (tip → rim as drawn) widen the cutoff by 20 × 1°; 12 inwards narrow
    /// it by 12°; a move across the rim leaves it.
    #[test]
    fn a_cone_drag_moves_the_cutoff_one_degree_a_point_outwards() {
        let p = proj();
        let mut l = spot();
        let (_, cone) = handles(&l)[2];
        let out = p.project(cone).expect("on screen").0 - p.project(DVec3::new(0.0, 1.0, 0.0)).expect("tip").0;
        let out = out.normalized();
        drag(&mut l, LightPart::Cone, &p, &pointer(Pos2::ZERO, out * 20.0, None));
        assert!((spot_parts(&l).2 - 50.0).abs() < 1e-4, "{}", spot_parts(&l).2);
        drag(&mut l, LightPart::Cone, &p, &pointer(Pos2::ZERO, -out * 12.0, None));
        assert!((spot_parts(&l).2 - 38.0).abs() < 1e-4, "{}", spot_parts(&l).2);
        drag(
            &mut l,
            LightPart::Cone,
            &p,
            &pointer(Pos2::ZERO, out.rot90() * 15.0, None),
        );
        assert!((spot_parts(&l).2 - 38.0).abs() < 1e-3, "{}", spot_parts(&l).2);
        drag(&mut l, LightPart::Cone, &p, &pointer(Pos2::ZERO, out * 500.0, None));
        assert_eq!(spot_parts(&l).2, CONE_MAX);
    }

    /// Off the object, the aim tip dragged to a view point turns the axis into the plane through
    /// the light facing the view, drawn through that point: seen from the light's disc, the
    /// axis and the pointer lie within 0.1° of one another.
    #[test]
    fn an_aim_drag_off_the_object_puts_the_axis_through_the_pointer_in_the_lights_view_plane() {
        let p = proj();
        let forward = (p.camera.target - p.camera.eye).normalize();
        for at in [
            egui::pos2(330.0, 40.0),
            egui::pos2(60.0, 90.0),
            egui::pos2(380.0, 280.0),
        ] {
            let mut l = spot();
            drag(&mut l, LightPart::Aim, &p, &pointer(at, Vec2::ZERO, None));
            let (position, direction, _) = spot_parts(&l);
            assert!((direction.length() - 1.0).abs() < 1e-12, "{direction}");
            assert!(direction.dot(forward).abs() < 1e-9, "in the view plane: {direction}");
            let light = p.project(position).expect("light").0;
            let axis = p.project(position + direction * 0.5).expect("axis").0 - light;
            let angle = axis.angle() - (at - light).angle();
            let angle = angle.sin().atan2(angle.cos()).to_degrees().abs();
            assert!(angle < 0.1, "{angle}° between the axis and the pointer at {at:?}");
        }
    }

    /// Over the object, the aim tip dragged to a view point aims the axis at the surface point
    /// under it: within 1° of where the ray through the pointer meets the unit sphere (the mesh
    /// is the default detail's tessellation of it).
    #[test]
    fn an_aim_drag_over_the_object_aims_the_axis_at_the_surface_point_under_the_pointer() {
        let p = proj();
        let mesh = lightlab_model::mesh::build(&lightlab_model::scene::Object::default()).expect("the sphere");
        let center = p.project(DVec3::ZERO).expect("origin").0;
        for at in [center, center + egui::vec2(12.0, -6.0), center + egui::vec2(-9.0, 10.0)] {
            let mut l = spot();
            drag(&mut l, LightPart::Aim, &p, &pointer(at, Vec2::ZERO, Some(&mesh)));
            let (position, direction, _) = spot_parts(&l);
            // The ray meets the unit sphere at t = b − sqrt(b² − (|o|² − 1)), b = −o·d.
            let (o, d) = p.ray(at).expect("ray");
            let b = -o.dot(d);
            let t = b - (b * b - (o.length_squared() - 1.0)).sqrt();
            assert!(t.is_finite(), "the pointer at {at:?} is over the sphere");
            let surface = o + d * t;
            let angle = direction.angle_between(surface - position).to_degrees();
            assert!(angle < 1.0, "{angle}° between the axis and the point under {at:?}");
        }
    }

    /// Dragging the position with Shift moves it along the view direction only.
    #[test]
    fn a_shift_drag_moves_the_position_along_the_line_of_sight() {
        let p = proj();
        let mut l = spot();
        let before = handle(&l);
        let shifted = Pointer {
            depth: true,
            ..pointer(Pos2::ZERO, egui::vec2(0.0, -25.0), None)
        };
        drag(&mut l, LightPart::Position, &p, &shifted);
        let moved = handle(&l) - before;
        let forward = (p.camera.target - p.camera.eye).normalize();
        assert!(
            moved.dot(forward) > 0.05 && (moved - forward * moved.dot(forward)).length() < 1e-12,
            "{moved}"
        );
    }
}
