//! `reference_irradiance`: the brute-force irradiance integral of a map
//! (`sh9::reference`), the "standard method" RH2001 compares against.

use crate::arrays;
use crate::background;
use crate::error::{Error, Result};
use crate::lighting::unit;
use crate::options::{parse_frame, pixel_policy, resolve_layout, sanitize_image, scan_pixels};
use crate::project::warn_all;
use numpy::{PyArrayDyn, PyArrayMethods};
use pyo3::prelude::*;
use sh9::frame::{mat3_mul_vec, transpose};
use sh9::reference::Source;
use sh9::ImageView;
use std::sync::atomic::Ordering;

/// Irradiance by brute force: for each normal n, the sum over every texel t
/// of the map of ``L(t) max(n . l_t, 0) dOmega_t`` (texel-centre direction
/// ``l_t``, exact texel solid angle), ``sh9::reference``: the ground truth
/// that ``irradiance(project(image), normals)`` approximates. Latlong and
/// cube maps are summed row by row, O(T H) for T normals and H rows (each
/// row's part is a few prefix-sum differences over one run of columns, in
/// float64: rounding below about 1e-11 of ``sum |L| dOmega``); disc layouts
/// tile by tile (a tile of 8x8 texels wholly on one side of ``n . l = 0``
/// is one dot product with its float64 sum; the tiles the great circle
/// crosses texel by texel in float32 lanes: rounding below 1.2e-6 of
/// ``sum |L| dOmega``), about O(T sqrt S) for S texels.
///
/// ``image``: ``(H, W, 3)`` linear RGB (as for ``project``: float32 read in
/// place, float64/float16 converted; NaN/Inf refused unless
/// ``sanitize=True``). ``layout``: a layout name or ``None`` to detect it.
/// ``normals``: ``(..., 3)``, normalised first, in ``frame`` (``"probe"``
/// default, or ``"threejs"``). Returns float64 ``(..., 3)`` irradiance E
/// (radiance unit x sr). On the texel-by-texel path sums are formed in
/// float32 per block and float64 across blocks (relative rounding below
/// about 4e-6 of ``sum L dOmega``).
/// The GIL is released; Ctrl-C stops it (``KeyboardInterrupt``).
#[pyfunction]
#[pyo3(signature = (image, layout, normals, frame="probe", sanitize=false))]
pub fn reference_irradiance<'py>(
    py: Python<'py>,
    image: &Bound<'py, PyAny>,
    layout: Option<&str>,
    normals: &Bound<'py, PyAny>,
    frame: &str,
    sanitize: bool,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let kind = layout.map(crate::options::parse_layout).transpose()?;
    let to_probe = transpose(&parse_frame(frame)?.from_probe());
    let (ro, w, h) = arrays::read_image(py, image)?;
    let data: &[f32] = ro.as_slice()?;
    let (n, shape) = arrays::vectors(py, normals, "normals")?;
    let nro = n.readonly();
    let nd = nro.as_slice()?;
    let name = "image";
    let mut warnings = Vec::new();
    let prep = py.detach(|| -> Result<(Source, Vec<[f64; 3]>)> {
        let dirs = nd
            .chunks_exact(3)
            .enumerate()
            .map(|(i, v)| unit(v, i, "normals").map(|d| mat3_mul_vec(&to_probe, d)))
            .collect::<Result<Vec<_>>>()?;
        let report = scan_pixels(data, w);
        let fix = pixel_policy(name, &report, sanitize, &mut warnings)?;
        let layout = resolve_layout(name, kind, None, w, h)?;
        let texels = if fix {
            let mut img = sh9_io::Image::from_data(w, h, data.to_vec())
                .ok_or_else(|| Error::value("internal: image size"))?;
            sanitize_image(name, &mut img, &mut warnings);
            Source::from_image(
                &ImageView::new(w, h, &img.data).map_err(Error::value)?,
                &layout,
            )
        } else {
            Source::from_image(&ImageView::new(w, h, data).map_err(Error::value)?, &layout)
        }
        .map_err(Error::value)?;
        Ok((texels, dirs))
    })?;
    warn_all(py, &warnings)?;
    let (texels, dirs) = prep;
    let e = background::run(
        py,
        |cancel| texels.irradiance_at_with(&dirs, &|_| !cancel.load(Ordering::Relaxed)),
        |_, _| Ok(()),
    )?;
    // Cancelled only on Ctrl-C, which `run` has already raised.
    let e = e.map_err(|_| Error::value("cancelled"))?;
    let flat: Vec<f64> = e.into_iter().flatten().collect();
    arrays::array_out(py, flat, &shape)
}
