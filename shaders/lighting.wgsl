// lightlab — the illumination model on the GPU (f32), a line-by-line port of
// src/shading/eval.rs and src/shading/maths.rs with the same answer for every degenerate case.
//
// This file is self-contained (it parses and validates on its own); scene.wgsl, which holds the
// entry points, is appended to it at pipeline creation (WGSL has no #include).
//
// Every uniform struct here is mirrored, field for field, by a #[repr(C)] struct in
// src/gpu/uniforms.rs; tests/shader_layout.rs checks that the sizes agree.
//
// Colours are linear RGB. Values the shader needs are precomputed on the CPU in f64 and cast:
// ka·Ia, kd·Ld, ks·Ls, ka·La, the unit L of directional lights, the unit spot axis, 1 − cos of
// the spot cutoff, and the infinite viewer's unit V.

// Codes and limits shared with Rust: each equals the Rust constant named beside it, which
// tests/gpu/shader_constants.rs checks by reading this file with naga.
// gpu::uniforms::KIND_DIRECTIONAL, KIND_POINT, KIND_SPOT (LightUniform::kind).
const KIND_DIRECTIONAL: u32 = 0u;
const KIND_POINT: u32 = 1u;
const KIND_SPOT: u32 = 2u;
// gpu::uniforms::MODEL_TEXTBOOK (FrameUniforms::model and the MODEL override).
const MODEL_TEXTBOOK: u32 = 0u;
// gpu::uniforms::ENCODING_SRGB (FrameUniforms::encoding).
const ENCODING_SRGB: u32 = 1u;
// gpu::pipeline::FROM_UNIFORM: MODEL, TWO_SIDED, LOCAL_VIEWER read the uniform.
const FROM_UNIFORM: u32 = 2u;
// gpu::pipeline::TERM_FROM_UNIFORM: TERM reads frame.term.
const TERM_FROM_UNIFORM: u32 = 5u;
// gpu::pipeline::LIGHT_COUNT_FROM_UNIFORM: LIGHT_COUNT reads frame.light_count.
const LIGHT_COUNT_FROM_UNIFORM: i32 = -1;
// scene::MAX_LIGHTS.
const MAX_LIGHTS: u32 = 64u;
// shading::RADIAL_DENOMINATOR_MIN.
const RADIAL_DENOMINATOR_MIN: f32 = 1e-12;
// shading::HALF_VECTOR_MIN: no half vector (and no specular) where |L + V| is below.
const HALF_VECTOR_MIN: f32 = 1e-6;
const F32_MAX: f32 = 3.40282347e38;

// Mirrors gpu::uniforms::FrameUniforms (160 bytes).
struct FrameUniforms {
    // World → clip space (cpu::scene_frame's view_projection, cast to f32).
    view_proj: mat4x4<f32>,
    // xyz: eye position, world space.
    eye: vec4<f32>,
    // xyz: unit vector from the camera target to the eye (the infinite viewer's V).
    view_dir: vec4<f32>,
    // rgb: ka·Ia (scene ambient times the material's ambient reflectance).
    base_ambient: vec4<f32>,
    // rgb: ke.
    emission: vec4<f32>,
    // ns.
    shininess: f32,
    // Number of entries of `lights.items` in use (the enabled lights, packed).
    light_count: u32,
    // Term::index: 0 full, 1 emission, 2 ambient, 3 diffuse, 4 specular.
    term: u32,
    // 0: round(255·clamp(I)); 1: sRGB transfer function first.
    encoding: u32,
    // 0 textbook, 1 OpenGL.
    model: u32,
    // 1: back faces are lit with −N.
    two_sided: u32,
    // 1: V = normalize(eye − P); 0: V = view_dir.
    local_viewer: u32,
    _pad0: u32,
}

