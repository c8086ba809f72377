//! A band's covered pixels shaded in batches of [`BATCH`] surface points: to RGB8 ([`shade_rgb8`],
//! with its AVX2 dispatch) or to f64 images ([`shade_f64`]), from the band's fragments or from
//! the scan's runs ([`shade_runs`], through a [`BatchSink`]). Every colour is clamped by
//! [`unit`]; the bits are those of shading each fragment alone ([`FragmentShader::shade`]).

use lightlab_model::shading::{BATCH, Points, Rgb, SurfacePoint};

use super::clamp::{unit, with_clamped};
use super::raster::{BandHits, Fragment, RUN};
use super::shader::FragmentShader;
use crate::output::Encoding;

/// A band of rows as a shading pass is handed it: fragments, or (per-pixel shading) the scan's
/// hits, whose weights are worked out run by run.
pub(super) enum Band<'a> {
    Fragments(&'a [Option<Fragment>]),
    Hits(&'a BandHits<'a>),
}

/// One band's pixels to RGB8: the shaded colour where a fragment covers, else `bg`. With AVX2
/// the model's lanes run four abreast ([`lightlab_model::shading::Points`]); the bytes are the same.
pub(super) fn shade_rgb8(shader: &FragmentShader, encoding: Encoding, bg: [u8; 3], band: Band, rgb: &mut [u8]) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the processor has AVX2 (checked on the line above), all the function needs.
        return unsafe { shade_rgb8_avx2(shader, encoding, bg, band, rgb) };
    }
    shade_rgb8_lanes(shader, encoding, bg, band, rgb)
}

/// [`shade_rgb8_lanes`] compiled for AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn shade_rgb8_avx2(shader: &FragmentShader, encoding: Encoding, bg: [u8; 3], band: Band, rgb: &mut [u8]) {
    shade_rgb8_lanes(shader, encoding, bg, band, rgb)
}

/// What [`shade_rgb8`] does.
#[inline(always)]
fn shade_rgb8_lanes(shader: &FragmentShader, encoding: Encoding, bg: [u8; 3], band: Band, rgb: &mut [u8]) {
    let fragments = match band {
        Band::Fragments(fragments) => fragments,
        Band::Hits(hits) => return shade_rgb8_runs(shader, encoding, bg, hits, rgb),
    };
    if !shader.per_pixel() {
        for (px, f) in rgb.chunks_exact_mut(3).zip(fragments) {
            px.copy_from_slice(&match f {
                Some(f) => crate::output::encode_rgb(shader.shade(f).0, encoding),
                None => bg,
            });
        }
        return;
    }
    for (px, f) in rgb.chunks_exact_mut(3).zip(fragments) {
        if f.is_none() {
            px.copy_from_slice(&bg);
        }
    }
    // [`BATCH`] covered pixels to an evaluation ([`lightlab_model::shading::PreparedLighting::evaluate_batch`]: the same
    // bits as `shade` at each), their clamped colours a plane per channel, encoded lane by lane.
    let (mut at, mut points, mut planes) = ([0usize; BATCH], Points::default(), [[0.0; BATCH]; 3]);
    let viewer = &shader.viewer.viewer;
    let mut next = 0;
    while next < fragments.len() {
        points.clear();
        while next < fragments.len() && !points.is_full() {
            if let Some(f) = &fragments[next] {
                let (position, normal) = shader.surface(f);
                at[points.len()] = next;
                points.push(&SurfacePoint {
                    position,
                    normal,
                    facing: f.facing,
                });
            }
            next += 1;
        }
        let (material, term) = (shader.material, shader.term);
        shader
            .lighting
            .evaluate_batch(material, &points, viewer, term, |k, _, v| {
                (planes[0][k], planes[1][k], planes[2][k]) = (unit(v.x), unit(v.y), unit(v.z));
            });
        put_rgb8(&planes, encoding, &at[..points.len()], rgb);
    }
}

