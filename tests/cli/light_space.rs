//! `[[light]] space = "eye"`: `lightlab eval` with eye-fixed lights gives what the same lights
//! placed in the world by hand give (every term to 1e-12 relative), for every kind of light in
//! both models.

use std::path::Path;
use std::process::Command;

use glam::DVec3;
use serde_json::Value;

const EYE: DVec3 = DVec3::new(1.5, 2.0, 3.0);
const TARGET: DVec3 = DVec3::new(0.2, -0.1, 0.3);

/// The camera's basis, computed here from gluLookAt's definition (not through lightlab):
/// x right, y up, z from the target to the eye.
fn basis() -> (DVec3, DVec3, DVec3) {
    let back = (EYE - TARGET).normalize();
    let right = DVec3::Y.cross(back).normalize();
    let up = back.cross(right);
    (right, up, back)
}

fn to_world_point(p: DVec3) -> DVec3 {
    let (x, y, z) = basis();
    EYE + x * p.x + y * p.y + z * p.z
}

fn to_world_vector(d: DVec3) -> DVec3 {
    let (x, y, z) = basis();
    x * d.x + y * d.y + z * d.z
}

fn v(d: DVec3) -> String {
    format!("[{:?}, {:?}, {:?}]", d.x, d.y, d.z)
}

/// A scene of three lights, each given in eye coordinates (`eye` = true) or turned into world
/// coordinates by hand.
fn scene(model: &str, eye: bool) -> String {
    let (dir, point, spot, spot_dir) = (
        DVec3::new(0.3, -0.5, -1.0),
        DVec3::new(0.5, 0.8, -0.2),
        DVec3::new(-0.4, 0.3, 0.5),
        DVec3::new(0.1, -0.2, -1.0),
    );
    let (space, dir, point, spot, spot_dir) = if eye {
        ("eye", dir, point, spot, spot_dir)
    } else {
        (
            "world",
            to_world_vector(dir),
            to_world_point(point),
            to_world_point(spot),
            to_world_vector(spot_dir),
        )
    };
    format!(
        "model = \"{model}\"\n[camera]\neye = {}\ntarget = {}\nup = [0.0, 1.0, 0.0]\nlocal_viewer = true\n\
         [material]\nambient = [0.1, 0.2, 0.3]\ndiffuse = [0.6, 0.5, 0.4]\nspecular = [0.7, 0.7, 0.7]\nshininess = 20.0\n\
         [[light]]\ntype = \"directional\"\nspace = \"{space}\"\ndirection = {}\nambient = [0.1, 0.1, 0.1]\n\
         [[light]]\ntype = \"point\"\nspace = \"{space}\"\nposition = {}\nattenuation = [1.0, 0.2, 0.05]\ncolor = [0.9, 0.8, 0.7]\n\
         [[light]]\ntype = \"spot\"\nspace = \"{space}\"\nposition = {}\ndirection = {}\ncutoff = 60.0\nexponent = 8.0\n",
        v(EYE),
        v(TARGET),
        v(dir),
        v(point),
        v(spot),
        v(spot_dir),
    )
}

fn eval(dir: &Path, name: &str, text: &str) -> Value {
    let scene = dir.join(name);
    std::fs::write(&scene, text).unwrap();
    let pts = dir.join("points.json");
    // Points on the unit sphere (normal = position) on the side the lights reach.
    let points: Vec<String> = [[0.3, 0.5, 0.81], [0.6, 0.7, 0.39], [-0.2, 0.9, 0.39], [0.1, 0.2, 0.97]]
        .iter()
        .map(|p| {
            let n = DVec3::from_array(*p).normalize();
            format!("{{\"position\":{},\"normal\":{}}}", v(n), v(n))
        })
        .collect();
    std::fs::write(&pts, format!("[{}]", points.join(","))).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_lightlab"))
        .args(["eval", scene.to_str().unwrap(), pts.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

/// Every number of `a` equals the one at the same place in `b` to `tol` relative; returns how
/// many numbers were compared.
fn same(a: &Value, b: &Value, tol: f64, at: &str) -> usize {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert!((x - y).abs() <= tol * x.abs().max(y.abs()), "{at}: {x} vs {y}");
            1
        }
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{at}");
            x.iter()
                .zip(y)
                .enumerate()
                .map(|(i, (p, q))| same(p, q, tol, &format!("{at}[{i}]")))
                .sum()
        }
        (Value::Object(x), Value::Object(y)) => {
            assert_eq!(x.keys().collect::<Vec<_>>(), y.keys().collect::<Vec<_>>(), "{at}");
            x.iter().map(|(k, p)| same(p, &y[k], tol, &format!("{at}.{k}"))).sum()
        }
        _ => {
            assert_eq!(a, b, "{at}");
            0
        }
    }
}

#[test]
fn eye_fixed_lights_evaluate_as_the_same_lights_placed_in_the_world() {
    let dir = tempfile::tempdir().unwrap();
    for model in ["textbook", "opengl"] {
        let eye = eval(dir.path(), "eye.toml", &scene(model, true));
        let world = eval(dir.path(), "world.toml", &scene(model, false));
        let lights = eye["samples"][0]["terms"]["lights"].as_array().unwrap();
        assert_eq!(lights.len(), 3, "{model}: every light reaches the first point");
        assert!(
            lights.iter().all(|l| l["diffuse"][0].as_f64().unwrap() > 0.0),
            "{model}: {lights:?}"
        );
        let n = same(&eye, &world, 1e-12, model);
        assert!(n > 100, "{model}: only {n} numbers compared");
        // The same numbers read as world coordinates are another scene.
        let as_world = eval(
            dir.path(),
            "as-world.toml",
            &scene(model, true).replace("\"eye\"", "\"world\""),
        );
        assert_ne!(as_world["samples"][0]["color"], eye["samples"][0]["color"], "{model}");
    }
}

#[test]
fn code_prints_eye_fixed_lights_before_look_at_and_world_fixed_ones_after() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("two.toml");
    std::fs::write(
        &scene,
        "[[light]]\ntype = \"point\"\nposition = [1.0, 2.0, 3.0]\n\
         [[light]]\ntype = \"spot\"\nspace = \"eye\"\nposition = [0.0, 0.0, 0.0]\ndirection = [0.0, 0.0, -1.0]\ncutoff = 20.0\n",
    )
    .unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_lightlab"))
        .args(["code", scene.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let c = String::from_utf8(o.stdout).unwrap();
    let at = |needle: &str| c.find(needle).unwrap_or_else(|| panic!("no {needle} in\n{c}"));
    let identity = at("glMatrixMode(GL_MODELVIEW);\n    glLoadIdentity();");
    let (eye_pos, eye_dir) = (
        at("glLightfv(GL_LIGHT1, GL_POSITION"),
        at("glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION"),
    );
    let look = at("gluLookAt(");
    let world = at("glLightfv(GL_LIGHT0, GL_POSITION");
    assert!(
        identity < eye_pos && eye_pos < eye_dir && eye_dir < look && look < world,
        "{c}"
    );
    assert!(c.contains("GLfloat light0_pos[] = { 1.00, 2.00, 3.00, 1.00 };"), "{c}");
    assert!(
        c.contains("void lightlab_setup(GLdouble aspect, GLdouble zNear, GLdouble zFar)\n{"),
        "{c}"
    );
    assert!(c.trim_end().ends_with('}'), "{c}");
}
