//! The options shared by every projecting call, parsed into the one loading
//! API's options (`sh9_io::env`, the same code `sh9 coeffs` calls): layout
//! and frame names, exposure, the pixel policy, the pixel limit. The policy
//! itself lives in sh9-io; this file only words its hints as keywords.

use crate::error::{Error, Result};
use sh9::layout::LayoutKind;
use sh9::Frame;
use sh9_io::env::{Hint, LoadOptions, PixelPolicy, Warning};
use sh9_io::{Image, PixelReport};

/// What the caller asked for, parsed and checked.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    pub load: LoadOptions,
    pub frame: Frame,
}

impl Options {
    pub fn parse(layout: Option<&str>, frame: &str, exposure: f64, sanitize: bool) -> Result<Self> {
        Self::parse_limited(layout, frame, exposure, sanitize, None)
    }

    /// With the `max_pixels` keyword (`None`: sh9-io's default limit).
    pub fn parse_limited(
        layout: Option<&str>,
        frame: &str,
        exposure: f64,
        sanitize: bool,
        max_pixels: Option<u64>,
    ) -> Result<Self> {
        sh9_io::env::check_exposure(exposure)?;
        let mut limits = sh9_io::Limits::default();
        if let Some(n) = max_pixels {
            if n == 0 {
                return Err(Error::value("max_pixels must be at least 1"));
            }
            limits.max_pixels = n;
        }
        Ok(Options {
            load: LoadOptions {
                layout: layout.map(parse_layout).transpose()?,
                exposure,
                pixels: if sanitize {
                    PixelPolicy::Sanitize
                } else {
                    PixelPolicy::Refuse
                },
                limits,
                ..LoadOptions::default()
            },
            frame: parse_frame(frame)?,
        })
    }
}

/// The binding's words for a hint of sh9-io (keywords, not CLI flags).
pub fn hint(h: Hint) -> Option<&'static str> {
    Some(match h {
        Hint::Layout => "pass layout=\"latlong\" (or another layout name)",
        Hint::SanitizeNonFinite => "pass sanitize=True to replace them with 0",
        Hint::SanitizeNegative => "sanitize=True clamps them to 0",
        Hint::MaxPixels => "pass max_pixels= to raise the limit",
        Hint::Exposure => "pass a smaller exposure",
        _ => return None,
    })
}

/// A warning of sh9-io with the binding's hint.
pub fn warning_text(w: &Warning) -> String {
    w.with_hint(hint)
}

pub fn parse_layout(s: &str) -> Result<LayoutKind> {
    // The core's one list of names and aliases words the error.
    s.parse::<LayoutKind>()
        .map_err(|e| Error::value(e.to_string()))
}

pub fn parse_frame(s: &str) -> Result<Frame> {
    Frame::from_name(s)
        .ok_or_else(|| Error::value(format!("unknown frame '{s}' (expected probe or threejs)")))
}

/// The layout of an in-memory array: sh9-io's rules and layout cache (its
/// `LoadError` becomes the binding's `Error` through `?`).
pub use sh9_io::env::resolve_layout;

/// sh9-io's pixel policy on a report of an array: `Err` for NaN/Inf unless
/// `sanitize`; returns whether the pixels must be sanitized.
pub fn pixel_policy(
    name: &str,
    report: &PixelReport,
    sanitize: bool,
    warnings: &mut Vec<String>,
) -> Result<bool> {
    let policy = if sanitize {
        PixelPolicy::Sanitize
    } else {
        PixelPolicy::Refuse
    };
    let mut notes = Vec::new();
    let fix = sh9_io::env::decide_pixel_policy(name, report, policy, &mut notes)?;
    warnings.extend(notes.iter().map(warning_text));
    Ok(fix)
}

/// Sanitizes an owned image and records what changed (sh9-io's wording).
pub fn sanitize_image(name: &str, image: &mut Image, warnings: &mut Vec<String>) {
    let mut notes = Vec::new();
    sh9_io::env::sanitize_into(name, image, &mut notes);
    warnings.extend(notes.iter().map(warning_text));
}

/// sh9-io's pixel scan on a borrowed buffer (no copy of the caller's array).
pub fn scan_pixels(data: &[f32], width: usize) -> PixelReport {
    sh9_io::env::scan_pixels(data, width)
}