// Mirrors gpu::uniforms::LightUniform (112 bytes).
struct LightUniform {
    // xyz: position (point and spot lights).
    position: vec4<f32>,
    // xyz: directional: unit L (towards the light); spot: unit axis (where it shines).
    direction: vec4<f32>,
    // rgb: ka·La (OpenGL only; zero in the textbook model).
    ambient: vec4<f32>,
    // rgb: kd·Ld (the textbook's kd·Il).
    diffuse: vec4<f32>,
    // rgb: ks·Ls (the textbook's ks·Il).
    specular: vec4<f32>,
    // xyz: radial attenuation coefficients a0, a1, a2.
    attenuation: vec4<f32>,
    // 1 − cos θ of the cutoff (shading::spot_cone; 2 for the textbook's 180°: every direction
    // is inside).
    spot_cutoff_versin: f32,
    // al.
    spot_exponent: f32,
    // KIND_*.
    kind: u32,
    // 0: no cone, factor 1 (OpenGL's cutoff 180, and every non-spot light); 1: cone.
    spot_cone: u32,
}

// Mirrors gpu::uniforms::LightsUniform (64 · 112 bytes).
struct LightsUniform {
    items: array<LightUniform, 64>,
}

@group(0) @binding(0) var<uniform> frame: FrameUniforms;
@group(0) @binding(1) var<uniform> lights: LightsUniform;

// Specialisation (gpu::pipeline::PipelineKey). The defaults are the "all features" pipeline:
// everything is read from the uniforms and every code path is compiled in.
// The names are those of gpu::pipeline::Specialisation::constants.
// MODEL: 0 textbook, 1 OpenGL, FROM_UNIFORM read frame.model.
override MODEL: u32 = FROM_UNIFORM;
// TERM: 0..4 as Term::index, TERM_FROM_UNIFORM read frame.term.
override TERM: u32 = TERM_FROM_UNIFORM;
// LIGHT_COUNT: ≥ 0 a fixed count, negative (LIGHT_COUNT_FROM_UNIFORM) read frame.light_count.
override LIGHT_COUNT: i32 = LIGHT_COUNT_FROM_UNIFORM;
// TWO_SIDED, LOCAL_VIEWER: 0 off, 1 on, FROM_UNIFORM read the uniform.
override TWO_SIDED: u32 = FROM_UNIFORM;
override LOCAL_VIEWER: u32 = FROM_UNIFORM;
// Which code paths exist. False removes the path (the scene has no such light / feature).
override HAS_DIRECTIONAL: bool = true;
override HAS_POINT: bool = true;
override HAS_SPOT: bool = true;
override HAS_ATTENUATION: bool = true;
override HAS_EMISSION: bool = true;
// How many lights of each kind are packed (directional, then point, then spot); −1 (the
// default, LIGHT_COUNT_FROM_UNIFORM): one loop over light_count() lights testing each kind.
override DIRECTIONAL_COUNT: i32 = LIGHT_COUNT_FROM_UNIFORM;
override POINT_COUNT: i32 = LIGHT_COUNT_FROM_UNIFORM;
override SPOT_COUNT: i32 = LIGHT_COUNT_FROM_UNIFORM;
// GUARDS false: the scene cannot reach a huge, non-finite or (but for the normal and the half
// vector) tiny vector, nor an exponent above 1e3 (gpu::pipeline::Specialisation::without_guards),
// so vectors are normalised the plain way and x^e takes ln of the rounded cosine.
override GUARDS: bool = true;
// UNCLAMPED_OUT false: no target takes the unclamped term, so it is neither interpolated nor
// written.
override UNCLAMPED_OUT: bool = true;
// ENCODING: 0 linear, ENCODING_SRGB, FROM_UNIFORM read frame.encoding.
override ENCODING: u32 = FROM_UNIFORM;

fn encoding() -> u32 {
    if (ENCODING == FROM_UNIFORM) {
        return frame.encoding;
    }
    return ENCODING;
}

fn model() -> u32 {
    if (MODEL == FROM_UNIFORM) {
        return frame.model;
    }
    return MODEL;
}

fn term() -> u32 {
    if (TERM == TERM_FROM_UNIFORM) {
        return frame.term;
    }
    return TERM;
}

