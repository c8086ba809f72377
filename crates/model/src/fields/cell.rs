//! The cells: every number of the scene that the command view shows, each one channel or
//! coordinate of a scene field. How to read it from the scene, how to write it back (keeping
//! the scene valid), which fields that write changes ([`Cell::writes`], what the locks ask),
//! how it is edited ([`CellSpec`]) and its explanation.

use glam::DVec3;

use super::path::{CameraField, FieldPath, LightField, MaterialField};
use super::tutor_cells::{self, CellSpec};
use crate::scene::{Scene, ranges};
use crate::shading::{Attenuation, LightKind, Model};

/// A cell: one editable number of the scene. A light's cells carry the light's index, a
/// colour's or a vector's the channel / coordinate (0 = x or red … 3 = w).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Cell {
    /// `GL_POSITION` `(x, y, z, w)`; w = 0 is a directional light (xyz = −direction).
    LightPos(usize, usize),
    /// `GL_AMBIENT` of a light.
    LightAmbient(usize, usize),
    /// `GL_DIFFUSE` of a light (`Il` of the diffuse term).
    LightDiffuse(usize, usize),
    /// `GL_SPECULAR` of a light (`Il` of the specular term).
    LightSpecular(usize, usize),
    /// The textbook `Il`: diffuse and specular intensity at once.
    LightColor(usize, usize),
    /// `GL_SPOT_DIRECTION`.
    SpotDir(usize, usize),
    /// `GL_SPOT_EXPONENT`.
    SpotExponent(usize),
    /// `GL_SPOT_CUTOFF`.
    SpotCutoff(usize),
    /// Constant (0), linear (1), quadratic (2) attenuation.
    Atten(usize, usize),
    /// Material `ka`.
    MatAmbient(usize),
    /// Material `kd`.
    MatDiffuse(usize),
    /// Material `ks`.
    MatSpecular(usize),
    /// Material `ke`.
    MatEmission(usize),
    /// Material `ns`.
    Shininess,
    /// Scene ambient `Ia` (`GL_LIGHT_MODEL_AMBIENT`).
    ModelAmbient(usize),
    /// `GL_LIGHT_MODEL_LOCAL_VIEWER`, 0 or 1.
    LocalViewer,
    /// `GL_LIGHT_MODEL_TWO_SIDE`, 0 or 1.
    TwoSided,
    /// Camera eye coordinate.
    Eye(usize),
    /// Camera target coordinate.
    Target(usize),
    /// Camera up coordinate.
    Up(usize),
    /// Vertical field of view, degrees.
    Fov,
}

/// `ln(1 + v)` per point of a logarithmic drag: 0 to 1e4 in about 300 points.
pub const LOG_STEP: f64 = 0.03;
/// The tutor program whose cells give the lights', the material's and the light model's specs.
const LIGHTMATERIAL_C: &str = "lightmaterial.c";
/// The tutor program whose cells give the camera's specs.
const LIGHTPOSITION_C: &str = "lightposition.c";

/// Index into a vector by coordinate.
fn component(v: DVec3, i: usize) -> f64 {
    v.to_array().get(i).copied().unwrap_or(0.0)
}

fn set_component(v: &mut DVec3, i: usize, x: f64) {
    let mut a = v.to_array();
    if let Some(c) = a.get_mut(i) {
        *c = x;
    }
    *v = DVec3::from_array(a);
}

impl Cell {
    /// The light this cell belongs to, if any.
    pub fn light(&self) -> Option<usize> {
        match *self {
            Cell::LightPos(l, _)
            | Cell::LightAmbient(l, _)
            | Cell::LightDiffuse(l, _)
            | Cell::LightSpecular(l, _)
            | Cell::LightColor(l, _)
            | Cell::SpotDir(l, _)
            | Cell::SpotExponent(l)
            | Cell::SpotCutoff(l)
            | Cell::Atten(l, _) => Some(l),
            _ => None,
        }
    }

