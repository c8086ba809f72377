//! Reading a scene file: TOML → raw spanned structs → a validated [`Scene`], with every problem
//! located by line, column and key.

use std::ops::Range;
use std::path::{Path, PathBuf};

use glam::DVec3;
use serde::Deserialize;
use toml::Spanned;

use super::diagnostics::Diagnostics;
use super::ranges::{self, COLOR_MAX, COORD_MAX};
use super::{Camera, MAX_LIGHTS, Object, Problem, Scene, SceneError, Shading, Shape, presets};
use crate::files::{self, ReadProblem, Root};
use crate::shading::{Attenuation, Light, LightKind, LightSpace, Material, Model, Rgb, SpecularNormalisation};

/// Largest scene file read, bytes (a scene is a few hundred bytes; this only stops mistakes).
pub const MAX_FILE_BYTES: u64 = 4 * 1024 * 1024;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawScene {
    model: Option<Spanned<String>>,
    specular_normalisation: Option<Spanned<String>>,
    shading: Option<Spanned<String>>,
    two_sided: Option<Spanned<bool>>,
    background: Option<Spanned<[f64; 3]>>,
    camera: Option<Spanned<RawCamera>>,
    ambient: Option<Spanned<RawAmbient>>,
    material: Option<Spanned<RawMaterial>>,
    object: Option<Spanned<RawObject>>,
    #[serde(default)]
    light: Vec<Spanned<RawLight>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCamera {
    eye: Option<Spanned<[f64; 3]>>,
    target: Option<Spanned<[f64; 3]>>,
    up: Option<Spanned<[f64; 3]>>,
    fov_y: Option<Spanned<f64>>,
    local_viewer: Option<Spanned<bool>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAmbient {
    color: Option<Spanned<[f64; 3]>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMaterial {
    preset: Option<Spanned<String>>,
    ambient: Option<Spanned<[f64; 3]>>,
    diffuse: Option<Spanned<[f64; 3]>>,
    specular: Option<Spanned<[f64; 3]>>,
    emission: Option<Spanned<[f64; 3]>>,
    shininess: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawObject {
    shape: Option<Spanned<String>>,
    detail: Option<Spanned<i64>>,
    obj: Option<Spanned<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLight {
    #[serde(rename = "type")]
    kind: Option<Spanned<String>>,
    enabled: Option<Spanned<bool>>,
    color: Option<Spanned<[f64; 3]>>,
    ambient: Option<Spanned<[f64; 3]>>,
    diffuse: Option<Spanned<[f64; 3]>>,
    specular: Option<Spanned<[f64; 3]>>,
    /// `[x, y, z]`, or OpenGL's `GL_POSITION` `[x, y, z, w]` (w = 0: a directional light).
    position: Option<Spanned<Vec<f64>>>,
    direction: Option<Spanned<[f64; 3]>>,
    cutoff: Option<Spanned<f64>>,
    exponent: Option<Spanned<f64>>,
    attenuation: Option<Spanned<[f64; 3]>>,
    /// `"world"` (default) or `"eye"`: what `position` and `direction` are relative to.
    space: Option<Spanned<String>>,
}

/// Reads and validates the scene file at `path` (relative OBJ paths resolve against its
/// folder). A scene the user opens may name any regular file; a `shipped:` path reads the
/// scene compiled into lightlab.
pub fn load(path: &Path) -> Result<Scene, SceneError> {
    load_in(path, &Root::Any)
}

/// Reads and validates the scene file at `path` as [`load`] does, with the OBJ file it names
/// confined to `root` (a lesson's scenes name files inside the lesson folder only).
pub fn load_in(path: &Path, root: &Root) -> Result<Scene, SceneError> {
    let whole_file = |message: String| SceneError::Invalid {
        path: path.to_path_buf(),
        problems: vec![Problem {
            line: 1,
            column: 1,
            key: String::new(),
            message,
        }],
    };
    let bytes = files::read(path, MAX_FILE_BYTES, "scene file").map_err(|e| match e.problem {
        ReadProblem::Io(reason) => SceneError::Read {
            path: path.to_path_buf(),
            reason,
        },
        other => whole_file(other.to_string()),
    })?;
    let text = std::str::from_utf8(&bytes).map_err(|e| {
        whole_file(format!(
            "the file is not UTF-8 text (invalid byte at offset {})",
            e.valid_up_to()
        ))
    })?;
    parse_in(text, path, path.parent(), root)
}

/// Parses and validates scene text. `path` is only used in messages; relative OBJ paths
/// resolve against `base_dir` (the current directory when `None`).
pub fn parse(text: &str, path: &Path, base_dir: Option<&Path>) -> Result<Scene, SceneError> {
    parse_in(text, path, base_dir, &Root::Any)
}

/// [`parse`] with the OBJ file confined to `root`.
pub fn parse_in(text: &str, path: &Path, base_dir: Option<&Path>, root: &Root) -> Result<Scene, SceneError> {
    let mut cx = Diagnostics::new(text);
    let scene = cx.parse_toml::<RawScene>().map(|raw| cx.scene(raw, base_dir, root));
    match scene {
        Some(s) if cx.problems.is_empty() => Ok(s),
        _ => Err(SceneError::Invalid {
            path: path.to_path_buf(),
            problems: cx.problems,
        }),
    }
}

fn fmt_num(x: f64) -> String {
    if x.abs() >= 1e6 && x.is_finite() {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// The scene file's checks are methods of its diagnostics: each records what it finds wrong.
impl Diagnostics<'_> {
    fn number(&mut self, v: &Spanned<f64>, key: &str, min: f64, max: f64, range: &str) -> f64 {
        let x = *v.get_ref();
        if !x.is_finite() {
            self.push(
                v.span(),
                key,
                format!("{} is not a finite number; allowed: {range}", fmt_num(x)),
            );
        } else if x < min || x > max {
            self.push(
                v.span(),
                key,
                format!("{} is out of range; allowed: {range}", fmt_num(x)),
            );
        }
        if x.is_finite() { x.clamp(min, max) } else { min }
    }

    fn rgb(&mut self, v: &Spanned<[f64; 3]>, key: &str) -> Rgb {
        let c = *v.get_ref();
        for (i, x) in c.iter().enumerate() {
            if !x.is_finite() || *x < 0.0 || *x > COLOR_MAX {
                let ch = ["red", "green", "blue"][i];
                let what = if x.is_finite() {
                    "is out of range"
                } else {
                    "is not a finite number"
                };
                self.push(
                    v.span(),
                    key,
                    format!(
                        "{ch} channel {} {what}; allowed: 0 to {COLOR_MAX} (linear RGB)",
                        fmt_num(*x)
                    ),
                );
                return Rgb::ZERO;
            }
        }
        Rgb::from_array(c)
    }

    fn vector(&mut self, v: &Spanned<[f64; 3]>, key: &str, nonzero: bool) -> DVec3 {
        self.coords(*v.get_ref(), v.span(), key, nonzero)
    }

    fn coords(&mut self, c: [f64; 3], span: Range<usize>, key: &str, nonzero: bool) -> DVec3 {
        if c.iter().any(|x| !x.is_finite() || x.abs() > COORD_MAX) {
            self.push(
                span,
                key,
                format!("{c:?} has a coordinate that is not finite or beyond ±{COORD_MAX:e}"),
            );
            return DVec3::ZERO;
        }
        let d = DVec3::from_array(c);
        if nonzero && d == DVec3::ZERO {
            self.push(span, key, "must not be the zero vector (it gives a direction)".into());
        }
        d
    }

    /// A light's `position`: `[x, y, z]` (w = None) or OpenGL's `[x, y, z, w]`; None (with a
    /// problem recorded) for any other length or a non-finite w.
    fn homogeneous(&mut self, v: &Spanned<Vec<f64>>, key: &str) -> Option<([f64; 3], Option<f64>)> {
        match v.get_ref()[..] {
            [x, y, z] => Some(([x, y, z], None)),
            [x, y, z, w] if w.is_finite() => Some(([x, y, z], Some(w))),
            [_, _, _, w] => {
                self.push(v.span(), key, format!("w = {} is not a finite number", fmt_num(w)));
                None
            }
            ref c => {
                let n = c.len();
                self.push(v.span(), key, format!("has {n} numbers; allowed: [x, y, z], or OpenGL's [x, y, z, w] where w = 0 makes a directional light"));
                None
            }
        }
    }

    fn choice<T: Copy>(&mut self, v: &Spanned<String>, key: &str, allowed: &[(&str, T)]) -> Option<T> {
        let s = v.get_ref().as_str();
        if let Some((_, t)) = allowed.iter().find(|(n, _)| *n == s) {
            return Some(*t);
        }
        let names: Vec<String> = allowed.iter().map(|(n, _)| format!("\"{n}\"")).collect();
        self.push(v.span(), key, format!("\"{s}\" is not one of {}", names.join(", ")));
        None
    }

    fn missing(&mut self, span: Range<usize>, key: &str, why: &str) {
        self.push(span, key, format!("missing: {why}"));
    }

    fn scene(&mut self, raw: RawScene, base_dir: Option<&Path>, root: &Root) -> Scene {
        let mut scene = Scene::default();
        if let Some(m) = &raw.model {
            scene.model = self
                .choice(m, "model", &[("textbook", Model::Textbook), ("opengl", Model::OpenGl)])
                .unwrap_or_default();
        }
        if let Some(n) = &raw.specular_normalisation {
            let allowed = SpecularNormalisation::ALL.map(|n| (n.name(), n));
            scene.specular_normalisation = self
                .choice(n, "specular_normalisation", &allowed)
                .unwrap_or_default();
        }
        let model = scene.model;
        if let Some(s) = &raw.shading {
            scene.shading = self
                .choice(
                    s,
                    "shading",
                    &[
                        ("pixel", Shading::Pixel),
                        ("vertex", Shading::Vertex),
                        ("flat", Shading::Flat),
                    ],
                )
                .unwrap_or_default();
        }
        scene.two_sided = raw.two_sided.map(|b| b.into_inner()).unwrap_or(false);
        scene.background = match &raw.background {
            Some(b) => {
                let c = self.rgb(b, "background");
                if c.max_element() > 1.0 {
                    self.push(b.span(), "background", "each channel must be in 0 to 1".into());
                }
                c
            }
            None => Rgb::ZERO,
        };
        scene.camera = self.camera(raw.camera.as_ref(), model);
        scene.ambient = match raw.ambient.as_ref().and_then(|a| a.get_ref().color.as_ref()) {
            Some(c) => self.rgb(c, "ambient.color"),
            None => Rgb::splat(0.2),
        };
        let (material, preset) = self.material(raw.material.as_ref());
        scene.material = material;
        scene.material_preset = preset;
        scene.object = self.object(raw.object.as_ref(), base_dir, root);
        if raw.light.len() > MAX_LIGHTS {
            let span = raw.light[MAX_LIGHTS].span();
            self.push(
                span,
                "light",
                format!("{} lights; at most {MAX_LIGHTS} are allowed", raw.light.len()),
            );
        }
        scene.lights = raw
            .light
            .iter()
            .enumerate()
            .take(MAX_LIGHTS)
            .map(|(i, l)| self.light(l, i))
            .collect();
        scene
    }

    fn camera(&mut self, raw: Option<&Spanned<RawCamera>>, model: Model) -> Camera {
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

    fn material(&mut self, raw: Option<&Spanned<RawMaterial>>) -> (Material, Option<String>) {
        let mut m = Material::default();
        let Some(raw) = raw else { return (m, None) };
        let r = raw.get_ref();
        let mut preset = None;
        if let Some(p) = &r.preset {
            match presets::find(p.get_ref()) {
                Some(found) => {
                    m = found.material;
                    preset = Some(found.name.clone());
                }
                None => self.push(
                    p.span(),
                    "material.preset",
                    format!(
                        "unknown preset \"{}\"; known presets: {}",
                        p.get_ref(),
                        presets::names()
                    ),
                ),
            }
        }
        if let Some(c) = &r.ambient {
            m.ambient = self.rgb(c, "material.ambient");
        }
        if let Some(c) = &r.diffuse {
            m.diffuse = self.rgb(c, "material.diffuse");
        }
        if let Some(c) = &r.specular {
            m.specular = self.rgb(c, "material.specular");
        }
        if let Some(c) = &r.emission {
            m.emission = self.rgb(c, "material.emission");
        }
        if let Some(v) = &r.shininess {
            // OpenGL's 128 is not enforced: a scene keeps what it had in the textbook model.
            let max = ranges::EXPONENT_MAX_TEXTBOOK;
            m.shininess = self.number(v, "material.shininess", 0.0, max, &exponent_range_text());
        }
        (m, preset)
    }

    fn object(&mut self, raw: Option<&Spanned<RawObject>>, base_dir: Option<&Path>, root: &Root) -> Object {
        let Some(raw) = raw else { return Object::default() };
        let r = raw.get_ref();
        if let Some(p) = &r.obj {
            if let Some(s) = &r.shape {
                self.push(
                    s.span(),
                    "object.shape",
                    "give either `shape` or `obj`, not both".into(),
                );
            }
            if let Some(d) = &r.detail {
                self.push(
                    d.span(),
                    "object.detail",
                    "`detail` applies to built-in shapes, not to `obj` files".into(),
                );
            }
            let path = match files::resolve(root, base_dir, p.get_ref()) {
                Ok(path) => path,
                Err(why) => {
                    self.push(
                        p.span(),
                        "object.obj",
                        format!("OBJ file {} {why}", files::shown(Path::new(p.get_ref()))),
                    );
                    return Object::Obj {
                        path: PathBuf::from(p.get_ref()),
                    };
                }
            };
            if !files::is_file(&path) {
                self.push(
                    p.span(),
                    "object.obj",
                    format!("OBJ file {} does not exist or is not a file", files::shown(&path)),
                );
            }
            return Object::Obj { path };
        }
        let names: Vec<(&str, Shape)> = Shape::ALL.iter().map(|s| (s.name(), *s)).collect();
        let shape = match &r.shape {
            Some(s) => self.choice(s, "object.shape", &names).unwrap_or(Shape::Sphere),
            None => Shape::Sphere,
        };
        let (lo, hi) = shape.detail_range();
        let detail = match &r.detail {
            Some(d) => {
                let v = *d.get_ref();
                if v < lo as i64 || v > hi as i64 {
                    self.push(
                        d.span(),
                        "object.detail",
                        format!("{v} is out of range; allowed for a {}: {lo} to {hi}", shape.name()),
                    );
                    shape.default_detail()
                } else {
                    v as u32
                }
            }
            None => shape.default_detail(),
        };
        Object::Shape { shape, detail }
    }

    /// One `[[light]]` table, in its steps: kind, colours, keys the kind does not use, position
    /// and direction, attenuation, cone.
    fn light(&mut self, raw: &Spanned<RawLight>, i: usize) -> Light {
        let span = raw.span();
        let r = raw.get_ref();
        let k = |name: &str| format!("light[{i}].{name}");
        let homogeneous = r
            .position
            .as_ref()
            .map(|p| (self.homogeneous(p, &k("position")), p.span()));
        let kind = self.light_kind(r, span.clone(), &homogeneous, &k);
        let mut light = self.light_colours(r, &k);
        let Some(kind) = kind else { return light };
        self.unused_light_keys(r, &kind, &k);
        let (position, direction) = self.light_place(r, &kind, homogeneous, span.clone(), &k);
        let attenuation = self.light_attenuation(r, &k);
        light.kind = match kind {
            LightKind::Directional { .. } => LightKind::Directional { direction },
            LightKind::Point { .. } => LightKind::Point { position, attenuation },
            LightKind::Spot { .. } => {
                let (cutoff, exponent) = self.light_cone(r, span, &k);
                LightKind::Spot {
                    position,
                    direction,
                    cutoff,
                    exponent,
                    attenuation,
                }
            }
        };
        light
    }

    /// The light's kind from `type`, or from OpenGL's `position` `[x, y, z, w]` alone (w = 0
    /// directional, else point); its parameters are filled in by the later steps.
    fn light_kind(
        &mut self,
        r: &RawLight,
        span: Range<usize>,
        homogeneous: &Option<Homogeneous>,
        k: &dyn Fn(&str) -> String,
    ) -> Option<LightKind> {
        match (&r.kind, homogeneous) {
            (Some(t), _) => self.choice(t, &k("type"), &LIGHT_KINDS.map(|l| (l.name(), l))),
            (None, Some((Some((_, Some(w))), _))) => Some(LIGHT_KINDS[if *w == 0.0 { 0 } else { 1 }]),
            (None, Some((None, _))) => None, // the position's own problem is reported
            (None, _) => {
                self.missing(
                    span,
                    &k("type"),
                    "`type` = \"directional\", \"point\" or \"spot\" (or OpenGL's `position` = [x, y, z, w])",
                );
                None
            }
        }
    }

    /// `color`, `diffuse`, `specular`, `ambient` and `enabled`, on a directional placeholder.
    fn light_colours(&mut self, r: &RawLight, k: &dyn Fn(&str) -> String) -> Light {
        let color = r.color.as_ref().map(|c| self.rgb(c, &k("color"))).unwrap_or(Rgb::ONE);
        let mut light = Light::white(LightKind::Directional {
            direction: DVec3::NEG_Z,
        });
        light.diffuse = r.diffuse.as_ref().map(|c| self.rgb(c, &k("diffuse"))).unwrap_or(color);
        light.specular = r
            .specular
            .as_ref()
            .map(|c| self.rgb(c, &k("specular")))
            .unwrap_or(color);
        light.ambient = r
            .ambient
            .as_ref()
            .map(|c| self.rgb(c, &k("ambient")))
            .unwrap_or(Rgb::ZERO);
        light.enabled = r.enabled.as_ref().map(|b| *b.get_ref()).unwrap_or(true);
        if let Some(sp) = &r.space {
            let spaces = [LightSpace::World, LightSpace::Eye].map(|s| (s.name(), s));
            light.space = self.choice(sp, &k("space"), &spaces).unwrap_or_default();
        }
        light
    }

    /// Keys a kind does not use are errors, so that a typo'd `type` is noticed.
    fn unused_light_keys(&mut self, r: &RawLight, kind: &LightKind, k: &dyn Fn(&str) -> String) {
        let word = kind.name();
        let mut unused = |present: Option<Range<usize>>, key: &str, users: &str| {
            if let Some(s) = present {
                self.push(
                    s,
                    &k(key),
                    format!("a {word} light has no `{key}` (only {users} lights do)"),
                );
            }
        };
        let sp = |o: &Option<Spanned<[f64; 3]>>| o.as_ref().map(|v| v.span());
        let spf = |o: &Option<Spanned<f64>>| o.as_ref().map(|v| v.span());
        if matches!(kind, LightKind::Directional { .. }) {
            unused(sp(&r.attenuation), "attenuation", "point and spot");
        }
        if !matches!(kind, LightKind::Spot { .. }) {
            unused(spf(&r.cutoff), "cutoff", "spot");
            unused(spf(&r.exponent), "exponent", "spot");
        }
        if matches!(kind, LightKind::Point { .. }) {
            unused(sp(&r.direction), "direction", "directional and spot");
        }
    }

    /// Position and direction (each `(0, 0, 0)` / `−z` where the kind has none): `position` as
    /// `[x, y, z]` or `[x, y, z, w]` (a directional light's `[x, y, z, 0]` shines from
    /// `(x, y, z)`), `direction` where its light travels.
    fn light_place(
        &mut self,
        r: &RawLight,
        kind: &LightKind,
        homogeneous: Option<Homogeneous>,
        span: Range<usize>,
        k: &dyn Fn(&str) -> String,
    ) -> (DVec3, DVec3) {
        let word = kind.name();
        let directional = matches!(kind, LightKind::Directional { .. });
        let mut position = DVec3::ZERO;
        // A directional light given as OpenGL's [x, y, z, 0]: it shines from (x, y, z).
        let mut from_gl = None;
        match homogeneous {
            Some((None, _)) => {} // already reported
            Some((Some((c, Some(w))), s)) if directional && w == 0.0 => {
                if r.direction.is_some() {
                    self.push(s, &k("position"), "give `direction` or `position` = [x, y, z, 0], not both".into());
                } else {
                    from_gl = Some(-self.coords(c, s, &k("position"), true));
                }
            }
            Some((Some(_), s)) if directional => self.push(
                s,
                &k("position"),
                "a directional light has no `position` (only point and spot lights do); OpenGL's [x, y, z, 0] names where it shines from".into(),
            ),
            Some((Some((_, Some(0.0))), s)) => self.push(
                s,
                &k("position"),
                format!("w = 0 makes a directional light; a {word} light needs w ≠ 0, or [x, y, z]"),
            ),
            Some((Some((c, w)), s)) => {
                let w = w.unwrap_or(1.0);
                position = self.coords(c.map(|x| x / w), s, &k("position"), false);
            }
            None if directional => {}
            None => self.missing(
                span.clone(),
                &k("position"),
                &format!("a {word} light needs `position` = [x, y, z]"),
            ),
        }
        let mut direction = DVec3::NEG_Z;
        if !matches!(kind, LightKind::Point { .. }) {
            match (&r.direction, from_gl) {
                (_, Some(d)) => direction = d,
                (Some(d), None) => direction = self.vector(d, &k("direction"), true),
                (None, None) if directional && r.position.is_some() => {} // its position was reported
                (None, None) => self.missing(
                    span,
                    &k("direction"),
                    &format!("a {word} light needs `direction` = [x, y, z], where its light travels"),
                ),
            }
        }
        (position, direction)
    }

    /// `attenuation` = `[a0, a1, a2]`, each 0 to `ATTENUATION_MAX`; none is `[1, 0, 0]`.
    fn light_attenuation(&mut self, r: &RawLight, k: &dyn Fn(&str) -> String) -> Attenuation {
        let Some(a) = &r.attenuation else {
            return Attenuation::default();
        };
        let c = *a.get_ref();
        if c.iter()
            .any(|x| !x.is_finite() || *x < 0.0 || *x > ranges::ATTENUATION_MAX)
        {
            self.push(
                a.span(),
                &k("attenuation"),
                format!(
                    "{c:?}: each of [a0, a1, a2] must be a finite number from 0 to {:e} (OpenGL rejects negative attenuation)",
                    ranges::ATTENUATION_MAX
                ),
            );
            return Attenuation::default();
        }
        Attenuation(c)
    }

    /// A spotlight's `cutoff` (required; 45 after a problem) and `exponent` (default 0).
    fn light_cone(&mut self, r: &RawLight, span: Range<usize>, k: &dyn Fn(&str) -> String) -> (f64, f64) {
        let cutoff = match &r.cutoff {
            Some(c) => {
                let x = *c.get_ref();
                if !x.is_finite() || !ranges::cutoff_allowed(Model::Textbook, x) {
                    self.push(
                        c.span(),
                        &k("cutoff"),
                        format!(
                            "{} is out of range; allowed: {} (OpenGL itself takes {})",
                            fmt_num(x),
                            ranges::cutoff_range_text(Model::Textbook),
                            ranges::cutoff_range_text(Model::OpenGl)
                        ),
                    );
                    45.0
                } else {
                    x
                }
            }
            None => {
                self.missing(
                    span,
                    &k("cutoff"),
                    "a spot light needs `cutoff`, its cone's half-angle in degrees",
                );
                45.0
            }
        };
        let exponent = match &r.exponent {
            Some(e) => self.number(
                e,
                &k("exponent"),
                0.0,
                ranges::EXPONENT_MAX_TEXTBOOK,
                &exponent_range_text(),
            ),
            None => 0.0,
        };
        (cutoff, exponent)
    }
}

/// A light's `position` read as `[x, y, z]` plus OpenGL's `w` (None: `[x, y, z]`; the outer
/// None: a problem was recorded), and where it is in the file.
type Homogeneous = (Option<([f64; 3], Option<f64>)>, Range<usize>);

/// The kinds of light a scene file names, in `type`'s order; their parameters are placeholders.
const LIGHT_KINDS: [LightKind; 3] = [
    LightKind::Directional {
        direction: DVec3::NEG_Z,
    },
    LightKind::Point {
        position: DVec3::ZERO,
        attenuation: Attenuation([1.0, 0.0, 0.0]),
    },
    LightKind::Spot {
        position: DVec3::ZERO,
        direction: DVec3::NEG_Z,
        cutoff: 45.0,
        exponent: 0.0,
        attenuation: Attenuation([1.0, 0.0, 0.0]),
    },
];

fn exponent_range_text() -> String {
    format!(
        "0 to {:e} (OpenGL itself takes 0 to 128; lightlab keeps larger values in model = \"opengl\" and marks them)",
        ranges::EXPONENT_MAX_TEXTBOOK
    )
}
