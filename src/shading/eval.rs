//! Evaluation of one surface point: the colour and every term of the model.

use glam::DVec3;
use serde::{Deserialize, Serialize};

use super::maths::{angular_attenuation, radial_attenuation, safe_normalize};
use super::{Light, LightKind, Material, Rgb};

/// Which illumination model to evaluate.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Model {
    /// The lecture's model (Hearn & Baker): `I = ke + ka·Ia + Σ f_rad·f_ang·(kd·Il·(N·L) +
    /// ks·Il·(V·R)^ns)` with the Phong reflection vector `R = 2(N·L)N − L`.
    #[default]
    Textbook,
    /// OpenGL 1.x fixed-function lighting: `ke + ka·Ia + Σ att·spot·(Ka·La + (N·L)·Kd·Ld +
    /// f·(N·H)^s·Ks·Ls)`, Blinn half vector `H = normalize(L + V)`, per-light ambient.
    #[serde(rename = "opengl")]
    OpenGl,
}

impl Model {
    /// The scene-file spelling: `"textbook"` or `"opengl"`.
    pub fn name(self) -> &'static str {
        match self {
            Model::Textbook => "textbook",
            Model::OpenGl => "opengl",
        }
    }
}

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

/// `cos^e` of the angle between unit vectors `a` and `b`, or 0 where `a·b ≤ 0`.
///
/// Uses `1 − a·b = |a − b|²/2`, which keeps full relative precision when the angle is tiny, and
/// `x^e = exp(e·ln(1 − |a−b|²/2))` through `ln_1p`, so exponents up to `1e30` stay accurate.
fn cos_power(a: DVec3, b: DVec3, e: f64) -> f64 {
    let half_d2 = 0.5 * (a - b).length_squared();
    if half_d2 >= 1.0 {
        return 0.0;
    }
    if e == 0.0 {
        return 1.0;
    }
    (e * (-half_d2).ln_1p()).exp()
}

/// Distance `|v|` without overflow for huge coordinates.
fn safe_length(v: DVec3) -> f64 {
    let m = v.abs().max_element();
    if !m.is_finite() || m <= 0.0 {
        return if m.is_infinite() { f64::MAX } else { 0.0 };
    }
    m * (v / m).length()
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
    mut sink: impl FnMut(&LightTerms),
) -> PointTerms {
    let mut n = safe_normalize(point.normal);
    if lighting.two_sided && point.facing == Facing::Back {
        n = -n;
    }
    let v = if viewer.local {
        safe_normalize(viewer.eye - point.position)
    } else {
        safe_normalize(viewer.direction)
    };

    let emission = material.emission;
    let mut ambient = material.ambient * lighting.ambient;
    let mut diffuse = Rgb::ZERO;
    let mut specular = Rgb::ZERO;

    for (index, light) in lighting.lights.iter().enumerate() {
        if !light.enabled {
            continue;
        }
        let mut t = LightTerms {
            index,
            f_rad: 1.0,
            f_ang: 1.0,
            ..Default::default()
        };
        match light.kind {
            LightKind::Directional { direction } => {
                t.l = safe_normalize(-direction);
            }
            LightKind::Point { position, attenuation } => {
                let to_light = position - point.position;
                let d = safe_length(to_light);
                t.l = safe_normalize(to_light);
                t.distance = Some(d);
                t.f_rad = radial_attenuation(attenuation.0, d);
            }
            LightKind::Spot {
                position,
                direction,
                cutoff,
                exponent,
                attenuation,
            } => {
                let to_light = position - point.position;
                let d = safe_length(to_light);
                t.l = safe_normalize(to_light);
                t.distance = Some(d);
                t.f_rad = radial_attenuation(attenuation.0, d);
                let cos_phi = (-t.l).dot(safe_normalize(direction));
                t.spot_cos = Some(cos_phi);
                t.f_ang = spot_factor(lighting.model, cos_phi, cutoff, exponent);
            }
        }
        t.n_dot_l = n.dot(t.l);
        let scale = t.f_rad * t.f_ang;
        match lighting.model {
            Model::Textbook => {
                t.r_or_h = 2.0 * t.n_dot_l * n - t.l;
                t.spec_cos = v.dot(t.r_or_h);
                if t.n_dot_l > 0.0 && scale > 0.0 {
                    t.diffuse = scale * t.n_dot_l * material.diffuse * light.diffuse;
                    let p = cos_power(v, t.r_or_h, material.shininess);
                    if p > 0.0 {
                        t.specular = scale * p * material.specular * light.specular;
                    }
                }
            }
            Model::OpenGl => {
                t.r_or_h = safe_normalize(t.l + v);
                t.spec_cos = n.dot(t.r_or_h);
                if scale > 0.0 {
                    t.ambient = scale * material.ambient * light.ambient;
                    if t.n_dot_l > 0.0 {
                        t.diffuse = scale * t.n_dot_l * material.diffuse * light.diffuse;
                        let p = cos_power(n, t.r_or_h, material.shininess);
                        if p > 0.0 {
                            t.specular = scale * p * material.specular * light.specular;
                        }
                    }
                }
            }
        }
        ambient += t.ambient;
        diffuse += t.diffuse;
        specular += t.specular;
        sink(&t);
    }

    let unclamped = emission + ambient + diffuse + specular;
    PointTerms {
        normal: n,
        view: v,
        emission,
        ambient,
        diffuse,
        specular,
        unclamped,
        color: unclamped.clamp(Rgb::ZERO, Rgb::ONE),
    }
}

/// The spotlight factor for `cos φ`, cutoff `θ` in degrees and exponent `e`.
///
/// OpenGL: `180` means no spotlight (factor 1); otherwise `max(cos φ, 0)^e` where
/// `cos φ ≥ cos θ`, else 0. Textbook: `cos^al φ` where `φ ≤ θ`, else 0 (a cutoff of 180 still
/// gives `cos^al φ`, 0 behind the light for `al > 0`).
pub fn spot_factor(model: Model, cos_phi: f64, cutoff_deg: f64, exponent: f64) -> f64 {
    if model == Model::OpenGl && cutoff_deg >= 180.0 {
        return 1.0;
    }
    let cos_cutoff = if cutoff_deg >= 180.0 {
        -1.0
    } else {
        cutoff_deg.to_radians().cos()
    };
    angular_attenuation(cos_phi, cos_cutoff, exponent)
}
