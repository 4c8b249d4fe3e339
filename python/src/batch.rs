//! `project_files`: many files on all cores of one machine, the GIL released.
//!
//! The files are loaded and projected in parallel on a rayon pool of
//! `workers` threads (the projection of each map is itself split over rows
//! on the same pool), in a helper thread ([`crate::background`]): the
//! calling thread prints progress to Python's `sys.stderr` and checks for
//! Ctrl-C (which cancels the files not yet started). Each file gets its own outcome: one bad file does not lose
//! the others' results, and a panic in one is caught and reported as its
//! error.

use crate::arrays;
use crate::background;
use crate::error::Error;
use crate::options::Options;
use crate::project::{project_path, Projected};
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use rayon::prelude::*;
use sh9::layout::Layout;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Instant;

/// What happened to one file.
struct Outcome {
    layout: String,
    width: usize,
    height: usize,
    warnings: Vec<String>,
    result: Result<Projected, Error>,
}

fn one(path: &Path, opts: &Options) -> Outcome {
    let run = catch_unwind(AssertUnwindSafe(|| project_path(path, opts)));
    let failed = |e: Error| Outcome {
        layout: String::new(),
        width: 0,
        height: 0,
        warnings: Vec::new(),
        result: Err(e),
    };
    match run {
        Ok(Ok((input, p))) => Outcome {
            layout: input.layout.kind().name().to_owned(),
            width: input.image.width,
            height: input.image.height,
            warnings: input.warnings,
            result: Ok(p),
        },
        Ok(Err(e)) => failed(e),
        Err(_) => failed(Error::os(format!(
            "{}: internal error (panic) while projecting; please report it",
            path.display()
        ))),
    }
}

fn cancelled(path: &Path) -> Outcome {
    Outcome {
        layout: String::new(),
        width: 0,
        height: 0,
        warnings: Vec::new(),
        result: Err(Error::os(format!("{}: cancelled", path.display()))),
    }
}

fn run_all(
    paths: &[PathBuf],
    opts: &Options,
    done: &AtomicUsize,
    cancel: &AtomicBool,
) -> Vec<Outcome> {
    paths
        .par_iter()
        // One file per task: files are big units of work (milliseconds).
        .with_max_len(1)
        .map(|p| {
            let o = if cancel.load(Ordering::Relaxed) {
                cancelled(p)
            } else {
                one(p, opts)
            };
            done.fetch_add(1, Ordering::Relaxed);
            o
        })
        .collect()
}

fn print_progress(
    py: Python<'_>,
    done: usize,
    n: usize,
    start: Instant,
    end: bool,
) -> PyResult<()> {
    let secs = start.elapsed().as_secs_f64();
    let rate = if secs > 0.0 { done as f64 / secs } else { 0.0 };
    let line = format!(
        "\rsh9: projected {done}/{n} files, {secs:.1} s, {rate:.1} files/s{}",
        if end { "\n" } else { "" }
    );
    let stderr = py.import("sys")?.getattr("stderr")?;
    if stderr.is_none() {
        return Ok(());
    }
    stderr.call_method1("write", (line,))?;
    stderr.call_method0("flush")?;
    Ok(())
}

/// Loads and projects every path in parallel (internal; `sh9.project_files`
/// wraps it). Returns one tuple per path, in input order:
/// `(coeffs or None, solid_angle_sum, layout, width, height, warnings,
/// error or None, error_type or None)`.
#[pyfunction]
#[pyo3(signature = (paths, layout=None, frame="probe", exposure=1.0, sanitize=false, workers=None, progress=false, max_pixels=None))]
#[allow(clippy::too_many_arguments)]
pub fn _project_files<'py>(
    py: Python<'py>,
    paths: Vec<PathBuf>,
    layout: Option<&str>,
    frame: &str,
    exposure: f64,
    sanitize: bool,
    workers: Option<usize>,
    progress: bool,
    max_pixels: Option<u64>,
) -> PyResult<Vec<Bound<'py, PyTuple>>> {
    let opts = Options::parse_limited(layout, frame, exposure, sanitize, max_pixels)?;
    if workers == Some(0) {
        return Err(Error::value("workers must be at least 1 (or None for all cores)").into());
    }
    let pool = match workers {
        Some(n) => Some(
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .map_err(|e| {
                    PyRuntimeError::new_err(format!("cannot start {n} worker threads: {e}"))
                })?,
        ),
        None => None,
    };
    let n = paths.len();
    let done = AtomicUsize::new(0);
    let start = Instant::now();
    let outcomes = background::run(
        py,
        |cancel| match &pool {
            Some(pool) => pool.install(|| run_all(&paths, &opts, &done, cancel)),
            None => run_all(&paths, &opts, &done, cancel),
        },
        |py, finished| {
            if progress {
                print_progress(py, done.load(Ordering::Relaxed), n, start, finished)?;
            }
            Ok(())
        },
    )?;
    outcomes
        .into_iter()
        .map(|o| {
            let (coeffs, sas, err, err_type) = match o.result {
                Ok(p) => (
                    Some(arrays::coeffs_out(py, &p.coeffs)?),
                    p.solid_angle_sum,
                    None,
                    None,
                ),
                Err(e) => (None, f64::NAN, Some(e.msg.clone()), Some(e.type_name())),
            };
            PyTuple::new(
                py,
                [
                    coeffs.into_pyobject(py)?.into_any(),
                    sas.into_pyobject(py)?.into_any(),
                    o.layout.into_pyobject(py)?.into_any(),
                    o.width.into_pyobject(py)?.into_any(),
                    o.height.into_pyobject(py)?.into_any(),
                    o.warnings.into_pyobject(py)?.into_any(),
                    err.into_pyobject(py)?.into_any(),
                    err_type.into_pyobject(py)?.into_any(),
                ],
            )
        })
        .collect()
}
