//! Scene fields named by path (`material.diffuse`, `light[0].position`), mapped onto a
//! [`Scene`]'s values. The paths are the scene file's own keys (`[material] diffuse`, the
//! first `[[light]]`'s `position`), so a teacher writes what they would write in a scene file.
//!
//! An exercise lets the student change some fields; every other one is locked. Locks are
//! enforced by value, whatever changed them: [`locked_changes`] names what a scene changed
//! that it may not, [`with_locks`] puts those fields back.

use std::fmt;

use crate::scene::Scene;
use crate::shading::{LightKind, Rgb};

/// A field of a material (`[material]` in a scene file).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MaterialField {
    /// `ka`, RGB.
    Ambient,
    /// `kd`, RGB.
    Diffuse,
    /// `ks`, RGB.
    Specular,
    /// `ke`, RGB.
    Emission,
    /// `ns`, a number ≥ 0.
    Shininess,
}

/// A field of one light (a `[[light]]` table).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum LightField {
    /// Directional, point or spot (never free: the other fields depend on it).
    Type,
    /// On or off.
    Enabled,
    /// What its position and direction are relative to: the world or the eye.
    Space,
    /// OpenGL's per-light ambient, RGB.
    Ambient,
    /// `Il` of the diffuse term, RGB.
    Diffuse,
    /// `Il` of the specular term, RGB.
    Specular,
    /// Point and spot lights: where the light is, world units.
    Position,
    /// Directional lights: where the light travels; spotlights: the cone's axis.
    Direction,
    /// Spotlights: the cone's half-angle, degrees.
    Cutoff,
    /// Spotlights: `al` of `cos^al φ`.
    Exponent,
    /// Point and spot lights: `[a0, a1, a2]` of `1/(a0 + a1·d + a2·d²)`.
    Attenuation,
}

/// A camera field (`[camera]`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum CameraField {
    /// Eye position.
    Eye,
    /// The point looked at.
    Target,
    /// Up direction.
    Up,
    /// Vertical field of view, degrees.
    FovY,
    /// Local (true) or infinite viewer.
    LocalViewer,
}

/// One field of a scene, named as in a scene file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum FieldPath {
    /// `model`: textbook or opengl.
    Model,
    /// `specular_normalisation`: none or energy.
    SpecularNormalisation,
    /// `shading`: pixel or vertex.
    Shading,
    /// `two_sided`.
    TwoSided,
    /// `background`, RGB.
    Background,
    /// `camera.*`.
    Camera(CameraField),
    /// `ambient.color`: the scene ambient `Ia`, RGB.
    Ambient,
    /// `material.*`.
    Material(MaterialField),
    /// `object`: the shape or OBJ model (never free).
    Object,
    /// `light`: the number of lights (never free).
    Lights,
    /// `light[i].*`, `i` 0-based in file order.
    Light(usize, LightField),
}

const MATERIAL: [(&str, MaterialField); 5] = [
    ("ambient", MaterialField::Ambient),
    ("diffuse", MaterialField::Diffuse),
    ("specular", MaterialField::Specular),
    ("emission", MaterialField::Emission),
    ("shininess", MaterialField::Shininess),
];

const LIGHT: [(&str, LightField); 11] = [
    ("type", LightField::Type),
    ("enabled", LightField::Enabled),
    ("space", LightField::Space),
    ("ambient", LightField::Ambient),
    ("diffuse", LightField::Diffuse),
    ("specular", LightField::Specular),
    ("position", LightField::Position),
    ("direction", LightField::Direction),
    ("cutoff", LightField::Cutoff),
    ("exponent", LightField::Exponent),
    ("attenuation", LightField::Attenuation),
];

const CAMERA: [(&str, CameraField); 5] = [
    ("eye", CameraField::Eye),
    ("target", CameraField::Target),
    ("up", CameraField::Up),
    ("fov_y", CameraField::FovY),
    ("local_viewer", CameraField::LocalViewer),
];

/// Most lights a path may index (the scene's own limit).
const MAX_LIGHT_INDEX: usize = crate::scene::MAX_LIGHTS - 1;

