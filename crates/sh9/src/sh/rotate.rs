//! Rotation of coefficients of any order by the recurrences of Ivanic &
//! Ruedenberg, "Rotation Matrices for Real Spherical Harmonics. Direct
//! Determination by Recursion", J. Phys. Chem. 100 (1996) 6342, with the
//! corrections of J. Phys. Chem. A 102 (1998) 9099 (Tables 1 and 2).
//!
//! Same meaning as [`crate::rotation::rotate`]: the coefficients of
//! `L'(d) = L(R^T d)`, band by band `c'_l = R^l c_l`. Band 1 is the 3x3
//! rotation itself in the basis order `(y, z, x)` (`Y1-1, Y10, Y11` are
//! positive multiples of y, z, x: no Condon-Shortley phase, which is the
//! real basis the recurrences are written for); band `l` follows from band
//! `l - 1` and band 1:
//!
//! `R^l_{mn} = u_{mn} U_{mn} + v_{mn} V_{mn} + w_{mn} W_{mn}` with
//! `u = sqrt((l+m)(l-m)/D)`, `v = (1 + d_m0)^(1/2) (l+|m|-1)^(1/2) (l+|m|)^(1/2) (1 - 2 d_m0) / (2 sqrt D)`,
//! `w = -(l-|m|-1)^(1/2) (l-|m|)^(1/2) (1 - d_m0) / (2 sqrt D)`,
//! `D = (l+n)(l-n)` for `|n| < l`, `(2l)(2l-1)` for `|n| = l`,
//! and `U, V, W` the combinations of the function `P` below (paper Table 2).
//!
//! A reflection (`det R = -1`) is `-1` times a rotation, and the inversion
//! `d -> -d` multiplies band l by `(-1)^l`, so any orthogonal `R` is taken.
//! Tested against the closed form of [`crate::rotation`] for l <= 2 and
//! against rotating a map and projecting it.

use super::ShN;
use crate::frame::Mat3;

/// Band-l rotation matrices `R^l` (each `(2l+1)^2`, row-major, rows and
/// columns indexed by `m + l`) for `l < bands`, for an orthogonal `r`.
pub fn band_matrices(r: &Mat3, bands: usize) -> Vec<Vec<f64>> {
    let det = crate::rotation::det(r);
    let s = if det < 0.0 { -1.0 } else { 1.0 };
    // Band 1 in (y, z, x) order: R1[m][n] = r[axis(m)][axis(n)].
    let axis = [1usize, 2, 0];
    let mut r1 = vec![0.0; 9];
    for (i, &a) in axis.iter().enumerate() {
        for (j, &b) in axis.iter().enumerate() {
            r1[3 * i + j] = s * r[a][b];
        }
    }
    let mut out = vec![vec![1.0]];
    if bands > 1 {
        out.push(r1.clone());
    }
    for l in 2..bands {
        let next = next_band(&r1, &out[l - 1], l);
        out.push(next);
    }
    if s < 0.0 {
        for (l, m) in out.iter_mut().enumerate() {
            if l % 2 == 1 {
                m.iter_mut().for_each(|v| *v = -*v);
            }
        }
    }
    out
}

/// `R^l` from `R^1` and `R^{l-1}`.
fn next_band(r1: &[f64], prev: &[f64], l: usize) -> Vec<f64> {
    let li = l as i64;
    let n = 2 * l + 1;
    let mut out = vec![0.0; n * n];
    let g1 = |i: i64, j: i64| r1[((i + 1) * 3 + (j + 1)) as usize];
    let pw = 2 * li - 1; // width of the previous band
    let gp = |a: i64, b: i64| prev[((a + li - 1) * pw + (b + li - 1)) as usize];
    // The paper's P(i, l, a, b).
    let p = |i: i64, a: i64, b: i64| -> f64 {
        if b == li {
            g1(i, 1) * gp(a, li - 1) - g1(i, -1) * gp(a, -li + 1)
        } else if b == -li {
            g1(i, 1) * gp(a, -li + 1) + g1(i, -1) * gp(a, li - 1)
        } else {
            g1(i, 0) * gp(a, b)
        }
    };
    for m in -li..=li {
        for nn in -li..=li {
            let d0 = if m == 0 { 1.0 } else { 0.0 };
            let am = m.abs();
            let den = if nn.abs() < li {
                ((li + nn) * (li - nn)) as f64
            } else {
                (2 * li * (2 * li - 1)) as f64
            };
            let u = (((li + m) * (li - m)) as f64 / den).sqrt();
            let v = 0.5
                * ((1.0 + d0) * ((li + am - 1) * (li + am)) as f64 / den).sqrt()
                * (1.0 - 2.0 * d0);
            let w = -0.5 * (((li - am - 1) * (li - am)) as f64 / den).max(0.0).sqrt() * (1.0 - d0);
            let mut val = 0.0;
            if u != 0.0 {
                val += u * p(0, m, nn);
            }
            if v != 0.0 {
                val += v * vterm(&p, m, nn);
            }
            if w != 0.0 {
                val += w * wterm(&p, m, nn);
            }
            out[((m + li) as usize) * n + (nn + li) as usize] = val;
        }
    }
    out
}

/// The paper's `V_{mn}` (Table 2, corrected).
fn vterm(p: &impl Fn(i64, i64, i64) -> f64, m: i64, n: i64) -> f64 {
    if m == 0 {
        p(1, 1, n) + p(-1, -1, n)
    } else if m > 0 {
        let d: f64 = if m == 1 { 1.0 } else { 0.0 };
        p(1, m - 1, n) * (1.0 + d).sqrt() - p(-1, -m + 1, n) * (1.0 - d)
    } else {
        let d: f64 = if m == -1 { 1.0 } else { 0.0 };
        p(1, m + 1, n) * (1.0 - d) + p(-1, -m - 1, n) * (1.0 + d).sqrt()
    }
}

/// The paper's `W_{mn}` (Table 2, corrected; unused for m = 0, where w = 0).
fn wterm(p: &impl Fn(i64, i64, i64) -> f64, m: i64, n: i64) -> f64 {
    if m > 0 {
        p(1, m + 1, n) + p(-1, -m - 1, n)
    } else {
        p(1, m - 1, n) - p(-1, -m + 1, n)
    }
}

/// Coefficients of `L'(d) = L(R^T d)` for an orthogonal `r`.
pub fn rotate(c: &ShN, r: &Mat3) -> ShN {
    let mats = band_matrices(r, c.bands());
    let mut out = c.clone();
    for (l, m) in mats.iter().enumerate() {
        let n = 2 * l + 1;
        let base = l * l;
        for i in 0..n {
            let mut acc = [0.0; 3];
            for j in 0..n {
                let w = m[i * n + j];
                for ch in 0..3 {
                    acc[ch] += w * c.c[base + j][ch];
                }
            }
            out.c[base + i] = acc;
        }
    }
    out
}

/// The same lighting in another frame ([`crate::frame::convert`] for any
/// number of bands): l <= 2 through the nine-coefficient conversion (so the
/// first nine are its bits), higher bands by [`rotate`] with the frame's
/// (possibly improper) matrix.
pub fn convert_frame(c: &ShN, from: crate::Frame, to: crate::Frame) -> ShN {
    if from == to {
        return c.clone();
    }
    let m = crate::frame::mat3_mul(
        &to.from_probe(),
        &crate::frame::transpose(&from.from_probe()),
    );
    let mut out = rotate(c, &m);
    let nine = crate::frame::convert(&c.nine(), from, to);
    for (o, v) in out.c.iter_mut().zip(nine.c.iter()) {
        *o = *v;
    }
    out
}
