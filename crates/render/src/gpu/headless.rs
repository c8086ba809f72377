//! Off-screen rendering: a device, a queue and a [`Renderer`], with readback.

use super::readback::ReadbackTarget;
use super::{DrawOptions, GpuContext, GpuError, Renderer, UnclampedTarget, create_headless};
use lightlab_model::mesh::Mesh;
use lightlab_model::scene::Scene;

/// One image read back from the GPU, row-major from the top-left pixel.
#[derive(Clone, Debug, PartialEq)]
pub struct GpuImage {
    /// Width, pixels.
    pub width: u32,
    /// Height, pixels.
    pub height: u32,
    /// Tightly packed RGB8, exactly what the CPU path's `Image::to_rgb8` stores.
    pub rgb8: Vec<u8>,
    /// The selected term before clamping (linear; zero on the background), if asked for.
    pub unclamped: Option<Vec<[f32; 3]>>,
    /// Whether the object covers each pixel, if the unclamped image was read.
    pub covered: Option<Vec<bool>>,
}

/// Tightly packed RGB8, and the unclamped selected term per pixel when it was asked for.
pub type Rgb8AndUnclamped = (Vec<u8>, Option<Vec<[f32; 3]>>);

/// A headless device with a renderer: what the CLI, the tests and the benchmark use.
#[derive(Debug)]
pub struct Headless {
    /// Instance, adapter, device and queue.
    pub gpu: GpuContext,
    /// The renderer, created on `gpu.device`.
    pub renderer: Renderer,
    /// The colour image's readback buffer, kept for the next frame of the same size.
    color_readback: Option<ReadbackTarget>,
}

impl Headless {
    /// Finds an adapter, creates a device and a renderer. [`GpuError::NoAdapter`] says how to
    /// get an adapter when there is none.
    pub fn new() -> Result<Self, GpuError> {
        let gpu = create_headless()?;
        let mut renderer = Renderer::new(&gpu.device, &gpu.queue)?;
        // Fixed settings: the scene's values are compiled into the pipeline.
        renderer.set_bake_values(super::BakeValues::Always);
        Ok(Headless {
            gpu,
            renderer,
            color_readback: None,
        })
    }

    /// A human-readable description of the adapter (name, backend, driver).
    pub fn adapter_description(&self) -> String {
        let i = &self.gpu.info;
        format!("{} ({:?}, {} {})", i.name, i.backend, i.driver, i.driver_info)
    }

