//! Headless adapter and device creation (no window, no surface).

use super::GpuError;

/// A wgpu instance, adapter, device and queue for off-screen rendering.
#[derive(Debug)]
pub struct GpuContext {
    /// The wgpu instance (backends from `WGPU_BACKEND`, default all).
    pub instance: wgpu::Instance,
    /// The adapter chosen (a real GPU if there is one, else a software one).
    pub adapter: wgpu::Adapter,
    /// The device, with every limit the adapter offers.
    pub device: wgpu::Device,
    /// The device's queue.
    pub queue: wgpu::Queue,
    /// Name, backend and driver of the adapter in use.
    pub info: wgpu::AdapterInfo,
}

/// Creates a headless device on the best adapter wgpu finds (backends as `WGPU_BACKEND`
/// allows; a software adapter such as lavapipe is taken when nothing else exists).
///
/// Returns [`GpuError::NoAdapter`], whose message says how to get one, when there is none.
pub fn create_headless() -> Result<GpuContext, GpuError> {
    pollster::block_on(create_headless_async())
}

async fn create_headless_async() -> Result<GpuContext, GpuError> {
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle().with_env());
    let mut options = wgpu::RequestAdapterOptions {
        power_preference: wgpu::PowerPreference::HighPerformance,
        force_fallback_adapter: false,
        compatible_surface: None,
        ..Default::default()
    };
    let adapter = match instance.request_adapter(&options).await {
        Ok(a) => a,
        Err(first) => {
            options.force_fallback_adapter = true;
            instance
                .request_adapter(&options)
                .await
                .map_err(|_| GpuError::NoAdapter {
                    details: first.to_string(),
                })?
        }
    };
    let info = adapter.get_info();
    let desc = wgpu::DeviceDescriptor {
        label: Some("lightlab headless"),
        // Where the adapter reports its own format capabilities, use them: that is what makes
        // sample counts other than WebGPU's guaranteed 4 (2, 8, 16) available.
        required_features: adapter.features() & wgpu::Features::TEXTURE_ADAPTER_SPECIFIC_FORMAT_FEATURES,
        // Everything the adapter offers (large images need its texture limit).
        required_limits: adapter.limits(),
        ..Default::default()
    };
    let (device, queue) = adapter
        .request_device(&desc)
        .await
        .map_err(|e| GpuError::RequestDevice {
            adapter: info.name.clone(),
            message: e.to_string(),
        })?;
    Ok(GpuContext {
        instance,
        adapter,
        device,
        queue,
        info,
    })
}
