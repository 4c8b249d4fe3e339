//! The coefficients JSON document (schema `sh9.coeffs/1`), shared by the
//! commands that write or read it. The schema is documented in
//! the README ("The JSON document").

use crate::error::{CliError, Result};
use serde_json::{json, Value};
use sh9::sh::ShN;
use sh9::{basis, Frame, ShCoeffs};

pub const SCHEMA: &str = "sh9.coeffs/1";

/// What a set of nine coefficients means.
pub const VALUES_RAW: &str = "raw L_lm = sum of L * Y_lm * solid angle (input radiance units x sr)";

/// Human text of the basis convention, written into every output.
pub const BASIS_TEXT: &str = "real SH l<=2, no Condon-Shortley phase, orthonormal: Y00=0.282095, Y1-1=0.488603 y, Y10=0.488603 z, Y11=0.488603 x, Y2-2=1.092548 xy, Y2-1=1.092548 yz, Y20=0.315392 (3z^2-1), Y21=1.092548 xz, Y22=0.546274 (x^2-y^2)";

pub fn coeffs_json(c: &ShCoeffs) -> Value {
    Value::Array(c.c.iter().map(|row| json!(row)).collect())
}

pub fn matrices_json(c: &ShCoeffs) -> Value {
    let ms = sh9::matrices(c);
    Value::Array(ms.iter().map(|m| json!(m)).collect())
}

/// Refuses coefficients, or irradiance matrices made from them, that are
/// not finite or beyond 32-bit floats (every engine export, shader, GPU
/// path and map stores f32): the one check before any coefficient output,
/// so no JSON `null`, zero GLSL export or NaN map comes out (issue 10).
/// The core's f64 sums of finite f32 pixels cannot overflow; a GPU's f32
/// sums, or pixels near the f32 limit, can.
pub fn check_coeffs(name: &str, c: &ShCoeffs, exposure: f64) -> Result<()> {
    let ms = sh9::matrices(c);
    let fits = |v: &f64| v.is_finite() && v.abs() <= f64::from(f32::MAX);
    let bad =
        c.c.iter()
            .flatten()
            .chain(ms.iter().flatten().flatten())
            .find(|v| !fits(v));
    match bad {
        None => Ok(()),
        Some(v) => {
            let cause = if exposure != 1.0 {
                format!("--exposure {exposure} makes the sums overflow")
            } else {
                "the pixel sums overflow".to_owned()
            };
            Err(CliError::runtime(format!(
                "{name}: a coefficient or irradiance-matrix value is {}, beyond 32-bit floats: {cause}",
                crate::num::sig(*v, 3)
            )))
        }
    }
}

/// The nine coefficients of a loaded map (probe frame), checked by
/// [`check_coeffs`].
pub fn project(input: &crate::input::EnvInput, exposure: f64) -> Result<ShCoeffs> {
    let c = sh9::project(&input.view(), &input.layout)
        .map_err(|e| CliError::runtime(format!("{}: {e}", input.name)))?;
    check_coeffs(&input.name, &c, exposure)?;
    Ok(c)
}

/// `bands` bands of a loaded map (probe frame): three through [`project`]
/// (the nine-coefficient path, bit for bit); others by `sh9::sh::project`,
/// checked as [`check_coeffs`] checks the nine, every band finite within
/// 32-bit floats.
pub fn project_bands(input: &crate::input::EnvInput, exposure: f64, bands: usize) -> Result<ShN> {
    if bands == 3 {
        return project(input, exposure).map(|c| ShN::from_nine(&c));
    }
    let c = sh9::sh::project(&input.view(), &input.layout, bands)
        .map_err(|e| CliError::runtime(format!("{}: {e}", input.name)))?;
    check_coeffs(&input.name, &c.nine(), exposure)?;
    if let Some(v) =
        c.c.iter()
            .flatten()
            .find(|v| !(v.is_finite() && v.abs() <= f64::from(f32::MAX)))
    {
        return Err(CliError::runtime(format!(
            "{}: a coefficient is {}, beyond 32-bit floats: the pixel sums overflow",
            input.name,
            crate::num::sig(*v, 3)
        )));
    }
    Ok(c)
}

/// The paper-style rows of the nine coefficients and the three 4x4
/// irradiance matrices: the body of every coefficients table.
pub fn coeffs_table(c: &ShCoeffs) -> String {
    let rows: Vec<(String, [f64; 3])> = basis::NAMES
        .iter()
        .zip(c.c.iter())
        .map(|(n, r)| (n.to_string(), *r))
        .collect();
    rows_table(&rows, c)
}

/// Named coefficient rows (any number of bands) and the 4x4 irradiance
/// matrices of `nine` (bands l <= 2).
pub fn rows_table(rows: &[(String, [f64; 3])], nine: &ShCoeffs) -> String {
    use std::fmt::Write as _;
    let mut s = String::new();
    let _ = writeln!(s, "{:>6} {:>12} {:>12} {:>12}", "", "R", "G", "B");
    for (name, v) in rows {
        let _ = writeln!(s, "{name:>6} {:>12.6} {:>12.6} {:>12.6}", v[0], v[1], v[2]);
    }
    let _ = writeln!(
        s,
        "Irradiance matrices (E(n) = n^T M n, n = (x, y, z, 1), RH2001 eq. 12):"
    );
    for (ch, m) in ["R", "G", "B"].iter().zip(sh9::matrices(nine).iter()) {
        for (k, row) in m.iter().enumerate() {
            let lead = if k == 0 { *ch } else { " " };
            let _ = writeln!(
                s,
                "  {lead} [{:>11.6} {:>11.6} {:>11.6} {:>11.6}]",
                row[0], row[1], row[2], row[3]
            );
        }
    }
    s
}

