//! Visibility: which triangle covers each pixel centre, and where.
//!
//! Conventions, shared with the GPU renderer: pixel centres at `(x + 0.5, y + 0.5)`, image y
//! down, clip space with depth `0..1` (near..far), triangles clipped to the near and far
//! planes, depth test "less" (the first of two equal depths wins), the top-left fill rule,
//! and front faces counter-clockwise on screen.

use glam::{DVec2, DVec3, DVec4};
use rayon::prelude::*;

use lightlab_model::mesh::Mesh;
use lightlab_model::scene::{Frame, Scene};
use lightlab_model::shading::Facing;

mod straightforward;

pub(crate) use straightforward::fragments_straightforward;

/// The visible surface at one pixel centre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fragment {
    /// Index of the triangle in the mesh.
    pub triangle: u32,
    /// Perspective-correct barycentric weights of the triangle's three vertices.
    pub bary: DVec3,
    /// Which side of the triangle faces the camera.
    pub facing: Facing,
    /// Depth in `[0, 1]`.
    pub depth: f64,
}

/// The visibility of a whole image.
#[derive(Clone, Debug)]
pub struct Coverage {
    pub width: u32,
    pub height: u32,
    /// Row-major, top row first; `None` where the background shows.
    pub fragments: Vec<Option<Fragment>>,
    pub frame: Frame,
}

#[derive(Clone, Copy)]
struct ClipVertex {
    clip: DVec4,
    /// Weights of the original triangle's vertices.
    weights: DVec3,
}

fn lerp(a: ClipVertex, b: ClipVertex, t: f64) -> ClipVertex {
    ClipVertex {
        clip: a.clip + (b.clip - a.clip) * t,
        weights: a.weights + (b.weights - a.weights) * t,
    }
}

/// The most vertices a triangle has after clipping to the near and far planes: a plane cuts a
/// convex polygon into one of at most one vertex more (3, then 4, then 5), but rounding can
/// leave a sliver whose four vertices lie in and out of the second plane by turns, which
/// gives 2 kept + 4 crossings.
const CLIPPED_MAX: usize = 6;

/// A convex polygon of at most [`CLIPPED_MAX`] vertices, held without allocating.
#[derive(Clone, Copy)]
struct Polygon {
    v: [ClipVertex; CLIPPED_MAX],
    len: usize,
}

impl Polygon {
    fn push(&mut self, v: ClipVertex) {
        self.v[self.len] = v;
        self.len += 1;
    }

    fn vertices(&self) -> &[ClipVertex] {
        &self.v[..self.len]
    }
}

/// Sutherland–Hodgman against one plane `d(v) ≥ 0`; `poly` is a triangle or the first
/// plane's result (at most 4 vertices, see [`CLIPPED_MAX`]).
fn clip_plane(poly: &Polygon, d: impl Fn(DVec4) -> f64) -> Polygon {
    let poly = poly.vertices();
    let mut out = Polygon {
        v: [poly[0]; CLIPPED_MAX],
        len: 0,
    };
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        let (da, db) = (d(a.clip), d(b.clip));
        if da >= 0.0 {
            out.push(a);
        }
        if (da >= 0.0) != (db >= 0.0) {
            out.push(lerp(a, b, da / (da - db)));
        }
    }
    out
}

fn edge(a: DVec2, b: DVec2, p: DVec2) -> f64 {
    (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)
}

/// The camera frame a scene is drawn with at this size (shared with the GPU renderer).
pub fn scene_frame(scene: &Scene, mesh: &Mesh, width: u32, height: u32) -> Frame {
    let (c, r) = mesh.bounds();
    scene.camera.frame(width as f64 / height as f64, c, r)
}

/// Rows per band: the image is scanned in bands of this many rows, in parallel, each band
/// against the triangles that reach it, in mesh order.
pub(crate) const BAND_ROWS: usize = 16;

