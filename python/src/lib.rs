//! `sh9._sh9`: the Python extension module of sh9 (pyo3 + numpy).
//!
//! The Python package `sh9` (python/sh9/) re-exports these functions and
//! adds the batch result type; see docs/python.md. Every function checks its
//! arguments (shapes, dtypes, layout and frame names) and raises
//! `ValueError` with a one-line message, `OSError` for files; the core's
//! work runs with the GIL released.
#![forbid(unsafe_code)]

mod arrays;
mod background;
mod bands;
mod batch;
mod error;
mod export;
mod files;
mod fit;
mod gpu;
mod lighting;
mod options;
mod project;
mod reference;
mod render;

use pyo3::prelude::*;

#[pymodule]
fn _sh9(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("COEFF_NAMES", sh9::basis::NAMES.to_vec())?;
    m.add(
        "LAYOUTS",
        sh9::LayoutKind::ALL
            .iter()
            .map(|k| k.name())
            .collect::<Vec<_>>(),
    )?;
    m.add("EXPORT_FORMATS", export::format_names())?;
    m.add(
        "FRAMES",
        sh9::Frame::ALL.iter().map(|f| f.name()).collect::<Vec<_>>(),
    )?;
    m.add_function(wrap_pyfunction!(project::load, m)?)?;
    m.add_function(wrap_pyfunction!(project::project, m)?)?;
    m.add_function(wrap_pyfunction!(project::project_file, m)?)?;
    m.add_function(wrap_pyfunction!(gpu::gpu_project, m)?)?;
    m.add_function(wrap_pyfunction!(gpu::gpu_adapter, m)?)?;
    m.add("HAS_GPU_FEATURE", cfg!(feature = "gpu"))?;
    m.add_function(wrap_pyfunction!(batch::_project_files, m)?)?;
    m.add_function(wrap_pyfunction!(project::_bench_core, m)?)?;
    m.add_function(wrap_pyfunction!(lighting::matrices, m)?)?;
    m.add_function(wrap_pyfunction!(lighting::irradiance, m)?)?;
    m.add_function(wrap_pyfunction!(lighting::irradiance_map, m)?)?;
    m.add_function(wrap_pyfunction!(lighting::rotate, m)?)?;
    m.add_function(wrap_pyfunction!(lighting::rotation_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(reference::reference_irradiance, m)?)?;
    m.add_function(wrap_pyfunction!(lighting::convert_frame, m)?)?;
    m.add_function(wrap_pyfunction!(bands::radiance, m)?)?;
    m.add_function(wrap_pyfunction!(bands::clamped_cosine_factors, m)?)?;
    m.add_function(wrap_pyfunction!(render::render_sphere, m)?)?;
    m.add_function(wrap_pyfunction!(export::export, m)?)?;
    m.add_function(wrap_pyfunction!(fit::fit, m)?)?;
    Ok(())
}
