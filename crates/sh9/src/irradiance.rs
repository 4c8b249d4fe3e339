//! Irradiance from the nine coefficients: the nine-term sum (RH2001 eq. 7-8)
//! and the equivalent quadratic form `E(n) = n^T M n` (RH2001 eq. 11-12).
//!
//! Units: with raw L_lm from [`crate::project`] (radiance x sr), E is
//! irradiance (radiance x sr, e.g. W m^-2 for radiance in W m^-2 sr^-1).
//! The outgoing radiance of a Lambertian surface of albedo rho is
//! `rho * E / pi`.

use crate::basis::{self, BAND, N_COEFFS};
use crate::coeffs::ShCoeffs;
use std::f64::consts::PI;

/// A 4x4 matrix, row-major: `m[row][col]`.
pub type Mat4 = [[f64; 4]; 4];

/// The clamped-cosine convolution factors A_l of RH2001 eq. 8-9:
/// `A_0 = pi`, `A_1 = 2 pi / 3`, `A_2 = pi / 4`.
///
/// Derivation (Funk-Hecke theorem, as in RH2001 section 2 and eq. 9): the
/// clamped cosine max(cos t, 0) is zonal, so its convolution scales band l by
/// `A_l = 2 pi * integral_0^1 u P_l(u) du` (u = cos t, P_l Legendre):
/// l = 0: `2 pi * 1/2 = pi`; l = 1: `2 pi * integral u^2 = 2 pi / 3`;
/// l = 2: `2 pi * integral u (3u^2 - 1)/2 = 2 pi * (3/4 - 1/2)/2 = pi / 4`.
pub const A: [f64; 3] = [PI, 2.0 * PI / 3.0, PI / 4.0];

/// `A_l` for each storage index.
pub fn a_hat(i: usize) -> f64 {
    A[BAND[i]]
}

/// Convolve with the clamped cosine: `E_lm = A_l L_lm` (RH2001 eq. 7). The
/// result holds irradiance coefficients, so that `E(n) = sum E_lm Y_lm(n)`.
pub fn irradiance_coeffs(l: &ShCoeffs) -> ShCoeffs {
    let mut out = *l;
    for (i, row) in out.c.iter_mut().enumerate() {
        for v in row.iter_mut() {
            *v *= a_hat(i);
        }
    }
    out
}

/// `E(n) = sum_lm A_l L_lm Y_lm(n)` (RH2001 eq. 8) for a unit normal `n`.
pub fn irradiance(l: &ShCoeffs, n: [f64; 3]) -> [f64; 3] {
    let y = basis::eval(n);
    let mut e = [0.0; 3];
    for i in 0..N_COEFFS {
        let w = a_hat(i) * y[i];
        for (ch, ev) in e.iter_mut().enumerate() {
            *ev += w * l.c[i][ch];
        }
    }
    e
}

/// The constants c1..c5 of RH2001 eq. 12, derived from A_l and the basis
/// constants (so they carry full f64 precision, not the paper's six digits):
/// - `c1 = A2 * sqrt(15/(16 pi))          = 0.429043` (x^2 - y^2 and, doubled
///   off the diagonal, the xy/yz/xz terms: `2 c1 = A2 * sqrt(15/(4 pi))`)
/// - `c2 = A1 * sqrt(3/(4 pi)) / 2        = 0.511664` (linear terms, split over
///   the two symmetric entries of the last row/column)
/// - `c3 = 3 * A2 * sqrt(5/(16 pi))       = 0.743125` (the 3 z^2 part of Y20)
/// - `c4 = A0 * 1/(2 sqrt(pi))            = 0.886227` (constant term)
/// - `c5 = A2 * sqrt(5/(16 pi))           = 0.247708` (the -1 part of Y20)
pub fn matrix_constants() -> [f64; 5] {
    let k = basis::consts();
    [
        A[2] * k.k22,
        A[1] * k.k1 / 2.0,
        3.0 * A[2] * k.k20,
        A[0] * k.k00,
        A[2] * k.k20,
    ]
}

/// The symmetric 4x4 matrix of one channel (RH2001 eq. 12), so that
/// `E(n) = (x y z 1) M (x y z 1)^T` for unit `n = (x, y, z)`.
pub fn matrix_of_channel(l: &[f64; N_COEFFS]) -> Mat4 {
    let [c1, c2, c3, c4, c5] = matrix_constants();
    let [l00, l1m1, l10, l11, l2m2, l2m1, l20, l21, l22] = *l;
    [
        [c1 * l22, c1 * l2m2, c1 * l21, c2 * l11],
        [c1 * l2m2, -c1 * l22, c1 * l2m1, c2 * l1m1],
        [c1 * l21, c1 * l2m1, c3 * l20, c2 * l10],
        [c2 * l11, c2 * l1m1, c2 * l10, c4 * l00 - c5 * l20],
    ]
}

/// One matrix per channel (R, G, B).
pub fn matrices(l: &ShCoeffs) -> [Mat4; 3] {
    std::array::from_fn(|ch| matrix_of_channel(&l.channel(ch)))
}

