//! The small dense linear algebra the fit needs, in `f64`, with no
//! dependency: a streaming QR factorisation by Givens rotations (rows are
//! folded into an upper-triangular factor one at a time, so millions of
//! pixels need no N x 9 matrix in memory), back substitution, the inverse of
//! a triangular factor, and the singular value decomposition of a small
//! square matrix by one-sided Jacobi rotations.
//!
//! Why QR and not the normal equations: forming `X^T W X` squares the
//! condition number (Golub & Van Loan, *Matrix Computations*, 4th ed.,
//! section 5.3.7), and a hemisphere of normals already makes the fit
//! moderately ill-conditioned (docs/fit.md); the QR factor `R` carries the
//! conditioning of `X` itself. Jacobi SVD (Golub & Van Loan section 8.6.3;
//! Demmel & Veselic 1992) computes even the small singular values of `R` to
//! high relative accuracy.

/// The upper-triangular factor `R` of `Q R = [X | b]` for a matrix of `N`
/// columns (the unknowns, then right-hand sides), built one row at a time.
#[derive(Clone, Debug)]
pub struct StreamingQr<const N: usize> {
    /// The factor so far, row-major; entries below the diagonal stay zero.
    pub r: [[f64; N]; N],
}

impl<const N: usize> Default for StreamingQr<N> {
    fn default() -> Self {
        Self { r: [[0.0; N]; N] }
    }
}

impl<const N: usize> StreamingQr<N> {
    /// Folds one row into `R` with at most `N` Givens rotations, each
    /// zeroing one entry of the row against the diagonal of `R`.
    pub fn add_row(&mut self, mut row: [f64; N]) {
        for k in 0..N {
            let b = row[k];
            if b == 0.0 {
                continue;
            }
            let a = self.r[k][k];
            let h = a.hypot(b);
            let (c, s) = (a / h, b / h);
            self.r[k][k] = h;
            row[k] = 0.0;
            for j in k + 1..N {
                let t = self.r[k][j];
                self.r[k][j] = c * t + s * row[j];
                row[j] = c * row[j] - s * t;
            }
        }
    }

    /// Merges another factor (of different rows of the same columns): its
    /// rows are rows whose Gram matrix equals that of the rows it folded.
    pub fn merge(&mut self, other: &Self) {
        for row in other.r.iter() {
            self.add_row(*row);
        }
    }
}

/// Solves `R x = y` for upper-triangular `R` (the leading `M x M` block of
/// `r`); `None` when a diagonal entry is zero.
pub fn back_substitute<const M: usize>(r: &[[f64; M]; M], y: &[f64; M]) -> Option<[f64; M]> {
    let mut x = [0.0; M];
    for i in (0..M).rev() {
        let mut s = y[i];
        for j in i + 1..M {
            s -= r[i][j] * x[j];
        }
        if r[i][i] == 0.0 {
            return None;
        }
        x[i] = s / r[i][i];
    }
    Some(x)
}

/// The inverse of an upper-triangular matrix, column by column.
pub fn invert_upper<const M: usize>(r: &[[f64; M]; M]) -> Option<[[f64; M]; M]> {
    let mut inv = [[0.0; M]; M];
    for c in 0..M {
        let mut e = [0.0; M];
        e[c] = 1.0;
        let col = back_substitute(r, &e)?;
        for i in 0..M {
            inv[i][c] = col[i];
        }
    }
    Some(inv)
}

/// `A B` for square matrices.
pub fn mul<const M: usize>(a: &[[f64; M]; M], b: &[[f64; M]; M]) -> [[f64; M]; M] {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..M).map(|k| a[i][k] * b[k][j]).sum()))
}

/// The transpose.
pub fn transpose<const M: usize>(a: &[[f64; M]; M]) -> [[f64; M]; M] {
    std::array::from_fn(|i| std::array::from_fn(|j| a[j][i]))
}