/// The fields named without a table (`model`, `ambient.color`), in the order the free-field
/// list gives them; `object` and `light` are never free.
const TOP: [(&str, FieldPath); 8] = [
    ("ambient.color", FieldPath::Ambient),
    ("background", FieldPath::Background),
    ("model", FieldPath::Model),
    ("specular_normalisation", FieldPath::SpecularNormalisation),
    ("shading", FieldPath::Shading),
    ("two_sided", FieldPath::TwoSided),
    ("object", FieldPath::Object),
    ("light", FieldPath::Lights),
];

/// What the free-field list accepts, in words (for error messages; docs/lesson-files.md lists
/// the same), made from the tables [`FieldPath::parse`] reads: every path that can be free.
pub fn free_fields_text() -> String {
    let material = MATERIAL.iter().map(|(n, _)| format!("material.{n}"));
    let top = TOP.iter().filter(|(_, p)| p.can_be_free()).map(|(n, _)| n.to_string());
    let camera = CAMERA.iter().map(|(n, _)| format!("camera.{n}"));
    let light = LIGHT
        .iter()
        .filter(|(_, f)| FieldPath::Light(0, *f).can_be_free())
        .map(|(n, _)| format!("light[i].{n}"));
    let all: Vec<String> = material.chain(top).chain(camera).chain(light).collect();
    format!("{} (i from 0)", all.join(", "))
}

/// A value of a field: what [`FieldPath::get`] reads and `FieldPath::set` writes, compared
/// for the locks and the hints.
#[derive(Clone, Debug, PartialEq)]
pub enum FieldValue {
    /// One number.
    Number(f64),
    /// Three numbers (a colour, a point, a direction, attenuation coefficients).
    Triple([f64; 3]),
    /// A name as a scene file spells it (`"opengl"`, `"true"`, a light's type or space), or
    /// anything else compared as a whole (the object, the light count).
    Other(String),
}

impl FieldPath {
    /// Reads a path such as `material.diffuse` or `light[0].position`; the error says what is
    /// accepted.
    pub fn parse(s: &str) -> Result<FieldPath, String> {
        let s = s.trim();
        let unknown = || {
            format!(
                "`{s}` is not a scene field; the fields are {}, object and light",
                free_fields_text()
            )
        };
        if let Some((_, p)) = TOP.iter().find(|(n, _)| *n == s) {
            return Ok(*p);
        }
        if let Some(rest) = s.strip_prefix("material.") {
            return MATERIAL
                .iter()
                .find(|(n, _)| *n == rest)
                .map(|(_, f)| FieldPath::Material(*f))
                .ok_or_else(unknown);
        }
        if let Some(rest) = s.strip_prefix("camera.") {
            return CAMERA
                .iter()
                .find(|(n, _)| *n == rest)
                .map(|(_, f)| FieldPath::Camera(*f))
                .ok_or_else(unknown);
        }
        if let Some(rest) = s.strip_prefix("light[") {
            let (index, field) = rest.split_once("].").ok_or_else(unknown)?;
            let i: usize = index
                .parse()
                .map_err(|_| format!("`{s}`: the light index `{index}` is not a whole number from 0"))?;
            if i > MAX_LIGHT_INDEX {
                return Err(format!(
                    "`{s}`: light index {i} is out of range; a scene has at most {} lights (0 to {MAX_LIGHT_INDEX})",
                    MAX_LIGHT_INDEX + 1
                ));
            }
            return LIGHT
                .iter()
                .find(|(n, _)| *n == field)
                .map(|(_, f)| FieldPath::Light(i, *f))
                .ok_or_else(unknown);
        }
        Err(unknown())
    }

    /// Whether an exercise may let the student change this field (the object, the number of
    /// lights and a light's type are always locked: the other fields depend on them).
    pub fn can_be_free(self) -> bool {
        !matches!(
            self,
            FieldPath::Object | FieldPath::Lights | FieldPath::Light(_, LightField::Type)
        )
    }

