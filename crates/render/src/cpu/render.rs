//! The CPU renderer's entry points, each public one before the private ones it calls: an f64
//! image of one term ([`render`], [`render_into`]) or of every term ([`render_terms`],
//! [`render_terms_into`]), the accuracy reference ([`render_reference`]), RGB8 straight
//! ([`render_rgb8`]) or band by band ([`render_rgb8_banded`]).

use lightlab_model::mesh::Mesh;
use lightlab_model::scene::{Scene, Shading};
use lightlab_model::shading::{Rgb, Term};

use super::batch::{Band, F64Rows, Rows, shade_f64, shade_rgb8};
use super::clamp::with_clamped;
use super::image::Image;
use super::raster::{self, Fragment};
use super::shader::{FragmentShader, Normals};

/// What to render: size and which term.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderOptions {
    /// Image width in pixels, 1 to 16384.
    pub width: u32,
    /// Image height in pixels, 1 to 16384.
    pub height: u32,
    /// Which term of the model the image shows.
    pub term: Term,
}

impl Default for RenderOptions {
    fn default() -> Self {
        Self {
            width: 512,
            height: 512,
            term: Term::Full,
        }
    }
}

/// Renders `scene` (whose mesh is `mesh`) in f64.
///
/// Per-pixel shading interpolates position and normal perspective-correctly, renormalises the
/// normal and evaluates the model at the pixel centre. Per-vertex shading evaluates at the
/// vertices, clamps, and interpolates the colours (the unclamped values are interpolated
/// alongside for the over-range view). Flat shading evaluates once per triangle, at its
/// centroid with its face normal ([`lightlab_model::mesh::face`]), and fills the triangle with it.
pub fn render(scene: &Scene, mesh: &Mesh, opts: &RenderOptions) -> Image {
    render_with(scene, mesh, opts, Normals::Interpolated)
}

/// [`render`] into `img`, whatever it held before: its memory is reused and every pixel is
/// written (the background as zero, not covered).
pub fn render_into(scene: &Scene, mesh: &Mesh, opts: &RenderOptions, img: &mut Image) {
    render_with_into(scene, mesh, opts, Normals::Interpolated, img)
}

/// Every term of `scene` at once, in [`Term::ALL`] order: value for value the images
/// [`render`] gives term by term, from one scan of the mesh and, for per-pixel shading, one
/// evaluation of the model per pixel (the explorer's instruments read all five).
pub fn render_terms(scene: &Scene, mesh: &Mesh, width: u32, height: u32) -> [Image; 5] {
    let mut images = Term::ALL.map(|_| Image::new(width, height));
    render_terms_into(scene, mesh, width, height, &mut images);
    images
}

/// [`render_terms`] into `images`, whatever they held before: their memory is reused and
/// every pixel written, which spares a caller that renders every frame the fresh pages of
/// five images.
pub fn render_terms_into(scene: &Scene, mesh: &Mesh, width: u32, height: u32, images: &mut [Image; 5]) {
    for img in images.iter_mut() {
        img.reshape(width, height);
    }
    let scene = &*scene.in_world();
    let shaders = Term::ALL.map(|term| FragmentShader::new(scene, mesh, term, Normals::Interpolated));
    let shade = |f: &Fragment| -> [(Rgb, Rgb); 5] { shaders.each_ref().map(|s| s.shade(f)) };
    // Each band of rows is scanned once and shaded straight into its rows of the five images.
    let band = width as usize * raster::BAND_ROWS;
    let mut rows: Vec<Vec<Rows<'_>>> = Vec::new();
    for img in images.iter_mut() {
        let planes = img.color.chunks_mut(band).zip(img.unclamped.chunks_mut(band));
        for (b, ((c, u), v)) in planes.zip(img.covered.chunks_mut(band)).enumerate() {
            if b == rows.len() {
                rows.push(Vec::with_capacity(5));
            }
            rows[b].push((c, u, v));
        }
    }
    if shaders[0].runs() {
        // One evaluation per pixel for all five terms, from the scan's runs.
        raster::for_each_band_hits(scene, mesh, width, height, &mut rows, |_, hits, out| {
            shade_f64(&shaders[0], hits, F64Rows::All(out))
        });
        return;
    }
    raster::for_each_band(scene, mesh, width, height, &mut rows, |_, fragments, out| {
        for (i, f) in fragments.iter().enumerate() {
            // Every pixel is written: the background as zero, not covered.
            let values = f.as_ref().map(shade);
            for (k, (color, unclamped, covered)) in out.iter_mut().enumerate() {
                let (cl, un) = values.map_or((Rgb::ZERO, Rgb::ZERO), |v| v[k]);
                covered[i] = values.is_some();
                color[i] = cl;
                unclamped[i] = un;
            }
        }
    });
    drop(rows);
}