    /// The scene fields an edit of this cell writes in `scene`: what an exercise must leave
    /// free for the cell to be edited. A light's kind decides for its cells: `w` of
    /// `GL_POSITION` switches the light's type, x, y, z are a point or spot light's position
    /// and a directional light's direction, and a spot cell of a point light makes it a
    /// spotlight (its type changes too). Empty where an edit changes nothing: a light past the
    /// scene's lights, a spot or attenuation cell of a directional light.
    pub fn writes(&self, scene: &Scene) -> Vec<FieldPath> {
        use FieldPath::{Camera, Light, Material};
        let kind = self.light().and_then(|l| scene.lights.get(l)).map(|l| l.kind);
        let light = |l: usize, fields: &[LightField]| -> Vec<FieldPath> {
            match kind {
                Some(_) => fields.iter().map(|f| Light(l, *f)).collect(),
                None => Vec::new(),
            }
        };
        let spot = |l: usize, field: LightField| match kind {
            Some(LightKind::Spot { .. }) => vec![Light(l, field)],
            Some(LightKind::Point { .. }) => vec![Light(l, LightField::Type), Light(l, field)],
            _ => Vec::new(),
        };
        match *self {
            Cell::LightPos(l, 3) => light(l, &[LightField::Type]),
            Cell::LightPos(l, _) => match kind {
                Some(LightKind::Directional { .. }) => light(l, &[LightField::Direction]),
                _ => light(l, &[LightField::Position]),
            },
            Cell::LightAmbient(l, _) => light(l, &[LightField::Ambient]),
            Cell::LightDiffuse(l, _) => light(l, &[LightField::Diffuse]),
            Cell::LightSpecular(l, _) => light(l, &[LightField::Specular]),
            Cell::LightColor(l, _) => light(l, &[LightField::Diffuse, LightField::Specular]),
            Cell::SpotDir(l, _) => spot(l, LightField::Direction),
            Cell::SpotExponent(l) => spot(l, LightField::Exponent),
            Cell::SpotCutoff(l) => spot(l, LightField::Cutoff),
            Cell::Atten(l, _) => match kind {
                Some(LightKind::Point { .. } | LightKind::Spot { .. }) => vec![Light(l, LightField::Attenuation)],
                _ => Vec::new(),
            },
            Cell::MatAmbient(_) => vec![Material(MaterialField::Ambient)],
            Cell::MatDiffuse(_) => vec![Material(MaterialField::Diffuse)],
            Cell::MatSpecular(_) => vec![Material(MaterialField::Specular)],
            Cell::MatEmission(_) => vec![Material(MaterialField::Emission)],
            Cell::Shininess => vec![Material(MaterialField::Shininess)],
            Cell::ModelAmbient(_) => vec![FieldPath::Ambient],
            Cell::LocalViewer => vec![Camera(CameraField::LocalViewer)],
            Cell::TwoSided => vec![FieldPath::TwoSided],
            Cell::Eye(_) => vec![Camera(CameraField::Eye)],
            Cell::Target(_) => vec![Camera(CameraField::Target)],
            Cell::Up(_) => vec![Camera(CameraField::Up)],
            Cell::Fov => vec![Camera(CameraField::FovY)],
        }
    }

    /// The field whose allowed values bound this cell, whatever the light's kind: a
    /// coordinate of `GL_POSITION` is bounded as a position (a direction's coordinates have
    /// the same range), its `w` by the light's type, a spot cell by the spotlight's field.
    pub fn field(&self) -> FieldPath {
        use FieldPath::{Camera, Light, Material};
        match *self {
            Cell::LightPos(l, 3) => Light(l, LightField::Type),
            Cell::LightPos(l, _) => Light(l, LightField::Position),
            Cell::LightAmbient(l, _) => Light(l, LightField::Ambient),
            Cell::LightDiffuse(l, _) | Cell::LightColor(l, _) => Light(l, LightField::Diffuse),
            Cell::LightSpecular(l, _) => Light(l, LightField::Specular),
            Cell::SpotDir(l, _) => Light(l, LightField::Direction),
            Cell::SpotExponent(l) => Light(l, LightField::Exponent),
            Cell::SpotCutoff(l) => Light(l, LightField::Cutoff),
            Cell::Atten(l, _) => Light(l, LightField::Attenuation),
            Cell::MatAmbient(_) => Material(MaterialField::Ambient),
            Cell::MatDiffuse(_) => Material(MaterialField::Diffuse),
            Cell::MatSpecular(_) => Material(MaterialField::Specular),
            Cell::MatEmission(_) => Material(MaterialField::Emission),
            Cell::Shininess => Material(MaterialField::Shininess),
            Cell::ModelAmbient(_) => FieldPath::Ambient,
            Cell::LocalViewer => Camera(CameraField::LocalViewer),
            Cell::TwoSided => FieldPath::TwoSided,
            Cell::Eye(_) => Camera(CameraField::Eye),
            Cell::Target(_) => Camera(CameraField::Target),
            Cell::Up(_) => Camera(CameraField::Up),
            Cell::Fov => Camera(CameraField::FovY),
        }
    }

