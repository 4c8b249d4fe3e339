//! `gpu_project`: the nine coefficients from sh9-render's GPU projector
//! (`project.wgsl`, wgpu), behind the crate's `gpu` feature. The same
//! argument handling as `project` (`project_slice_with`: pixel policy,
//! exposure, layout detection, change of frame); only the projection itself
//! runs on the GPU. One device per process, opened on the first call.

use crate::arrays;
use crate::error::Error;
use crate::options::Options;
use crate::project::{project_slice_with, warn_all};
use numpy::PyArrayDyn;
use pyo3::prelude::*;

/// The GPU adapter ``gpu_project`` runs on, as a string: index, name,
/// ``[backend, device type]`` and driver, e.g. ``"0: llvmpipe (LLVM 15.0.6,
/// 256 bits) [Vulkan, Cpu] (...)"``; ``None`` when no adapter can be opened
/// or when this build of sh9 has no GPU support (``HAS_GPU_FEATURE`` is
/// then ``False``). The first call opens the device, which ``gpu_project``
/// then reuses for its float64 ``(9, 3)`` results; no arguments, returns
/// ``Optional[str]``.
#[pyfunction]
pub fn gpu_adapter(py: Python<'_>) -> Option<String> {
    py.detach(imp::adapter)
}

/// The nine RGB lighting coefficients of an environment map held in memory,
/// computed on the GPU: sh9-render's WGSL projector (the shader of
/// ``sh9 coeffs --gpu``, the animated ``sh9 render`` and the browser viewer)
/// with the core's exact texel solid angles, summed in f32 in a fixed
/// order (the same result on every run).
///
/// ``image``, ``layout``, ``frame``, ``exposure``, ``sanitize``: as for
/// ``project``, except that the layout must be ``"latlong"`` or a cube
/// (``"vcross"``, ``"hcross"``, ``"faces"``): the GPU projector reads no
/// angular or mirror-ball map (``ValueError``). ``texture``:
/// ``"rgba32float"`` (default: the radiance as given) or ``"rgba16float"``
/// (half the GPU memory; radiance rounded to 11 significant bits first).
///
/// Returns float64 ``(9, 3)`` like ``project``, equal to it within 1e-5
/// relative L2 (f32 sums on the GPU; typically 1e-7). Raises
/// ``RuntimeError`` when no GPU adapter can be opened, or when this build of
/// sh9 has no GPU support (the ``gpu`` cargo feature of the Python crate;
/// ``sh9.gpu_adapter()`` is then ``None``). The GIL is released while the
/// GPU works; the first call opens the device (slower).
#[pyfunction]
#[pyo3(signature = (image, layout=None, frame="probe", exposure=1.0, sanitize=false, texture="rgba32float"))]
pub fn gpu_project<'py>(
    py: Python<'py>,
    image: &Bound<'py, PyAny>,
    layout: Option<&str>,
    frame: &str,
    exposure: f64,
    sanitize: bool,
    texture: &str,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let opts = Options::parse(layout, frame, exposure, sanitize)?;
    let half = match texture {
        "rgba32float" => false,
        "rgba16float" => true,
        other => {
            return Err(Error::value(format!(
                "texture must be 'rgba32float' or 'rgba16float', not '{other}'"
            ))
            .into())
        }
    };
    let (ro, w, h) = arrays::read_image(py, image)?;
    let data: &[f32] = ro.as_slice()?;
    let (c, warnings) = py.detach(|| {
        project_slice_with(data, w, h, &opts, |view, layout, name| {
            let c = imp::project(view, layout, half).map_err(|e| match e {
                imp::Fail::Input(m) => Error::value(format!("{name}: {m}")),
                imp::Fail::Gpu(m) => Error::runtime(format!("sh9.gpu_project: {m}")),
            })?;
            Ok(sh9::frame::convert(&c, sh9::Frame::Probe, opts.frame))
        })
    })?;
    warn_all(py, &warnings)?;
    arrays::coeffs_out(py, &c)
}

#[cfg(feature = "gpu")]
mod imp {
    use sh9_render::project::{EnvFormat, GpuProjector};
    use sh9_render::{Gpu, GpuOptions, RenderError};
    use std::sync::OnceLock;

    pub enum Fail {
        /// The map (layout, size) cannot be projected on the GPU.
        Input(String),
        /// No adapter, or the device failed.
        Gpu(String),
    }

    /// The process's device and projector, or why there is none (kept: an
    /// adapter does not appear later in the same process).
    fn device() -> &'static Result<(Gpu, GpuProjector), String> {
        static DEV: OnceLock<Result<(Gpu, GpuProjector), String>> = OnceLock::new();
        DEV.get_or_init(|| {
            let gpu = Gpu::new(&GpuOptions::default())
                .map_err(|e| format!("no GPU adapter could be opened ({e})"))?;
            let p = GpuProjector::new(&gpu).map_err(|e| e.to_string())?;
            Ok((gpu, p))
        })
    }

    pub fn adapter() -> Option<String> {
        device().as_ref().ok().map(|(g, _)| g.info.to_string())
    }

    pub fn project(
        view: &sh9::ImageView,
        layout: &sh9::EnvLayout,
        half: bool,
    ) -> Result<sh9::ShCoeffs, Fail> {
        let (gpu, projector) = device().as_ref().map_err(|e| Fail::Gpu(e.clone()))?;
        let format = if half {
            EnvFormat::Rgba16Float
        } else {
            EnvFormat::Rgba32Float
        };
        projector
            .project_image(gpu, view, layout, format)
            .map(|p| p.coeffs)
            .map_err(|e| match e {
                RenderError::Invalid(m) => Fail::Input(m),
                other => Fail::Gpu(other.to_string()),
            })
    }
}

#[cfg(not(feature = "gpu"))]
mod imp {
    pub enum Fail {
        #[allow(dead_code)]
        Input(String),
        Gpu(String),
    }

    pub fn adapter() -> Option<String> {
        None
    }

    pub fn project(_: &sh9::ImageView, _: &sh9::EnvLayout, _: bool) -> Result<sh9::ShCoeffs, Fail> {
        Err(Fail::Gpu(
            "this build of sh9 has no GPU support (built without the Python crate's `gpu` \
             feature; see python/README.md)"
                .into(),
        ))
    }
}