/// How the accuracy reference is made (see [`render_reference`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ReferenceOptions {
    /// Use the shape's exact normal at each pixel (sphere, torus) instead of the interpolated
    /// vertex normal, when the object is a built-in shape that has one.
    pub analytic_normals: bool,
    /// Samples per pixel side (1 = one sample at the centre; 3 = 3×3 box-filtered).
    pub supersample: u32,
}

impl Default for ReferenceOptions {
    fn default() -> Self {
        Self {
            analytic_normals: true,
            supersample: 3,
        }
    }
}

/// The accuracy reference: per-pixel f64 shading with analytic normals where the shape has
/// them, and `supersample²` samples per pixel averaged in linear light (edges antialiased,
/// the background blended in). Returns encoded RGB8, like [`Image::to_rgb8`].
pub fn render_reference(
    scene: &Scene,
    mesh: &Mesh,
    opts: &RenderOptions,
    r: &ReferenceOptions,
    encoding: crate::output::Encoding,
) -> Vec<u8> {
    let k = r.supersample.clamp(1, 8);
    let big = RenderOptions {
        width: opts.width * k,
        height: opts.height * k,
        term: opts.term,
    };
    let mut s = scene.clone();
    s.shading = Shading::Pixel;
    let normals = if r.analytic_normals {
        Normals::Analytic
    } else {
        Normals::Interpolated
    };
    let img = render_with(&s, mesh, &big, normals);
    let (w, h) = (opts.width as usize, opts.height as usize);
    let bw = big.width as usize;
    let mut out = Vec::with_capacity(w * h * 3);
    for y in 0..h {
        for x in 0..w {
            let mut acc = Rgb::ZERO;
            for j in 0..k as usize {
                for i in 0..k as usize {
                    let idx = (y * k as usize + j) * bw + x * k as usize + i;
                    acc += if img.covered[idx] {
                        img.color[idx]
                    } else {
                        scene.background
                    };
                }
            }
            let c = acc / (k * k) as f64;
            out.extend(crate::output::encode_rgb(c, encoding));
        }
    }
    out
}

/// Renders `scene` straight to tightly packed RGB8 with `background` where nothing is covered:
/// byte for byte what `render(..).to_rgb8(background, encoding)` gives, without the f64
/// colour planes (at 2048² those are 200 MB that the command line never reads).
pub fn render_rgb8(
    scene: &Scene,
    mesh: &Mesh,
    opts: &RenderOptions,
    background: Rgb,
    encoding: crate::output::Encoding,
) -> Vec<u8> {
    let scene = &*scene.in_world();
    let shader = FragmentShader::new(scene, mesh, opts.term, Normals::Interpolated);
    let w = opts.width as usize;
    let mut out = vec![0u8; w * opts.height as usize * 3];
    let bg = crate::output::encode_rgb(background, encoding);
    let mut rows: Vec<&mut [u8]> = out.chunks_mut(w * raster::BAND_ROWS * 3).collect();
    let (width, height) = (opts.width, opts.height);
    if shader.runs() {
        raster::for_each_band_hits(scene, mesh, width, height, &mut rows, |_, hits, rgb| {
            shade_rgb8(&shader, encoding, bg, Band::Hits(hits), rgb)
        });
    } else {
        raster::for_each_band(scene, mesh, width, height, &mut rows, |_, fragments, rgb| {
            shade_rgb8(&shader, encoding, bg, Band::Fragments(fragments), rgb)
        });
    }
    drop(rows);
    out
}