    /// Range, default, step and decimals in `model`: Nate's range and step where OpenGL limits
    /// the value (in the OpenGL model: shininess, spot exponent and cutoff), the range of its
    /// field in the table elsewhere ([`Cell::field`], [`FieldPath::allowed`]: the scene
    /// loader's) with Nate's step and decimals. Exponents in the textbook model drag on a
    /// logarithmic scale, from 0 to their limit (1e30).
    pub fn spec(&self, model: Model) -> CellSpec {
        let t = |file: &str, array: &str, index: Option<usize>, fallback: CellSpec| {
            tutor_cells::find(file, array, index).unwrap_or(fallback)
        };
        let gl = model == Model::OpenGl;
        // The field's own range: what a scene file may hold.
        let (lo, hi) = self.field().allowed().range().unwrap_or((0.0, 1.0));
        let color = |s: CellSpec| s.within(lo, hi);
        let coord = |s: CellSpec| s.within(lo, hi);
        let exponent = |nate: CellSpec| {
            if gl { nate } else { nate.within(lo, hi).log(LOG_STEP) }
        };
        let rgb = CellSpec::new(0.0, 1.0, 1.0, 0.01, 2);
        match *self {
            Cell::LightPos(_, 3) => t(
                LIGHTMATERIAL_C,
                "light_pos",
                Some(3),
                CellSpec::new(0.0, 1.0, 1.0, 1.0, 2),
            ),
            Cell::LightPos(_, i) => coord(t(
                LIGHTMATERIAL_C,
                "light_pos",
                Some(i),
                CellSpec::new(-5.0, 5.0, 0.0, 0.01, 2),
            )),
            Cell::LightAmbient(_, i) => color(t(LIGHTMATERIAL_C, "light_Ka", Some(i), rgb)),
            Cell::LightDiffuse(_, i) | Cell::LightColor(_, i) => color(t(LIGHTMATERIAL_C, "light_Kd", Some(i), rgb)),
            Cell::LightSpecular(_, i) => color(t(LIGHTMATERIAL_C, "light_Ks", Some(i), rgb)),
            Cell::SpotDir(_, i) => coord(t(
                LIGHTMATERIAL_C,
                "spot_direction",
                Some(i),
                CellSpec::new(-1.0, 1.0, 0.0, 0.01, 2),
            )),
            Cell::SpotExponent(_) => exponent(t(
                LIGHTMATERIAL_C,
                "spot_exponent",
                None,
                CellSpec::new(0.0, 128.0, 0.0, 1.0, 0),
            )),
            Cell::SpotCutoff(_) => match model {
                // Nate's cell runs to 91, which stands for 180 (no spotlight).
                Model::OpenGl => t(
                    LIGHTMATERIAL_C,
                    "spot_cutoff",
                    None,
                    CellSpec::new(0.0, 91.0, 91.0, 1.0, 0),
                ),
                Model::Textbook => CellSpec::new(lo, hi, ranges::CUTOFF_NONE, 1.0, 0),
            },
            Cell::Atten(_, k) => {
                let name = ["Kc", "Kl", "Kq"].get(k).copied().unwrap_or("Kc");
                t(LIGHTMATERIAL_C, name, None, CellSpec::new(0.0, 5.0, 0.0, 0.01, 2)).within(lo, hi)
            }
            Cell::MatAmbient(i) => color(t(LIGHTMATERIAL_C, "material_Ka", Some(i), rgb)),
            Cell::MatDiffuse(i) => color(t(LIGHTMATERIAL_C, "material_Kd", Some(i), rgb)),
            Cell::MatSpecular(i) => color(t(LIGHTMATERIAL_C, "material_Ks", Some(i), rgb)),
            Cell::MatEmission(i) => color(t(LIGHTMATERIAL_C, "material_Ke", Some(i), rgb)),
            Cell::Shininess => exponent(t(
                LIGHTMATERIAL_C,
                "material_Se",
                None,
                CellSpec::new(0.0, 128.0, 0.0, 1.0, 0),
            )),
            Cell::ModelAmbient(i) => color(t(LIGHTMATERIAL_C, "lmodel_Ka", Some(i), rgb)),
            Cell::LocalViewer => CellSpec::new(0.0, 1.0, 0.0, 1.0, 0),
            Cell::TwoSided => CellSpec::new(0.0, 1.0, 0.0, 1.0, 0),
            Cell::Eye(i) => coord(t(
                LIGHTPOSITION_C,
                "lookat",
                Some(i),
                CellSpec::new(-5.0, 5.0, 0.0, 0.1, 2),
            )),
            Cell::Target(i) => coord(t(
                LIGHTPOSITION_C,
                "lookat",
                Some(i + 3),
                CellSpec::new(-5.0, 5.0, 0.0, 0.1, 2),
            )),
            Cell::Up(i) => coord(t(
                LIGHTPOSITION_C,
                "lookat",
                Some(i + 6),
                CellSpec::new(-2.0, 2.0, 0.0, 0.1, 2),
            )),
            Cell::Fov => CellSpec::new(lo, hi, 40.0, 1.0, 0),
        }
    }

