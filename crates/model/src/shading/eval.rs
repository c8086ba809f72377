//! Evaluation of one surface point: the colour and every term of the model.

use glam::DVec3;
use serde::Serialize;

use super::maths::{
    HALF_VECTOR_MIN, angular_attenuation, lobe_of_versine, radial_attenuation, safe_normalize, versine, versine_deg,
};
use super::model::Model;
use super::normalisation::{SpecularNormalisation, specular_factor};
use super::{Light, LightKind, Material, Rgb};

/// Which side of a surface is seen. Renderers take it from the triangle's winding on screen
/// (counter-clockwise = front), as OpenGL does; [`crate`]'s `eval` CLI takes it from the sign
/// of `N·(eye − P)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Facing {
    Front,
    Back,
}

/// Everything about the lights and the light model that is shared by all surface points.
#[derive(Clone, Copy, Debug)]
pub struct Lighting<'a> {
    pub model: Model,
    /// Whether the specular term is scaled by [`super::specular_factor`] (scene key
    /// `specular_normalisation`).
    pub specular_normalisation: SpecularNormalisation,
    /// Scene ambient intensity `Ia` (OpenGL's `GL_LIGHT_MODEL_AMBIENT`), linear RGB.
    pub ambient: Rgb,
    /// Two-sided lighting: back faces are lit with the reversed normal `−N`.
    pub two_sided: bool,
    pub lights: &'a [Light],
}

/// Where the eye is and how the view vector `V` is formed.
#[derive(Clone, Copy, Debug)]
pub struct Viewer {
    /// Eye position, world space.
    pub eye: DVec3,
    /// Unit vector from the camera's target to its eye; `V` for every point when `local` is false
    /// (OpenGL's infinite viewer, `V = (0,0,1)` in eye space).
    pub direction: DVec3,
    /// Local viewer: `V = normalize(eye − P)` at every point.
    pub local: bool,
}

/// A point on a surface, world space. `normal` need not be unit length; a zero normal gives
/// `N = 0` and so no diffuse or specular light (ambient and emission remain).
#[derive(Clone, Copy, Debug)]
pub struct SurfacePoint {
    pub position: DVec3,
    pub normal: DVec3,
    pub facing: Facing,
}

/// The contribution of one light at one point, every factor reported apart.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct LightTerms {
    /// Index of the light in the scene's list.
    pub index: usize,
    /// Unit vector from the point towards the light (zero when the light is at the point).
    pub l: DVec3,
    /// `N·L` (cosine of the angle of incidence), signed.
    pub n_dot_l: f64,
    /// Textbook: Phong's reflection vector `R = 2(N·L)N − L`. OpenGL: Blinn's half vector `H`.
    pub r_or_h: DVec3,
    /// Textbook: `V·R`; OpenGL: `N·H`. Signed.
    pub spec_cos: f64,
    /// Distance from the light to the point, `None` for a directional light.
    pub distance: Option<f64>,
    /// Radial attenuation factor (`1` for directional lights).
    pub f_rad: f64,
    /// Angular attenuation (spot) factor: `cos^al φ` inside the cone, `0` outside, `1` for
    /// non-spot lights.
    pub f_ang: f64,
    /// `cos φ`, the cosine of the angle between a spotlight's axis and the ray to the point.
    pub spot_cos: Option<f64>,
    /// OpenGL only: `f_rad·f_ang·Ka·La` (zero in the textbook model).
    pub ambient: Rgb,
    /// `f_rad·f_ang·kd·Il·(N·L)` where `N·L > 0`, else 0.
    pub diffuse: Rgb,
    /// Textbook: `f_rad·f_ang·ks·Il·(V·R)^ns` where `V·R > 0` and `N·L > 0`; OpenGL:
    /// `f_rad·f_ang·Ks·Ls·(N·H)^s` where `N·L > 0` and `N·H > 0`; else 0.
    pub specular: Rgb,
}