/// One screen-space triangle of a (clipped) mesh triangle, ready to scan: the vertices in
/// positive-area order with their depth, 1/w and weights of the original triangle's vertices.
struct Setup {
    triangle: u32,
    facing: Facing,
    area: f64,
    pts: [DVec2; 3],
    z: [f64; 3],
    inv_w: [f64; 3],
    weights: [DVec3; 3],
    top_left: [bool; 3],
    /// Inclusive pixel bounds, already inside the image.
    x0: usize,
    x1: usize,
    y0: usize,
    y1: usize,
}

/// Clips triangle `t` to the near and far planes and sets up its screen triangles.
fn setup_triangle(t: usize, tri: &[u32], clip: &[DVec4], wf: f64, hf: f64, out: &mut Vec<Setup>) {
    let corner = |k: usize, weights| ClipVertex {
        clip: clip[tri[k] as usize],
        weights,
    };
    let mut poly = Polygon {
        v: [corner(0, DVec3::X); CLIPPED_MAX],
        len: 3,
    };
    (poly.v[1], poly.v[2]) = (corner(1, DVec3::Y), corner(2, DVec3::Z));
    let inside = |v: &ClipVertex| v.clip.z >= 0.0 && v.clip.z <= v.clip.w;
    let clipped = if poly.vertices().iter().all(inside) {
        poly
    } else {
        let p = clip_plane(&poly, |c| c.z);
        if p.len == 0 {
            return;
        }
        clip_plane(&p, |c| c.w - c.z)
    };
    let clipped = clipped.vertices();
    if clipped.len() < 3 {
        return;
    }
    // Screen positions, depth and 1/w of the clipped polygon.
    let mut scr = [(DVec2::ZERO, 0.0, 0.0); CLIPPED_MAX];
    for (s, v) in scr.iter_mut().zip(clipped) {
        let inv_w = 1.0 / v.clip.w;
        let ndc = v.clip.truncate() * inv_w;
        *s = (
            DVec2::new((ndc.x + 1.0) * 0.5 * wf, (1.0 - ndc.y) * 0.5 * hf),
            ndc.z,
            inv_w,
        );
    }
    for k in 1..clipped.len() - 1 {
        let mut ids = [0, k, k + 1];
        let area = edge(scr[0].0, scr[k].0, scr[k + 1].0);
        if !area.is_finite() || area == 0.0 {
            continue;
        }
        // On-screen counter-clockwise (y down) has negative area: front face.
        let facing = if area < 0.0 { Facing::Front } else { Facing::Back };
        if area < 0.0 {
            ids.swap(1, 2);
        }
        let area = area.abs();
        let [a, b, c] = ids.map(|i| scr[i].0);
        let lo = a.min(b).min(c);
        let hi = a.max(b).max(c);
        let x0 = (lo.x - 0.5).ceil().max(0.0) as usize;
        let y0 = (lo.y - 0.5).ceil().max(0.0) as usize;
        let x1 = ((hi.x - 0.5).floor().min(wf - 1.0)).max(-1.0);
        let y1 = ((hi.y - 0.5).floor().min(hf - 1.0)).max(-1.0);
        if x1 < 0.0 || y1 < 0.0 {
            continue;
        }
        let (x1, y1) = (x1 as usize, y1 as usize);
        if x0 > x1 || y0 > y1 {
            continue;
        }
        // Top-left rule for this (positive-area, y-down) orientation: a top edge is
        // horizontal going right, a left edge goes up.
        let top_left = |p: DVec2, q: DVec2| (q.y == p.y && q.x > p.x) || q.y < p.y;
        out.push(Setup {
            triangle: t as u32,
            facing,
            area,
            pts: [a, b, c],
            z: ids.map(|i| scr[i].1),
            inv_w: ids.map(|i| scr[i].2),
            weights: ids.map(|i| clipped[i].weights),
            top_left: [top_left(b, c), top_left(c, a), top_left(a, b)],
            x0,
            x1,
            y0,
            y1,
        });
    }
}

