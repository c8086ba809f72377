use glam::{DMat4, DVec3};
use serde::{Deserialize, Serialize};

/// A perspective camera. World space is right-handed with y up; the image's x runs right and
/// y down; depth is mapped to `[0, 1]` (wgpu / Direct3D convention).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Camera {
    /// Eye position, world units.
    pub eye: DVec3,
    /// The point looked at (the view's centre).
    pub target: DVec3,
    /// Approximate up direction; must not be parallel to `target − eye`.
    pub up: DVec3,
    /// Vertical field of view in degrees, `(0, 180)`.
    pub fov_y: f64,
    /// Local viewer: `V` runs from each point to the eye. When false `V` is the unit vector
    /// from target to eye everywhere (OpenGL's infinite viewer).
    pub local_viewer: bool,
}

impl Default for Camera {
    fn default() -> Self {
        Self {
            eye: DVec3::new(0.0, 0.0, 3.5),
            target: DVec3::ZERO,
            up: DVec3::Y,
            fov_y: 40.0,
            local_viewer: true,
        }
    }
}

/// The matrices and clip planes for one image.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    pub view: DMat4,
    pub projection: DMat4,
    /// `projection · view`: world → clip space.
    pub view_projection: DMat4,
    pub near: f64,
    pub far: f64,
}

impl Camera {
    /// Unit vector from target to eye (the infinite viewer's `V`).
    pub fn view_direction(&self) -> DVec3 {
        crate::shading::safe_normalize(self.eye - self.target)
    }

    /// The world → eye transform (`gluLookAt`'s matrix): the eye at the origin, x right, y up,
    /// looking down −z.
    pub fn view_matrix(&self) -> DMat4 {
        glam::dcamera::rh::view::look_at_mat4(self.eye, self.target, self.up)
    }

    /// The eye → world transform, the inverse of [`Camera::view_matrix`]: where a light given in
    /// eye coordinates (OpenGL's `GL_POSITION` under an identity modelview) is in the world.
    /// It is a rigid motion (rotation and translation), so it keeps lengths and angles.
    pub fn eye_to_world(&self) -> DMat4 {
        self.view_matrix().inverse()
    }

    /// Near and far planes that enclose a bounding sphere (`center`, `radius`) with margin;
    /// the near plane lies in `[far·1e-4, far/2]`.
    pub fn clip_planes(&self, center: DVec3, radius: f64) -> (f64, f64) {
        let dist = (self.eye - center).length();
        let far = (dist + 2.0 * radius).max(1e-3);
        // Never closer than far·1e-4 (camera inside the object), and never so close to `far`
        // that the projection degenerates (an object 1e20 away whose radius is below f64's
        // resolution at that distance).
        let near = (dist - 2.0 * radius).max(far * 1e-4).min(far * 0.5);
        (near, far)
    }

    /// View and projection for an image of the given aspect ratio (width / height) showing an
    /// object in the bounding sphere (`center`, `radius`).
    pub fn frame(&self, aspect: f64, center: DVec3, radius: f64) -> Frame {
        let (near, far) = self.clip_planes(center, radius);
        let view = self.view_matrix();
        let projection = glam::dcamera::rh::proj::directx::perspective(self.fov_y.to_radians(), aspect, near, far);
        Frame {
            view,
            projection,
            view_projection: projection * view,
            near,
            far,
        }
    }
}