    /// The three cells of the colour this cell is a channel of (red, green, blue), `None`
    /// for cells that are not colour channels. Linked channels move together.
    pub fn rgb_group(&self) -> Option<[Cell; 3]> {
        let g = |f: fn(usize) -> Cell| Some([f(0), f(1), f(2)]);
        match *self {
            Cell::LightAmbient(l, _) => Some([0, 1, 2].map(|i| Cell::LightAmbient(l, i))),
            Cell::LightDiffuse(l, _) => Some([0, 1, 2].map(|i| Cell::LightDiffuse(l, i))),
            Cell::LightSpecular(l, _) => Some([0, 1, 2].map(|i| Cell::LightSpecular(l, i))),
            Cell::LightColor(l, _) => Some([0, 1, 2].map(|i| Cell::LightColor(l, i))),
            Cell::MatAmbient(_) => g(Cell::MatAmbient),
            Cell::MatDiffuse(_) => g(Cell::MatDiffuse),
            Cell::MatSpecular(_) => g(Cell::MatSpecular),
            Cell::MatEmission(_) => g(Cell::MatEmission),
            Cell::ModelAmbient(_) => g(Cell::ModelAmbient),
            _ => None,
        }
    }

    /// The value OpenGL 1.x would refuse, if this cell holds one (whatever the model).
    pub fn beyond_opengl(&self, scene: &Scene) -> Option<ranges::Beyond> {
        let (light, name) = match *self {
            Cell::Shininess => (None, "GL_SHININESS"),
            Cell::SpotExponent(l) => (Some(l), "GL_SPOT_EXPONENT"),
            Cell::SpotCutoff(l) => (Some(l), "GL_SPOT_CUTOFF"),
            _ => return None,
        };
        ranges::beyond_opengl(scene)
            .into_iter()
            .find(|b| b.light == light && b.gl_name == name)
    }