/// The scene's screen triangles in mesh order, and for each band of [`BAND_ROWS`] rows the
/// indices of those that reach it (in the same order).
struct Binned {
    frame: Frame,
    setups: Vec<Setup>,
    bands: Vec<Vec<u32>>,
}

fn bin(scene: &Scene, mesh: &Mesh, width: u32, height: u32) -> Binned {
    let frame = scene_frame(scene, mesh, width, height);
    let clip: Vec<DVec4> = mesh
        .positions
        .par_iter()
        .map(|p| frame.view_projection * p.extend(1.0))
        .collect();
    let (wf, hf) = (width as f64, height as f64);
    // Chunks of triangles set up in parallel, each into one list, joined in mesh order.
    const CHUNK: usize = 1024;
    let per_chunk: Vec<Vec<Setup>> = mesh
        .indices
        .par_chunks(3 * CHUNK)
        .enumerate()
        .map(|(c, tris)| {
            let mut out = Vec::with_capacity(tris.len() / 3);
            for (k, tri) in tris.chunks_exact(3).enumerate() {
                setup_triangle(c * CHUNK + k, tri, &clip, wf, hf, &mut out);
            }
            out
        })
        .collect();
    let setups: Vec<Setup> = per_chunk.into_iter().flatten().collect();
    let mut bands = vec![Vec::new(); (height as usize).div_ceil(BAND_ROWS)];
    for (i, s) in setups.iter().enumerate() {
        for band in &mut bands[s.y0 / BAND_ROWS..=s.y1 / BAND_ROWS] {
            band.push(i as u32);
        }
    }
    Binned { frame, setups, bands }
}

/// Below this magnitude an f64 may have a fraction; from it on every f64 is whole.
const WHOLE_FROM: f64 = 4_503_599_627_370_496.0; // 2^52

/// `x.floor()` without the library call that `floor` is on baseline x86-64 (no SSE4.1): the
/// cast truncates exactly below 2^52, and from there on (and for infinities and NaN) `x` is its
/// own floor. Differs from `floor` only in giving +0 for −0, which [`row_span`] cannot tell
/// apart (it compares and casts).
#[inline(always)]
fn floor_whole(x: f64) -> f64 {
    if x.abs() < WHOLE_FROM {
        let t = x as i64 as f64;
        if t > x { t - 1.0 } else { t }
    } else {
        x
    }
}

/// `x.ceil()` as [`floor_whole`] gives `floor` (−0 for `−1 < x < 0` becomes +0).
#[inline(always)]
fn ceil_whole(x: f64) -> f64 {
    if x.abs() < WHOLE_FROM {
        let t = x as i64 as f64;
        if t < x { t + 1.0 } else { t }
    } else {
        x
    }
}

/// The columns of row `y` (pixel-centre ordinate) worth testing against `s`: its box's columns
/// less those more than a pixel outside one of its edges. Only a shortcut: every pixel in the
/// span is still tested exactly, and none outside it can pass (an edge function's rounding is
/// many orders of magnitude below a pixel). An empty span has `start > end`.
#[inline(always)]
fn row_span(s: &Setup, y: f64) -> (usize, usize) {
    let (mut lo, mut hi) = (s.x0 as f64, s.x1 as f64);
    let [a, b, c] = s.pts;
    for (p, q) in [(b, c), (c, a), (a, b)] {
        // edge(p, q, (x, y)) = (q.x − p.x)(y − p.y) − (q.y − p.y)(x − p.x) ≥ 0 is inside.
        let dy = q.y - p.y;
        if dy.abs() < 1e-6 {
            continue;
        }
        let cross = p.x + (q.x - p.x) * (y - p.y) / dy - 0.5;
        if !cross.is_finite() {
            continue;
        }
        if dy > 0.0 {
            // Inside where the pixel centre is left of the crossing.
            hi = hi.min(floor_whole(cross + 1.0));
        } else {
            lo = lo.max(ceil_whole(cross - 1.0));
        }
    }
    if lo > hi {
        return (1, 0);
    }
    (lo as usize, hi as usize)
}

