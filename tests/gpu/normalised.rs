//! Normalised specular (`specular_normalisation = "energy"`) on the GPU: it builds the same
//! pipeline as the scene without it (the same key, the same WGSL text) and changes only the
//! lights' `ks·Ls` products, by the factor; `vs_cpu.rs` checks its images against the f64
//! reference. These need no adapter.

use lightlab::gpu::uniforms::{FrameUniforms, LightsUniform};
use lightlab::gpu::{COLOR_FORMAT, PipelineKey, Specialisation, UNCLAMPED_FORMATS, specialised_source};
use lightlab::output::Encoding;
use lightlab::scene::Scene;
use lightlab::shading::{Model, Rgb, SpecularNormalisation, Term, specular_factor};

fn scenes(model: Model) -> (Scene, Scene) {
    let mut plain = Scene {
        model,
        ..Scene::default()
    };
    plain.material.specular = Rgb::new(0.1, 0.2, 0.3);
    plain.material.shininess = 30.0;
    let norm = Scene {
        specular_normalisation: SpecularNormalisation::Energy,
        ..plain.clone()
    };
    (plain, norm)
}

#[test]
fn a_normalised_scene_builds_the_same_pipeline_as_the_plain_one() {
    for model in [Model::Textbook, Model::OpenGl] {
        let (plain, norm) = scenes(model);
        for term in Term::ALL {
            let key = |s: &Scene| PipelineKey::specialised(s, term, COLOR_FORMAT, UNCLAMPED_FORMATS[0]);
            assert_eq!(key(&plain), key(&norm), "{model:?} {term:?}");
            let (a, b) = (Specialisation::of(&plain, term), Specialisation::of(&norm, term));
            assert_eq!(a, b);
            assert_eq!(
                specialised_source(&a, None).expect("source"),
                specialised_source(&b, None).expect("source")
            );
        }
        let frame = |s: &Scene| FrameUniforms::new(s, &glam::DMat4::IDENTITY, 1, Term::Full, Encoding::Linear);
        assert_eq!(frame(&plain), frame(&norm));
    }
}

#[test]
fn only_the_specular_products_change_and_by_the_factor() {
    for model in [Model::Textbook, Model::OpenGl] {
        let (plain, norm) = scenes(model);
        let ((a, n), (b, m)) = (LightsUniform::from_scene(&plain), LightsUniform::from_scene(&norm));
        assert_eq!(n, m);
        let (a, b) = (a.items[0], b.items[0]);
        // The plain scene's products are the lecture's ks·Ls as they were: 0.1, 0.2, 0.3.
        assert_eq!(a.specular, [0.1f32, 0.2, 0.3, 0.0]);
        // Textbook ns = 30: (30+2)/2 = 16; OpenGL: π/blinn_albedo_normal(30) = 4.4…
        let f = specular_factor(model, SpecularNormalisation::Energy, 30.0);
        if model == Model::Textbook {
            assert_eq!(f, 16.0);
        }
        for c in 0..3 {
            let want = (plain.material.specular[c] * f) as f32;
            assert_eq!(b.specular[c], want, "{model:?} channel {c}");
        }
        assert_eq!((a.diffuse, a.ambient, a.position), (b.diffuse, b.ambient, b.position));
    }
}