impl LightTerms {
    /// This light's whole contribution: ambient + diffuse + specular.
    pub fn total(&self) -> Rgb {
        self.ambient + self.diffuse + self.specular
    }
}

/// The point's totals, summed over all lights.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct PointTerms {
    /// The normal actually used (unit, flipped for two-sided back faces; zero if degenerate).
    pub normal: DVec3,
    /// The view vector `V` used.
    pub view: DVec3,
    /// `ke`.
    pub emission: Rgb,
    /// `ka·Ia` plus, in the OpenGL model, every light's ambient term.
    pub ambient: Rgb,
    /// Σ diffuse terms.
    pub diffuse: Rgb,
    /// Σ specular terms.
    pub specular: Rgb,
    /// `emission + ambient + diffuse + specular` before clamping (finite, ≥ 0).
    pub unclamped: Rgb,
    /// `unclamped` clamped to `[0, 1]` per channel: what the pixel shows.
    pub color: Rgb,
}

/// Totals and per-light terms of one evaluation.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Evaluation {
    pub point: PointTerms,
    pub lights: Vec<LightTerms>,
}

/// Evaluates the model at `point`, returning totals and every enabled light's terms.
pub fn evaluate(lighting: &Lighting, material: &Material, point: &SurfacePoint, viewer: &Viewer) -> Evaluation {
    let mut lights = Vec::with_capacity(lighting.lights.len());
    let totals = evaluate_with(lighting, material, point, viewer, |t| lights.push(*t));
    Evaluation { point: totals, lights }
}

/// The distance `|v|` without overflow for huge coordinates (`f64::MAX` for an infinite
/// vector, 0 for a zero or NaN one), and [`safe_normalize`]`(v)` bit for bit, sharing the
/// scaling and the square root.
pub(crate) fn length_and_unit(v: DVec3) -> (f64, DVec3) {
    let m = v.abs().max_element();
    if !m.is_finite() || m <= 0.0 {
        return (if m.is_infinite() { f64::MAX } else { 0.0 }, DVec3::ZERO);
    }
    let s = v / m;
    let len = s.length();
    (m * len, if len > 0.0 { s / len } else { DVec3::ZERO })
}

/// The unit view vector `V` at `position` as [`evaluate_with`] takes it: towards the eye for a
/// local viewer, else the viewer's direction (zero where undefined).
pub fn view_vector(viewer: &Viewer, position: DVec3) -> DVec3 {
    if viewer.local {
        safe_normalize(viewer.eye - position)
    } else {
        safe_normalize(viewer.direction)
    }
}

/// Evaluates the model at `point` and hands each enabled light's terms to `sink` (in light
/// order) without allocating; returns the totals. [`evaluate`] is this with a `Vec` sink.
///
/// Degenerate input has one answer: a zero normal gives `N = 0` (no diffuse, no specular);
/// a light exactly at the point gives `L = 0` and `cos φ = 0`; `0^0 = 1` (see
/// [`super::guarded_pow`]); the radial denominator is floored at `1e-12`. All results are finite
/// for finite input.
pub fn evaluate_with(
    lighting: &Lighting,
    material: &Material,
    point: &SurfacePoint,
    viewer: &Viewer,
    sink: impl FnMut(&LightTerms),
) -> PointTerms {
    evaluate_with_view(lighting, material, point, view_vector(viewer, point.position), sink)
}

/// [`evaluate_with`] with the view vector given: `v` must be [`view_vector`] of the viewer at
/// `point.position` (a renderer with an infinite viewer computes it once per image).
pub fn evaluate_with_view(
    lighting: &Lighting,
    material: &Material,
    point: &SurfacePoint,
    v: DVec3,
    mut sink: impl FnMut(&LightTerms),
) -> PointTerms {
    let scaled = normalised(lighting.model, lighting.specular_normalisation, material);
    let material = scaled.as_ref().unwrap_or(material);
    let n = surface_normal(lighting.two_sided, point);
    let mut sums = Sums::new(material, lighting.ambient);
    for (index, light) in lighting.lights.iter().enumerate() {
        if !light.enabled {
            continue;
        }
        let t = light_terms(
            lighting.model,
            &PreparedLight::new(lighting.model, index, light),
            material,
            n,
            v,
            point.position,
        );
        sums.add(&t);
        sink(&t);
    }
    sums.totals(n, v)
}