/// [`render_rgb8`] band by band: each band of rows is handed to `sink(first_row, rgb)` as soon
/// as it is shaded, from the renderer's threads and in no set order (`rgb` holds whole rows,
/// top first). The bytes are [`render_rgb8`]'s; a writer can encode the image while the rest
/// is still being shaded ([`crate::output::write_png_rgb8_banded`]).
pub fn render_rgb8_banded(
    scene: &Scene,
    mesh: &Mesh,
    opts: &RenderOptions,
    background: Rgb,
    encoding: crate::output::Encoding,
    sink: impl Fn(u32, Vec<u8>) + Sync,
) {
    let scene = &*scene.in_world();
    let shader = FragmentShader::new(scene, mesh, opts.term, Normals::Interpolated);
    let bg = crate::output::encode_rgb(background, encoding);
    let mut bands = vec![(); (opts.height as usize).div_ceil(raster::BAND_ROWS)];
    let (width, height) = (opts.width, opts.height);
    if shader.runs() {
        raster::for_each_band_hits(scene, mesh, width, height, &mut bands, |band, hits, _| {
            let mut rgb = vec![0u8; hits.len() * 3];
            shade_rgb8(&shader, encoding, bg, Band::Hits(hits), &mut rgb);
            sink((band * raster::BAND_ROWS) as u32, rgb);
        });
    } else {
        raster::for_each_band(scene, mesh, width, height, &mut bands, |band, fragments, _| {
            let mut rgb = vec![0u8; fragments.len() * 3];
            shade_rgb8(&shader, encoding, bg, Band::Fragments(fragments), &mut rgb);
            sink((band * raster::BAND_ROWS) as u32, rgb);
        });
    }
}

/// [`render`] shading with `normals`.
fn render_with(scene: &Scene, mesh: &Mesh, opts: &RenderOptions, normals: Normals) -> Image {
    let mut img = Image::new(opts.width, opts.height);
    render_with_into(scene, mesh, opts, normals, &mut img);
    img
}

/// [`render_into`] shading with `normals`.
fn render_with_into(scene: &Scene, mesh: &Mesh, opts: &RenderOptions, normals: Normals, img: &mut Image) {
    img.reshape(opts.width, opts.height);
    let w = opts.width as usize;
    let h = opts.height as usize;
    let scene = &*scene.in_world();
    let shader = FragmentShader::new(scene, mesh, opts.term, normals);
    // Each band of rows is scanned and shaded on one thread, straight into its rows of the
    // image: the arithmetic per pixel is the same as a serial pass, so the image is too.
    let band = w * raster::BAND_ROWS;
    let mut rows: Vec<(&mut [Rgb], &mut [Rgb], &mut [bool])> = img
        .color
        .chunks_mut(band)
        .zip(img.unclamped.chunks_mut(band))
        .zip(img.covered.chunks_mut(band))
        .map(|((c, u), v)| (c, u, v))
        .collect();
    debug_assert_eq!(rows.len(), h.div_ceil(raster::BAND_ROWS));
    if shader.runs() {
        raster::for_each_band_hits(scene, mesh, opts.width, opts.height, &mut rows, |_, hits, out| {
            shade_f64(&shader, hits, F64Rows::One(out))
        });
        return;
    }
    raster::for_each_band(
        scene,
        mesh,
        opts.width,
        opts.height,
        &mut rows,
        |_, fragments, (color, unclamped, covered)| {
            if shader.per_pixel() {
                for (i, f) in fragments.iter().enumerate() {
                    covered[i] = f.is_some();
                    (color[i], unclamped[i]) = (Rgb::ZERO, Rgb::ZERO);
                }
                shader.each_evaluated(fragments, |i, _, v| (unclamped[i], color[i]) = with_clamped(v));
                return;
            }
            for (i, f) in fragments.iter().enumerate() {
                let (cl, un) = f.as_ref().map_or((Rgb::ZERO, Rgb::ZERO), |f| shader.shade(f));
                covered[i] = f.is_some();
                color[i] = cl;
                unclamped[i] = un;
            }
        },
    );
    drop(rows);
}
