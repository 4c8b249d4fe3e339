//! Any number of bands (`sh9::sh`): projection, irradiance, the radiance
//! reconstruction and rotation for `(N*N, 3)` coefficient arrays.

use crate::arrays;
use crate::error::{Error, Result};
use crate::lighting::unit;
use numpy::{PyArrayDyn, PyArrayMethods};
use pyo3::prelude::*;
use rayon::prelude::*;
use sh9::sh::{self, irradiance::Evaluator, ShN};
use sh9::{Frame, ImageView};

/// `N` bands of one map in `frame` (the nine-band path's first nine).
pub fn compute(
    view: &ImageView,
    layout: &sh9::EnvLayout,
    name: &str,
    frame: Frame,
    bands: usize,
) -> Result<ShN> {
    let c = sh::project(view, layout, bands).map_err(|e| Error::value(format!("{name}: {e}")))?;
    Ok(sh::rotate::convert_frame(&c, Frame::Probe, frame))
}

/// `sum c_lm Y_lm(d)` (optionally after `A_l`) at every direction of `dirs`.
fn eval_at<'py>(
    py: Python<'py>,
    c: ShN,
    dirs: &Bound<'py, PyAny>,
    what: &'static str,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let (n, shape) = arrays::vectors(py, dirs, what)?;
    let ro = n.readonly();
    let data = ro.as_slice()?;
    let out = py.detach(|| -> Result<Vec<f64>> {
        let mut out = vec![0.0; data.len()];
        out.par_chunks_mut(3 * 1024)
            .zip(data.par_chunks(3 * 1024))
            .enumerate()
            .try_for_each(|(b, (o, v))| {
                let mut ev = Evaluator::new(c.bands());
                for (k, (oo, vv)) in o.chunks_exact_mut(3).zip(v.chunks_exact(3)).enumerate() {
                    oo.copy_from_slice(&ev.eval(&c, unit(vv, b * 1024 + k, what)?));
                }
                Ok::<(), Error>(())
            })?;
        Ok(out)
    })?;
    arrays::array_out(py, out, &shape)
}

/// `irradiance` for N-band coefficients: `E(n) = sum A_l L_lm Y_lm(n)`
/// with the exact `A_l` of every l (`sh9::sh::irradiance`).
pub fn irradiance_bands<'py>(
    py: Python<'py>,
    c: &ShN,
    normals: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    eval_at(py, sh::irradiance::irradiance_coeffs(c), normals, "normals")
}

/// The band-limited radiance ``L(d) = sum_lm L_lm Y_lm(d)``: the
/// environment as its coefficients reconstruct it (not irradiance).
///
/// ``coeffs``: ``(N*N, 3)`` raw L_lm of any number of bands N (``(9, 3)``
/// for the nine), as ``project(..., bands=N)`` returns. ``directions``:
/// ``(..., 3)`` in the frame of ``coeffs``, each normalised first (a zero
/// or non-finite one raises ``ValueError``). Returns float64 ``(..., 3)``
/// in the map's radiance unit. The GIL is released.
#[pyfunction]
pub fn radiance<'py>(
    py: Python<'py>,
    coeffs: &Bound<'py, PyAny>,
    directions: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let c = arrays::coeffs_bands(py, coeffs)?;
    eval_at(py, c, directions, "directions")
}

/// `rotate` for N-band coefficients (Ivanic-Ruedenberg, `sh9::sh::rotate`);
/// `r` already checked.
pub fn rotate_bands<'py>(
    py: Python<'py>,
    c: &ShN,
    r: &sh9::frame::Mat3,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    arrays::bands_out(py, &sh::rotate::rotate(c, r))
}

/// The clamped-cosine factors ``A_l`` for ``l = 0 .. bands-1``, float64
/// ``(bands,)``: irradiance coefficients are ``E_lm = A_l L_lm`` for the
/// ``(N*N, 3)`` raw coefficients of ``project(..., bands=N)`` (``(9, 3)``
/// for three bands). Exact for every l by Funk-Hecke: ``A_0 = pi``,
/// ``A_1 = 2 pi/3``, ``A_l = 0`` for odd l > 1, and for even l
/// ``2 pi (-1)^(l/2+1) (l-1)!!/l!! / ((l-1)(l+2))`` (``A_2 = pi/4``,
/// ``A_4 = -pi/24``), derived in ``sh9::sh::irradiance``.
#[pyfunction]
pub fn clamped_cosine_factors(
    py: Python<'_>,
    bands: usize,
) -> PyResult<Bound<'_, PyArrayDyn<f64>>> {
    sh::check_bands(bands).map_err(|e| Error::value(e.to_string()))?;
    arrays::array_out(py, (0..bands).map(sh::irradiance::a_l).collect(), &[bands])
}
