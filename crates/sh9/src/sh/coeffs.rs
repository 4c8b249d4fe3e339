//! [`ShN`]: RGB coefficients of any number of bands.

use super::{basis::Basis, check_bands, n_coeffs, BandsError};
use crate::coeffs::ShCoeffs;

/// `bands^2` RGB coefficients in storage order `l (l + 1) + m`; `c[i][ch]`.
/// Like [`ShCoeffs`], what the numbers mean (raw `L_lm`, irradiance
/// `A_l L_lm`, ...) is up to whoever made them.
#[derive(Clone, Debug, PartialEq)]
pub struct ShN {
    bands: usize,
    /// `c[i][ch]`: coefficient `i` of channel `ch`, `bands^2` rows (keep
    /// that length when editing it in place).
    pub c: Vec<[f64; 3]>,
}

impl ShN {
    /// All zero; `bands` in 1 ..= [`super::MAX_BANDS`].
    ///
    /// # Errors
    /// [`BandsError::OutOfRange`] for any other band count.
    pub fn zero(bands: usize) -> Result<Self, BandsError> {
        check_bands(bands)?;
        Ok(Self {
            bands,
            c: vec![[0.0; 3]; n_coeffs(bands)],
        })
    }

    /// From rows in storage order; the length must be a square `N^2`.
    ///
    /// # Errors
    /// [`BandsError::NotSquare`] when the length is not a square,
    /// [`BandsError::OutOfRange`] when `N` is 0 or above
    /// [`super::MAX_BANDS`].
    pub fn from_rows(c: Vec<[f64; 3]>) -> Result<Self, BandsError> {
        let bands = (c.len() as f64).sqrt().round() as usize;
        if bands * bands != c.len() {
            return Err(BandsError::NotSquare { len: c.len() });
        }
        check_bands(bands)?;
        Ok(Self { bands, c })
    }

    /// The nine coefficients as `N = 3` (no rounding).
    pub fn from_nine(c: &ShCoeffs) -> Self {
        Self {
            bands: 3,
            c: c.c.to_vec(),
        }
    }

    /// The number of bands `N` (degrees `l = 0 .. N - 1`).
    pub fn bands(&self) -> usize {
        self.bands
    }

    /// The first nine (bands l <= 2), zero-padded when `bands < 3`.
    pub fn nine(&self) -> ShCoeffs {
        let mut out = ShCoeffs::zero();
        for (o, v) in out.c.iter_mut().zip(self.c.iter()) {
            *o = *v;
        }
        out
    }

    /// The first `bands` bands (truncation), or zero-padded to `bands`.
    ///
    /// # Errors
    /// [`BandsError::OutOfRange`] when `bands` is 0 or above
    /// [`super::MAX_BANDS`].
    pub fn with_bands(&self, bands: usize) -> Result<Self, BandsError> {
        let mut out = Self::zero(bands)?;
        for (o, v) in out.c.iter_mut().zip(self.c.iter()) {
            *o = *v;
        }
        Ok(out)
    }

    /// Every value of band `l` multiplied by `f(l)`.
    ///
    /// # Panics
    /// When [`ShN::c`] was shortened below `bands^2` rows by hand.
    pub fn scale_bands(&self, mut f: impl FnMut(usize) -> f64) -> Self {
        let mut out = self.clone();
        for l in 0..self.bands {
            let w = f(l);
            for row in &mut out.c[l * l..(l + 1) * (l + 1)] {
                for v in row.iter_mut() {
                    *v *= w;
                }
            }
        }
        out
    }

    /// `sum_lm c_lm Y_lm(d)` per channel: the band-limited function these
    /// coefficients stand for (radiance for raw `L_lm`). `y` is scratch
    /// space. The sum runs over the bands both `basis` and `self` have:
    /// coefficients above the basis's bands are left out.
    pub fn eval(&self, basis: &Basis, d: [f64; 3], y: &mut Vec<f64>) -> [f64; 3] {
        // Sized for the basis, not the coefficients: a basis of more bands
        // used to slice past the end of `y` and panic.
        y.resize(basis.bands() * basis.bands(), 0.0);
        basis.eval(d, y);
        let mut out = [0.0; 3];
        for (yi, row) in y.iter().zip(self.c.iter()) {
            for ch in 0..3 {
                out[ch] += yi * row[ch];
            }
        }
        out
    }

    /// True when every value is finite.
    pub fn is_finite(&self) -> bool {
        self.c.iter().flatten().all(|v| v.is_finite())
    }

    /// Relative L2 distance `|a - b| / |b|` over all values (the bands of
    /// the shorter are compared, the rest of the longer count in full).
    pub fn rel_l2(&self, reference: &Self) -> f64 {
        let n = self.c.len().max(reference.c.len());
        let get = |c: &Self, i: usize| c.c.get(i).copied().unwrap_or([0.0; 3]);
        let (mut num, mut den) = (0.0, 0.0);
        for i in 0..n {
            let (a, b) = (get(self, i), get(reference, i));
            for ch in 0..3 {
                num += (a[ch] - b[ch]) * (a[ch] - b[ch]);
                den += b[ch] * b[ch];
            }
        }
        (num / den).sqrt()
    }
}
