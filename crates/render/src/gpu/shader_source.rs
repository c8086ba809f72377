//! The WGSL source of a specialised pipeline: `lighting.wgsl` + `scene.wgsl` with the packed
//! lights unrolled, one call per light at a constant index, and, for a pipeline built for one
//! scene's values ([`Baked`]), the lights and the material as WGSL constants, with a whole
//! shininess taken by repeated squaring instead of `exp(e·ln c)` (llvmpipe's exp and log are
//! polynomials of some thirty operations each; 50 is five squarings and two products).
//!
//! Why: a SIMD software rasteriser (Mesa's llvmpipe, behind lavapipe) loads a uniform at a
//! loop-varying index, or any uniform in a fragment shader, lane by lane (a gather with a
//! bounds test per lane). Unrolled, the vertex shader's loads become scalar; baked, the
//! fragment shader has no light or material load at all (`cargo bench --bench gpu_frame`
//! measures the frames). A GPU pays for a baked pipeline with a compile on every value
//! change, so only the headless path bakes (`Renderer::set_bake_values`); the explorer keeps
//! reading uniforms.
//!
//! The blocks replaced are marked in `lighting.wgsl` (`// @<name> begin` … `// @<name> end`),
//! and the file is valid WGSL as it stands: it is what the all-features pipeline runs.

use super::GpuError;
use super::specialisation::Specialisation;
use super::uniforms::{FrameUniforms, LightUniform};

/// `shaders/lighting.wgsl`: uniform structs, overrides and the lighting functions.
pub const LIGHTING_WGSL: &str = include_str!("../../../../shaders/lighting.wgsl");
/// `shaders/scene.wgsl`: the entry points (to be appended to [`LIGHTING_WGSL`]).
pub const SCENE_WGSL: &str = include_str!("../../../../shaders/scene.wgsl");

/// The complete shader module: `lighting.wgsl` followed by `scene.wgsl`.
pub fn shader_source() -> String {
    format!("{LIGHTING_WGSL}\n{SCENE_WGSL}")
}

/// Light and material values to compile into a pipeline as constants: the uniforms' own f32
/// values, so that a baked pipeline draws what the uniform-fed one draws. Its identity is the
/// values' bits; the WGSL text is written only when a pipeline is built (a renderer compares
/// the values every frame).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Baked {
    /// The packed lights' uniforms, as words (`LightUniform` is `Pod`).
    lights: Vec<u32>,
    /// Shininess, `ka·Ia` and `ke` (`FrameUniforms`), as bits.
    material: [u32; 7],
}

/// An f32 as a WGSL literal that denotes exactly it: the f64 of equal value, written with the
/// shortest digits that read back as that f64 (every f32 is an f64, so nothing rounds twice).
fn literal(x: f32) -> String {
    let s = format!("{:?}", x as f64);
    if s.contains(['.', 'e']) { s } else { format!("{s}.0") }
}

fn vec3(v: [f32; 3]) -> String {
    format!("vec3<f32>({}, {}, {})", literal(v[0]), literal(v[1]), literal(v[2]))
}

fn vec4(v: &[f32; 4]) -> String {
    format!(
        "vec4<f32>({}, {}, {}, {})",
        literal(v[0]),
        literal(v[1]),
        literal(v[2]),
        literal(v[3])
    )
}

impl Baked {
    /// The constants for `lights` (the packed, enabled lights of `LightsUniform::from_scene`)
    /// and the material values of `frame`; `None` when a value is not finite (the uniform-fed
    /// pipeline then draws, with its guards).
    pub fn new(lights: &[LightUniform], frame: &FrameUniforms) -> Option<Self> {
        let finite = |v: &[f32]| v.iter().all(|x| x.is_finite());
        let all_finite = lights.iter().all(|l| {
            finite(&l.position)
                && finite(&l.direction)
                && finite(&l.ambient)
                && finite(&l.diffuse)
                && finite(&l.specular)
                && finite(&l.attenuation)
                && finite(&[l.spot_cutoff_versin, l.spot_exponent])
        }) && finite(&frame.base_ambient)
            && finite(&frame.emission)
            && frame.shininess.is_finite();
        if !all_finite {
            return None;
        }
        let rgb = |v: &[f32; 4]| [v[0], v[1], v[2]].map(f32::to_bits);
        let [a, e] = [rgb(&frame.base_ambient), rgb(&frame.emission)];
        Some(Baked {
            lights: bytemuck::cast_slice(lights).to_vec(),
            material: [frame.shininess.to_bits(), a[0], a[1], a[2], e[0], e[1], e[2]],
        })
    }

