//! The f64 reference renderer is exact and deterministic: its images equal, byte for byte, the
//! stored snapshots (`tests/snapshots/cpu/<scene>.png`, 161×123 so that the last band of 16
//! rows is partial);
//! the straight-to-RGB8 path equals `render(..).to_rgb8(..)`; all terms at once equal each
//! term alone; and the thread count changes nothing. The threshold is zero: any changed byte fails.
//!
//! A change to the model that moves these images on purpose regenerates the references with
//! `LIGHTLAB_UPDATE_CPU_SNAPSHOTS=1 cargo test --test core cpu_render`, and its commit says why.

use std::path::{Path, PathBuf};

use lightlab::cpu::{
    Image, RenderOptions, render, render_into, render_rgb8, render_rgb8_banded, render_terms, render_terms_into,
};
use lightlab::output::Encoding;
use lightlab::{mesh, scene};

const SIZE: (u32, u32) = (161, 123);

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn shipped() -> Vec<(String, scene::Scene, mesh::Mesh)> {
    let mut out = Vec::new();
    let mut paths: Vec<_> = std::fs::read_dir(root().join("assets/scenes"))
        .expect("assets/scenes")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    paths.sort();
    for p in paths {
        let s = scene::load(&p).expect("shipped scene loads");
        let m = mesh::build(&s.object).expect("shipped mesh builds");
        out.push((p.file_stem().unwrap().to_string_lossy().into_owned(), s, m));
    }
    assert!(out.len() >= 6, "the shipped scenes are found");
    out
}

fn opts(w: u32, h: u32) -> RenderOptions {
    RenderOptions {
        width: w,
        height: h,
        ..Default::default()
    }
}

#[test]
fn images_equal_the_serial_renderers_byte_for_byte() {
    let update = std::env::var_os("LIGHTLAB_UPDATE_CPU_SNAPSHOTS").is_some();
    for (name, s, m) in shipped() {
        let rgb = render(&s, &m, &opts(SIZE.0, SIZE.1)).to_rgb8(s.background, Encoding::Linear);
        let path = root().join(format!("tests/snapshots/cpu/{name}.png"));
        if update {
            lightlab::output::write_png_rgb8(&path, SIZE.0, SIZE.1, &rgb).expect("write reference");
            continue;
        }
        let want = image::open(Path::new(&path)).expect("reference image").to_rgb8();
        assert_eq!(want.dimensions(), SIZE, "{name}");
        let differing = want.as_raw().iter().zip(&rgb).filter(|(a, b)| a != b).count();
        assert_eq!(differing, 0, "{name}: {differing} bytes differ from {}", path.display());
    }
}

/// Whether two images hold the same bits in every plane.
pub(crate) fn same_image(a: &Image, b: &Image) -> bool {
    let bits = |v: &[glam::DVec3]| {
        v.iter()
            .flat_map(|c| c.to_array().map(f64::to_bits))
            .collect::<Vec<_>>()
    };
    (a.width, a.height, &a.covered) == (b.width, b.height, &b.covered)
        && bits(&a.color) == bits(&b.color)
        && bits(&a.unclamped) == bits(&b.unclamped)
}

/// `render_terms` (one scan, one evaluation per pixel) gives, bit for bit, the image `render`
/// gives for each term: every shipped scene in all three shadings, one- and two-sided, at
/// sizes with a partial last band and a single pixel.
#[test]
fn all_terms_at_once_equal_each_term_alone() {
    let mut checked = 0;
    for (name, s, m) in shipped() {
        for shading in [scene::Shading::Pixel, scene::Shading::Vertex, scene::Shading::Flat] {
            for two_sided in [false, true] {
                let s = scene::Scene {
                    shading,
                    two_sided,
                    ..s.clone()
                };
                for (w, h) in [(61, 37), (1, 1)] {
                    let all = render_terms(&s, &m, w, h);
                    for (term, img) in lightlab::shading::Term::ALL.into_iter().zip(&all) {
                        let alone = render(
                            &s,
                            &m,
                            &RenderOptions {
                                width: w,
                                height: h,
                                term,
                            },
                        );
                        assert!(
                            same_image(img, &alone),
                            "{name} {shading:?} two-sided {two_sided} {w}x{h} {term:?}"
                        );
                        checked += 1;
                    }
                }
            }
        }
    }
    assert!(checked >= 6 * 3 * 2 * 2 * 5);
}

/// Rendering into images that held another scene at another size (as the instruments reuse
/// theirs frame after frame) leaves nothing of it: the same bits as fresh images, for all
/// terms at once and for one term.
#[test]
fn rendering_into_used_images_equals_fresh_ones() {
    let scenes = shipped();
    let mut images = render_terms(&scenes[0].1, &scenes[0].2, 97, 53);
    let mut one = render(&scenes[0].1, &scenes[0].2, &opts(97, 53));
    for (name, s, m) in scenes.iter().rev() {
        for (w, h) in [(61, 37), (97, 53), (20, 90)] {
            render_terms_into(s, m, w, h, &mut images);
            let fresh = render_terms(s, m, w, h);
            for (a, b) in images.iter().zip(&fresh) {
                assert!(same_image(a, b), "{name} {w}x{h}");
            }
            render_into(s, m, &opts(w, h), &mut one);
            assert!(same_image(&one, &render(s, m, &opts(w, h))), "{name} {w}x{h}: one term");
        }
    }
}

#[test]
fn straight_to_rgb8_equals_render_then_encode() {
    for (name, s, m) in shipped() {
        for (w, h) in [SIZE, (64, 64), (1, 1), (7, 300)] {
            let img = render(&s, &m, &opts(w, h));
            for (enc, bg) in [
                (Encoding::Linear, s.background),
                (Encoding::Srgb, glam::DVec3::new(0.2, 0.5, 0.9)),
            ] {
                let want = img.to_rgb8(bg, enc);
                assert!(
                    render_rgb8(&s, &m, &opts(w, h), bg, enc) == want,
                    "{name} {w}x{h} {enc:?}"
                );
                // Band by band (as the command line streams its PNG): every row once, the
                // same bytes.
                let mut banded = vec![None; want.len()];
                let bands = std::sync::Mutex::new(Vec::new());
                render_rgb8_banded(&s, &m, &opts(w, h), bg, enc, |row, rgb| {
                    bands.lock().unwrap().push((row, rgb))
                });
                for (row, rgb) in bands.into_inner().unwrap() {
                    let at = row as usize * w as usize * 3;
                    for (k, b) in rgb.into_iter().enumerate() {
                        assert!(
                            banded[at + k].replace(b).is_none(),
                            "{name} {w}x{h}: row {row} given twice"
                        );
                    }
                }
                let banded: Option<Vec<u8>> = banded.into_iter().collect();
                assert!(banded == Some(want), "{name} {w}x{h} {enc:?}: banded");
            }
        }
    }
}

#[test]
fn thread_count_changes_nothing() {
    let one = rayon::ThreadPoolBuilder::new().num_threads(1).build().expect("pool");
    let many = rayon::ThreadPoolBuilder::new().num_threads(5).build().expect("pool");
    for (name, s, m) in shipped() {
        let o = opts(203, 157);
        let a = one.install(|| render(&s, &m, &o));
        let b = many.install(|| render(&s, &m, &o));
        assert!(a == b, "{name}: 1 thread and 5 threads differ");
        let ca = one.install(|| lightlab::cpu::rasterize(&s, &m, 203, 157));
        let cb = many.install(|| lightlab::cpu::rasterize(&s, &m, 203, 157));
        assert!(
            ca.fragments == cb.fragments,
            "{name}: coverage differs with the thread count"
        );
    }
}