    /// The short name the lecture uses (`kd`, `ns`, `the light's position`), for hints.
    pub fn label(self) -> String {
        match self {
            FieldPath::Material(m) => match m {
                MaterialField::Ambient => "ka".into(),
                MaterialField::Diffuse => "kd".into(),
                MaterialField::Specular => "ks".into(),
                MaterialField::Emission => "ke".into(),
                MaterialField::Shininess => "ns".into(),
            },
            FieldPath::Ambient => "Ia".into(),
            FieldPath::Light(i, f) => match f {
                LightField::Position => format!("light L{i}'s position"),
                LightField::Direction => format!("light L{i}'s direction"),
                LightField::Cutoff => format!("the cutoff of L{i}"),
                LightField::Exponent => format!("the spot exponent al of L{i}"),
                LightField::Attenuation => format!("the attenuation of L{i}"),
                _ => self.to_string(),
            },
            _ => self.to_string(),
        }
    }

    /// The field's value in `scene`; `None` when the scene has no such field (a light index
    /// past its lights, a position on a directional light).
    pub fn get(self, scene: &Scene) -> Option<FieldValue> {
        use FieldValue::{Number, Other, Triple};
        let t = |v: Rgb| Triple(v.to_array());
        Some(match self {
            FieldPath::Model => Other(scene.model.name().into()),
            FieldPath::SpecularNormalisation => Other(scene.specular_normalisation.name().into()),
            FieldPath::Shading => Other(scene.shading.name().into()),
            FieldPath::TwoSided => Other(scene.two_sided.to_string()),
            FieldPath::Background => t(scene.background),
            FieldPath::Camera(c) => {
                let cam = &scene.camera;
                match c {
                    CameraField::Eye => t(cam.eye),
                    CameraField::Target => t(cam.target),
                    CameraField::Up => t(cam.up),
                    CameraField::FovY => Number(cam.fov_y),
                    CameraField::LocalViewer => Other(cam.local_viewer.to_string()),
                }
            }
            FieldPath::Ambient => t(scene.ambient),
            FieldPath::Material(m) => {
                let mat = &scene.material;
                match m {
                    MaterialField::Ambient => t(mat.ambient),
                    MaterialField::Diffuse => t(mat.diffuse),
                    MaterialField::Specular => t(mat.specular),
                    MaterialField::Emission => t(mat.emission),
                    MaterialField::Shininess => Number(mat.shininess),
                }
            }
            FieldPath::Object => Other(format!("{:?}", scene.object)),
            FieldPath::Lights => Other(scene.lights.len().to_string()),
            FieldPath::Light(i, f) => {
                let l = scene.lights.get(i)?;
                match (f, &l.kind) {
                    (LightField::Type, k) => Other(k.name().into()),
                    (LightField::Enabled, _) => Other(l.enabled.to_string()),
                    (LightField::Space, _) => Other(l.space.name().into()),
                    (LightField::Ambient, _) => t(l.ambient),
                    (LightField::Diffuse, _) => t(l.diffuse),
                    (LightField::Specular, _) => t(l.specular),
                    (LightField::Position, k) => t(k.position()?),
                    (LightField::Direction, LightKind::Directional { direction })
                    | (LightField::Direction, LightKind::Spot { direction, .. }) => t(*direction),
                    (LightField::Cutoff, LightKind::Spot { cutoff, .. }) => Number(*cutoff),
                    (LightField::Exponent, LightKind::Spot { exponent, .. }) => Number(*exponent),
                    (LightField::Attenuation, LightKind::Point { attenuation, .. })
                    | (LightField::Attenuation, LightKind::Spot { attenuation, .. }) => Triple(attenuation.0),
                    _ => return None,
                }
            }
        })
    }

