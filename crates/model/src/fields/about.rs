//! What the table says of each field besides its value: the values it accepts (the scene
//! loader's [`Allowed`], one definition for a file and an edit), its unit, the name a widget
//! of it shows, its tooltip and, for a choice, each choice's words. The explorer's panels draw
//! their widgets from these; the hints and the grader name fields with [`FieldPath::label`].

use super::path::{CameraField, FieldPath, LightField, MaterialField};
use crate::scene::Scene;
use crate::scene::allowed::{self, Allowed, names};
use crate::shading::{LightKind, Model};

/// One choice of a field that takes names: the scene file's spelling, the words a widget
/// shows and its tooltip.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Choice {
    /// As a scene file spells it (`"opengl"`).
    pub value: &'static str,
    /// As a widget shows it (`"OpenGL 1.x"`).
    pub text: &'static str,
    /// What it means.
    pub tip: &'static str,
}

/// The textbook `Il` widget's name: a light's diffuse and specular intensity at once.
pub const IL_LABEL: &str = "Il";
/// The textbook `Il` widget's tooltip.
pub const IL_TIP: &str = "Il: the light's intensity (diffuse and specular terms)";

const MODEL_CHOICES: [Choice; 2] = [
    Choice {
        value: "textbook",
        text: "Textbook",
        tip: "The lecture's model: Phong reflection vector R, local viewer by default, Il per light",
    },
    Choice {
        value: "opengl",
        text: "OpenGL 1.x",
        tip: "Fixed-function OpenGL: Blinn half vector H, per-light ambient, limits of 128 and 90°",
    },
];

const NORMALISATION_CHOICES: [Choice; 2] = [
    Choice {
        value: "none",
        text: "as it stands",
        tip: "The model's specular term ks·Il·cos^ns as the lecture and OpenGL write it",
    },
    Choice {
        value: "energy",
        text: "normalised",
        tip: "Times the factor that makes it send back π·ks at normal incidence, as Lambert sends back π·kd: \
              (ns+2)/2 for Phong (docs/energy.md)",
    },
];

const SHADING_CHOICES: [Choice; 3] = [
    Choice {
        value: "pixel",
        text: "Per-pixel",
        tip: "Phong shading: the normal is interpolated and the model evaluated at every pixel",
    },
    Choice {
        value: "vertex",
        text: "Per-vertex",
        tip: "Gouraud shading: the model is evaluated at the vertices and the colours interpolated (as GL 1.x)",
    },
    Choice {
        value: "flat",
        text: "Flat",
        tip: "Flat shading: the model is evaluated once per triangle, at its centroid with its face normal",
    },
];

const SPACE_CHOICES: [Choice; 2] = [
    Choice {
        value: "world",
        text: "World",
        tip: "World coordinates (GL_POSITION set after gluLookAt): the light stays put when the camera moves",
    },
    Choice {
        value: "eye",
        text: "Eye",
        tip: "Eye coordinates (GL_POSITION set before gluLookAt, under an identity modelview): x right, y up, \
              looking down −z; the light moves with the camera",
    },
];

impl FieldPath {
    /// The values the field accepts: what the scene loader checks it against and what
    /// [`FieldPath::set`] refuses outside.
    pub fn allowed(self) -> Allowed {
        use LightField as L;
        match self {
            FieldPath::Model => Allowed::Choice(names::MODEL),
            FieldPath::SpecularNormalisation => Allowed::Choice(names::SPECULAR_NORMALISATION),
            FieldPath::Shading => Allowed::Choice(names::SHADING),
            FieldPath::TwoSided => Allowed::OnOff,
            FieldPath::Background => allowed::BACKGROUND,
            FieldPath::Camera(c) => match c {
                CameraField::Eye | CameraField::Target => Allowed::Point,
                CameraField::Up => Allowed::Direction,
                CameraField::FovY => Allowed::FieldOfView,
                CameraField::LocalViewer => Allowed::OnOff,
            },
            FieldPath::Ambient => allowed::COLOUR,
            FieldPath::Material(MaterialField::Shininess) => Allowed::Exponent,
            FieldPath::Material(_) => allowed::COLOUR,
            FieldPath::Object | FieldPath::Lights => Allowed::Whole,
            FieldPath::Light(_, f) => match f {
                L::Type => Allowed::Whole,
                L::Enabled => Allowed::OnOff,
                L::Space => Allowed::Choice(names::SPACE),
                L::Ambient | L::Diffuse | L::Specular => allowed::COLOUR,
                L::Position => Allowed::Point,
                L::Direction => Allowed::Direction,
                L::Cutoff => Allowed::Cutoff,
                L::Exponent => Allowed::Exponent,
                L::Attenuation => Allowed::Attenuation,
            },
        }
    }

