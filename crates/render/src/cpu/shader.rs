//! The fragment shader: what shading a fragment needs (the scene's prepared lighting, the
//! viewer, the material, the term, the normals it shades with and, for Gouraud and flat
//! shading, the vertices or triangles lit ahead), and a fragment's colour.

use glam::DVec3;

use lightlab_model::mesh::Mesh;
use lightlab_model::scene::{Scene, Shading};
use lightlab_model::shading::{BATCH, Facing, Material, PointTerms, Points, PreparedLighting, Rgb, SurfacePoint, Term};

use super::clamp::with_clamped;
use super::point::{VertexColours, ViewOf, evaluate_point};
use super::raster::Fragment;
use super::vertex_light::light_points;

/// Which normal a fragment is shaded with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Normals {
    /// The vertex normals interpolated across the triangle.
    Interpolated,
    /// The shape's exact normal at the point (sphere, torus), where the object is a built-in
    /// shape that has one; the interpolated normal otherwise.
    Analytic,
}

/// What shading a fragment needs: the scene, its mesh, the term, the analytic shape (for the
/// reference) and, for Gouraud and flat shading, the lit vertices or triangles.
pub(super) struct FragmentShader<'a> {
    pub(super) lighting: PreparedLighting<'a>,
    pub(super) viewer: ViewOf,
    pub(super) material: &'a Material,
    mesh: &'a Mesh,
    pub(super) term: Term,
    analytic_shape: Option<lightlab_model::scene::Shape>,
    prelit: Prelit,
}

impl<'a> FragmentShader<'a> {
    /// The shader of `term` for `scene` (whose mesh is `mesh`), shading with `normals`; for
    /// Gouraud and flat shading the vertices or triangles are lit here, in parallel.
    pub(super) fn new(scene: &'a Scene, mesh: &'a Mesh, term: Term, normals: Normals) -> Self {
        let analytic_shape = match (&scene.object, normals) {
            (lightlab_model::scene::Object::Shape { shape, .. }, Normals::Analytic) => Some(*shape),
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

    /// Whether nothing is lit ahead (per-pixel shading): each fragment is evaluated.
    #[inline(always)]
    pub(super) fn per_pixel(&self) -> bool {
        matches!(self.prelit, Prelit::None)
    }

    /// Whether bands are shaded from the scan's runs (`batch::shade_runs`): per-pixel shading
    /// with the interpolated normal.
    pub(super) fn runs(&self) -> bool {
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
    pub(super) fn surface(&self, f: &Fragment) -> (DVec3, DVec3) {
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
    /// (`bary[c][j]`, coordinate `c` of pixel `j`, as [`super::raster::BandHits::weights`] gives
    /// them): `position[c][j]` and `normal[c][j]` for as many pixels as `position[0]` is long;
    /// the same operations as `surface`, pixel beside pixel.
    #[inline(always)]
    pub(super) fn surface_lanes(
        &self,
        triangle: u32,
        bary: [&[f64]; 3],
        position: [&mut [f64]; 3],
        normal: [&mut [f64]; 3],
    ) {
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
    pub(super) fn each_evaluated(&self, fragments: &[Option<Fragment>], mut put: impl FnMut(usize, &PointTerms, Rgb)) {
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
    pub(super) fn shade(&self, f: &Fragment) -> (Rgb, Rgb) {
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
