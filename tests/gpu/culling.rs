//! What the specialised pipeline leaves out: back faces only where none can show, the float
//! target only where nothing reads it, the guards only where the scene cannot reach them;
//! and the image is the same as with all of them in.

use glam::DVec3;
use lightlab::gpu::{DrawOptions, Headless, UnclampedTarget};
use lightlab::mesh::{self, Mesh};
use lightlab::scene::{Object, Scene, Shape};

fn gpu() -> Headless {
    Headless::new().unwrap_or_else(|e| panic!("this test needs a GPU adapter: {e}"))
}

fn sphere_scene() -> (Scene, Mesh) {
    let s = Scene {
        object: Object::Shape {
            shape: Shape::Sphere,
            detail: 48,
        },
        ..Scene::default()
    };
    let m = mesh::build(&s.object).unwrap();
    (s, m)
}

/// `s` with its object replaced by `shape` at `detail`, and that object's mesh.
fn with_shape(s: &Scene, shape: Shape, detail: u32) -> (Scene, Mesh) {
    let mut s = s.clone();
    s.object = Object::Shape { shape, detail };
    let m = mesh::build(&s.object).unwrap();
    (s, m)
}

fn key_after(g: &mut Headless, s: &Scene, m: &Mesh) -> lightlab::gpu::PipelineKey {
    g.render_image(s, m, 64, 64, &DrawOptions::default(), UnclampedTarget::Skipped)
        .unwrap();
    *g.renderer.current_key().unwrap()
}

#[test]
fn back_faces_are_culled_only_where_none_can_show() {
    let mut g = gpu();
    let (s, m) = sphere_scene();
    let key = key_after(&mut g, &s, &m);
    assert!(key.cull_back, "closed sphere, one-sided, eye outside");
    assert!(
        !key.depth_test,
        "a convex solid with its back faces culled needs no depth test"
    );
    assert!(!key.unclamped, "no float target without a reader");
    assert!(
        !key.specialisation.unwrap().guards,
        "the default scene cannot reach the guards"
    );

    let mut two = s.clone();
    two.two_sided = true;
    let k = key_after(&mut g, &two, &m);
    assert!(!k.cull_back && k.depth_test, "two-sided lighting");

    let mut inside = s.clone();
    inside.camera.eye = DVec3::new(0.0, 0.0, 0.2);
    inside.camera.target = DVec3::new(0.0, 0.0, -1.0);
    let k = key_after(&mut g, &inside, &m);
    assert!(!k.cull_back && k.depth_test, "the eye inside the mesh");
    assert!(
        k.specialisation.unwrap().guards,
        "the eye inside the object keeps the guards"
    );
    // From inside, every pixel shows the sphere's back faces.
    let img = g
        .render_image(&inside, &m, 32, 32, &DrawOptions::default(), UnclampedTarget::Drawn)
        .unwrap();
    assert!(img.covered.unwrap().iter().all(|&c| c), "the inside is drawn");

    let (plane, pm) = with_shape(&s, Shape::Plane, 4);
    let k = key_after(&mut g, &plane, &pm);
    assert!(!k.cull_back && k.depth_test, "an open mesh");

    // The torus is closed but not convex: culled, and still depth-tested.
    let (torus, tm) = with_shape(&s, Shape::Torus, 24);
    let k = key_after(&mut g, &torus, &tm);
    assert!(k.cull_back && k.depth_test, "a torus overlaps itself");

    let all = DrawOptions {
        specialised: false,
        ..Default::default()
    };
    g.render_image(&s, &m, 64, 64, &all, UnclampedTarget::Skipped).unwrap();
    let k = g.renderer.current_key().unwrap();
    assert!(
        !k.cull_back && k.depth_test,
        "the all-features pipeline culls nothing and tests depth"
    );
}

#[test]
fn the_lean_pipeline_draws_the_image_of_the_full_one() {
    let mut g = gpu();
    // The sphere, cube and cylinder are drawn without a depth test, the torus with one.
    let shapes = [Shape::Sphere, Shape::Cube, Shape::Cylinder, Shape::Torus];
    let cases = shapes.into_iter().flat_map(|shape| {
        [lightlab::scene::Shading::Pixel, lightlab::scene::Shading::Vertex].map(|shading| (shape, shading))
    });
    for (shape, shading) in cases {
        let (mut s, m) = with_shape(&sphere_scene().0, shape, 24);
        // Turned so that the cube and cylinder show three faces.
        s.camera.eye = DVec3::new(1.9, 1.4, 2.3);
        s.shading = shading;
        let shading = (shape, shading);
        let lean = g
            .render_image(&s, &m, 96, 96, &DrawOptions::default(), UnclampedTarget::Skipped)
            .unwrap();
        let depth_test = g.renderer.current_key().unwrap().depth_test;
        assert_eq!(depth_test, shape == Shape::Torus, "{shading:?}: depth test");
        let full = g
            .render_image(
                &s,
                &m,
                96,
                96,
                &DrawOptions {
                    specialised: false,
                    ..Default::default()
                },
                UnclampedTarget::Drawn,
            )
            .unwrap();
        // Same coverage (culling removed only hidden faces); colours within one 8-bit step
        // (the guards change rounding, never the value by more than ~1e-6).
        let differ = lean.rgb8.iter().zip(&full.rgb8).filter(|(a, b)| a != b).count();
        let worst = lean
            .rgb8
            .iter()
            .zip(&full.rgb8)
            .map(|(a, b)| a.abs_diff(*b))
            .max()
            .unwrap();
        assert!(worst <= 1, "{shading:?}: largest difference {worst}");
        assert!(differ * 100 < lean.rgb8.len(), "{shading:?}: {differ} channels differ");
        assert!(lean.unclamped.is_none() && full.unclamped.is_some());
        // The float target comes back when asked for.
        let again = g
            .render_image(&s, &m, 96, 96, &DrawOptions::default(), UnclampedTarget::Drawn)
            .unwrap();
        assert_eq!(again.rgb8, lean.rgb8);
        assert!(again.covered.unwrap().iter().any(|&c| c));
    }
}