    /// The value as the command view edits it (`None` if the cell does not exist, e.g. a
    /// light index past the end). The OpenGL cutoff 180 reads as 91, Nate's stand-in.
    pub fn get(&self, scene: &Scene) -> Option<f64> {
        let light = |l: usize| scene.lights.get(l);
        Some(match *self {
            Cell::LightPos(l, i) => match light(l)?.kind {
                LightKind::Directional { direction } => {
                    if i == 3 {
                        0.0
                    } else {
                        -component(direction, i)
                    }
                }
                LightKind::Point { position, .. } | LightKind::Spot { position, .. } => {
                    if i == 3 {
                        1.0
                    } else {
                        component(position, i)
                    }
                }
            },
            Cell::LightAmbient(l, i) => component(light(l)?.ambient, i),
            Cell::LightDiffuse(l, i) | Cell::LightColor(l, i) => component(light(l)?.diffuse, i),
            Cell::LightSpecular(l, i) => component(light(l)?.specular, i),
            Cell::SpotDir(l, i) => match light(l)?.kind {
                LightKind::Spot { direction, .. } => component(direction, i),
                _ => component(DVec3::NEG_Z, i),
            },
            Cell::SpotExponent(l) => match light(l)?.kind {
                LightKind::Spot { exponent, .. } => exponent,
                _ => 0.0,
            },
            Cell::SpotCutoff(l) => {
                let c = match light(l)?.kind {
                    LightKind::Spot { cutoff, .. } => cutoff,
                    _ => 180.0,
                };
                if scene.model == Model::OpenGl && c == ranges::CUTOFF_NONE {
                    91.0
                } else {
                    c
                }
            }
            Cell::Atten(l, k) => light(l)?.kind.attenuation()?.0.get(k).copied()?,
            Cell::MatAmbient(i) => component(scene.material.ambient, i),
            Cell::MatDiffuse(i) => component(scene.material.diffuse, i),
            Cell::MatSpecular(i) => component(scene.material.specular, i),
            Cell::MatEmission(i) => component(scene.material.emission, i),
            Cell::Shininess => scene.material.shininess,
            Cell::ModelAmbient(i) => component(scene.ambient, i),
            Cell::LocalViewer => f64::from(u8::from(scene.camera.local_viewer)),
            Cell::TwoSided => f64::from(u8::from(scene.two_sided)),
            Cell::Eye(i) => component(scene.camera.eye, i),
            Cell::Target(i) => component(scene.camera.target, i),
            Cell::Up(i) => component(scene.camera.up, i),
            Cell::Fov => scene.camera.fov_y,
        })
    }

    /// The text shown for the value (the OpenGL cutoff stand-in 91 shows as 180).
    pub fn display(&self, scene: &Scene) -> String {
        let spec = self.spec(scene.model);
        match self.get(scene) {
            Some(v)
                if matches!(self, Cell::SpotCutoff(_))
                    && scene.model == Model::OpenGl
                    && v == 91.0
                    && self.beyond_opengl(scene).is_none() =>
            {
                "180".into()
            }
            Some(v) => spec.format(v),
            None => "?".into(),
        }
    }

