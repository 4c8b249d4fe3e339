//! numpy in and out: the checks and conversions every function applies to
//! its array arguments, and building the result arrays.
//!
//! Images: `(H, W, 3)` linear RGB, row 0 at the top. A C-contiguous native
//! float32 array is read in place (no copy); float64 / float16 (or a
//! non-contiguous or misaligned float32 view) is converted to one contiguous float32 copy
//! first. Anything else is a `ValueError` naming the shape or dtype.

use crate::error::{Error, Result};
use numpy::ndarray::{ArrayD, IxDyn};
use numpy::{
    IntoPyArray, PyArray3, PyArrayDescrMethods, PyArrayDyn, PyArrayMethods, PyReadonlyArray3,
    PyUntypedArray, PyUntypedArrayMethods,
};
use pyo3::prelude::*;
use sh9::frame::Mat3;
use sh9::ShCoeffs;

/// `numpy.asarray(obj)` unless `obj` already is an array.
fn as_ndarray<'py>(
    py: Python<'py>,
    obj: &Bound<'py, PyAny>,
    what: &str,
) -> PyResult<Bound<'py, PyUntypedArray>> {
    if let Ok(a) = obj.cast::<PyUntypedArray>() {
        return Ok(a.clone());
    }
    let np = py.import("numpy")?;
    np.call_method1("asarray", (obj,))
        .ok()
        .and_then(|a| a.cast_into::<PyUntypedArray>().ok())
        // A scalar or an arbitrary object becomes a 0-d array: not an array.
        .filter(|a| a.ndim() > 0)
        .ok_or_else(|| {
            Error::value(format!(
                "{what} must be a numpy array, got {}",
                type_name(obj)
            ))
            .into()
        })
}

fn type_name(obj: &Bound<'_, PyAny>) -> String {
    obj.get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "?".to_owned())
}

fn shape_text(shape: &[usize]) -> String {
    let parts: Vec<String> = shape.iter().map(|d| d.to_string()).collect();
    if parts.len() == 1 {
        format!("({},)", parts[0])
    } else {
        format!("({})", parts.join(", "))
    }
}

fn dtype_text(a: &Bound<'_, PyUntypedArray>) -> String {
    a.dtype()
        .str()
        .map(|s| s.to_string())
        .unwrap_or_else(|_| "?".to_owned())
}

/// A float array (any float width, either byte order) or an error naming
/// the dtype; `ints` also admits integer arrays (coefficients, matrices).
fn check_float(a: &Bound<'_, PyUntypedArray>, what: &str, ints: bool) -> Result<()> {
    let kind = a.dtype().kind();
    let ok = kind == b'f' || (ints && (kind == b'i' || kind == b'u'));
    if ok {
        Ok(())
    } else {
        Err(Error::value(format!(
            "{what} has dtype {}; expected float32 (read without a copy), float64 or float16",
            dtype_text(a)
        )))
    }
}

/// An image argument as a C-contiguous float32 `(H, W, 3)` array: the
/// caller's own array when it already is one, else one converted copy.
pub fn image_f32<'py>(
    py: Python<'py>,
    obj: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray3<f32>>> {
    let a = as_ndarray(py, obj, "image")?;
    let shape = a.shape().to_vec();
    if shape.len() != 3 || shape[2] != 3 {
        return Err(Error::value(format!(
            "image must have shape (H, W, 3) (linear RGB, row 0 at the top), got {}",
            shape_text(&shape)
        ))
        .into());
    }
    if shape[0] == 0 || shape[1] == 0 {
        return Err(Error::value(format!("image is empty: shape {}", shape_text(&shape))).into());
    }
    check_float(&a, "image", false)?;
    let native_f32 = a.dtype().is_equiv_to(&numpy::dtype::<f32>(py));
    let a = if native_f32 && a.is_c_contiguous() && a.is_aligned() {
        a.into_any()
    } else {
        // One aligned, C-ordered float32 copy (`ascontiguousarray` would
        // hand back a misaligned view of a buffer unchanged).
        let np = py.import("numpy")?;
        let kwargs = pyo3::types::PyDict::new(py);
        kwargs.set_item("dtype", "float32")?;
        kwargs.set_item("order", "C")?;
        np.call_method("array", (a,), Some(&kwargs))?
    };
    Ok(a.cast_into::<PyArray3<f32>>()?)
}

