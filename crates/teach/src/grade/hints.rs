//! Direction-only hints: for each free field the student has not got right, which way it is
//! off, in the words of what the image shows ("the highlight is too wide"), never the value.

use lightlab_model::fields::{FieldPath, FieldValue, LightField, MaterialField};
use lightlab_model::scene::Scene;

/// A number counts as right when within this share of its target (or of 1, for targets
/// smaller than 1): hints stay quiet about it.
const TOLERANCE: f64 = 0.01;
/// The same for exponents (ns, al), whose effect is relative: 3 % of the target.
const EXPONENT_TOLERANCE: f64 = 0.03;

/// Which way a number is off.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Off {
    High,
    Low,
}

fn off(value: f64, target: f64, tolerance: f64) -> Option<Off> {
    let band = tolerance * target.abs().max(1.0);
    if value > target + band {
        Some(Off::High)
    } else if value < target - band {
        Some(Off::Low)
    } else {
        None
    }
}

fn off_relative(value: f64, target: f64) -> Option<Off> {
    let band = EXPONENT_TOLERANCE * target.abs().max(0.5);
    off(value, target, 0.0).filter(|_| (value - target).abs() > band)
}

/// One line per free field of `fields` in which `submitted` is off from `target`, saying
/// which way only (empty when every free field is close to the target's).
pub fn hints(target: &Scene, submitted: &Scene, fields: &[FieldPath]) -> Vec<String> {
    let mut out = Vec::new();
    for &f in fields {
        let (Some(t), Some(s)) = (f.get(target), f.get(submitted)) else {
            continue;
        };
        match (t, s) {
            (FieldValue::Number(t), FieldValue::Number(s)) => {
                if let Some(o) = number_off(f, s, t) {
                    out.push(number_hint(f, o));
                }
            }
            (FieldValue::Triple(t), FieldValue::Triple(s)) => {
                let offs: Vec<Option<Off>> = (0..3).map(|k| off(s[k], t[k], TOLERANCE)).collect();
                if offs.iter().any(Option::is_some) {
                    out.push(triple_hint(f, &offs));
                }
            }
            (t, s) if t != s => out.push(format!("{} is not as in the target", f.label())),
            _ => {}
        }
    }
    out
}

fn number_off(f: FieldPath, s: f64, t: f64) -> Option<Off> {
    match f {
        FieldPath::Material(MaterialField::Shininess) | FieldPath::Light(_, LightField::Exponent) => off_relative(s, t),
        _ => off(s, t, TOLERANCE),
    }
}

fn number_hint(f: FieldPath, o: Off) -> String {
    let raise_lower = |name: &str| match o {
        Off::High => format!("lower {name}"),
        Off::Low => format!("raise {name}"),
    };
    match f {
        FieldPath::Material(MaterialField::Shininess) => match o {
            Off::Low => "The highlight is too wide and soft: raise ns".into(),
            Off::High => "The highlight is too small and sharp: lower ns".into(),
        },
        FieldPath::Light(i, LightField::Cutoff) => match o {
            Off::Low => format!("The cone of light is too narrow: raise the cutoff of L{i}"),
            Off::High => format!("The cone of light is too wide: lower the cutoff of L{i}"),
        },
        FieldPath::Light(i, LightField::Exponent) => match o {
            Off::Low => format!("The pool of light is too even across the cone: raise al of L{i}"),
            Off::High => format!("The light gathers too tightly round the cone's axis: lower al of L{i}"),
        },
        FieldPath::Camera(_) => format!("{} is off: {}", f, raise_lower("it")),
        _ => format!(
            "{} is too {}: {}",
            f.label(),
            if o == Off::High { "high" } else { "low" },
            raise_lower("it")
        ),
    }
}