    /// Writes `v` (clamped to the spec) into the scene, keeping it valid: a zero direction
    /// or an eye at the target is refused, w switches a light between directional and
    /// positional, spot values turn a point light into a spotlight. Returns whether the
    /// scene changed.
    pub fn set(&self, scene: &mut Scene, v: f64) -> bool {
        let before = scene.clone();
        let model = scene.model;
        let v = self.spec(model).clamp(v);
        let rgb_max = ranges::COLOR_MAX;
        match *self {
            Cell::LightPos(l, i) => {
                let Some(light) = scene.lights.get_mut(l) else {
                    return false;
                };
                match (&mut light.kind, i) {
                    (LightKind::Directional { direction }, 3) => {
                        if v >= 0.5 {
                            light.kind = LightKind::Point {
                                position: -*direction,
                                attenuation: Attenuation::default(),
                            };
                        }
                    }
                    (LightKind::Directional { direction }, i) => {
                        let mut p = -*direction;
                        set_component(&mut p, i, v);
                        if p != DVec3::ZERO {
                            *direction = -p;
                        }
                    }
                    (LightKind::Point { position, .. } | LightKind::Spot { position, .. }, 3) => {
                        if v < 0.5 {
                            let d = if *position == DVec3::ZERO {
                                DVec3::NEG_Z
                            } else {
                                -*position
                            };
                            light.kind = LightKind::Directional { direction: d };
                        }
                    }
                    (LightKind::Point { position, .. } | LightKind::Spot { position, .. }, i) => {
                        set_component(position, i, v)
                    }
                }
            }
            Cell::LightAmbient(l, i) => {
                if let Some(light) = scene.lights.get_mut(l) {
                    set_component(&mut light.ambient, i, v.clamp(0.0, rgb_max));
                }
            }
            Cell::LightDiffuse(l, i) => {
                if let Some(light) = scene.lights.get_mut(l) {
                    set_component(&mut light.diffuse, i, v.clamp(0.0, rgb_max));
                }
            }
            Cell::LightSpecular(l, i) => {
                if let Some(light) = scene.lights.get_mut(l) {
                    set_component(&mut light.specular, i, v.clamp(0.0, rgb_max));
                }
            }
            Cell::LightColor(l, i) => {
                if let Some(light) = scene.lights.get_mut(l) {
                    set_component(&mut light.diffuse, i, v.clamp(0.0, rgb_max));
                    set_component(&mut light.specular, i, v.clamp(0.0, rgb_max));
                }
            }
            Cell::SpotDir(l, _) | Cell::SpotExponent(l) | Cell::SpotCutoff(l) => {
                let Some(light) = scene.lights.get_mut(l) else {
                    return false;
                };
                // A point light is a spotlight with cutoff 180: make it one to edit the cone.
                if let LightKind::Point { position, attenuation } = light.kind {
                    let axis = (-position).try_normalize().unwrap_or(DVec3::NEG_Z);
                    light.kind = LightKind::Spot {
                        position,
                        direction: axis,
                        cutoff: 180.0,
                        exponent: 0.0,
                        attenuation,
                    };
                }
                if let LightKind::Spot {
                    direction,
                    exponent,
                    cutoff,
                    ..
                } = &mut light.kind
                {
                    match *self {
                        Cell::SpotDir(_, i) => {
                            let mut d = *direction;
                            set_component(&mut d, i, v);
                            if d != DVec3::ZERO {
                                *direction = d;
                            }
                        }
                        Cell::SpotExponent(_) => *exponent = v.clamp(0.0, ranges::exponent_max(model)),
                        _ => {
                            let c = if model == Model::OpenGl && v > 90.0 {
                                180.0
                            } else {
                                v.clamp(0.0, 180.0)
                            };
                            *cutoff = c;
                        }
                    }
                }
            }
            Cell::Atten(l, k) => {
                if let Some(light) = scene.lights.get_mut(l)
                    && let LightKind::Point { attenuation, .. } | LightKind::Spot { attenuation, .. } = &mut light.kind
                    && let Some(a) = attenuation.0.get_mut(k)
                {
                    *a = v.clamp(0.0, ranges::ATTENUATION_MAX);
                }
            }
            Cell::MatAmbient(i) => set_component(&mut scene.material.ambient, i, v.clamp(0.0, rgb_max)),
            Cell::MatDiffuse(i) => set_component(&mut scene.material.diffuse, i, v.clamp(0.0, rgb_max)),
            Cell::MatSpecular(i) => set_component(&mut scene.material.specular, i, v.clamp(0.0, rgb_max)),
            Cell::MatEmission(i) => set_component(&mut scene.material.emission, i, v.clamp(0.0, rgb_max)),
            Cell::Shininess => scene.material.shininess = v.clamp(0.0, ranges::exponent_max(model)),
            Cell::ModelAmbient(i) => set_component(&mut scene.ambient, i, v.clamp(0.0, rgb_max)),
            Cell::LocalViewer => scene.camera.local_viewer = v >= 0.5,
            Cell::TwoSided => scene.two_sided = v >= 0.5,
            Cell::Eye(i) | Cell::Target(i) | Cell::Up(i) => {
                let mut cam = scene.camera;
                match *self {
                    Cell::Eye(_) => set_component(&mut cam.eye, i, v),
                    Cell::Target(_) => set_component(&mut cam.target, i, v),
                    _ => set_component(&mut cam.up, i, v),
                }
                if camera_valid(&cam) {
                    scene.camera = cam;
                }
            }
            Cell::Fov => scene.camera.fov_y = v.clamp(ranges::FOV_MIN, ranges::FOV_MAX),
        }
        *scene != before
    }

