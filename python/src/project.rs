//! `load`, `project`, `project_file`: one map, the GIL released while the
//! core works. The calls are the CLI's (`sh9 coeffs`): the same loader, the
//! same pixel policy, `sh9::projection::project_detailed` and
//! `sh9::frame::convert`, so the numbers are those of `sh9 coeffs --json`.

use crate::arrays;
use crate::error::{Error, Result};
use crate::files::{self, EnvInput};
use crate::options::{pixel_policy, resolve_layout, sanitize_image, scan_pixels, Options};
use numpy::PyArrayDyn;
use pyo3::exceptions::PyUserWarning;
use pyo3::prelude::*;
use sh9::{Frame, ImageView, ShCoeffs};
use std::ffi::CString;
use std::path::PathBuf;

/// The result of projecting one map.
pub struct Projected {
    /// Raw L_lm in the requested frame.
    pub coeffs: ShCoeffs,
    pub solid_angle_sum: f64,
}

/// `sh9 coeffs`'s `compute`: project in the probe frame, then change frame.
pub fn compute(
    view: &ImageView,
    layout: &sh9::EnvLayout,
    name: &str,
    frame: Frame,
) -> Result<Projected> {
    let p = sh9::projection::project_detailed(view, layout)
        .map_err(|e| Error::value(format!("{name}: {e}")))?;
    Ok(Projected {
        coeffs: sh9::frame::convert(&p.coeffs, Frame::Probe, frame),
        solid_angle_sum: p.solid_angle_sum,
    })
}

/// Loads and projects one path (file or faces directory).
pub fn project_path(path: &std::path::Path, opts: &Options) -> Result<(EnvInput, Projected)> {
    let input = files::load_env(path, opts)?;
    let p = compute(&input.view(), &input.layout, &input.name, opts.frame)?;
    Ok((input, p))
}

/// Issues each message as a Python `UserWarning`.
pub fn warn_all(py: Python<'_>, warnings: &[String]) -> PyResult<()> {
    let category = py.get_type::<PyUserWarning>();
    for w in warnings {
        let msg = CString::new(w.replace('\0', " ")).unwrap_or_default();
        PyErr::warn(py, &category, &msg, 1)?;
    }
    Ok(())
}

/// Reads an image file (Radiance .hdr, OpenEXR, PFM, PNG, JPEG; the format
/// is found from the content) as linear RGB.
///
/// A directory holding six cube faces named px nx py ny pz nz (any image
/// extension) is read as the six faces stacked top to bottom in that order,
/// the ``"faces"`` layout (shape ``(6F, F, 3)``).
///
/// Returns a float32 array of shape ``(H, W, 3)``, row 0 at the top, values
/// as decoded (radiance in the file's units; 8-bit PNG/JPEG are converted
/// from sRGB to linear; NaN/Inf are kept: ``project`` refuses them).
/// Decoder notes become ``UserWarning``s. Raises ``OSError`` (or
/// ``FileNotFoundError``) when the file cannot be read or decoded.
/// ``max_pixels``: refuse images with more pixels than this before decoding
/// (default 16384 x 8192, a 16k latlong).
#[pyfunction]
#[pyo3(signature = (path, max_pixels=None))]
pub fn load<'py>(
    py: Python<'py>,
    path: PathBuf,
    max_pixels: Option<u64>,
) -> PyResult<Bound<'py, PyArrayDyn<f32>>> {
    let d = py.detach(|| files::decode(&path, max_pixels))?;
    warn_all(py, &d.warnings)?;
    arrays::array_out(py, d.image.data, &[d.image.height, d.image.width, 3])
}