/// The nearest fragment so far at each pixel of a band, a plane per field: its depth and
/// screen triangle ([`NO_HIT`] while none has passed). Each plane has [`LANES`] entries more
/// than the band has pixels, so that a row's last lanes can be read and written back
/// unchanged past its end.
#[derive(Default)]
pub(crate) struct Hits {
    z: Vec<f64>,
    setup: Vec<u32>,
}

impl Hits {
    /// Made ready for `pixels` pixels, none reached yet.
    fn reset(&mut self, pixels: usize) {
        let n = pixels + LANES;
        self.z.clear();
        self.z.resize(n, f64::INFINITY);
        self.setup.clear();
        self.setup.resize(n, NO_HIT);
    }
}

/// Edge `k` of a screen triangle `[a, b, c]` runs from `EDGE_FROM[k]` to `EDGE_TO[k]`: (b, c),
/// (c, a), (a, b), the edge functions whose weights are a, b and c's.
const EDGE_FROM: [usize; 3] = [1, 2, 0];
const EDGE_TO: [usize; 3] = [2, 0, 1];

/// [`Hits::setup`] of a pixel no fragment has reached.
const NO_HIT: u32 = u32::MAX;

/// Pixels of a row tested at once, in lanes: each lane's arithmetic is the scalar test's, the
/// same operations in the same order, so that the compiler can run the lanes side by side.
const LANES: usize = 4;

/// Scans band `band` (rows `band·BAND_ROWS ..`, `rows` of them, width `w`) into `hits`, and,
/// if asked, into `fragments` (that band's pixels). The depth test keeps each pixel's nearest
/// depth and screen triangle; the perspective-correct barycentrics are worked out once per
/// pixel, for that fragment alone, from the same numbers (so the same bits as at the test).
/// With AVX2 the lanes run four abreast in one register; the numbers are the same either way.
fn scan_band(
    binned: &Binned,
    band: usize,
    w: usize,
    rows: usize,
    hits: &mut Hits,
    fragments: Option<&mut [Option<Fragment>]>,
) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the processor has AVX2 (checked on the line above), all the function needs.
        return unsafe { scan_band_avx2(binned, band, w, rows, hits, fragments) };
    }
    scan_band_lanes(binned, band, w, rows, hits, fragments)
}

/// [`scan_band_lanes`] compiled for AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn scan_band_avx2(
    binned: &Binned,
    band: usize,
    w: usize,
    rows: usize,
    hits: &mut Hits,
    fragments: Option<&mut [Option<Fragment>]>,
) {
    scan_band_lanes(binned, band, w, rows, hits, fragments)
}

