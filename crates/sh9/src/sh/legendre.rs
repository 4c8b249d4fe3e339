//! Associated Legendre functions without the Condon-Shortley phase, and
//! their exact integrals over an interval, both by recurrence.
//!
//! `P_l^m(z) = (1 - z^2)^(m/2) d^m P_l(z) / dz^m` for `0 <= m <= l` (no
//! `(-1)^m`). The three-term recurrences used (e.g. Abramowitz & Stegun
//! 8.5.3, 8.5.4 and 8.6.18; every identity is linear in `P^m` at fixed `m`,
//! so the phase convention does not change them):
//!
//! - `P_m^m = (2m - 1)!! (1 - z^2)^(m/2)`,
//! - `P_{m+1}^m = (2m + 1) z P_m^m`,
//! - `(l - m) P_l^m = (2l - 1) z P_{l-1}^m - (l + m - 1) P_{l-2}^m`.
//!
//! ## Integrals `J_l^m = integral_a^b P_l^m(z) dz`
//! From the recurrence above and the derivative identity
//! `(1 - z^2) dP_l^m/dz = (l + 1) z P_l^m - (l - m + 1) P_{l+1}^m`:
//! integrating the identity by parts gives
//! `(l - 1) integral z P_l^m = [(1 - z^2) P_l^m]_a^b + (l - m + 1) J_{l+1}^m`,
//! and putting that into the integrated three-term recurrence
//! `(l - m + 1) J_{l+1}^m = (2l + 1) integral z P_l^m - (l + m) J_{l-1}^m`
//! leaves
//!
//! `J_{l+1}^m = ((l - 1)(l + m) J_{l-1}^m - (2l + 1) [(1 - z^2) P_l^m]_a^b) / ((l + 2)(l - m + 1))`,
//!
//! valid from `l = m` (where `J_{m-1}^m = 0`). The seed is
//! `J_m^m = (2m - 1)!! integral sin^(m+1) t dt` over the polar interval
//! (`z = cos t`), see `sin_power_integral`.
//! Checked against Gauss-Legendre quadrature in the tests.

/// `P_l^m(z)` for all `m <= l < bands`, stored at `l (l + 1) / 2 + m`
/// (triangular). `s = sqrt(1 - z^2)` is passed in (the caller has it exactly
/// as `sin theta`).
pub fn assoc_legendre(bands: usize, z: f64, s: f64, out: &mut [f64]) {
    let tri = |l: usize, m: usize| l * (l + 1) / 2 + m;
    let mut pmm = 1.0;
    for m in 0..bands {
        if m > 0 {
            pmm *= (2 * m - 1) as f64 * s;
        }
        out[tri(m, m)] = pmm;
        if m + 1 < bands {
            out[tri(m + 1, m)] = (2 * m + 1) as f64 * z * pmm;
        }
        for l in m + 2..bands {
            out[tri(l, m)] = ((2 * l - 1) as f64 * z * out[tri(l - 1, m)]
                - (l + m - 1) as f64 * out[tri(l - 2, m)])
                / (l - m) as f64;
        }
    }
}

/// Number of triangular entries for `bands` bands.
pub const fn tri_len(bands: usize) -> usize {
    bands * (bands + 1) / 2
}

/// `integral_{t0}^{t1} P_l^m(cos t) sin t dt` (= `J_l^m` over
/// `[cos t1, cos t0]`) for all `m <= l < bands`, triangular like
/// [`assoc_legendre`]. `scratch` needs `2 tri_len(bands)` entries.
pub fn polar_integrals(bands: usize, t0: f64, t1: f64, out: &mut [f64], scratch: &mut [f64]) {
    let n = tri_len(bands);
    let (p0, p1) = scratch.split_at_mut(n);
    let (s0, c0) = t0.sin_cos();
    let (s1, c1) = t1.sin_cos();
    assoc_legendre(bands, c0, s0, p0);
    assoc_legendre(bands, c1, s1, &mut p1[..n]);
    let tri = |l: usize, m: usize| l * (l + 1) / 2 + m;
    // [(1 - z^2) P_l^m(z)] from z = cos t1 to z = cos t0.
    let edge = |l: usize, m: usize| s0 * s0 * p0[tri(l, m)] - s1 * s1 * p1[tri(l, m)];
    let mut dfact = 1.0; // (2m - 1)!!
    for m in 0..bands {
        if m > 0 {
            dfact *= (2 * m - 1) as f64;
        }
        out[tri(m, m)] = dfact * sin_power_integral(m + 1, t0, t1);
        for l in m..bands - 1 {
            let prev = if l > m { out[tri(l - 1, m)] } else { 0.0 };
            let num = (l as f64 - 1.0) * (l + m) as f64 * prev - (2 * l + 1) as f64 * edge(l, m);
            out[tri(l + 1, m)] = num / ((l + 2) * (l - m + 1)) as f64;
        }
    }
}