/// An image argument read for the core: the float32 `(H, W, 3)` array of
/// [`image_f32`] borrowed read-only, with its width and height. The data is
/// `ro.as_slice()?` for as long as `ro` lives.
pub fn read_image<'py>(
    py: Python<'py>,
    obj: &Bound<'py, PyAny>,
) -> PyResult<(PyReadonlyArray3<'py, f32>, usize, usize)> {
    let arr = image_f32(py, obj)?;
    let (h, w) = (arr.shape()[0], arr.shape()[1]);
    let ro = arr
        .try_readonly()
        .map_err(|e| Error::value(format!("image: cannot read the array: {e}")))?;
    Ok((ro, w, h))
}

/// Any float or integer array as a C-contiguous float64 copy.
pub fn f64_array<'py>(
    py: Python<'py>,
    obj: &Bound<'py, PyAny>,
    what: &str,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let a = as_ndarray(py, obj, what)?;
    check_float(&a, what, true)?;
    let np = py.import("numpy")?;
    let c = np
        .call_method1("ascontiguousarray", (a, "float64"))?
        .cast_into::<PyUntypedArray>()?;
    let c = if c.is_aligned() {
        c.into_any()
    } else {
        let kwargs = pyo3::types::PyDict::new(py);
        kwargs.set_item("dtype", "float64")?;
        kwargs.set_item("order", "C")?;
        np.call_method("array", (c,), Some(&kwargs))?
    };
    Ok(c.cast_into::<PyArrayDyn<f64>>()?)
}

/// `(9, 3)` coefficients, rows in the order L00, L1-1, ..., L22, columns R,
/// G, B; all finite.
pub fn coeffs(py: Python<'_>, obj: &Bound<'_, PyAny>) -> PyResult<ShCoeffs> {
    let a = f64_array(py, obj, "coeffs")?;
    if a.shape() != [9, 3] {
        return Err(Error::value(format!(
            "coeffs must have shape (9, 3) (rows L00, L1-1, L10, L11, L2-2, L2-1, L20, L21, L22; columns R, G, B), got {}",
            shape_text(a.shape())
        ))
        .into());
    }
    let v = a.readonly().as_slice()?.to_vec();
    if v.iter().any(|x| !x.is_finite()) {
        return Err(Error::value("coeffs hold NaN or infinite values").into());
    }
    let mut flat = [0.0; 27];
    flat.copy_from_slice(&v);
    Ok(ShCoeffs::from_flat(&flat))
}

/// `(N*N, 3)` coefficients of N bands (rows in the order `l (l + 1) + m`),
/// all finite.
pub fn coeffs_bands(py: Python<'_>, obj: &Bound<'_, PyAny>) -> PyResult<sh9::sh::ShN> {
    let a = f64_array(py, obj, "coeffs")?;
    let shape = a.shape().to_vec();
    if shape.len() != 2 || shape[1] != 3 {
        return Err(Error::value(format!(
            "coeffs must have shape (N*N, 3) (N bands, rows in the order l(l+1)+m; columns R, G, B), got {}",
            shape_text(&shape)
        ))
        .into());
    }
    let v = a.readonly().as_slice()?.to_vec();
    if v.iter().any(|x| !x.is_finite()) {
        return Err(Error::value("coeffs hold NaN or infinite values").into());
    }
    let rows = v.chunks_exact(3).map(|r| [r[0], r[1], r[2]]).collect();
    sh9::sh::ShN::from_rows(rows).map_err(|e| Error::value(format!("coeffs: {e}")).into())
}