/// The lights of a [`Lighting`] with what each needs at every point worked out once (a
/// directional light's `L`, a spotlight's unit axis and cone), for a renderer that evaluates
/// many points: [`PreparedLighting::evaluate`] gives [`evaluate_with_view`]'s totals bit for
/// bit, the same operations in the same order.
#[derive(Clone, Debug)]
pub struct PreparedLighting<'a> {
    pub(super) model: Model,
    pub(super) specular_normalisation: SpecularNormalisation,
    pub(super) ambient: Rgb,
    pub(super) two_sided: bool,
    /// The enabled lights, in the scene's order.
    pub(super) lights: Vec<PreparedLight<'a>>,
}

impl<'a> PreparedLighting<'a> {
    /// Prepares `lighting`'s enabled lights.
    pub fn new(lighting: &Lighting<'a>) -> Self {
        let lights = lighting
            .lights
            .iter()
            .enumerate()
            .filter(|(_, l)| l.enabled)
            .map(|(index, light)| PreparedLight::new(lighting.model, index, light))
            .collect();
        Self {
            model: lighting.model,
            specular_normalisation: lighting.specular_normalisation,
            ambient: lighting.ambient,
            two_sided: lighting.two_sided,
            lights,
        }
    }

    /// The totals at `point` with view vector `v` ([`view_vector`] at `point.position`):
    /// [`evaluate_with_view`]'s, without the per-light terms. Inlined, so that a caller reading
    /// one term leaves the others' stores out.
    #[inline(always)]
    pub fn evaluate(&self, material: &Material, point: &SurfacePoint, v: DVec3) -> PointTerms {
        let scaled = normalised(self.model, self.specular_normalisation, material);
        let material = scaled.as_ref().unwrap_or(material);
        let n = surface_normal(self.two_sided, point);
        let mut sums = Sums::new(material, self.ambient);
        for pl in &self.lights {
            sums.add(&light_terms(self.model, pl, material, n, v, point.position));
        }
        sums.totals(n, v)
    }

    /// Each enabled light's terms at `point` with view vector `v`, handed to `sink` in the
    /// scene's order: the terms [`PreparedLighting::evaluate`] sums there, bit for bit (the
    /// same [`light_terms`] of the same inputs). Returns the unit normal they were computed
    /// with (flipped for a two-sided back face; zero where the normal is degenerate).
    pub fn each_light(
        &self,
        material: &Material,
        point: &SurfacePoint,
        v: DVec3,
        mut sink: impl FnMut(&LightTerms),
    ) -> DVec3 {
        let scaled = normalised(self.model, self.specular_normalisation, material);
        let material = scaled.as_ref().unwrap_or(material);
        let n = surface_normal(self.two_sided, point);
        for pl in &self.lights {
            sink(&light_terms(self.model, pl, material, n, v, point.position));
        }
        n
    }
}

/// One enabled light and its values that are the same at every point.
#[derive(Clone, Copy, Debug)]
pub(super) struct PreparedLight<'a> {
    index: usize,
    pub(super) light: &'a Light,
    pub(super) at: LightAt,
}

/// A light's geometry as [`light_terms`] reads it.
#[derive(Clone, Copy, Debug)]
pub(super) enum LightAt {
    /// `L`, the same at every point.
    Directional {
        l: DVec3,
    },
    Point {
        position: DVec3,
        attenuation: [f64; 3],
    },
    Spot {
        position: DVec3,
        attenuation: [f64; 3],
        /// The unit axis.
        axis: DVec3,
        /// [`spot_cone`] of the cutoff.
        cone: Option<f64>,
        exponent: f64,
    },
}

