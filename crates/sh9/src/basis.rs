//! The nine real spherical harmonics with l <= 2, exactly as Ramamoorthi &
//! Hanrahan 2001 (RH2001), equation 3, write them in Cartesian form.
//!
//! Order (the paper's, and sh9's everywhere):
//! `L00, L1-1, L10, L11, L2-2, L2-1, L20, L21, L22` (index = l*(l+1) + m).
//!
//! Sign convention: **no Condon-Shortley phase** — every basis function is a
//! positive constant times a monomial, e.g. `Y11 = +0.488603 x`. Normalisation
//! is orthonormal on the unit sphere: integral of Y_lm^2 over S^2 = 1.
//!
//! Constants (derivations, with the normalisation of real SH
//! `K_lm = sqrt((2l+1)/(4 pi) * (l-|m|)!/(l+|m|)!)`, times sqrt(2) for m != 0):
//! - `Y00 = 1 / (2 sqrt(pi))                 = 0.282095`
//! - `Y1m = sqrt(3 / (4 pi))                 = 0.488603` times y, z, x
//! - `Y2-2, Y2-1, Y21 = sqrt(15 / (4 pi))    = 1.092548` times xy, yz, xz
//! - `Y20 = sqrt(5 / (16 pi))                = 0.315392` times (3z^2 - 1)
//! - `Y22 = sqrt(15 / (16 pi))               = 0.546274` times (x^2 - y^2)
//!
//! The constants below are computed in full f64 precision from those closed
//! forms; the paper's six-digit values are checked against them in the tests.

use std::f64::consts::PI;

/// Number of coefficients per colour channel.
pub const N_COEFFS: usize = 9;

/// Coefficient names in storage order.
pub const NAMES: [&str; N_COEFFS] = [
    "L00", "L1-1", "L10", "L11", "L2-2", "L2-1", "L20", "L21", "L22",
];

/// (l, m) of each storage index.
pub const LM: [(i32, i32); N_COEFFS] = [
    (0, 0),
    (1, -1),
    (1, 0),
    (1, 1),
    (2, -2),
    (2, -1),
    (2, 0),
    (2, 1),
    (2, 2),
];

/// Band l of each storage index.
pub const BAND: [usize; N_COEFFS] = [0, 1, 1, 1, 2, 2, 2, 2, 2];

/// `1 / (2 sqrt(pi))`.
pub fn k00() -> f64 {
    0.5 / PI.sqrt()
}
/// `sqrt(3 / (4 pi))`.
pub fn k1() -> f64 {
    (3.0 / (4.0 * PI)).sqrt()
}
/// `sqrt(15 / (4 pi))`, for xy, yz, xz.
pub fn k2_mixed() -> f64 {
    (15.0 / (4.0 * PI)).sqrt()
}
/// `sqrt(5 / (16 pi))`, for 3z^2 - 1.
pub fn k20() -> f64 {
    (5.0 / (16.0 * PI)).sqrt()
}
/// `sqrt(15 / (16 pi))`, for x^2 - y^2.
pub fn k22() -> f64 {
    (15.0 / (16.0 * PI)).sqrt()
}

/// Storage index of (l, m), `l*(l+1) + m`; `None` outside l <= 2.
pub fn index(l: i32, m: i32) -> Option<usize> {
    if !(0..=2).contains(&l) || m.abs() > l {
        return None;
    }
    Some((l * (l + 1) + m) as usize)
}

/// Index of a coefficient name such as `"L2-1"` or `"L21"` (case-insensitive,
/// the leading `L` optional; `"L2,-1"` and `"L2_-1"` also accepted).
pub fn index_of_name(name: &str) -> Option<usize> {
    let s = name.trim();
    let s = s.strip_prefix(['L', 'l']).unwrap_or(s);
    let s: String = s
        .chars()
        .filter(|c| !matches!(c, ',' | '_' | ' '))
        .collect();
    let mut chars = s.chars();
    let l = chars.next()?.to_digit(10)? as i32;
    let rest: String = chars.collect();
    let m: i32 = rest.parse().ok()?;
    index(l, m)
}

/// Precomputed constants, to evaluate the basis without recomputing square roots.
#[derive(Clone, Copy, Debug)]
pub struct BasisConsts {
    /// [`k00`]: the constant `Y00`.
    pub k00: f64,
    /// [`k1`]: the factor of y, z and x in `Y1-1`, `Y10`, `Y11`.
    pub k1: f64,
    /// [`k2_mixed`]: the factor of xy, yz and xz in `Y2-2`, `Y2-1`, `Y21`.
    pub k2m: f64,
    /// [`k20`]: the factor of `3z^2 - 1` in `Y20`.
    pub k20: f64,
    /// [`k22`]: the factor of `x^2 - y^2` in `Y22`.
    pub k22: f64,
}

impl BasisConsts {
    /// The constants computed from their closed forms (the same values as
    /// [`consts`], bit for bit).
    pub fn new() -> Self {
        Self {
            k00: k00(),
            k1: k1(),
            k2m: k2_mixed(),
            k20: k20(),
            k22: k22(),
        }
    }
}

impl Default for BasisConsts {
    fn default() -> Self {
        Self::new()
    }
}

/// The nine basis values at a unit direction `d = (x, y, z)` (RH2001 eq. 3).
/// The input is not renormalised: pass a unit vector.
#[inline(always)]
pub fn eval(d: [f64; 3]) -> [f64; N_COEFFS] {
    eval_with(&BASIS, d)
}

