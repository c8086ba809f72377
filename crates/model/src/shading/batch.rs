//! The model at many points at once: [`PreparedLighting::evaluate_batch`] gives, point by
//! point, [`PreparedLighting::evaluate`]'s totals bit for bit, but runs each stage of the
//! evaluation over all the points before the next stage, a plane of numbers per coordinate.
//! Each lane's arithmetic is the scalar evaluation's, the same operations on the same numbers
//! in the same order; what changes is that the lanes are independent, so that the compiler can
//! run several side by side in one vector register and the processor can overlap their long
//! chains of divisions and square roots. The selects below stand where the scalar code
//! branches: both sides are worked out and one is kept, which gives the branch's value.
//! Spotlights' cone and every specular power (`exp`, `ln_1p`) are taken lane by lane with
//! the scalar functions themselves.

// A lane `i` indexes many planes at once; a loop over `0..BATCH` is the form the compiler
// turns into vector code.
#![allow(clippy::needless_range_loop)]

use glam::DVec3;

use super::eval::{LightAt, PreparedLight, light_geometry, normalised};
use super::maths::{HALF_VECTOR_MIN, RADIAL_DENOMINATOR_MIN, lobe_of_versine};
use super::{Facing, Material, Model, PointTerms, PreparedLighting, Rgb, SurfacePoint, Term, Viewer};

/// The most points one [`PreparedLighting::evaluate_batch`] takes.
pub const BATCH: usize = 64;

// A batch's sides are the bits of a `u64`.
const _: () = assert!(BATCH == 64);

/// One number per lane.
type Plane = [f64; BATCH];

/// A vector per lane, a [`Plane`] per coordinate.
#[derive(Clone, Copy)]
struct Planes {
    x: Plane,
    y: Plane,
    z: Plane,
}

impl Planes {
    const ZERO: Planes = Planes {
        x: [0.0; BATCH],
        y: [0.0; BATCH],
        z: [0.0; BATCH],
    };

    /// Every lane `v`.
    #[inline(always)]
    fn splat(v: DVec3) -> Planes {
        Planes {
            x: [v.x; BATCH],
            y: [v.y; BATCH],
            z: [v.z; BATCH],
        }
    }

    /// The planes of x, y and z.
    #[inline(always)]
    fn coordinates(&self) -> [&Plane; 3] {
        [&self.x, &self.y, &self.z]
    }

    #[inline(always)]
    fn get(&self, i: usize) -> DVec3 {
        DVec3::new(self.x[i], self.y[i], self.z[i])
    }
}

/// The unit normal, the view vector and the four sums at every lane of a batch.
struct BatchSums<'a> {
    normal: &'a Planes,
    view: &'a Planes,
    emission: &'a Planes,
    ambient: &'a Planes,
    diffuse: &'a Planes,
    specular: &'a Planes,
}

/// glam's `max` of two numbers (`max_element`'s): `a` where `a > b`, else `b`.
#[inline(always)]
fn greater(a: f64, b: f64) -> f64 {
    if a > b { a } else { b }
}

/// [`super::safe_normalize`] of `(x, y, z)` and, as `length_and_unit` gives them, the scaled
/// length `m·|s|` (`f64::MAX` for an infinite vector, 0 for a zero or NaN one).
// `!(m <= 0.0)`: the scalar test, NaN included (a NaN `m` is not finite either).
#[allow(clippy::neg_cmp_op_on_partial_ord)]
#[inline(always)]
fn length_and_unit(x: f64, y: f64, z: f64) -> (f64, f64, f64, f64) {
    let m = greater(greater(x.abs(), y.abs()), z.abs());
    let ok = m.is_finite() & !(m <= 0.0);
    let (sx, sy, sz) = (x / m, y / m, z / m);
    let len = (sx * sx + sy * sy + sz * sz).sqrt();
    let unit = ok & (len > 0.0);
    let d = if ok {
        m * len
    } else if m.is_infinite() {
        f64::MAX
    } else {
        0.0
    };
    if unit {
        (d, sx / len, sy / len, sz / len)
    } else {
        (d, 0.0, 0.0, 0.0)
    }
}