/// Singular values (descending) and right singular vectors (`v[k]` is the
/// k-th vector, unit length) of a square matrix `a`: `a v_k = s_k u_k`.
///
/// One-sided Jacobi (Hestenes): rotate pairs of columns of `a` until all
/// are mutually orthogonal; the column norms are then the singular values
/// and the accumulated rotations the right singular vectors. Converges
/// quadratically; sweeps stop when every pair is orthogonal to 1e-15
/// relative, or after 60 sweeps (never reached for 9 x 9 in practice).
pub fn svd_jacobi<const M: usize>(a: &[[f64; M]; M]) -> ([f64; M], [[f64; M]; M]) {
    // Work on columns: cols[j][i] = a[i][j].
    let mut cols = transpose(a);
    let mut v = [[0.0; M]; M]; // v[j] = column j of V
    for (j, vj) in v.iter_mut().enumerate() {
        vj[j] = 1.0;
    }
    let dot = |x: &[f64; M], y: &[f64; M]| -> f64 { x.iter().zip(y).map(|(p, q)| p * q).sum() };
    for _sweep in 0..60 {
        let mut rotated = false;
        for p in 0..M {
            for q in p + 1..M {
                let alpha = dot(&cols[p], &cols[p]);
                let beta = dot(&cols[q], &cols[q]);
                let gamma = dot(&cols[p], &cols[q]);
                if gamma == 0.0 || gamma.abs() <= 1e-15 * (alpha * beta).sqrt() {
                    continue;
                }
                rotated = true;
                // The rotation that diagonalises [[alpha, gamma], [gamma, beta]].
                let zeta = (beta - alpha) / (2.0 * gamma);
                let t = zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt());
                let t = if zeta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (1.0 + t * t).sqrt();
                let s = c * t;
                for i in 0..M {
                    let (x, y) = (cols[p][i], cols[q][i]);
                    cols[p][i] = c * x - s * y;
                    cols[q][i] = s * x + c * y;
                    let (x, y) = (v[p][i], v[q][i]);
                    v[p][i] = c * x - s * y;
                    v[q][i] = s * x + c * y;
                }
            }
        }
        if !rotated {
            break;
        }
    }
    let mut order: [usize; M] = std::array::from_fn(|i| i);
    let norms: [f64; M] = std::array::from_fn(|j| dot(&cols[j], &cols[j]).sqrt());
    order.sort_by(|&i, &j| norms[j].total_cmp(&norms[i]));
    let s = std::array::from_fn(|k| norms[order[k]]);
    let vs = std::array::from_fn(|k| {
        let mut vk = v[order[k]];
        // Sign convention: the largest component positive, so the
        // printed vectors do not flip between runs or platforms.
        let big = vk
            .iter()
            .copied()
            .fold(0.0f64, |m, x| if x.abs() > m.abs() { x } else { m });
        if big < 0.0 {
            vk.iter_mut().for_each(|x| *x = -*x);
        }
        vk
    });
    (s, vs)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn qr_solves_a_small_least_squares_problem() {
        // Fit y = 1 + 2 t exactly through four points, plus a column of y:
        // the solution must be (1, 2) and the residual zero.
        let mut qr = StreamingQr::<3>::default();
        for t in [0.0, 1.0, 2.0, 3.0] {
            qr.add_row([1.0, t, 1.0 + 2.0 * t]);
        }
        let r = [[qr.r[0][0], qr.r[0][1]], [0.0, qr.r[1][1]]];
        let x = back_substitute(&r, &[qr.r[0][2], qr.r[1][2]]).unwrap();
        // Rounding of a few Givens rotations on numbers of order 10.
        assert!(
            (x[0] - 1.0).abs() < 1e-13 && (x[1] - 2.0).abs() < 1e-13,
            "{x:?}"
        );
        assert!(qr.r[2][2].abs() < 1e-13);
    }

    #[test]
    fn qr_residual_is_the_least_squares_residual() {
        // y = (0, 1, 0, 1) against a constant: mean 1/2, residual norm 1.
        let mut qr = StreamingQr::<2>::default();
        for y in [0.0, 1.0, 0.0, 1.0] {
            qr.add_row([1.0, y]);
        }
        assert!((qr.r[0][1] / qr.r[0][0] - 0.5).abs() < 1e-15);
        assert!((qr.r[1][1].abs() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn jacobi_svd_of_a_known_matrix() {
        // [[3, 0], [4, 5]] has singular values sqrt(45) and sqrt(5)
        // (A^T A = [[25, 20], [20, 25]], eigenvalues 45 and 5).
        let (s, v) = svd_jacobi(&[[3.0, 0.0], [4.0, 5.0]]);
        assert!((s[0] - 45f64.sqrt()).abs() < 1e-14 && (s[1] - 5f64.sqrt()).abs() < 1e-14);
        // The first right singular vector is (1, 1)/sqrt 2.
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert!(
            (v[0][0] - h).abs() < 1e-14 && (v[0][1] - h).abs() < 1e-14,
            "{v:?}"
        );
    }

    #[test]
    fn inverse_of_upper_triangular() {
        let r = [[2.0, 1.0], [0.0, 4.0]];
        let inv = invert_upper(&r).unwrap();
        let id = mul(&r, &inv);
        assert_eq!(id, [[1.0, 0.0], [0.0, 1.0]]);
        assert!(invert_upper(&[[1.0, 0.0], [0.0, 0.0]]).is_none());
    }
}
