// The explorer's window: egui's triangle meshes drawn by lightlab (app::ui_paint), with the
// arithmetic of egui's own shader for a window without dithering and with the GPU's texture
// filtering: the vertex colour (sRGB-encoded, premultiplied alpha) times the texel. No branch
// is taken per pixel: a software rasteriser (llvmpipe) runs both sides of every branch for
// every block of pixels, so each one costs whether it is taken or not.
// Stands alone (not appended to lighting.wgsl).

// True where the window's framebuffer is an sRGB format: the colour is decoded to linear and
// the hardware encodes it again (folded when the pipeline is made).
override SRGB_FRAMEBUFFER: bool = false;

// Mirrors `app::ui_paint::ScreenUniform`.
struct ScreenUniform {
    // The window's size in egui points (the unit of the vertex positions).
    size_in_points: vec2<f32>,
    pad: vec2<f32>,
}

@group(0) @binding(0) var<uniform> screen: ScreenUniform;
@group(1) @binding(0) var mesh_texture: texture_2d<f32>;
@group(1) @binding(1) var mesh_sampler: sampler;

struct UiOut {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
    // sRGB-encoded, premultiplied alpha, 0–1.
    @location(1) colour: vec4<f32>,
}

@vertex
fn vs_ui(@location(0) pos: vec2<f32>, @location(1) uv: vec2<f32>, @location(2) colour: u32) -> UiOut {
    var out: UiOut;
    out.position = vec4<f32>(
        2.0 * pos.x / screen.size_in_points.x - 1.0,
        1.0 - 2.0 * pos.y / screen.size_in_points.y,
        0.0,
        1.0,
    );
    out.uv = uv;
    out.colour = vec4<f32>(
        f32(colour & 255u),
        f32((colour >> 8u) & 255u),
        f32((colour >> 16u) & 255u),
        f32((colour >> 24u) & 255u),
    ) / 255.0;
    return out;
}

fn linear_from_srgb(c: vec3<f32>) -> vec3<f32> {
    let low = c / vec3<f32>(12.92);
    let high = pow((c + vec3<f32>(0.055)) / vec3<f32>(1.055), vec3<f32>(2.4));
    return select(high, low, c < vec3<f32>(0.04045));
}

@fragment
fn fs_ui(in: UiOut) -> @location(0) vec4<f32> {
    let c = in.colour * textureSample(mesh_texture, mesh_sampler, in.uv);
    if (SRGB_FRAMEBUFFER) {
        return vec4<f32>(linear_from_srgb(c.rgb), c.a);
    }
    return c;
}