/// [`super::versine`] of `(ax, ay, az)` and `(bx, by, bz)`.
#[inline(always)]
fn versine(a: (f64, f64, f64), b: (f64, f64, f64)) -> f64 {
    let c = (a.0 * b.0 + a.1 * b.1 + a.2 * b.2).clamp(-1.0, 1.0);
    let (dx, dy, dz) = (a.0 - b.0, a.1 - b.1, a.2 - b.2);
    if c > 0.5 {
        0.5 * (dx * dx + dy * dy + dz * dz)
    } else {
        1.0 - c
    }
}

/// [`super::radial_attenuation`].
#[inline(always)]
fn radial(a: [f64; 3], d: f64) -> f64 {
    let denom = a[0] + d * (a[1] + a[2] * d);
    if denom.is_nan() {
        0.0
    } else {
        1.0 / denom.max(RADIAL_DENOMINATOR_MIN)
    }
}

/// Which power a lane's specular term takes ([`Lobe`], as numbers that a vector select can
/// carry): none, 1, or [`lobe_of_versine`] of the lane's versine.
const LOBE_ZERO: f64 = 0.0;
const LOBE_ONE: f64 = 1.0;
const LOBE_VERSINE: f64 = 2.0;

/// The points of one [`PreparedLighting::evaluate_batch`], a plane per coordinate: the
/// interpolated position and normal and the side seen.
pub struct Points {
    len: usize,
    position: Planes,
    normal: Planes,
    /// Bit `i` set where point `i` is seen from the back ([`BATCH`] is 64).
    back: u64,
}

impl Default for Points {
    fn default() -> Self {
        Points {
            len: 0,
            position: Planes::ZERO,
            normal: Planes::ZERO,
            back: 0,
        }
    }
}

impl Points {
    /// How many points are held (0 to [`BATCH`]).
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether no point is held.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Whether [`BATCH`] points are held.
    pub fn is_full(&self) -> bool {
        self.len == BATCH
    }

    /// Empties the batch.
    pub fn clear(&mut self) {
        self.len = 0;
    }

    /// Room for up to `n` more points, all seen from side `facing`, as many as fit: their
    /// positions' and normals' lanes, a slice per coordinate (each as long as the number of
    /// points added), for the caller to fill. They are held from now on, point `j` as if
    /// [`Points::push`]ed with `(position[..][j], normal[..][j])` once filled.
    #[inline(always)]
    pub fn push_lanes(&mut self, n: usize, facing: Facing) -> ([&mut [f64]; 3], [&mut [f64]; 3]) {
        let at = self.len;
        let n = n.min(BATCH - at);
        // Every lane from `at` on (those past the new points are written again by the next
        // ones, or never read).
        let from_at = u64::MAX.checked_shl(at as u32).unwrap_or(0);
        self.back = if facing == Facing::Back {
            self.back | from_at
        } else {
            self.back & !from_at
        };
        self.len = at + n;
        let (p, q) = (&mut self.position, &mut self.normal);
        (
            [&mut p.x[at..at + n], &mut p.y[at..at + n], &mut p.z[at..at + n]],
            [&mut q.x[at..at + n], &mut q.y[at..at + n], &mut q.z[at..at + n]],
        )
    }

    /// Adds `point` (ignored once [`BATCH`] are held).
    #[inline(always)]
    pub fn push(&mut self, point: &SurfacePoint) {
        let i = self.len;
        if i == BATCH {
            return;
        }
        let (p, n) = (point.position, point.normal);
        (self.position.x[i], self.position.y[i], self.position.z[i]) = (p.x, p.y, p.z);
        (self.normal.x[i], self.normal.y[i], self.normal.z[i]) = (n.x, n.y, n.z);
        let bit = 1u64 << i;
        self.back = if point.facing == Facing::Back {
            self.back | bit
        } else {
            self.back & !bit
        };
        self.len = i + 1;
    }
}

