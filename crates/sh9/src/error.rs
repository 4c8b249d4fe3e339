//! The one error type of the math core.
//!
//! Messages describe the data (sizes, values), never a front end's flag:
//! the CLI, Python and the viewer match on the variant and add their own
//! hint (e.g. "pass --layout" for [`Error::UnknownLayout`]).

use crate::layout::LayoutKind;
use std::fmt;

/// What went wrong in a computation of the core.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// An image with no pixels.
    EmptyImage {
        /// Width in pixels (zero, or `height` is).
        width: usize,
        /// Height in pixels (zero, or `width` is).
        height: usize,
    },
    /// `3 * width * height` does not fit in `usize`.
    SizeOverflow {
        /// Width in pixels.
        width: usize,
        /// Height in pixels.
        height: usize,
    },
    /// A pixel buffer of `len` floats where `width x height` RGB needs
    /// `3 * width * height`.
    BufferLength {
        /// Number of `f32` values the buffer holds.
        len: usize,
        /// Width in pixels the caller claimed.
        width: usize,
        /// Height in pixels the caller claimed.
        height: usize,
    },
    /// The image's aspect ratio fits none of the layouts that can be
    /// detected (the caller must name the layout).
    UnknownLayout {
        /// Width of the image in pixels.
        width: usize,
        /// Height of the image in pixels.
        height: usize,
    },
    /// The image's size does not fit the layout it was given; `need` says
    /// what the layout needs ("square", "2:1", ...).
    LayoutSize {
        /// The layout that was asked for.
        kind: LayoutKind,
        /// Width of the image in pixels.
        width: usize,
        /// Height of the image in pixels.
        height: usize,
        /// The shape that layout needs, in words ("square", "2:1", ...).
        need: &'static str,
    },
    /// An image and a layout of different sizes.
    ImageLayoutMismatch {
        /// The image's `(width, height)` in pixels.
        image: (usize, usize),
        /// The layout's kind.
        kind: LayoutKind,
        /// The layout's `(width, height)` in texels.
        layout: (usize, usize),
    },
    /// Two texel maps that do not both hold one value per texel of the
    /// layout.
    MapLength {
        /// Number of values in the approximate (SH) map.
        approx: usize,
        /// Number of values in the exact (reference) map.
        exact: usize,
        /// Width of the layout in texels.
        width: usize,
        /// Height of the layout in texels.
        height: usize,
    },
    /// Even band 0 alone gives `E(n) < 0`: the mean radiance is negative,
    /// so no window makes the irradiance non-negative.
    NegativeMean,
    /// An automatic window was asked to choose among no window families.
    NoWindowFamily,
    /// A quaternion of zero or non-finite length.
    DegenerateQuaternion([f64; 4]),
    /// A rotation matrix with a NaN or infinite entry.
    NonFiniteMatrix,
    /// A matrix whose `|R^T R - I|` is `error`, above the 1e-6 accepted.
    NotOrthogonal {
        /// The largest entry of `|R^T R - I|` (unitless).
        error: f64,
    },
    /// An orthogonal matrix of determinant -1.
    Reflection,
    /// A progress callback asked to stop.
    Cancelled,
    /// Rows fed to a [`crate::projection::StreamProjector`] that do not fit
    /// its image: past the last row, twice, not whole rows, or missing at
    /// the end (`rows` rows from row `first`).
    StreamRows {
        /// What is wrong with the rows.
        what: &'static str,
        /// The first row concerned.
        first: usize,
        /// How many rows.
        rows: usize,
        /// The image's height.
        height: usize,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::StreamRows {
                what,
                first,
                rows,
                height,
            } => write!(
                f,
                "rows {first}..{} of an image {height} rows tall: {what}",
                first + rows
            ),
            Error::EmptyImage { width, height } => write!(f, "image is {width}x{height}: empty"),
            Error::SizeOverflow { width, height } => {
                write!(f, "image size {width}x{height} overflows")
            }
            Error::BufferLength { len, width, height } => write!(
                f,
                "image buffer holds {len} floats, {width}x{height} RGB needs {}",
                3 * width * height
            ),
            Error::UnknownLayout { width, height } => write!(
                f,
                "image is {width}x{height}, which fits no layout (latlong 2:1, cross 3:4 or 4:3, square angular/mirrorball)"
            ),
            Error::LayoutSize {
                kind,
                width,
                height,
                need,
            } => write!(
                f,
                "image is {width}x{height}, but a {} map must be {need}",
                kind.name()
            ),
            Error::ImageLayoutMismatch {
                image,
                kind,
                layout,
            } => write!(
                f,
                "image is {}x{} but the {} layout is {}x{}",
                image.0,
                image.1,
                kind.name(),
                layout.0,
                layout.1
            ),
            Error::MapLength {
                approx,
                exact,
                width,
                height,
            } => write!(
                f,
                "maps hold {approx} and {exact} texels, the {width}x{height} layout {}",
                width * height
            ),
            Error::NegativeMean => {
                f.write_str("E(n) < 0 even with band 0 alone: the mean radiance is negative")
            }
            Error::NoWindowFamily => f.write_str("no window family to choose from"),
            Error::DegenerateQuaternion(q) => {
                write!(f, "quaternion {q:?} has no direction (zero or not finite)")
            }
            Error::NonFiniteMatrix => f.write_str("rotation matrix has a non-finite entry"),
            Error::NotOrthogonal { error } => write!(
                f,
                "matrix is not orthogonal (|R^T R - I| = {error:.2e}, need < 1e-6)"
            ),
            Error::Reflection => {
                f.write_str("matrix has determinant -1 (a reflection, not a rotation)")
            }
            Error::Cancelled => f.write_str("cancelled"),
        }
    }
}

impl std::error::Error for Error {}

impl From<crate::reference::Cancelled> for Error {
    fn from(_: crate::reference::Cancelled) -> Error {
        Error::Cancelled
    }
}

impl Error {
    /// [`Error::ImageLayoutMismatch`] unless `img` is the size of `layout`.
    pub(crate) fn check_image_layout(
        img: &crate::image::ImageView,
        layout: &crate::layout::EnvLayout,
    ) -> Result<(), Error> {
        use crate::layout::Layout;
        if img.width != layout.width() || img.height != layout.height() {
            return Err(Error::ImageLayoutMismatch {
                image: (img.width, img.height),
                kind: layout.kind(),
                layout: (layout.width(), layout.height()),
            });
        }
        Ok(())
    }
}

/// `Result` with the core's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

#[cfg(test)]
mod tests {
    use super::*;

    /// Library messages name no front-end flag (issue 11: "pass --layout"
    /// leaked from the core into Python and the viewer).
    #[test]
    fn unknown_layout_message_names_no_flag() {
        let m = Error::UnknownLayout {
            width: 5,
            height: 7,
        }
        .to_string();
        assert!(m.contains("5x7"), "{m}");
        assert!(!m.contains("--"), "{m}");
    }
}
