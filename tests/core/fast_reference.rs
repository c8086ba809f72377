//! The f64 reference renderer's fast path (lights prepared once per image, the model evaluated
//! without its per-light report) gives, bit for bit, the straightforward evaluation
//! (`cpu::render_naive`: `shading::evaluate_with` at every covered pixel, one thread): every
//! shipped scene, every lesson step's scene and every exercise's target, at three sizes (one
//! with a partial last band of rows), for the one-term image and the RGB8 the command line
//! writes, and for all terms at once at the two smaller sizes. The threshold is zero: one
//! differing bit fails.

use lightlab::cpu::{RenderOptions, render, render_naive, render_rgb8, render_terms};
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
    for (name, s) in &scenes {
        let m = mesh::build(&s.object).expect("shipped mesh builds");
        for (w, h) in [(1, 1), (61, 37), (203, 157)] {
            let opts = RenderOptions {
                width: w,
                height: h,
                term: Term::Full,
            };
            let want = render_naive(s, &m, &opts);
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
            for (term, img) in Term::ALL.into_iter().zip(render_terms(s, &m, w, h)) {
                let want = render_naive(s, &m, &RenderOptions { term, ..opts });
                assert!(same_image(&img, &want), "{name} {w}x{h}: {term:?} of all terms");
            }
            checked += 1;
        }
    }
    assert_eq!(checked, scenes.len() * 3);
}
