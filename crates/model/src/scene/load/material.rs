//! The `[material]` table: a preset, then ambient, diffuse, specular, emission and shininess.

use toml::Spanned;

use super::raw::RawMaterial;
use crate::scene::allowed::Allowed;
use crate::scene::diagnostics::Diagnostics;
use crate::scene::presets;
use crate::shading::Material;

impl Diagnostics<'_> {
    pub(super) fn material(&mut self, raw: Option<&Spanned<RawMaterial>>) -> (Material, Option<String>) {
        let mut m = Material::default();
        let Some(raw) = raw else { return (m, None) };
        let r = raw.get_ref();
        let mut preset = None;
        if let Some(p) = &r.preset {
            match presets::find(p.get_ref()) {
                Some(found) => {
                    m = found.material;
                    preset = Some(found.name.clone());
                }
                None => self.push(
                    p.span(),
                    "material.preset",
                    format!(
                        "unknown preset \"{}\"; known presets: {}",
                        p.get_ref(),
                        presets::names()
                    ),
                ),
            }
        }
        if let Some(c) = &r.ambient {
            m.ambient = self.rgb(c, "material.ambient");
        }
        if let Some(c) = &r.diffuse {
            m.diffuse = self.rgb(c, "material.diffuse");
        }
        if let Some(c) = &r.specular {
            m.specular = self.rgb(c, "material.specular");
        }
        if let Some(c) = &r.emission {
            m.emission = self.rgb(c, "material.emission");
        }
        if let Some(v) = &r.shininess {
            // OpenGL's 128 is not enforced: a scene keeps what it had in the textbook model.
            m.shininess = self.number(v, "material.shininess", Allowed::Exponent);
        }
        (m, preset)
    }
}
