//! `sh9 coeffs --gpu`: the projection on the GPU (sh9-render's WGSL
//! projector) instead of the CPU core; the rest of `sh9 coeffs` (frames,
//! shaping, every output format) is unchanged.

use crate::error::{CliError, Result};
use crate::input::EnvInput;
use sh9_render::project::{EnvFormat, GpuProjector};
use sh9_render::{AdapterChoice, Gpu, GpuOptions};

/// One device and its compiled projector, shared by every input.
pub struct GpuContext {
    gpu: Gpu,
    projector: GpuProjector,
    /// Inputs load in parallel; their GPU work goes one at a time, so each
    /// wgpu error is reported with the file that caused it.
    queue_lock: std::sync::Mutex<()>,
}

impl GpuContext {
    /// Opens `adapter` (an index or name substring; `None`: the best one).
    pub fn open(adapter: Option<&str>) -> Result<GpuContext> {
        let gpu = Gpu::new(&GpuOptions {
            adapter: adapter.map(AdapterChoice::parse).unwrap_or_default(),
            backends: None,
        })
        .map_err(|e| CliError::runtime(format!("--gpu: {e}")))?;
        let projector =
            GpuProjector::new(&gpu).map_err(|e| CliError::runtime(format!("--gpu: {e}")))?;
        Ok(GpuContext {
            gpu,
            projector,
            queue_lock: std::sync::Mutex::new(()),
        })
    }

    /// Projects one map (f32 texture, so the input radiance is used exactly).
    pub fn project(&self, input: &EnvInput) -> Result<sh9::projection::Projection> {
        let fail = |e: sh9_render::RenderError| CliError::runtime(format!("{}: {e}", input.name));
        let _one_at_a_time = self
            .queue_lock
            .lock()
            .map_err(|_| CliError::runtime("--gpu: an earlier input's GPU work panicked"))?;
        let p = self
            .projector
            .project_image(
                &self.gpu,
                &input.view(),
                &input.layout,
                EnvFormat::Rgba32Float,
            )
            .map_err(fail)?;
        Ok(sh9::projection::Projection {
            coeffs: p.coeffs,
            solid_angle_sum: p.solid_angle_sum,
        })
    }

    /// The `"gpu"` field of the JSON document.
    pub fn json_field(&self) -> serde_json::Value {
        let a = &self.gpu.info;
        serde_json::json!({
        "adapter": a.name,
        "backend": a.backend,
        "device_type": a.device_type,
        "driver": a.driver,
        "texture_format": "rgba32float",
            "precision": "f32 sums in a fixed pairwise order (deterministic); equal to the f64 CPU projection within 1e-5 relative L2"
        })
    }
}
