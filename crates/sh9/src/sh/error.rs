//! The errors of the general-degree machinery.

use std::fmt;

/// Why a general-degree operation was refused.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum BandsError {
    /// A band count outside 1 ..= [`super::MAX_BANDS`].
    OutOfRange {
        /// The band count that was asked for.
        bands: usize,
    },
    /// The image does not have the layout's size.
    SizeMismatch {
        /// The layout's name (as [`crate::LayoutKind::name`] spells it).
        layout: &'static str,
        /// The image's `(width, height)` in pixels.
        image: (usize, usize),
        /// The layout's `(width, height)` in texels.
        expected: (usize, usize),
    },
    /// A coefficient list whose length is not a square `N^2`.
    NotSquare {
        /// Number of coefficients per channel that was given.
        len: usize,
    },
}

impl fmt::Display for BandsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BandsError::OutOfRange { bands } => write!(
                f,
                "{bands} bands: sh9 computes 1 to {} bands (degrees l = 0 to {})",
                super::MAX_BANDS,
                super::MAX_BANDS - 1
            ),
            BandsError::SizeMismatch {
                layout,
                image,
                expected,
            } => write!(
                f,
                "image is {}x{} but the {layout} layout is {}x{}",
                image.0, image.1, expected.0, expected.1
            ),
            BandsError::NotSquare { len } => write!(
                f,
                "{len} coefficients per channel is not a whole number of bands (N bands hold N^2)"
            ),
        }
    }
}

impl std::error::Error for BandsError {}