/// What [`scan_band`] does, [`LANES`] pixels of a row at a time. Per pixel and triangle, in
/// this order: the three edge functions `edge(b, c, p)`, `edge(c, a, p)`, `edge(a, b, p)`
/// (each `(q.x − p.x)(y − p.y) − (q.y − p.y)(x − p.x)`, the first product the same along the
/// row), the inside test with the top-left rule, the weights `e/area`, the depth
/// `l0·z0 + l1·z1 + l2·z2`, and the depth test (`0 ≤ z ≤ 1`, nearer than the pixel's hit).
// The tests are the scalar scan's, written with `&` (not `&&`) so that the lanes do not branch,
// and with its NaN behaviour (`!(z >= near)`, not `z < near`).
#[allow(clippy::manual_range_contains, clippy::neg_cmp_op_on_partial_ord)]
#[inline(always)]
fn scan_band_lanes(
    binned: &Binned,
    band: usize,
    w: usize,
    rows: usize,
    hits: &mut Hits,
    fragments: Option<&mut [Option<Fragment>]>,
) {
    let (ys, ye) = (band * BAND_ROWS, band * BAND_ROWS + rows - 1);
    hits.reset(rows * w);
    let Hits { z: hz, setup: hs } = hits;
    for &i in &binned.bands[band] {
        let s = &binned.setups[i as usize];
        let (p, q) = (EDGE_FROM.map(|k| s.pts[k]), EDGE_TO.map(|k| s.pts[k]));
        let dy = [0, 1, 2].map(|k| q[k].y - p[k].y);
        let tl = s.top_left;
        for py in s.y0.max(ys)..=s.y1.min(ye) {
            let y = py as f64 + 0.5;
            let (xa, xb) = row_span(s, y);
            if xa > xb {
                continue;
            }
            let along = [0, 1, 2].map(|k| (q[k].x - p[k].x) * (y - p[k].y));
            let span = (py - ys) * w + xa..=(py - ys) * w + xb;
            let planes = hz[span.clone()].iter_mut().zip(&mut hs[span]);
            for ((hz, hs), x) in planes.zip(xa as i32..) {
                // The pixel centre: a whole number plus a half, exact.
                let cx = x as f64 + 0.5;
                let e0 = along[0] - dy[0] * (cx - p[0].x);
                let e1 = along[1] - dy[1] * (cx - p[1].x);
                let e2 = along[2] - dy[2] * (cx - p[2].x);
                let inside = (e0 > 0.0 || (e0 == 0.0 && tl[0]))
                    & (e1 > 0.0 || (e1 == 0.0 && tl[1]))
                    & (e2 > 0.0 || (e2 == 0.0 && tl[2]));
                let (l0, l1, l2) = (e0 / s.area, e1 / s.area, e2 / s.area);
                let z = l0 * s.z[0] + l1 * s.z[1] + l2 * s.z[2];
                let pass = inside & (0.0 <= z) & (z <= 1.0) & !(z >= *hz);
                *hz = if pass { z } else { *hz };
                *hs = if pass { i } else { *hs };
            }
        }
    }
    // The winners' weights again, from the same numbers: the same bits as at the test.
    if let Some(fragments) = fragments {
        let band = BandHits {
            setups: &binned.setups,
            width: w,
            first_row: ys,
            z: &hz[..rows * w],
            setup: &hs[..rows * w],
        };
        band.fragments_into(fragments);
    }
}

/// One band of rows as the scan leaves it: at each pixel the nearest depth and the screen
/// triangle that won it (row-major, the image's width).
pub(crate) struct BandHits<'a> {
    setups: &'a [Setup],
    width: usize,
    /// The image row of the band's first row.
    first_row: usize,
    z: &'a [f64],
    setup: &'a [u32],
}

/// Pixels `start .. start + len` of a band (row-major; at most [`RUN`], within one row), all
/// won by the same screen triangle.
#[derive(Clone, Copy, Debug)]
pub(crate) struct PixelRun {
    /// The band's pixel index of the run's first pixel.
    pub start: usize,
    pub len: usize,
    /// Index of the triangle in the mesh.
    pub triangle: u32,
    /// Which side of the triangle faces the camera.
    pub facing: Facing,
    setup: u32,
}

