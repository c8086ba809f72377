//! The renderer's render targets (colour, unclamped, depth, multisampled colour), the probes
//! that find which formats and sample counts the device accepts, and the one error-scope helper
//! every fallible wgpu call here goes through.

use super::GpuError;

/// Format of the displayed colour target: bytes exactly as the CPU path writes them
/// (`round(255·enc(clamp(I)))`, linear or sRGB-encoded values stored in a *non*-sRGB format,
/// alpha 255).
pub const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
/// Preferred formats of the unclamped target, best first: the selected term before clamping,
/// linear; alpha 1 where the object covers the pixel, 0 elsewhere (cleared to zero). The first
/// one the device can render to is used (Rgba32Float on Vulkan; OpenGL ES devices may only
/// render to Rgba16Float, or to neither, in which case the target holds the clamped value).
pub const UNCLAMPED_FORMATS: [wgpu::TextureFormat; 3] = [
    wgpu::TextureFormat::Rgba32Float,
    wgpu::TextureFormat::Rgba16Float,
    wgpu::TextureFormat::Rgba8Unorm,
];
/// Depth format (cleared to 1, test "less").
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// Sample counts above 1 that are tried when a renderer is created.
const MSAA_CANDIDATES: [u32; 4] = [2, 4, 8, 16];

/// Usage of the targets that are shown (egui samples them) and read back.
const SHOWN: wgpu::TextureUsages = wgpu::TextureUsages::RENDER_ATTACHMENT
    .union(wgpu::TextureUsages::TEXTURE_BINDING)
    .union(wgpu::TextureUsages::COPY_SRC);

/// Runs `make` inside a validation error scope: its result, and the first validation error it
/// raised (`None` when the device accepted everything). A refusal is then an answer, not a
/// panic in wgpu's default error handler.
pub(super) fn validated<T>(device: &wgpu::Device, make: impl FnOnce() -> T) -> (T, Option<wgpu::Error>) {
    let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let value = make();
    (value, pollster::block_on(scope.pop()))
}

/// A 2D texture of one mip level, `width`×`height` pixels.
fn texture(
    device: &wgpu::Device,
    label: &str,
    (width, height): (u32, u32),
    samples: u32,
    format: wgpu::TextureFormat,
    usage: wgpu::TextureUsages,
) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: samples,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage,
        view_formats: &[],
    })
}

fn view(t: &wgpu::Texture) -> wgpu::TextureView {
    t.create_view(&wgpu::TextureViewDescriptor::default())
}

/// Whether `device` accepts a shown render-attachment texture of `format`.
fn renderable(device: &wgpu::Device, format: wgpu::TextureFormat) -> bool {
    let (t, error) = validated(device, || {
        texture(device, "lightlab format probe", (1, 1), 1, format, SHOWN)
    });
    t.destroy();
    error.is_none()
}

/// Whether `device` accepts `samples`-sample render attachments of both [`COLOR_FORMAT`] and
/// [`DEPTH_FORMAT`].
fn multisampleable(device: &wgpu::Device, samples: u32) -> bool {
    let (textures, error) = validated(device, || {
        [COLOR_FORMAT, DEPTH_FORMAT].map(|format| {
            texture(
                device,
                "lightlab sample-count probe",
                (1, 1),
                samples,
                format,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            )
        })
    });
    for t in textures {
        t.destroy();
    }
    error.is_none()
}

/// What the device can render to, found once when a renderer is created.
#[derive(Debug)]
pub(super) struct Capabilities {
    /// The first of [`UNCLAMPED_FORMATS`] the device renders to.
    pub unclamped_format: wgpu::TextureFormat,
    /// 1, then every count of [`MSAA_CANDIDATES`] the device accepts, ascending.
    pub sample_counts: Vec<u32>,
}

impl Capabilities {
    pub fn probe(device: &wgpu::Device) -> Result<Self, GpuError> {
        let unclamped_format = UNCLAMPED_FORMATS
            .into_iter()
            .find(|f| renderable(device, *f))
            .ok_or_else(|| GpuError::Pipeline("the device cannot render to Rgba8Unorm".into()))?;
        let sample_counts = std::iter::once(1)
            .chain(MSAA_CANDIDATES.into_iter().filter(|&n| multisampleable(device, n)))
            .collect();
        Ok(Capabilities {
            unclamped_format,
            sample_counts,
        })
    }
}

/// The single-sample targets that are shown and read back, plus the sample-dependent ones.
#[derive(Debug)]
pub(super) struct Targets {
    pub width: u32,
    pub height: u32,
    pub color: wgpu::Texture,
    pub color_view: wgpu::TextureView,
    pub unclamped: wgpu::Texture,
    pub unclamped_view: wgpu::TextureView,
    /// The sample-count-dependent attachments.
    pub sampled: Sampled,
}

impl Targets {
    /// Creates every target at `width`×`height` with `samples` samples for depth (and colour
    /// when above 1).
    pub fn new(
        device: &wgpu::Device,
        width: u32,
        height: u32,
        samples: u32,
        unclamped_format: wgpu::TextureFormat,
    ) -> Result<Self, GpuError> {
        let ((color, unclamped), error) = validated(device, || {
            (
                texture(device, "lightlab colour", (width, height), 1, COLOR_FORMAT, SHOWN),
                texture(
                    device,
                    "lightlab unclamped",
                    (width, height),
                    1,
                    unclamped_format,
                    SHOWN,
                ),
            )
        });
        if let Some(e) = error {
            return Err(GpuError::Pipeline(format!(
                "the render targets could not be created: {e}"
            )));
        }
        Ok(Targets {
            width,
            height,
            color_view: view(&color),
            unclamped_view: view(&unclamped),
            color,
            unclamped,
            sampled: Sampled::new(device, width, height, samples)?,
        })
    }
}

/// Depth, and with MSAA the multisampled colour attachment that resolves into the colour
/// target; rebuilt when the sample count changes.
#[derive(Debug)]
pub(super) struct Sampled {
    pub samples: u32,
    _depth: wgpu::Texture,
    pub depth_view: wgpu::TextureView,
    /// `Some` when `samples > 1`.
    pub msaa_color: Option<(wgpu::Texture, wgpu::TextureView)>,
}

impl Sampled {
    /// Creates the depth (and, above one sample, the multisampled colour) attachments.
    pub fn new(device: &wgpu::Device, width: u32, height: u32, samples: u32) -> Result<Self, GpuError> {
        let attachment = |label, format| {
            texture(
                device,
                label,
                (width, height),
                samples,
                format,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            )
        };
        let ((depth, msaa), error) = validated(device, || {
            (
                attachment("lightlab depth", DEPTH_FORMAT),
                (samples > 1).then(|| attachment("lightlab multisampled colour", COLOR_FORMAT)),
            )
        });
        if let Some(e) = error {
            return Err(GpuError::Pipeline(format!(
                "the {samples}-sample render targets could not be created: {e}"
            )));
        }
        Ok(Sampled {
            samples,
            depth_view: view(&depth),
            _depth: depth,
            msaa_color: msaa.map(|t| {
                let v = view(&t);
                (t, v)
            }),
        })
    }
}
