//! Lighting coefficients from the command line, for the commands that take
//! them (`sh9 eval`, `sh9 export`, `sh9 render --coeffs`): a coefficients
//! JSON (`sh9 coeffs --json`, schema sh9.coeffs/1) or an environment map,
//! projected exactly as `sh9 coeffs` projects it (same loading path, same
//! pixel policy, same layout detection).
//!
//! Which one a file is: content that sniffs as an image, or a name with an
//! image extension, or a directory of six faces, is a map; content starting
//! with `{` is a JSON document; anything else is refused with a message
//! saying what is expected. Missing and unreadable files are worded by
//! sh9-io, as for every other subcommand.
//!
//! Any number of bands: a JSON document carries its own band count
//! (`bands`, checked against its rows by `output::read_coeffs_json`); a
//! map is projected onto `--bands N` (default 3, the nine-coefficient
//! path). `--bands` below a document's count keeps its first bands; above
//! it is refused (the document does not hold them).

use crate::error::{CliError, Result};
use crate::input::{load_env, EnvArgs};
use sh9::sh::ShN;
use sh9::{Frame, ShCoeffs};
use std::path::Path;

/// Coefficients (raw L_lm, probe frame) and what they came from.
pub struct CoeffsInput {
    /// The path, `faces:DIR` or `embedded:...`, for messages and outputs.
    pub name: String,
    /// N bands: the document's, or `--bands` of a map (3 by default).
    pub coeffs: ShN,
    /// Warnings of the map's loading (LDR input, negative pixels...).
    pub warnings: Vec<String>,
}

/// The file's bytes, with the wording every subcommand uses for a missing
/// or unreadable file.
fn read(path: &Path) -> Result<Vec<u8>> {
    let name = path.display().to_string();
    Ok(std::fs::read(path).map_err(|e| sh9_io::IoError::from_read(&name, &e))?)
}

fn is_json(bytes: &[u8]) -> bool {
    bytes
        .iter()
        .find(|b| !b.is_ascii_whitespace())
        .is_some_and(|b| *b == b'{')
}

fn not_coefficients(name: &str) -> CliError {
    CliError::runtime(format!(
        "{name}: neither a coefficients JSON (written by `sh9 coeffs --json`) nor an environment map (Radiance HDR, OpenEXR, PFM, PNG, JPEG)"
    ))
}

/// A coefficients JSON file only (`sh9 render --coeffs`, `sh9 fit
/// --prior`), converted to the probe frame: its first nine coefficients
/// (bands l <= 2, what those commands use), and a warning when the
/// document holds more bands than that.
pub fn read_nine_file(path: &Path, what: &str) -> Result<(ShCoeffs, Option<String>)> {
    let name = path.display().to_string();
    let bytes = read(path)?;
    if !is_json(&bytes) {
        return Err(CliError::runtime(format!(
            "{name}: not a coefficients JSON (for a map use --env {name}; `sh9 coeffs --json MAP > c.json` writes a JSON)"
        )));
    }
    let text = String::from_utf8(bytes).map_err(|_| not_coefficients(&name))?;
    let c = crate::output::read_coeffs_json(&text, &name)?;
    let warning = (c.bands() > 3).then(|| {
        format!(
            "{name}: holds {} bands; {what} uses bands l <= 2 (its first nine coefficients)",
            c.bands()
        )
    });
    Ok((c.nine(), warning))
}

/// The map flags were given for a JSON input, where they mean nothing.
fn map_flags_given(env: &EnvArgs) -> Option<&'static str> {
    if env.layout.is_some() {
        Some("--layout")
    } else if env.sanitize {
        Some("--sanitize")
    } else if env.exposure != 1.0 {
        Some("--exposure")
    } else {
        None
    }
}

/// Coefficients of `path`: a JSON document or a map (see the module
/// comment). `None` without `--faces` is the embedded default map, as for
/// `sh9 coeffs`. `bands`: `--bands`, if given.
pub fn load_coeffs(
    path: Option<&Path>,
    env: &EnvArgs,
    bands: Option<usize>,
) -> Result<CoeffsInput> {
    if let Some(p) = path.filter(|p| !p.is_dir()) {
        let name = p.display().to_string();
        let bytes = read(p)?;
        let image =
            sh9_io::Format::sniff(&bytes).is_some() || sh9_io::Format::from_extension(p).is_some();
        if !image {
            if !is_json(&bytes) {
                return Err(not_coefficients(&name));
            }
            if let Some(flag) = map_flags_given(env) {
                return Err(CliError::usage(format!(
                    "{flag} applies to an environment map; {name} is a coefficients JSON"
                )));
            }
            let text = String::from_utf8(bytes).map_err(|_| not_coefficients(&name))?;
            let c = crate::output::read_coeffs_json(&text, &name)?;
            return Ok(CoeffsInput {
                coeffs: with_bands(c, bands, &name)?,
                name,
                warnings: Vec::new(),
            });
        }
    }
    let input = load_env(path, env)?;
    match bands.unwrap_or(3) {
        3 => {
            let r = crate::cmd::coeffs::compute(input, Frame::Probe, env.exposure, None)?;
            Ok(CoeffsInput {
                name: r.input.name,
                coeffs: ShN::from_nine(&r.coeffs),
                warnings: r.input.warnings,
            })
        }
        n => {
            let c = crate::output::project_bands(&input, env.exposure, n)?;
            Ok(CoeffsInput {
                name: input.name,
                coeffs: c,
                warnings: input.warnings,
            })
        }
    }
}

/// A document's coefficients cut to `--bands` (fewer bands: the first
/// ones; more than it holds: refused).
fn with_bands(c: ShN, bands: Option<usize>, name: &str) -> Result<ShN> {
    match bands {
        Some(n) if n > c.bands() => Err(CliError::usage(format!(
            "--bands {n}: {name} holds {} bands (l <= {}); project the map again with --bands {n}",
            c.bands(),
            c.bands() - 1
        ))),
        Some(n) if n < c.bands() => c.with_bands(n).map_err(|e| CliError::usage(e.to_string())),
        _ => Ok(c),
    }
}
