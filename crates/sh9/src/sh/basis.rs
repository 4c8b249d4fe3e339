//! Evaluation of the real spherical harmonics of any degree at a direction,
//! by recurrence, in sh9's convention (see the [module docs](super)).
//!
//! With `d = (x, y, z)` and `C_m + i S_m = (x + i y)^m` (so
//! `C_m = sin^m(theta) cos(m phi)`, `S_m = sin^m(theta) sin(m phi)`, built by
//! `C_m = x C_{m-1} - y S_{m-1}`, `S_m = x S_{m-1} + y C_{m-1}`), and
//! `Q_l^m(z) = P_l^m(z) / sin^m(theta)` (a polynomial, see [`super::legendre`]):
//!
//! - `Y_l0 = K_l0 Q_l^0(z)`,
//! - `Y_lm = sqrt(2) K_lm Q_l^m(z) C_m`, `Y_l-m = sqrt(2) K_lm Q_l^m(z) S_m` (m > 0),
//! - `K_lm = sqrt((2l + 1)/(4 pi) (l - m)!/(l + m)!)`.
//!
//! The normalisation is folded into the recurrence (`Qn_l^m = N_lm Q_l^m`
//! with `N_lm = K_lm`, times sqrt 2 for m > 0):
//! `Qn_l^m = alpha_lm z Qn_{l-1}^m - beta_lm Qn_{l-2}^m` with
//! `alpha_lm = (2l - 1)/(l - m) N_lm/N_{l-1,m}` and
//! `beta_lm = (l + m - 1)/(l - m) N_lm/N_{l-2,m}`, both finite and O(1), so
//! no factorial is ever formed at run time. Every function is a positive
//! constant times a monomial-style product: no Condon-Shortley phase.

use super::{index, legendre::tri_len};
use std::f64::consts::PI;

/// Directions [`Basis::accumulate`] takes at a time.
pub const LANES: usize = 8;

/// Precomputed recurrence constants for `bands` bands.
#[derive(Clone, Debug)]
pub struct Basis {
    bands: usize,
    /// `Qn_m^m` for each m (the seeds, constants since `Q_m^m = (2m-1)!!`).
    seed: Vec<f64>,
    /// `Qn_{m+1}^m / (z Qn_m^m)`.
    first: Vec<f64>,
    /// `(alpha, beta)` at triangular index `l (l + 1)/2 + m`, l >= m + 2.
    ab: Vec<(f64, f64)>,
}

/// `ln((l - m)! / (l + m)!)`, summed as logs so that no factorial overflows.
fn ln_fact_ratio(l: usize, m: usize) -> f64 {
    -((l - m + 1)..=(l + m))
        .map(|k| (k as f64).ln())
        .sum::<f64>()
}

/// `N_lm = K_lm` (m = 0) or `sqrt(2) K_lm` (m > 0).
pub fn norm(l: usize, m: usize) -> f64 {
    let k2 = (2 * l + 1) as f64 / (4.0 * PI) * ln_fact_ratio(l, m).exp();
    let k = k2.sqrt();
    if m == 0 {
        k
    } else {
        std::f64::consts::SQRT_2 * k
    }
}

impl Basis {
    /// The constants for `bands` bands (any count; callers check it against
    /// [`super::MAX_BANDS`]).
    pub fn new(bands: usize) -> Self {
        let mut seed = Vec::with_capacity(bands);
        let mut first = Vec::with_capacity(bands);
        let mut ab = vec![(0.0, 0.0); tri_len(bands)];
        let mut dfact = 1.0f64; // (2m - 1)!!, exact in f64 far beyond l = 31's 1e37 range
        for m in 0..bands {
            if m > 0 {
                dfact *= (2 * m - 1) as f64;
            }
            seed.push(norm(m, m) * dfact);
            first.push(if m + 1 < bands {
                (2 * m + 1) as f64 * norm(m + 1, m) / norm(m, m)
            } else {
                0.0
            });
            for l in m + 2..bands {
                let d = (l - m) as f64;
                let alpha = (2 * l - 1) as f64 / d * norm(l, m) / norm(l - 1, m);
                let beta = (l + m - 1) as f64 / d * norm(l, m) / norm(l - 2, m);
                ab[l * (l + 1) / 2 + m] = (alpha, beta);
            }
        }
        Self {
            bands,
            seed,
            first,
            ab,
        }
    }

    /// The number of bands the constants cover.
    pub fn bands(&self) -> usize {
        self.bands
    }

    /// All `bands^2` values `Y_lm(d)` at a unit direction `d`, written into
    /// `out[index(l, m)]`. `d` is not renormalised.
    ///
    /// # Panics
    /// When `out` is shorter than `bands^2`.
    #[inline]
    pub fn eval(&self, d: [f64; 3], out: &mut [f64]) {
        let [x, y, z] = d;
        let (mut c, mut s) = (1.0, 0.0);
        let out = &mut out[..self.bands * self.bands];
        for m in 0..self.bands {
            if m > 0 {
                (c, s) = (x * c - y * s, x * s + y * c);
            }
            let mi = m as i64;
            let mut q2 = self.seed[m];
            self.put(out, m, mi, q2, c, s);
            if m + 1 >= self.bands {
                continue;
            }
            let mut q1 = self.first[m] * z * q2;
            self.put(out, m + 1, mi, q1, c, s);
            for l in m + 2..self.bands {
                let (a, b) = self.ab[l * (l + 1) / 2 + m];
                let q = a * z * q1 - b * q2;
                self.put(out, l, mi, q, c, s);
                q2 = q1;
                q1 = q;
            }
        }
    }