    /// The one-line explanation shown under the command view.
    pub fn explain(&self, model: Model) -> String {
        let gl = model == Model::OpenGl;
        let ch = |i: usize| ["red", "green", "blue", "alpha"].get(i).copied().unwrap_or("");
        let xyz = |i: usize| ["x", "y", "z", "w"].get(i).copied().unwrap_or("");
        match *self {
            Cell::LightPos(l, 3) => format!(
                "GL_POSITION w of light {l}: 1 = positional (point or spot) light at (x, y, z), 0 = directional light shining from (x, y, z) towards the origin"
            ),
            Cell::LightPos(l, i) => format!(
                "{} of light {l}: {} coordinate of its position (w = 1) or of the direction it shines from (w = 0), in world or eye coordinates as the light is fixed",
                if gl { "GL_POSITION" } else { "light position" },
                xyz(i)
            ),
            Cell::LightAmbient(l, i) => format!("GL_AMBIENT of light {l}, {}: ambient light it adds wherever it reaches (Ka·La)", ch(i)),
            Cell::LightDiffuse(l, i) => format!("GL_DIFFUSE of light {l}, {}: its intensity Il in the diffuse term kd·Il·(N·L)", ch(i)),
            Cell::LightSpecular(l, i) => format!("GL_SPECULAR of light {l}, {}: its intensity Il in the specular term ks·Il·(N·H)^s", ch(i)),
            Cell::LightColor(l, i) => format!("Il of light {l}, {}: its intensity in the diffuse and specular terms", ch(i)),
            Cell::SpotDir(l, i) => format!(
                "{} of light {l}, {}: the axis of the spotlight cone (where it points)",
                if gl { "GL_SPOT_DIRECTION" } else { "spot direction" },
                xyz(i)
            ),
            Cell::SpotExponent(l) => format!(
                "{} of light {l}: al in f_ang = cos^al(φ); higher = light concentrated towards the cone's axis",
                if gl { "GL_SPOT_EXPONENT" } else { "spot exponent" }
            ),
            Cell::SpotCutoff(l) => {
                if gl {
                    format!("GL_SPOT_CUTOFF of light {l}: half-angle of the spotlight cone in degrees (0 to 90); 180 = not a spotlight")
                } else {
                    format!("θl of light {l}: half-angle of the spotlight cone in degrees; points outside it get no light; 180 = no cone")
                }
            }
            Cell::Atten(l, k) => {
                let (gl_name, sym, what) = match k {
                    0 => ("GL_CONSTANT_ATTENUATION", "a0", "constant"),
                    1 => ("GL_LINEAR_ATTENUATION", "a1", "linear: grows with distance d"),
                    _ => ("GL_QUADRATIC_ATTENUATION", "a2", "quadratic: grows with d²"),
                };
                format!(
                    "{} of light {l}: {sym} in f_rad = 1/(a0 + a1·d + a2·d²), the {what} part of the fall-off",
                    if gl { gl_name } else { sym }
                )
            }
            Cell::MatAmbient(i) => format!("{}, {}: fraction of the ambient light reflected", if gl { "GL_AMBIENT of the material" } else { "ka" }, ch(i)),
            Cell::MatDiffuse(i) => format!("{}, {}: fraction of the light scattered equally in every direction (Lambert)", if gl { "GL_DIFFUSE of the material" } else { "kd" }, ch(i)),
            Cell::MatSpecular(i) => format!("{}, {}: fraction of the light reflected as a highlight", if gl { "GL_SPECULAR of the material" } else { "ks" }, ch(i)),
            Cell::MatEmission(i) => format!("{}, {}: light the surface gives off by itself, added unlit", if gl { "GL_EMISSION" } else { "ke" }, ch(i)),
            Cell::Shininess => {
                if gl {
                    "GL_SHININESS: exponent s of (N·H)^s, 0 to 128; higher = smaller, sharper highlight".into()
                } else {
                    "ns: Phong exponent of (V·R)^ns; higher = smaller, sharper highlight".into()
                }
            }
            Cell::ModelAmbient(i) => format!("{}, {}: ambient light everywhere in the scene", if gl { "GL_LIGHT_MODEL_AMBIENT" } else { "Ia" }, ch(i)),
            Cell::LocalViewer => "GL_LIGHT_MODEL_LOCAL_VIEWER: 1 = V runs from each point to the eye, 0 = V is the same everywhere (eye infinitely far)".into(),
            Cell::TwoSided => "GL_LIGHT_MODEL_TWO_SIDE: 1 = back faces are lit with the reversed normal, 0 = back faces use the front's lighting".into(),
            Cell::Eye(i) => format!("gluLookAt eye {}: where the camera is", xyz(i)),
            Cell::Target(i) => format!("gluLookAt center {}: the point the camera looks at", xyz(i)),
            Cell::Up(i) => format!("gluLookAt up {}: which way is up on the screen", xyz(i)),
            Cell::Fov => "gluPerspective fovy: vertical field of view in degrees".into(),
        }
    }
}

