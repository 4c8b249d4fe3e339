//! Sanity checks: image-size limits applied by every decoder, and the
//! NaN / infinity / negative pixel report.

use crate::{Image, IoError};

/// The default pixel limit of every decoder: 16384 x 8192 = 2^27 pixels,
/// the largest real environment maps (a "16k" latlong). Decoded as `f32` RGB
/// that is 2^27 * 12 B = 1.5 GiB. A header claiming more is refused before
/// anything is allocated unless the caller raises [`Limits::max_pixels`].
pub const MAX_PIXELS: usize = 16384 * 8192;

/// How much a decoder may allocate, stated as the pixels of the decoded
/// image (the decoders' other buffers are bounded by it: docs/robustness.md).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Largest `width * height` accepted.
    pub max_pixels: u64,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_pixels: MAX_PIXELS as u64,
        }
    }
}

impl Limits {
    /// The largest file that can hold an image within the limit: no format
    /// sh9 reads stores more than 16 bytes a pixel before compression (RGBA
    /// float), plus headers, so more than `32 * max_pixels + 64 MiB` bytes
    /// is refused before it is read.
    pub fn max_file_bytes(&self) -> u64 {
        self.max_pixels.saturating_mul(32).saturating_add(64 << 20)
    }
}

/// Checks header dimensions before anything is allocated.
pub(crate) fn check_dimensions(
    file: &str,
    width: usize,
    height: usize,
    limits: Limits,
) -> Result<(), IoError> {
    if width == 0 || height == 0 {
        return Err(IoError::dimensions(
            file,
            format!("image has zero size ({width}x{height})"),
        ));
    }
    let n = (width as u128) * (height as u128);
    if n > u128::from(limits.max_pixels) {
        return Err(IoError::TooLarge {
            file: file.to_owned(),
            width: width as u64,
            height: height as u64,
            bytes: 0,
            limit: limits.max_pixels,
        });
    }
    Ok(())
}

/// What [`check_pixels`] found (or [`sanitize`] changed). Counts are pixels,
/// not samples: a pixel with two NaN channels counts once. Positions are
/// `(x, y)` with row 0 at the top, first in row-major order. A pixel that is
/// both non-finite and negative (e.g. `-inf`) counts as non-finite only.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct PixelReport {
    /// Pixels with a NaN or infinite channel.
    pub nonfinite: usize,
    /// `(x, y)` of the first of them.
    pub first_nonfinite: Option<(usize, usize)>,
    /// Pixels with a negative (finite) channel.
    pub negative: usize,
    /// `(x, y)` of the first of them.
    pub first_negative: Option<(usize, usize)>,
}

impl PixelReport {
    /// True when no pixel is non-finite or negative.
    pub fn is_clean(&self) -> bool {
        self.nonfinite == 0 && self.negative == 0
    }
}

/// Counts pixels with a NaN/infinite channel and pixels with a negative
/// channel, without changing anything.
pub fn check_pixels(img: &Image) -> PixelReport {
    scan(&img.data, img.width)
}

/// [`check_pixels`] on a row-major RGB buffer with `width` pixels a row.
pub(crate) fn scan(data: &[f32], width: usize) -> PixelReport {
    if all_finite_non_negative(data) {
        return PixelReport::default();
    }
    let w = width.max(1);
    let mut report = PixelReport::default();
    for (i, px) in data.chunks_exact(3).enumerate() {
        let nonfinite = px.iter().any(|v| !v.is_finite());
        let negative = !nonfinite && px.iter().any(|&v| v < 0.0);
        record(&mut report, i, w, nonfinite, negative);
    }
    report
}

/// True when every sample is finite and non-negative (`0 <= v < inf` fails
/// for NaN, infinities and negatives), as a branch-free fold the compiler
/// vectorises: the common clean image skips the per-pixel report.
fn all_finite_non_negative(data: &[f32]) -> bool {
    data.chunks(4096).all(|c| {
        c.iter()
            .fold(true, |ok, &v| ok & (0.0..f32::INFINITY).contains(&v))
    })
}

/// Replaces NaN and infinite samples by 0 and negative samples by 0, and
/// returns the report of what was found before the change.
pub fn sanitize(img: &mut Image) -> PixelReport {
    sanitize_rows(&mut img.data, img.width)
}

/// [`sanitize`] on a row-major RGB buffer with `width` pixels a row.
pub(crate) fn sanitize_rows(data: &mut [f32], width: usize) -> PixelReport {
    let w = width.max(1);
    let mut report = PixelReport::default();
    for (i, px) in data.chunks_exact_mut(3).enumerate() {
        let nonfinite = px.iter().any(|v| !v.is_finite());
        let negative = !nonfinite && px.iter().any(|&v| v < 0.0);
        record(&mut report, i, w, nonfinite, negative);
        if nonfinite || negative {
            for v in px.iter_mut() {
                if !v.is_finite() || *v < 0.0 {
                    *v = 0.0;
                }
            }
        }
    }
    report
}

#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
impl PixelReport {
    /// Adds the report of rows starting at image row `y0` (pieces may come
    /// in any order: the first positions stay the first in row-major order).
    pub(crate) fn add_rows(&mut self, other: &PixelReport, y0: usize) {
        let first = |a: Option<(usize, usize)>, b: Option<(usize, usize)>| match (a, b) {
            (Some(a), Some(b)) => Some(if (b.1, b.0) < (a.1, a.0) { b } else { a }),
            (a, b) => a.or(b),
        };
        let shift = |p: Option<(usize, usize)>| p.map(|(x, y)| (x, y + y0));
        self.nonfinite += other.nonfinite;
        self.negative += other.negative;
        self.first_nonfinite = first(self.first_nonfinite, shift(other.first_nonfinite));
        self.first_negative = first(self.first_negative, shift(other.first_negative));
    }
}

impl PixelReport {
    /// What [`sanitize`] changed, one line per kind (`NAME: replaced N
    /// NaN/Inf pixel(s) with 0`, `NAME: clamped N negative pixel(s) to 0`):
    /// the wording every sh9 front end reports.
    pub fn sanitize_notes(&self, name: &str) -> Vec<String> {
        let mut notes = Vec::new();
        if self.nonfinite > 0 {
            notes.push(format!(
                "{name}: replaced {} NaN/Inf pixel(s) with 0",
                self.nonfinite
            ));
        }
        if self.negative > 0 {
            notes.push(format!(
                "{name}: clamped {} negative pixel(s) to 0",
                self.negative
            ));
        }
        notes
    }
}

#[inline]
fn record(r: &mut PixelReport, i: usize, w: usize, nonfinite: bool, negative: bool) {
    if nonfinite {
        r.nonfinite += 1;
        r.first_nonfinite.get_or_insert((i % w, i / w));
    } else if negative {
        r.negative += 1;
        r.first_negative.get_or_insert((i % w, i / w));
    }
}

#[cfg(test)]
mod clean_tests {
    use super::*;

    /// The fast check agrees with the per-pixel report on each kind of value.
    #[test]
    fn fast_clean_check_matches_the_report() {
        for (v, clean) in [
            (0.0f32, true),
            (-0.0, true),
            (3e38, true),
            (f32::NAN, false),
            (f32::INFINITY, false),
            (f32::NEG_INFINITY, false),
            (-1e-30, false),
        ] {
            let mut data = vec![1.0f32; 3 * 5000];
            data[3 * 4321 + 2] = v;
            assert_eq!(all_finite_non_negative(&data), clean, "{v}");
            assert_eq!(scan(&data, 100).is_clean(), clean, "{v}");
        }
    }
}