    /// Renders `scene` at `width`×`height` and returns RGB8 and, when `unclamped` is
    /// [`UnclampedTarget::Drawn`], the unclamped selected term and the coverage read back.
    ///
    /// With multisampling the RGB8 image is the multisampled one, while the unclamped values
    /// and the coverage come from a second, single-sample pass (a float target cannot be
    /// multisampled): they are those of the pixel centres, exactly as with `samples = 1`.
    pub fn render_image(
        &mut self,
        scene: &Scene,
        mesh: &Mesh,
        width: u32,
        height: u32,
        opts: &DrawOptions,
        unclamped: UnclampedTarget,
    ) -> Result<GpuImage, GpuError> {
        let read = unclamped == UnclampedTarget::Drawn;
        if read && opts.samples > 1 {
            // The multisampled pass first: it refuses a count the device lacks.
            let smooth = self.render_image(scene, mesh, width, height, opts, UnclampedTarget::Skipped)?;
            let single = DrawOptions { samples: 1, ..*opts };
            let centres = self.render_image(scene, mesh, width, height, &single, UnclampedTarget::Drawn)?;
            return Ok(GpuImage {
                rgb8: smooth.rgb8,
                ..centres
            });
        }
        let (device, queue) = (&self.gpu.device, &self.gpu.queue);
        self.renderer.resize(device, width, height)?;
        // The float target is drawn only when its values are read.
        self.renderer.set_unclamped_target(unclamped);
        self.renderer.prepare(device, queue, scene, mesh, opts)?;
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("lightlab headless"),
        });
        self.renderer.paint(&mut encoder);
        let color = self.renderer.color_texture().ok_or(GpuError::NoTarget)?;
        let color_rb = match self.color_readback.take().filter(|t| t.fits(color, 4)) {
            Some(t) => {
                t.record_again(&mut encoder, color);
                t
            }
            None => ReadbackTarget::record(device, &mut encoder, color, 4),
        };
        let format = self.renderer.unclamped_format();
        let unclamped_rb = if read {
            let t = self.renderer.unclamped_texture().ok_or(GpuError::NoTarget)?;
            let bpp = format
                .block_copy_size(None)
                .ok_or_else(|| GpuError::Readback(format!("cannot copy {format:?}")))?;
            Some(ReadbackTarget::record(device, &mut encoder, t, bpp))
        } else {
            None
        };
        queue.submit([encoder.finish()]);
        let mut mapped = vec![&color_rb];
        mapped.extend(unclamped_rb.as_ref());
        ReadbackTarget::map_all(device, &mapped)?;
        let rgb8 = color_rb.take_rgb8()?;
        self.color_readback = Some(color_rb);
        let raw_unclamped = unclamped_rb.map(|t| t.take_rows()).transpose()?;
        let (mut un, mut covered) = (None, None);
        if let Some(raw) = raw_unclamped {
            // The bytes need not be aligned in the Vec: decode each channel.
            let f: Vec<f32> = match format {
                wgpu::TextureFormat::Rgba32Float => raw
                    .chunks_exact(4)
                    .map(|b| f32::from_ne_bytes([b[0], b[1], b[2], b[3]]))
                    .collect(),
                wgpu::TextureFormat::Rgba16Float => raw
                    .chunks_exact(2)
                    .map(|b| f16_to_f32(u16::from_ne_bytes([b[0], b[1]])))
                    .collect(),
                _ => raw.iter().map(|&b| b as f32 / 255.0).collect(),
            };
            un = Some(f.chunks_exact(4).map(|p| [p[0], p[1], p[2]]).collect());
            covered = Some(f.chunks_exact(4).map(|p| p[3] > 0.5).collect());
        }
        Ok(GpuImage {
            width,
            height,
            rgb8,
            unclamped: un,
            covered,
        })
    }

    /// Renders and returns tightly packed RGB8 and, when `unclamped` is
    /// [`UnclampedTarget::Drawn`], the unclamped selected term per pixel (linear, zero on the
    /// background).
    pub fn render(
        &mut self,
        scene: &Scene,
        mesh: &Mesh,
        width: u32,
        height: u32,
        opts: &DrawOptions,
        unclamped: UnclampedTarget,
    ) -> Result<Rgb8AndUnclamped, GpuError> {
        let img = self.render_image(scene, mesh, width, height, opts, unclamped)?;
        Ok((img.rgb8, img.unclamped))
    }
}

/// IEEE binary16 → f32 (exact).
fn f16_to_f32(h: u16) -> f32 {
    let sign = if h & 0x8000 != 0 { -1.0 } else { 1.0 };
    let exp = ((h >> 10) & 0x1f) as i32;
    let frac = (h & 0x3ff) as f32;
    match exp {
        0 => sign * frac * 2f32.powi(-24),
        31 => {
            if frac == 0.0 {
                sign * f32::INFINITY
            } else {
                f32::NAN
            }
        }
        _ => sign * (1.0 + frac / 1024.0) * 2f32.powi(exp - 15),
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn half_floats() {
        assert_eq!(super::f16_to_f32(0x3c00), 1.0);
        assert_eq!(super::f16_to_f32(0xc000), -2.0);
        assert_eq!(super::f16_to_f32(0x7bff), 65504.0);
        assert_eq!(super::f16_to_f32(0x0001), 2f32.powi(-24));
        assert!(super::f16_to_f32(0x7c00).is_infinite());
    }
}
