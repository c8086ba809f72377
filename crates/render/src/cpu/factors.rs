//! Factor maps: one factor of one light's term at every covered pixel, in f64, from the same
//! per-light evaluation the shading uses ([`PreparedLighting::each_light`]), so that a map
//! and the images it explains have one definition of N·L, V·R (or N·H), φ, d, f_rad and
//! f_ang.

use glam::DVec3;
use rayon::prelude::*;

use lightlab_model::mesh::Mesh;
use lightlab_model::scene::Scene;
use lightlab_model::shading::{
    LightKind, LightTerms, Model, PreparedLighting, SurfacePoint, safe_normalize, spot_cone, versine, view_vector,
};

use super::raster::rasterize;

/// One factor of a light's term at a surface point.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum Factor {
    /// `N·L`, the cosine of the angle of incidence, signed, in `[−1, 1]`.
    #[default]
    NDotL,
    /// Textbook: `V·R` (Phong's reflection vector); OpenGL: `N·H` (Blinn's half vector).
    /// Signed, in `[−1, 1]`.
    SpecCos,
    /// φ, the angle between a spotlight's axis and the ray from the light to the point,
    /// degrees in `[0, 180]`.
    SpotAngle,
    /// d, the distance from the light to the point, scene units, ≥ 0.
    Distance,
    /// The radial attenuation `f_rad(d) = 1/(a0 + a1·d + a2·d²)`, > 0.
    FRad,
    /// The angular (spot) attenuation `f_ang = cos^al φ` inside the cone, in `[0, 1]`.
    FAng,
}

impl Factor {
    /// Every factor, in display order.
    pub const ALL: [Factor; 6] = [
        Factor::NDotL,
        Factor::SpecCos,
        Factor::SpotAngle,
        Factor::Distance,
        Factor::FRad,
        Factor::FAng,
    ];

    /// The factor's name in `model`'s notation (`V·R` textbook, `N·H` OpenGL).
    pub fn name(self, model: Model) -> &'static str {
        match self {
            Factor::NDotL => "N·L",
            Factor::SpecCos => match model {
                Model::Textbook => "V·R",
                Model::OpenGl => "N·H",
            },
            Factor::SpotAngle => "φ",
            Factor::Distance => "d",
            Factor::FRad => "f_rad",
            Factor::FAng => "f_ang",
        }
    }

    /// The factor's unit as written after a value (`°` for φ, empty for the others).
    pub fn unit(self) -> &'static str {
        match self {
            Factor::SpotAngle => "°",
            _ => "",
        }
    }
}

/// Why a factor has no value at a covered pixel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Undefined {
    /// The interpolated normal is zero: there is no N (no N·L, no V·R or N·H).
    NoNormal,
    /// The light is at the point: there is no L.
    LightAtPoint,
    /// Textbook: the eye is at the point, so there is no V (no V·R).
    NoView,
    /// OpenGL: `L ≈ −V`, so `L + V` gives no half vector H (no N·H; the model has no specular
    /// term there).
    NoHalfVector,
    /// A directional light has no position: no d and no f_rad (the model uses f_rad = 1).
    Directional,
    /// A point or directional light has no spot axis: no φ and no f_ang (the model uses
    /// f_ang = 1).
    NotSpot,
    /// The point is outside the spotlight's cone: no `cos^al φ` (the model uses f_ang = 0, and
    /// the light adds nothing there).
    OutsideCone,
}

impl Undefined {
    /// A short explanation, for the map's legend and the pointer's readout.
    pub fn explain(self) -> &'static str {
        match self {
            Undefined::NoNormal => "no normal here (it interpolates to zero)",
            Undefined::LightAtPoint => "the light is at the point: no L",
            Undefined::NoView => "the eye is at the point: no V",
            Undefined::NoHalfVector => "L ≈ −V: no half vector H (no specular term)",
            Undefined::Directional => "a directional light has no position (the model uses f_rad = 1)",
            Undefined::NotSpot => "not a spotlight: no axis (the model uses f_ang = 1)",
            Undefined::OutsideCone => "outside the spotlight's cone (the model uses f_ang = 0)",
        }
    }
}

/// A factor at one covered pixel: its value, or why it has none.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FactorValue {
    /// The factor's value (finite).
    Defined(f64),
    /// The factor does not exist at this point.
    Undefined(Undefined),
}

/// One factor of one light over the image, row-major from the top-left pixel.
#[derive(Clone, Debug, PartialEq)]
pub struct FactorMap {
    /// Image size in pixels.
    pub width: u32,
    pub height: u32,
    /// The factor mapped.
    pub factor: Factor,
    /// The light's index in the scene's list.
    pub light: usize,
    /// Per pixel: `None` where the background shows, else the factor there.
    pub values: Vec<Option<FactorValue>>,
}

impl FactorMap {
    /// The factor at pixel (`x`, `y`): `None` outside the image or on the background.
    pub fn at(&self, x: u32, y: u32) -> Option<FactorValue> {
        if x >= self.width || y >= self.height {
            return None;
        }
        self.values[y as usize * self.width as usize + x as usize]
    }

    /// The smallest and largest defined value, `None` when no pixel has one.
    pub fn range(&self) -> Option<(f64, f64)> {
        self.values.iter().fold(None, |acc, v| match (acc, v) {
            (None, Some(FactorValue::Defined(x))) => Some((*x, *x)),
            (Some((lo, hi)), Some(FactorValue::Defined(x))) => Some((lo.min(*x), hi.max(*x))),
            (acc, _) => acc,
        })
    }

