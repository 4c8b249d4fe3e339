//! `fit`: lighting from an image of a diffuse object (`sh9::fit`, the
//! estimator behind `sh9 fit`; docs/fit.md).

use crate::arrays;
use crate::error::Error;
use numpy::{PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sh9::fit::{
    self as core, Albedo, Circle, FitOptions, PixelPolicy, Robust, SphereCamera, Tikhonov,
};
use sh9::{ImageView, ShCoeffs};

fn value(e: core::FitError) -> PyErr {
    Error::value(e.to_string()).into()
}

/// `(H, W)` truthy mask as booleans.
fn mask_of(py: Python<'_>, obj: &Bound<'_, PyAny>, w: usize, h: usize) -> PyResult<Vec<bool>> {
    let np = py.import("numpy")?;
    let b = np
        .call_method1("asarray", (obj,))?
        .call_method1("astype", ("float64",))?;
    let a = arrays::f64_array(py, &b, "mask")?;
    if a.shape() != [h, w] {
        return Err(Error::value(format!(
            "mask must have shape ({h}, {w}) like the image, got {:?}",
            a.shape()
        ))
        .into());
    }
    Ok(a.readonly().as_slice()?.iter().map(|&v| v != 0.0).collect())
}

fn options(
    py: Python<'_>,
    albedo: Option<&Bound<'_, PyAny>>,
    robust: Option<f64>,
    regularize: Option<f64>,
    prior: Option<&Bound<'_, PyAny>>,
) -> PyResult<FitOptions> {
    let tikhonov = match regularize {
        None => None,
        Some(lambda) => Some(Tikhonov {
            lambda,
            prior: prior
                .map(|p| arrays::coeffs(py, p))
                .transpose()?
                .unwrap_or(ShCoeffs::zero()),
        }),
    };
    let o = FitOptions {
        albedo: albedo
            .map(|a| arrays::rgb(py, a, "albedo"))
            .transpose()?
            .map_or(Albedo::Unknown, Albedo::Known),
        robust: robust.map(|k| Robust { k }),
        tikhonov,
        ..Default::default()
    };
    o.validate().map_err(value)?;
    Ok(o)
}

/// Lighting from an image of a diffuse object of known shape: the nine
/// raw ``L_lm`` per channel by weighted least squares on
/// ``B = albedo / pi * sum A_l L_lm Y_lm(n)`` (docs/fit.md).
///
/// ``image``: ``(H, W, 3)`` linear radiance. ``normals``: ``(H, W, 3)``
/// signed unit normals (zero = no surface), the coefficients come out in
/// their frame; or ``None`` for a sphere image: ``circle=(x, y, r)`` in
/// pixels (default: the circle of ``mask`` or of the non-black pixels),
/// ``fov`` in degrees for a perspective camera (default orthographic),
/// ``rim`` pixels left out along the outline; the frame is then the probe
/// frame as ``sh9 render``'s default camera sees it (x right, y up in the
/// image, +z the direction the camera looks: the visible side faces -z, as
/// in ``render_sphere``). ``mask``: ``(H, W)``,
/// non-zero = use. ``albedo``: a number or ``(R, G, B)`` in (0, 1]; ``None``
/// fits the lighting of a white surface. ``robust``: the Huber threshold
/// ``k`` (``True`` = 1.345) for highlights and occluders. ``regularize``:
/// Tikhonov lambda toward ``prior`` ((9, 3), default zero). ``clip``:
/// pixels with a channel at or above it are left out; ``black``: pixels
/// with every channel at or below it are.
///
/// Returns a dict: ``coefficients`` and ``standard_errors`` (9, 3),
/// ``condition_number``, ``singular_values`` (9,), ``singular_vectors``
/// (9, 9; rows are combinations of L00..L22), ``residual_rms``,
/// ``relative_rms``, ``sigma`` (3,), ``used``, ``excluded`` (dict by
/// reason), ``solid_angle``, ``albedo_known``. Raises ``ValueError`` with
/// the CLI's one-line messages. The GIL is released during the fit.
#[pyfunction]
#[pyo3(signature = (image, normals=None, mask=None, albedo=None, *, circle=None, fov=None, rim=1.0, robust=None, regularize=None, prior=None, clip=None, black=0.0))]
#[allow(clippy::too_many_arguments)]
pub fn fit<'py>(
    py: Python<'py>,
    image: &Bound<'py, PyAny>,
    normals: Option<&Bound<'py, PyAny>>,
    mask: Option<&Bound<'py, PyAny>>,
    albedo: Option<&Bound<'py, PyAny>>,
    circle: Option<(f64, f64, f64)>,
    fov: Option<f64>,
    rim: f64,
    robust: Option<&Bound<'py, PyAny>>,
    regularize: Option<f64>,
    prior: Option<&Bound<'py, PyAny>>,
    clip: Option<f64>,
    black: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let k = match robust {
        None => None,
        Some(r) if r.is_instance_of::<pyo3::types::PyBool>() => {
            r.extract::<bool>()?.then_some(1.345)
        }
        Some(r) => Some(r.extract::<f64>()?),
    };
    let opts = options(py, albedo, k, regularize, prior)?;
    let (ro, w, h) = arrays::read_image(py, image)?;
    let data: &[f32] = ro.as_slice()?;
    let mask = mask.map(|m| mask_of(py, m, w, h)).transpose()?;
    let policy = PixelPolicy {
        clip: clip.unwrap_or(f64::INFINITY),
        black,
    };
    let nbuf = normals.map(|n| arrays::image_f32(py, n)).transpose()?;
    let nro = nbuf
        .as_ref()
        .map(|n| n.try_readonly())
        .transpose()
        .map_err(|e| Error::value(format!("normals: cannot read the array: {e}")))?;
    let ndata: Option<(&[f32], usize, usize)> = match (&nro, &nbuf) {
        (Some(r), Some(b)) => Some((r.as_slice()?, b.shape()[1], b.shape()[0])),
        _ => None,
    };
    let result = py.detach(|| -> Result<(core::SampleSet, core::Fit), core::FitError> {
        let img = ImageView {
            width: w,
            height: h,
            data,
        };
        let set = match ndata {
            Some((nd, nw, nh)) => core::buffer_samples(
                &img,
                &ImageView {
                    width: nw,
                    height: nh,
                    data: nd,
                },
                mask.as_deref(),
                &policy,
            )?,
            None => {
                let c = match circle {
                    Some((cx, cy, r)) => Some(Circle { cx, cy, r }),
                    None => mask
                        .as_deref()
                        .and_then(|m| core::circle_from_mask(m, w))
                        .or_else(|| core::circle_from_image(&img, black)),
                }
                .ok_or(core::FitError::BadParameter {
                    name: "circle",
                    reason: "no ball found (no pixel above the black level); give circle=(x, y, r)"
                        .into(),
                })?;
                let cam = fov.map_or(SphereCamera::Orthographic, |f| SphereCamera::Perspective {
                    fov_y_deg: f,
                });
                let g = core::SphereGeometry::new(c, cam, w, h)?;
                core::sphere_samples(&img, &g, mask.as_deref(), rim, &policy)?
            }
        };
        let f = core::fit(&set.samples, &opts)?;
        Ok((set, f))
    });
    let (set, f) = result.map_err(value)?;
    let d = PyDict::new(py);
    d.set_item("coefficients", arrays::coeffs_out(py, &f.coeffs)?)?;
    d.set_item("standard_errors", arrays::coeffs_out(py, &f.std_errors)?)?;
    let c = &f.conditioning;
    d.set_item("condition_number", c.condition)?;
    d.set_item(
        "singular_values",
        arrays::array_out(py, c.singular_values.to_vec(), &[9])?,
    )?;
    d.set_item(
        "singular_vectors",
        arrays::array_out(
            py,
            c.singular_vectors.iter().flatten().copied().collect(),
            &[9, 9],
        )?,
    )?;
    d.set_item("solid_angle", c.solid_angle)?;
    let r = &f.residuals;
    d.set_item("residual_rms", arrays::array_out(py, r.rms.to_vec(), &[3])?)?;
    d.set_item(
        "relative_rms",
        arrays::array_out(py, r.relative_rms.to_vec(), &[3])?,
    )?;
    d.set_item("sigma", arrays::array_out(py, r.sigma.to_vec(), &[3])?)?;
    d.set_item("used", f.used)?;
    let ex = PyDict::new(py);
    let e = set.excluded;
    for (k, v) in [
        ("off_surface_or_masked", e.masked),
        ("clipped", e.clipped),
        ("black", e.black),
        ("nonfinite", e.nonfinite),
        ("other", e.other),
    ] {
        ex.set_item(k, v)?;
    }
    d.set_item("excluded", ex)?;
    d.set_item("albedo_known", matches!(opts.albedo, Albedo::Known(_)))?;
    Ok(d)
}
