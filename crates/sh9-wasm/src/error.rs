//! The viewer's one error type. Each message is one line; a load error
//! carries the viewer's own words for sh9-io's hint (its controls, never a
//! CLI flag). [`crate::bindings`] turns it into a JS `Error` with that text.

use std::fmt;

/// What went wrong in a call from the page.
#[derive(Debug)]
#[non_exhaustive]
pub enum ViewerError {
    /// Decoding a dropped file, or applying the pixel policy or the layout
    /// to it, failed (the [`sh9_io::LoadError`] is the source).
    Load {
        /// sh9-io's error.
        error: sh9_io::LoadError,
        /// The viewer's words for its hint, if it has one.
        hint: Option<&'static str>,
    },
    /// A layout name the core does not know.
    UnknownLayout(sh9::layout::UnknownLayout),
    /// A window family name the core does not know.
    UnknownWindow(String),
    /// An export format neither sh9-export nor the page (`json`) knows.
    UnknownFormat(String),
    /// A coefficient array that is not 27 numbers long (its length).
    CoefficientCount(usize),
    /// Coefficients with a NaN or infinite value.
    NonFiniteCoefficients,
    /// A window cutoff that is not a positive finite number of bands.
    BadCutoff(f64),
    /// Two irradiance maps that do not both hold `expected` floats.
    MapLength {
        /// `3 * width * height` of the maps' size.
        expected: usize,
    },
    /// The GPU projector reads latlong and cube maps only.
    GpuLayout(sh9::LayoutKind),
    /// A map layer larger than the adapter's texture limit `max`.
    GpuTooLarge {
        width: usize,
        height: usize,
        max: usize,
    },
    /// The math core refused (a size that fits no layout, a negative
    /// mean...); `map` names the map it was about, if any.
    Core {
        /// The map's name, when the error is about one.
        map: Option<String>,
        /// The core's error.
        source: sh9::Error,
    },
}

impl ViewerError {
    /// A core error about no particular map.
    pub(crate) fn core(source: sh9::Error) -> Self {
        ViewerError::Core { map: None, source }
    }
}

impl fmt::Display for ViewerError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ViewerError::Load {
                error,
                hint: Some(h),
            } => write!(f, "{error}; {h}"),
            ViewerError::Load { error, hint: None } => write!(f, "{error}"),
            ViewerError::UnknownLayout(e) => write!(f, "{e}"),
            ViewerError::UnknownWindow(name) => {
                write!(
                    f,
                    "unknown window '{name}' (expected hann, lanczos or sinc4)"
                )
            }
            ViewerError::UnknownFormat(id) => write!(f, "unknown export format '{id}'"),
            ViewerError::CoefficientCount(n) => {
                write!(f, "expected 27 coefficients (9 x RGB), got {n}")
            }
            ViewerError::NonFiniteCoefficients => {
                f.write_str("coefficients must be finite numbers")
            }
            ViewerError::BadCutoff(c) => write!(
                f,
                "window cutoff must be a positive number of bands, got {c}"
            ),
            ViewerError::MapLength { expected } => {
                write!(f, "irradiance maps must both hold {expected} floats")
            }
            ViewerError::GpuLayout(k) => write!(
                f,
                "the GPU projector takes latlong and cube maps, not {}",
                k.name()
            ),
            ViewerError::GpuTooLarge { width, height, max } => write!(
                f,
                "a {width}x{height} layer is larger than this adapter's {max}-texel textures"
            ),
            ViewerError::Core {
                map: Some(m),
                source,
            } => write!(f, "{m}: {source}"),
            ViewerError::Core { map: None, source } => write!(f, "{source}"),
        }
    }
}

impl std::error::Error for ViewerError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            ViewerError::Load { error, .. } => Some(error),
            ViewerError::UnknownLayout(e) => Some(e),
            ViewerError::Core { source, .. } => Some(source),
            _ => None,
        }
    }
}

impl From<sh9::Error> for ViewerError {
    fn from(e: sh9::Error) -> Self {
        ViewerError::core(e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::error::Error as _;

    /// Sources are kept (issue 11: typed errors with `source()`), and the
    /// messages name no CLI flag.
    #[test]
    fn sources_are_kept_and_messages_name_no_flag() {
        let e = ViewerError::Core {
            map: Some("m.hdr".into()),
            source: sh9::Error::NegativeMean,
        };
        assert!(e.source().is_some());
        assert!(e.to_string().starts_with("m.hdr: "), "{e}");
        let l = ViewerError::UnknownLayout("nope".parse::<sh9::LayoutKind>().unwrap_err());
        assert!(l.source().is_some());
        for m in [e.to_string(), l.to_string()] {
            assert!(!m.contains("--"), "{m}");
        }
    }
}
