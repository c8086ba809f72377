//! The scene: everything one image depends on. This plain data is at once the scene file
//! format (TOML, see docs/scene-files.md), the explorer's editable state and the renderers' input.

pub mod allowed;
mod camera;
pub mod diagnostics;
mod error;
#[cfg(test)]
mod gl_position_tests;
mod load;
pub mod locate;
pub mod presets;
pub mod ranges;
mod write;

use std::borrow::Cow;
use std::path::PathBuf;

use glam::DVec3;
use serde::{Deserialize, Serialize};

pub use allowed::Allowed;
pub use camera::{Camera, Frame};
pub use error::{Problem, SceneError};
pub use load::{load, load_in, parse, parse_in};
pub use write::{save_atomic, to_toml};

use crate::shading::{Light, LightKind, LightSpace, Lighting, Material, Model, Rgb, SpecularNormalisation, Viewer};

/// Per-pixel (Phong shading: the normal is interpolated and renormalised, the model is
/// evaluated at each pixel), per-vertex (Gouraud: evaluated at the vertices, clamped, and
/// the colours interpolated, as fixed-function OpenGL did) or flat (evaluated once per
/// triangle, at its centroid with its face normal: see [`crate::mesh::Face`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Shading {
    #[default]
    Pixel,
    Vertex,
    Flat,
}

impl Shading {
    /// Every mode, in the order the explorer lists them.
    pub const ALL: [Shading; 3] = [Shading::Pixel, Shading::Vertex, Shading::Flat];

    /// The scene-file value (`shading = "…"`).
    pub fn name(self) -> &'static str {
        match self {
            Shading::Pixel => "pixel",
            Shading::Vertex => "vertex",
            Shading::Flat => "flat",
        }
    }
}

/// A built-in parametric shape, centred on the origin, within radius 1.5 (the plane) or 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Shape {
    /// Unit sphere; `detail` = segments around (rings = detail/2).
    Sphere,
    /// Torus in the xy plane around the z axis (as GLUT's), ring radius 0.7, tube radius 0.3; `detail` = segments around the ring.
    Torus,
    /// Cube of side 1.2 with flat faces; `detail` = subdivisions of each face edge.
    Cube,
    /// Square of side 2 in the xz plane facing +y; `detail` = subdivisions of each edge.
    Plane,
    /// Capped cylinder along y, radius 0.6, height 1.4; `detail` = segments around.
    Cylinder,
}

impl Shape {
    pub const ALL: [Shape; 5] = [Shape::Sphere, Shape::Torus, Shape::Cube, Shape::Plane, Shape::Cylinder];

    pub fn name(self) -> &'static str {
        match self {
            Shape::Sphere => "sphere",
            Shape::Torus => "torus",
            Shape::Cube => "cube",
            Shape::Plane => "plane",
            Shape::Cylinder => "cylinder",
        }
    }

    /// Allowed `detail` range.
    pub fn detail_range(self) -> (u32, u32) {
        match self {
            Shape::Sphere | Shape::Torus | Shape::Cylinder => (4, 1024),
            Shape::Cube | Shape::Plane => (1, 512),
        }
    }

    /// Default `detail`.
    pub fn default_detail(self) -> u32 {
        match self {
            Shape::Sphere | Shape::Torus => 64,
            Shape::Cylinder => 48,
            Shape::Cube => 8,
            Shape::Plane => 32,
        }
    }
}

/// What is lit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Object {
    Shape {
        shape: Shape,
        detail: u32,
    },
    /// A Wavefront OBJ file, scaled to fit the unit sphere; normals are generated where the
    /// file has none. The path is resolved (relative paths against the scene file's folder).
    Obj {
        path: PathBuf,
    },
}

impl Default for Object {
    fn default() -> Self {
        Object::Shape {
            shape: Shape::Sphere,
            detail: Shape::Sphere.default_detail(),
        }
    }
}

/// One complete scene.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Scene {
    pub model: Model,
    /// Whether the specular term is normalised (`specular_normalisation`, default `"none"`:
    /// the lecture's term as it stands); see [`crate::shading::specular_factor`].
    #[serde(default)]
    pub specular_normalisation: SpecularNormalisation,
    pub shading: Shading,
    /// Back faces lit with the reversed normal (OpenGL's `GL_LIGHT_MODEL_TWO_SIDE`).
    pub two_sided: bool,
    /// Colour of pixels the object does not cover, linear RGB in `[0, 1]`.
    pub background: Rgb,
    pub camera: Camera,
    /// Scene ambient intensity `Ia`, linear RGB ≥ 0.
    pub ambient: Rgb,
    pub material: Material,
    /// The preset the material started from, if any (informational; the numbers rule).
    pub material_preset: Option<String>,
    pub object: Object,
    pub lights: Vec<Light>,
}

