//! The instruments' images as egui textures: an f64 image encoded like the screen view, a
//! cached texture loaded or replaced, the whole of a texture.

use egui::{Rect, TextureHandle, TextureOptions};

use lightlab_model::shading::Rgb;
use lightlab_render::cpu::Image;
use lightlab_render::output::{Encoding, encode_channel};

/// An RGBA egui image of `img` (background where nothing is covered), encoded like the screen
/// view.
pub fn color_image(img: &Image, background: Rgb, encoding: Encoding) -> egui::ColorImage {
    let rgb = img.to_rgb8(background, encoding);
    egui::ColorImage::from_rgb([img.width as usize, img.height as usize], &rgb)
}

/// Loads or replaces a cached texture.
pub(super) fn set_texture(ctx: &egui::Context, slot: &mut Option<TextureHandle>, name: &str, image: egui::ColorImage) {
    match slot {
        Some(t) => t.set(image, TextureOptions::LINEAR),
        None => *slot = Some(ctx.load_texture(name, image, TextureOptions::LINEAR)),
    }
}

/// One 8-bit channel of a linear value as the screen shows it.
pub(super) fn to_u8(v: f64, encoding: Encoding) -> u8 {
    encode_channel(v, encoding)
}

/// The whole of a texture.
pub(super) fn unit_uv() -> Rect {
    Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0))
}