    /// The unit of the field's numbers, as a widget suffix (`"°"`); empty where they have
    /// none (reflectances, intensities, exponents, coordinates in world or eye units).
    pub fn unit(self) -> &'static str {
        match self {
            FieldPath::Camera(CameraField::FovY) | FieldPath::Light(_, LightField::Cutoff) => "°",
            _ => "",
        }
    }

    /// The name a widget of the field shows in `scene` (`ka`, `Ld`, `Position`; a
    /// spotlight's direction is its `Axis`).
    pub fn widget_label(self, scene: &Scene) -> &'static str {
        use LightField as L;
        match self {
            FieldPath::Model => "Model",
            FieldPath::SpecularNormalisation => "Specular",
            FieldPath::Shading => "Shading",
            FieldPath::TwoSided => "Two-sided lighting",
            FieldPath::Background => "Back",
            FieldPath::Camera(c) => match c {
                CameraField::Eye => "Eye",
                CameraField::Target => "Target",
                CameraField::Up => "Up",
                CameraField::FovY => "fovy",
                CameraField::LocalViewer => "Local viewer",
            },
            FieldPath::Ambient => "Ia",
            FieldPath::Material(m) => match m {
                MaterialField::Ambient => "ka",
                MaterialField::Diffuse => "kd",
                MaterialField::Specular => "ks",
                MaterialField::Emission => "ke",
                MaterialField::Shininess => "ns",
            },
            FieldPath::Object => "Object",
            FieldPath::Lights => "Lights",
            FieldPath::Light(i, f) => match f {
                L::Type => "Type",
                L::Enabled => "On",
                L::Space => "Fixed to",
                L::Ambient => "La",
                L::Diffuse => "Ld",
                L::Specular => "Ls",
                L::Position => "Position",
                L::Direction if is_spot(scene, i) => "Axis",
                L::Direction => "Direction",
                L::Cutoff => "Cutoff",
                L::Exponent => "Exponent",
                L::Attenuation => "f_rad",
            },
        }
    }

    /// What the field is, for a widget's tooltip, in the words of `scene`'s model.
    pub fn tip(self, scene: &Scene) -> &'static str {
        use LightField as L;
        let gl = scene.model == Model::OpenGl;
        let pick = |opengl: &'static str, textbook: &'static str| if gl { opengl } else { textbook };
        match self {
            FieldPath::Model => "The illumination model: the lecture's textbook one or fixed-function OpenGL's",
            FieldPath::SpecularNormalisation => {
                "The specular term as it stands, or normalised to the energy it sends back"
            }
            FieldPath::Shading => "Where the model is evaluated: per pixel, per vertex or once per triangle",
            FieldPath::TwoSided => "Back faces are lit with the reversed normal (GL_LIGHT_MODEL_TWO_SIDE)",
            FieldPath::Background => "Background colour",
            FieldPath::Camera(c) => match c {
                CameraField::Eye => "gluLookAt eye: where the camera is",
                CameraField::Target => "gluLookAt center: the point the camera looks at",
                CameraField::Up => "gluLookAt up: which way is up on the screen",
                CameraField::FovY => "gluPerspective fovy: vertical field of view in degrees",
                CameraField::LocalViewer => {
                    "On: V runs from each point to the eye. Off: V is the same everywhere (eye infinitely far), OpenGL's default"
                }
            },
            FieldPath::Ambient => "Scene ambient intensity (GL_LIGHT_MODEL_AMBIENT)",
            FieldPath::Material(m) => match m {
                MaterialField::Ambient => pick(
                    "GL_AMBIENT: fraction of ambient light reflected (ka)",
                    "ka: ambient reflectance",
                ),
                MaterialField::Diffuse => pick(
                    "GL_DIFFUSE: fraction scattered equally in all directions (kd)",
                    "kd: diffuse (Lambert) reflectance",
                ),
                MaterialField::Specular => pick(
                    "GL_SPECULAR: fraction reflected as the highlight (ks)",
                    "ks: specular (Phong) reflectance",
                ),
                MaterialField::Emission => pick(
                    "GL_EMISSION: light the surface gives off itself (ke)",
                    "ke: emission, added unlit",
                ),
                MaterialField::Shininess => pick(
                    "GL_SHININESS, 0 to 128: higher = smaller, sharper highlight",
                    "ns: the Phong exponent of (V·R)^ns; the slider is logarithmic (0 to 1e5), the number goes to 1e30",
                ),
            },
            FieldPath::Object => "The shape or OBJ model lit",
            FieldPath::Lights => "The lights",
            FieldPath::Light(i, f) => match f {
                L::Type => "Directional, point or spot",
                L::Enabled => "On / off",
                L::Space => "What the light moves with: where a GL program sets its GL_POSITION",
                L::Ambient => "GL_AMBIENT: ambient light this light adds wherever it reaches",
                L::Diffuse => "GL_DIFFUSE: Il of the diffuse term",
                L::Specular => "GL_SPECULAR: Il of the specular term",
                L::Position => "Where the light is, in the coordinates it is fixed to (world or eye)",
                L::Direction if is_spot(scene, i) => "The cone's axis: where the spotlight points",
                L::Direction => "Where its light travels: L = −normalize(direction)",
                L::Cutoff => "θl: the cone's half-angle in degrees; 180 = no cone",
                L::Exponent => "al of f_ang = cos^al φ: concentration towards the axis",
                L::Attenuation => "Radial attenuation 1/(a0 + a1·d + a2·d²)",
            },
        }
    }

    /// The choices of a field that takes names, in the order a widget lists them (empty for
    /// any other field). Their values are [`FieldPath::allowed`]'s names.
    pub fn choices(self) -> &'static [Choice] {
        match self {
            FieldPath::Model => &MODEL_CHOICES,
            FieldPath::SpecularNormalisation => &NORMALISATION_CHOICES,
            FieldPath::Shading => &SHADING_CHOICES,
            FieldPath::Light(_, LightField::Space) => &SPACE_CHOICES,
            _ => &[],
        }
    }
}

fn is_spot(scene: &Scene, light: usize) -> bool {
    matches!(scene.lights.get(light).map(|l| l.kind), Some(LightKind::Spot { .. }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fields::all;

    #[test]
    fn every_choice_is_one_of_the_allowed_names_in_order() {
        for f in all(1) {
            if let Allowed::Choice(names) = f.allowed() {
                let values: Vec<&str> = f.choices().iter().map(|c| c.value).collect();
                assert_eq!(values, names, "{f}");
            } else {
                assert!(f.choices().is_empty(), "{f}");
            }
        }
    }
}
