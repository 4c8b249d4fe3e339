//! The NaN/Inf and negative-pixel policy, the one every front end applies:
//! NaN/Inf pixels are refused unless the policy is [`PixelPolicy::Sanitize`]
//! (then they become 0); negative pixels are kept with a warning, or clamped
//! to 0 when sanitizing.

use std::fmt;

use super::error::{join_hint, Hint, LoadError};
use crate::{Image, PixelReport};

/// What to do with NaN/Inf and negative pixels.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PixelPolicy {
    /// Refuse NaN/Inf pixels; keep negative ones (with a warning).
    #[default]
    Refuse,
    /// Replace NaN/Inf and negative samples by 0 (reported as warnings).
    Sanitize,
}

/// A note for the user about a loaded map (one line naming the file).
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Warning {
    /// Said by the decoder (LDR clipping, EXPOSURE applied, extension
    /// disagreeing with the content...).
    Decoder(String),
    /// Negative pixels kept as they are.
    NegativePixels {
        /// The file (or label) as the caller named it.
        file: String,
        /// Pixels with a negative channel.
        count: usize,
        /// `(x, y)` of the first, row 0 at the top.
        first: (usize, usize),
    },
    /// What sanitizing changed.
    Sanitized(String),
}

impl Warning {
    /// What the user could change (the front end words it), if anything.
    pub fn hint(&self) -> Option<Hint> {
        match self {
            Warning::NegativePixels { .. } => Some(Hint::SanitizeNegative),
            _ => None,
        }
    }

    /// The note followed by the front end's words for its hint.
    pub fn with_hint(&self, words: impl Fn(Hint) -> Option<&'static str>) -> String {
        join_hint(self.to_string(), self.hint().and_then(words))
    }
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Warning::Decoder(s) | Warning::Sanitized(s) => f.write_str(s),
            Warning::NegativePixels { file, count, first } => write!(
                f,
                "{file}: {count} pixel(s) have negative values (first at x={} y={}); kept as they are",
                first.0, first.1
            ),
        }
    }
}

/// [`crate::check_pixels`] on a borrowed row-major RGB buffer of `width`
/// pixels a row (no copy of a caller's array).
pub fn scan_pixels(data: &[f32], width: usize) -> PixelReport {
    crate::validate::scan(data, width)
}

/// Applies the policy to a report of an image's pixels: `Err` for NaN/Inf
/// under [`PixelPolicy::Refuse`]; otherwise whether the image must be
/// sanitized ([`sanitize_into`]) and, when not, the negative-pixel warning.
///
/// # Errors
/// [`LoadError::NonFinitePixels`] when the report has NaN/Inf pixels and
/// the policy is [`PixelPolicy::Refuse`].
pub fn decide(
    name: &str,
    report: &PixelReport,
    policy: PixelPolicy,
    warnings: &mut Vec<Warning>,
) -> Result<bool, LoadError> {
    if report.nonfinite > 0 && policy == PixelPolicy::Refuse {
        return Err(LoadError::NonFinitePixels {
            file: name.to_owned(),
            count: report.nonfinite,
            first: report.first_nonfinite.unwrap_or((0, 0)),
        });
    }
    if policy == PixelPolicy::Sanitize && !report.is_clean() {
        return Ok(true);
    }
    if report.negative > 0 {
        warnings.push(Warning::NegativePixels {
            file: name.to_owned(),
            count: report.negative,
            first: report.first_negative.unwrap_or((0, 0)),
        });
    }
    Ok(false)
}

/// Sanitizes an owned image and records what changed.
pub fn sanitize_into(name: &str, image: &mut Image, warnings: &mut Vec<Warning>) {
    let notes = crate::sanitize(image).sanitize_notes(name);
    warnings.extend(notes.into_iter().map(Warning::Sanitized));
}