fn light_count() -> u32 {
    if (LIGHT_COUNT < 0) {
        return min(frame.light_count, MAX_LIGHTS);
    }
    return min(u32(LIGHT_COUNT), MAX_LIGHTS);
}

fn two_sided() -> bool {
    if (TWO_SIDED == FROM_UNIFORM) {
        return frame.two_sided != 0u;
    }
    return TWO_SIDED == 1u;
}

fn local_viewer() -> bool {
    if (LOCAL_VIEWER == FROM_UNIFORM) {
        return frame.local_viewer != 0u;
    }
    return LOCAL_VIEWER == 1u;
}

// The material's values the lighting reads. gpu::pipeline::specialised_source may replace this
// block (to its end marker) with the same values as constants, for a pipeline built for one
// scene's values (gpu::pipeline::Baked): on a SIMD software rasteriser every uniform load in a
// fragment shader is a per-lane gather, a constant costs nothing.
// @material begin
fn shininess() -> f32 {
    return frame.shininess;
}

// c^shininess for 0 < c ≤ 1, as the straight-line path (GUARDS false) takes it.
fn specular_power(c: f32) -> f32 {
    return exp(shininess() * log(c));
}

fn base_ambient() -> vec3<f32> {
    return frame.base_ambient.rgb;
}

fn emission() -> vec3<f32> {
    return frame.emission.rgb;
}
// @material end

// True unless x is ±inf or NaN. Tests the exponent bits, so no compiler assumption about NaN
// (fast-math) can remove it.
fn is_finite_f32(x: f32) -> bool {
    return (bitcast<u32>(x) & 0x7f800000u) != 0x7f800000u;
}

fn all_finite(v: vec3<f32>) -> bool {
    return is_finite_f32(v.x) && is_finite_f32(v.y) && is_finite_f32(v.z);
}

// NaN → 0, +inf → F32_MAX, −inf → 0 (the model's values are ≥ 0): what reaches a pixel is
// always finite.
fn finite_or_max(x: f32) -> f32 {
    if (is_finite_f32(x)) {
        return x;
    }
    if (x > 0.0) {
        return F32_MAX;
    }
    return 0.0;
}

fn finite3(v: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(finite_or_max(v.x), finite_or_max(v.y), finite_or_max(v.z));
}

// shading::safe_normalize: zero for a zero or non-finite vector; divides by the largest
// component magnitude first so that neither the squares overflow nor underflow.
fn safe_normalize(v: vec3<f32>) -> vec3<f32> {
    if (!all_finite(v)) {
        return vec3<f32>(0.0);
    }
    let a = abs(v);
    let m = max(a.x, max(a.y, a.z));
    if (!(m > 0.0)) {
        return vec3<f32>(0.0);
    }
    let s = v / m;
    let len = length(s);
    if (!(len > 0.0)) {
        return vec3<f32>(0.0);
    }
    return s / len;
}

// safe_normalize where the scene cannot reach its guards (GUARDS false): v/|v|, zero below
// |v|² = 1e-36 (a zero normal; no other vector normalised with it can be that short then).
fn unit(v: vec3<f32>) -> vec3<f32> {
    if (GUARDS) {
        return safe_normalize(v);
    }
    let d2 = dot(v, v);
    return select(vec3<f32>(0.0), v * inverseSqrt(d2), d2 > 1e-36);
}

// |v| without overflow (eval.rs's safe_length); a non-finite vector is "infinitely" far.
fn safe_length(v: vec3<f32>) -> f32 {
    if (!all_finite(v)) {
        return F32_MAX;
    }
    let a = abs(v);
    let m = max(a.x, max(a.y, a.z));
    if (!(m > 0.0)) {
        return 0.0;
    }
    return m * length(v / m);
}