    /// Each reason a covered pixel has no value, with how many pixels have it, in
    /// [`Undefined`]'s order.
    pub fn undefined_counts(&self) -> Vec<(Undefined, usize)> {
        let mut counts = std::collections::BTreeMap::new();
        for v in &self.values {
            if let Some(FactorValue::Undefined(u)) = v {
                *counts.entry(*u).or_insert(0usize) += 1;
            }
        }
        counts.into_iter().collect()
    }
}

/// The map of `factor` for light `light` (its index in `scene.lights`) over a
/// `width`×`height` image of `scene`, at every pixel the object covers (the rasterizer's
/// visibility, as [`super::render`] has it).
///
/// Each pixel's point and normal are interpolated as per-pixel shading interpolates them,
/// whatever the scene's shading (Gouraud and flat shading light the vertices or faces
/// instead; their factors are not the pixel's). A switched-off light is mapped as if it were
/// on: the factors are its geometry. `None` when `light` is not in the scene.
pub fn factor_map(
    scene: &Scene,
    mesh: &Mesh,
    width: u32,
    height: u32,
    light: usize,
    factor: Factor,
) -> Option<FactorMap> {
    if light >= scene.lights.len() {
        return None;
    }
    // The light alone, on: the prepared lighting then holds exactly its terms.
    let mut one = scene.clone();
    for (k, l) in one.lights.iter_mut().enumerate() {
        l.enabled = k == light;
    }
    let one = &*one.in_world();
    let lighting = PreparedLighting::new(&one.lighting());
    let viewer = one.viewer();
    let model = one.model;
    let kind = one.lights[light].kind;
    let cone = match kind {
        LightKind::Spot { direction, cutoff, .. } => Some((safe_normalize(direction), spot_cone(model, cutoff))),
        _ => None,
    };
    let coverage = rasterize(one, mesh, width, height);
    let values = coverage
        .fragments
        .par_iter()
        .map(|f| {
            let f = f.as_ref()?;
            let t = f.triangle as usize;
            let tri = &mesh.indices[3 * t..3 * t + 3];
            let [i0, i1, i2] = [tri[0] as usize, tri[1] as usize, tri[2] as usize];
            let b = f.bary;
            let position = mesh.positions[i0] * b.x + mesh.positions[i1] * b.y + mesh.positions[i2] * b.z;
            let normal = mesh.normals[i0] * b.x + mesh.normals[i1] * b.y + mesh.normals[i2] * b.z;
            let point = SurfacePoint {
                position,
                normal,
                facing: f.facing,
            };
            let v = view_vector(&viewer, position);
            let mut terms = None;
            let n = lighting.each_light(&one.material, &point, v, |lt| terms = Some(*lt));
            Some(match terms {
                Some(lt) => factor_of(factor, model, &lt, n, v, cone),
                // Unreachable: the light was switched on above.
                None => FactorValue::Undefined(Undefined::NotSpot),
            })
        })
        .collect();
    Some(FactorMap {
        width,
        height,
        factor,
        light,
        values,
    })
}

/// `factor` from one light's terms `t` at a point with unit normal `n` and view vector `v`;
/// `cone` is a spotlight's unit axis and [`spot_cone`] (`None` for other lights).
fn factor_of(
    factor: Factor,
    model: Model,
    t: &LightTerms,
    n: DVec3,
    v: DVec3,
    cone: Option<(DVec3, Option<f64>)>,
) -> FactorValue {
    use FactorValue::{Defined, Undefined as No};
    let has_l = t.l != DVec3::ZERO;
    let cosine = |value: f64| {
        if n == DVec3::ZERO {
            No(Undefined::NoNormal)
        } else if !has_l {
            No(Undefined::LightAtPoint)
        } else {
            Defined(value)
        }
    };
    match factor {
        Factor::NDotL => cosine(t.n_dot_l),
        Factor::SpecCos => match cosine(t.spec_cos) {
            Defined(_) if model == Model::Textbook && v == DVec3::ZERO => No(Undefined::NoView),
            Defined(_) if model == Model::OpenGl && t.r_or_h == DVec3::ZERO => No(Undefined::NoHalfVector),
            other => other,
        },
        Factor::Distance => t.distance.map_or(No(Undefined::Directional), Defined),
        Factor::FRad => match t.distance {
            Some(_) => Defined(t.f_rad),
            None => No(Undefined::Directional),
        },
        Factor::SpotAngle => match (cone, t.spot_cos) {
            (Some(_), Some(_)) if !has_l => No(Undefined::LightAtPoint),
            (Some(_), Some(c)) => Defined(c.acos().to_degrees()),
            _ => No(Undefined::NotSpot),
        },
        Factor::FAng => match cone {
            None => No(Undefined::NotSpot),
            Some(_) if !has_l => No(Undefined::LightAtPoint),
            // The shading's own cone test: the versine of the ray and the axis against the
            // cutoff's (`angular_attenuation` is 0 outside).
            Some((axis, Some(versin_cutoff))) if versine(-t.l, axis) > versin_cutoff => No(Undefined::OutsideCone),
            Some(_) => Defined(t.f_ang),
        },
    }
}
