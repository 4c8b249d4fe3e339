//! [`ShCoeffs`]: nine RGB lighting coefficients L_lm.

use crate::basis::{self, N_COEFFS};

/// Nine RGB coefficients in the order of [`basis::NAMES`]; `c[i][ch]` is
/// coefficient `i` of channel `ch` (0 = R, 1 = G, 2 = B).
///
/// What the numbers mean (raw radiance integrals L_lm, or something scaled)
/// is up to the caller; everything in this crate that produces an
/// `ShCoeffs` documents it, and the projection produces raw
/// `L_lm = integral of L(w) Y_lm(w) dw` (RH2001 eq. 4), in the unit of the
/// input radiance times steradians.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct ShCoeffs {
    /// `c[i][ch]`: coefficient `i` (index `l(l+1) + m`) of channel `ch`.
    pub c: [[f64; 3]; N_COEFFS],
}

impl ShCoeffs {
    /// All 27 values zero (no light).
    pub const fn zero() -> Self {
        Self {
            c: [[0.0; 3]; N_COEFFS],
        }
    }

    /// From `c[i][ch]`, coefficient-major as the field [`ShCoeffs::c`].
    pub fn from_array(c: [[f64; 3]; N_COEFFS]) -> Self {
        Self { c }
    }

    /// From 27 numbers, coefficient-major: `[L00.r, L00.g, L00.b, L1-1.r, ...]`.
    pub fn from_flat(v: &[f64; 27]) -> Self {
        let mut c = [[0.0; 3]; N_COEFFS];
        for (i, row) in c.iter_mut().enumerate() {
            row.copy_from_slice(&v[3 * i..3 * i + 3]);
        }
        Self { c }
    }

    /// 27 numbers, coefficient-major (the inverse of [`ShCoeffs::from_flat`]).
    pub fn to_flat(&self) -> [f64; 27] {
        let mut v = [0.0; 27];
        for (i, row) in self.c.iter().enumerate() {
            v[3 * i..3 * i + 3].copy_from_slice(row);
        }
        v
    }

    /// One channel's nine values.
    ///
    /// # Panics
    /// When `ch > 2` (there are three channels).
    pub fn channel(&self, ch: usize) -> [f64; N_COEFFS] {
        std::array::from_fn(|i| self.c[i][ch])
    }

    /// Every value times `s` (a change of unit or exposure: the map is linear).
    pub fn scaled(&self, s: f64) -> Self {
        self.map(|v| v * s)
    }

    /// `f` applied to each of the 27 values.
    pub fn map(&self, mut f: impl FnMut(f64) -> f64) -> Self {
        let mut out = *self;
        for row in out.c.iter_mut() {
            for v in row.iter_mut() {
                *v = f(*v);
            }
        }
        out
    }

    /// The sum, value by value: the coefficients of the sum of two
    /// environments (projection is linear).
    pub fn add(&self, other: &Self) -> Self {
        let mut out = *self;
        for (a, b) in out.c.iter_mut().zip(other.c.iter()) {
            for ch in 0..3 {
                a[ch] += b[ch];
            }
        }
        out
    }

    /// Reconstructed radiance `L(d) = sum L_lm Y_lm(d)` (the order-2 band-limited
    /// environment, not irradiance).
    pub fn radiance(&self, d: [f64; 3]) -> [f64; 3] {
        let y = basis::eval(d);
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

    /// Relative L2 distance `|a - b| / |b|` over all 27 numbers.
    pub fn rel_l2(&self, reference: &Self) -> f64 {
        let (mut num, mut den) = (0.0, 0.0);
        for (a, b) in self.to_flat().iter().zip(reference.to_flat().iter()) {
            num += (a - b) * (a - b);
            den += b * b;
        }
        (num / den).sqrt()
    }
}
