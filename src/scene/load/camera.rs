//! The `[camera]` table: eye, target, up, field of view, local viewer.

use glam::DVec3;
use toml::Spanned;

use super::raw::RawCamera;
use crate::scene::diagnostics::Diagnostics;
use crate::scene::{Camera, Scene, ranges};
use crate::shading::Model;

impl Diagnostics<'_> {
    pub(super) fn camera(&mut self, raw: Option<&Spanned<RawCamera>>, model: Model) -> Camera {
        let mut cam = Camera {
            local_viewer: Scene::default_local_viewer(model),
            ..Camera::default()
        };
        let Some(raw) = raw else { return cam };
        let span = raw.span();
        let r = raw.get_ref();
        if let Some(v) = &r.eye {
            cam.eye = self.vector(v, "camera.eye", false);
        }
        if let Some(v) = &r.target {
            cam.target = self.vector(v, "camera.target", false);
        }
        if let Some(v) = &r.up {
            cam.up = self.vector(v, "camera.up", true);
        }
        if let Some(v) = &r.fov_y {
            cam.fov_y = self.number(
                v,
                "camera.fov_y",
                ranges::FOV_MIN,
                ranges::FOV_MAX,
                &format!("{} to {} degrees", ranges::FOV_MIN, ranges::FOV_MAX),
            );
        }
        if let Some(b) = &r.local_viewer {
            cam.local_viewer = *b.get_ref();
        }
        let dir = cam.target - cam.eye;
        if dir == DVec3::ZERO {
            let s = r.eye.as_ref().map(|e| e.span()).unwrap_or(span);
            self.push(
                s,
                "camera.eye",
                "the eye must not be at the target (the view direction would be undefined)".into(),
            );
        } else if cam.up != DVec3::ZERO {
            let f = crate::shading::safe_normalize(dir);
            let u = crate::shading::safe_normalize(cam.up);
            if f.cross(u).length() < 1e-9 {
                let s = r.up.as_ref().map(|e| e.span()).unwrap_or(span);
                self.push(
                    s,
                    "camera.up",
                    "must not be parallel to the view direction (target − eye)".into(),
                );
            }
        }
        cam
    }
}
