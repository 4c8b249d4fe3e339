//! Using the coefficients: the 4x4 irradiance matrices, irradiance for
//! normals, irradiance maps in any layout, rotations and changes of frame.

use crate::arrays;
use crate::error::Error;
use crate::options::{parse_frame, parse_layout};
use numpy::{PyArrayDyn, PyArrayMethods};
use pyo3::prelude::*;
use rayon::prelude::*;
use sh9::irrmap::Quantity;
use sh9::layout::{EnvLayout, Layout};
use sh9::{Frame, ShCoeffs};

/// Normals at or below this length are refused: they have no direction.
const MIN_NORMAL_LEN: f64 = 1e-12;

/// The RH2001 eq. 12 irradiance matrices of ``coeffs``.
///
/// ``coeffs``: ``(9, 3)`` raw L_lm (as ``project`` returns). Returns float64
/// ``(3, 4, 4)``: one symmetric matrix ``M`` per channel R, G, B (row-major)
/// with ``E(n) = (x, y, z, 1) M (x, y, z, 1)^T`` the irradiance for a unit
/// normal ``n = (x, y, z)`` in the frame of ``coeffs`` (radiance unit x sr);
/// a Lambertian surface of albedo ``a`` has radiance ``a * E / pi``. These
/// are the matrices of ``sh9 coeffs --json`` (``irradiance_matrices``).
#[pyfunction]
pub fn matrices<'py>(
    py: Python<'py>,
    coeffs: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let c = arrays::coeffs(py, coeffs)?;
    let ms = sh9::matrices(&c);
    let flat: Vec<f64> = ms.iter().flatten().flatten().copied().collect();
    arrays::array_out(py, flat, &[3, 4, 4])
}

/// Unit vector of `v`, or an error for a zero / non-finite one.
pub(crate) fn unit(v: &[f64], i: usize, what: &str) -> Result<[f64; 3], Error> {
    let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if !len.is_finite() || len <= MIN_NORMAL_LEN {
        return Err(Error::value(format!(
            "{what}[{i}] = ({}, {}, {}) has no direction (zero, NaN or infinite)",
            v[0], v[1], v[2]
        )));
    }
    Ok([v[0] / len, v[1] / len, v[2] / len])
}

/// Irradiance for surface normals, by the nine-term sum of RH2001 eq. 8,
/// ``E(n) = sum_lm A_l L_lm Y_lm(n)`` with ``A = (pi, 2 pi/3, pi/4)``.
///
/// ``coeffs``: ``(9, 3)`` raw L_lm. ``normals``: float array of shape
/// ``(..., 3)`` in the frame of ``coeffs``; each is normalised first (a zero
/// or non-finite normal raises ``ValueError``). Returns float64 ``(..., 3)``
/// irradiance E (R, G, B) in the radiance unit of the map times sr (W/m^2
/// for radiance in W/(m^2 sr)); a Lambertian surface of albedo ``a`` has
/// radiance ``a * E / pi``. The GIL is released; large arrays use all cores.
///
/// Any number of bands: ``coeffs`` of shape ``(N*N, 3)`` (``project(...,
/// bands=N)``) use the exact clamped-cosine ``A_l`` of every l
/// (``A_3 = 0``, ``A_4 = -pi/24``, ...; ``clamped_cosine_factors``).
#[pyfunction]
pub fn irradiance<'py>(
    py: Python<'py>,
    coeffs: &Bound<'py, PyAny>,
    normals: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    if let Some(c) = arrays::other_bands(py, coeffs)? {
        return crate::bands::irradiance_bands(py, &c, normals);
    }
    let c = arrays::coeffs(py, coeffs)?;
    let (n, shape) = arrays::vectors(py, normals, "normals")?;
    let ro = n.readonly();
    let data = ro.as_slice()?;
    let out = py.detach(|| -> Result<Vec<f64>, Error> {
        let mut out = vec![0.0; data.len()];
        out.par_chunks_mut(3)
            .zip(data.par_chunks(3))
            .enumerate()
            .with_min_len(4096)
            .try_for_each(|(i, (o, v))| {
                let e = sh9::irradiance(&c, unit(v, i, "normals")?);
                o.copy_from_slice(&e);
                Ok::<(), Error>(())
            })?;
        Ok(out)
    })?;
    arrays::array_out(py, out, &shape)
}

fn layout_of_size(layout: &str, size: usize) -> Result<EnvLayout, Error> {
    let kind = parse_layout(layout)?;
    if size == 0 {
        return Err(Error::value("size must be at least 1"));
    }
    EnvLayout::with_size(kind, size).map_err(Error::value)
}

/// Coefficients given in `frame`, as probe-frame coefficients (the frame
/// every layout maps texels into).
pub(crate) fn to_probe(c: &ShCoeffs, frame: &str) -> Result<ShCoeffs, Error> {
    Ok(sh9::frame::convert(c, parse_frame(frame)?, Frame::Probe))
}