impl<'a> PreparedLight<'a> {
    #[inline]
    fn new(model: Model, index: usize, light: &'a Light) -> Self {
        let at = match light.kind {
            LightKind::Directional { direction } => LightAt::Directional {
                l: safe_normalize(-direction),
            },
            LightKind::Point { position, attenuation } => LightAt::Point {
                position,
                attenuation: attenuation.0,
            },
            LightKind::Spot {
                position,
                direction,
                cutoff,
                exponent,
                attenuation,
            } => LightAt::Spot {
                position,
                attenuation: attenuation.0,
                axis: safe_normalize(direction),
                cone: spot_cone(model, cutoff),
                exponent,
            },
        };
        Self { index, light, at }
    }
}

/// `material` with its specular coefficient scaled by [`specular_factor`], or `None` without
/// normalisation, so that the lecture's model reads `material` itself and copies nothing.
#[inline(always)]
pub(super) fn normalised(model: Model, normalisation: SpecularNormalisation, material: &Material) -> Option<Material> {
    match normalisation {
        SpecularNormalisation::None => None,
        SpecularNormalisation::Energy => Some(Material {
            specular: material.specular * specular_factor(model, normalisation, material.shininess),
            ..*material
        }),
    }
}

/// The unit normal the model uses at `point`: flipped for a two-sided back face, zero if
/// degenerate.
#[inline(always)]
pub(super) fn surface_normal(two_sided: bool, point: &SurfacePoint) -> DVec3 {
    let n = safe_normalize(point.normal);
    if two_sided && point.facing == Facing::Back {
        -n
    } else {
        n
    }
}

/// The running sums of a point's terms, light by light in the scene's order.
#[derive(Clone, Copy)]
pub(super) struct Sums {
    emission: Rgb,
    ambient: Rgb,
    diffuse: Rgb,
    specular: Rgb,
}

impl Sums {
    #[inline(always)]
    pub(super) fn new(material: &Material, scene_ambient: Rgb) -> Self {
        Sums {
            emission: material.emission,
            ambient: material.ambient * scene_ambient,
            diffuse: Rgb::ZERO,
            specular: Rgb::ZERO,
        }
    }

    #[inline(always)]
    fn add(&mut self, t: &LightTerms) {
        self.add_terms(t.ambient, t.diffuse, t.specular);
    }

    /// One light's ambient, diffuse and specular terms added, in that order.
    #[inline(always)]
    pub(super) fn add_terms(&mut self, ambient: Rgb, diffuse: Rgb, specular: Rgb) {
        self.ambient += ambient;
        self.diffuse += diffuse;
        self.specular += specular;
    }

    #[inline(always)]
    pub(super) fn totals(self, normal: DVec3, view: DVec3) -> PointTerms {
        let unclamped = self.emission + self.ambient + self.diffuse + self.specular;
        PointTerms {
            normal,
            view,
            emission: self.emission,
            ambient: self.ambient,
            diffuse: self.diffuse,
            specular: self.specular,
            unclamped,
            color: unclamped.clamp(Rgb::ZERO, Rgb::ONE),
        }
    }
}

/// One light's terms at the point `p` with unit normal `n` and view vector `v`: its
/// [`light_geometry`], then [`light_surface`], the specular power ([`Lobe::value`]) and
/// [`specular_term`], the parts [`super::batch`] runs stage by stage over many points.
#[inline(always)]
fn light_terms(model: Model, pl: &PreparedLight, material: &Material, n: DVec3, v: DVec3, p: DVec3) -> LightTerms {
    let g = light_geometry(&pl.at, p);
    let scale = g.f_rad * g.f_ang;
    let s = light_surface(model, pl.light, material, n, v, g.l, scale);
    LightTerms {
        index: pl.index,
        l: g.l,
        n_dot_l: s.n_dot_l,
        r_or_h: s.r_or_h,
        spec_cos: s.spec_cos,
        distance: g.distance,
        f_rad: g.f_rad,
        f_ang: g.f_ang,
        spot_cos: g.spot_cos,
        ambient: s.ambient,
        diffuse: s.diffuse,
        specular: specular_term(scale, s.lobe.value(material.shininess), material, pl.light),
    }
}