/// The fields every coefficient document carries, besides the per-input ones.
pub fn convention_fields(frame: Frame) -> serde_json::Map<String, Value> {
    let mut m = serde_json::Map::new();
    m.insert("schema".into(), json!(SCHEMA));
    m.insert("sh9_version".into(), json!(env!("CARGO_PKG_VERSION")));
    m.insert("frame".into(), json!(frame.name()));
    m.insert("frame_description".into(), json!(frame.description()));
    m.insert("order".into(), json!(basis::NAMES));
    m.insert("basis".into(), json!(BASIS_TEXT));
    m.insert("values".into(), json!("raw"));
    m.insert("values_description".into(), json!(VALUES_RAW));
    m.insert(
        "irradiance_matrices_description".into(),
        json!("per channel R,G,B a symmetric 4x4 M (row-major) with E(n) = (x,y,z,1) M (x,y,z,1)^T = irradiance for unit normal n in this frame (RH2001 eq. 11-12); surface radiance = albedo * E / pi"),
    );
    m
}

/// Reads a coefficients JSON written by `sh9 coeffs --json` (or any
/// document with `coefficients` as N^2 x 3 numbers), returning the raw L_lm
/// converted to the probe frame. The band count N is the document's
/// `bands` field, checked against the number of rows (and `order`, when
/// present, against sh9's order); a document without `bands` (written
/// before it existed) is N = 3 and must have 9 rows.
pub fn read_coeffs_json(text: &str, name: &str) -> Result<ShN> {
    let v: Value = serde_json::from_str(text)
        .map_err(|e| CliError::runtime(format!("{name}: not valid JSON: {e}")))?;
    let bad = |m: String| CliError::runtime(format!("{name}: {m}"));
    let rows = v
        .get("coefficients")
        .and_then(|c| c.as_array())
        .ok_or_else(|| {
            bad("no 'coefficients' array (N^2 rows of R,G,B; 9 for three bands)".into())
        })?;
    let bands = document_bands(&v, rows.len()).map_err(bad)?;
    if let Some(order) = v.get("order") {
        check_order(order, bands).map_err(bad)?;
    }
    let mut c = ShN::zero(bands).map_err(|e| bad(e.to_string()))?;
    for (i, row) in rows.iter().enumerate() {
        let vals = row
            .as_array()
            .filter(|r| r.len() == 3)
            .ok_or_else(|| bad(format!("coefficient row {i} is not 3 numbers")))?;
        for ch in 0..3 {
            c.c[i][ch] = vals[ch].as_f64().filter(|x| x.is_finite()).ok_or_else(|| {
                bad(format!(
                    "coefficient row {i} channel {ch} is not a finite number"
                ))
            })?;
        }
    }
    if let Some(values) = v.get("values").and_then(|x| x.as_str()) {
        if values != "raw" {
            return Err(bad(format!(
                "holds '{values}' values; sh9 reads raw L_lm (write them with `sh9 coeffs --json`)"
            )));
        }
    }
    let frame = match v.get("frame").and_then(|f| f.as_str()) {
        None => Frame::Probe,
        Some(f) => Frame::from_name(f).ok_or_else(|| bad(format!("unknown frame '{f}'")))?,
    };
    Ok(sh9::sh::rotate::convert_frame(&c, frame, Frame::Probe))
}

/// The band count of a document with `len` coefficient rows.
fn document_bands(v: &Value, len: usize) -> std::result::Result<usize, String> {
    match v.get("bands") {
        None if len == 9 => Ok(3),
        None => Err(format!(
            "'coefficients' has {len} rows; a document without 'bands' holds the nine of three bands (N bands hold N^2 rows, with \"bands\": N)"
        )),
        Some(b) => {
            let n = b
                .as_u64()
                .filter(|n| (1..=sh9::sh::MAX_BANDS as u64).contains(n))
                .ok_or_else(|| {
                    format!(
                        "'bands' is {b}; expected a whole number from 1 to {}",
                        sh9::sh::MAX_BANDS
                    )
                })? as usize;
            if n * n != len {
                return Err(format!(
                    "'bands' is {n} ({} rows) but 'coefficients' has {len} rows",
                    n * n
                ));
            }
            Ok(n)
        }
    }
}

/// `order`, when a document has it, must be sh9's names in sh9's order
/// (index l(l+1)+m), one per row: another order would be read wrongly.
fn check_order(order: &Value, bands: usize) -> std::result::Result<(), String> {
    let names = order
        .as_array()
        .ok_or("'order' is not an array of coefficient names")?;
    if names.len() != bands * bands {
        return Err(format!(
            "'order' names {} coefficients but 'coefficients' has {} rows",
            names.len(),
            bands * bands
        ));
    }
    for (i, n) in names.iter().enumerate() {
        let want = sh9::sh::name(i);
        if n.as_str() != Some(want.as_str()) {
            return Err(format!(
                "'order' has {n} at row {i} where sh9's order (index l(l+1)+m) has {want}"
            ));
        }
    }
    Ok(())
}
