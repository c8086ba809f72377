//! PNG export of what is on screen: the world view, the inspector's diagram with its equation,
//! each plot. The window's frame is captured (egui's screenshot command), each part cut out
//! of it at its rectangle and written as PNG (atomically), beside the screen view's export:
//! `NAME-world.png`, `NAME-inspector.png`, `NAME-plot-radial.png`, ...

use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use egui::Rect;

/// One part to cut out: its name (the file's suffix) and where it was drawn, points.
pub type Part = (String, Rect);

/// Exports waiting for their frame, and what the finished ones said.
#[derive(Default)]
pub struct Shots {
    done: Arc<Mutex<Vec<String>>>,
}

/// `base` (the screen view's export path, `shots/lightlab.png`) with `-name` before the
/// extension: `shots/lightlab-world.png`.
pub fn path_for(base: &Path, name: &str) -> PathBuf {
    let stem = base
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "lightlab".into());
    base.with_file_name(format!("{stem}-{name}.png"))
}

/// Cuts `rect` (points; `ppp` pixels per point) out of `image` as tightly packed RGB8.
pub fn cut(image: &egui::ColorImage, rect: Rect, ppp: f32) -> Option<(u32, u32, Vec<u8>)> {
    let full = Rect::from_min_size(
        egui::Pos2::ZERO,
        egui::vec2(image.width() as f32, image.height() as f32) / ppp,
    );
    let r = rect.intersect(full);
    if !(r.width() >= 1.0 && r.height() >= 1.0) {
        return None;
    }
    let part = image.region(&r, Some(ppp));
    let rgb = part.pixels.iter().flat_map(|c| [c.r(), c.g(), c.b()]).collect();
    Some((part.width() as u32, part.height() as u32, rgb))
}

impl Shots {
    /// Asks for this frame's picture and writes `parts` of it beside `base` once it comes
    /// (a later frame); [`Shots::take_status`] then says what was written or what failed.
    pub fn request(&self, ctx: &egui::Context, base: &Path, parts: Vec<Part>) {
        if parts.is_empty() {
            self.push("Nothing to export: the part is not on screen".into());
            return;
        }
        let ppp = ctx.pixels_per_point();
        let base = base.to_path_buf();
        let done = Arc::clone(&self.done);
        let repaint = ctx.clone();
        let callback = egui::ScreenshotCallback::new(move |image| {
            let mut written = Vec::new();
            let mut failed = Vec::new();
            for (name, rect) in &parts {
                let path = path_for(&base, name);
                match cut(&image, *rect, ppp) {
                    Some((w, h, rgb)) => match lightlab_render::output::write_png_rgb8(&path, w, h, &rgb) {
                        Ok(()) => written.push(format!("{} ({w}x{h})", path.display())),
                        Err(e) => failed.push(e.to_string()),
                    },
                    None => failed.push(format!("{name}: not on screen")),
                }
            }
            let text = if failed.is_empty() {
                format!("Exported {}", written.join(", "))
            } else {
                format!("Export failed: {}", failed.join("; "))
            };
            if let Ok(mut d) = done.lock() {
                d.push(text);
            }
            repaint.request_repaint();
        });
        ctx.send_viewport_cmd(egui::ViewportCommand::Screenshot(callback));
    }

    fn push(&self, text: String) {
        if let Ok(mut d) = self.done.lock() {
            d.push(text);
        }
    }

    /// What the last finished export said, if one finished since the last call.
    pub fn take_status(&self) -> Option<String> {
        self.done.lock().ok().and_then(|mut d| d.pop())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_beside_the_screen_views_export() {
        assert_eq!(
            path_for(Path::new("out/lightlab.png"), "world"),
            PathBuf::from("out/lightlab-world.png")
        );
        assert_eq!(
            path_for(Path::new(""), "plot-lobe"),
            PathBuf::from("lightlab-plot-lobe.png")
        );
    }

    #[test]
    fn cut_takes_the_rectangle_at_the_pixel_scale() {
        let mut img = egui::ColorImage::filled([8, 6], egui::Color32::BLACK);
        img.pixels[3 * 8 + 4] = egui::Color32::from_rgb(200, 10, 20);
        // Points at 2 pixels per point: the point (2, 1.5) is the pixel (4, 3).
        let (w, h, rgb) = cut(
            &img,
            Rect::from_min_size(egui::pos2(2.0, 1.5), egui::vec2(1.0, 1.0)),
            2.0,
        )
        .expect("cut");
        assert_eq!((w, h), (2, 2));
        assert_eq!(&rgb[0..3], &[200, 10, 20]);
        assert!(
            cut(
                &img,
                Rect::from_min_size(egui::pos2(20.0, 20.0), egui::vec2(3.0, 3.0)),
                2.0
            )
            .is_none()
        );
    }
}
