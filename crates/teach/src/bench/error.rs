//! Why a benchmark could not run.

/// Why a benchmark could not run.
#[derive(Debug, thiserror::Error)]
pub enum BenchError {
    #[error(transparent)]
    Gpu(#[from] lightlab_render::gpu::GpuError),
    #[error(transparent)]
    Mesh(#[from] lightlab_model::mesh::MeshError),
    #[error(transparent)]
    Compare(#[from] lightlab_render::compare::CompareError),
}