    /// Copies this field's value from `from` into `to`, where both have it; true when copied.
    /// The object, the light count and a light's type are copied whole (with the light).
    pub fn copy(self, from: &Scene, to: &mut Scene) -> bool {
        match self {
            FieldPath::Model => to.model = from.model,
            FieldPath::SpecularNormalisation => to.specular_normalisation = from.specular_normalisation,
            FieldPath::Shading => to.shading = from.shading,
            FieldPath::TwoSided => to.two_sided = from.two_sided,
            FieldPath::Background => to.background = from.background,
            FieldPath::Camera(c) => {
                let (a, b) = (&from.camera, &mut to.camera);
                match c {
                    CameraField::Eye => b.eye = a.eye,
                    CameraField::Target => b.target = a.target,
                    CameraField::Up => b.up = a.up,
                    CameraField::FovY => b.fov_y = a.fov_y,
                    CameraField::LocalViewer => b.local_viewer = a.local_viewer,
                }
            }
            FieldPath::Ambient => to.ambient = from.ambient,
            FieldPath::Material(m) => {
                let (a, b) = (&from.material, &mut to.material);
                match m {
                    MaterialField::Ambient => b.ambient = a.ambient,
                    MaterialField::Diffuse => b.diffuse = a.diffuse,
                    MaterialField::Specular => b.specular = a.specular,
                    MaterialField::Emission => b.emission = a.emission,
                    MaterialField::Shininess => b.shininess = a.shininess,
                }
            }
            FieldPath::Object => to.object = from.object.clone(),
            FieldPath::Lights => to.lights = from.lights.clone(),
            FieldPath::Light(i, f) => {
                let (Some(a), Some(b)) = (from.lights.get(i), to.lights.get_mut(i)) else {
                    return false;
                };
                match f {
                    LightField::Type => *b = *a,
                    LightField::Enabled => b.enabled = a.enabled,
                    LightField::Space => b.space = a.space,
                    LightField::Ambient => b.ambient = a.ambient,
                    LightField::Diffuse => b.diffuse = a.diffuse,
                    LightField::Specular => b.specular = a.specular,
                    _ => return copy_light_kind_field(f, &a.kind, &mut b.kind),
                }
            }
        }
        true
    }
}

