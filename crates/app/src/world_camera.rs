//! The world view's outside camera (orbiting the origin) and its projection onto the view's
//! rectangle: shared by the world view and the instruments' marker of the pinned point.

use egui::{Pos2, Rect, Vec2};
use glam::{DMat4, DVec3, DVec4};
use serde::{Deserialize, Serialize};

use lightlab_model::scene::Camera;

/// The outside camera of the world-space view (orbiting the origin).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WorldCamera {
    /// Angle around the y axis, radians.
    pub yaw: f64,
    /// Elevation above the xz plane, radians.
    pub pitch: f64,
    /// Distance from the origin, world units.
    pub distance: f64,
}

impl Default for WorldCamera {
    fn default() -> Self {
        Self {
            yaw: 0.75,
            pitch: 0.45,
            distance: 11.0,
        }
    }
}

/// World → view-rectangle projection of the outside camera.
pub struct Projector {
    /// The outside camera.
    pub camera: Camera,
    view_projection: DMat4,
    inverse: DMat4,
    right: DVec3,
    up: DVec3,
    rect: Rect,
    tan_half: f64,
}

impl Projector {
    /// The projector of `wc` drawing into `rect`.
    pub fn new(wc: &WorldCamera, rect: Rect) -> Self {
        let eye = DVec3::new(
            wc.pitch.cos() * wc.yaw.sin(),
            wc.pitch.sin(),
            wc.pitch.cos() * wc.yaw.cos(),
        ) * wc.distance;
        let cam = Camera {
            eye,
            target: DVec3::ZERO,
            up: DVec3::Y,
            fov_y: 40.0,
            local_viewer: false,
        };
        let frame = cam.frame((rect.width() / rect.height().max(1.0)) as f64, DVec3::ZERO, wc.distance);
        let right = frame.view.row(0).truncate();
        let up = frame.view.row(1).truncate();
        Self {
            camera: cam,
            view_projection: frame.view_projection,
            inverse: frame.view_projection.inverse(),
            right,
            up,
            rect,
            tan_half: (20.0f64).to_radians().tan(),
        }
    }

    /// The view's unit right vector, world space.
    pub fn right(&self) -> DVec3 {
        self.right
    }

    /// Screen position and view depth of `p`, `None` behind the camera.
    pub fn project(&self, p: DVec3) -> Option<(Pos2, f64)> {
        let c: DVec4 = self.view_projection * p.extend(1.0);
        if c.w < 1e-3 {
            return None;
        }
        let (x, y) = (c.x / c.w, c.y / c.w);
        let pos = egui::pos2(
            self.rect.left() + ((x + 1.0) * 0.5) as f32 * self.rect.width(),
            self.rect.top() + ((1.0 - y) * 0.5) as f32 * self.rect.height(),
        );
        Some((pos, c.w))
    }

    /// The view's rectangle, points.
    pub fn rect(&self) -> Rect {
        self.rect
    }

    /// The ray through the view point `p`: from the outside camera's eye, its unit direction.
    /// `None` where the projection cannot be inverted.
    pub fn ray(&self, p: Pos2) -> Option<(DVec3, DVec3)> {
        let x = (p.x - self.rect.left()) as f64 / self.rect.width().max(1.0) as f64 * 2.0 - 1.0;
        let y = 1.0 - (p.y - self.rect.top()) as f64 / self.rect.height().max(1.0) as f64 * 2.0;
        let at = |z: f64| {
            let q: DVec4 = self.inverse * DVec4::new(x, y, z, 1.0);
            q.truncate() / q.w
        };
        let dir = (at(1.0) - at(0.0)).try_normalize()?;
        Some((self.camera.eye, dir))
    }

    /// The point where the ray through the view point `p` crosses the plane through `at`
    /// facing the view (perpendicular to the outside camera's line of sight); `None` where
    /// that plane is behind the camera.
    pub fn on_view_plane(&self, p: Pos2, at: DVec3) -> Option<DVec3> {
        let (origin, dir) = self.ray(p)?;
        let forward = (self.camera.target - self.camera.eye).try_normalize()?;
        let along = dir.dot(forward);
        let t = (at - origin).dot(forward) / along;
        (along > 1e-9 && t > 0.0 && t.is_finite()).then(|| origin + dir * t)
    }

    /// The world displacement along the view direction at `at` of a pointer moved `dy` points
    /// down (negative: up, into the view), at the scale of [`Projector::unproject_delta`].
    pub fn depth_delta(&self, at: DVec3, dy: f32) -> DVec3 {
        let depth = self.project(at).map(|(_, z)| z).unwrap_or(1.0);
        let per_point = 2.0 * depth * self.tan_half / self.rect.height().max(1.0) as f64;
        let forward = (self.camera.target - self.camera.eye).normalize_or_zero();
        -forward * dy as f64 * per_point
    }

    /// The world displacement, in the view plane through `at`, of a pointer move `d`.
    pub fn unproject_delta(&self, at: DVec3, d: Vec2) -> DVec3 {
        let depth = self.project(at).map(|(_, z)| z).unwrap_or(1.0);
        let per_point = 2.0 * depth * self.tan_half / self.rect.height().max(1.0) as f64;
        (self.right * d.x as f64 - self.up * d.y as f64) * per_point
    }
}