// ln(1 + x) for x > −1, accurate to a few f32 ulps also for tiny |x| (where log(1 + x) loses
// every digit): for |x| < 0.25 the series 2·atanh(s) = 2(s + s³/3 + s⁵/5 + …), s = x/(2 + x)
// (|s| ≤ 1/7, so the terms to s¹¹ leave a truncation error below 1e-10 relative); elsewhere
// log(1 + x), where 1 + x is exact or nearly so.
fn log1p_f32(x: f32) -> f32 {
    if (abs(x) < 0.25) {
        let s = x / (2.0 + x);
        let s2 = s * s;
        let series = 1.0 + s2 * (1.0 / 3.0 + s2 * (1.0 / 5.0 + s2 * (1.0 / 7.0 + s2 * (1.0 / 9.0 + s2 * (1.0 / 11.0)))));
        return 2.0 * s * series;
    }
    return log(1.0 + x);
}

// shading::versine: 1 − cos φ of unit vectors a and b, in [0, 2]. |a − b|²/2 where the angle
// is small (a·b > 0.5), which keeps full relative precision where the f32 dot product rounds
// to 1; elsewhere 1 − a·b with a·b clamped to [−1, 1] (exact where a ⊥ b is). A zero vector
// gives 1 (cos φ = 0).
fn versine(a: vec3<f32>, b: vec3<f32>) -> f32 {
    let c = clamp(dot(a, b), -1.0, 1.0);
    if (c > 0.5) {
        let d = a - b;
        return 0.5 * dot(d, d);
    }
    return 1.0 - c;
}

// (1 − x)^e = exp(e·ln_1p(−x)) for a versine 0 ≤ x < 1 (so cos^e φ), through log1p_f32 so that
// exponents up to 1e30 stay accurate; e = 0 gives exactly 1 (0^0 = 1). WGSL's pow is not used:
// it is undefined for x = 0 with e ≤ 0.
fn cos_pow_of_versine(x: f32, e: f32) -> f32 {
    if (e == 0.0) {
        return 1.0;
    }
    if (!GUARDS) {
        // Exponents up to 1e3: ln of the rounded cosine costs under 1e-4 of the result.
        return exp(e * log(1.0 - x));
    }
    return exp(e * log1p_f32(-x));
}

// eval.rs's cos_power: cos^e of the angle between unit vectors a and b, 0 where a·b ≤ 0.
fn cos_power(a: vec3<f32>, b: vec3<f32>, e: f32) -> f32 {
    if (!GUARDS) {
        // Exponents up to 1e3: (a·b)^e through ln of the f32 cosine (its rounding costs under
        // 1e-4 of the result), 0 where a·b ≤ 0, 0^0 = 1 as cos_pow_of_versine.
        let c = min(dot(a, b), 1.0);
        if (!(c > 0.0)) {
            return 0.0;
        }
        if (e == 0.0) {
            return 1.0;
        }
        return exp(e * log(c));
    }
    let x = versine(a, b);
    if (!(x < 1.0)) {
        return 0.0;
    }
    return cos_pow_of_versine(x, e);
}

// shading::radial_attenuation: 1 / max(a0 + d·(a1 + a2·d), 1e-12), Horner form so that a zero
// coefficient times a huge distance is never 0·∞; a non-finite denominator gives 0.
fn radial_attenuation(a: vec3<f32>, d: f32) -> f32 {
    let denom = a.x + d * (a.y + a.z * d);
    if (!is_finite_f32(denom)) {
        return 0.0;
    }
    return 1.0 / max(denom, RADIAL_DENOMINATOR_MIN);
}

// shading::spot_factor with the cone precomputed (shading::spot_cone): no cone → 1 (OpenGL's
// 180); `to_point` (−L, unit) inside the cone (1 − cos φ ≤ 1 − cos θ, the edge is inside) →
// cos^al φ, with cos φ ≤ 0 giving 1 for al = 0 and 0 otherwise; outside → 0.
fn spot_factor(light: LightUniform, to_point: vec3<f32>) -> f32 {
    if (light.spot_cone == 0u) {
        return 1.0;
    }
    let x = versine(to_point, light.direction.xyz);
    if (!(x <= light.spot_cutoff_versin)) {
        return 0.0;
    }
    if (x >= 1.0) {
        return select(0.0, 1.0, light.spot_exponent == 0.0);
    }
    return cos_pow_of_versine(x, light.spot_exponent);
}