impl BandHits<'_> {
    /// How many pixels the band has.
    pub fn len(&self) -> usize {
        self.setup.len()
    }

    /// Whether a fragment covers the band's pixel `i`.
    #[inline(always)]
    pub fn is_covered(&self, i: usize) -> bool {
        self.setup[i] != NO_HIT
    }

    /// The covered pixels in runs, in order: a new run where the winning screen triangle
    /// changes, at the end of a row, and after [`RUN`] pixels.
    #[inline(always)]
    pub fn runs(&self) -> impl Iterator<Item = PixelRun> + '_ {
        let mut i = 0;
        std::iter::from_fn(move || {
            while i < self.setup.len() {
                let hit = self.setup[i];
                let row_end = (i / self.width + 1) * self.width;
                let limit = row_end.min(i + RUN);
                let len = self.setup[i..limit].iter().take_while(|&&h| h == hit).count();
                let start = i;
                i += len;
                if hit != NO_HIT {
                    let s = &self.setups[hit as usize];
                    return Some(PixelRun {
                        start,
                        len,
                        triangle: s.triangle,
                        facing: s.facing,
                        setup: hit,
                    });
                }
            }
            None
        })
    }

    /// The perspective-correct weights of `run`'s triangle at each of its pixels,
    /// `bary[coordinate][j]` for its pixel `j` ([`run_weights`]).
    #[inline(always)]
    pub fn weights(&self, run: &PixelRun, bary: &mut [[f64; RUN]; 3]) {
        let (row, x) = (run.start / self.width, run.start % self.width);
        let y = (self.first_row + row) as f64 + 0.5;
        run_weights(&self.setups[run.setup as usize], x, y, bary, run.len);
    }

    /// The band's fragments, each pixel's in `out` (as long as the band).
    #[inline(always)]
    fn fragments_into(&self, out: &mut [Option<Fragment>]) {
        out.fill(None);
        let mut bary = [[0.0; RUN]; 3];
        for run in self.runs() {
            self.weights(&run, &mut bary);
            let span = run.start..run.start + run.len;
            for (j, (out, &z)) in out[span.clone()].iter_mut().zip(&self.z[span]).enumerate() {
                *out = Some(Fragment {
                    triangle: run.triangle,
                    bary: DVec3::new(bary[0][j], bary[1][j], bary[2][j]),
                    facing: run.facing,
                    depth: z,
                });
            }
        }
    }
}

/// The longest run of a row's pixels whose weights [`run_weights`] works out at once.
pub(crate) const RUN: usize = 64;

/// The perspective-correct weights of `s`'s original triangle at the `n` pixels of row `y`
/// (pixel-centre ordinate) from column `x` on, `bary[coordinate][j]` for pixel `x + j`: the
/// screen-space weights `e/area` from the edge functions `(q.x − p.x)(y − p.y) − (q.y − p.y)(x −
/// p.x)` of edges (b, c), (c, a), (a, b) as the scan computes them, then the weights over the
/// clipped vertices and over the original triangle, pixel beside pixel.
#[inline(always)]
fn run_weights(s: &Setup, x: usize, y: f64, bary: &mut [[f64; RUN]; 3], n: usize) {
    let (p, q) = (EDGE_FROM.map(|k| s.pts[k]), EDGE_TO.map(|k| s.pts[k]));
    let along = [0, 1, 2].map(|k| (q[k].x - p[k].x) * (y - p[k].y));
    let dy = [0, 1, 2].map(|k| q[k].y - p[k].y);
    let [w0, w1, w2] = s.weights;
    let [bx, by, bz] = bary;
    for j in 0..n.min(RUN) {
        // The pixel centre: a whole number plus a half, exact.
        let cx = (x + j) as f64 + 0.5;
        let e = [0, 1, 2].map(|k| along[k] - dy[k] * (cx - p[k].x));
        let l = [e[0] / s.area, e[1] / s.area, e[2] / s.area];
        let q = [l[0] * s.inv_w[0], l[1] * s.inv_w[1], l[2] * s.inv_w[2]];
        let sum = q[0] + q[1] + q[2];
        bx[j] = (w0.x * q[0] + w1.x * q[1] + w2.x * q[2]) / sum;
        by[j] = (w0.y * q[0] + w1.y * q[1] + w2.y * q[2]) / sum;
        bz[j] = (w0.z * q[0] + w1.z * q[1] + w2.z * q[2]) / sum;
    }
}