/// The nine RGB lighting coefficients of an environment map held in memory.
///
/// ``image``: linear RGB radiance, shape ``(H, W, 3)``, row 0 at the top. A
/// C-contiguous float32 array is read in place, without a copy; float64 and
/// float16 are converted (one float32 copy). ``layout``: ``"latlong"``,
/// ``"angular"``, ``"mirrorball"``, ``"vcross"``, ``"hcross"``, ``"faces"``;
/// ``None`` detects it from the aspect ratio like ``sh9 coeffs`` (2:1
/// latlong, 3:4 vcross, 4:3 hcross, 1:6 faces, square = Debevec angular
/// probe). ``frame``: ``"probe"`` (RH2001/Debevec light-probe frame: x right,
/// y up, +z = centre of the angular probe = centre column of a latlong) or
/// ``"threejs"`` (X = z_probe, Y = y_probe, Z = x_probe). ``exposure``
/// multiplies the radiance first. NaN/Inf pixels raise ``ValueError`` unless
/// ``sanitize=True`` (then they, and negative pixels, become 0 in a copy;
/// the caller's array is never changed).
///
/// Returns float64 ``(9, 3)``: raw ``L_lm = sum L(texel) Y_lm(dir) dOmega``
/// (RH2001 eq. 10) in the input's radiance unit times steradians; rows
/// L00, L1-1, L10, L11, L2-2, L2-1, L20, L21, L22 (real SH, no
/// Condon-Shortley phase, orthonormal); columns R, G, B. The GIL is
/// released while projecting.
///
/// ``bands``: the number of bands N (degrees l = 0 .. N-1, 1 to 32; default
/// 3, the nine above). Returns ``(N*N, 3)`` rows in the order
/// ``l (l + 1) + m`` (the same convention generalised: z polar, m > 0 with
/// cos(m phi), m < 0 with sin(|m| phi), no Condon-Shortley phase); the
/// first nine are those of ``bands=3`` bit for bit.
#[pyfunction]
#[pyo3(signature = (image, layout=None, frame="probe", exposure=1.0, sanitize=false, bands=3))]
pub fn project<'py>(
    py: Python<'py>,
    image: &Bound<'py, PyAny>,
    layout: Option<&str>,
    frame: &str,
    exposure: f64,
    sanitize: bool,
    bands: usize,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let opts = Options::parse(layout, frame, exposure, sanitize)?;
    if bands != 3 {
        let (ro, w, h) = arrays::read_image(py, image)?;
        let data: &[f32] = ro.as_slice()?;
        let (c, warnings) = py.detach(|| {
            project_slice_with(data, w, h, &opts, |v, l, n| {
                crate::bands::compute(v, l, n, opts.frame, bands)
            })
        })?;
        warn_all(py, &warnings)?;
        return arrays::bands_out(py, &c);
    }
    let (ro, w, h) = arrays::read_image(py, image)?;
    let data: &[f32] = ro.as_slice()?;
    let (p, warnings) = py.detach(|| project_slice(data, w, h, &opts))?;
    warn_all(py, &warnings)?;
    arrays::coeffs_out(py, &p.coeffs)
}

/// `project` on a borrowed buffer: copies only when the policy (sanitize) or
/// the exposure needs to change pixels.
fn project_slice(
    data: &[f32],
    w: usize,
    h: usize,
    opts: &Options,
) -> Result<(Projected, Vec<String>)> {
    project_slice_with(data, w, h, opts, |v, l, n| compute(v, l, n, opts.frame))
}

/// [`project_slice`] with the projection given (nine or N bands, CPU or GPU).
pub(crate) fn project_slice_with<T>(
    data: &[f32],
    w: usize,
    h: usize,
    opts: &Options,
    compute: impl Fn(&ImageView, &sh9::EnvLayout, &str) -> Result<T>,
) -> Result<(T, Vec<String>)> {
    let name = "image";
    let mut warnings = Vec::new();
    let report = scan_pixels(data, w);
    let sanitize = opts.load.pixels == sh9_io::PixelPolicy::Sanitize;
    let fix = pixel_policy(name, &report, sanitize, &mut warnings)?;
    let layout = resolve_layout(name, opts.load.layout, None, w, h)?;
    let p = if fix || opts.load.exposure != 1.0 {
        let mut img = sh9_io::Image::from_data(w, h, data.to_vec()).ok_or_else(|| {
            Error::value(format!(
                "internal: {w}x{h} image with {} floats",
                data.len()
            ))
        })?;
        if fix {
            sanitize_image(name, &mut img, &mut warnings);
        }
        sh9_io::env::apply_exposure(name, &mut img, opts.load.exposure)?;
        let view = ImageView::new(w, h, &img.data).map_err(Error::value)?;
        compute(&view, &layout, name)?
    } else {
        let view = ImageView::new(w, h, data).map_err(Error::value)?;
        compute(&view, &layout, name)?
    };
    Ok((p, warnings))
}