// The terms of the model at one point (PointTerms without the per-light detail). Unclamped,
// linear RGB.
struct Terms {
    emission: vec3<f32>,
    ambient: vec3<f32>,
    diffuse: vec3<f32>,
    specular: vec3<f32>,
}

// |L + V| ≥ HALF_VECTOR_MIN (L ≈ −V leaves H undefined); without overflow when guarded.
fn half_vector_long_enough(l_plus_v: vec3<f32>) -> bool {
    if (GUARDS) {
        return safe_length(l_plus_v) >= HALF_VECTOR_MIN;
    }
    return dot(l_plus_v, l_plus_v) >= HALF_VECTOR_MIN * HALF_VECTOR_MIN;
}

// One light's ambient, diffuse and specular terms at `p` (unit normal `n`, view vector `v`),
// added to `t`. `kind` is the light's KIND_*: a constant in the specialised loops, so that the
// other kinds' code folds away.
fn add_light(t: ptr<function, Terms>, light: LightUniform, kind: u32, p: vec3<f32>, n: vec3<f32>, v: vec3<f32>) {
    var l = vec3<f32>(0.0);
    var scale = 1.0;
    var positional = true;
    if (HAS_DIRECTIONAL) {
        if (!(HAS_POINT || HAS_SPOT) || kind == KIND_DIRECTIONAL) {
            positional = false;
            l = light.direction.xyz;
        }
    }
    if ((HAS_POINT || HAS_SPOT) && positional) {
        let to_light = light.position.xyz - p;
        var d: f32;
        if (GUARDS) {
            l = safe_normalize(to_light);
            d = safe_length(to_light);
        } else {
            // The light is never at the point here: |to_light| is well inside f32's range.
            let d2 = dot(to_light, to_light);
            let inv = inverseSqrt(d2);
            l = to_light * inv;
            d = d2 * inv;
        }
        if (HAS_ATTENUATION) {
            scale = radial_attenuation(light.attenuation.xyz, d);
        }
        if (HAS_SPOT) {
            if (!HAS_POINT || kind == KIND_SPOT) {
                scale = scale * spot_factor(light, -l);
            }
        }
    }
    let n_dot_l = dot(n, l);
    if (model() == MODEL_TEXTBOOK) {
        // Phong: R = 2(N·L)N − L, specular (V·R)^ns; only where N·L > 0.
        if (n_dot_l > 0.0 && scale > 0.0) {
            (*t).diffuse = (*t).diffuse + scale * n_dot_l * light.diffuse.rgb;
            let r = 2.0 * n_dot_l * n - l;
            // No view vector (the eye at the point): no specular term.
            if (any(v != vec3<f32>(0.0))) {
                let c = cos_power(v, r, shininess());
                if (c > 0.0) {
                    (*t).specular = (*t).specular + scale * c * light.specular.rgb;
                }
            }
        }
    } else {
        // OpenGL: Blinn's H = normalize(L + V), per-light ambient, specular only where
        // N·L > 0 and |L + V| ≥ HALF_VECTOR_MIN (L ≈ −V leaves H undefined).
        if (scale > 0.0) {
            (*t).ambient = (*t).ambient + scale * light.ambient.rgb;
            if (n_dot_l > 0.0) {
                (*t).diffuse = (*t).diffuse + scale * n_dot_l * light.diffuse.rgb;
                let l_plus_v = l + v;
                if (half_vector_long_enough(l_plus_v)) {
                    // (max(N·H, 0))^s with 0^0 = 1: shininess 0 lights all of N·L > 0.
                    var c = 1.0;
                    if (shininess() != 0.0) {
                        c = cos_power(n, unit(l_plus_v), shininess());
                    }
                    if (c > 0.0) {
                        (*t).specular = (*t).specular + scale * c * light.specular.rgb;
                    }
                }
            }
        }
    }
}

