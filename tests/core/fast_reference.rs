//! The f64 reference renderer's fast path (lights prepared once per image, the model evaluated
//! without its per-light report) gives, bit for bit, the straightforward evaluation
//! (`cpu::render_straightforward`: `shading::evaluate_with` at every covered pixel, one thread): every
//! shipped scene, every lesson step's scene and every exercise's target, at three sizes (one
//! with a partial last band of rows), for the one-term image and the RGB8 the command line
//! writes, and for all terms at once (`cpu::render_terms_into`, into images reused from the
//! last scene and size) at the two smaller sizes; the f64 values compared bit for bit, every
//! channel of the clamped and the unclamped colour, and the coverage. The threshold is zero:
//! one differing bit fails.

use lightlab::cpu::{Image, RenderOptions, render, render_rgb8, render_straightforward, render_terms_into};
use lightlab::output::Encoding;
use lightlab::shading::Term;
use lightlab::{mesh, scene};

use crate::cpu_render::same_image;

/// Every shipped scene: `assets/scenes`, the lessons' step scenes and exercise targets.
fn shipped_scenes() -> Vec<(String, scene::Scene)> {
    let root = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut out = Vec::new();
    let mut paths: Vec<_> = std::fs::read_dir(root.join("assets/scenes"))
        .expect("assets/scenes")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    paths.sort();
    for p in paths {
        let s = scene::load(&p).expect("shipped scene loads");
        out.push((p.file_stem().unwrap().to_string_lossy().into_owned(), s));
    }
    let lessons = lightlab::lesson::shipped();
    assert!(lessons.len() >= 3, "the shipped lessons are found");
    for dir in lessons {
        let lesson = lightlab::lesson::load(&dir).expect("shipped lesson loads");
        for (i, step) in lesson.steps.iter().enumerate() {
            let name = format!("{} step {}", dir.display(), i + 1);
            if let Some(ex) = &step.exercise {
                let target = ex.target_scene().expect("a shipped exercise names its target scene");
                out.push((format!("{name} target"), target.clone()));
            }
            out.push((name, step.scene.clone()));
        }
    }
    out
}

#[test]
fn fast_renderer_equals_the_straightforward_evaluation_on_every_shipped_scene() {
    let scenes = shipped_scenes();
    assert!(scenes.len() >= 20, "{} scenes", scenes.len());
    let mut checked = 0;
    // Reused from scene to scene and size to size, as the explorer's cache reuses them.
    let mut images = dirty_images();
    for (name, s) in &scenes {
        let m = mesh::build(&s.object).expect("shipped mesh builds");
        for (w, h) in [(1, 1), (61, 37), (203, 157)] {
            let opts = RenderOptions {
                width: w,
                height: h,
                term: Term::Full,
            };
            let want = render_straightforward(s, &m, &opts);
            assert!(
                want.covered.iter().any(|&c| c) || w == 1,
                "{name} {w}x{h}: nothing covered"
            );
            assert!(same_image(&render(s, &m, &opts), &want), "{name} {w}x{h}: render");
            let rgb = render_rgb8(s, &m, &opts, s.background, Encoding::Linear);
            assert!(
                rgb == want.to_rgb8(s.background, Encoding::Linear),
                "{name} {w}x{h}: RGB8"
            );
            // All five terms at once, each against its own straightforward image (at the two
            // smaller sizes, which keeps the test quick in a debug build).
            if w > 100 {
                checked += 1;
                continue;
            }
            render_terms_into(s, &m, w, h, &mut images);
            for (term, img) in Term::ALL.into_iter().zip(&images) {
                let want = render_straightforward(s, &m, &RenderOptions { term, ..opts });
                assert!(same_image(img, &want), "{name} {w}x{h}: {term:?} of all terms");
            }
            checked += 1;
        }
    }
    assert_eq!(checked, scenes.len() * 3);
}

/// Five images holding what no renderer writes (NaN colours, every pixel covered, another
/// size), for `render_terms_into` to reuse: what it gives must not depend on what they held.
fn dirty_images() -> [Image; 5] {
    Term::ALL.map(|_| Image {
        width: 7,
        height: 5,
        color: vec![glam::DVec3::NAN; 35],
        unclamped: vec![glam::DVec3::NAN; 35],
        covered: vec![true; 35],
    })
}

