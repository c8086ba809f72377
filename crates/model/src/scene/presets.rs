//! The classic OpenGL material presets (Nate Robins' tutors and the Red Book's teapots),
//! shipped in `assets/materials.tsv` and compiled into the binary.

use std::sync::OnceLock;

use crate::shading::{Material, Rgb};

/// A named material preset.
#[derive(Clone, Debug, PartialEq)]
pub struct Preset {
    /// Lower-case name with underscores, e.g. `"polished_gold"`.
    pub name: String,
    /// Where the numbers come from: `nate_materials.h` or `redbook_teapots.c`.
    pub source: String,
    pub material: Material,
}

const TABLE: &str = include_str!("../../../../assets/materials.tsv");

/// Every preset, one per name: Nate Robins' table first (the tutors' own numbers), then the
/// Red Book names that table lacks (the plastics and rubbers). Emission is black.
pub fn all() -> &'static [Preset] {
    static PRESETS: OnceLock<Vec<Preset>> = OnceLock::new();
    PRESETS.get_or_init(|| parse(TABLE))
}

/// The preset called `name` (case-insensitive; `-` and space read as `_`).
pub fn find(name: &str) -> Option<&'static Preset> {
    let key = name.trim().to_ascii_lowercase().replace(['-', ' '], "_");
    all().iter().find(|p| p.name == key)
}

/// Comma-separated preset names, for error messages.
pub fn names() -> String {
    all().iter().map(|p| p.name.as_str()).collect::<Vec<_>>().join(", ")
}

fn parse(text: &str) -> Vec<Preset> {
    let mut out: Vec<Preset> = Vec::new();
    for line in text.lines() {
        if line.starts_with('#') || line.starts_with("source\t") || line.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split('\t').collect();
        // source name Ka(4) Kd(4) Ks(4) shininess_0_128 [fraction]
        let num = |i: usize| -> f64 { f.get(i).and_then(|s| s.trim().parse().ok()).unwrap_or(0.0) };
        let rgb = |i: usize| Rgb::new(num(i), num(i + 1), num(i + 2));
        if f.len() < 15 || out.iter().any(|p| p.name == f[1]) {
            continue;
        }
        out.push(Preset {
            name: f[1].to_string(),
            source: f[0].to_string(),
            material: Material {
                ambient: rgb(2),
                diffuse: rgb(6),
                specular: rgb(10),
                emission: Rgb::ZERO,
                shininess: num(14),
            },
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pewter_matches_the_table() {
        let p = find("Pewter").expect("pewter is shipped");
        assert_eq!(p.source, "nate_materials.h");
        assert_eq!(p.material.ambient, Rgb::new(0.105882, 0.058824, 0.113725));
        assert_eq!(p.material.diffuse, Rgb::new(0.427451, 0.470588, 0.541176));
        assert_eq!(p.material.specular, Rgb::new(0.333333, 0.333333, 0.521569));
        assert_eq!(p.material.shininess, 9.84615);
    }

    #[test]
    fn unique_names_from_both_sources() {
        let all = all();
        // 19 from Nate Robins + 24 Red Book rows of which 14 share a name with Nate's
        // (the gems, the metals, black_plastic, black_rubber) → 19 + 10 = 29.
        assert_eq!(all.len(), 29, "{}", names());
        assert!(find("cyan_rubber").is_some());
        assert!(find("polished-gold").is_some());
        assert!(
            all.iter()
                .all(|p| p.material.shininess >= 0.0 && p.material.shininess <= 128.0)
        );
    }
}