impl PreparedLighting<'_> {
    /// [`PreparedLighting::evaluate`] at each of `points`, with the view vector
    /// [`super::view_vector`]`(viewer, position)`, handed to `put(i, terms, value)` in order:
    /// `terms` is `self.evaluate(material, &point_i, view_vector(viewer, position_i))` bit for
    /// bit and `value` its `terms.term(term)`, chosen as a value (a caller that reads only it
    /// does not read the terms back from memory). Inlined, so that a caller reading one term
    /// leaves the others' stores out, and so that it is compiled for the caller's vector width.
    #[inline(always)]
    pub fn evaluate_batch(
        &self,
        material: &Material,
        points: &Points,
        viewer: &Viewer,
        term: Term,
        mut put: impl FnMut(usize, &PointTerms, Rgb),
    ) {
        self.with_batch_sums(material, points, viewer, |sums| {
            let BatchSums {
                normal,
                view,
                emission,
                ambient,
                diffuse,
                specular,
            } = sums;
            // The totals (Sums::totals).
            for i in 0..points.len {
                let (e, a, d, s) = (emission.get(i), ambient.get(i), diffuse.get(i), specular.get(i));
                let unclamped = e + a + d + s;
                let value = match term {
                    Term::Full => unclamped,
                    Term::Emission => e,
                    Term::Ambient => a,
                    Term::Diffuse => d,
                    Term::Specular => s,
                };
                put(
                    i,
                    &PointTerms {
                        normal: normal.get(i),
                        view: view.get(i),
                        emission: e,
                        ambient: a,
                        diffuse: d,
                        specular: s,
                        unclamped,
                        color: unclamped.clamp(Rgb::ZERO, Rgb::ONE),
                    },
                    value,
                );
            }
        })
    }

    /// [`PreparedLighting::evaluate_batch`]'s `value` at each of `points`, a plane per channel:
    /// lane `i` of `out` for point `i` (the lanes past [`Points::len`] hold numbers of no
    /// meaning), worked out lane beside lane. Inlined, as `evaluate_batch` is.
    #[inline(always)]
    pub fn evaluate_batch_term(
        &self,
        material: &Material,
        points: &Points,
        viewer: &Viewer,
        term: Term,
        out: &mut [[f64; BATCH]; 3],
    ) {
        self.with_batch_sums(material, points, viewer, |sums| {
            let (e, a, d, s) = (sums.emission, sums.ambient, sums.diffuse, sums.specular);
            let [ox, oy, oz] = out;
            match term {
                Term::Full => {
                    // `e + a + d + s` (Sums::totals), coordinate by coordinate.
                    let (e, a, d, s) = (e.coordinates(), a.coordinates(), d.coordinates(), s.coordinates());
                    for (c, to) in [ox, oy, oz].into_iter().enumerate() {
                        let (e, a, d, s) = (&e[c], &a[c], &d[c], &s[c]);
                        for i in 0..BATCH {
                            to[i] = e[i] + a[i] + d[i] + s[i];
                        }
                    }
                }
                Term::Emission | Term::Ambient | Term::Diffuse | Term::Specular => {
                    let from = match term {
                        Term::Emission => e,
                        Term::Ambient => a,
                        Term::Diffuse => d,
                        _ => s,
                    };
                    (*ox, *oy, *oz) = (from.x, from.y, from.z);
                }
            }
        })
    }

    /// Every term of [`PreparedLighting::evaluate_batch`] at each of `points`, in
    /// [`Term::ALL`] order, a plane per channel: `out[k][c][i]` is channel `c` of
    /// `terms.term(Term::ALL[k])` at point `i`, bit for bit (the lanes past [`Points::len`]
    /// hold numbers of no meaning), worked out lane beside lane. Inlined, as
    /// `evaluate_batch` is.
    #[inline(always)]
    pub fn evaluate_batch_terms(
        &self,
        material: &Material,
        points: &Points,
        viewer: &Viewer,
        out: &mut [[[f64; BATCH]; 3]; 5],
    ) {
        const _: () = assert!(matches!(
            Term::ALL,
            [Term::Full, Term::Emission, Term::Ambient, Term::Diffuse, Term::Specular]
        ));
        self.with_batch_sums(material, points, viewer, |sums| {
            let [full, emission, ambient, diffuse, specular] = out;
            let (e, a, d, s) = (sums.emission, sums.ambient, sums.diffuse, sums.specular);
            // `e + a + d + s` (Sums::totals), coordinate by coordinate.
            let (ec, ac, dc, sc) = (e.coordinates(), a.coordinates(), d.coordinates(), s.coordinates());
            for (c, to) in full.iter_mut().enumerate() {
                let (e, a, d, s) = (&ec[c], &ac[c], &dc[c], &sc[c]);
                for i in 0..BATCH {
                    to[i] = e[i] + a[i] + d[i] + s[i];
                }
            }
            for (to, from) in [emission, ambient, diffuse, specular].into_iter().zip([e, a, d, s]) {
                *to = [from.x, from.y, from.z];
            }
        })
    }

    /// The stages of [`PreparedLighting::evaluate_batch`] up to the sums: the unit normal and
    /// view vector and the emission, ambient, diffuse and specular sums at every lane, handed
    /// to `finish` (where they lie, not copied out).
    #[inline(always)]
    fn with_batch_sums<R>(
        &self,
        material: &Material,
        points: &Points,
        viewer: &Viewer,
        finish: impl FnOnce(&BatchSums<'_>) -> R,
    ) -> R {
        let scaled = normalised(self.model, self.specular_normalisation, material);
        let material = scaled.as_ref().unwrap_or(material);
        let (pos, nrm) = (&points.position, &points.normal);
        let (mut normal, mut view) = (Planes::ZERO, Planes::ZERO);
        // The unit normal, flipped for a two-sided back face (surface_normal).
        for i in 0..BATCH {
            let (_, x, y, z) = length_and_unit(nrm.x[i], nrm.y[i], nrm.z[i]);
            let flip = self.two_sided & ((points.back >> i) & 1 == 1);
            (normal.x[i], normal.y[i], normal.z[i]) = if flip { (-x, -y, -z) } else { (x, y, z) };
        }
        // The view vector (view_vector).
        if viewer.local {
            for i in 0..BATCH {
                let (ex, ey, ez) = (
                    viewer.eye.x - pos.x[i],
                    viewer.eye.y - pos.y[i],
                    viewer.eye.z - pos.z[i],
                );
                let (_, x, y, z) = length_and_unit(ex, ey, ez);
                (view.x[i], view.y[i], view.z[i]) = (x, y, z);
            }
        } else {
            view = Planes::splat(super::safe_normalize(viewer.direction));
        }
        // The sums (Sums::new), light by light in the scene's order.
        let emission = Planes::splat(material.emission);
        let mut ambient = Planes::splat(material.ambient * self.ambient);
        let (mut diffuse, mut specular) = (Planes::ZERO, Planes::ZERO);
        for pl in &self.lights {
            let sums = [&mut ambient, &mut diffuse, &mut specular];
            self.light_batch(pl, material, points, &normal, &view, sums);
        }
        // Handed over where they lie: a struct of the planes themselves would copy them.
        finish(&BatchSums {
            normal: &normal,
            view: &view,
            emission: &emission,
            ambient: &ambient,
            diffuse: &diffuse,
            specular: &specular,
        })
    }

    /// One light's ambient, diffuse and specular terms at every lane (`light_terms`), added to
    /// the sums `[ambient, diffuse, specular]` (`Sums::add_terms`).
    #[inline(always)]
    fn light_batch(
        &self,
        pl: &PreparedLight,
        material: &Material,
        points: &Points,
        normal: &Planes,
        view: &Planes,
        [ambient, diffuse, specular]: [&mut Planes; 3],
    ) {
        let (pos, light) = (&points.position, pl.light);
        // L and the attenuation's product f_rad·f_ang (light_geometry).
        let (mut l, mut scale) = (Planes::ZERO, [0.0; BATCH]);
        match pl.at {
            LightAt::Directional { l: dir } => {
                l = Planes::splat(dir);
                scale = [1.0; BATCH];
            }
            LightAt::Point { position, attenuation } => {
                for i in 0..BATCH {
                    let (dx, dy, dz) = (position.x - pos.x[i], position.y - pos.y[i], position.z - pos.z[i]);
                    let (d, x, y, z) = length_and_unit(dx, dy, dz);
                    (l.x[i], l.y[i], l.z[i]) = (x, y, z);
                    // f_rad·f_ang with f_ang = 1.
                    scale[i] = radial(attenuation, d) * 1.0;
                }
            }
            LightAt::Spot { .. } => {
                for i in 0..points.len {
                    let g = light_geometry(&pl.at, pos.get(i));
                    (l.x[i], l.y[i], l.z[i]) = (g.l.x, g.l.y, g.l.z);
                    scale[i] = g.f_rad * g.f_ang;
                }
            }
        }
        // The terms but the specular power (light_surface), the ambient and diffuse ones added.
        let (mut lobe, mut versine_of) = ([LOBE_ZERO; BATCH], [0.0; BATCH]);
        let (kd, ld) = (material.diffuse, light.diffuse);
        let shininess_zero = material.shininess == 0.0;
        match self.model {
            Model::Textbook => {
                for i in 0..BATCH {
                    let (nx, ny, nz) = (normal.x[i], normal.y[i], normal.z[i]);
                    let (lx, ly, lz) = (l.x[i], l.y[i], l.z[i]);
                    let (vx, vy, vz) = (view.x[i], view.y[i], view.z[i]);
                    let n_dot_l = nx * lx + ny * ly + nz * lz;
                    let k = 2.0 * n_dot_l;
                    let r = (k * nx - lx, k * ny - ly, k * nz - lz);
                    let lit = (n_dot_l > 0.0) & (scale[i] > 0.0);
                    let f = scale[i] * n_dot_l;
                    // The textbook model has no ambient term per light: + 0.
                    ambient.x[i] += 0.0;
                    ambient.y[i] += 0.0;
                    ambient.z[i] += 0.0;
                    diffuse.x[i] += if lit { f * kd.x * ld.x } else { 0.0 };
                    diffuse.y[i] += if lit { f * kd.y * ld.y } else { 0.0 };
                    diffuse.z[i] += if lit { f * kd.z * ld.z } else { 0.0 };
                    // No view vector (the eye at the point): no specular term.
                    let seen = (vx != 0.0) | (vy != 0.0) | (vz != 0.0);
                    versine_of[i] = versine((vx, vy, vz), r);
                    lobe[i] = if lit & seen { LOBE_VERSINE } else { LOBE_ZERO };
                }
            }
            Model::OpenGl => {
                let (ka, la) = (material.ambient, light.ambient);
                for i in 0..BATCH {
                    let (nx, ny, nz) = (normal.x[i], normal.y[i], normal.z[i]);
                    let (lx, ly, lz) = (l.x[i], l.y[i], l.z[i]);
                    let n_dot_l = nx * lx + ny * ly + nz * lz;
                    let (length, hx, hy, hz) = length_and_unit(lx + view.x[i], ly + view.y[i], lz + view.z[i]);
                    let h_defined = length >= HALF_VECTOR_MIN;
                    let h = if h_defined { (hx, hy, hz) } else { (0.0, 0.0, 0.0) };
                    let reached = scale[i] > 0.0;
                    let s = scale[i];
                    ambient.x[i] += if reached { s * ka.x * la.x } else { 0.0 };
                    ambient.y[i] += if reached { s * ka.y * la.y } else { 0.0 };
                    ambient.z[i] += if reached { s * ka.z * la.z } else { 0.0 };
                    let lit = reached & (n_dot_l > 0.0);
                    let f = s * n_dot_l;
                    diffuse.x[i] += if lit { f * kd.x * ld.x } else { 0.0 };
                    diffuse.y[i] += if lit { f * kd.y * ld.y } else { 0.0 };
                    diffuse.z[i] += if lit { f * kd.z * ld.z } else { 0.0 };
                    versine_of[i] = versine((nx, ny, nz), h);
                    lobe[i] = if !lit | !h_defined {
                        LOBE_ZERO
                    } else if shininess_zero {
                        LOBE_ONE
                    } else {
                        LOBE_VERSINE
                    };
                }
            }
        }
        // The specular power, lane by lane with the scalar functions (Lobe::value).
        let mut power = [0.0; BATCH];
        for i in 0..points.len {
            power[i] = if lobe[i] == LOBE_VERSINE {
                lobe_of_versine(versine_of[i], material.shininess)
            } else {
                lobe[i]
            };
        }
        // The specular term (specular_term).
        let (ks, ls) = (material.specular, light.specular);
        for i in 0..BATCH {
            let on = power[i] > 0.0;
            let f = scale[i] * power[i];
            specular.x[i] += if on { f * ks.x * ls.x } else { 0.0 };
            specular.y[i] += if on { f * ks.y * ls.y } else { 0.0 };
            specular.z[i] += if on { f * ks.z * ls.z } else { 0.0 };
        }
    }
}