// add_light where GUARDS is false (the scene cannot reach the degenerate cases), the same
// answer written with selects instead of branches: a SIMD software rasteriser (llvmpipe) runs
// straight-line code on all lanes at once, while under a branch it masks the lanes and turns
// each uniform load into a per-lane gather. Every quantity is computed; the select keeps it
// only where add_light would have added it (an unused one may be inf or NaN, never kept).
fn add_light_straight(t: ptr<function, Terms>, light: LightUniform, kind: u32, p: vec3<f32>, n: vec3<f32>, v: vec3<f32>) {
    var l = light.direction.xyz;
    var scale = 1.0;
    if (kind != KIND_DIRECTIONAL) {
        let to_light = light.position.xyz - p;
        let d2 = dot(to_light, to_light);
        let inv = inverseSqrt(d2);
        l = to_light * inv;
        if (HAS_ATTENUATION) {
            // radial_attenuation.
            let d = d2 * inv;
            let a = light.attenuation.xyz;
            let denom = a.x + d * (a.y + a.z * d);
            scale = select(0.0, 1.0 / max(denom, RADIAL_DENOMINATOR_MIN), is_finite_f32(denom));
        }
        if (kind == KIND_SPOT) {
            // spot_factor, with versine(−L, axis) and cos_pow_of_versine inline.
            let to_point = -l;
            let c = dot(to_point, light.direction.xyz);
            let d = to_point - light.direction.xyz;
            let x = select(1.0 - clamp(c, -1.0, 1.0), 0.5 * dot(d, d), c > 0.5);
            let e = light.spot_exponent;
            let zero_exponent = e == 0.0;
            let inside = select(exp(e * log(1.0 - x)), 1.0, zero_exponent);
            var f = select(inside, select(0.0, 1.0, zero_exponent), x >= 1.0);
            f = select(0.0, f, x <= light.spot_cutoff_versin);
            scale = scale * select(f, 1.0, light.spot_cone == 0u);
        }
    }
    let n_dot_l = dot(n, l);
    let e = shininess();
    if (model() == MODEL_TEXTBOOK) {
        // Phong: R = 2(N·L)N − L, (V·R)^ns as cos_power; nothing unless N·L > 0 and scale > 0,
        // no specular without a view vector.
        let on = n_dot_l > 0.0 && scale > 0.0;
        let r = 2.0 * n_dot_l * n - l;
        let c = min(dot(v, r), 1.0);
        let power = select(0.0, select(specular_power(c), 1.0, e == 0.0), c > 0.0);
        (*t).diffuse = (*t).diffuse + select(0.0, scale * n_dot_l, on) * light.diffuse.rgb;
        let spec = on && any(v != vec3<f32>(0.0));
        (*t).specular = (*t).specular + select(0.0, scale * power, spec) * light.specular.rgb;
    } else {
        // OpenGL: per-light ambient where scale > 0; diffuse where N·L > 0 too; Blinn's
        // (N·H)^s where also |L + V| ≥ HALF_VECTOR_MIN, with 0^0 = 1 for s = 0.
        let on = scale > 0.0;
        let lit = on && n_dot_l > 0.0;
        let l_plus_v = l + v;
        let lv2 = dot(l_plus_v, l_plus_v);
        let c = min(dot(n, l_plus_v * inverseSqrt(lv2)), 1.0);
        let power = select(select(0.0, specular_power(c), c > 0.0), 1.0, e == 0.0);
        (*t).ambient = (*t).ambient + select(0.0, scale, on) * light.ambient.rgb;
        (*t).diffuse = (*t).diffuse + select(0.0, scale * n_dot_l, lit) * light.diffuse.rgb;
        let spec = lit && lv2 >= HALF_VECTOR_MIN * HALF_VECTOR_MIN;
        (*t).specular = (*t).specular + select(0.0, scale * power, spec) * light.specular.rgb;
    }
}

// One packed light of a specialised pipeline: the guarded code where the scene can reach the
// guards, else the straight-line one.
fn add_packed(t: ptr<function, Terms>, light: LightUniform, kind: u32, p: vec3<f32>, n: vec3<f32>, v: vec3<f32>) {
    if (GUARDS) {
        add_light(t, light, kind, p, n, v);
    } else {
        add_light_straight(t, light, kind, p, n, v);
    }
}

