//! Real spherical harmonics of any degree: the general-order counterpart of
//! the nine-coefficient core.
//!
//! The nine-coefficient path ([`crate::basis`], [`crate::projection`],
//! [`crate::rotation`], [`crate::window`], [`crate::ringing`]) stays the fast
//! path for l <= 2 and its outputs are unchanged. This module adds `N` bands
//! (degrees `l = 0 .. N-1`, `N^2` coefficients per colour channel) beside it,
//! in sh9's convention generalised:
//!
//! - z is the polar axis: `theta` from +z, `phi = atan2(y, x)`;
//! - `m > 0` goes with `cos(m phi)`, `m < 0` with `sin(|m| phi)`, `m = 0` is zonal;
//! - **no Condon-Shortley phase**: every function is a positive constant
//!   times `Q_l^|m|(z)` times `Re (x + i y)^m` or `Im (x + i y)^|m|`
//!   (so `Y11 = +0.488603 x`, `Y1-1 = +0.488603 y`, as in RH2001 eq. 3);
//! - orthonormal on the unit sphere;
//! - storage index `l (l + 1) + m` (so the first nine are RH2001's order).
//!
//! Pieces: [`basis`] (evaluation by recurrence), [`legendre`] (associated
//! Legendre functions and their exact integrals), [`project`](mod@project) (projection of
//! every layout), [`irradiance`] (Funk-Hecke `A_l` for every l, irradiance
//! and radiance reconstruction), [`map`] (maps of E or the reconstruction in
//! any layout), [`rotate`] (Ivanic-Ruedenberg), [`window`] (windows, the
//! minimum of E, the automatic window).

pub mod basis;
mod coeffs;
mod error;
pub mod irradiance;
mod latlong;
pub mod legendre;
pub mod map;
pub mod project;
pub mod rotate;
pub mod window;

pub use coeffs::ShN;
pub use error::BandsError;
pub use project::{project, project_generic};

/// The most bands sh9 computes (degrees up to 31). The recurrences are
/// stable far beyond; the bound keeps the unnormalised Legendre values
/// (`(2l - 1)!!` ~ 1e37 at l = 31) far from f64 overflow and sizes every
/// table.
pub const MAX_BANDS: usize = 32;

/// Coefficients per channel for `bands` bands: `bands^2`.
pub const fn n_coeffs(bands: usize) -> usize {
    bands * bands
}

/// Storage index `l (l + 1) + m` of `(l, m)`, `|m| <= l`.
#[inline]
pub const fn index(l: usize, m: i64) -> usize {
    ((l * (l + 1)) as i64 + m) as usize
}

/// `(l, m)` of a storage index (the inverse of [`index`]).
pub fn lm(i: usize) -> (usize, i64) {
    let l = (i as f64).sqrt() as usize;
    // Guard the float square root against rounding on perfect squares.
    let l = if (l + 1) * (l + 1) <= i {
        l + 1
    } else if l * l > i {
        l - 1
    } else {
        l
    };
    (l, i as i64 - (l * (l + 1)) as i64)
}

/// The coefficient's name: `L{l}{m}` as in RH2001 (`L00`, `L1-1`, ...,
/// `L3-3`) for l <= 9, and `L{l},{m}` from l = 10 on (`L10,-3`), where the
/// digits alone would be ambiguous. JSON rows also carry `l` and `m`.
pub fn name(i: usize) -> String {
    let (l, m) = lm(i);
    if l < 10 {
        format!("L{l}{m}")
    } else {
        format!("L{l},{m}")
    }
}

/// Checks a band count: 1 ..= [`MAX_BANDS`].
///
/// # Errors
/// [`BandsError::OutOfRange`] for any other count.
pub fn check_bands(bands: usize) -> Result<usize, BandsError> {
    if (1..=MAX_BANDS).contains(&bands) {
        Ok(bands)
    } else {
        Err(BandsError::OutOfRange { bands })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn index_round_trips() {
        for l in 0..MAX_BANDS {
            for m in -(l as i64)..=(l as i64) {
                assert_eq!(lm(index(l, m)), (l, m));
            }
        }
        assert_eq!(name(0), "L00");
        assert_eq!(name(1), "L1-1");
        assert_eq!(name(8), "L22");
        assert_eq!(name(9), "L3-3");
        assert_eq!(name(index(10, -3)), "L10,-3");
        assert!(check_bands(0).is_err());
        assert!(check_bands(MAX_BANDS + 1).is_err());
        assert_eq!(check_bands(3).unwrap(), 3);
    }

    #[test]
    fn first_nine_names_are_the_core_names() {
        for (i, n) in crate::basis::NAMES.iter().enumerate() {
            assert_eq!(&name(i), n);
        }
    }
}