/// An irradiance environment map: E (or E/pi, or the radiance
/// reconstruction) at the direction of every texel, by the core's
/// ``sh9::irrmap`` and ``sh9::sh::map`` (the code of ``sh9 irradiance``).
///
/// ``coeffs``: ``(9, 3)`` raw L_lm in ``frame`` (``"probe"`` or
/// ``"threejs"``), or ``(N*N, 3)`` for any number of bands N
/// (``project(..., bands=N)``; E with the exact ``A_l`` of every l). ``layout``: ``"latlong"``, ``"angular"``,
/// ``"mirrorball"``, ``"vcross"``, ``"hcross"`` or ``"faces"``; ``size``: its
/// characteristic size (a latlong's height, so ``2*size x size``; the side
/// of a square probe; a cube face's edge: vcross ``3*size x 4*size``, hcross
/// ``4*size x 3*size``, faces ``size x 6*size``). Texel directions are those
/// of the layout in the probe frame (see the README's Conventions).
/// ``quantity``: ``"irradiance"`` (E, radiance unit x sr; pi L under a
/// constant environment L), ``"radiance"`` (E / pi: the radiance of a
/// white Lambertian surface, what many engines store) or
/// ``"reconstruction"`` (``sum L_lm Y_lm``: the environment itself as the
/// bands hold it, what ``radiance()`` evaluates at given directions).
///
/// Returns float32 ``(H, W, 3)``, row 0 at the top, 0 in texels that hold
/// no direction (outside a probe's disc, the empty parts of a cross). The
/// GIL is released.
#[pyfunction]
#[pyo3(signature = (coeffs, layout, size, frame="probe", quantity="irradiance"))]
pub fn irradiance_map<'py>(
    py: Python<'py>,
    coeffs: &Bound<'py, PyAny>,
    layout: &str,
    size: usize,
    frame: &str,
    quantity: &str,
) -> PyResult<Bound<'py, PyArrayDyn<f32>>> {
    let other = arrays::other_bands(py, coeffs)?;
    let c = match &other {
        Some(cn) => sh9::sh::rotate::convert_frame(cn, parse_frame(frame)?, Frame::Probe),
        None => sh9::sh::ShN::from_nine(&to_probe(&arrays::coeffs(py, coeffs)?, frame)?),
    };
    let l = layout_of_size(layout, size)?;
    let q = Quantity::from_name(quantity).ok_or_else(|| {
        Error::value(format!(
            "unknown quantity '{quantity}' (expected irradiance, radiance or reconstruction)"
        ))
    })?;
    let (w, h) = (l.width(), l.height());
    // Three bands: sh9::irrmap itself (sh9::sh::map delegates to it).
    let data = py.detach(|| sh9::sh::map::image(&c, &l, q));
    arrays::array_out(py, data, &[h, w, 3])
}

/// Rotates the lighting by ``R``: the coefficients of ``L'(d) = L(R^T d)``,
/// so that light which arrived from direction ``d`` arrives from ``R d``
/// (``sh9::rotation::rotate``, closed form, exact for l <= 2; the rotation
/// of ``sh9 export --rotate-matrix``).
///
/// ``coeffs``: ``(9, 3)`` raw L_lm. ``R``: ``(3, 3)`` rotation matrix in the
/// frame of ``coeffs`` (``rotation_matrix`` builds one from yaw, pitch,
/// roll). Raises ``ValueError`` unless ``R`` is orthogonal to 1e-6 with
/// determinant +1 (a reflection changes handedness: ``convert_frame`` is the
/// way between frames). Returns float64 ``(9, 3)``.
///
/// Any number of bands: ``coeffs`` of shape ``(N*N, 3)`` are rotated by
/// the Ivanic-Ruedenberg recurrences (``sh9::sh::rotate``), same meaning,
/// returning ``(N*N, 3)``.
#[pyfunction]
#[pyo3(name = "rotate", signature = (coeffs, R))]
#[allow(non_snake_case)]
pub fn rotate<'py>(
    py: Python<'py>,
    coeffs: &Bound<'py, PyAny>,
    R: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let other = arrays::other_bands(py, coeffs)?;
    let c = match other {
        Some(_) => ShCoeffs::zero(),
        None => arrays::coeffs(py, coeffs)?,
    };
    let r = arrays::mat3(py, R, "R")?;
    let r = sh9::rotation::from_matrix(
        r.as_flattened()
            .try_into()
            .map_err(|_| Error::value("R: 9 numbers"))?,
    )
    .map_err(|e| Error::value(format!("R: {e}")))?;
    if let Some(cn) = other {
        return crate::bands::rotate_bands(py, &cn, &r);
    }
    arrays::coeffs_out(py, &sh9::rotation::rotate(&c, &r))
}

/// The rotation matrix of yaw, pitch and roll in degrees, the CLI's
/// ``--rotate Y,P,R``: yaw about +y, then pitch about +x, then roll about
/// +z, about the fixed axes of the frame, ``R = Rz(roll) Rx(pitch)
/// Ry(yaw)``; positive angles turn counter-clockwise looking down the axis
/// from its positive end (right-hand rule), so yaw +90 takes +z to +x.
/// Returns float64 ``(3, 3)`` for ``rotate``.
#[pyfunction]
#[pyo3(signature = (yaw=0.0, pitch=0.0, roll=0.0))]
pub fn rotation_matrix(
    py: Python<'_>,
    yaw: f64,
    pitch: f64,
    roll: f64,
) -> PyResult<Bound<'_, PyArrayDyn<f64>>> {
    if ![yaw, pitch, roll].iter().all(|a| a.is_finite()) {
        return Err(Error::value("yaw, pitch and roll must be finite (degrees)").into());
    }
    let r = sh9::rotation::from_yaw_pitch_roll(yaw, pitch, roll);
    arrays::array_out(py, r.as_flattened().to_vec(), &[3, 3])
}

/// Coefficients of the same lighting expressed in another frame.
///
/// ``src``, ``dst``: ``"probe"`` (RH2001/Debevec: x right, y up, +z the
/// angular probe's centre) or ``"threejs"`` (X = z_probe, Y = y_probe,
/// Z = x_probe). Exact. Returns ``(9, 3)``.
#[pyfunction]
pub fn convert_frame<'py>(
    py: Python<'py>,
    coeffs: &Bound<'py, PyAny>,
    src: &str,
    dst: &str,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let c = arrays::coeffs(py, coeffs)?;
    let out = sh9::frame::convert(&c, parse_frame(src)?, parse_frame(dst)?);
    arrays::coeffs_out(py, &out)
}
