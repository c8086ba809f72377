//! How much of a collimated beam each term sends back: the directional albedo of the model's
//! terms at the angle of incidence `θi`, in the lecture's units.
//!
//! The convention (`docs/energy.md`): a beam of irradiance `E` (measured across the beam)
//! meets the surface at `θi` from `N`, so `E·cos θi` arrives per unit area; the model's
//! intensity `I(ωo)` (per unit `Il = E`) is read as radiance leaving in direction `ωo`; the
//! directional albedo is what leaves over what arrives,
//! `ρ(θi) = ∫_{Ω+} I(ωo) cos θo dωo / cos θi`. Lambert's `kd·cos θi` gives `π·kd` at every
//! `θi`; the lecture's Phong lobe `ks·(V·R)^ns` gives `ks·2π/(ns+2)` at normal incidence. A
//! share above 1 means the term sends back more than arrives.
//!
//! Each lobe's integral is reduced to one dimension by integrating the azimuth in closed form;
//! that remaining integral is taken by [`integrate`] (adaptive Gauss–Kronrod) to within
//! [`ALBEDO_TOLERANCE`] of the lobe's normal-incidence albedo, and the bound it reports is
//! returned with the value.

use std::f64::consts::{FRAC_PI_2, PI};

use super::maths::lobe_of_versine;
use super::model::Model;
use super::normalisation::{SpecularNormalisation, phong_albedo_normal, specular_factor};
use super::quadrature::{Quadrature, integrate};
use super::{Material, Rgb};

/// The quadratures' absolute tolerance, relative to the lobe's albedo at normal incidence
/// (`2π/(ns+2)`): each [`Quadrature::error`] is at most this times that, over `cos θi`.
pub const ALBEDO_TOLERANCE: f64 = 1e-11;

/// Lambert's directional albedo per unit `kd`: `∫ cos θo dωo = π` (sr) for `0 ≤ θi < 90°`,
/// 0 from 90° on (no light arrives).
pub fn lambert_albedo(theta_i: f64) -> f64 {
    if incident(theta_i) { PI } else { 0.0 }
}

fn incident(theta_i: f64) -> bool {
    (0.0..FRAC_PI_2).contains(&theta_i)
}

/// `cos^e θ` for `0 ≤ θ ≤ π/2` as the model takes it (from the versine `2 sin²(θ/2)`, so exact
/// for tiny angles and huge exponents).
fn cos_pow(theta: f64, e: f64) -> f64 {
    let s = (0.5 * theta).sin();
    lobe_of_versine(2.0 * s * s, e)
}

/// Break points for a lobe `cos^e` peaked at `from`: `from + w·2^k` for the lobe's width
/// `w = 1/√(e+1)`, inside `(from, to)`, with both ends.
fn lobe_breaks(from: f64, to: f64, e: f64, extra: &[f64]) -> Vec<f64> {
    let mut b = vec![from, to];
    b.extend(extra.iter().copied().filter(|x| *x > from && *x < to));
    let mut x = (e + 1.0).sqrt().recip() / 4.0;
    while from + x < to {
        b.push(from + x);
        x *= 2.0;
    }
    b.sort_by(f64::total_cmp);
    b
}

/// The lecture's Phong lobe `(V·R)^ns` (0 where `V·R ≤ 0`), per unit `ks`, at `θi` radians.
///
/// In coordinates about `R` (polar angle `α`, azimuth `β`) the outgoing `cos θo` is
/// `a + b·cos β` with `a = cos θi cos α`, `b = sin θi sin α`; for `α ≤ π/2 − θi` the whole
/// circle is above the horizon and the azimuth gives `2π·a`, so that part is
/// `2π(1 − sin^{ns+2} θi)/(ns+2)` in closed form (divided by `cos θi`, it is the whole answer
/// at normal incidence). Beyond, the azimuth over `a + b cos β > 0` gives
/// `2(a·(π − acos(a/b)) + √(sin²θi − cos²α))`, integrated numerically. Grows like
/// `1/cos θi` towards 90°; 0 from 90° on.
pub fn phong_albedo(ns: f64, theta_i: f64) -> Quadrature {
    if !incident(theta_i) {
        return Quadrature::default();
    }
    let (si, ci) = theta_i.sin_cos();
    let closed = 2.0 * PI * (1.0 - si.powf(ns + 2.0)) / (ns + 2.0);
    let start = FRAC_PI_2 - theta_i;
    if si == 0.0 {
        return Quadrature {
            value: closed,
            error: 0.0,
        };
    }
    let f = |alpha: f64| {
        let (sa, ca) = alpha.sin_cos();
        let (a, b) = (ci * ca, si * sa);
        if b <= 0.0 {
            return 0.0;
        }
        let beta0 = PI - (a / b).clamp(-1.0, 1.0).acos();
        let h = 2.0 * (a * beta0 + (si * si - ca * ca).max(0.0).sqrt());
        cos_pow(alpha, ns) * sa * h
    };
    let tolerance = ALBEDO_TOLERANCE * phong_albedo_normal(ns) * ci;
    let q = integrate(f, &lobe_breaks(start, FRAC_PI_2, ns, &[]), tolerance);
    Quadrature {
        value: closed + q.value / ci,
        error: q.error / ci,
    }
}