/// Finds the visible triangle at every pixel centre.
///
/// Bands of rows are scanned in parallel, each against its triangles in mesh order, so every
/// pixel sees the triangles in the same order as a serial scan: the result does not depend on
/// scheduling.
pub fn rasterize(scene: &Scene, mesh: &Mesh, width: u32, height: u32) -> Coverage {
    let w = width as usize;
    let mut fragments: Vec<Option<Fragment>> = vec![None; w * height as usize];
    let mut rows: Vec<&mut [Option<Fragment>]> = fragments.chunks_mut(w * BAND_ROWS).collect();
    let frame = for_each_band(scene, mesh, width, height, &mut rows, |_, band, out| {
        out.copy_from_slice(band)
    });
    drop(rows);
    Coverage {
        width,
        height,
        fragments,
        frame,
    }
}

/// Scans the image band by band in parallel and hands each band's fragments to `f` with the
/// band's index and that band's output (`outputs` has one per band, top band first); `f` runs
/// on the thread that scanned the band, whose buffers are reused from band to band.
pub(crate) fn for_each_band<T: Send>(
    scene: &Scene,
    mesh: &Mesh,
    width: u32,
    height: u32,
    outputs: &mut [T],
    f: impl Fn(usize, &[Option<Fragment>], &mut T) + Sync,
) -> Frame {
    each_band(
        scene,
        mesh,
        width,
        height,
        outputs,
        Handed::Fragments,
        |band, _, fragments, out| f(band, fragments, out),
    )
}

/// [`for_each_band`] handing `f` each band as the scan leaves it ([`BandHits`]: depths and
/// winning triangles, the weights worked out run by run as the consumer asks), not as
/// fragments.
pub(crate) fn for_each_band_hits<T: Send>(
    scene: &Scene,
    mesh: &Mesh,
    width: u32,
    height: u32,
    outputs: &mut [T],
    f: impl Fn(usize, &BandHits, &mut T) + Sync,
) -> Frame {
    each_band(
        scene,
        mesh,
        width,
        height,
        outputs,
        Handed::Hits,
        |band, hits, _, out| f(band, hits, out),
    )
}

/// What [`each_band`] hands its consumer.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Handed {
    /// The band's hits and its fragments.
    Fragments,
    /// The band's hits alone (the fragments handed over are empty).
    Hits,
}

/// What [`for_each_band`] and [`for_each_band_hits`] do; the fragments handed over are empty
/// unless `handed` asks for them.
fn each_band<T: Send>(
    scene: &Scene,
    mesh: &Mesh,
    width: u32,
    height: u32,
    outputs: &mut [T],
    handed: Handed,
    f: impl Fn(usize, &BandHits, &[Option<Fragment>], &mut T) + Sync,
) -> Frame {
    let (w, h) = (width as usize, height as usize);
    let binned = bin(scene, mesh, width, height);
    // Bands are taken in order, one at a time, by whichever thread is free: they finish
    // roughly top to bottom, so a consumer of finished rows (a PNG stream) can keep up.
    let next = std::sync::Mutex::new(outputs.iter_mut().enumerate());
    // One worker per thread; a thread busy elsewhere just leaves its share to the others.
    (0..rayon::current_num_threads()).into_par_iter().for_each(|_| {
        let (mut frags, mut hits) = (Vec::new(), Hits::default());
        loop {
            let taken = next.lock().map(|mut it| it.next());
            let Ok(Some((band, out))) = taken else { break };
            let rows = BAND_ROWS.min(h - band * BAND_ROWS);
            let wanted = if handed == Handed::Fragments {
                frags.resize(rows * w, None);
                Some(&mut frags[..])
            } else {
                None
            };
            scan_band(&binned, band, w, rows, &mut hits, wanted);
            let band_hits = BandHits {
                setups: &binned.setups,
                width: w,
                first_row: band * BAND_ROWS,
                z: &hits.z[..rows * w],
                setup: &hits.setup[..rows * w],
            };
            let frags: &[Option<Fragment>] = if handed == Handed::Fragments { &frags } else { &[] };
            f(band, &band_hits, frags, out);
        }
    });
    binned.frame
}

#[cfg(test)]
mod tests;
