//! Writing one field: [`FieldPath::set`] checks the value against the field's
//! [`FieldPath::allowed`] (the scene loader's ranges and messages) and writes it, or refuses
//! it with a [`RangeError`] and leaves the scene as it was.

use glam::DVec3;

use super::path::{CameraField, FieldPath, FieldValue, LightField, MaterialField};
use crate::scene::allowed::{self, Allowed};
use crate::scene::{Scene, Shading};
use crate::shading::{Attenuation, LightKind, LightSpace, Model, SpecularNormalisation};

/// A value a field does not accept, or a field the scene does not have.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{field}: {message}")]
pub struct RangeError {
    /// The field written.
    pub field: FieldPath,
    /// Why not, in the scene loader's words where the loader refuses the same value.
    pub message: String,
}

impl FieldPath {
    /// Writes `value` into this field of `scene`, when [`FieldPath::allowed`] takes it and the
    /// scene has the field (a position needs a point or spot light). Refused, the scene is
    /// left as it was and the error says why in the loader's words: a value the loader
    /// refuses in a file is refused here with the same message. A camera whose eye reaches
    /// its target, or whose up runs along the view, is refused as the loader refuses it.
    /// Locks are not asked here: the caller asks [`super::Locks`] first.
    pub fn set(self, scene: &mut Scene, value: FieldValue) -> Result<(), RangeError> {
        let refuse = |message: String| RangeError { field: self, message };
        let allowed = self.allowed();
        match &value {
            FieldValue::Number(x) => allowed.check_number(*x),
            FieldValue::Triple(c) => allowed.check_triple(*c),
            FieldValue::Other(s) => allowed.check_name(s),
        }
        .map_err(refuse)?;
        if allowed == Allowed::Whole {
            return Err(refuse(allowed.describe()));
        }
        if self.get(scene).is_none() {
            return Err(refuse(match self {
                FieldPath::Light(i, _) if i >= scene.lights.len() => {
                    format!("the scene has {} lights (0 to {})", scene.lights.len(), scene.lights.len().saturating_sub(1))
                }
                _ => "this light has no such field (a directional light has no position, attenuation or cone; a point light no direction or cone)".into(),
            }));
        }
        let before = scene.camera;
        write(self, scene, &value);
        if let FieldPath::Camera(_) = self
            && let Some((_, message)) = allowed::camera_problem(&scene.camera)
        {
            scene.camera = before;
            return Err(refuse(message.into()));
        }
        Ok(())
    }
}

