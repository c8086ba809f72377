//! Randomised input (proptest as a fuzzer that runs in CI): the scene parser and the OBJ
//! loader never panic, and whatever they accept renders without NaN. The number of runs per
//! target is the `cases` below (override with PROPTEST_CASES for longer campaigns).

use lightlab::cpu::{RenderOptions, render};
use lightlab::{mesh, scene};
use proptest::prelude::*;

const SHIPPED: &[&str] = &[
    include_str!("../../assets/scenes/lecture-point-light.toml"),
    include_str!("../../assets/scenes/nate-lightmaterial.toml"),
    include_str!("../../assets/scenes/spotlight-attenuation.toml"),
    include_str!("../../assets/scenes/three-lights.toml"),
    include_str!("../../assets/scenes/gouraud-coarse.toml"),
];

/// Replacement tokens that hit the validation paths.
const TOKENS: &[&str] = &[
    "nan",
    "inf",
    "-inf",
    "1e308",
    "-1e308",
    "0",
    "-0.0",
    "1e-320",
    "180",
    "90.0001",
    "-1",
    "129",
    "[]",
    "[1, 2]",
    "[0.0, 0.0, 0.0]",
    "\"spot\"",
    "\"point\"",
    "\"directional\"",
    "\"opengl\"",
    "\"vertex\"",
    "true",
    "\"\"",
    "{}",
    "[[light]]",
    "[material]",
    "=",
    "\n",
    "\"",
    "'",
    "#",
    "[",
    "]",
    ",",
    "1e30",
    "4294967296",
    "-9223372036854775808",
];

fn mutate(text: &str, ops: &[(usize, usize, u8)]) -> String {
    let mut s: Vec<u8> = text.as_bytes().to_vec();
    for &(pos, kind, byte) in ops {
        if s.is_empty() {
            s.push(byte);
            continue;
        }
        let p = pos % s.len();
        match kind % 4 {
            0 => s[p] = byte,
            1 => {
                s.remove(p);
            }
            2 => {
                let t = TOKENS[byte as usize % TOKENS.len()].as_bytes();
                // Replace the number or word at p with the token.
                let end = (p..s.len())
                    .find(|&i| matches!(s[i], b' ' | b'\n' | b',' | b']'))
                    .unwrap_or(s.len());
                s.splice(p..end, t.iter().copied());
            }
            _ => s.insert(p, byte),
        }
    }
    String::from_utf8_lossy(&s).into_owned()
}

fn check_scene_text(text: &str) {
    match scene::parse(text, "fuzz.toml".as_ref(), None) {
        Ok(s) => {
            // Accepted scenes are valid: they render with finite pixels (tiny image).
            if let Ok(m) = mesh::build(&s.object) {
                let img = render(
                    &s,
                    &m,
                    &RenderOptions {
                        width: 12,
                        height: 9,
                        ..Default::default()
                    },
                );
                assert!(
                    img.color.iter().chain(&img.unclamped).all(|c| c.is_finite()),
                    "NaN pixel for:\n{text}"
                );
            }
        }
        Err(e) => {
            let msg = e.to_string();
            assert!(msg.starts_with("fuzz.toml:"), "error without location: {msg}");
        }
    }
}

proptest! {
    #![proptest_config(crate::proptest_config(3000))]

    #[test]
    fn scene_parser_survives_mutations(which in 0..SHIPPED.len(), ops in prop::collection::vec((any::<usize>(), any::<usize>(), any::<u8>()), 1..12)) {
        check_scene_text(&mutate(SHIPPED[which], &ops));
    }

    #[test]
    fn scene_parser_survives_noise(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        check_scene_text(&String::from_utf8_lossy(&bytes));
    }

    #[test]
    fn obj_loader_survives_token_soup(lines in prop::collection::vec(
        (prop::sample::select(vec!["v", "vn", "vt", "f", "o", "g", "usemtl", "mtllib", "l", "p", "s", "#", ""]),
         prop::collection::vec(prop::sample::select(vec![
             "0", "1", "2", "3", "-1", "-2", "7", "0.5", "-0.5", "1e30", "nan", "inf", "1/1", "1//1", "2/2/2", "-1//-1",
             "3//9", "/", "//", "x", "1e-40", "4294967295", "99999999999"]), 0..6)), 0..40)) {
        let text: String = lines.iter().map(|(k, args)| format!("{k} {}\n", args.join(" "))).collect();
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("fuzz.obj");
        std::fs::write(&p, &text).unwrap();
        match mesh::load_obj(&p) {
            Ok(m) => {
                prop_assert!(!m.indices.is_empty());
                prop_assert!(m.indices.iter().all(|&i| (i as usize) < m.positions.len()));
                prop_assert!(m.positions.iter().chain(&m.normals).all(|v| v.is_finite()));
                prop_assert_eq!(m.positions.len(), m.normals.len());
            }
            Err(e) => prop_assert!(e.to_string().contains("fuzz.obj"), "{}", e),
        }
    }
}
