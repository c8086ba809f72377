//! The table of fields and the scene loader agree: for every field, values at and beyond the
//! ends of its range (and names, on/off, eyes at the target) are written into a scene file and
//! loaded, and set through `FieldPath::set` on the same scene; each is taken by both or refused
//! by both, with the same message, and a value taken reads back the same from either.

use lightlab::fields::{FieldPath, FieldValue, all};
use lightlab::scene::{self, Allowed, Scene, SceneError};

/// A scene file with one spotlight (so that every light field exists), each key given; `key`
/// (a field path) is written as `value` instead of its line here.
fn scene_text(key: &str, value: &str) -> String {
    let lines: [(&str, &str, &str); 27] = [
        ("", "model", "\"textbook\""),
        ("", "specular_normalisation", "\"none\""),
        ("", "shading", "\"pixel\""),
        ("", "two_sided", "false"),
        ("", "background", "[0.0, 0.0, 0.1]"),
        ("camera", "eye", "[0.0, 0.5, 5.0]"),
        ("camera", "target", "[0.0, 0.0, 0.0]"),
        ("camera", "up", "[0.0, 1.0, 0.0]"),
        ("camera", "fov_y", "40.0"),
        ("camera", "local_viewer", "true"),
        ("ambient", "color", "[0.2, 0.2, 0.2]"),
        ("material", "ambient", "[0.1, 0.1, 0.1]"),
        ("material", "diffuse", "[0.6, 0.3, 0.2]"),
        ("material", "specular", "[0.5, 0.5, 0.5]"),
        ("material", "emission", "[0.0, 0.0, 0.0]"),
        ("material", "shininess", "20.0"),
        ("[light]", "type", "\"spot\""),
        ("[light]", "enabled", "true"),
        ("[light]", "space", "\"world\""),
        ("[light]", "ambient", "[0.0, 0.0, 0.0]"),
        ("[light]", "diffuse", "[1.0, 1.0, 1.0]"),
        ("[light]", "specular", "[1.0, 1.0, 1.0]"),
        ("[light]", "position", "[1.0, 2.0, 3.0]"),
        ("[light]", "direction", "[-0.2, -0.5, -0.8]"),
        ("[light]", "cutoff", "30.0"),
        ("[light]", "exponent", "2.0"),
        ("[light]", "attenuation", "[1.0, 0.1, 0.0]"),
    ];
    let mut text = String::new();
    let mut table = "";
    for (t, k, v) in lines {
        if t != table {
            table = t;
            text.push_str(&format!("\n[{t}]\n"));
        }
        let path = match t {
            "" => k.to_string(),
            "[light]" => format!("light[0].{k}"),
            "ambient" => "ambient.color".to_string(),
            _ => format!("{t}.{k}"),
        };
        let v = if path == key { value } else { v };
        text.push_str(&format!("{k} = {v}\n"));
    }
    text
}

/// A number as TOML writes it.
fn toml_number(x: f64) -> String {
    if x.is_nan() {
        "nan".into()
    } else if x.is_infinite() {
        if x > 0.0 { "inf".into() } else { "-inf".into() }
    } else {
        format!("{x:?}")
    }
}

fn toml_value(v: &FieldValue) -> String {
    match v {
        FieldValue::Number(x) => toml_number(*x),
        FieldValue::Triple(c) => format!("[{}]", c.map(toml_number).join(", ")),
        FieldValue::Other(s) if s == "true" || s == "false" => s.clone(),
        FieldValue::Other(s) => format!("\"{s}\""),
    }
}

/// Values at, inside and beyond the ends of what `field` allows.
fn candidates(field: FieldPath, base: &Scene) -> Vec<FieldValue> {
    use FieldValue::{Number, Other, Triple};
    let allowed = field.allowed();
    let edges = |lo: f64, hi: f64| {
        vec![
            lo,
            hi,
            (lo + hi.min(1e3)) / 2.0,
            lo - 1.0,
            lo - 1e-9 * lo.abs().max(1.0),
            hi + 1.0,
            hi * 10.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ]
    };
    match allowed {
        Allowed::Exponent | Allowed::Cutoff | Allowed::FieldOfView => {
            let (lo, hi) = allowed.range().expect("a range");
            edges(lo, hi).into_iter().map(Number).collect()
        }
        Allowed::Colour { .. } | Allowed::Point | Allowed::Direction | Allowed::Attenuation => {
            let (lo, hi) = allowed.range().expect("a range");
            let mut v: Vec<FieldValue> = Vec::new();
            for (k, x) in edges(lo, hi).into_iter().enumerate() {
                let mut c = [0.25, 0.5, 0.75];
                c[k % 3] = x;
                v.push(Triple(c));
            }
            v.push(Triple([0.0; 3]));
            v.push(Triple([lo, lo, lo]));
            if let FieldPath::Camera(_) = field {
                // The eye at the target, and up along the view.
                v.push(Triple(base.camera.target.to_array()));
                v.push(Triple(base.camera.eye.to_array()));
                v.push(Triple((base.camera.target - base.camera.eye).to_array()));
            }
            v
        }
        Allowed::Choice(names) => names
            .iter()
            .map(|n| Other(n.to_string()))
            .chain([Other("bogus".into()), Other(String::new())])
            .collect(),
        Allowed::OnOff => vec![Other("true".into()), Other("false".into())],
        Allowed::Whole => Vec::new(),
    }
}