/// The nine RGB lighting coefficients of an environment-map file — the
/// numbers ``sh9 coeffs --json FILE`` prints, from the same code.
///
/// ``path``: an image file (Radiance .hdr, OpenEXR, PFM, PNG, JPEG) or a
/// directory of six cube faces px nx py ny pz nz. ``layout``, ``frame``,
/// ``exposure``, ``sanitize``: as for ``project`` (and the CLI's
/// ``--layout``, ``--frame``, ``--exposure``, ``--sanitize``).
///
/// Returns float64 ``(9, 3)`` raw L_lm (radiance unit x sr) in ``frame``.
/// Raises ``OSError``/``FileNotFoundError`` for files that cannot be read or
/// decoded, ``ValueError`` for a size that fits no layout or NaN/Inf pixels.
/// Decoder notes and negative-pixel notes become ``UserWarning``s. The GIL
/// is released while loading and projecting. ``bands``: as for ``project``
/// (``(N*N, 3)`` for N bands). ``max_pixels``: as for ``load``.
#[pyfunction]
#[pyo3(signature = (path, layout=None, frame="probe", exposure=1.0, sanitize=false, bands=3, max_pixels=None))]
#[allow(clippy::too_many_arguments)]
pub fn project_file<'py>(
    py: Python<'py>,
    path: PathBuf,
    layout: Option<&str>,
    frame: &str,
    exposure: f64,
    sanitize: bool,
    bands: usize,
    max_pixels: Option<u64>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let opts = Options::parse_limited(layout, frame, exposure, sanitize, max_pixels)?;
    if bands != 3 {
        let (input, c) = py.detach(|| -> Result<_> {
            let input = files::load_env(&path, &opts)?;
            let c = crate::bands::compute(
                &input.view(),
                &input.layout,
                &input.name,
                opts.frame,
                bands,
            )?;
            Ok((input, c))
        })?;
        warn_all(py, &input.warnings)?;
        return arrays::bands_out(py, &c);
    }
    let (input, p) = py.detach(|| project_path(&path, &opts))?;
    warn_all(py, &input.warnings)?;
    arrays::coeffs_out(py, &p.coeffs)
}

/// Benchmark helper (not API): times ``repeats`` runs of exactly the Rust
/// work one ``project(image, layout)`` call does after its arguments are
/// parsed (pixel scan, layout, projection, change of frame), inside Rust
/// with the GIL released, and returns the seconds of each run. The
/// difference from timing ``project`` itself is the cost of the Python call
/// (argument parsing, array checks, GIL release, result array); used by
/// benchmarks/python/bench_overhead.py.
#[pyfunction]
#[pyo3(signature = (image, layout=None, repeats=11))]
pub fn _bench_core(
    py: Python<'_>,
    image: &Bound<'_, PyAny>,
    layout: Option<&str>,
    repeats: usize,
) -> PyResult<Vec<f64>> {
    let opts = Options::parse(layout, "probe", 1.0, false)?;
    let (ro, w, h) = arrays::read_image(py, image)?;
    let data: &[f32] = ro.as_slice()?;
    let times = py.detach(|| -> Result<Vec<f64>> {
        (0..repeats.max(1))
            .map(|_| {
                let t = std::time::Instant::now();
                std::hint::black_box(project_slice(data, w, h, &opts)?);
                Ok(t.elapsed().as_secs_f64())
            })
            .collect()
    })?;
    Ok(times)
}