fn triple_hint(f: FieldPath, offs: &[Option<Off>]) -> String {
    let all = |o: Off| offs.iter().all(|x| x.is_none() || *x == Some(o));
    match f {
        FieldPath::Light(i, LightField::Position) => {
            let axes = [
                ("far right", "far left"),
                ("high", "low"),
                ("far towards +z", "far towards -z"),
            ];
            let words: Vec<String> = offs
                .iter()
                .zip(axes)
                .zip(["x", "y", "z"])
                .filter_map(|((o, (hi, lo)), axis)| {
                    o.map(|o| match o {
                        Off::High => format!("too {hi} (lower its {axis})"),
                        Off::Low => format!("too {lo} (raise its {axis})"),
                    })
                })
                .collect();
            format!("Light L{i} is {}", words.join(", "))
        }
        FieldPath::Light(i, LightField::Attenuation) => {
            let names = ["a0 (constant)", "a1 (linear)", "a2 (quadratic)"];
            let words: Vec<String> = offs
                .iter()
                .zip(names)
                .filter_map(|(o, n)| {
                    o.map(|o| match o {
                        Off::High => format!("{n} is too high"),
                        Off::Low => format!("{n} is too low"),
                    })
                })
                .collect();
            let feel = if all(Off::High) {
                ": the light fades too much"
            } else if all(Off::Low) {
                ": the light fades too little"
            } else {
                ""
            };
            format!("L{i}'s attenuation{feel}: {}", words.join(", "))
        }
        FieldPath::Light(_, LightField::Direction) => {
            let words = axis_words(offs, ["x", "y", "z"]);
            format!("{} points the wrong way: {}", f.label(), words.join(", "))
        }
        _ => {
            // A colour: what it shows, then per channel.
            let what = match f {
                FieldPath::Material(MaterialField::Diffuse) => "The lit side",
                FieldPath::Material(MaterialField::Specular) => "The highlight",
                FieldPath::Material(MaterialField::Ambient) | FieldPath::Ambient => "The unlit side",
                FieldPath::Material(MaterialField::Emission) => "The whole object",
                FieldPath::Background => "The background",
                _ => "The image",
            };
            let label = f.label();
            if all(Off::High) {
                format!("{what} is too bright{}: lower {label}", channels(offs))
            } else if all(Off::Low) {
                format!("{what} is too dark{}: raise {label}", channels(offs))
            } else {
                let words = axis_words(offs, ["red", "green", "blue"]);
                format!("{what} has the wrong colour: {label} has {}", words.join(", "))
            }
        }
    }
}

/// " in red and blue" when only some channels are off, "" when all three are.
fn channels(offs: &[Option<Off>]) -> String {
    let names = ["red", "green", "blue"];
    let which: Vec<&str> = offs.iter().zip(names).filter_map(|(o, n)| o.map(|_| n)).collect();
    if which.len() == 3 {
        String::new()
    } else {
        format!(" in {}", which.join(" and "))
    }
}

fn axis_words(offs: &[Option<Off>], names: [&str; 3]) -> Vec<String> {
    offs.iter()
        .zip(names)
        .filter_map(|(o, n)| {
            o.map(|o| match o {
                Off::High => format!("too much {n}"),
                Off::Low => format!("too little {n}"),
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;
    use lightlab_model::fields::LightField;

    fn ns() -> FieldPath {
        FieldPath::Material(MaterialField::Shininess)
    }

    #[test]
    fn a_low_ns_gives_a_too_wide_highlight_and_no_value() {
        let mut target = Scene::default();
        target.material.shininess = 40.0;
        let mut s = target.clone();
        s.material.shininess = 5.0;
        let h = hints(&target, &s, &[ns()]);
        assert_eq!(h, vec!["The highlight is too wide and soft: raise ns".to_string()]);
        assert!(!h[0].contains("40"), "a hint must not give the answer: {h:?}");
        s.material.shininess = 90.0;
        assert_eq!(
            hints(&target, &s, &[ns()]),
            vec!["The highlight is too small and sharp: lower ns"]
        );
        // Within 3 % of 40 (±1.2): no hint.
        s.material.shininess = 41.0;
        assert!(hints(&target, &s, &[ns()]).is_empty());
    }

    #[test]
    fn colour_hints_name_the_channels_and_the_way() {
        let kd = FieldPath::Material(MaterialField::Diffuse);
        let mut target = Scene::default();
        target.material.diffuse = DVec3::new(0.7, 0.3, 0.2);
        let mut s = target.clone();
        s.material.diffuse = DVec3::new(0.9, 0.3, 0.5);
        assert_eq!(
            hints(&target, &s, &[kd]),
            vec!["The lit side is too bright in red and blue: lower kd"]
        );
        s.material.diffuse = DVec3::new(0.5, 0.5, 0.5);
        assert_eq!(
            hints(&target, &s, &[kd]),
            vec!["The lit side has the wrong colour: kd has too little red, too much green, too much blue"]
        );
    }

    #[test]
    fn position_hints_give_each_axis_its_way() {
        let p = FieldPath::Light(0, LightField::Position);
        let target = Scene::default(); // light at (-2, 2, 2)
        let mut s = target.clone();
        if let lightlab_model::shading::LightKind::Point { position, .. } = &mut s.lights[0].kind {
            *position = DVec3::new(1.0, 2.0, 0.0);
        }
        assert_eq!(
            hints(&target, &s, &[p]),
            vec!["Light L0 is too far right (lower its x), too far towards -z (raise its z)"]
        );
    }
}
