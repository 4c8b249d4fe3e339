//! The options shared by every projecting call, with the CLI's rules
//! (`sh9 coeffs`, crates/sh9-cli/src/input.rs): layout names and detection
//! (a square image is a Debevec angular probe unless told otherwise), frame
//! names, exposure, and the NaN/Inf / negative pixel policy.

use crate::error::{Error, Result};
use sh9::layout::{EnvLayout, LayoutKind};
use sh9::Frame;
use sh9_io::{Image, PixelReport};

/// What the caller asked for, parsed and checked.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    pub layout: Option<LayoutKind>,
    pub frame: Frame,
    pub exposure: f64,
    pub sanitize: bool,
}

impl Options {
    pub fn parse(layout: Option<&str>, frame: &str, exposure: f64, sanitize: bool) -> Result<Self> {
        if !exposure.is_finite() || exposure <= 0.0 {
            return Err(Error::value(format!(
                "exposure must be a positive number, got {exposure}"
            )));
        }
        Ok(Options {
            layout: layout.map(parse_layout).transpose()?,
            frame: parse_frame(frame)?,
            exposure,
            sanitize,
        })
    }
}

pub fn parse_layout(s: &str) -> Result<LayoutKind> {
    s.parse::<LayoutKind>()
        .map_err(|e| Error::value(e.to_string()))
}

pub fn parse_frame(s: &str) -> Result<Frame> {
    Frame::from_name(s)
        .ok_or_else(|| Error::value(format!("unknown frame '{s}' (expected probe or threejs)")))
}

/// The layout of a `width x height` image: the one asked for, else the one
/// the input forces (six faces), else detected from the aspect ratio exactly
/// as `sh9 coeffs` does.
pub fn resolve_layout(
    name: &str,
    asked: Option<LayoutKind>,
    forced: Option<LayoutKind>,
    width: usize,
    height: usize,
) -> Result<EnvLayout> {
    let kind = match (asked, forced) {
        (Some(k), Some(f)) if k != f => {
            return Err(Error::value(format!(
                "{name}: six faces are layout 'faces', not '{}'",
                k.name()
            )))
        }
        (Some(k), _) => k,
        (None, Some(f)) => f,
        (None, None) => LayoutKind::detect(width, height, LayoutKind::Angular).map_err(|e| {
            let hint = match e {
                sh9::Error::UnknownLayout { .. } => "; pass layout=",
                _ => "",
            };
            Error::value(format!("{name}: {e}{hint}"))
        })?,
    };
    EnvLayout::new(kind, width, height).map_err(|e| Error::value(format!("{name}: {e}")))
}

/// The CLI's pixel policy on a report of the image: NaN/Inf pixels are
/// refused unless `sanitize`; negative pixels are a warning (clamped with
/// `sanitize`). Returns whether the image must be sanitized.
pub fn pixel_policy(
    name: &str,
    report: &PixelReport,
    sanitize: bool,
    warnings: &mut Vec<String>,
) -> Result<bool> {
    if report.nonfinite > 0 && !sanitize {
        let (x, y) = report.first_nonfinite.unwrap_or((0, 0));
        return Err(Error::value(format!(
            "{name}: {} pixel(s) are NaN or infinite, the first at x={x} y={y}; pass sanitize=True to replace them with 0",
            report.nonfinite
        )));
    }
    if sanitize && !report.is_clean() {
        return Ok(true);
    }
    if report.negative > 0 {
        let (x, y) = report.first_negative.unwrap_or((0, 0));
        warnings.push(format!(
            "{name}: {} pixel(s) have negative values (first at x={x} y={y}); kept as they are, sanitize=True clamps them to 0",
            report.negative
        ));
    }
    Ok(false)
}

/// Sanitizes an owned image (`sh9_io::sanitize`) and records what changed,
/// with the CLI's wording.
pub fn sanitize_image(name: &str, image: &mut Image, warnings: &mut Vec<String>) {
    warnings.extend(sh9_io::sanitize(image).sanitize_notes(name));
}

/// [`sh9_io::check_pixels`] on a borrowed buffer (no copy of the caller's
/// array): the same counts, pixel by pixel, row-major.
pub fn scan_pixels(data: &[f32], width: usize) -> PixelReport {
    let w = width.max(1);
    let mut r = PixelReport::default();
    for (i, px) in data.chunks_exact(3).enumerate() {
        if px.iter().any(|v| !v.is_finite()) {
            r.nonfinite += 1;
            r.first_nonfinite.get_or_insert((i % w, i / w));
        } else if px.iter().any(|&v| v < 0.0) {
            r.negative += 1;
            r.first_negative.get_or_insert((i % w, i / w));
        }
    }
    r
}
