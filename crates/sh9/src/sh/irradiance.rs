//! Irradiance from any number of bands: the clamped-cosine factors `A_l` for
//! every l (Funk-Hecke), `E(n) = sum_lm A_l L_lm Y_lm(n)` (RH2001 eq. 7-8
//! without the truncation at l = 2), and the radiance reconstruction
//! `L(d) = sum_lm L_lm Y_lm(d)`.
//!
//! ## `A_l` (RH2001 eq. 8-9, generalised)
//! The clamped cosine `max(u, 0)` (`u = cos` of the angle to the normal) is
//! zonal, so by the Funk-Hecke theorem its convolution multiplies band l by
//! `A_l = 2 pi integral_0^1 u P_l(u) du`. With the Legendre identities
//! `(2l + 1) u P_l = (l + 1) P_{l+1} + l P_{l-1}` and, from
//! `(2n + 1) P_n = P'_{n+1} - P'_{n-1}` and `P_k(1) = 1`,
//! `integral_0^1 P_n = (P_{n-1}(0) - P_{n+1}(0)) / (2n + 1)` (n >= 1), the
//! integral needs only `P_k(0)`: zero for odd k, `(-1)^(k/2) (k-1)!!/k!!`
//! for even k. Hence
//! - `A_0 = pi`, `A_1 = 2 pi / 3`;
//! - `A_l = 0` for odd `l > 1` (every `P_k(0)` involved has odd k);
//! - for even `l >= 2`, collecting the terms,
//!   `A_l = 2 pi (-1)^(l/2 + 1) / ((l - 1)(l + 2)) * (l - 1)!!/l!!`,
//!   (RH2001 eq. 9: `(l-1)!!/l!! = l! / (2^l ((l/2)!)^2)`), e.g. `A_2 = pi/4`,
//!   `A_4 = -pi/24`, `A_6 = pi/64`; `|A_l| ~ l^(-5/2)` since
//!   `(l-1)!!/l!! ~ sqrt(2 / (pi l))`.
//!
//! The tests check these against Gauss-Legendre quadrature of
//! `2 pi u P_l(u)` and against [`crate::irradiance::A`].

use super::{basis::Basis, ShN};
use std::f64::consts::PI;

/// `A_l` of the clamped cosine (see the module docs).
pub fn a_l(l: usize) -> f64 {
    match l {
        0 => PI,
        1 => 2.0 * PI / 3.0,
        _ if l % 2 == 1 => 0.0,
        _ => {
            // (l - 1)!! / l!! as a running product of (k - 1)/k over even k.
            let ratio: f64 = (2..=l)
                .step_by(2)
                .map(|k| (k - 1) as f64 / k as f64)
                .product();
            let sign = if (l / 2) % 2 == 1 { 1.0 } else { -1.0 };
            2.0 * PI * sign * ratio / ((l - 1) * (l + 2)) as f64
        }
    }
}

/// Irradiance coefficients `E_lm = A_l L_lm` (RH2001 eq. 7).
pub fn irradiance_coeffs(l: &ShN) -> ShN {
    l.scale_bands(a_l)
}

/// Evaluates band-limited functions at many directions with one basis and
/// one scratch buffer.
pub struct Evaluator {
    basis: Basis,
    y: Vec<f64>,
}

impl Evaluator {
    /// An evaluator of `bands` bands (its basis constants and scratch).
    pub fn new(bands: usize) -> Self {
        Self {
            basis: Basis::new(bands),
            y: vec![0.0; bands * bands],
        }
    }

    /// `sum c_lm Y_lm(d)` over the bands both `c` and the evaluator have
    /// (see [`ShN::eval`]).
    pub fn eval(&mut self, c: &ShN, d: [f64; 3]) -> [f64; 3] {
        c.eval(&self.basis, d, &mut self.y)
    }
}

/// `E(n) = sum_lm A_l L_lm Y_lm(n)` for raw `L_lm` and a unit normal.
pub fn irradiance(l: &ShN, n: [f64; 3]) -> [f64; 3] {
    Evaluator::new(l.bands()).eval(&irradiance_coeffs(l), n)
}

/// The reconstructed radiance `sum_lm L_lm Y_lm(d)`.
pub fn radiance(l: &ShN, d: [f64; 3]) -> [f64; 3] {
    Evaluator::new(l.bands()).eval(l, d)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::quadrature::GaussRule;

    /// Against quadrature of the definition: P_l by its own three-term
    /// recurrence, a 40-point rule on [0, 1] is exact for degree <= 79.
    #[test]
    fn a_l_matches_funk_hecke_quadrature() {
        let rule = GaussRule::new(40);
        for l in 0..32 {
            let q = 2.0
                * PI
                * rule.integrate(0.0, 1.0, |u| {
                    let (mut p0, mut p1) = (1.0, u);
                    if l == 0 {
                        return u;
                    }
                    for k in 1..l {
                        let p2 = ((2 * k + 1) as f64 * u * p1 - k as f64 * p0) / (k + 1) as f64;
                        p0 = p1;
                        p1 = p2;
                    }
                    u * p1
                });
            assert!((a_l(l) - q).abs() < 1e-14, "A_{l}: {} vs {q}", a_l(l));
        }
        assert!((a_l(4) + PI / 24.0).abs() < 1e-15);
        assert!((a_l(6) - PI / 64.0).abs() < 1e-15);
        for l in 0..3 {
            assert_eq!(a_l(l), crate::irradiance::A[l]);
        }
    }

    /// Regression: an evaluator of more bands than the coefficients sliced
    /// its scratch buffer past the end and panicked. The extra bands now
    /// contribute nothing, so the result equals the evaluator of the
    /// coefficients' own bands (both sums are term for term the same).
    #[test]
    fn evaluator_of_more_bands_than_the_coefficients_does_not_panic() {
        let mut rows = vec![[0.0; 3]; 9];
        for (i, r) in rows.iter_mut().enumerate() {
            *r = [1.0 + i as f64, -0.5 * i as f64, 0.25];
        }
        let c = ShN::from_rows(rows).unwrap();
        let d = [0.6, 0.0, 0.8];
        let wide = Evaluator::new(6).eval(&c, d);
        let own = Evaluator::new(3).eval(&c, d);
        assert_eq!(wide, own);
        // Fewer bands than the coefficients: the higher ones are left out,
        // so two bands see only L00 and the l = 1 row.
        let two = Evaluator::new(2).eval(&c, d);
        let low = ShN::from_rows(c.c[..4].to_vec()).unwrap();
        assert_eq!(two, Evaluator::new(2).eval(&low, d));
    }
}