/// Where a light is seen from a point: `L`, the distance, and the radial and angular
/// attenuation factors (see [`LightTerms`]).
#[derive(Clone, Copy, Debug)]
pub(super) struct Geometry {
    pub(super) l: DVec3,
    pub(super) distance: Option<f64>,
    pub(super) f_rad: f64,
    pub(super) f_ang: f64,
    pub(super) spot_cos: Option<f64>,
}

/// A light's [`Geometry`] at the point `p`.
#[inline(always)]
pub(super) fn light_geometry(at: &LightAt, p: DVec3) -> Geometry {
    let mut g = Geometry {
        l: DVec3::ZERO,
        distance: None,
        f_rad: 1.0,
        f_ang: 1.0,
        spot_cos: None,
    };
    match *at {
        LightAt::Directional { l } => {
            g.l = l;
        }
        LightAt::Point { position, attenuation } => {
            let (d, l) = length_and_unit(position - p);
            g.l = l;
            g.distance = Some(d);
            g.f_rad = radial_attenuation(attenuation, d);
        }
        LightAt::Spot {
            position,
            attenuation,
            axis,
            cone,
            exponent,
        } => {
            let (d, l) = length_and_unit(position - p);
            g.l = l;
            g.distance = Some(d);
            g.f_rad = radial_attenuation(attenuation, d);
            let to_point = -g.l;
            g.spot_cos = Some(to_point.dot(axis).clamp(-1.0, 1.0));
            g.f_ang = match cone {
                None => 1.0,
                Some(versin_cutoff) => angular_attenuation(versine(to_point, axis), versin_cutoff, exponent),
            };
        }
    }
    g
}

/// The specular power a light's term still needs once its angles are known.
#[derive(Clone, Copy, Debug)]
pub(super) enum Lobe {
    /// No specular term (the light does not reach the point's lit side, no view vector or no
    /// half vector).
    Zero,
    /// Power 1 (OpenGL's shininess 0).
    One,
    /// [`lobe_of_versine`] of this versine and the shininess.
    Versine(f64),
}

impl Lobe {
    /// The power `p` of the specular term: `scale·p·ks·Is` where `p > 0`.
    #[inline(always)]
    pub(super) fn value(self, shininess: f64) -> f64 {
        match self {
            Lobe::Zero => 0.0,
            Lobe::One => 1.0,
            Lobe::Versine(x) => lobe_of_versine(x, shininess),
        }
    }
}

/// A light's terms at a point but the specular one, which waits for its [`Lobe`]'s power.
#[derive(Clone, Copy, Debug)]
pub(super) struct Surface {
    pub(super) n_dot_l: f64,
    pub(super) r_or_h: DVec3,
    pub(super) spec_cos: f64,
    pub(super) ambient: Rgb,
    pub(super) diffuse: Rgb,
    pub(super) lobe: Lobe,
}