/// OpenGL's Blinn lobe `(N·H)^s`, `H = normalize(L + V)`, per unit `Ks`, at `θi` radians.
///
/// Over the half vector (`dωo = 4(L·H) dωH`, polar angle `θh` from `N`, azimuth `φ` from the
/// plane of incidence) the integrand is `cos^s θh · 4x(2x cos θh − cos θi)` with
/// `x = L·H = p + q cos φ`, `p = cos θi cos θh`, `q = sin θi sin θh`, where `cos θo =
/// 2x cos θh − cos θi > 0`. Its azimuth is a quadratic in `cos φ` over `|φ| ≤ φ0` and is
/// integrated in closed form; the whole circle counts up to `θh = (π/2 − θi)/2` and none of
/// it from `(π/2 + θi)/2` on, and between the two `θh` is integrated numerically, as is the
/// rest. `π/cos θi` at `s = 0`; 0 from 90° on.
pub fn blinn_albedo(s: f64, theta_i: f64) -> Quadrature {
    if !incident(theta_i) {
        return Quadrature::default();
    }
    let (si, ci) = theta_i.sin_cos();
    let (full, end) = (0.5 * (FRAC_PI_2 - theta_i), 0.5 * (FRAC_PI_2 + theta_i));
    let f = |th: f64| {
        let (sh, c) = th.sin_cos();
        let (p, q) = (ci * c, si * sh);
        let a = 8.0 * c * p * p - 4.0 * ci * p;
        let b = 16.0 * c * p * q - 4.0 * ci * q;
        let cc = 8.0 * c * q * q;
        let whole = 2.0 * PI * a + PI * cc;
        let g = if th <= full {
            whole
        } else if q <= 0.0 {
            0.0
        } else {
            let k = (ci / (2.0 * c) - p) / q;
            if k <= -1.0 {
                whole
            } else if k >= 1.0 {
                0.0
            } else {
                let phi0 = k.acos();
                let (sp, cp) = phi0.sin_cos();
                2.0 * a * phi0 + 2.0 * b * sp + cc * (phi0 + sp * cp)
            }
        };
        cos_pow(th, s) * sh * g.max(0.0)
    };
    let tolerance = ALBEDO_TOLERANCE * phong_albedo_normal(s) * ci;
    let q = integrate(f, &lobe_breaks(0.0, end, s, &[full]), tolerance);
    Quadrature {
        value: q.value / ci,
        error: q.error / ci,
    }
}

/// The specular lobe's albedo of `model` per unit `ks`, without normalisation:
/// [`phong_albedo`] for the textbook, [`blinn_albedo`] for OpenGL.
pub fn lobe_albedo(model: Model, ns: f64, theta_i: f64) -> Quadrature {
    match model {
        Model::Textbook => phong_albedo(ns, theta_i),
        Model::OpenGl => blinn_albedo(ns, theta_i),
    }
}

/// The share of a collimated white beam (`Il = 1` in every channel) that a material sends
/// back, per term, at `θi` radians: what the energy instrument plots.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Albedo {
    /// `π·kd` (0 from 90° on).
    pub diffuse: Rgb,
    /// `ks · factor · lobe`, the factor that of the scene's normalisation.
    pub specular: Rgb,
    /// A bound on the error of every channel of `specular` (and so of the sum).
    pub error: f64,
}

impl Albedo {
    /// Diffuse + specular: what the beam's light sends back in all (the ambient term is not
    /// the beam's).
    pub fn total(&self) -> Rgb {
        self.diffuse + self.specular
    }
}

/// The albedo of `material`'s diffuse and specular terms in `model` with `normalisation`, at
/// `θi` radians (`0 ≤ θi < π/2`; 0 beyond).
pub fn directional_albedo(
    model: Model,
    normalisation: SpecularNormalisation,
    material: &Material,
    theta_i: f64,
) -> Albedo {
    let ns = material.shininess;
    let lobe = lobe_albedo(model, ns, theta_i);
    let factor = specular_factor(model, normalisation, ns);
    Albedo {
        diffuse: material.diffuse * lambert_albedo(theta_i),
        specular: material.specular * (factor * lobe.value),
        error: material.specular.abs().max_element() * factor * lobe.error,
    }
}