/// [`shade_rgb8_lanes`] from the scan's hits (per-pixel shading): each run's weights, then its
/// positions and normals ([`FragmentShader::surface_lanes`]), pixel beside pixel, into batches of
/// [`BATCH`] points; the same bits as from the band's fragments.
#[inline(always)]
fn shade_rgb8_runs(shader: &FragmentShader, encoding: Encoding, bg: [u8; 3], hits: &BandHits, rgb: &mut [u8]) {
    for (i, px) in rgb.chunks_exact_mut(3).enumerate() {
        if !hits.is_covered(i) {
            px.copy_from_slice(&bg);
        }
    }
    // A function, not a closure: a closure is not compiled for the caller's processor features.
    #[inline(always)]
    fn flush(
        shader: &FragmentShader,
        encoding: Encoding,
        points: &mut Points,
        at: &[usize; BATCH],
        planes: &mut [[f64; BATCH]; 3],
        rgb: &mut [u8],
    ) {
        let (viewer, material, term) = (&shader.viewer.viewer, shader.material, shader.term);
        shader
            .lighting
            .evaluate_batch_term(material, points, viewer, term, planes);
        for plane in planes.iter_mut() {
            for v in plane.iter_mut() {
                *v = unit(*v);
            }
        }
        put_rgb8(planes, encoding, &at[..points.len()], rgb);
        points.clear();
    }
    struct Sink<'a> {
        encoding: Encoding,
        planes: [[f64; BATCH]; 3],
        rgb: &'a mut [u8],
    }
    impl BatchSink for Sink<'_> {
        #[inline(always)]
        fn flush(&mut self, shader: &FragmentShader, points: &mut Points, at: &[usize; BATCH]) {
            flush(shader, self.encoding, points, at, &mut self.planes, self.rgb);
        }
    }
    let planes = [[0.0; BATCH]; 3];
    shade_runs(shader, hits, &mut Sink { encoding, planes, rgb });
}

/// A band's rows of one f64 image: clamped colour, unclamped colour, coverage.
pub(super) type Rows<'a> = (&'a mut [Rgb], &'a mut [Rgb], &'a mut [bool]);

/// Where a band's f64 values go.
pub(super) enum F64Rows<'a, 'b> {
    /// One image, of the shader's term.
    One(&'a mut Rows<'b>),
    /// Five images, one per term in [`lightlab_model::shading::Term::ALL`] order.
    All(&'a mut [Rows<'b>]),
}

/// One band's pixels of the f64 image (or images) from the scan's hits (per-pixel shading with
/// the interpolated normal): every pixel written, the background as zero and not covered. With
/// AVX2 the model's lanes run four abreast; the values are the same bits either way, and the
/// same as shading the band's fragments one by one.
pub(super) fn shade_f64(shader: &FragmentShader, hits: &BandHits, out: F64Rows) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the processor has AVX2 (checked on the line above), all the function needs.
        return unsafe { shade_f64_avx2(shader, hits, out) };
    }
    shade_f64_runs(shader, hits, out)
}

/// [`shade_f64_runs`] compiled for AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn shade_f64_avx2(shader: &FragmentShader, hits: &BandHits, out: F64Rows) {
    shade_f64_runs(shader, hits, out)
}