/// `kind` with its position taken through `m` as a point and its direction as a vector.
fn transform_kind(kind: &LightKind, m: &glam::DMat4) -> LightKind {
    match *kind {
        LightKind::Directional { direction } => LightKind::Directional {
            direction: m.transform_vector3(direction),
        },
        LightKind::Point { position, attenuation } => LightKind::Point {
            position: m.transform_point3(position),
            attenuation,
        },
        LightKind::Spot {
            position,
            direction,
            cutoff,
            exponent,
            attenuation,
        } => LightKind::Spot {
            position: m.transform_point3(position),
            direction: m.transform_vector3(direction),
            cutoff,
            exponent,
            attenuation,
        },
    }
}

/// Most lights a scene may hold (the GPU renderer's uniform array).
pub const MAX_LIGHTS: usize = 64;

impl Default for Scene {
    /// One white point light up and to the left of a white-ish sphere, textbook model.
    fn default() -> Self {
        Self {
            model: Model::Textbook,
            specular_normalisation: SpecularNormalisation::None,
            shading: Shading::Pixel,
            two_sided: false,
            background: Rgb::ZERO,
            camera: Camera::default(),
            ambient: Rgb::splat(0.2),
            material: Material {
                specular: Rgb::splat(0.5),
                shininess: 32.0,
                ..Material::default()
            },
            material_preset: None,
            object: Object::default(),
            lights: vec![Light::white(crate::shading::LightKind::Point {
                position: DVec3::new(-2.0, 2.0, 2.0),
                attenuation: Default::default(),
            })],
        }
    }
}

impl Scene {
    /// `light` as a world-fixed light for this scene's camera: an eye-fixed light's position
    /// and direction are taken from eye to world coordinates ([`Camera::eye_to_world`]); a
    /// world-fixed light is returned as it is.
    pub fn light_in_world(&self, light: &Light) -> Light {
        match light.space {
            LightSpace::World => *light,
            LightSpace::Eye => Light {
                kind: transform_kind(&light.kind, &self.camera.eye_to_world()),
                space: LightSpace::World,
                ..*light
            },
        }
    }

    /// The world-fixed light `world` given in `space` for this scene's camera: the inverse of
    /// [`Scene::light_in_world`] (what a drag in the world view writes back).
    pub fn light_from_world(&self, world: &Light, space: LightSpace) -> Light {
        match space {
            LightSpace::World => Light { space, ..*world },
            LightSpace::Eye => Light {
                kind: transform_kind(&world.kind, &self.camera.view_matrix()),
                space,
                ..*world
            },
        }
    }

    /// The scene with every light world-fixed, as the renderers and the evaluation read it
    /// (see [`Scene::light_in_world`]); the scene itself when all its lights are world-fixed.
    pub fn in_world(&self) -> Cow<'_, Scene> {
        if self.lights.iter().all(|l| l.space == LightSpace::World) {
            return Cow::Borrowed(self);
        }
        let mut s = self.clone();
        s.lights = self.lights.iter().map(|l| self.light_in_world(l)).collect();
        Cow::Owned(s)
    }

    /// The light-model part of the scene, as the shading core wants it. Its lights are the
    /// scene's own: call it on [`Scene::in_world`] when any may be eye-fixed.
    pub fn lighting(&self) -> Lighting<'_> {
        Lighting {
            model: self.model,
            specular_normalisation: self.specular_normalisation,
            ambient: self.ambient,
            two_sided: self.two_sided,
            lights: &self.lights,
        }
    }

    /// The viewer as the shading core wants it.
    pub fn viewer(&self) -> Viewer {
        Viewer {
            eye: self.camera.eye,
            direction: self.camera.view_direction(),
            local: self.camera.local_viewer,
        }
    }

    /// Switches the scene to `model`, keeping every value: a shininess, spot exponent or cutoff
    /// that OpenGL would refuse stays as it is ([`ranges::beyond_opengl`] lists them, the
    /// explorer marks them and says what OpenGL would do), so that switching back restores the
    /// scene exactly.
    pub fn set_model(&mut self, model: Model) {
        self.model = model;
    }

    /// The default for `local_viewer` in each model: the lecture's V runs to the eye (local),
    /// OpenGL's default is the infinite viewer.
    pub fn default_local_viewer(model: Model) -> bool {
        model == Model::Textbook
    }
}
