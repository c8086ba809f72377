//! What a scene needs from the shader, fixed when a pipeline is made: a [`Specialisation`],
//! which becomes the WGSL override constants of the pipeline and selects the shader text
//! (`shader_source`).

use super::uniforms::model_code;
use lightlab_model::scene::Scene;
use lightlab_model::shading::{LightKind, Model, Term};

/// What a scene needs from the shader, fixed at pipeline creation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Specialisation {
    /// Which model's code is compiled.
    pub model: Model,
    /// Number of enabled lights, 0 to `scene::MAX_LIGHTS`.
    pub light_count: u32,
    /// Enabled directional lights (packed first, see `LightsUniform::items`).
    pub directional: u32,
    /// Enabled point lights (packed next).
    pub point: u32,
    /// Enabled spotlights (packed last).
    pub spot: u32,
    /// Some enabled positional light has attenuation other than `[1, 0, 0]`.
    pub attenuation: bool,
    /// The material's emission is not black.
    pub emission: bool,
    /// Two-sided lighting.
    pub two_sided: bool,
    /// Local viewer (`V` towards the eye at each point).
    pub local_viewer: bool,
    /// The term the image shows.
    pub term: Term,
    /// Keep every guard against degenerate values (zero, tiny, huge or non-finite vectors).
    /// False only where the scene cannot reach them (see [`Specialisation::without_guards`]):
    /// then vectors are normalised the plain way.
    pub guards: bool,
    /// The shader writes the unclamped term (false where no target takes it: the renderer sets
    /// it with the key's `unclamped` and `samples`).
    pub unclamped_out: bool,
    /// How the colour target stores intensities (the renderer sets it from its options).
    pub encoding: crate::output::Encoding,
}

impl Specialisation {
    /// What `scene` shows as `term`.
    pub fn of(scene: &Scene, term: Term) -> Self {
        let mut s = Specialisation {
            model: scene.model,
            light_count: 0,
            directional: 0,
            point: 0,
            spot: 0,
            attenuation: false,
            emission: scene.material.emission != lightlab_model::shading::Rgb::ZERO,
            two_sided: scene.two_sided,
            local_viewer: scene.camera.local_viewer,
            term,
            guards: true,
            unclamped_out: true,
            encoding: crate::output::Encoding::Linear,
        };
        for light in scene.lights.iter().filter(|l| l.enabled) {
            s.light_count += 1;
            match light.kind {
                LightKind::Directional { .. } => s.directional += 1,
                LightKind::Point { .. } => s.point += 1,
                LightKind::Spot { .. } => s.spot += 1,
            }
            if let Some(a) = light.kind.attenuation() {
                s.attenuation |= !a.is_none();
            }
        }
        s
    }

    /// The same with the guards of `shade` left out when the scene cannot reach the cases
    /// they are for: every enabled positional light, the eye and the object (its bounding
    /// sphere, `centre` and `radius`) lie within 1e15 of the origin, the object is at least
    /// 1e-6 across, every positional light and the eye are farther than `1.001·radius` from
    /// the centre, and the shininess and every spot exponent are at most 1000. Then no vector
    /// `shade` normalises can be huge, none but the interpolated normal and the half vector can
    /// be tiny (those two keep a cheap zero test, which returns zero below |v|² = 1e-36 as the
    /// guarded code's 0 case does), and `x^e` may take `ln` of the rounded cosine.
    pub fn without_guards(mut self, scene: &Scene, centre: glam::DVec3, radius: f64) -> Self {
        const FAR: f64 = 1e15;
        let within = |p: glam::DVec3| p.is_finite() && p.abs().max_element() <= FAR;
        let outside = |p: glam::DVec3| (p - centre).length() > 1.001 * radius;
        const EXPONENT: f64 = 1e3;
        let mut ok = within(centre)
            && (0.0..=EXPONENT).contains(&scene.material.shininess)
            && radius.is_finite()
            && (1e-6..=FAR).contains(&radius)
            && within(scene.camera.eye)
            && outside(scene.camera.eye);
        for light in scene.lights.iter().filter(|l| l.enabled) {
            match light.kind {
                LightKind::Directional { .. } => {}
                LightKind::Point { position, .. } => ok &= within(position) && outside(position),
                LightKind::Spot { position, exponent, .. } => {
                    ok &= within(position) && outside(position) && (0.0..=EXPONENT).contains(&exponent);
                }
            }
        }
        self.guards = !ok;
        self
    }

    /// The WGSL override constants, by their names in `lighting.wgsl` (every override there is
    /// named here; `tests/gpu/shader_constants.rs` checks both ways).
    pub fn constants(&self) -> Vec<(&'static str, f64)> {
        let b = |x: bool| if x { 1.0 } else { 0.0 };
        vec![
            ("MODEL", model_code(self.model) as f64),
            ("TERM", self.term.index() as f64),
            ("LIGHT_COUNT", self.light_count as f64),
            ("TWO_SIDED", b(self.two_sided)),
            ("LOCAL_VIEWER", b(self.local_viewer)),
            ("HAS_DIRECTIONAL", b(self.directional > 0)),
            ("HAS_POINT", b(self.point > 0)),
            ("HAS_SPOT", b(self.spot > 0)),
            ("DIRECTIONAL_COUNT", self.directional as f64),
            ("POINT_COUNT", self.point as f64),
            ("SPOT_COUNT", self.spot as f64),
            ("HAS_ATTENUATION", b(self.attenuation)),
            ("HAS_EMISSION", b(self.emission)),
            ("GUARDS", b(self.guards)),
            ("UNCLAMPED_OUT", b(self.unclamped_out)),
            ("ENCODING", super::uniforms::encoding_code(self.encoding) as f64),
        ]
    }
}
