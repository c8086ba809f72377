//! One source of truth between Rust and WGSL: every code and limit that `shaders/lighting.wgsl`
//! writes out is read back from the shader with naga and compared with the Rust constant it
//! stands for, and the override names of `Specialisation::constants` are exactly the shader's
//! overrides. A WGSL constant no Rust one stands for, or one the shader never uses, fails too.

use lightlab::gpu::uniforms::{ENCODING_SRGB, KIND_DIRECTIONAL, KIND_POINT, KIND_SPOT, MODEL_OPENGL, MODEL_TEXTBOOK};
use lightlab::gpu::{FROM_UNIFORM, LIGHT_COUNT_FROM_UNIFORM, LIGHTING_WGSL, Specialisation, TERM_FROM_UNIFORM};
use lightlab::scene::{MAX_LIGHTS, Scene};
use lightlab::shading::{HALF_VECTOR_MIN, RADIAL_DENOMINATOR_MIN, Term};

/// A scalar value of the shader: a constant's or an override's default.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Value {
    U32(u32),
    I32(i32),
    F32(f32),
    Bool(bool),
}

fn module() -> naga::Module {
    naga::front::wgsl::parse_str(LIGHTING_WGSL).unwrap_or_else(|e| panic!("{}", e.emit_to_string(LIGHTING_WGSL)))
}

fn eval(module: &naga::Module, h: naga::Handle<naga::Expression>) -> Value {
    match &module.global_expressions[h] {
        naga::Expression::Literal(naga::Literal::U32(x)) => Value::U32(*x),
        naga::Expression::Literal(naga::Literal::I32(x)) => Value::I32(*x),
        naga::Expression::Literal(naga::Literal::F32(x)) => Value::F32(*x),
        naga::Expression::Literal(naga::Literal::Bool(x)) => Value::Bool(*x),
        naga::Expression::Constant(c) => eval(module, module.constants[*c].init),
        other => panic!("not a scalar literal: {other:?}"),
    }
}

fn constants(module: &naga::Module) -> Vec<(String, Value)> {
    module
        .constants
        .iter()
        .filter_map(|(_, c)| Some((c.name.clone()?, eval(module, c.init))))
        .collect()
}

#[test]
fn wgsl_constants_equal_their_rust_constants() {
    let module = module();
    let want = [
        ("KIND_DIRECTIONAL", Value::U32(KIND_DIRECTIONAL)),
        ("KIND_POINT", Value::U32(KIND_POINT)),
        ("KIND_SPOT", Value::U32(KIND_SPOT)),
        ("MODEL_TEXTBOOK", Value::U32(MODEL_TEXTBOOK)),
        ("ENCODING_SRGB", Value::U32(ENCODING_SRGB)),
        ("FROM_UNIFORM", Value::U32(FROM_UNIFORM)),
        ("TERM_FROM_UNIFORM", Value::U32(TERM_FROM_UNIFORM)),
        ("LIGHT_COUNT_FROM_UNIFORM", Value::I32(LIGHT_COUNT_FROM_UNIFORM)),
        ("MAX_LIGHTS", Value::U32(MAX_LIGHTS as u32)),
        ("RADIAL_DENOMINATOR_MIN", Value::F32(RADIAL_DENOMINATOR_MIN as f32)),
        ("HALF_VECTOR_MIN", Value::F32(HALF_VECTOR_MIN as f32)),
        ("F32_MAX", Value::F32(f32::MAX)),
    ];
    let have = constants(&module);
    for (name, value) in &have {
        println!("WGSL const {name} = {value:?}");
        let Some((_, w)) = want.iter().find(|(n, _)| n == name) else {
            panic!("WGSL constant {name} has no Rust counterpart checked here (add it, or remove it if unused)");
        };
        assert_eq!(value, w, "WGSL {name}");
    }
    for (name, _) in &want {
        assert!(have.iter().any(|(n, _)| n == name), "WGSL constant {name} is missing");
    }
    // The sentinels cannot be mistaken for a real value.
    assert!(![MODEL_TEXTBOOK, MODEL_OPENGL, 0, 1].contains(&FROM_UNIFORM));
    assert!(Term::ALL.iter().all(|t| t.index() != TERM_FROM_UNIFORM));
    const { assert!(LIGHT_COUNT_FROM_UNIFORM < 0) };
    // Kind codes are distinct (a point light is "neither directional nor spot" in the shader).
    const { assert!(KIND_POINT != KIND_DIRECTIONAL && KIND_POINT != KIND_SPOT && KIND_DIRECTIONAL != KIND_SPOT) };
}

#[test]
fn every_wgsl_constant_is_used() {
    // A name declared once and never written again is dead (the text after its declaration
    // must name it).
    let module = module();
    for (name, _) in constants(&module) {
        let decl = format!("const {name}:");
        let uses = LIGHTING_WGSL
            .match_indices(name.as_str())
            .filter(|(i, _)| !LIGHTING_WGSL[..*i + name.len()].ends_with(&decl[..decl.len() - 1]))
            .filter(|(i, _)| {
                let before = LIGHTING_WGSL[..*i].chars().next_back();
                let after = LIGHTING_WGSL[*i + name.len()..].chars().next();
                let word = |c: Option<char>| c.is_some_and(|c| c.is_alphanumeric() || c == '_');
                !word(before) && !word(after)
            })
            .filter(|(i, _)| {
                // Not inside a comment.
                let line_start = LIGHTING_WGSL[..*i].rfind('\n').map(|p| p + 1).unwrap_or(0);
                !LIGHTING_WGSL[line_start..*i].contains("//")
            })
            .count();
        assert!(uses > 0, "WGSL constant {name} is never used");
    }
}

#[test]
fn override_names_and_defaults_match_the_specialisation() {
    let module = module();
    let overrides: Vec<(String, Value)> = module
        .overrides
        .iter()
        .map(|(_, o)| {
            let name = o.name.clone().expect("named override");
            let init = o.init.unwrap_or_else(|| panic!("override {name} has no default"));
            (name, eval(&module, init))
        })
        .collect();
    let rust = Specialisation::of(&Scene::default(), Term::Full).constants();
    let mut wgsl_names: Vec<&str> = overrides.iter().map(|(n, _)| n.as_str()).collect();
    let mut rust_names: Vec<&str> = rust.iter().map(|(n, _)| *n).collect();
    wgsl_names.sort();
    rust_names.sort();
    assert_eq!(
        wgsl_names, rust_names,
        "override names: WGSL vs Specialisation::constants"
    );
    // The defaults are the all-features pipeline: read the uniforms, compile every path.
    for (name, value) in &overrides {
        let want = match name.as_str() {
            "MODEL" | "TWO_SIDED" | "LOCAL_VIEWER" | "ENCODING" => Value::U32(FROM_UNIFORM),
            "TERM" => Value::U32(TERM_FROM_UNIFORM),
            "LIGHT_COUNT" | "DIRECTIONAL_COUNT" | "POINT_COUNT" | "SPOT_COUNT" => Value::I32(LIGHT_COUNT_FROM_UNIFORM),
            _ => Value::Bool(true),
        };
        assert_eq!(*value, want, "default of override {name}");
    }
}
