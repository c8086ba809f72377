//! The double-precision CPU reference renderer: the ground truth every other path is
//! measured against. Deterministic (a serial visibility pass, then a parallel shading pass
//! whose result does not depend on scheduling).

mod factors;
mod image;
mod naive;
mod raster;
mod vertex_light;

pub use factors::{Factor, FactorMap, FactorValue, Undefined, factor_map};
pub use image::Image;
#[doc(hidden)]
pub use naive::render_naive;
use raster::RUN;
pub use raster::{Coverage, Fragment, rasterize, scene_frame};
use vertex_light::light_points;
pub use vertex_light::light_vertices;

use glam::DVec3;

use lightlab_model::mesh::Mesh;
use lightlab_model::scene::{Scene, Shading};
use lightlab_model::shading::{
    BATCH, Facing, Material, PointTerms, Points, PreparedLighting, Rgb, SurfacePoint, Term, Viewer, view_vector,
};

/// Per-vertex or per-triangle `(unclamped, clamped)` colours of a Gouraud- or flat-shaded mesh.
pub type VertexColours = Vec<(Rgb, Rgb)>;

/// What to render: size and which term.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderOptions {
    /// Image size in pixels, each 1 to 16384.
    pub width: u32,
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

/// The viewer, and its view vector where it is the same at every point (an infinite viewer).
struct ViewOf {
    viewer: Viewer,
    fixed: Option<DVec3>,
}

impl ViewOf {
    fn new(viewer: Viewer) -> Self {
        let fixed = (!viewer.local).then(|| view_vector(&viewer, DVec3::ZERO));
        ViewOf { viewer, fixed }
    }
}

/// The model at one point, every term (unclamped).
#[inline(always)]
fn evaluate_point(
    lighting: &PreparedLighting,
    viewer: &ViewOf,
    material: &Material,
    p: DVec3,
    n: DVec3,
    facing: Facing,
) -> PointTerms {
    let point = SurfacePoint {
        position: p,
        normal: n,
        facing,
    };
    // An infinite viewer's V is the same at every point: computed once per image.
    let view = match viewer.fixed {
        Some(v) => v,
        None => view_vector(&viewer.viewer, p),
    };
    lighting.evaluate(material, &point, view)
}

/// A term's (unclamped, clamped) colour.
fn with_clamped(v: Rgb) -> (Rgb, Rgb) {
    (v, v.clamp(Rgb::ZERO, Rgb::ONE))
}

/// Renders `scene` (whose mesh is `mesh`) in f64.
///
/// Per-pixel shading interpolates position and normal perspective-correctly, renormalises the
/// normal and evaluates the model at the pixel centre. Per-vertex shading evaluates at the
/// vertices, clamps, and interpolates the colours (the unclamped values are interpolated
/// alongside for the over-range view). Flat shading evaluates once per triangle, at its
/// centroid with its face normal ([`lightlab_model::mesh::face`]), and fills the triangle with it.
pub fn render(scene: &Scene, mesh: &Mesh, opts: &RenderOptions) -> Image {
    render_with(scene, mesh, opts, false)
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
    let shaders = Term::ALL.map(|term| FragmentShader::new(scene, mesh, term, false));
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
    let img = render_with(&s, mesh, &big, r.analytic_normals);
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

/// Colours lit ahead of the fragments, front and (if two-sided) back variants: per vertex
/// (Gouraud) or per triangle (flat), each `(unclamped, clamped)`.
enum Prelit {
    /// Per-pixel shading: nothing is lit ahead.
    None,
    /// One pair per vertex, interpolated across each triangle.
    Vertices(VertexColours, VertexColours),
    /// One pair per triangle, the same at every pixel of it.
    Faces(VertexColours, VertexColours),
}

/// What shading a fragment needs: the scene, its mesh, the term, the analytic shape (for the
/// reference) and, for Gouraud and flat shading, the lit vertices or triangles.
struct FragmentShader<'a> {
    lighting: PreparedLighting<'a>,
    viewer: ViewOf,
    material: &'a Material,
    mesh: &'a Mesh,
    term: Term,
    analytic_shape: Option<lightlab_model::scene::Shape>,
    prelit: Prelit,
}

