//! The `[camera]` table: eye, target, up, field of view, local viewer.

use toml::Spanned;

use super::raw::RawCamera;
use crate::scene::allowed::{self, Allowed, CameraKey};
use crate::scene::diagnostics::Diagnostics;
use crate::scene::{Camera, Scene};
use crate::shading::Model;

impl Diagnostics<'_> {
    pub(super) fn camera(&mut self, raw: Option<&Spanned<RawCamera>>, model: Model) -> Camera {
        let mut cam = Camera {
            local_viewer: Scene::default_local_viewer(model),
            ..Camera::default()
        };
        let Some(raw) = raw else { return cam };
        let span = raw.span();
        let problems_before = self.problems.len();
        let r = raw.get_ref();
        if let Some(v) = &r.eye {
            cam.eye = self.vector(v, "camera.eye", Allowed::Point);
        }
        if let Some(v) = &r.target {
            cam.target = self.vector(v, "camera.target", Allowed::Point);
        }
        if let Some(v) = &r.up {
            cam.up = self.vector(v, "camera.up", Allowed::Direction);
        }
        if let Some(v) = &r.fov_y {
            cam.fov_y = self.number(v, "camera.fov_y", Allowed::FieldOfView);
        }
        if let Some(b) = &r.local_viewer {
            cam.local_viewer = *b.get_ref();
        }
        // A camera as a whole is judged when its values are each allowed (a refused eye
        // reads as the origin, which is no reason to say it sits on the target).
        let whole = (self.problems.len() == problems_before).then(|| allowed::camera_problem(&cam));
        match whole.flatten() {
            Some((CameraKey::Eye, message)) => {
                let s = r.eye.as_ref().map(|e| e.span()).unwrap_or(span);
                self.push(s, "camera.eye", message.into());
            }
            Some((CameraKey::Up, message)) => {
                let s = r.up.as_ref().map(|e| e.span()).unwrap_or(span);
                self.push(s, "camera.up", message.into());
            }
            None => {}
        }
        cam
    }
}