/// `Some` N-band coefficients when `obj` is a `(N*N, 3)` array with
/// `N != 3`: the functions that take any number of bands go on with the
/// nine-coefficient path (and its messages) otherwise.
pub fn other_bands(py: Python<'_>, obj: &Bound<'_, PyAny>) -> PyResult<Option<sh9::sh::ShN>> {
    let a = f64_array(py, obj, "coeffs")?;
    let shape = a.shape();
    let square = |n: usize| {
        let b = (n as f64).sqrt().round() as usize;
        b * b == n
    };
    if shape.len() == 2 && shape[1] == 3 && shape[0] != 9 && square(shape[0]) {
        return coeffs_bands(py, obj).map(Some);
    }
    Ok(None)
}

/// A `(N*N, 3)` float64 array of N-band coefficients.
pub fn bands_out<'py>(py: Python<'py>, c: &sh9::sh::ShN) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let n = c.c.len();
    array_out(py, c.c.iter().flatten().copied().collect(), &[n, 3])
}

/// A 3x3 matrix, finite.
pub fn mat3(py: Python<'_>, obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Mat3> {
    let a = f64_array(py, obj, what)?;
    if a.shape() != [3, 3] {
        return Err(Error::value(format!(
            "{what} must have shape (3, 3), got {}",
            shape_text(a.shape())
        ))
        .into());
    }
    let v = a.readonly().as_slice()?.to_vec();
    if v.iter().any(|x| !x.is_finite()) {
        return Err(Error::value(format!("{what} holds NaN or infinite values")).into());
    }
    Ok(std::array::from_fn(|i| {
        std::array::from_fn(|j| v[3 * i + j])
    }))
}

/// An array of directions `(..., 3)` as float64, with its shape.
pub fn vectors<'py>(
    py: Python<'py>,
    obj: &Bound<'py, PyAny>,
    what: &str,
) -> PyResult<(Bound<'py, PyArrayDyn<f64>>, Vec<usize>)> {
    let a = f64_array(py, obj, what)?;
    let shape = a.shape().to_vec();
    if shape.last() != Some(&3) {
        return Err(Error::value(format!(
            "{what} must have shape (..., 3) (x, y, z last), got {}",
            shape_text(&shape)
        ))
        .into());
    }
    Ok((a, shape))
}

/// One number (for all three channels) or three (R, G, B): a Python
/// number, a sequence or an array.
pub fn rgb(py: Python<'_>, a: &Bound<'_, PyAny>, what: &str) -> PyResult<[f64; 3]> {
    if let Ok(v) = a.extract::<f64>() {
        return Ok([v; 3]);
    }
    let v = f64_array(py, a, what)?;
    let data = v.readonly().as_slice()?.to_vec();
    match (v.shape(), data.as_slice()) {
        ([1], [g]) => Ok([*g; 3]),
        ([3], [r, g, b]) => Ok([*r, *g, *b]),
        (shape, _) => Err(Error::value(format!(
            "{what} must be one number or three (R, G, B), got shape {shape:?}"
        ))
        .into()),
    }
}

/// A `(9, 3)` float64 array of coefficients.
pub fn coeffs_out<'py>(py: Python<'py>, c: &ShCoeffs) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    array_out(py, c.to_flat().to_vec(), &[9, 3])
}

/// A float array of `shape` from row-major data of matching length.
pub fn array_out<'py, T: numpy::Element>(
    py: Python<'py>,
    data: Vec<T>,
    shape: &[usize],
) -> PyResult<Bound<'py, PyArrayDyn<T>>> {
    let a = ArrayD::from_shape_vec(IxDyn(shape), data)
        .map_err(|e| Error::value(format!("internal: result shape {}: {e}", shape_text(shape))))?;
    Ok(a.into_pyarray(py))
}