/// A small deterministic generator (xorshift64*), so that a failure names a repeatable case.
struct Numbers(u64);

impl Numbers {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    /// A number in `[-1, 1)`.
    fn unit(&mut self) -> f64 {
        ((self.next() >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    fn vector(&mut self) -> glam::DVec3 {
        glam::DVec3::new(self.unit(), self.unit(), self.unit())
    }
}

/// A mesh of triangles picked to take the scan's and the shading's awkward cases: zero-area
/// triangles (a repeated vertex, three collinear vertices), slivers a millionth of a unit
/// wide, triangles a billionth of a unit across, the same triangle twice (equal depths: the
/// first wins), quads split along a diagonal (shared edges: the top-left rule), triangles
/// seen from behind, and normals of zero, tiny and huge length.
fn awkward_mesh(seed: u64) -> mesh::Mesh {
    let mut n = Numbers(seed);
    let (mut positions, mut normals, mut indices) = (Vec::new(), Vec::new(), Vec::new());
    for t in 0..400u32 {
        let a = n.vector();
        let (u, v) = (n.vector() * 0.6, n.vector() * 0.6);
        let corners = match t % 8 {
            0 => [a, a, a + u],
            1 => [a, a + u, a + u * 2.0],
            2 => [a, a + u, a + u + v * 1e-6],
            3 => [a, a + u * 1e-9, a + v * 1e-9],
            4 => [a, a + u, a + v],
            5 => [a + u, a, a + v],
            _ => [a, a + u, a + v],
        };
        let base = positions.len() as u32;
        for (k, p) in corners.into_iter().enumerate() {
            positions.push(p);
            normals.push(match (t as usize + k) % 11 {
                0 => glam::DVec3::ZERO,
                1 => n.vector() * 1e-300,
                2 => n.vector() * 1e300,
                _ => n.vector(),
            });
        }
        indices.extend([base, base + 1, base + 2]);
        match t % 8 {
            // The same triangle again, and the quad's other half along the shared diagonal.
            4 => indices.extend([base, base + 1, base + 2]),
            6 => {
                positions.push(a + u + v);
                normals.push(n.vector());
                indices.extend([base + 1, base + 3, base + 2]);
            }
            _ => {}
        }
    }
    mesh::Mesh {
        positions,
        normals,
        indices,
    }
}

#[test]
fn fast_renderer_equals_the_straightforward_evaluation_on_awkward_meshes() {
    let root = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut checked = 0;
    let mut images = dirty_images();
    // A point light (textbook model), a spotlight, and the OpenGL model; back faces lit as
    // their own side in two of them.
    for (file, two_sided) in [
        ("lecture-point-light", true),
        ("spotlight-attenuation", false),
        ("knot-model", true),
    ] {
        let mut s = scene::load(&root.join(format!("assets/scenes/{file}.toml"))).expect("shipped scene loads");
        s.two_sided = two_sided;
        for seed in [1, 2] {
            let m = awkward_mesh(0x9e37_79b9_7f4a_7c15 ^ seed);
            for (w, h) in [(61, 37), (203, 157)] {
                // All five terms at once into reused images, each against its own image.
                render_terms_into(&s, &m, w, h, &mut images);
                for (term, img) in Term::ALL.into_iter().zip(&images) {
                    let opts = RenderOptions {
                        width: w,
                        height: h,
                        term,
                    };
                    let want = render_straightforward(&s, &m, &opts);
                    assert!(
                        want.covered.iter().any(|&c| c),
                        "{file} {seed} {w}x{h}: nothing covered"
                    );
                    assert!(same_image(img, &want), "{file} {seed} {w}x{h} {term:?}: of all terms");
                    assert!(
                        same_image(&render(&s, &m, &opts), &want),
                        "{file} {seed} {w}x{h} {term:?}: render"
                    );
                    for enc in [Encoding::Linear, Encoding::Srgb] {
                        let rgb = render_rgb8(&s, &m, &opts, s.background, enc);
                        assert!(
                            rgb == want.to_rgb8(s.background, enc),
                            "{file} {seed} {w}x{h} {term:?} {enc:?}: RGB8"
                        );
                    }
                    checked += 1;
                }
            }
        }
    }
    assert_eq!(checked, 3 * 2 * 2 * 5);
}