/// `integral_{t0}^{t1} sin^n t dt`. The reduction formula
/// `W_n = -[sin^(n-1) t cos t]/n + (n-1)/n W_{n-2}` loses all digits on thin
/// intervals (the bracket is a difference of nearly equal values, ~1e-5
/// relative at n = 5 over 0.01 rad), so the seed is integrated instead by
/// Gauss-Legendre on pieces of at most 1/4 rad: 16 nodes integrate
/// `sin^n`, n <= 32, over such a piece to rounding (the error term
/// `(h/2)^32 n^32 / 32!` is below 1e-16 for h = 1/4).
fn sin_power_integral(n: usize, t0: f64, t1: f64) -> f64 {
    thread_local! {
        static RULE: crate::quadrature::GaussRule = crate::quadrature::GaussRule::new(16);
    }
    let pieces = ((t1 - t0).abs() / 0.25).ceil().max(1.0) as usize;
    let h = (t1 - t0) / pieces as f64;
    RULE.with(|r| {
        (0..pieces)
            .map(|k| {
                let a = t0 + h * k as f64;
                r.integrate(a, a + h, |t| t.sin().powi(n as i32))
            })
            .sum()
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::quadrature::GaussRule;

    #[test]
    fn low_order_closed_forms() {
        let (z, s) = (0.3f64, (1.0f64 - 0.09).sqrt());
        let mut p = vec![0.0; tri_len(4)];
        assoc_legendre(4, z, s, &mut p);
        let want = [
            1.0,
            z,
            s,
            0.5 * (3.0 * z * z - 1.0),
            3.0 * z * s,
            3.0 * s * s,
            0.5 * (5.0 * z * z * z - 3.0 * z),
        ];
        for (i, w) in want.iter().enumerate() {
            assert!((p[i] - w).abs() < 1e-15, "{i}: {} vs {w}", p[i]);
        }
        // P_3^3 = 15 s^3.
        assert!((p[9] - 15.0 * s * s * s).abs() < 1e-13);
    }

    /// The integral recurrence against a 40-point Gauss rule in theta (the
    /// integrand is a trigonometric polynomial of degree <= 17 over a short
    /// interval, so the rule is exact to rounding), on thin and wide
    /// intervals near the poles and the equator. Tolerance 1e-12 relative to
    /// the largest |J_l^m| of the band, whose scale spans (2l-1)!!.
    #[test]
    fn integrals_match_quadrature() {
        let bands = 17;
        let rule = GaussRule::new(40);
        let mut out = vec![0.0; tri_len(bands)];
        let mut scratch = vec![0.0; 2 * tri_len(bands)];
        let mut p = vec![0.0; tri_len(bands)];
        for (t0, t1) in [
            (0.0, 0.01),
            (0.3, 0.5),
            (1.5, 1.6),
            (3.1, std::f64::consts::PI),
            (0.0, 1.0),
        ] {
            polar_integrals(bands, t0, t1, &mut out, &mut scratch);
            for l in 0..bands {
                let mut scale = 0.0f64;
                let mut want = vec![0.0; l + 1];
                for (m, w) in want.iter_mut().enumerate() {
                    *w = rule.integrate(t0, t1, |t| {
                        assoc_legendre(bands, t.cos(), t.sin(), &mut p);
                        p[l * (l + 1) / 2 + m] * t.sin()
                    });
                    scale = scale.max(w.abs());
                }
                for (m, w) in want.iter().enumerate() {
                    let got = out[l * (l + 1) / 2 + m];
                    assert!(
                        (got - w).abs() <= 1e-12 * scale.max(1e-300),
                        "[{t0},{t1}] l={l} m={m}: {got} vs {w}"
                    );
                }
            }
        }
    }
}
