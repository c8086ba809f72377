//! Flat shading (`shading = "flat"`) in the f64 reference: every pixel of a triangle has the
//! model's colour at the triangle's centroid with its face normal, bit for bit, and that is
//! not what per-vertex or per-pixel shading gives.

use glam::DVec3;
use lightlab::cpu::{RenderOptions, rasterize, render};
use lightlab::mesh;
use lightlab::scene::{Scene, Shading};
use lightlab::shading::{Facing, SurfacePoint, Term, evaluate};

#[test]
fn every_pixel_of_a_triangle_is_lit_at_its_centroid_with_its_face_normal() {
    let mut scene = Scene {
        shading: Shading::Flat,
        ..Scene::default()
    };
    scene.camera.eye = DVec3::new(1.5, 1.0, 3.0);
    let mesh = mesh::build(&scene.object).expect("sphere");
    let (w, h) = (96, 80);
    let img = render(
        &scene,
        &mesh,
        &RenderOptions {
            width: w,
            height: h,
            term: Term::Full,
        },
    );
    let cov = rasterize(&scene, &mesh, w, h);
    let (lighting, viewer) = (scene.lighting(), scene.viewer());
    let mut checked = 0;
    let mut triangles = std::collections::HashSet::new();
    for (i, f) in cov.fragments.iter().enumerate() {
        let Some(f) = f else { continue };
        let face = mesh::face(&mesh, f.triangle as usize);
        let point = SurfacePoint {
            position: face.centroid,
            normal: face.normal,
            facing: Facing::Front,
        };
        let want = evaluate(&lighting, &scene.material, &point, &viewer)
            .point
            .term(Term::Full);
        assert_eq!(img.unclamped[i], want, "pixel {i}, triangle {}", f.triangle);
        checked += 1;
        triangles.insert(f.triangle);
    }
    assert!(
        checked > 2000 && triangles.len() > 100,
        "{checked} pixels, {} triangles",
        triangles.len()
    );
    // Not the image of the other modes.
    for other in [Shading::Pixel, Shading::Vertex] {
        let s = Scene {
            shading: other,
            ..scene.clone()
        };
        let o = render(
            &s,
            &mesh,
            &RenderOptions {
                width: w,
                height: h,
                term: Term::Full,
            },
        );
        assert_ne!(o.unclamped, img.unclamped, "{}", other.name());
    }
}
