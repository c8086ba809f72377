//! The uniform blocks shared with the WGSL, each declared once here (`#[repr(C)]`, `Pod`,
//! explicit padding, every `vec3` widened to a `vec4`) and mirrored field for field in
//! `shaders/lighting.wgsl`; `tests/gpu/shader_layout.rs` checks that the sizes agree.
//!
//! Everything the shader can take ready-made is computed here in f64 and then cast to f32:
//! the products `ka·Ia`, `kd·Ld`, `ks·Ls` (times the specular normalisation's factor where the
//! scene has one), `ka·La`, the unit `L` of a directional light, the
//! unit spot axis, `1 − cos θ` of the cutoff and the infinite viewer's unit `V`.

use bytemuck::{Pod, Zeroable};
use glam::{DMat4, DVec3};

use crate::output::Encoding;
use lightlab_model::scene::{MAX_LIGHTS, Scene};
use lightlab_model::shading::{
    LightKind, Material, Model, Rgb, SpecularNormalisation, Term, safe_normalize, specular_factor, spot_cone,
};

// The codes below are the WGSL constants of the same names in `shaders/lighting.wgsl`
// (`tests/gpu/shader_constants.rs` reads them there with naga and compares).

/// `LightUniform::kind` of a [`LightKind::Directional`] light.
pub const KIND_DIRECTIONAL: u32 = 0;
/// `LightUniform::kind` of a [`LightKind::Point`] light.
pub const KIND_POINT: u32 = 1;
/// `LightUniform::kind` of a [`LightKind::Spot`] light.
pub const KIND_SPOT: u32 = 2;
/// `FrameUniforms::model` (and the `MODEL` override) of [`Model::Textbook`].
pub const MODEL_TEXTBOOK: u32 = 0;
/// `FrameUniforms::model` (and the `MODEL` override) of [`Model::OpenGl`].
pub const MODEL_OPENGL: u32 = 1;
/// `FrameUniforms::encoding` of [`Encoding::Linear`].
pub const ENCODING_LINEAR: u32 = 0;
/// `FrameUniforms::encoding` of [`Encoding::Srgb`].
pub const ENCODING_SRGB: u32 = 1;

/// The shader's code for a light's kind: [`KIND_DIRECTIONAL`], [`KIND_POINT`] or [`KIND_SPOT`].
pub fn kind_code(kind: &LightKind) -> u32 {
    match kind {
        LightKind::Directional { .. } => KIND_DIRECTIONAL,
        LightKind::Point { .. } => KIND_POINT,
        LightKind::Spot { .. } => KIND_SPOT,
    }
}

/// The shader's code for a model: [`MODEL_TEXTBOOK`] or [`MODEL_OPENGL`].
pub fn model_code(model: Model) -> u32 {
    match model {
        Model::Textbook => MODEL_TEXTBOOK,
        Model::OpenGl => MODEL_OPENGL,
    }
}

/// The shader's code for an output encoding: [`ENCODING_LINEAR`] or [`ENCODING_SRGB`].
pub fn encoding_code(encoding: Encoding) -> u32 {
    match encoding {
        Encoding::Linear => ENCODING_LINEAR,
        Encoding::Srgb => ENCODING_SRGB,
    }
}

fn v4(v: DVec3) -> [f32; 4] {
    [v.x as f32, v.y as f32, v.z as f32, 0.0]
}

/// Per-frame values: camera, material, light model, output selection. WGSL `FrameUniforms`,
/// 160 bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct FrameUniforms {
    /// World → clip space, column-major (`cpu::scene_frame`'s `view_projection`).
    pub view_proj: [[f32; 4]; 4],
    /// xyz: eye position, world space.
    pub eye: [f32; 4],
    /// xyz: unit vector from target to eye (the infinite viewer's `V`).
    pub view_dir: [f32; 4],
    /// rgb: `ka·Ia`, linear.
    pub base_ambient: [f32; 4],
    /// rgb: `ke`, linear.
    pub emission: [f32; 4],
    /// `ns`, ≥ 0.
    pub shininess: f32,
    /// Number of packed (enabled) lights, 0 to [`MAX_LIGHTS`].
    pub light_count: u32,
    /// [`Term::index`].
    pub term: u32,
    /// [`encoding_code`]: 0 linear, 1 sRGB.
    pub encoding: u32,
    /// [`model_code`]: 0 textbook, 1 OpenGL.
    pub model: u32,
    /// 1 when back faces are lit with `−N`.
    pub two_sided: u32,
    /// 1 for the local viewer.
    pub local_viewer: u32,
    /// Padding to a multiple of 16 bytes; zero.
    pub _pad0: u32,
}