/// Inverse of [`matrix_of_channel`]: recover the nine L_lm of a channel from
/// its matrix. Only the parts of a symmetric M that the sphere can see are
/// meaningful; this reads the entries eq. 12 defines.
pub fn channel_of_matrix(m: &Mat4) -> [f64; N_COEFFS] {
    let [c1, c2, c3, c4, c5] = matrix_constants();
    let l22 = m[0][0] / c1;
    let l2m2 = m[0][1] / c1;
    let l21 = m[0][2] / c1;
    let l11 = m[0][3] / c2;
    let l2m1 = m[1][2] / c1;
    let l1m1 = m[1][3] / c2;
    let l20 = m[2][2] / c3;
    let l10 = m[2][3] / c2;
    let l00 = (m[3][3] + c5 * l20) / c4;
    [l00, l1m1, l10, l11, l2m2, l2m1, l20, l21, l22]
}

/// `n^T M n` with `n = (x, y, z, 1)` (RH2001 eq. 11).
#[inline]
pub fn eval_matrix(m: &Mat4, n: [f64; 3]) -> f64 {
    let v = [n[0], n[1], n[2], 1.0];
    let mut e = 0.0;
    for i in 0..4 {
        let mut row = 0.0;
        for j in 0..4 {
            row += m[i][j] * v[j];
        }
        e += v[i] * row;
    }
    e
}

/// E(n) for all three channels through the matrices.
pub fn irradiance_matrix(ms: &[Mat4; 3], n: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|ch| eval_matrix(&ms[ch], n))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample_coeffs() -> ShCoeffs {
        // Grace Cathedral as printed in RH2001 (any values would do).
        ShCoeffs::from_array(sh9_testkit::GRACE_TABLE)
    }

    #[test]
    fn paper_matrix_constants() {
        // RH2001 eq. 12 prints c1..c5 to six decimals, computed from the
        // six-digit basis constants: the same formulas applied to those
        // printed constants reproduce the printed c_i to one unit of the last
        // digit (c4 = pi * 0.282095 = 0.8862276 is printed 0.886227) ...
        let printed = [0.429043, 0.511664, 0.743125, 0.886227, 0.247708];
        let (k00, k1, k20, k22) = (0.282095, 0.488603, 0.315392, 0.546274);
        let from_printed = [
            A[2] * k22,
            A[1] * k1 / 2.0,
            3.0 * A[2] * k20,
            A[0] * k00,
            A[2] * k20,
        ];
        for (p, v) in printed.iter().zip(from_printed) {
            assert!((p - v).abs() <= 1e-6, "{p} vs {v}");
        }
        // ... while the full-precision values differ from the printed ones by
        // the propagated rounding of those constants only (< 1.5e-6: c3 =
        // 0.7431239, c2 = 0.5116634).
        for (p, v) in printed.iter().zip(matrix_constants()) {
            assert!((p - v).abs() <= 1.5e-6, "{p} vs {v}");
        }
    }

    #[test]
    fn a_hat_values() {
        assert_eq!(A[0], PI);
        assert!((A[1] - 2.094_395_102_393_195).abs() < 1e-15);
        assert!((A[2] - std::f64::consts::FRAC_PI_4).abs() < 1e-15);
    }

    #[test]
    fn quadratic_form_equals_nine_term_sum() {
        let l = sample_coeffs();
        let ms = matrices(&l);
        // Deterministic spread of unit normals (Fibonacci sphere), both
        // evaluations are the same polynomial: agree to rounding (1e-13 abs
        // on values of order 1).
        for d in crate::quadrature::fibonacci_sphere(2000) {
            let a = irradiance(&l, d);
            let b = irradiance_matrix(&ms, d);
            for ch in 0..3 {
                assert!(
                    (a[ch] - b[ch]).abs() < 1e-13,
                    "{d:?} ch{ch}: {} vs {}",
                    a[ch],
                    b[ch]
                );
            }
        }
    }

    #[test]
    fn matrix_round_trip() {
        let l = sample_coeffs();
        let ms = matrices(&l);
        for ch in 0..3 {
            let back = channel_of_matrix(&ms[ch]);
            for i in 0..9 {
                assert!((back[i] - l.c[i][ch]).abs() < 1e-14);
            }
            // symmetric
            for i in 0..4 {
                for j in 0..4 {
                    assert_eq!(ms[ch][i][j], ms[ch][j][i]);
                }
            }
        }
    }

    #[test]
    fn constant_radiance_gives_pi_l() {
        // A constant environment of radiance L has L00 = L * sqrt(4 pi) and
        // every other coefficient zero; irradiance is pi * L everywhere.
        let mut l = ShCoeffs::zero();
        l.c[0] = [(4.0 * PI).sqrt(); 3];
        for d in [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.6, 0.0, 0.8]] {
            let e = irradiance(&l, d);
            assert!((e[0] - PI).abs() < 1e-14);
        }
    }
}
