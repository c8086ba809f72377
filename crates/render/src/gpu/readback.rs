//! Copying a texture back to the CPU: `bytes_per_row` padded to 256 for the copy, unpadded
//! after mapping.

use std::sync::mpsc;

use super::GpuError;

/// A texture copy recorded into an encoder, waiting to be mapped once submitted.
#[derive(Debug)]
pub struct ReadbackTarget {
    buffer: wgpu::Buffer,
    padded_bytes_per_row: u32,
    unpadded_bytes_per_row: u32,
    height: u32,
}

impl ReadbackTarget {
    /// Records a copy of mip 0 of `texture` (`bytes_per_pixel` bytes per texel, a plain
    /// uncompressed colour format) into a new mappable buffer.
    pub fn record(
        device: &wgpu::Device,
        encoder: &mut wgpu::CommandEncoder,
        texture: &wgpu::Texture,
        bytes_per_pixel: u32,
    ) -> Self {
        let (width, height) = (texture.width(), texture.height());
        let unpadded = width * bytes_per_pixel;
        let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let padded = unpadded.div_ceil(align) * align;
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("lightlab readback"),
            size: padded as u64 * height as u64,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let target = ReadbackTarget {
            buffer,
            padded_bytes_per_row: padded,
            unpadded_bytes_per_row: unpadded,
            height,
        };
        target.record_again(encoder, texture);
        target
    }

    /// Whether this target's buffer can take a copy of `texture` (same size and texel size).
    pub fn fits(&self, texture: &wgpu::Texture, bytes_per_pixel: u32) -> bool {
        self.height == texture.height() && self.unpadded_bytes_per_row == texture.width() * bytes_per_pixel
    }

    /// Records another copy of `texture` into this target's buffer (which must [`fit`] it and
    /// be unmapped), instead of creating a new buffer.
    ///
    /// [`fit`]: ReadbackTarget::fits
    pub fn record_again(&self, encoder: &mut wgpu::CommandEncoder, texture: &wgpu::Texture) {
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &self.buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(self.padded_bytes_per_row),
                    rows_per_image: Some(self.height),
                },
            },
            wgpu::Extent3d {
                width: texture.width(),
                height: self.height,
                depth_or_array_layers: 1,
            },
        );
    }

    /// Maps the buffers of every target (after the copies were submitted), waits for the GPU,
    /// and returns each image's tightly packed rows, top row first.
    pub fn finish_all(device: &wgpu::Device, targets: Vec<ReadbackTarget>) -> Result<Vec<Vec<u8>>, GpuError> {
        let refs: Vec<&ReadbackTarget> = targets.iter().collect();
        Self::map_all(device, &refs)?;
        refs.iter().map(|t| t.take_rows()).collect()
    }

    /// The tightly packed rows of a target [`ReadbackTarget::map_all`] mapped; unmaps it (the
    /// buffer can then take another [`ReadbackTarget::record_again`]).
    pub fn take_rows(&self) -> Result<Vec<u8>, GpuError> {
        self.take(|row, out| out.extend_from_slice(row), 4)
    }

    /// As [`ReadbackTarget::take_rows`] for an RGBA8 target: tightly packed RGB8, the alpha
    /// dropped while the rows are copied out.
    pub fn take_rgb8(&self) -> Result<Vec<u8>, GpuError> {
        self.take(
            |row, out| {
                // Each pixel is copied as 4 bytes whose last one the next pixel overwrites
                // (one spare byte at the end, cut off after): plain word moves, no per-byte loop.
                let start = out.len();
                let n = row.len() / 4;
                out.resize(start + 3 * n + 1, 0);
                let dst = &mut out[start..];
                for (i, p) in row.chunks_exact(4).enumerate() {
                    dst[3 * i..3 * i + 4].copy_from_slice(p);
                }
                out.truncate(start + 3 * n);
            },
            3,
        )
    }

    /// Hands each mapped row (padding cut off) to `row`, which appends what it keeps to the
    /// output (`bytes_per_pixel_out` bytes a pixel, for the capacity), then unmaps.
    fn take(&self, row: impl Fn(&[u8], &mut Vec<u8>), bytes_per_pixel_out: usize) -> Result<Vec<u8>, GpuError> {
        let bytes = self.unpadded_bytes_per_row as usize * self.height as usize;
        // One spare byte for take_rgb8's overlapping copies.
        let mut out = Vec::with_capacity(bytes / 4 * bytes_per_pixel_out + 1);
        {
            let view = self
                .buffer
                .get_mapped_range(..)
                .map_err(|e| GpuError::Readback(e.to_string()))?;
            for r in view.chunks_exact(self.padded_bytes_per_row as usize) {
                row(&r[..self.unpadded_bytes_per_row as usize], &mut out);
            }
        }
        self.buffer.unmap();
        Ok(out)
    }

    /// Maps the buffers of every target (after the copies were submitted) and waits for the
    /// GPU; read each with [`ReadbackTarget::take_rows`] or [`ReadbackTarget::take_rgb8`].
    pub fn map_all(device: &wgpu::Device, targets: &[&ReadbackTarget]) -> Result<(), GpuError> {
        let (tx, rx) = mpsc::channel();
        for (i, t) in targets.iter().enumerate() {
            let tx = tx.clone();
            t.buffer.map_async(wgpu::MapMode::Read, .., move |r| {
                // The receiver outlives the poll below; a failed send only means it is gone.
                let _ = tx.send((i, r));
            });
        }
        drop(tx);
        device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| GpuError::Readback(e.to_string()))?;
        for _ in 0..targets.len() {
            match rx.recv() {
                Ok((_, Ok(()))) => {}
                Ok((i, Err(e))) => return Err(GpuError::Readback(format!("mapping buffer {i}: {e}"))),
                Err(_) => return Err(GpuError::Readback("the map callback never ran".into())),
            }
        }
        Ok(())
    }
}

/// Reads mip 0 of `texture` back (a convenience for one texture: records, submits, waits).
pub fn read_texture(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    bytes_per_pixel: u32,
) -> Result<Vec<u8>, GpuError> {
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
        label: Some("lightlab readback"),
    });
    let target = ReadbackTarget::record(device, &mut encoder, texture, bytes_per_pixel);
    queue.submit([encoder.finish()]);
    let mut v = ReadbackTarget::finish_all(device, vec![target])?;
    v.pop().ok_or_else(|| GpuError::Readback("no image".into()))
}
