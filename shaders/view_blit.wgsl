// The screen view's image drawn into egui's render pass (app::view_blit): a triangle covering
// the viewport egui sets to the view's rect, each pixel reading the renderer's colour target.
// Stands alone (not appended to lighting.wgsl).

// True where the window's framebuffer is an sRGB format: the target's bytes are display
// values (what egui's own shader would show), so they are decoded and the hardware encodes
// them again.
override SRGB_FRAMEBUFFER: bool = false;

@group(0) @binding(0) var view_image: texture_2d<f32>;
@group(0) @binding(1) var view_sampler: sampler;

struct BlitOut {
    @builtin(position) position: vec4<f32>,
    // (0, 0) at the viewport's top left, (1, 1) at its bottom right.
    @location(0) uv: vec2<f32>,
}

@vertex
fn vs_blit(@builtin(vertex_index) i: u32) -> BlitOut {
    // (−1, −1), (3, −1), (−1, 3): one triangle over the whole viewport.
    let xy = vec2<f32>(f32(i == 1u) * 4.0 - 1.0, f32(i == 2u) * 4.0 - 1.0);
    var out: BlitOut;
    out.position = vec4<f32>(xy, 0.0, 1.0);
    out.uv = vec2<f32>(xy.x * 0.5 + 0.5, 0.5 - xy.y * 0.5);
    return out;
}

fn shown(c: vec4<f32>) -> vec4<f32> {
    if (!SRGB_FRAMEBUFFER) {
        return vec4<f32>(c.rgb, 1.0);
    }
    let low = c.rgb / 12.92;
    let high = pow((c.rgb + vec3<f32>(0.055)) / 1.055, vec3<f32>(2.4));
    return vec4<f32>(select(high, low, c.rgb <= vec3<f32>(0.04045)), 1.0);
}

// The image has the viewport's size in pixels: each pixel takes its own texel, unfiltered.
@fragment
fn fs_blit_exact(in: BlitOut) -> @location(0) vec4<f32> {
    let size = vec2<f32>(textureDimensions(view_image));
    let texel = clamp(vec2<i32>(floor(in.uv * size)), vec2<i32>(0), vec2<i32>(size) - vec2<i32>(1));
    return shown(textureLoad(view_image, texel, 0));
}

// Any other size (a reduced render resolution): filtered.
@fragment
fn fs_blit_scaled(in: BlitOut) -> @location(0) vec4<f32> {
    return shown(textureSample(view_image, view_sampler, in.uv));
}
