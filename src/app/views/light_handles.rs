//! The world view's light handles: what of a light can be grabbed (its position, a spotlight's
//! aim and the edge of its cone) and what a drag of each does. Pure geometry on one light,
//! in world coordinates: the view converts an eye-fixed light to the world and back.

use glam::DVec3;

use crate::app::world_camera::Projector;
use crate::shading::{FalloffSolve, Light, LightKind, falloff_radius, solve_falloff};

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

/// A grabbable part of a light.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    /// The light itself (a directional light's handle at its distance): a drag moves it in
    /// the view plane, with Shift in depth (pointer up: away from the outside camera).
    Position,
    /// The tip of a spotlight's axis: a drag turns the spot to aim through it.
    Aim,
    /// A point on the rim of a spotlight's cone: a drag widens or narrows the cutoff.
    Cone,
    /// The outline of a positional light's attenuation sphere (where `f_rad` is the chosen
    /// level): a drag solves for `a1` or `a2` so that the level lies at the dragged distance.
    Falloff,
}

/// The light being dragged and by which part.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Grab {
    /// Index of the light in the scene.
    pub light: usize,
    /// What of it is dragged.
    pub part: Part,
}

/// The spot axis (unit) and a unit vector across it, for a spot's aim and cone handles.
fn spot_frame(direction: DVec3) -> (DVec3, DVec3) {
    let axis = direction.try_normalize().unwrap_or(DVec3::NEG_Z);
    (axis, axis.any_orthonormal_vector())
}

/// Where each part of `light` (world space) is grabbed.
pub fn handles(light: &Light) -> Vec<(Part, DVec3)> {
    let mut out = vec![(Part::Position, handle(light))];
    if let LightKind::Spot {
        position,
        direction,
        cutoff,
        ..
    } = light.kind
    {
        let (axis, across) = spot_frame(direction);
        out.push((Part::Aim, position + axis * SPOT_AXIS));
        if cutoff < 89.0 {
            let r = SPOT_AXIS * cutoff.to_radians().tan();
            out.push((Part::Cone, position + axis * SPOT_AXIS + across * r));
        }
    }
    out
}

/// Applies a pointer move `d` (points) of `part` to `light` (world space), seen through `proj`;
/// `depth`: the position moves along the view direction instead (Shift held).
pub fn drag(light: &mut Light, part: Part, proj: &Projector, d: egui::Vec2, depth: bool) {
    let Some(&(_, at)) = handles(light).iter().find(|(p, _)| *p == part) else {
        return;
    };
    match part {
        Part::Position => {
            let delta = if depth {
                proj.depth_delta(at, d.y)
            } else {
                proj.unproject_delta(at, d)
            };
            move_light(light, delta);
        }
        Part::Aim => {
            if let LightKind::Spot {
                position, direction, ..
            } = &mut light.kind
                && let Some(n) = (at + proj.unproject_delta(at, d) - *position).try_normalize()
            {
                *direction = n * direction.length().max(1e-6);
            }
        }
        Part::Cone => {
            if let LightKind::Spot {
                position,
                direction,
                cutoff,
                ..
            } = &mut light.kind
            {
                let (axis, _) = spot_frame(*direction);
                let to = at + proj.unproject_delta(at, d) - *position;
                // The cone through the dragged point: its angle from the axis.
                let along = to.dot(axis);
                let off = (to - axis * along).length();
                if along > 1e-9 || off > 1e-9 {
                    *cutoff = off.atan2(along).to_degrees().clamp(CONE_MIN, CONE_MAX);
                }
            }
        }
        // The sphere's drag needs its level and what it solves for: see drag_falloff.
        Part::Falloff => {}
    }
}

/// A positional light's attenuation sphere at `level`: its centre and radius (world units),
/// where [`crate::shading::radial_attenuation`] equals `level` ([`falloff_radius`]); `None` for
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::world_camera::WorldCamera;
    use crate::shading::Attenuation;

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
        let (_, cone) = h.iter().find(|(p, _)| *p == Part::Cone).copied().expect("cone handle");
        let (axis, across) = spot_frame(DVec3::NEG_Y);
        let want = DVec3::new(0.0, 1.0, 0.0) + across * 30f64.to_radians().tan();
        assert!((cone - want).length() < 1e-12 && axis == DVec3::NEG_Y, "{cone}");
    }

    #[test]
    fn an_outward_cone_drag_widens_the_cutoff_and_an_aim_drag_turns_the_spot() {
        let p = proj();
        let mut l = spot();
        let (_, cone) = handles(&l)[2];
        let out = p.project(cone).expect("on screen").0 - p.project(DVec3::new(0.0, 1.0, 0.0)).expect("tip").0;
        drag(&mut l, Part::Cone, &p, out.normalized() * 20.0, false);
        let LightKind::Spot { cutoff, .. } = l.kind else {
            unreachable!()
        };
        assert!(cutoff > 31.0 && cutoff <= CONE_MAX, "{cutoff}");
        drag(&mut l, Part::Aim, &p, egui::vec2(30.0, 0.0), false);
        let LightKind::Spot { direction, .. } = l.kind else {
            unreachable!()
        };
        assert!(
            (direction.length() - 1.0).abs() < 1e-12 && direction.dot(DVec3::NEG_Y) < 0.999,
            "{direction}"
        );
        // Dragging the position with Shift moves it along the view direction only.
        let before = handle(&l);
        drag(&mut l, Part::Position, &p, egui::vec2(0.0, -25.0), true);
        let moved = handle(&l) - before;
        let forward = (p.camera.target - p.camera.eye).normalize();
        assert!(
            moved.dot(forward) > 0.05 && (moved - forward * moved.dot(forward)).length() < 1e-12,
            "{moved}"
        );
    }
}
