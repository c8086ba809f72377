// Test-only entry point over lighting.wgsl's own functions (appended to it, as scene.wgsl is).
// tests/gpu/shader_functions.rs fills `cases`, runs cs_functions on the adapter and compares
// what comes back with f64.

struct Case {
    // xyz: the first unit vector (cos_power's a; the spot's ray from the light to the point);
    // w: the exponent.
    a: vec4<f32>,
    // xyz: the second unit vector (cos_power's b; the spot axis); w: 1 − cos θ of the cutoff.
    b: vec4<f32>,
}

@group(0) @binding(2) var<storage, read> cases: array<Case>;
// x: cos_power(a, b, e); y: spot_factor of a spot along b at a; z: versine(a, b); w: the naive
// form pow(a·b, e) where a·b > 0, else 0, for comparison.
@group(0) @binding(3) var<storage, read_write> results: array<vec4<f32>>;

@compute @workgroup_size(64)
fn cs_functions(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if (i >= arrayLength(&cases)) {
        return;
    }
    let c = cases[i];
    var light: LightUniform;
    light.kind = KIND_SPOT;
    light.direction = vec4<f32>(c.b.xyz, 0.0);
    light.spot_cone = 1u;
    light.spot_cutoff_versin = c.b.w;
    light.spot_exponent = c.a.w;
    let d = dot(c.a.xyz, c.b.xyz);
    var naive = 0.0;
    if (d > 0.0) {
        naive = pow(d, c.a.w);
    }
    results[i] = vec4<f32>(cos_power(c.a.xyz, c.b.xyz, c.a.w), spot_factor(light, c.a.xyz), versine(c.a.xyz, c.b.xyz), naive);
}
