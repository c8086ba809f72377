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
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(padded),
                    rows_per_image: Some(height),
                },
            },
            wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
        );
        ReadbackTarget {
            buffer,
            padded_bytes_per_row: padded,
            unpadded_bytes_per_row: unpadded,
            height,
        }
    }

    /// Maps the buffers of every target (after the copies were submitted), waits for the GPU,
    /// and returns each image's tightly packed rows, top row first.
    pub fn finish_all(device: &wgpu::Device, targets: Vec<ReadbackTarget>) -> Result<Vec<Vec<u8>>, GpuError> {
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
        let mut out = Vec::with_capacity(targets.len());
        for t in &targets {
            let view = t
                .buffer
                .get_mapped_range(..)
                .map_err(|e| GpuError::Readback(e.to_string()))?;
            let mut rows = Vec::with_capacity(t.unpadded_bytes_per_row as usize * t.height as usize);
            for row in view.chunks_exact(t.padded_bytes_per_row as usize) {
                rows.extend_from_slice(&row[..t.unpadded_bytes_per_row as usize]);
            }
            drop(view);
            t.buffer.unmap();
            out.push(rows);
        }
        Ok(out)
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
