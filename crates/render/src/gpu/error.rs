//! Why the GPU renderer could not draw.

/// An error of the GPU renderer. Nothing here panics; every failure ends up as one of these.
#[derive(Debug, thiserror::Error)]
pub enum GpuError {
    /// No wgpu adapter (no GPU driver, not even a software one).
    #[error(
        "no GPU adapter was found ({details}). To render without a GPU, install Mesa's Vulkan \
         driver, which includes the lavapipe software rasteriser (Debian/Ubuntu: \
         `apt-get install mesa-vulkan-drivers`), or use `--backend cpu`"
    )]
    NoAdapter {
        /// What wgpu reported.
        details: String,
    },
    /// The adapter refused to create a device.
    #[error("the GPU adapter `{adapter}` could not create a device: {message}")]
    RequestDevice {
        /// The adapter's name.
        adapter: String,
        /// What wgpu reported.
        message: String,
    },
    /// A shader or pipeline failed validation (a bug in lightlab).
    #[error("the GPU pipeline could not be created: {0}")]
    Pipeline(String),
    /// `prepare` or `paint` was called before `resize` gave the renderer a size.
    #[error("the renderer has no render target yet; call `resize` first")]
    NoTarget,
    /// The requested image size is zero or above the device's texture limit.
    #[error("image size {width}x{height} is not allowed: each side must be 1 to {max}")]
    Size {
        /// Requested width, pixels.
        width: u32,
        /// Requested height, pixels.
        height: u32,
        /// The device's largest texture side, pixels.
        max: u32,
    },
    /// More lights than the uniform array holds.
    #[error("{count} lights; the GPU renderer takes at most {max}")]
    TooManyLights {
        /// Enabled lights in the scene.
        count: usize,
        /// `scene::MAX_LIGHTS`.
        max: usize,
    },
    /// The mesh does not fit in one GPU buffer.
    #[error("the mesh needs a {bytes}-byte GPU buffer; this device allows at most {max} bytes")]
    MeshTooLarge {
        /// Size of the larger of the vertex and index buffers.
        bytes: u64,
        /// The device's `max_buffer_size`.
        max: u64,
    },
    /// The sample count asked for is not one the device can render with.
    #[error("{asked} samples per pixel is not available on this GPU; allowed: {}", supported.iter().map(u32::to_string).collect::<Vec<_>>().join(", "))]
    Samples {
        /// The requested sample count.
        asked: u32,
        /// What the device allows, ascending (1 = no multisampling).
        supported: Vec<u32>,
    },
    /// Reading the image back from the GPU failed.
    #[error("reading the image back from the GPU failed: {0}")]
    Readback(String),
}
