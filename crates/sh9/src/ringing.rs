//! The exact minimum of the irradiance E(n) over the unit sphere, per
//! channel: how far the nine-coefficient approximation rings below zero on
//! the side facing away from a bright sun.
//!
//! ## The problem
//! With the 4x4 form of RH2001 eq. 11-12, `E(n) = n^T A n + 2 b . n + c` for
//! unit `n`, where `A` is the upper-left 3x3 block of `M`, `b` its last
//! column (first three rows) and `c = M[3][3]`. Minimising a quadratic over
//! the sphere `|n| = 1` is the equality-constrained trust-region subproblem
//! (Moré & Sorensen 1983; Gander, Golub & von Matt 1989). Its global
//! minimiser satisfies, for a multiplier `lambda`,
//! `(A - lambda I) n = -b`, `|n| = 1`, `A - lambda I` positive semidefinite,
//! i.e. `lambda <= alpha_1`, the smallest eigenvalue of `A`.
//!
//! ## Solution on the eigenbasis
//! With `A = V diag(alpha) V^T` (Jacobi eigenvalue iteration, exact to
//! rounding for a 3x3) and `beta = V^T b`, `n_i = -beta_i / (alpha_i - lambda)`
//! and lambda is the root below `alpha_1` of the secular equation
//! `phi(lambda) = sum_i beta_i^2 / (alpha_i - lambda)^2 = 1`. `phi` increases
//! monotonically on `(-inf, alpha_1)`; the root lies in
//! `[alpha_1 - |b|, alpha_1 - |beta_1|]` (from `beta_1^2 <= (alpha_1 -
//! lambda)^2 phi <= |b|^2`), and is found by bisection to full precision.
//!
//! Hard case: `beta` has no component in the bottom eigenspace of `A` and
//! `phi(alpha_1) <= 1`. Then `lambda = alpha_1`, the part of `n` outside the
//! bottom eigenspace is `w = -sum_{alpha_i > alpha_1} beta_i v_i /
//! (alpha_i - alpha_1)` and the rest, `sqrt(1 - |w|^2)`, points along any
//! bottom eigenvector (the minimum is then attained on a whole circle, as for
//! a single point light).

use crate::coeffs::ShCoeffs;
use crate::frame::Mat3;
use crate::irradiance::{eval_matrix, matrices, Mat4};

/// The minimum of one channel's E(n) over the unit sphere.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Minimum {
    /// min E(n), in the unit of the irradiance (input radiance x sr).
    pub value: f64,
    /// A unit direction where it is attained (in the coefficients' frame).
    pub dir: [f64; 3],
}