/// Writes a checked `value` of the shape `field` takes into a field `scene` has.
fn write(field: FieldPath, scene: &mut Scene, value: &FieldValue) {
    let number = match value {
        FieldValue::Number(x) => *x,
        _ => 0.0,
    };
    let triple = match value {
        FieldValue::Triple(c) => DVec3::from_array(*c),
        _ => DVec3::ZERO,
    };
    let name = match value {
        FieldValue::Other(s) => s.as_str(),
        _ => "",
    };
    match field {
        FieldPath::Model => scene.set_model(if name == Model::OpenGl.name() {
            Model::OpenGl
        } else {
            Model::Textbook
        }),
        FieldPath::SpecularNormalisation => {
            if let Some(n) = SpecularNormalisation::ALL.into_iter().find(|n| n.name() == name) {
                scene.specular_normalisation = n;
            }
        }
        FieldPath::Shading => {
            if let Some(s) = Shading::ALL.into_iter().find(|s| s.name() == name) {
                scene.shading = s;
            }
        }
        FieldPath::TwoSided => scene.two_sided = name == "true",
        FieldPath::Background => scene.background = triple,
        FieldPath::Camera(c) => {
            let cam = &mut scene.camera;
            match c {
                CameraField::Eye => cam.eye = triple,
                CameraField::Target => cam.target = triple,
                CameraField::Up => cam.up = triple,
                CameraField::FovY => cam.fov_y = number,
                CameraField::LocalViewer => cam.local_viewer = name == "true",
            }
        }
        FieldPath::Ambient => scene.ambient = triple,
        FieldPath::Material(m) => {
            let mat = &mut scene.material;
            match m {
                MaterialField::Ambient => mat.ambient = triple,
                MaterialField::Diffuse => mat.diffuse = triple,
                MaterialField::Specular => mat.specular = triple,
                MaterialField::Emission => mat.emission = triple,
                MaterialField::Shininess => mat.shininess = number,
            }
        }
        FieldPath::Object | FieldPath::Lights => {}
        FieldPath::Light(i, f) => {
            let Some(l) = scene.lights.get_mut(i) else { return };
            match (f, &mut l.kind) {
                (LightField::Type, _) => {}
                (LightField::Enabled, _) => l.enabled = name == "true",
                (LightField::Space, _) => {
                    l.space = if name == LightSpace::Eye.name() {
                        LightSpace::Eye
                    } else {
                        LightSpace::World
                    }
                }
                (LightField::Ambient, _) => l.ambient = triple,
                (LightField::Diffuse, _) => l.diffuse = triple,
                (LightField::Specular, _) => l.specular = triple,
                (LightField::Position, LightKind::Point { position, .. } | LightKind::Spot { position, .. }) => {
                    *position = triple
                }
                (LightField::Direction, LightKind::Directional { direction } | LightKind::Spot { direction, .. }) => {
                    *direction = triple
                }
                (LightField::Cutoff, LightKind::Spot { cutoff, .. }) => *cutoff = number,
                (LightField::Exponent, LightKind::Spot { exponent, .. }) => *exponent = number,
                (
                    LightField::Attenuation,
                    LightKind::Point { attenuation, .. } | LightKind::Spot { attenuation, .. },
                ) => *attenuation = Attenuation(triple.to_array()),
                _ => {}
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fields::all;

    #[test]
    fn every_field_takes_back_its_own_value() {
        let mut scene = Scene::default();
        scene.lights[0].kind = LightKind::Spot {
            position: DVec3::new(1.0, 2.0, 3.0),
            direction: DVec3::NEG_Y,
            cutoff: 30.0,
            exponent: 4.0,
            attenuation: Attenuation([1.0, 0.5, 0.25]),
        };
        for f in all(1) {
            let Some(v) = f.get(&scene) else { continue };
            let mut s = scene.clone();
            match f.allowed() {
                Allowed::Whole => assert!(f.set(&mut s, v).is_err(), "{f}"),
                _ => {
                    f.set(&mut s, v).unwrap_or_else(|e| panic!("{e}"));
                    assert_eq!(s, scene, "{f}");
                }
            }
        }
    }

    #[test]
    fn a_write_changes_its_field_alone() {
        let scene = Scene::default();
        let mut s = scene.clone();
        let kd = FieldPath::Material(MaterialField::Diffuse);
        kd.set(&mut s, FieldValue::Triple([0.1, 0.2, 0.3]))
            .expect("kd takes it");
        assert_eq!(s.material.diffuse, DVec3::new(0.1, 0.2, 0.3));
        assert_eq!(crate::fields::locked_changes(&scene, &s, &[]), vec![kd]);
        let model = FieldPath::Model;
        model.set(&mut s, FieldValue::Other("opengl".into())).expect("a model");
        assert_eq!(s.model, Model::OpenGl);
    }

    #[test]
    fn a_refused_value_leaves_the_scene_as_it_was() {
        let scene = Scene::default();
        let mut s = scene.clone();
        let e = FieldPath::Material(MaterialField::Shininess)
            .set(&mut s, FieldValue::Number(-1.0))
            .unwrap_err();
        assert!(e.message.contains("out of range"), "{e}");
        let eye = FieldPath::Camera(CameraField::Eye);
        let e = eye
            .set(&mut s, FieldValue::Triple(scene.camera.target.to_array()))
            .unwrap_err();
        assert!(e.message.contains("must not be at the target"), "{e}");
        // The default light is a point light: it has no direction.
        let d = FieldPath::Light(0, LightField::Direction);
        assert!(d.set(&mut s, FieldValue::Triple([0.0, -1.0, 0.0])).is_err());
        assert!(
            FieldPath::Light(3, LightField::Diffuse)
                .set(&mut s, FieldValue::Triple([1.0; 3]))
                .is_err()
        );
        assert_eq!(s, scene);
    }
}
