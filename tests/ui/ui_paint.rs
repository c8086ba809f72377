//! The window painted by `app::ui_paint` is pixel for pixel the window egui-wgpu paints with
//! the explorer's options (no dithering, the GPU's texture filtering): text at several sizes,
//! widgets, anti-aliased shapes, translucent fills over others, images with every filter and
//! wrap mode at non-integer scales, a texture changed in part between frames, textures freed
//! and made again, and a texture registered with egui-wgpu directly (drawn by egui-wgpu, in
//! its place among the others).

use egui::epaint::TextureId;
use egui::{Color32, ColorImage, TextureHandle, TextureOptions, TextureWrapMode, pos2, vec2};
use egui_kittest::Harness;
use egui_kittest::wgpu::{WgpuTestRenderer, create_render_state, default_wgpu_setup};
use lightlab::app::ui_paint;

/// egui-wgpu with the explorer's options: one sample, no dithering, hardware filtering.
fn render_state() -> egui_wgpu::RenderState {
    create_render_state(
        default_wgpu_setup(),
        egui_wgpu::RendererOptions {
            msaa_samples: 1,
            depth_stencil_format: None,
            dithering: false,
            predictable_texture_filtering: false,
        },
    )
}

/// A 13×7 image with a colour and alpha ramp (unmultiplied in, premultiplied as egui keeps it).
fn ramp(shift: u8) -> ColorImage {
    let (w, h) = (13, 7);
    let mut rgba = Vec::with_capacity(w * h * 4);
    for y in 0..h {
        for x in 0..w {
            let (x, y) = (x as u8, y as u8);
            rgba.extend([(x * 19).wrapping_add(shift), y * 36, 255 - x * 17, 255 - y * 30]);
        }
    }
    ColorImage::from_rgba_unmultiplied([w, h], &rgba)
}

/// A wgpu texture registered with egui-wgpu itself (as the screen view's image is).
fn native_texture(state: &egui_wgpu::RenderState) -> TextureId {
    let size = wgpu::Extent3d {
        width: 4,
        height: 4,
        depth_or_array_layers: 1,
    };
    let texture = state.device.create_texture(&wgpu::TextureDescriptor {
        label: Some("ui_paint test native"),
        size,
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8Unorm,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    });
    let texels: Vec<u8> = (0..16u8).flat_map(|i| [i * 16, 255 - i * 16, 128, 255]).collect();
    state.queue.write_texture(
        texture.as_image_copy(),
        &texels,
        wgpu::TexelCopyBufferLayout {
            offset: 0,
            bytes_per_row: Some(16),
            rows_per_image: Some(4),
        },
        size,
    );
    let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
    state
        .renderer
        .write()
        .register_native_texture(&state.device, &view, wgpu::FilterMode::Nearest)
}

struct Content {
    /// The render state to install `ui_paint` on at the first frame (as the explorer does).
    install: Option<egui_wgpu::RenderState>,
    images: Vec<(TextureHandle, TextureOptions)>,
    native: TextureId,
    frame: u32,
}

