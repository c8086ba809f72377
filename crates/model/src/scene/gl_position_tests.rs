//! A light's `position` in OpenGL's `GL_POSITION` form `[x, y, z, w]`: w = 0 is a
//! directional light shining from (x, y, z) (so `direction` = −(x, y, z)), w ≠ 0 a
//! positional light at (x, y, z)/w; with no `type`, w decides. Each mistake is located.

use std::path::Path;

use glam::DVec3;

use super::{Problem, Scene, parse};
use crate::shading::LightKind;

fn scene(light: &str) -> Scene {
    parse(&format!("[[light]]\n{light}"), Path::new("t.toml"), None).unwrap_or_else(|e| panic!("{light}: {e}"))
}

fn problems(light: &str) -> Vec<Problem> {
    match parse(&format!("[[light]]\n{light}"), Path::new("t.toml"), None) {
        Ok(_) => panic!("{light}: accepted"),
        Err(e) => e.problems().to_vec(),
    }
}

/// The only problem: on `line` (the light starts on line 1), for `key`, mentioning `words`.
fn one_problem(light: &str, line: usize, key: &str, words: &str) {
    let p = problems(light);
    assert_eq!(p.len(), 1, "{light}: {p:?}");
    assert_eq!((p[0].line, p[0].key.as_str()), (line, key), "{light}: {p:?}");
    assert!(
        p[0].message.contains(words),
        "{light}: {:?} lacks {words:?}",
        p[0].message
    );
}

#[test]
fn w_zero_is_a_directional_light_shining_from_xyz() {
    let gl = scene("position = [1.0, 2.0, 3.0, 0.0]\n");
    assert_eq!(
        gl.lights[0].kind,
        LightKind::Directional {
            direction: DVec3::new(-1.0, -2.0, -3.0)
        }
    );
    let typed = scene("type = \"directional\"\nposition = [1.0, 2.0, 3.0, 0.0]\n");
    let direct = scene("type = \"directional\"\ndirection = [-1.0, -2.0, -3.0]\n");
    assert_eq!(gl, direct);
    assert_eq!(typed, direct);
}

#[test]
fn w_nonzero_is_a_positional_light_at_xyz_over_w() {
    let gl = scene("position = [2.0, 4.0, -6.0, 2.0]\nattenuation = [1.0, 0.5, 0.0]\n");
    assert_eq!(
        gl,
        scene("type = \"point\"\nposition = [1.0, 2.0, -3.0]\nattenuation = [1.0, 0.5, 0.0]\n")
    );
    let spot = scene("type = \"spot\"\nposition = [0.0, 2.0, 0.0, 1.0]\ndirection = [0.0, -1.0, 0.0]\ncutoff = 30.0\n");
    assert!(matches!(spot.lights[0].kind, LightKind::Spot { position, .. } if position == DVec3::new(0.0, 2.0, 0.0)));
}

#[test]
fn mistakes_are_located_and_say_what_is_allowed() {
    one_problem(
        "type = \"directional\"\nposition = [1.0, 2.0, 3.0]\n",
        3,
        "light[0].position",
        "[x, y, z, 0]",
    );
    one_problem(
        "type = \"directional\"\nposition = [1.0, 2.0, 3.0, 1.0]\n",
        3,
        "light[0].position",
        "has no `position`",
    );
    one_problem(
        "type = \"point\"\nposition = [1.0, 2.0, 3.0, 0.0]\n",
        3,
        "light[0].position",
        "w = 0 makes a directional light",
    );
    one_problem(
        "type = \"spot\"\nposition = [1.0, 2.0, 3.0, 0.0]\ndirection = [0.0, -1.0, 0.0]\ncutoff = 20.0\n",
        3,
        "light[0].position",
        "w ≠ 0",
    );
    one_problem(
        "position = [1.0, 2.0, 3.0, 0.0]\ndirection = [0.0, -1.0, 0.0]\n",
        2,
        "light[0].position",
        "not both",
    );
    one_problem(
        "position = [0.0, 0.0, 0.0, 0.0]\n",
        2,
        "light[0].position",
        "zero vector",
    );
    one_problem(
        "position = [1.0, 2.0, 3.0, nan]\n",
        2,
        "light[0].position",
        "not a finite number",
    );
    one_problem(
        "type = \"point\"\nposition = [1.0, 2.0]\n",
        3,
        "light[0].position",
        "has 2 numbers",
    );
    one_problem(
        "position = [1.0, 2.0, 3.0, 4.0, 5.0]\n",
        2,
        "light[0].position",
        "has 5 numbers",
    );
    one_problem(
        "position = [1e300, 0.0, 0.0, 1e-300]\n",
        2,
        "light[0].position",
        "not finite or beyond",
    );
    // Without `type` a three-number position does not say which kind: `type` is asked for.
    one_problem("position = [1.0, 2.0, 3.0]\n", 1, "light[0].type", "[x, y, z, w]");
}