    /// `const BAKED_LIGHTS`: the lights as a WGSL constant array (nothing without lights).
    fn lights_wgsl(&self) -> String {
        let lights: &[LightUniform] = bytemuck::cast_slice(&self.lights);
        if lights.is_empty() {
            return String::new();
        }
        let items: Vec<String> = lights
            .iter()
            .map(|l| {
                format!(
                    "    LightUniform({}, {}, {}, {}, {}, {}, {}, {}, {}u, {}u)",
                    vec4(&l.position),
                    vec4(&l.direction),
                    vec4(&l.ambient),
                    vec4(&l.diffuse),
                    vec4(&l.specular),
                    vec4(&l.attenuation),
                    literal(l.spot_cutoff_versin),
                    literal(l.spot_exponent),
                    l.kind,
                    l.spot_cone
                )
            })
            .collect();
        format!(
            "const BAKED_LIGHTS = array<LightUniform, {}>(\n{}\n);\n",
            items.len(),
            items.join(",\n")
        )
    }

    /// The material block's functions returning the values as constants.
    fn material_wgsl(&self) -> String {
        let m = self.material.map(f32::from_bits);
        format!(
            "fn shininess() -> f32 {{\n    return {};\n}}\n\n{}\nfn base_ambient() -> vec3<f32> {{\n    return {};\n}}\n\n\
             fn emission() -> vec3<f32> {{\n    return {};\n}}\n",
            literal(m[0]),
            specular_power_wgsl(m[0]),
            vec3([m[1], m[2], m[3]]),
            vec3([m[4], m[5], m[6]])
        )
    }
}

/// The largest shininess whose power a baked pipeline takes by repeated squaring.
pub const SQUARED_POWER_MAX: u32 = 1024;

/// `fn specular_power(c)` for a baked shininess `e`: for a whole `e` in 1..=[`SQUARED_POWER_MAX`]
/// the product of c's repeated squares (at most 10 squarings and 10 products, each rounding at
/// 6e-8 relative, so within e·6e-8 of c^e), else `exp(e·ln c)` as the uniform-fed pipeline.
fn specular_power_wgsl(e: f32) -> String {
    let whole = e >= 1.0 && e <= SQUARED_POWER_MAX as f32 && e.fract() == 0.0;
    if !whole {
        return "fn specular_power(c: f32) -> f32 {\n    return exp(shininess() * log(c));\n}\n".to_string();
    }
    let n = e as u32;
    let mut body = String::from("    let c1 = c;\n");
    let mut factors = Vec::new();
    let mut bit = 1u32;
    while bit <= n {
        if bit > 1 {
            body.push_str(&format!("    let c{bit} = c{h} * c{h};\n", h = bit / 2));
        }
        if n & bit != 0 {
            factors.push(format!("c{bit}"));
        }
        bit <<= 1;
    }
    format!(
        "fn specular_power(c: f32) -> f32 {{\n{body}    return {};\n}}\n",
        factors.join(" * ")
    )
}

/// `source` with the lines from `// @<name> begin` to `// @<name> end` (both kept) replaced by
/// `with`.
fn replace_block(source: &str, name: &str, with: &str) -> Result<String, GpuError> {
    let begin = format!("// @{name} begin\n");
    let end = format!("// @{name} end\n");
    let missing = || GpuError::Pipeline(format!("lighting.wgsl lacks its `// @{name} begin/end` markers"));
    let a = source.find(&begin).ok_or_else(missing)? + begin.len();
    let b = a + source[a..].find(&end).ok_or_else(missing)?;
    Ok(format!("{}{with}{}", &source[..a], &source[b..]))
}

/// The whole shader module of the specialised pipeline `spec`, baked with `baked` when given.
pub fn specialised_source(spec: &Specialisation, baked: Option<&Baked>) -> Result<String, GpuError> {
    let from = if baked.is_some() {
        "BAKED_LIGHTS"
    } else {
        "lights.items"
    };
    let mut calls = String::new();
    let kinds = [
        (spec.directional, "KIND_DIRECTIONAL"),
        (spec.point, "KIND_POINT"),
        (spec.spot, "KIND_SPOT"),
    ];
    let mut index = 0;
    for (count, kind) in kinds {
        for _ in 0..count {
            calls.push_str(&format!("    add_packed(t, {from}[{index}], {kind}, p, n, v);\n"));
            index += 1;
        }
    }
    let function = format!(
        "fn add_packed_lights(t: ptr<function, Terms>, p: vec3<f32>, n: vec3<f32>, v: vec3<f32>) {{\n{calls}}}\n"
    );
    let mut source = replace_block(LIGHTING_WGSL, "packed lights", &function)?;
    if let Some(b) = baked {
        source = replace_block(&source, "material", &b.material_wgsl())?;
        source.push('\n');
        source.push_str(&b.lights_wgsl());
    }
    Ok(format!("{source}\n{SCENE_WGSL}"))
}