/// One light, ready for the shader. WGSL `LightUniform`, 112 bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct LightUniform {
    /// xyz: position, world space (point and spot lights; zero for directional ones).
    pub position: [f32; 4],
    /// xyz: directional light: unit `L` towards the light; spotlight: unit axis.
    pub direction: [f32; 4],
    /// rgb: `ka·La` (OpenGL model; zero in the textbook model).
    pub ambient: [f32; 4],
    /// rgb: `kd·Ld`.
    pub diffuse: [f32; 4],
    /// rgb: `ks·Ls`.
    pub specular: [f32; 4],
    /// xyz: radial attenuation `a0, a1, a2` (`1, 0, 0` for directional lights).
    pub attenuation: [f32; 4],
    /// `1 − cos θ` of the spot cutoff ([`spot_cone`]), 0 to 2; 2 (textbook 180°): every direction
    /// is inside the cone.
    pub spot_cutoff_versin: f32,
    /// Spot exponent `al`.
    pub spot_exponent: f32,
    /// [`KIND_DIRECTIONAL`], [`KIND_POINT`] or [`KIND_SPOT`].
    pub kind: u32,
    /// 1 when the spot factor applies; 0 means factor 1 (non-spot lights and OpenGL's 180).
    pub spot_cone: u32,
}

/// The light array. WGSL `LightsUniform`, `MAX_LIGHTS · 112` bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct LightsUniform {
    /// The enabled lights of the scene packed from index 0: the directional lights, then the
    /// point lights, then the spotlights, each kind in scene order (so that a specialised
    /// shader runs one loop per kind with no test of the kind).
    pub items: [LightUniform; MAX_LIGHTS],
}

impl LightUniform {
    /// The shader's form of `light` lit onto `material` in `model` (products taken in f64).
    pub fn new(model: Model, material: &Material, light: &lightlab_model::shading::Light) -> Self {
        let ambient = match model {
            Model::Textbook => Rgb::ZERO,
            Model::OpenGl => material.ambient * light.ambient,
        };
        let mut u = LightUniform {
            position: [0.0; 4],
            direction: [0.0; 4],
            ambient: v4(ambient),
            diffuse: v4(material.diffuse * light.diffuse),
            specular: v4(material.specular * light.specular),
            attenuation: [1.0, 0.0, 0.0, 0.0],
            spot_cutoff_versin: 2.0,
            spot_exponent: 0.0,
            kind: kind_code(&light.kind),
            spot_cone: 0,
        };
        match light.kind {
            LightKind::Directional { direction } => {
                u.direction = v4(safe_normalize(-direction));
            }
            LightKind::Point { position, attenuation } => {
                u.position = v4(position);
                u.attenuation = [
                    attenuation.0[0] as f32,
                    attenuation.0[1] as f32,
                    attenuation.0[2] as f32,
                    0.0,
                ];
            }
            LightKind::Spot {
                position,
                direction,
                cutoff,
                exponent,
                attenuation,
            } => {
                u.position = v4(position);
                u.direction = v4(safe_normalize(direction));
                u.attenuation = [
                    attenuation.0[0] as f32,
                    attenuation.0[1] as f32,
                    attenuation.0[2] as f32,
                    0.0,
                ];
                u.spot_exponent = exponent as f32;
                // The cone of shading::spot_factor: none for OpenGL's 180, else 1 − cos θ.
                if let Some(versin) = spot_cone(model, cutoff) {
                    u.spot_cone = 1;
                    u.spot_cutoff_versin = versin as f32;
                }
            }
        }
        u
    }
}