impl<'a> FragmentShader<'a> {
    fn new(scene: &'a Scene, mesh: &'a Mesh, term: Term, analytic: bool) -> Self {
        let analytic_shape = match (&scene.object, analytic) {
            (lightlab_model::scene::Object::Shape { shape, .. }, true) => Some(*shape),
            _ => None,
        };
        let (lighting, viewer, material) = (
            PreparedLighting::new(&scene.lighting()),
            ViewOf::new(scene.viewer()),
            &scene.material,
        );
        let light_all = |count: usize, at: &(dyn Fn(usize) -> (DVec3, DVec3) + Sync)| {
            light_points(&lighting, &viewer, material, scene.two_sided, term, count, at)
        };
        let prelit = match scene.shading {
            Shading::Pixel => Prelit::None,
            Shading::Vertex => {
                let (f, b) = light_all(mesh.positions.len(), &|i| (mesh.positions[i], mesh.normals[i]));
                Prelit::Vertices(f, b)
            }
            Shading::Flat => {
                let (f, b) = light_all(mesh.triangle_count(), &|t| {
                    let face = lightlab_model::mesh::face(mesh, t);
                    (face.centroid, face.normal)
                });
                Prelit::Faces(f, b)
            }
        };
        Self {
            lighting,
            viewer,
            material,
            mesh,
            term,
            analytic_shape,
            prelit,
        }
    }

    /// Whether bands are shaded from the scan's runs ([`shade_rgb8_runs`]): per-pixel shading
    /// with the interpolated normal.
    fn runs(&self) -> bool {
        matches!(self.prelit, Prelit::None) && self.analytic_shape.is_none()
    }

    /// The vertex indices of a fragment's triangle.
    #[inline(always)]
    fn corners(&self, f: &Fragment) -> [usize; 3] {
        let t = f.triangle as usize;
        let tri = &self.mesh.indices[3 * t..3 * t + 3];
        [tri[0] as usize, tri[1] as usize, tri[2] as usize]
    }

    /// The interpolated position and normal of a fragment (per-pixel shading).
    #[inline(always)]
    fn surface(&self, f: &Fragment) -> (DVec3, DVec3) {
        let mesh = self.mesh;
        let [i0, i1, i2] = self.corners(f);
        let b = f.bary;
        let p = mesh.positions[i0] * b.x + mesh.positions[i1] * b.y + mesh.positions[i2] * b.z;
        let mut nn = mesh.normals[i0] * b.x + mesh.normals[i1] * b.y + mesh.normals[i2] * b.z;
        if let Some(exact) = self
            .analytic_shape
            .and_then(|s| lightlab_model::mesh::analytic_normal(s, p))
        {
            nn = exact;
        }
        (p, nn)
    }

    /// [`FragmentShader::surface`] at pixels of triangle `triangle` from their weights `bary`
    /// (`bary[c][j]`, coordinate `c` of pixel `j`, as [`raster::BandHits::weights`] gives
    /// them): `position[c][j]` and `normal[c][j]` for as many pixels as `position[0]` is long;
    /// the same operations as `surface`, pixel beside pixel.
    #[inline(always)]
    fn surface_lanes(&self, triangle: u32, bary: [&[f64]; 3], position: [&mut [f64]; 3], normal: [&mut [f64]; 3]) {
        let mesh = self.mesh;
        let t = triangle as usize;
        let tri = &mesh.indices[3 * t..3 * t + 3];
        let [i0, i1, i2] = [tri[0] as usize, tri[1] as usize, tri[2] as usize];
        let [px, py, pz] = position;
        let [nx, ny, nz] = normal;
        let (p, n) = (&mesh.positions, &mesh.normals);
        let (p0, p1, p2, n0, n1, n2) = (p[i0], p[i1], p[i2], n[i0], n[i1], n[i2]);
        // Every plane cut to the same length, so that one loop runs without bounds checks.
        let len = px.len();
        let (px, py, pz, nx, ny, nz) = (
            &mut px[..len],
            &mut py[..len],
            &mut pz[..len],
            &mut nx[..len],
            &mut ny[..len],
            &mut nz[..len],
        );
        let (bx, by, bz) = (&bary[0][..len], &bary[1][..len], &bary[2][..len]);
        for j in 0..len {
            // `v0 * b.x + v1 * b.y + v2 * b.z`, coordinate by coordinate.
            let (x, y, z) = (bx[j], by[j], bz[j]);
            px[j] = p0.x * x + p1.x * y + p2.x * z;
            py[j] = p0.y * x + p1.y * y + p2.y * z;
            pz[j] = p0.z * x + p1.z * y + p2.z * z;
            nx[j] = n0.x * x + n1.x * y + n2.x * z;
            ny[j] = n0.y * x + n1.y * y + n2.y * z;
            nz[j] = n0.z * x + n1.z * y + n2.z * z;
        }
    }