#[cfg(test)]
mod tests {
    use super::{SQUARED_POWER_MAX, literal, specular_power_wgsl};

    /// Runs the straight-line `let cK = cH * cH;` … `return cA * cB;` body that
    /// `specular_power_wgsl` writes, in f32 as the shader does. `None` for the exp/log form.
    fn run_chain(text: &str, c: f32) -> Option<f32> {
        if text.contains("exp(") {
            return None;
        }
        let mut vars = std::collections::HashMap::new();
        for line in text.lines().map(str::trim) {
            if let Some(rest) = line.strip_prefix("let ") {
                let (name, expr) = rest.trim_end_matches(';').split_once(" = ").expect("let x = e");
                let value = expr
                    .split(" * ")
                    .map(|f| if f == "c" { c } else { vars[f] })
                    .product::<f32>();
                vars.insert(name.to_string(), value);
            } else if let Some(expr) = line.strip_prefix("return ") {
                return Some(expr.trim_end_matches(';').split(" * ").map(|f| vars[f]).product());
            }
        }
        panic!("no return in {text}")
    }

    /// Every whole exponent 1..=1024 is taken by squaring, within e·1.2e-7 relative of c^e
    /// (c^e computed in f64 from the same f32 c; two roundings of 6e-8 per step, at most 20
    /// steps each doubling what came before), with at most 10 squarings and 10 products;
    /// 0, fractions, 1025 and above keep exp(e·ln c).
    #[test]
    fn whole_exponents_are_taken_by_repeated_squaring() {
        for n in 1..=SQUARED_POWER_MAX {
            let text = specular_power_wgsl(n as f32);
            assert!(text.matches('*').count() <= 20, "{n}: {text}");
            for c in [1.0f32, 0.999_9, 0.99, 0.9, 0.7, 0.5, 0.1] {
                let got = run_chain(&text, c).unwrap_or_else(|| panic!("{n} not squared: {text}"));
                let want = (c as f64).powi(n as i32);
                let err = (got as f64 - want).abs();
                assert!(
                    err <= n as f64 * 1.2e-7 * want || want < 1e-30,
                    "{c}^{n}: {got} against {want}"
                );
            }
        }
        assert_eq!(run_chain(&specular_power_wgsl(50.0), 0.5), Some(0.5f32.powi(50)));
        assert!(specular_power_wgsl(50.0).contains("return c2 * c16 * c32;"));
        for e in [0.0, 0.5, 49.5, 1025.0, 4096.0, 1e30] {
            assert_eq!(run_chain(&specular_power_wgsl(e), 0.5), None, "{e}");
        }
    }

    /// Every f32 written as a literal reads back (as WGSL does: an abstract float, f64, then
    /// converted to f32) as the same bits: checked on a spread of bit patterns covering
    /// subnormals, both signs, every exponent and the largest finite values.
    #[test]
    fn literals_denote_exactly_their_f32() {
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut checked = 0;
        for i in 0..200_000u32 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let bits = if i < 1000 { i } else { state as u32 };
            let x = f32::from_bits(bits);
            if !x.is_finite() {
                continue;
            }
            let text = literal(x);
            let back = text.parse::<f64>().unwrap_or_else(|e| panic!("{text}: {e}")) as f32;
            assert_eq!(back.to_bits(), x.to_bits(), "{x:e} written as {text}");
            assert!(text.contains(['.', 'e']), "{text} would be an integer literal");
            checked += 1;
        }
        for x in [0.0f32, -0.0, 1.0, 0.1, f32::MAX, f32::MIN_POSITIVE, 1e-45, 3.4e38] {
            assert_eq!(
                (literal(x).parse::<f64>().expect("number") as f32).to_bits(),
                x.to_bits()
            );
        }
        assert!(checked > 190_000);
    }
}