// The specialised pipeline's lights, packed by kind (gpu::uniforms::LightsUniform), so that
// each loop's kind is a constant and the other kinds' code is not there.
// gpu::pipeline::specialised_source replaces this function (to its end marker) with one call
// per light at a constant index: llvmpipe loads a uniform at a loop-varying index lane by lane.
// @packed lights begin
fn add_packed_lights(t: ptr<function, Terms>, p: vec3<f32>, n: vec3<f32>, v: vec3<f32>) {
    let nd = u32(DIRECTIONAL_COUNT);
    let np = nd + u32(POINT_COUNT);
    let ns = min(np + u32(SPOT_COUNT), MAX_LIGHTS);
    for (var i = 0u; i < nd; i = i + 1u) {
        add_packed(t, lights.items[i], KIND_DIRECTIONAL, p, n, v);
    }
    for (var i = nd; i < np; i = i + 1u) {
        add_packed(t, lights.items[i], KIND_POINT, p, n, v);
    }
    for (var i = np; i < ns; i = i + 1u) {
        add_packed(t, lights.items[i], KIND_SPOT, p, n, v);
    }
}
// @packed lights end

// shading::evaluate_with. `p` and `normal` are world space; `normal` need not be unit length
// (zero gives no diffuse or specular light). `back`: the back of the surface is seen.
fn shade(p: vec3<f32>, normal: vec3<f32>, back: bool) -> Terms {
    var n = unit(normal);
    if (two_sided() && back) {
        n = -n;
    }
    var v: vec3<f32>;
    if (local_viewer()) {
        v = unit(frame.eye.xyz - p);
    } else {
        v = frame.view_dir.xyz;
    }
    var t: Terms;
    t.emission = vec3<f32>(0.0);
    if (HAS_EMISSION) {
        t.emission = emission();
    }
    t.ambient = base_ambient();
    t.diffuse = vec3<f32>(0.0);
    t.specular = vec3<f32>(0.0);

    if (DIRECTIONAL_COUNT == LIGHT_COUNT_FROM_UNIFORM || POINT_COUNT == LIGHT_COUNT_FROM_UNIFORM
        || SPOT_COUNT == LIGHT_COUNT_FROM_UNIFORM) {
        // All features: one loop, each light's kind read from the uniforms.
        let count = light_count();
        for (var i = 0u; i < count; i = i + 1u) {
            let light = lights.items[i];
            add_light(&t, light, light.kind, p, n, v);
        }
    } else {
        add_packed_lights(&t, p, n, v);
    }
    return t;
}

// PointTerms::term: the selected term, unclamped, made finite.
fn select_term(t: Terms, which: u32) -> vec3<f32> {
    var c: vec3<f32>;
    switch which {
        case 1u: {
            c = t.emission;
        }
        case 2u: {
            c = t.ambient;
        }
        case 3u: {
            c = t.diffuse;
        }
        case 4u: {
            c = t.specular;
        }
        default: {
            c = t.emission + t.ambient + t.diffuse + t.specular;
        }
    }
    return finite3(c);
}

// output::srgb_encode for c in [0, 1].
fn srgb_encode(c: vec3<f32>) -> vec3<f32> {
    let hi = 1.055 * pow(max(c, vec3<f32>(0.0031308)), vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(hi, 12.92 * c, c <= vec3<f32>(0.0031308));
}

// output::encode_channel, ending in an exact multiple of 1/255: round(255·enc(clamp(c, 0, 1)))
// with halves rounded up (as f64::round does for these non-negative values; WGSL's round()
// rounds halves to even), so the Rgba8Unorm target stores exactly that byte.
fn encode_8bit(c: vec3<f32>, encoding: u32) -> vec3<f32> {
    var x = clamp(finite3(c), vec3<f32>(0.0), vec3<f32>(1.0));
    if (encoding == ENCODING_SRGB) {
        x = srgb_encode(x);
    }
    return floor(x * 255.0 + vec3<f32>(0.5)) / 255.0;
}