/// What the loader says of `text`: the scene, or the messages of its problems.
fn load(text: &str) -> Result<Scene, Vec<(String, String)>> {
    scene::parse(text, std::path::Path::new("field.toml"), None).map_err(|e| match e {
        SceneError::Invalid { problems, .. } => problems.into_iter().map(|p| (p.key, p.message)).collect(),
        other => vec![(String::new(), other.to_string())],
    })
}

#[test]
fn every_field_takes_and_refuses_what_the_loader_takes_and_refuses_with_its_message() {
    let base = load(&scene_text("", "")).unwrap_or_else(|p| panic!("the base scene loads: {p:?}"));
    let mut checked = 0;
    let mut refused = 0;
    for field in all(1) {
        for value in candidates(field, &base) {
            let text = scene_text(&field.to_string(), &toml_value(&value));
            let loaded = load(&text);
            let mut set = base.clone();
            let written = field.set(&mut set, value.clone());
            match (&loaded, &written) {
                (Ok(scene), Ok(())) => {
                    assert_eq!(
                        field.get(scene),
                        Some(value.clone()),
                        "{field} = {value:?}: the loader read"
                    );
                    assert_eq!(field.get(&set), Some(value.clone()), "{field} = {value:?}: set wrote");
                    assert_eq!(*scene, set, "{field} = {value:?}: the scenes differ elsewhere");
                }
                (Err(problems), Err(e)) => {
                    // A camera as a whole is refused under the key its problem is said of.
                    let messages: Vec<&str> = problems
                        .iter()
                        .filter(|(k, _)| *k == field.to_string() || matches!(field, FieldPath::Camera(_)))
                        .map(|(_, m)| m.as_str())
                        .collect();
                    assert_eq!(messages, [e.message.as_str()], "{field} = {value:?}: {problems:?}");
                    assert_eq!(set, base, "{field} = {value:?}: a refused value was written");
                    refused += 1;
                }
                _ => panic!("{field} = {value:?}: the loader says {loaded:?}, set says {written:?}"),
            }
            checked += 1;
        }
    }
    assert!(checked > 200 && refused > 100, "{checked} values, {refused} refused");
}

#[test]
fn the_fields_that_change_only_as_a_whole_are_never_set_alone() {
    let mut s = Scene::default();
    for field in all(1).into_iter().filter(|f| f.allowed() == Allowed::Whole) {
        assert!(!field.can_be_free(), "{field} may be free but cannot be set");
        let v = field.get(&s).expect("the scene has it");
        assert!(field.set(&mut s, v).is_err(), "{field}");
    }
    assert_eq!(s, Scene::default());
}

/// The free fields in words come from the tables `FieldPath::parse` reads (every path in it
/// parses and can be free), and docs/lesson-files.md's `fields` row lists the same paths in the
/// same order.
#[test]
fn the_free_field_list_is_the_parsers_and_the_documents() {
    let text = lightlab::fields::free_fields_text();
    let listed: Vec<&str> = text
        .strip_suffix(" (i from 0)")
        .expect("the list ends with the index's range")
        .split(", ")
        .collect();
    assert_eq!(listed.len(), 26, "{text}");
    for path in &listed {
        let p =
            lightlab::fields::FieldPath::parse(&path.replace("[i]", "[0]")).unwrap_or_else(|e| panic!("{path}: {e}"));
        assert!(p.can_be_free(), "{path} is listed but cannot be free");
    }
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/lesson-files.md")).expect("docs");
    let row = doc
        .lines()
        .find(|l| l.starts_with("| `fields` |"))
        .expect("docs/lesson-files.md has a `fields` row");
    let row = row.split(". `object`").next().expect("the list before the locked ones");
    let documented: Vec<String> = row
        .split('`')
        .skip(3)
        .step_by(2)
        .filter(|t| t.contains('.') || t.chars().all(|c| c.is_ascii_lowercase() || c == '_'))
        .filter(|t| *t != "i")
        .map(|t| {
            if t.starts_with('.') {
                format!("light[i]{t}")
            } else {
                t.to_string()
            }
        })
        .collect();
    assert_eq!(
        documented, listed,
        "docs/lesson-files.md (left) and free_fields_text (right)"
    );
}
