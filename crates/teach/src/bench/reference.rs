//! The reference image every setting is measured against: the f64 CPU renderer, per-pixel,
//! the finest mesh, analytic normals, 4×4 supersampling.

use super::BenchError;
use lightlab_model::mesh::{self, Mesh};
use lightlab_model::scene::{Object, Scene, Shape};
use lightlab_render::cpu::{ReferenceOptions, RenderOptions};
use lightlab_render::output::Encoding;

/// The reference image of `scene` at the configured size (see the module docs).
pub fn reference_image(
    scene: &Scene,
    mesh_of_scene: &Mesh,
    width: u32,
    height: u32,
) -> Result<image::RgbImage, BenchError> {
    let fine = match scene.object {
        Object::Shape {
            shape: s @ (Shape::Sphere | Shape::Torus | Shape::Cylinder),
            ..
        } => mesh::build_shape(s, 512),
        _ => mesh_of_scene.clone(),
    };
    let opts = RenderOptions {
        width,
        height,
        ..Default::default()
    };
    let rgb = lightlab_render::cpu::render_reference(
        scene,
        &fine,
        &opts,
        &ReferenceOptions {
            analytic_normals: true,
            supersample: 4,
        },
        Encoding::Linear,
    );
    Ok(image::RgbImage::from_raw(width, height, rgb).unwrap_or_else(|| image::RgbImage::new(width, height)))
}