/// The whole policy on an owned image.
///
/// # Errors
/// As [`decide`].
pub fn apply(
    name: &str,
    image: &mut Image,
    policy: PixelPolicy,
    warnings: &mut Vec<Warning>,
) -> Result<(), LoadError> {
    let report = crate::check_pixels(image);
    if decide(name, &report, policy, warnings)? {
        sanitize_into(name, image, warnings);
    }
    Ok(())
}

/// Multiplies by `exposure` (after the policy, as every front end did) and
/// refuses a factor that overflows pixels to infinity.
///
/// # Errors
/// [`LoadError::BadExposure`] unless `exposure` is positive and finite;
/// [`LoadError::ExposureOverflow`] when it makes a pixel infinite (the
/// image is then partly scaled: discard it).
pub fn apply_exposure(name: &str, image: &mut Image, exposure: f64) -> Result<(), LoadError> {
    if exposure == 1.0 {
        return Ok(());
    }
    check_exposure(exposure)?;
    image.scale(exposure as f32);
    let count = crate::validate::scan(&image.data, image.width).nonfinite;
    if count > 0 || !(exposure as f32).is_finite() {
        return Err(LoadError::ExposureOverflow {
            file: name.to_owned(),
            exposure,
            count: count.max(1),
        });
    }
    Ok(())
}

/// A valid exposure is a positive finite number.
///
/// # Errors
/// [`LoadError::BadExposure`] for any other value.
pub fn check_exposure(exposure: f64) -> Result<(), LoadError> {
    if exposure.is_finite() && exposure > 0.0 {
        Ok(())
    } else {
        Err(LoadError::BadExposure { exposure })
    }
}

/// The policy and the exposure applied to an image that arrives in row
/// pieces ([`super::stream_env`]): each piece is sanitized (under
/// [`PixelPolicy::Sanitize`]) and scaled as it comes, and the decisions that
/// need the whole image (refusing NaN/Inf, the negative-pixel warning, an
/// overflowing exposure) are taken by [`RowPolicy::finish`] from the totals,
/// with the whole-image path's messages and precedence.
#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
#[derive(Debug)]
pub(crate) struct RowPolicy {
    policy: PixelPolicy,
    exposure: f64,
    width: usize,
    report: PixelReport,
    overflow: usize,
}

#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
impl RowPolicy {
    pub fn new(policy: PixelPolicy, exposure: f64, width: usize) -> Self {
        Self {
            policy,
            exposure,
            width,
            report: PixelReport::default(),
            overflow: 0,
        }
    }

    /// Polices rows starting at image row `y0`, in place. `clean`: the
    /// decoder guarantees every sample finite and non-negative (Radiance
    /// RGBE: unsigned mantissas times a finite power of two), so the scan
    /// would find nothing and is skipped; the exposure is still applied
    /// and checked.
    pub fn rows(&mut self, y0: usize, data: &mut [f32], clean: bool) {
        if !clean {
            let r = match self.policy {
                PixelPolicy::Sanitize => crate::validate::sanitize_rows(data, self.width),
                PixelPolicy::Refuse => crate::validate::scan(data, self.width),
            };
            self.report.add_rows(&r, y0);
        }
        if self.exposure != 1.0 {
            let s = self.exposure as f32;
            for v in data.iter_mut() {
                *v *= s;
            }
            self.overflow += crate::validate::scan(data, self.width).nonfinite;
        }
    }

    /// The whole-image decisions, in [`super::finish`]'s order: policy, then
    /// exposure.
    pub fn finish(self, name: &str, warnings: &mut Vec<Warning>) -> Result<(), LoadError> {
        if decide(name, &self.report, self.policy, warnings)? {
            let notes = self.report.sanitize_notes(name);
            warnings.extend(notes.into_iter().map(Warning::Sanitized));
        }
        if self.exposure != 1.0 && (self.overflow > 0 || !(self.exposure as f32).is_finite()) {
            return Err(LoadError::ExposureOverflow {
                file: name.to_owned(),
                exposure: self.exposure,
                count: self.overflow.max(1),
            });
        }
        Ok(())
    }
}
