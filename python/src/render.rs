//! `render_sphere`: a diffuse sphere lit by the nine coefficients, on the
//! CPU, for figures.

use crate::arrays;
use crate::error::Error;
use crate::lighting::to_probe;
use numpy::PyArrayDyn;
use pyo3::prelude::*;
use rayon::prelude::*;
use std::f64::consts::PI;

/// The albedo of the CLI's sphere, used when none is given.
const DEFAULT_ALBEDO: f64 = 0.8;

/// Albedo: `None` (0.8), one number, or three (R, G, B); finite and >= 0.
fn albedo_of(py: Python<'_>, a: Option<&Bound<'_, PyAny>>) -> PyResult<[f64; 3]> {
    let rgb = match a {
        None => [DEFAULT_ALBEDO; 3],
        Some(a) => arrays::rgb(py, a, "albedo")?,
    };
    if rgb.iter().any(|a| !a.is_finite() || *a < 0.0) {
        return Err(Error::value(format!("albedo must be finite and >= 0, got {rgb:?}")).into());
    }
    Ok(rgb)
}

/// A Lambertian sphere lit by ``coeffs``, seen orthographically.
///
/// The view is ``sh9 render``'s default camera: it looks towards the map's
/// centre +z (x right, y up in the image), so it sees the side of the
/// sphere that faces -z and the centre pixel shows the normal -z (README,
/// "Rendering frame"). Pixel ``(i, j)`` (row ``i`` from the top) has
/// ``u = (2 (j + 0.5) / size) - 1``, ``v = 1 - 2 (i + 0.5) / size``; inside
/// the disc ``u^2 + v^2 <= 1`` its normal is ``(u, v, -sqrt(1 - u^2 - v^2))``.
///
/// ``coeffs``: ``(9, 3)`` raw L_lm in ``frame`` (``"probe"`` or
/// ``"threejs"``; the view is defined in the probe frame). ``size``: image
/// side in pixels. ``albedo``: a number or an (R, G, B) triple (``None``:
/// 0.8, the albedo of the CLI's sphere).
///
/// Returns float32 ``(size, size, 4)``: linear RGB radiance
/// ``albedo * E(n) / pi`` (E by RH2001 eq. 8) and alpha 1 inside the disc;
/// RGBA 0 (transparent) outside. No antialiasing, no tone mapping. The GIL
/// is released.
#[pyfunction]
#[pyo3(signature = (coeffs, size=256, albedo=None, frame="probe"))]
pub fn render_sphere<'py>(
    py: Python<'py>,
    coeffs: &Bound<'py, PyAny>,
    size: usize,
    albedo: Option<&Bound<'py, PyAny>>,
    frame: &str,
) -> PyResult<Bound<'py, PyArrayDyn<f32>>> {
    let c = to_probe(&arrays::coeffs(py, coeffs)?, frame)?;
    let albedo = albedo_of(py, albedo)?;
    if size == 0 || size > 16384 {
        return Err(Error::value(format!("size must be 1 to 16384 pixels, got {size}")).into());
    }
    let data = py.detach(|| {
        let mut data = vec![0.0f32; 4 * size * size];
        data.par_chunks_mut(4 * size)
            .enumerate()
            .for_each(|(i, row)| {
                let v = 1.0 - 2.0 * (i as f64 + 0.5) / size as f64;
                for j in 0..size {
                    let u = 2.0 * (j as f64 + 0.5) / size as f64 - 1.0;
                    let r2 = u * u + v * v;
                    if r2 > 1.0 {
                        continue;
                    }
                    // Towards the camera (scene +Z) in the probe frame.
                    let n = sh9::frame::probe_from_scene([u, v, (1.0 - r2).sqrt()]);
                    let e = sh9::irradiance(&c, n);
                    let px = &mut row[4 * j..4 * j + 4];
                    for ch in 0..3 {
                        px[ch] = (albedo[ch] * e[ch] / PI) as f32;
                    }
                    px[3] = 1.0;
                }
            });
        data
    });
    arrays::array_out(py, data, &[size, size, 4])
}