/// Whether a camera can be used: eye away from the target and up not along the view.
pub fn camera_valid(cam: &crate::scene::Camera) -> bool {
    let dir = cam.target - cam.eye;
    if dir.length() < 1e-6 || cam.up.length() < 1e-9 {
        return false;
    }
    dir.normalize().cross(cam.up.normalize()).length() > 1e-6
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn w_switches_the_light_kind() {
        let mut s = Scene::default();
        assert_eq!(Cell::LightPos(0, 3).get(&s), Some(1.0));
        assert!(Cell::LightPos(0, 3).set(&mut s, 0.0));
        assert!(matches!(s.lights[0].kind, LightKind::Directional { .. }));
        assert_eq!(Cell::LightPos(0, 0).get(&s), Some(-2.0));
        assert!(Cell::LightPos(0, 3).set(&mut s, 1.0));
        assert_eq!(s.lights[0].kind.position(), Some(DVec3::new(-2.0, 2.0, 2.0)));
    }

    #[test]
    fn opengl_cutoff_91_means_180() {
        let mut s = Scene {
            model: Model::OpenGl,
            ..Scene::default()
        };
        assert_eq!(Cell::SpotCutoff(0).get(&s), Some(91.0));
        assert!(Cell::SpotCutoff(0).set(&mut s, 30.0));
        assert!(matches!(s.lights[0].kind, LightKind::Spot { cutoff, .. } if cutoff == 30.0));
        Cell::SpotCutoff(0).set(&mut s, 91.0);
        assert!(matches!(s.lights[0].kind, LightKind::Spot { cutoff, .. } if cutoff == 180.0));
        assert_eq!(Cell::SpotCutoff(0).display(&s), "180");
    }

    #[test]
    fn exponents_drag_on_a_log_scale_in_the_textbook_model_and_keep_their_value_in_opengl() {
        let spec = Cell::Shininess.spec(Model::Textbook);
        // ln(1 + 1e4)/0.03 ≈ 307 points from 0 reach 1e4.
        assert!(spec.dragged(0.0, 310.0) >= 1e4, "{}", spec.dragged(0.0, 310.0));
        assert_eq!(spec.dragged(0.0, -10.0), 0.0);
        // The same step feels alike at 2 and 2000: each is multiplied by about e^0.03.
        let r = |v: f64| (spec.dragged(v, 1.0) + 1.0) / (v + 1.0);
        assert!((r(2.0) - r(2000.0)).abs() < 1e-9);
        assert_eq!(Cell::Shininess.spec(Model::OpenGl).max, 128.0);
        let mut s = Scene::default();
        s.material.shininess = 150.0;
        s.set_model(Model::OpenGl);
        assert_eq!(Cell::Shininess.get(&s), Some(150.0));
        assert!(Cell::Shininess.beyond_opengl(&s).is_some());
        s.set_model(Model::Textbook);
        assert_eq!(s.material.shininess, 150.0);
    }

    #[test]
    fn a_cells_range_in_the_textbook_model_is_its_fields_range_in_the_table() {
        let cells = [
            Cell::LightPos(0, 1),
            Cell::LightAmbient(0, 0),
            Cell::LightColor(0, 2),
            Cell::SpotDir(0, 0),
            Cell::SpotExponent(0),
            Cell::SpotCutoff(0),
            Cell::Atten(0, 2),
            Cell::MatEmission(1),
            Cell::Shininess,
            Cell::ModelAmbient(0),
            Cell::Eye(0),
            Cell::Up(2),
            Cell::Fov,
        ];
        for c in cells {
            let spec = c.spec(Model::Textbook);
            assert_eq!(c.field().allowed().range(), Some((spec.min, spec.max)), "{c:?}");
        }
        // Where OpenGL limits the value, its own model keeps Nate's range.
        assert_eq!(Cell::Shininess.spec(Model::OpenGl).max, ranges::EXPONENT_MAX_OPENGL);
    }

    #[test]
    fn values_are_clamped() {
        let mut s = Scene::default();
        // Colours run to the model's limit (1000), not Nate's 1.
        Cell::MatDiffuse(0).set(&mut s, 7.0);
        assert_eq!(s.material.diffuse.x, 7.0);
        Cell::MatDiffuse(0).set(&mut s, 2000.0);
        assert_eq!(s.material.diffuse.x, ranges::COLOR_MAX);
        assert!(!Cell::Eye(2).set(&mut s, 0.0) || camera_valid(&s.camera));
    }
}
