//! What can go wrong loading an environment map, and the typed hint each
//! front end turns into its own words (the CLI names a flag, Python a
//! keyword, the viewer a control).

use std::fmt;

use sh9::layout::LayoutKind;

use crate::IoError;

/// What the user can change to get past an error or a warning. sh9-io never
/// words it: each front end says it its own way (`pass --layout`,
/// `layout="latlong"`, the layout menu).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Hint {
    /// Name the layout explicitly.
    Layout,
    /// Replace NaN/Inf pixels by 0 (the sanitize policy).
    SanitizeNonFinite,
    /// Clamp negative pixels to 0 (the sanitize policy).
    SanitizeNegative,
    /// Raise the pixel limit.
    MaxPixels,
    /// Use a smaller (or a valid) exposure.
    Exposure,
}

/// An error of [`crate::env::load_env`]. `Display` is one line naming the
/// file, without any front end's flag; [`LoadError::hint`] says what the
/// user could change.
#[derive(Debug)]
#[non_exhaustive]
pub enum LoadError {
    /// Reading or decoding failed (transparent: the [`IoError`]'s message
    /// and source).
    Io(IoError),
    /// The exposure factor is not a positive finite number.
    BadExposure {
        /// The factor given.
        exposure: f64,
    },
    /// NaN or infinite pixels with the refuse policy.
    NonFinitePixels {
        /// The file (or label) as the caller named it.
        file: String,
        /// Pixels with a NaN or infinite channel.
        count: usize,
        /// `(x, y)` of the first, row 0 at the top.
        first: (usize, usize),
    },
    /// The exposure factor overflows pixels to infinity.
    ExposureOverflow {
        /// The file (or label) as the caller named it.
        file: String,
        /// The factor given.
        exposure: f64,
        /// Pixels that became infinite (at least 1).
        count: usize,
    },
    /// The image size fits no layout (detection failed).
    UnknownLayout {
        /// The file (or label) as the caller named it.
        file: String,
        /// Image width in pixels.
        width: usize,
        /// Image height in pixels.
        height: usize,
    },
    /// The image size does not fit the layout asked for (the core's error
    /// is the source).
    LayoutMismatch {
        /// The file (or label) as the caller named it.
        file: String,
        /// The core's error ([`sh9::Error::LayoutSize`] and the like).
        source: sh9::Error,
    },
    /// Six faces are always the `faces` layout; another was asked for.
    FacesLayout {
        /// The file (or label) as the caller named it.
        file: String,
        /// The layout that was asked for.
        asked: LayoutKind,
    },
}

impl LoadError {
    /// What the user could change (the front end words it), if anything.
    pub fn hint(&self) -> Option<Hint> {
        match self {
            LoadError::Io(e) if e.is_too_large() => Some(Hint::MaxPixels),
            LoadError::NonFinitePixels { .. } => Some(Hint::SanitizeNonFinite),
            LoadError::ExposureOverflow { .. } => Some(Hint::Exposure),
            LoadError::UnknownLayout { .. } => Some(Hint::Layout),
            _ => None,
        }
    }

    /// The message followed by the front end's words for the hint, as one
    /// line: `FILE: what went wrong; HINT`.
    pub fn with_hint(&self, words: impl Fn(Hint) -> Option<&'static str>) -> String {
        join_hint(self.to_string(), self.hint().and_then(words))
    }
}

pub(crate) fn join_hint(msg: String, hint: Option<&str>) -> String {
    match hint {
        Some(h) if !h.is_empty() => format!("{msg}; {h}"),
        _ => msg,
    }
}

impl From<IoError> for LoadError {
    fn from(e: IoError) -> Self {
        LoadError::Io(e)
    }
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LoadError::Io(e) => write!(f, "{e}"),
            LoadError::BadExposure { exposure } => {
                write!(f, "exposure must be a positive number, got {exposure}")
            }
            LoadError::NonFinitePixels { file, count, first } => write!(
                f,
                "{file}: {count} pixel(s) are NaN or infinite, the first at x={} y={}",
                first.0, first.1
            ),
            LoadError::ExposureOverflow {
                file,
                exposure,
                count,
            } => write!(
                f,
                "{file}: exposure {exposure} makes {count} pixel(s) infinite (beyond the f32 range)"
            ),
            LoadError::UnknownLayout {
                file,
                width,
                height,
            } => write!(
                f,
                "{file}: image is {width}x{height}, which fits no layout (latlong 2:1, cross 3:4 or 4:3, square angular/mirrorball, faces 1:6)"
            ),
            LoadError::LayoutMismatch { file, source } => write!(f, "{file}: {source}"),
            LoadError::FacesLayout { file, asked } => write!(
                f,
                "{file}: six faces are layout 'faces', not '{}'",
                asked.name()
            ),
        }
    }
}

impl std::error::Error for LoadError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            // Transparent: the message is the IoError's, so its source is ours.
            LoadError::Io(e) => std::error::Error::source(e),
            LoadError::LayoutMismatch { source, .. } => Some(source),
            _ => None,
        }
    }
}
