//! What can go wrong in a fit. Each message is one line; the front ends
//! (CLI, Python) add the file name.

use std::fmt;

/// Why a fit could not be made.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum FitError {
    /// Two images that must match pixel for pixel do not.
    SizeMismatch {
        /// Which image is the wrong size ("normals", "mask", ...).
        what: &'static str,
        /// The radiance image's `(width, height)` in pixels.
        expected: (usize, usize),
        /// The other image's `(width, height)` in pixels.
        got: (usize, usize),
    },
    /// An image buffer does not hold `3 * width * height` floats (or a
    /// mask `width * height` entries).
    BadBuffer {
        /// Which buffer ("radiance", "normals", "mask").
        what: &'static str,
        /// What is wrong with it, in words.
        reason: String,
    },
    /// No pixel survived the mask, the surface test and the pixel policy.
    NoPixels(Exclusions),
    /// Fewer usable pixels than unknowns.
    TooFewPixels {
        /// Pixels that survived every exclusion.
        used: usize,
        /// Pixels the fit needs (at least the number of unknowns).
        needed: usize,
    },
    /// Normals that are neither unit length nor zero (zero marks "no
    /// surface" and is skipped).
    NonUnitNormals {
        /// How many normals are neither unit length nor zero.
        count: usize,
        /// `(x, y)` pixel of the first of them (top row is `y = 0`).
        first: (usize, usize),
        /// That normal's Euclidean length.
        length: f64,
    },
    /// The sphere's circle does not lie inside the image.
    CircleOutside {
        /// `[centre x, centre y, radius]` in pixels (pixel edges at
        /// integers, so the top-left pixel's centre is `(0.5, 0.5)`).
        circle: [f64; 3],
        /// Image width in pixels.
        width: usize,
        /// Image height in pixels.
        height: usize,
    },
    /// A parameter out of its range (radius, field of view, albedo, lambda...).
    BadParameter {
        /// The parameter's name as the API spells it ("radius", "albedo", ...).
        name: &'static str,
        /// Why its value was refused, in words.
        reason: String,
    },
    /// The normals do not determine the nine coefficients (all normals in a
    /// small cone, a plane...): condition number above the limit.
    IllConditioned {
        /// Ratio of the largest to the smallest singular value of the
        /// weighted design matrix (infinite when it is singular).
        condition: f64,
        /// The largest condition number accepted without regularisation.
        limit: f64,
    },
}

/// Pixels left out of a fit, by reason.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Exclusions {
    /// Off the surface: outside the mask, outside the sphere or within
    /// the rim margin, or a zero normal.
    pub masked: usize,
    /// Some channel at or above the clip level (saturated).
    pub clipped: usize,
    /// Every channel at or below the black level (no signal, or crushed).
    pub black: usize,
    /// NaN or infinite radiance.
    pub nonfinite: usize,
    /// Normals facing away from the camera (perspective sphere only) or
    /// unusable weights.
    pub other: usize,
}

impl Exclusions {
    /// Pixels left out for any reason (the sum of the five counts).
    pub fn total(&self) -> usize {
        self.masked + self.clipped + self.black + self.nonfinite + self.other
    }
}

impl fmt::Display for FitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FitError::SizeMismatch { what, expected, got } => write!(
                f,
                "{what} is {}x{} but the radiance image is {}x{}",
                got.0, got.1, expected.0, expected.1
            ),
            FitError::BadBuffer { what, reason } => write!(f, "{what}: {reason}"),
            FitError::NoPixels(e) => write!(
                f,
                "no usable pixels: {} off the surface or masked, {} clipped, {} black, {} NaN/Inf",
                e.masked, e.clipped, e.black, e.nonfinite
            ),
            FitError::TooFewPixels { used, needed } => write!(
                f,
                "only {used} usable pixel(s); the nine coefficients need at least {needed}"
            ),
            FitError::NonUnitNormals { count, first, length } => write!(
                f,
                "{count} normal(s) are not unit length (the first at x={} y={} has length {length:.4}); give signed unit normals (-1..1 per axis, float image), zero where there is no surface",
                first.0, first.1
            ),
            FitError::CircleOutside { circle, width, height } => write!(
                f,
                "the circle centre {},{} radius {} does not lie inside the {width}x{height} image",
                circle[0], circle[1], circle[2]
            ),
            FitError::BadParameter { name, reason } => write!(f, "{name}: {reason}"),
            FitError::IllConditioned { condition, limit } => write!(
                f,
                "the normals do not determine the nine coefficients (condition number {condition:.3e} > {limit:.0e}); use normals spread over at least a hemisphere, or regularise"
            ),
        }
    }
}

impl std::error::Error for FitError {}