/// The scene's material as the lights' products take it: `ks` times the normalisation's
/// [`specular_factor`] (in f64) where the scene asks for one, else the material as it is, so
/// that a scene without `specular_normalisation` uploads the same bytes to the same pipeline.
fn lit_material(scene: &Scene) -> Material {
    match scene.specular_normalisation {
        SpecularNormalisation::None => scene.material,
        SpecularNormalisation::Energy => Material {
            specular: scene.material.specular
                * specular_factor(scene.model, scene.specular_normalisation, scene.material.shininess),
            ..scene.material
        },
    }
}

impl LightsUniform {
    /// Packs the scene's enabled lights, grouped by kind (see [`LightsUniform::items`]);
    /// returns the block and the number packed. Lights past [`MAX_LIGHTS`] are not packed (the
    /// caller checks the count first).
    pub fn from_scene(scene: &Scene) -> (Self, u32) {
        let mut block = LightsUniform::zeroed();
        let mut n = 0;
        let material = lit_material(scene);
        for kind in [KIND_DIRECTIONAL, KIND_POINT, KIND_SPOT] {
            for light in scene.lights.iter().filter(|l| l.enabled) {
                let u = LightUniform::new(scene.model, &material, light);
                if u.kind == kind && n < MAX_LIGHTS {
                    block.items[n] = u;
                    n += 1;
                }
            }
        }
        (block, n as u32)
    }
}

impl FrameUniforms {
    /// The per-frame block for `scene` drawn with `view_projection` (world → clip, from
    /// `cpu::scene_frame`), `light_count` packed lights, showing `term` stored as `encoding`.
    pub fn new(scene: &Scene, view_projection: &DMat4, light_count: u32, term: Term, encoding: Encoding) -> Self {
        let m = view_projection.to_cols_array_2d();
        let view_proj = m.map(|c| c.map(|x| x as f32));
        let viewer = scene.viewer();
        FrameUniforms {
            view_proj,
            eye: v4(viewer.eye),
            view_dir: v4(safe_normalize(viewer.direction)),
            base_ambient: v4(scene.material.ambient * scene.ambient),
            emission: v4(scene.material.emission),
            shininess: scene.material.shininess as f32,
            light_count,
            term: term.index(),
            encoding: encoding_code(encoding),
            model: model_code(scene.model),
            two_sided: scene.two_sided as u32,
            local_viewer: viewer.local as u32,
            _pad0: 0,
        }
    }
}

/// One vertex of the GPU mesh: world-space position and normal (f32). 24 bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Vertex {
    /// World-space position.
    pub position: [f32; 3],
    /// World-space normal (unit, or zero for degenerate geometry).
    pub normal: [f32; 3],
}

/// One vertex of the flat-shaded GPU mesh, three per triangle (not indexed): the corner's
/// world-space position and, the same at all three corners, the triangle's centroid and face
/// normal ([`lightlab_model::mesh::face`], f64 cast to f32). 36 bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct FlatVertex {
    /// World-space position of the corner.
    pub position: [f32; 3],
    /// World-space centroid of the triangle, where it is lit.
    pub centroid: [f32; 3],
    /// World-space unit face normal (zero for a triangle of no area).
    pub normal: [f32; 3],
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_are_vec4_multiples() {
        assert_eq!(std::mem::size_of::<FrameUniforms>(), 160);
        assert_eq!(std::mem::size_of::<LightUniform>(), 112);
        assert_eq!(std::mem::size_of::<LightsUniform>(), 112 * MAX_LIGHTS);
        assert_eq!(std::mem::size_of::<Vertex>(), 24);
    }

    #[test]
    fn opengl_180_is_no_cone_textbook_180_is_everywhere() {
        let spot = lightlab_model::shading::Light::white(LightKind::Spot {
            position: DVec3::ZERO,
            direction: DVec3::new(0.0, -2.0, 0.0),
            cutoff: 180.0,
            exponent: 3.0,
            attenuation: Default::default(),
        });
        let m = Material::default();
        let gl = LightUniform::new(Model::OpenGl, &m, &spot);
        assert_eq!((gl.spot_cone, gl.kind), (0, KIND_SPOT));
        let tb = LightUniform::new(Model::Textbook, &m, &spot);
        assert_eq!((tb.spot_cone, tb.spot_cutoff_versin), (1, 2.0));
        assert_eq!(tb.direction, [0.0, -1.0, 0.0, 0.0]);
    }
}