/// What [`shade_f64`] does: each run's weights, then its positions and normals
/// ([`FragmentShader::surface_lanes`]), pixel beside pixel, into batches of [`BATCH`] points,
/// as [`shade_rgb8_runs`] does; the batch's terms handed back as planes.
#[inline(always)]
fn shade_f64_runs(shader: &FragmentShader, hits: &BandHits, mut out: F64Rows) {
    let images: &mut [Rows] = match &mut out {
        F64Rows::One(rows) => std::slice::from_mut(&mut **rows),
        F64Rows::All(rows) => rows,
    };
    for (color, unclamped, covered) in images.iter_mut() {
        for i in 0..hits.len() {
            let hit = hits.is_covered(i);
            covered[i] = hit;
            if !hit {
                (color[i], unclamped[i]) = (Rgb::ZERO, Rgb::ZERO);
            }
        }
    }
    // A function, not a closure: a closure is not compiled for the caller's processor features.
    #[inline(always)]
    fn flush(
        shader: &FragmentShader,
        points: &mut Points,
        at: &[usize; BATCH],
        planes: &mut [[[f64; BATCH]; 3]; 5],
        out: &mut F64Rows,
    ) {
        let (viewer, material, term) = (&shader.viewer.viewer, shader.material, shader.term);
        let at = &at[..points.len()];
        match out {
            F64Rows::One(rows) => {
                let planes = &mut planes[0];
                shader
                    .lighting
                    .evaluate_batch_term(material, points, viewer, term, planes);
                put_f64(planes, at, rows);
            }
            F64Rows::All(images) => {
                shader.lighting.evaluate_batch_terms(material, points, viewer, planes);
                for (planes, rows) in planes.iter().zip(images.iter_mut()) {
                    put_f64(planes, at, rows);
                }
            }
        }
        points.clear();
    }
    struct Sink<'a, 'b, 'c> {
        planes: [[[f64; BATCH]; 3]; 5],
        out: &'a mut F64Rows<'b, 'c>,
    }
    impl BatchSink for Sink<'_, '_, '_> {
        #[inline(always)]
        fn flush(&mut self, shader: &FragmentShader, points: &mut Points, at: &[usize; BATCH]) {
            flush(shader, points, at, &mut self.planes, self.out);
        }
    }
    let planes = [[[0.0; BATCH]; 3]; 5];
    shade_runs(shader, hits, &mut Sink { planes, out: &mut out });
}

/// Where [`shade_runs`] hands each full batch of surface points (and the last one): the RGB8
/// bands or the f64 images. It shades them, writes the pixels `at` names and clears `points`.
trait BatchSink {
    fn flush(&mut self, shader: &FragmentShader, points: &mut Points, at: &[usize; BATCH]);
}

/// Every run of `hits` as surface points, pixel beside pixel, handed to `sink` a batch at a
/// time (its pixel indices in `at`). Generic and inlined, not a closure, so that it is compiled
/// for the caller's processor features.
#[inline(always)]
fn shade_runs(shader: &FragmentShader, hits: &BandHits, sink: &mut impl BatchSink) {
    let (mut at, mut points) = ([0usize; BATCH], Points::default());
    let mut bary = [[0.0; RUN]; 3];
    for run in hits.runs() {
        hits.weights(&run, &mut bary);
        let mut done = 0;
        while done < run.len {
            let from = points.len();
            let (position, normal) = points.push_lanes(run.len - done, run.facing);
            let added = position[0].len();
            let [bx, by, bz] = &bary;
            let weights = [&bx[done..], &by[done..], &bz[done..]];
            shader.surface_lanes(run.triangle, weights, position, normal);
            for (j, at) in at[from..from + added].iter_mut().enumerate() {
                *at = run.start + done + j;
            }
            done += added;
            if points.is_full() {
                sink.flush(shader, &mut points, &at);
            }
        }
    }
    if !points.is_empty() {
        sink.flush(shader, &mut points, &at);
    }
}

/// Lane `k` of the channel planes, unclamped and clamped ([`with_clamped`]), at pixel `at[k]`
/// of `rows`.
#[inline(always)]
fn put_f64(planes: &[[f64; BATCH]; 3], at: &[usize], (color, unclamped, _): &mut Rows) {
    for (k, &i) in at.iter().enumerate() {
        let v = Rgb::new(planes[0][k], planes[1][k], planes[2][k]);
        (unclamped[i], color[i]) = with_clamped(v);
    }
}

/// Encodes the channel planes' first `at.len()` lanes and puts lane `k` at pixel `at[k]` of
/// `rgb`.
#[inline(always)]
fn put_rgb8(planes: &[[f64; BATCH]; 3], encoding: Encoding, at: &[usize], rgb: &mut [u8]) {
    let r = crate::output::encode_channels(planes[0], encoding);
    let g = crate::output::encode_channels(planes[1], encoding);
    let b = crate::output::encode_channels(planes[2], encoding);
    for (k, &i) in at.iter().enumerate() {
        rgb[3 * i..3 * i + 3].copy_from_slice(&[r[k], g[k], b[k]]);
    }
}