/// The name `v` has in `table`.
fn name_in<T: PartialEq>(table: &[(&'static str, T)], v: T) -> &'static str {
    table.iter().find(|(_, x)| *x == v).map(|(n, _)| *n).unwrap_or("?")
}

/// Copies a position, direction, cutoff, exponent or attenuation between two light kinds that
/// both have it.
fn copy_light_kind_field(f: LightField, from: &LightKind, to: &mut LightKind) -> bool {
    use LightKind::{Directional, Point, Spot};
    match (f, from, to) {
        (LightField::Position, Point { position: a, .. } | Spot { position: a, .. }, Point { position: b, .. })
        | (LightField::Position, Point { position: a, .. } | Spot { position: a, .. }, Spot { position: b, .. }) => {
            *b = *a
        }
        (
            LightField::Direction,
            Directional { direction: a } | Spot { direction: a, .. },
            Directional { direction: b } | Spot { direction: b, .. },
        ) => *b = *a,
        (LightField::Cutoff, Spot { cutoff: a, .. }, Spot { cutoff: b, .. }) => *b = *a,
        (LightField::Exponent, Spot { exponent: a, .. }, Spot { exponent: b, .. }) => *b = *a,
        (
            LightField::Attenuation,
            Point { attenuation: a, .. } | Spot { attenuation: a, .. },
            Point { attenuation: b, .. } | Spot { attenuation: b, .. },
        ) => *b = *a,
        _ => return false,
    }
    true
}

impl fmt::Display for FieldPath {
    /// The path as written in an exercise: `material.diffuse`, `light[0].position`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            FieldPath::Model => f.write_str("model"),
            FieldPath::SpecularNormalisation => f.write_str("specular_normalisation"),
            FieldPath::Shading => f.write_str("shading"),
            FieldPath::TwoSided => f.write_str("two_sided"),
            FieldPath::Background => f.write_str("background"),
            FieldPath::Camera(c) => write!(f, "camera.{}", name_in(&CAMERA, c)),
            FieldPath::Ambient => f.write_str("ambient.color"),
            FieldPath::Material(m) => write!(f, "material.{}", name_in(&MATERIAL, m)),
            FieldPath::Object => f.write_str("object"),
            FieldPath::Lights => f.write_str("light"),
            FieldPath::Light(i, l) => write!(f, "light[{i}].{}", name_in(&LIGHT, l)),
        }
    }
}

/// Every field of a scene with `lights` lights, in scene-file order.
pub fn all(lights: usize) -> Vec<FieldPath> {
    let mut v = vec![
        FieldPath::Model,
        FieldPath::SpecularNormalisation,
        FieldPath::Shading,
        FieldPath::TwoSided,
        FieldPath::Background,
    ];
    v.extend(CAMERA.iter().map(|(_, c)| FieldPath::Camera(*c)));
    v.push(FieldPath::Ambient);
    v.extend(MATERIAL.iter().map(|(_, m)| FieldPath::Material(*m)));
    v.push(FieldPath::Object);
    v.push(FieldPath::Lights);
    for i in 0..lights {
        v.extend(LIGHT.iter().map(|(_, l)| FieldPath::Light(i, *l)));
    }
    v
}

/// The fields in which `scene` differs from `start` that `free` does not list, in scene-file
/// order: what a submission changed that it may not (empty when it keeps to its fields).
pub fn locked_changes(start: &Scene, scene: &Scene, free: &[FieldPath]) -> Vec<FieldPath> {
    if start.lights.len() != scene.lights.len() {
        // Per-light comparisons mean nothing once the lights are not the same lights.
        let mut v: Vec<FieldPath> = all(0)
            .into_iter()
            .filter(|p| !free.contains(p) && p.get(start) != p.get(scene))
            .collect();
        if !v.contains(&FieldPath::Lights) {
            v.push(FieldPath::Lights);
        }
        return v;
    }
    all(start.lights.len())
        .into_iter()
        .filter(|p| !free.contains(p) && p.get(start) != p.get(scene))
        .collect()
}

/// `start` with the `free` fields taken from `scene`: `scene` with every locked field put
/// back. Equal to `scene` exactly when [`locked_changes`] is empty.
pub fn with_locks(start: &Scene, scene: &Scene, free: &[FieldPath]) -> Scene {
    let mut out = start.clone();
    for p in free {
        p.copy(scene, &mut out);
    }
    // The preset name is informational: it follows the material when the material is free.
    if free.iter().any(|p| matches!(p, FieldPath::Material(_))) && out.material == scene.material {
        out.material_preset = scene.material_preset.clone();
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    #[test]
    fn every_path_reads_back_as_written() {
        for p in all(3) {
            let text = p.to_string();
            assert_eq!(FieldPath::parse(&text), Ok(p), "{text}");
        }
        assert_eq!(
            FieldPath::parse("light[12].position"),
            Ok(FieldPath::Light(12, LightField::Position))
        );
    }

    #[test]
    fn unknown_paths_say_what_is_accepted() {
        for bad in [
            "material.kd",
            "light[x].position",
            "light[0]position",
            "lights[0].cutoff",
            "",
        ] {
            let e = FieldPath::parse(bad).unwrap_err();
            assert!(e.contains(bad) || bad.is_empty(), "{e}");
        }
        assert!(
            FieldPath::parse("light[64].cutoff")
                .unwrap_err()
                .contains("out of range")
        );
        assert!(
            FieldPath::parse("material.kd")
                .unwrap_err()
                .contains("material.diffuse")
        );
    }

    #[test]
    fn locked_changes_name_the_field_and_with_locks_puts_it_back() {
        let start = Scene::default();
        let free = [FieldPath::Material(MaterialField::Diffuse)];
        let mut s = start.clone();
        s.material.diffuse = DVec3::new(0.1, 0.2, 0.3);
        assert!(locked_changes(&start, &s, &free).is_empty());
        assert_eq!(with_locks(&start, &s, &free), s);
        s.lights[0].enabled = false;
        s.material.shininess = 3.0;
        assert_eq!(
            locked_changes(&start, &s, &free),
            vec![
                FieldPath::Material(MaterialField::Shininess),
                FieldPath::Light(0, LightField::Enabled)
            ]
        );
        let fixed = with_locks(&start, &s, &free);
        assert!(fixed.lights[0].enabled);
        assert_eq!(fixed.material.shininess, start.material.shininess);
        assert_eq!(fixed.material.diffuse, DVec3::new(0.1, 0.2, 0.3));
    }

    #[test]
    fn a_removed_light_is_a_locked_change() {
        let start = Scene::default();
        let mut s = start.clone();
        s.lights.clear();
        let free = [FieldPath::Light(0, LightField::Position)];
        assert_eq!(locked_changes(&start, &s, &free), vec![FieldPath::Lights]);
        assert_eq!(with_locks(&start, &s, &free), start);
    }

    #[test]
    fn the_object_light_count_and_type_cannot_be_free() {
        assert!(!FieldPath::Object.can_be_free());
        assert!(!FieldPath::Lights.can_be_free());
        assert!(!FieldPath::Light(0, LightField::Type).can_be_free());
        assert!(FieldPath::Light(0, LightField::Cutoff).can_be_free());
    }
}
