//! The scene file's top level: `model`, `specular_normalisation`, `shading`, `two_sided`, `background`, `ambient`, and
//! the tables in turn.

use std::path::Path;

use super::raw::RawScene;
use crate::files::Root;
use crate::scene::allowed;
use crate::scene::diagnostics::Diagnostics;
use crate::scene::{MAX_LIGHTS, Scene, Shading};
use crate::shading::{Model, Rgb, SpecularNormalisation};

impl Diagnostics<'_> {
    pub(super) fn scene(&mut self, raw: RawScene, base_dir: Option<&Path>, root: &Root) -> Scene {
        let mut scene = Scene::default();
        if let Some(m) = &raw.model {
            scene.model = self
                .choice(m, "model", &[("textbook", Model::Textbook), ("opengl", Model::OpenGl)])
                .unwrap_or_default();
        }
        if let Some(n) = &raw.specular_normalisation {
            let allowed = SpecularNormalisation::ALL.map(|n| (n.name(), n));
            scene.specular_normalisation = self.choice(n, "specular_normalisation", &allowed).unwrap_or_default();
        }
        let model = scene.model;
        if let Some(s) = &raw.shading {
            scene.shading = self
                .choice(
                    s,
                    "shading",
                    &[
                        ("pixel", Shading::Pixel),
                        ("vertex", Shading::Vertex),
                        ("flat", Shading::Flat),
                    ],
                )
                .unwrap_or_default();
        }
        scene.two_sided = raw.two_sided.map(|b| b.into_inner()).unwrap_or(false);
        scene.background = match &raw.background {
            Some(b) => self.colour(b, "background", allowed::BACKGROUND),
            None => Rgb::ZERO,
        };
        scene.camera = self.camera(raw.camera.as_ref(), model);
        scene.ambient = match raw.ambient.as_ref().and_then(|a| a.get_ref().color.as_ref()) {
            Some(c) => self.rgb(c, "ambient.color"),
            None => Rgb::splat(0.2),
        };
        let (material, preset) = self.material(raw.material.as_ref());
        scene.material = material;
        scene.material_preset = preset;
        scene.object = self.object(raw.object.as_ref(), base_dir, root);
        if raw.light.len() > MAX_LIGHTS {
            let span = raw.light[MAX_LIGHTS].span();
            self.push(
                span,
                "light",
                format!("{} lights; at most {MAX_LIGHTS} are allowed", raw.light.len()),
            );
        }
        scene.lights = raw
            .light
            .iter()
            .enumerate()
            .take(MAX_LIGHTS)
            .map(|(i, l)| self.light(l, i))
            .collect();
        scene
    }
}
