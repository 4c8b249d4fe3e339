//! `--bands N` of `sh9 coeffs` (and the commands that read its document):
//! N bands (degrees l = 0 .. N-1, N^2 coefficients per channel) through the
//! core's `sh9::sh`. N = 3 (the default) is the nine-coefficient path,
//! untouched; other N replace the coefficient rows and their names, keep
//! the irradiance matrices of the first nine (l <= 2), report the minimum
//! of E of all N bands (exact up to four, sampled from five on), and add a
//! `bands` field (written for N = 3 too).

use crate::error::{CliError, Result};
use serde_json::{json, Map, Value};
use sh9::sh::{self, ShN};
use sh9::Frame;

/// Parses `--bands`: 1 to 32.
pub fn parse_bands(s: &str) -> std::result::Result<usize, String> {
    let n: usize = s.parse().map_err(|_| {
        format!(
            "'{s}': expected a whole number of bands, 1 to {}",
            sh::MAX_BANDS
        )
    })?;
    sh::check_bands(n).map_err(|e| e.to_string())
}

/// Refuses an engine format that stores nine values when N > 3.
pub fn check_format(bands: usize, format: Option<&str>) -> Result<()> {
    match format {
        Some(f) if bands > 3 => Err(CliError::usage(format!(
            "--format {f} holds nine coefficients (bands l <= 2); --bands {bands} is available with --json, --format json or the table"
        ))),
        _ => Ok(()),
    }
}

/// `sh9 coeffs --bands N` (N != 3) of a loaded map: N bands projected
/// (`sh9::sh::project`, whose first nine are the nine-coefficient values
/// bit for bit), rotated and windowed as N bands (`export::shape_bands`:
/// the automatic window decides on the E of all N bands), in `r.frame`;
/// the nine (`r.coeffs`, for the irradiance matrices) are its first nine
/// and the minimum of E is that of all N bands.
pub fn with_bands(
    mut r: crate::cmd::coeffs::CoeffsResult,
    shape: &crate::cmd::export::ShapeArgs,
    bands: usize,
) -> Result<crate::cmd::coeffs::CoeffsResult> {
    let probe = crate::output::project_bands(&r.input, r.exposure, bands)?;
    let (shaped, mut shaping) =
        crate::cmd::export::shape_bands(&probe, shape).map_err(|e| match e {
            CliError::Runtime(m) => CliError::Runtime(format!("{}: {m}", r.input.name)),
            u => u,
        })?;
    let mut c = sh::rotate::convert_frame(&shaped, Frame::Probe, r.frame);
    if shape.window.is_none() {
        // Without a window the first nine are the nine-coefficient output
        // bit for bit: the same arithmetic, frame round trip included
        // (`export::shape_result`), which differs from `c` by rounding.
        let probe9 = sh9::frame::convert(&r.coeffs, r.frame, Frame::Probe);
        let (shaped9, _) = crate::cmd::export::shape(&probe9, shape)?;
        let nine = sh9::frame::convert(&shaped9, Frame::Probe, r.frame);
        for (o, v) in c.c.iter_mut().zip(nine.c.iter()) {
            *o = *v;
        }
    }
    shaping.min = Some(sh::window::min_irradiance(&c));
    r.coeffs = c.nine();
    r.shaping = shaping;
    r.bands = bands;
    r.high = Some(c);
    Ok(r)
}

/// The basis convention for N bands, in words.
pub fn basis_text(bands: usize) -> String {
    format!(
        "real SH l<={}, no Condon-Shortley phase, orthonormal, z polar: Y_lm = N_lm P_l^|m|(z) cos(m phi) for m>0, sin(|m| phi) for m<0 (phi = atan2(y, x)), index l(l+1)+m; l<=2 as RH2001 eq. 3 (Y00=0.282095, Y1-1=0.488603 y, Y10=0.488603 z, Y11=0.488603 x, ...)",
        bands - 1
    )
}

/// Adds `bands` to a document, and for N != 3 the N-band rows, order and basis.
pub fn extend_document(m: &mut Map<String, Value>, bands: usize, c: Option<&ShN>) {
    m.insert("bands".into(), json!(bands));
    if let Some(c) = c {
        let names: Vec<String> = (0..c.c.len()).map(sh::name).collect();
        m.insert("order".into(), json!(names));
        m.insert("basis".into(), json!(basis_text(bands)));
        m.insert(
            "coefficients".into(),
            Value::Array(c.c.iter().map(|r| json!(r)).collect()),
        );
        m.insert(
            "irradiance_matrices_description".into(),
            json!("of bands l <= 2 only (the first nine coefficients): per channel R,G,B a symmetric 4x4 M (row-major) with E(n) = (x,y,z,1) M (x,y,z,1)^T (RH2001 eq. 11-12)"),
        );
    }
}

/// The coefficient rows of the table: `(name, [r, g, b])`.
pub fn table_rows(nine: &sh9::ShCoeffs, c: Option<&ShN>) -> Vec<(String, [f64; 3])> {
    match c {
        Some(c) => {
            c.c.iter()
                .enumerate()
                .map(|(i, r)| (sh::name(i), *r))
                .collect()
        }
        None => sh9::basis::NAMES
            .iter()
            .zip(nine.c.iter())
            .map(|(n, r)| (n.to_string(), *r))
            .collect(),
    }
}