    /// Adds `Y_lm(d_k) w_k` over a batch of [`LANES`] directions `d_k` with
    /// RGB weights `w_k` (radiance times solid angle; zero pads a short
    /// batch) to `sums[index(l, m)]`, for `l >= lo`. The same recurrence as
    /// [`Basis::eval`] run on the lanes side by side: its steps along l
    /// depend on each other, so one direction at a time waits on every
    /// multiply, while independent lanes keep the arithmetic busy (and no
    /// `Y` buffer is written and read back).
    pub fn accumulate(
        &self,
        d: &[[f64; 3]; LANES],
        w: &[[f64; 3]; LANES],
        lo: usize,
        sums: &mut [[f64; 3]],
    ) {
        let bands = self.bands;
        let sums = &mut sums[..bands * bands];
        let z: [f64; LANES] = std::array::from_fn(|k| d[k][2]);
        let mut c = [1.0f64; LANES];
        let mut s = [0.0f64; LANES];
        for m in 0..bands {
            if m > 0 {
                for k in 0..LANES {
                    let [x, y, _] = d[k];
                    (c[k], s[k]) = (x * c[k] - y * s[k], x * s[k] + y * c[k]);
                }
            }
            // The weights times the azimuthal factors of this m.
            let wc: [[f64; 3]; LANES] = std::array::from_fn(|k| w[k].map(|v| v * c[k]));
            let ws: [[f64; 3]; LANES] = std::array::from_fn(|k| w[k].map(|v| v * s[k]));
            let emit = |sums: &mut [[f64; 3]], l: usize, q: &[f64; LANES]| {
                if l < lo {
                    return;
                }
                let base = l * (l + 1);
                let dot = |wt: &[[f64; 3]; LANES], ch: usize| -> f64 {
                    (0..LANES).map(|k| q[k] * wt[k][ch]).sum()
                };
                if m == 0 {
                    for ch in 0..3 {
                        sums[base][ch] += dot(w, ch);
                    }
                } else {
                    for ch in 0..3 {
                        sums[base + m][ch] += dot(&wc, ch);
                        sums[base - m][ch] += dot(&ws, ch);
                    }
                }
            };
            let mut q2 = [self.seed[m]; LANES];
            emit(sums, m, &q2);
            if m + 1 >= bands {
                continue;
            }
            let f = self.first[m];
            let mut q1: [f64; LANES] = std::array::from_fn(|k| f * z[k] * q2[k]);
            emit(sums, m + 1, &q1);
            for l in m + 2..bands {
                let (a, b) = self.ab[l * (l + 1) / 2 + m];
                let q: [f64; LANES] = std::array::from_fn(|k| a * z[k] * q1[k] - b * q2[k]);
                emit(sums, l, &q);
                q2 = q1;
                q1 = q;
            }
        }
    }

    #[inline(always)]
    fn put(&self, out: &mut [f64], l: usize, m: i64, q: f64, c: f64, s: f64) {
        if m == 0 {
            out[index(l, 0)] = q;
        } else {
            out[index(l, m)] = q * c;
            out[index(l, -m)] = q * s;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The general recurrence against RH2001's closed forms (crate::basis)
    /// for l <= 2, at many directions: equal to 1e-15 (a few ulps of values
    /// of order 1).
    #[test]
    fn equals_closed_forms_for_l_up_to_2() {
        let b = Basis::new(3);
        let mut y = vec![0.0; 9];
        for k in 0..200 {
            let zz = 1.0 - 2.0 * (k as f64 + 0.5) / 200.0;
            let r = (1.0 - zz * zz).sqrt();
            let phi = k as f64 * 2.399963;
            let d = [r * phi.cos(), r * phi.sin(), zz];
            b.eval(d, &mut y);
            let want = crate::basis::eval(d);
            for i in 0..9 {
                assert!(
                    (y[i] - want[i]).abs() < 1e-15,
                    "{i}: {} vs {}",
                    y[i],
                    want[i]
                );
            }
        }
    }

    /// Known closed forms of band 3 (no Condon-Shortley phase):
    /// `Y3-3 = sqrt(35/(32 pi)) y (3x^2 - y^2)`, `Y30 = sqrt(7/(16 pi)) z (5z^2 - 3)`,
    /// `Y33 = sqrt(35/(32 pi)) x (x^2 - 3y^2)`.
    #[test]
    fn band_3_closed_forms() {
        let b = Basis::new(4);
        let mut y = vec![0.0; 16];
        let d = [0.48, -0.6, 0.64];
        b.eval(d, &mut y);
        let [x, yy, z] = d;
        let k33 = (35.0 / (32.0 * PI)).sqrt();
        let k30 = (7.0 / (16.0 * PI)).sqrt();
        assert!((y[9] - k33 * yy * (3.0 * x * x - yy * yy)).abs() < 1e-15);
        assert!((y[12] - k30 * z * (5.0 * z * z - 3.0)).abs() < 1e-15);
        assert!((y[15] - k33 * x * (x * x - 3.0 * yy * yy)).abs() < 1e-15);
    }
}