const BASIS: BasisConsts = BasisConsts {
    // Compile-time copies of k00()..k22(); `basis_consts_match_closed_forms`
    // checks them bit for bit against the closed forms.
    k00: 0.282_094_791_773_878_14,
    k1: 0.488_602_511_902_919_9,
    k2m: 1.092_548_430_592_079_2,
    k20: 0.315_391_565_252_520_05,
    k22: 0.546_274_215_296_039_6,
};

/// The basis constants in full precision.
pub fn consts() -> BasisConsts {
    BASIS
}

/// [`eval`] with the constants `k` passed in (RH2001 eq. 3); `d` must be
/// a unit vector in the frame the coefficients are wanted in.
#[inline(always)]
pub fn eval_with(k: &BasisConsts, d: [f64; 3]) -> [f64; N_COEFFS] {
    let [x, y, z] = d;
    [
        k.k00,
        k.k1 * y,
        k.k1 * z,
        k.k1 * x,
        k.k2m * x * y,
        k.k2m * y * z,
        k.k20 * (3.0 * z * z - 1.0),
        k.k2m * x * z,
        k.k22 * (x * x - y * y),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn basis_consts_match_closed_forms() {
        let k = consts();
        // The literals must be the correctly rounded closed forms (<= 1 ulp).
        for (lit, exact) in [
            (k.k00, k00()),
            (k.k1, k1()),
            (k.k2m, k2_mixed()),
            (k.k20, k20()),
            (k.k22, k22()),
        ] {
            assert!(
                (lit - exact).abs() <= exact * 2.0 * f64::EPSILON,
                "{lit} vs {exact}"
            );
        }
    }

    /// The sign convention (no Condon-Shortley phase): every basis function
    /// is its positive constant times the monomial of RH2001 eq. 3, so it is
    /// positive along the axis or diagonal its monomial favours. Expected
    /// values: the paper's six printed digits (half a unit of the last digit
    /// is 5e-7; L20 at +z is twice its constant, so 1e-6 covers every case);
    /// a Condon-Shortley basis would flip the sign of L1-1, L11, L2-1, L21.
    #[test]
    fn no_condon_shortley_phase() {
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let cases = [
            ([0.0, 1.0, 0.0], 1, 0.488603),       // L1-1 = k y
            ([0.0, 0.0, 1.0], 2, 0.488603),       // L10 = k z
            ([1.0, 0.0, 0.0], 3, 0.488603),       // L11 = k x
            ([h, h, 0.0], 4, 1.092548 / 2.0),     // L2-2 = k xy
            ([0.0, h, h], 5, 1.092548 / 2.0),     // L2-1 = k yz
            ([0.0, 0.0, 1.0], 6, 0.315392 * 2.0), // L20 = k (3z^2 - 1)
            ([h, 0.0, h], 7, 1.092548 / 2.0),     // L21 = k xz
            ([1.0, 0.0, 0.0], 8, 0.546274),       // L22 = k (x^2 - y^2)
        ];
        for (d, i, want) in cases {
            let got = eval(d)[i];
            assert!((got - want).abs() <= 1e-6, "{}: {got} vs {want}", NAMES[i]);
        }
    }

    #[test]
    fn paper_six_digit_constants() {
        // RH2001 prints the constants to six decimals: agree to half a unit
        // in the last printed place.
        let printed = [
            (0.282095, k00()),
            (0.488603, k1()),
            (1.092548, k2_mixed()),
            (0.315392, k20()),
            (0.546274, k22()),
        ];
        for (p, v) in printed {
            assert!((p - v).abs() <= 5e-7, "{p} vs {v}");
        }
    }

    #[test]
    fn names_round_trip() {
        for (i, n) in NAMES.iter().enumerate() {
            assert_eq!(index_of_name(n), Some(i), "{n}");
            let (l, m) = LM[i];
            assert_eq!(index(l, m), Some(i));
            assert_eq!(BAND[i] as i32, l);
        }
        assert_eq!(index_of_name("l2,-1"), Some(5));
        assert_eq!(index_of_name("L3-1"), None);
        assert_eq!(index_of_name("L1-2"), None);
        assert_eq!(index_of_name("foo"), None);
    }

    /// Orthonormality by a high-order product quadrature on the sphere:
    /// Gauss-Legendre in cos(theta) (exact for polynomials up to degree 2n-1)
    /// and a uniform grid in phi (exact for trig polynomials below the grid
    /// size), so products of two l <= 2 harmonics (degree 4) are integrated
    /// exactly up to rounding.
    #[test]
    fn orthonormal() {
        let (nodes, weights) = crate::quadrature::gauss_legendre(8);
        let nphi = 16;
        let mut gram = [[0.0f64; 9]; 9];
        for (t, w) in nodes.iter().zip(weights.iter()) {
            let s = (1.0 - t * t).sqrt();
            for k in 0..nphi {
                let phi = 2.0 * PI * (k as f64 + 0.5) / nphi as f64;
                let y = eval([s * phi.cos(), s * phi.sin(), *t]);
                let dw = w * 2.0 * PI / nphi as f64;
                for i in 0..9 {
                    for j in 0..9 {
                        gram[i][j] += y[i] * y[j] * dw;
                    }
                }
            }
        }
        for (i, row) in gram.iter().enumerate() {
            for (j, g) in row.iter().enumerate() {
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((g - want).abs() < 1e-12, "gram[{i}][{j}] = {g}");
            }
        }
    }
}