/// A light's [`Surface`] terms at a point with unit normal `n` and view vector `v`, from its
/// `L` and attenuation `scale = f_rad·f_ang`.
#[inline(always)]
pub(super) fn light_surface(
    model: Model,
    light: &Light,
    material: &Material,
    n: DVec3,
    v: DVec3,
    l: DVec3,
    scale: f64,
) -> Surface {
    let n_dot_l = n.dot(l);
    let mut s = Surface {
        n_dot_l,
        r_or_h: DVec3::ZERO,
        spec_cos: 0.0,
        ambient: Rgb::ZERO,
        diffuse: Rgb::ZERO,
        lobe: Lobe::Zero,
    };
    match model {
        Model::Textbook => {
            s.r_or_h = 2.0 * n_dot_l * n - l;
            s.spec_cos = v.dot(s.r_or_h);
            if n_dot_l > 0.0 && scale > 0.0 {
                s.diffuse = scale * n_dot_l * material.diffuse * light.diffuse;
                // No view vector (the eye at the point): no specular term.
                if v != DVec3::ZERO {
                    s.lobe = Lobe::Versine(versine(v, s.r_or_h));
                }
            }
        }
        Model::OpenGl => {
            // L ≈ −V: L + V is zero or rounding noise and gives no half vector, so no
            // specular term (H = 0, N·H = 0 reported).
            let (length, h) = length_and_unit(l + v);
            let h_defined = length >= HALF_VECTOR_MIN;
            s.r_or_h = if h_defined { h } else { DVec3::ZERO };
            s.spec_cos = n.dot(s.r_or_h);
            if scale > 0.0 {
                s.ambient = scale * material.ambient * light.ambient;
                if n_dot_l > 0.0 {
                    s.diffuse = scale * n_dot_l * material.diffuse * light.diffuse;
                    // (max(N·H, 0))^s with 0^0 = 1: shininess 0 lights the whole N·L > 0
                    // side, as the spec and Mesa do, also where N·H ≤ 0.
                    s.lobe = if !h_defined {
                        Lobe::Zero
                    } else if material.shininess == 0.0 {
                        Lobe::One
                    } else {
                        Lobe::Versine(versine(n, s.r_or_h))
                    };
                }
            }
        }
    }
    s
}

/// The specular term `scale·p·ks·Is` for the power `p` ([`Lobe::value`]), zero where `p ≤ 0`.
#[inline(always)]
pub(super) fn specular_term(scale: f64, p: f64, material: &Material, light: &Light) -> Rgb {
    if p > 0.0 {
        scale * p * material.specular * light.specular
    } else {
        Rgb::ZERO
    }
}

/// The cone of a spotlight with cutoff `θ` (degrees, 0 to 180) in `model`, as both renderers
/// use it: `None` when there is no cone (OpenGL's 180: factor 1 everywhere), else
/// `Some(1 − cos θ)`, the [`versine_deg`] a point's `1 − cos φ` is compared with (`≤` is
/// inside). The textbook's 180 is `Some(2)`: every direction is inside.
pub fn spot_cone(model: Model, cutoff_deg: f64) -> Option<f64> {
    if cutoff_deg >= 180.0 {
        return match model {
            Model::OpenGl => None,
            Model::Textbook => Some(2.0),
        };
    }
    Some(versine_deg(cutoff_deg))
}

/// The spotlight factor for `versin_phi = 1 − cos φ` (the [`versine`] of the ray from the light
/// to the point and the spot axis), cutoff `θ` in degrees and exponent `e`.
///
/// OpenGL: `180` means no spotlight (factor 1); otherwise `max(cos φ, 0)^e` where `φ ≤ θ`
/// (the edge is inside), else 0. Textbook: `cos^al φ` where `φ ≤ θ`, else 0 (a cutoff of 180
/// still gives `cos^al φ`, 0 behind the light for `al > 0`). The power is
/// `exp(e·ln_1p(−versin_phi))` and the cone test `versin_phi ≤ 1 − cos θ`, both exact for tiny
/// angles, so exponents up to `1e30` and cutoffs down to `1e-6°` keep their shape.
pub fn spot_factor(model: Model, versin_phi: f64, cutoff_deg: f64, exponent: f64) -> f64 {
    match spot_cone(model, cutoff_deg) {
        None => 1.0,
        Some(versin_cutoff) => angular_attenuation(versin_phi, versin_cutoff, exponent),
    }
}
