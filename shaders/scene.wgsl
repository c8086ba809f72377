// lightlab — entry points. Appended to lighting.wgsl at pipeline creation.
//
// Two colour attachments:
//   @location(0) Rgba8Unorm: the displayed pixel, the selected term clamped and encoded
//                (linear or sRGB) and rounded to an exact byte, alpha 1.
//   @location(1) Rgba32Float: the selected term unclamped (linear), alpha 1 where the object
//                covers the pixel (the target is cleared to 0).

struct VertexIn {
    // World space.
    @location(0) position: vec3<f32>,
    // World space, unit length (zero for degenerate geometry).
    @location(1) normal: vec3<f32>,
}

struct FragmentOut {
    @location(0) color: vec4<f32>,
    @location(1) unclamped: vec4<f32>,
}

// ---- Per-pixel (Phong) shading: position and normal interpolated perspective-correctly, the
// normal renormalised (safe_normalize in shade), the model evaluated at the pixel centre.

struct PixelVaryings {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
}

@vertex
fn vs_pixel(v: VertexIn) -> PixelVaryings {
    var out: PixelVaryings;
    out.clip = frame.view_proj * vec4<f32>(v.position, 1.0);
    out.world = v.position;
    out.normal = v.normal;
    return out;
}

@fragment
fn fs_pixel(in: PixelVaryings, @builtin(front_facing) front: bool) -> FragmentOut {
    let c = select_term(shade(in.world, in.normal, !front), term());
    var out: FragmentOut;
    out.color = vec4<f32>(encode_8bit(c, encoding()), 1.0);
    if (UNCLAMPED_OUT) {
        out.unclamped = vec4<f32>(c, 1.0);
    }
    return out;
}

// ---- Per-vertex (Gouraud) shading: the model evaluated at the vertices, clamped, and the
// colours interpolated (the unclamped values alongside, for the over-range view). With
// two-sided lighting the back colour is computed too and the fragment picks by facing.

struct VertexVaryings {
    @builtin(position) clip: vec4<f32>,
    @location(0) front_color: vec3<f32>,
    @location(1) front_unclamped: vec3<f32>,
    @location(2) back_color: vec3<f32>,
    @location(3) back_unclamped: vec3<f32>,
}

// The model at one point for the vertex stage: the selected term, clamped and unclamped, of the
// front and (with two-sided lighting) the back. Per-vertex shading calls it at each vertex,
// flat shading at the triangle's centroid.
struct Lit {
    front_color: vec3<f32>,
    front_unclamped: vec3<f32>,
    back_color: vec3<f32>,
    back_unclamped: vec3<f32>,
}

fn lit_at(p: vec3<f32>, normal: vec3<f32>) -> Lit {
    let which = term();
    let front = select_term(shade(p, normal, false), which);
    var back = front;
    if (two_sided()) {
        back = select_term(shade(p, normal, true), which);
    }
    var out: Lit;
    out.front_color = clamp(front, vec3<f32>(0.0), vec3<f32>(1.0));
    out.back_color = clamp(back, vec3<f32>(0.0), vec3<f32>(1.0));
    out.front_unclamped = vec3<f32>(0.0);
    out.back_unclamped = vec3<f32>(0.0);
    if (UNCLAMPED_OUT) {
        out.front_unclamped = front;
        out.back_unclamped = back;
    }
    return out;
}

// The fragment of a per-vertex or flat triangle: the back colour where two-sided lighting sees
// the back (one-sided, the back colour is the front one and is not read), encoded.
fn lit_fragment(l: Lit, front: bool) -> FragmentOut {
    var c = l.front_color;
    var u = l.front_unclamped;
    if (two_sided() && !front) {
        c = l.back_color;
        u = l.back_unclamped;
    }
    var out: FragmentOut;
    out.color = vec4<f32>(encode_8bit(c, encoding()), 1.0);
    if (UNCLAMPED_OUT) {
        out.unclamped = vec4<f32>(finite3(u), 1.0);
    }
    return out;
}

@vertex
fn vs_vertex(v: VertexIn) -> VertexVaryings {
    let l = lit_at(v.position, v.normal);
    return VertexVaryings(frame.view_proj * vec4<f32>(v.position, 1.0), l.front_color, l.front_unclamped, l.back_color, l.back_unclamped);
}

@fragment
fn fs_vertex(in: VertexVaryings, @builtin(front_facing) front: bool) -> FragmentOut {
    return lit_fragment(Lit(in.front_color, in.front_unclamped, in.back_color, in.back_unclamped), front);
}

// ---- Flat shading: each triangle lit once, at its centroid with its face normal (computed in
// f64 by mesh::face and given to all three corners of the de-indexed triangle), the colour the
// same at every pixel (flat interpolation: no rounding across the triangle).

struct FlatVertexIn {
    // World space: this corner's position.
    @location(0) position: vec3<f32>,
    // World space: the triangle's centroid (the same at its three corners).
    @location(1) centroid: vec3<f32>,
    // World space: the triangle's unit face normal (zero for no area).
    @location(2) normal: vec3<f32>,
}

struct FlatVaryings {
    @builtin(position) clip: vec4<f32>,
    @location(0) @interpolate(flat) front_color: vec3<f32>,
    @location(1) @interpolate(flat) front_unclamped: vec3<f32>,
    @location(2) @interpolate(flat) back_color: vec3<f32>,
    @location(3) @interpolate(flat) back_unclamped: vec3<f32>,
}

@vertex
fn vs_flat(v: FlatVertexIn) -> FlatVaryings {
    let l = lit_at(v.centroid, v.normal);
    return FlatVaryings(frame.view_proj * vec4<f32>(v.position, 1.0), l.front_color, l.front_unclamped, l.back_color, l.back_unclamped);
}

@fragment
fn fs_flat(in: FlatVaryings, @builtin(front_facing) front: bool) -> FragmentOut {
    return lit_fragment(Lit(in.front_color, in.front_unclamped, in.back_color, in.back_unclamped), front);
}