    /// Per-pixel shading of a band: the model's terms at each covered fragment of `fragments`,
    /// handed to `put(index, terms)` in order, [`BATCH`] points to an evaluation
    /// ([`PreparedLighting::evaluate_batch`]); the same bits as [`evaluate_point`] at each.
    #[inline(always)]
    fn each_evaluated(&self, fragments: &[Option<Fragment>], mut put: impl FnMut(usize, &PointTerms, Rgb)) {
        let mut at = [0usize; BATCH];
        let mut points = Points::default();
        let covered = fragments
            .iter()
            .enumerate()
            .filter_map(|(i, f)| f.as_ref().map(|f| (i, f)));
        for (i, f) in covered {
            let (position, normal) = self.surface(f);
            at[points.len()] = i;
            points.push(&SurfacePoint {
                position,
                normal,
                facing: f.facing,
            });
            if points.is_full() {
                let viewer = &self.viewer.viewer;
                self.lighting
                    .evaluate_batch(self.material, &points, viewer, self.term, |k, t, v| put(at[k], t, v));
                points.clear();
            }
        }
        let viewer = &self.viewer.viewer;
        self.lighting
            .evaluate_batch(self.material, &points, viewer, self.term, |k, t, v| put(at[k], t, v));
    }

    /// The (clamped, unclamped) colour of a fragment.
    #[inline(always)]
    fn shade(&self, f: &Fragment) -> (Rgb, Rgb) {
        let [i0, i1, i2] = self.corners(f);
        let t = f.triangle as usize;
        let b = f.bary;
        let pick = |front, back| if f.facing == Facing::Front { front } else { back };
        match &self.prelit {
            Prelit::None => {
                let (p, nn) = self.surface(f);
                let all = evaluate_point(&self.lighting, &self.viewer, self.material, p, nn, f.facing);
                let (un, cl) = with_clamped(all.term(self.term));
                (cl, un)
            }
            Prelit::Vertices(front, back) => {
                let vc: &VertexColours = pick(front, back);
                let cl = vc[i0].1 * b.x + vc[i1].1 * b.y + vc[i2].1 * b.z;
                let un = vc[i0].0 * b.x + vc[i1].0 * b.y + vc[i2].0 * b.z;
                (cl, un)
            }
            Prelit::Faces(front, back) => {
                let (un, cl) = pick(front, back)[t];
                (cl, un)
            }
        }
    }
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
    let shader = FragmentShader::new(scene, mesh, opts.term, false);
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
    let shader = FragmentShader::new(scene, mesh, opts.term, false);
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

/// A band of rows as a shading pass is handed it: fragments, or (per-pixel shading) the scan's
/// hits, whose weights are worked out run by run.
enum Band<'a> {
    Fragments(&'a [Option<Fragment>]),
    Hits(&'a raster::BandHits<'a>),
}

/// One band's pixels to RGB8: the shaded colour where a fragment covers, else `bg`. With AVX2
/// the model's lanes run four abreast ([`lightlab_model::shading::Points`]); the bytes are the same.
fn shade_rgb8(shader: &FragmentShader, encoding: crate::output::Encoding, bg: [u8; 3], band: Band, rgb: &mut [u8]) {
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
fn shade_rgb8_avx2(
    shader: &FragmentShader,
    encoding: crate::output::Encoding,
    bg: [u8; 3],
    band: Band,
    rgb: &mut [u8],
) {
    shade_rgb8_lanes(shader, encoding, bg, band, rgb)
}

/// What [`shade_rgb8`] does.
#[inline(always)]
fn shade_rgb8_lanes(
    shader: &FragmentShader,
    encoding: crate::output::Encoding,
    bg: [u8; 3],
    band: Band,
    rgb: &mut [u8],
) {
    let fragments = match band {
        Band::Fragments(fragments) => fragments,
        Band::Hits(hits) => return shade_rgb8_runs(shader, encoding, bg, hits, rgb),
    };
    if !matches!(shader.prelit, Prelit::None) {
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
    // [`BATCH`] covered pixels to an evaluation ([`PreparedLighting::evaluate_batch`]: the same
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
                let cl = v.clamp(Rgb::ZERO, Rgb::ONE);
                (planes[0][k], planes[1][k], planes[2][k]) = (cl.x, cl.y, cl.z);
            });
        put_rgb8(&planes, encoding, &at[..points.len()], rgb);
    }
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
fn shade_runs(shader: &FragmentShader, hits: &raster::BandHits, sink: &mut impl BatchSink) {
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

/// [`shade_rgb8_lanes`] from the scan's hits (per-pixel shading): each run's weights, then its
/// positions and normals ([`FragmentShader::surface_lanes`]), pixel beside pixel, into batches of
/// [`BATCH`] points; the same bits as from the band's fragments.
#[inline(always)]
fn shade_rgb8_runs(
    shader: &FragmentShader,
    encoding: crate::output::Encoding,
    bg: [u8; 3],
    hits: &raster::BandHits,
    rgb: &mut [u8],
) {
    for (i, px) in rgb.chunks_exact_mut(3).enumerate() {
        if !hits.is_covered(i) {
            px.copy_from_slice(&bg);
        }
    }
    // A function, not a closure: a closure is not compiled for the caller's processor features.
    #[inline(always)]
    fn flush(
        shader: &FragmentShader,
        encoding: crate::output::Encoding,
        points: &mut Points,
        at: &[usize; BATCH],
        planes: &mut [[f64; BATCH]; 3],
        rgb: &mut [u8],
    ) {
        let (viewer, material, term) = (&shader.viewer.viewer, shader.material, shader.term);
        shader
            .lighting
            .evaluate_batch_term(material, points, viewer, term, planes);
        // `v.clamp(Rgb::ZERO, Rgb::ONE)`: glam's `max` then `min`, channel by channel.
        for plane in planes.iter_mut() {
            for v in plane.iter_mut() {
                let low = if *v > 0.0 { *v } else { 0.0 };
                *v = if low < 1.0 { low } else { 1.0 };
            }
        }
        put_rgb8(planes, encoding, &at[..points.len()], rgb);
        points.clear();
    }
    struct Sink<'a> {
        encoding: crate::output::Encoding,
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
type Rows<'a> = (&'a mut [Rgb], &'a mut [Rgb], &'a mut [bool]);

/// Where a band's f64 values go.
enum F64Rows<'a, 'b> {
    /// One image, of the shader's term.
    One(&'a mut Rows<'b>),
    /// Five images, one per term in [`Term::ALL`] order.
    All(&'a mut [Rows<'b>]),
}

/// One band's pixels of the f64 image (or images) from the scan's hits (per-pixel shading with
/// the interpolated normal): every pixel written, the background as zero and not covered. With
/// AVX2 the model's lanes run four abreast; the values are the same bits either way, and the
/// same as shading the band's fragments one by one.
fn shade_f64(shader: &FragmentShader, hits: &raster::BandHits, out: F64Rows) {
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
fn shade_f64_avx2(shader: &FragmentShader, hits: &raster::BandHits, out: F64Rows) {
    shade_f64_runs(shader, hits, out)
}

/// What [`shade_f64`] does: each run's weights, then its positions and normals
/// ([`FragmentShader::surface_lanes`]), pixel beside pixel, into batches of [`BATCH`] points,
/// as [`shade_rgb8_runs`] does; the batch's terms handed back as planes.
#[inline(always)]
fn shade_f64_runs(shader: &FragmentShader, hits: &raster::BandHits, mut out: F64Rows) {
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
fn put_rgb8(planes: &[[f64; BATCH]; 3], encoding: crate::output::Encoding, at: &[usize], rgb: &mut [u8]) {
    let r = crate::output::encode_channels(planes[0], encoding);
    let g = crate::output::encode_channels(planes[1], encoding);
    let b = crate::output::encode_channels(planes[2], encoding);
    for (k, &i) in at.iter().enumerate() {
        rgb[3 * i..3 * i + 3].copy_from_slice(&[r[k], g[k], b[k]]);
    }
}

fn render_with(scene: &Scene, mesh: &Mesh, opts: &RenderOptions, analytic: bool) -> Image {
    let mut img = Image::new(opts.width, opts.height);
    render_with_into(scene, mesh, opts, analytic, &mut img);
    img
}

/// [`render`] into `img`, whatever it held before: its memory is reused and every pixel is
/// written (the background as zero, not covered).
pub fn render_into(scene: &Scene, mesh: &Mesh, opts: &RenderOptions, img: &mut Image) {
    render_with_into(scene, mesh, opts, false, img)
}

fn render_with_into(scene: &Scene, mesh: &Mesh, opts: &RenderOptions, analytic: bool, img: &mut Image) {
    img.reshape(opts.width, opts.height);
    let w = opts.width as usize;
    let h = opts.height as usize;
    let scene = &*scene.in_world();
    let shader = FragmentShader::new(scene, mesh, opts.term, analytic);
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
            if matches!(shader.prelit, Prelit::None) {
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

#[cfg(test)]
mod run_tests {
    use std::sync::atomic::{AtomicUsize, Ordering};

    use super::*;

    /// Each run's weights ([`raster::BandHits::weights`]) and surface points
    /// ([`FragmentShader::surface_lanes`]) are, bit for bit, the straightforward scan's
    /// fragments' barycentrics and [`FragmentShader::surface`] at those fragments, at every
    /// covered pixel of three shipped scenes (a sphere, a torus knot, a cube) at a size whose
    /// last band is partial; and the runs cover exactly the covered pixels.
    #[test]
    fn runs_give_the_straightforward_fragments_weights_and_surface_points_bit_for_bit() {
        for file in ["lecture-point-light", "knot-model", "nate-lightmaterial"] {
            let path = lightlab_model::files::shipped::path(&format!("scenes/{file}.toml"));
            let scene = lightlab_model::scene::load(&path).expect("shipped scene");
            let mesh = lightlab_model::mesh::build(&scene.object).expect("shipped mesh");
            let scene = &*scene.in_world();
            let (w, h) = (203u32, 157u32);
            let want = raster::fragments_straightforward(scene, &mesh, w, h);
            let shader = FragmentShader::new(scene, &mesh, Term::Full, false);
            let mut bands = vec![(); (h as usize).div_ceil(raster::BAND_ROWS)];
            let seen = AtomicUsize::new(0);
            raster::for_each_band_hits(scene, &mesh, w, h, &mut bands, |band, hits, _| {
                let first = band * raster::BAND_ROWS * w as usize;
                let (mut bary, mut position, mut normal) = ([[0.0; RUN]; 3], [[0.0; RUN]; 3], [[0.0; RUN]; 3]);
                for run in hits.runs() {
                    hits.weights(&run, &mut bary);
                    let n = run.len;
                    let [bx, by, bz] = &bary;
                    let [px, py, pz] = &mut position;
                    let [nx, ny, nz] = &mut normal;
                    shader.surface_lanes(
                        run.triangle,
                        [&bx[..n], &by[..n], &bz[..n]],
                        [&mut px[..n], &mut py[..n], &mut pz[..n]],
                        [&mut nx[..n], &mut ny[..n], &mut nz[..n]],
                    );
                    for j in 0..n {
                        let at = first + run.start + j;
                        let f = want[at].unwrap_or_else(|| panic!("{file}: pixel {at} is in a run, not covered"));
                        assert_eq!((f.triangle, f.facing), (run.triangle, run.facing), "{file} {at}");
                        let got = [bary[0][j], bary[1][j], bary[2][j]].map(f64::to_bits);
                        assert_eq!(got, f.bary.to_array().map(f64::to_bits), "{file} {at}: weights");
                        let (p, nn) = shader.surface(&f);
                        let lanes = |q: &[[f64; RUN]; 3]| [q[0][j], q[1][j], q[2][j]].map(f64::to_bits);
                        assert_eq!(
                            lanes(&position),
                            p.to_array().map(f64::to_bits),
                            "{file} {at}: position"
                        );
                        assert_eq!(lanes(&normal), nn.to_array().map(f64::to_bits), "{file} {at}: normal");
                    }
                    seen.fetch_add(n, Ordering::Relaxed);
                }
            });
            let covered = want.iter().filter(|f| f.is_some()).count();
            assert!(covered > 1000, "{file}: {covered} covered");
            assert_eq!(seen.into_inner(), covered, "{file}");
        }
    }
}
