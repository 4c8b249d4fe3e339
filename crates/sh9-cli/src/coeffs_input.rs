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

use crate::error::{CliError, Result};
use crate::input::{load_env, EnvArgs};
use sh9::{Frame, ShCoeffs};
use std::path::Path;

/// Coefficients (raw L_lm, probe frame) and what they came from.
pub struct CoeffsInput {
    /// The path, `faces:DIR` or `embedded:...`, for messages and outputs.
    pub name: String,
    pub coeffs: ShCoeffs,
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

/// A coefficients JSON file only (`sh9 render --coeffs`), converted to the
/// probe frame.
// Only `sh9 render` reads it: unused in a binary without the `gpu` feature.
#[cfg_attr(not(feature = "gpu"), allow(dead_code))]
pub fn read_coeffs_file(path: &Path) -> Result<ShCoeffs> {
    let name = path.display().to_string();
    let bytes = read(path)?;
    if !is_json(&bytes) {
        return Err(CliError::runtime(format!(
            "{name}: not a coefficients JSON (for a map use --env {name}; `sh9 coeffs --json MAP > c.json` writes a JSON)"
        )));
    }
    let text = String::from_utf8(bytes).map_err(|_| not_coefficients(&name))?;
    crate::output::read_coeffs_json(&text, &name)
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
/// `sh9 coeffs`.
pub fn load_coeffs(path: Option<&Path>, env: &EnvArgs) -> Result<CoeffsInput> {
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
            return Ok(CoeffsInput {
                coeffs: crate::output::read_coeffs_json(&text, &name)?,
                name,
                warnings: Vec::new(),
            });
        }
    }
    let input = load_env(path, env)?;
    let r = crate::cmd::coeffs::compute(input, Frame::Probe, env.exposure, None)?;
    Ok(CoeffsInput {
        name: r.input.name,
        coeffs: r.coeffs,
        warnings: r.input.warnings,
    })
}