fn show(ui: &mut egui::Ui, c: &mut Content) {
    if let Some(state) = c.install.take() {
        ui_paint::install(ui.ctx(), &state);
    }
    c.frame += 1;
    let options = [
        TextureOptions::LINEAR,
        TextureOptions::NEAREST,
        TextureOptions {
            wrap_mode: TextureWrapMode::Repeat,
            ..TextureOptions::LINEAR
        },
        TextureOptions {
            wrap_mode: TextureWrapMode::MirroredRepeat,
            ..TextureOptions::NEAREST
        },
    ];
    if c.images.is_empty() {
        for (i, o) in options.iter().enumerate() {
            c.images
                .push((ui.ctx().load_texture(format!("ramp {i}"), ramp(0), *o), *o));
        }
    }
    match c.frame {
        // A region of one image changed, and another made again (the old one freed).
        2 => {
            c.images[0].0.set_partial(
                [3, 2],
                ColorImage::filled([4, 3], Color32::from_rgb(10, 200, 90)),
                options[0],
            );
            c.images[1] = (ui.ctx().load_texture("ramp 1 again", ramp(60), options[1]), options[1]);
        }
        3 => c.images[2].0.set(ramp(30), options[2]),
        _ => {}
    }
    ui.heading("Heading text, 20 points");
    ui.label("Body text with an ß, a ∑ and digits 0123456789.");
    ui.small("Small text, 13 points, italic-free.");
    ui.horizontal(|ui| {
        let _ = ui.button("A button");
        let mut on = true;
        ui.checkbox(&mut on, "a checkbox");
        let mut v = 0.37_f32;
        ui.add(egui::Slider::new(&mut v, 0.0..=1.0).text("level"));
    });
    ui.horizontal(|ui| {
        for (i, (handle, _)) in c.images.iter().enumerate() {
            let uv = if i >= 2 {
                egui::Rect::from_min_max(pos2(-0.6, -0.4), pos2(1.7, 1.45))
            } else {
                egui::Rect::from_min_max(pos2(0.0, 0.0), pos2(1.0, 1.0))
            };
            ui.add(egui::Image::new((handle.id(), vec2(71.3, 38.7))).uv(uv));
        }
        ui.add(egui::Image::new((c.native, vec2(33.5, 33.5))));
    });
    let (rect, _) = ui.allocate_exact_size(vec2(300.0, 120.0), egui::Sense::hover());
    let p = ui.painter();
    p.rect_filled(rect, 9.0, Color32::from_rgb(40, 60, 120));
    p.circle_filled(rect.center(), 41.3, Color32::from_rgba_unmultiplied(250, 190, 70, 150));
    p.line_segment([rect.left_top(), rect.right_bottom()], (1.7, Color32::WHITE));
    p.rect_stroke(
        rect.shrink(12.5),
        4.0,
        (2.2, Color32::from_rgba_unmultiplied(90, 255, 120, 120)),
        egui::StrokeKind::Middle,
    );
    p.text(
        rect.left_bottom() + vec2(8.0, -8.0),
        egui::Align2::LEFT_BOTTOM,
        "painted text",
        egui::FontId::proportional(17.5),
        Color32::LIGHT_RED,
    );
}

/// The picture after four frames, painted by `ui_paint` or by egui-wgpu.
fn picture(with_ui_paint: bool, pixels_per_point: f32) -> (image::RgbaImage, Vec<egui::epaint::ClippedShape>) {
    let state = render_state();
    let native = native_texture(&state);
    let mut content = Content {
        install: with_ui_paint.then(|| state.clone()),
        images: Vec::new(),
        native,
        frame: 0,
    };
    let mut harness = Harness::builder()
        .with_size(vec2(520.0, 330.0))
        .with_pixels_per_point(pixels_per_point)
        .renderer(WgpuTestRenderer::from_render_state(state.clone()))
        .build_ui(move |ui| show(ui, &mut content));
    for _ in 0..4 {
        harness.step();
    }
    let shapes = harness.output().shapes.clone();
    let image = harness.render().expect("the harness renders on wgpu");
    (image, shapes)
}

fn compare(pixels_per_point: f32) {
    let (ours, shapes) = picture(true, pixels_per_point);
    let (theirs, _) = picture(false, pixels_per_point);
    // What reached the renderer is lightlab's callbacks and the one native-texture mesh.
    let callbacks = shapes
        .iter()
        .filter(|s| matches!(s.shape, egui::Shape::Callback(_)))
        .count();
    assert!(callbacks >= 1, "no ui_paint callback in the frame's shapes");
    for s in &shapes {
        match &s.shape {
            egui::Shape::Callback(_) => {}
            egui::Shape::Mesh(m) => assert!(
                matches!(m.texture_id, TextureId::User(_)),
                "a mesh on {:?} was not painted by ui_paint",
                m.texture_id
            ),
            other => panic!("a shape was left to egui-wgpu: {other:?}"),
        }
    }
    assert_eq!(ours.dimensions(), theirs.dimensions());
    let differing: Vec<_> = ours
        .pixels()
        .zip(theirs.pixels())
        .enumerate()
        .filter(|(_, (a, b))| a != b)
        .map(|(i, (a, b))| (i as u32 % ours.width(), i as u32 / ours.width(), a.0, b.0))
        .collect();
    let painted = theirs.pixels().filter(|p| p.0 != theirs.get_pixel(0, 0).0).count();
    assert!(
        painted > 20_000,
        "the reference picture is nearly empty ({painted} pixels)"
    );
    assert!(
        differing.is_empty(),
        "at {pixels_per_point} pixels per point {} pixels differ from egui-wgpu's, e.g. {:?}",
        differing.len(),
        &differing[..differing.len().min(5)]
    );
}

#[test]
fn ui_paint_paints_what_egui_wgpu_paints_pixel_for_pixel() {
    compare(1.0);
}

#[test]
fn ui_paint_paints_what_egui_wgpu_paints_at_a_fractional_scale() {
    compare(1.25);
}