/// Eigen-decomposition of a symmetric 3x3 matrix by cyclic Jacobi rotations:
/// returns eigenvalues ascending and the matching unit eigenvectors as the
/// columns of `V` (`A = V diag V^T`).
pub fn sym_eigen(a: &Mat3) -> ([f64; 3], Mat3) {
    let mut m = *a;
    let mut v: Mat3 = crate::frame::IDENTITY;
    for _sweep in 0..64 {
        let off = m[0][1].abs() + m[0][2].abs() + m[1][2].abs();
        let scale = m[0][0].abs() + m[1][1].abs() + m[2][2].abs() + off;
        if off <= f64::EPSILON * 1e-3 * scale || off == 0.0 {
            break;
        }
        for (p, q) in [(0usize, 1usize), (0, 2), (1, 2)] {
            if m[p][q] == 0.0 {
                continue;
            }
            // Rotation angle that zeroes m[p][q] (Golub & Van Loan, 8.5.2).
            let theta = (m[q][q] - m[p][p]) / (2.0 * m[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            for k in 0..3 {
                let mkp = m[k][p];
                let mkq = m[k][q];
                m[k][p] = c * mkp - s * mkq;
                m[k][q] = s * mkp + c * mkq;
            }
            for k in 0..3 {
                let mpk = m[p][k];
                let mqk = m[q][k];
                m[p][k] = c * mpk - s * mqk;
                m[q][k] = s * mpk + c * mqk;
            }
            for k in 0..3 {
                let vkp = v[k][p];
                let vkq = v[k][q];
                v[k][p] = c * vkp - s * vkq;
                v[k][q] = s * vkp + c * vkq;
            }
        }
    }
    let mut idx = [0usize, 1, 2];
    idx.sort_by(|&i, &j| m[i][i].total_cmp(&m[j][j]));
    let vals = idx.map(|i| m[i][i]);
    let vecs: Mat3 = std::array::from_fn(|r| std::array::from_fn(|c| v[r][idx[c]]));
    (vals, vecs)
}

/// Exact minimum of `n^T M n` (n = (x, y, z, 1), |(x, y, z)| = 1) for a
/// symmetric 4x4 `M` (see the module docs).
pub fn min_of_matrix(m: &Mat4) -> Minimum {
    let a: Mat3 = std::array::from_fn(|i| std::array::from_fn(|j| 0.5 * (m[i][j] + m[j][i])));
    let b = [
        0.5 * (m[0][3] + m[3][0]),
        0.5 * (m[1][3] + m[3][1]),
        0.5 * (m[2][3] + m[3][2]),
    ];
    let (alpha, v) = sym_eigen(&a);
    let beta: [f64; 3] = std::array::from_fn(|i| (0..3).map(|k| v[k][i] * b[k]).sum());
    let bnorm = b.iter().map(|x| x * x).sum::<f64>().sqrt();
    let scale = alpha[0]
        .abs()
        .max(alpha[2].abs())
        .max(bnorm)
        .max(f64::MIN_POSITIVE);
    // Eigenvalues within rounding of alpha_1 form the bottom eigenspace.
    let tol = 64.0 * f64::EPSILON * scale;
    let bottom: [bool; 3] = std::array::from_fn(|i| alpha[i] - alpha[0] <= tol);
    let beta_bottom = (0..3)
        .filter(|&i| bottom[i])
        .map(|i| beta[i] * beta[i])
        .sum::<f64>()
        .sqrt();

    let to_world =
        |y: [f64; 3]| -> [f64; 3] { std::array::from_fn(|r| (0..3).map(|c| v[r][c] * y[c]).sum()) };
    let finish = |y: [f64; 3]| {
        let dir = normalize(to_world(y));
        Minimum {
            value: eval_matrix(m, dir),
            dir,
        }
    };

    // Hard case candidate: lambda = alpha_1.
    if beta_bottom <= tol {
        let mut w = [0.0; 3];
        for i in 0..3 {
            if !bottom[i] {
                w[i] = -beta[i] / (alpha[i] - alpha[0]);
            }
        }
        let w2: f64 = w.iter().map(|x| x * x).sum();
        if w2 <= 1.0 {
            let tau = (1.0 - w2).sqrt();
            // Any unit vector of the bottom eigenspace: the first one.
            let j = (0..3).find(|&i| bottom[i]).unwrap_or(0);
            w[j] += tau;
            return finish(w);
        }
    }
    // Easy case: the secular root lambda < alpha_1 by bisection.
    let phi = |lam: f64| -> f64 {
        (0..3)
            .map(|i| beta[i] * beta[i] / ((alpha[i] - lam) * (alpha[i] - lam)))
            .sum()
    };
    let mut lo = alpha[0] - bnorm - tol; // phi(lo) <= 1
    let mut hi = alpha[0] - beta_bottom.min(bnorm); // phi(hi) >= 1 (or hi = alpha_1)
    if hi <= lo {
        hi = alpha[0];
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if phi(mid) < 1.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let lam = 0.5 * (lo + hi);
    let y: [f64; 3] = std::array::from_fn(|i| {
        let d = alpha[i] - lam;
        if d > 0.0 {
            -beta[i] / d
        } else {
            0.0
        }
    });
    finish(y)
}

fn normalize(d: [f64; 3]) -> [f64; 3] {
    let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    if n > 0.0 && n.is_finite() {
        d.map(|x| x / n)
    } else {
        [0.0, 0.0, 1.0]
    }
}

/// The exact minimum of E(n) over the sphere for each channel (R, G, B).
pub fn min_irradiance(c: &ShCoeffs) -> [Minimum; 3] {
    let ms = matrices(c);
    std::array::from_fn(|ch| min_of_matrix(&ms[ch]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::basis;
    use crate::irradiance::irradiance;
    use std::f64::consts::PI;

    /// A point light of power `p` in direction `s`: `L_lm = p Y_lm(s)`.
    fn point_light(s: [f64; 3], p: f64) -> ShCoeffs {
        let y = basis::eval(s);
        ShCoeffs::from_array(std::array::from_fn(|i| [p * y[i]; 3]))
    }

    #[test]
    fn point_light_minimum_is_minus_19_over_480() {
        // E(n) for a point light of power P at s depends on t = s.n only:
        // E = P sum_l A_l (2l+1)/(4 pi) P_l(t) = P/4 (1 + 2t + 5/8 (3t^2 - 1))
        // = P/4 (15/8 t^2 + 2 t + 3/8). dE/dt = 0 at t = -8/15, where
        // E = P/4 (8/15 - 16/15 + 3/8) = -19 P / 480. The minimum is a whole
        // circle (the hard case of the trust-region problem).
        for s in [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [0.48, -0.6, 0.64]] {
            let m = min_irradiance(&point_light(s, 2.0));
            for mm in m {
                assert!(
                    (mm.value - (-19.0 * 2.0 / 480.0)).abs() < 1e-13,
                    "{}",
                    mm.value
                );
                let t = s[0] * mm.dir[0] + s[1] * mm.dir[1] + s[2] * mm.dir[2];
                assert!((t - (-8.0 / 15.0)).abs() < 1e-9, "t = {t}");
            }
        }
    }

    #[test]
    fn linear_lobe_minimum_is_antipodal() {
        // L00 = a, band 1 along +x only: E = pi K00 a + (2 pi/3) K1 L11 x,
        // minimum at -x with value pi K00 a - (2pi/3) K1 L11 (quadratic part 0).
        let mut c = ShCoeffs::zero();
        c.c[0] = [1.0; 3];
        c.c[3] = [0.9; 3];
        let k = basis::consts();
        let want = PI * k.k00 - 2.0 * PI / 3.0 * k.k1 * 0.9;
        for mm in min_irradiance(&c) {
            assert!((mm.value - want).abs() < 1e-14);
            assert!((mm.dir[0] + 1.0).abs() < 1e-9, "{:?}", mm.dir);
        }
    }

    #[test]
    fn constant_and_pure_quadratic() {
        // Constant: b = 0, A = 0: min = c anywhere.
        let mut c = ShCoeffs::zero();
        c.c[0] = [(4.0 * PI).sqrt(); 3];
        assert!((min_irradiance(&c)[0].value - PI).abs() < 1e-14);
        // L20 only: E = c3 L20 z^2 - c5 L20 = (pi/4) K20 L20 (3 z^2 - 1):
        // for L20 > 0 the minimum is on the equator, value -(pi/4) K20 L20.
        let mut q = ShCoeffs::zero();
        q.c[6] = [1.0; 3];
        let m = min_irradiance(&q)[0];
        let want = -(PI / 4.0) * basis::consts().k20;
        assert!((m.value - want).abs() < 1e-14);
        assert!(m.dir[2].abs() < 1e-9);
    }

    #[test]
    fn exact_minimum_agrees_with_dense_sampling() {
        // Independent check: no sampled direction is below the exact minimum
        // (up to rounding), and the best of 200k samples is above it by at
        // most the curvature times the squared sample spacing (spacing ~
        // sqrt(4 pi / 200k) = 0.008 rad; |E''| <= a few units of |M| here:
        // 1e-3 is generous and still far below the spread of values).
        let mut seeds = Vec::new();
        for k in 0..40 {
            let mut c = ShCoeffs::zero();
            for i in 0..9 {
                for ch in 0..3 {
                    c.c[i][ch] = ((k * 27 + i * 3 + ch) as f64 * 1.618).sin()
                        * if i == 0 { 0.5 } else { 1.0 };
                }
            }
            seeds.push(c);
        }
        let dirs = crate::quadrature::fibonacci_sphere(200_000);
        for c in &seeds {
            let exact = min_irradiance(c);
            let mut best = [f64::INFINITY; 3];
            for d in &dirs {
                let e = irradiance(c, *d);
                for ch in 0..3 {
                    best[ch] = best[ch].min(e[ch]);
                }
            }
            for ch in 0..3 {
                assert!(
                    best[ch] >= exact[ch].value - 1e-12,
                    "sample {} below exact {}",
                    best[ch],
                    exact[ch].value
                );
                assert!(
                    best[ch] - exact[ch].value < 1e-3,
                    "exact {} vs sampled {}",
                    exact[ch].value,
                    best[ch]
                );
                let at = irradiance(c, exact[ch].dir)[ch];
                assert!((at - exact[ch].value).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn eigen_decomposition_reconstructs() {
        let a: Mat3 = [[2.0, -1.0, 0.5], [-1.0, 0.3, 0.7], [0.5, 0.7, -1.2]];
        let (vals, v) = sym_eigen(&a);
        assert!(vals[0] <= vals[1] && vals[1] <= vals[2]);
        for i in 0..3 {
            for j in 0..3 {
                let r: f64 = (0..3).map(|k| v[i][k] * vals[k] * v[j][k]).sum();
                assert!((r - a[i][j]).abs() < 1e-14);
            }
        }
    }
}
