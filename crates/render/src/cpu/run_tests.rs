//! The scan's runs against the straightforward scan's fragments.

use std::sync::atomic::{AtomicUsize, Ordering};

use lightlab_model::shading::Term;

use super::raster::{self, RUN};
use super::shader::{FragmentShader, Normals};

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
        let shader = FragmentShader::new(scene, &mesh, Term::Full, Normals::Interpolated);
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
