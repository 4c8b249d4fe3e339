//! `--bands N` of `sh9 coeffs` (and the commands that read its document):
//! N bands (degrees l = 0 .. N-1, N^2 coefficients per channel) through the
//! core's `sh9::sh`. N = 3 (the default) is the nine-coefficient path,
//! untouched; other N replace the coefficient rows and their names, keep
//! the l <= 2 reports (irradiance matrices, minimum of E) of the first nine,
//! and add a `bands` field (written for N = 3 too).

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

/// The N-band coefficients of a map in `frame`, with l <= 2 replaced by
/// `nine` (the nine-coefficient result after its rotation and window) and
/// the higher bands turned and windowed the same way.
pub fn project(
    input: &crate::input::EnvInput,
    frame: Frame,
    bands: usize,
    nine: &sh9::ShCoeffs,
    shaping: &crate::cmd::export::Shaping,
    rotation: Option<sh9::frame::Mat3>,
) -> Result<ShN> {
    let probe = sh::project(&input.view(), &input.layout, bands)
        .map_err(|e| CliError::runtime(format!("{}: {e}", input.name)))?;
    let mut c = match rotation {
        Some(r) => sh::rotate::rotate(&probe, &r),
        None => probe,
    };
    if let Some(w) = &shaping.window {
        if let Some(cut) = w.cutoff {
            c = sh::window::apply(&c, w.family, cut);
        }
    }
    let mut c = sh::rotate::convert_frame(&c, Frame::Probe, frame);
    for (o, v) in c.c.iter_mut().zip(nine.c.iter()) {
        *o = *v;
    }
    Ok(c)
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

/// N-band coefficients of a map for `sh9 eval --bands N`, in `frame`
/// (probe-frame directions are turned into `frame` by the caller's flag).
/// A coefficients JSON holds nine values and is refused.
pub fn map_coeffs(
    path: Option<&std::path::Path>,
    env: &crate::input::EnvArgs,
    bands: usize,
    frame: Frame,
) -> Result<(ShN, Vec<String>)> {
    if let Some(p) = path.filter(|p| !p.is_dir()) {
        if sh9_io::Format::from_extension(p).is_none()
            && p.extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("json"))
        {
            return Err(CliError::usage(format!(
                "--bands {bands} evaluates an environment map; {} is a coefficients JSON of nine values",
                p.display()
            )));
        }
    }
    let input = crate::input::load_env(path, env)?;
    let c = sh::project(&input.view(), &input.layout, bands)
        .map_err(|e| CliError::runtime(format!("{}: {e}", input.name)))?;
    Ok((
        sh::rotate::convert_frame(&c, Frame::Probe, frame),
        input.warnings,
    ))
}
