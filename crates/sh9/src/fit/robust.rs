//! Huber reweighting for the robust fit (iteratively reweighted least
//! squares; Holland & Welsch, "Robust regression using iteratively
//! reweighted least-squares", Comm. Statist. 1977).
//!
//! Each iteration: residuals `r_i` of the current fit; their robust scale
//! `s = 1.4826 * median |r_i|` (the median absolute deviation about zero,
//! scaled so that `s` estimates the standard deviation of Gaussian noise:
//! `1 / Phi^-1(3/4) = 1.4826`); weight `u_i = min(1, k s / |r_i|)`, the
//! Huber weight `psi(r) / r`.

/// `1 / Phi^-1(0.75)`: the MAD of a standard normal variable is
/// `Phi^-1(0.75) = 0.674490`.
pub const MAD_TO_SIGMA: f64 = 1.482_602_218_505_602;

/// The robust scale of residuals (0 when at least half are zero).
pub fn mad_scale(residuals: &[f64]) -> f64 {
    if residuals.is_empty() {
        return 0.0;
    }
    let mut a: Vec<f64> = residuals.iter().map(|r| r.abs()).collect();
    let mid = a.len() / 2;
    let (_, m, _) = a.select_nth_unstable_by(mid, f64::total_cmp);
    MAD_TO_SIGMA * *m
}

/// Huber weights `min(1, c / |r|)` for the threshold `c = k s`.
pub fn huber_weights(residuals: &[f64], c: f64, out: &mut [f64]) -> usize {
    let mut down = 0;
    for (u, r) in out.iter_mut().zip(residuals) {
        let a = r.abs();
        *u = if a <= c {
            1.0
        } else {
            down += 1;
            c / a
        };
    }
    down
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mad_of_known_values() {
        // |r| = 1, 2, 3, 4, 100: the median is 3 whatever the outlier.
        let s = mad_scale(&[1.0, -2.0, 3.0, -4.0, 100.0]);
        assert!((s - 3.0 * MAD_TO_SIGMA).abs() < 1e-15);
        assert_eq!(mad_scale(&[]), 0.0);
    }

    #[test]
    fn mad_constant_matches_the_normal_quantile() {
        // Phi(0.674489750196) = 0.75 (tables of the normal distribution);
        // its reciprocal is the constant to 1e-12.
        assert!((MAD_TO_SIGMA - 1.0 / 0.674_489_750_196_081_7).abs() < 1e-12);
    }

    #[test]
    fn huber_weights_bound_the_influence() {
        let mut u = [0.0; 3];
        let down = huber_weights(&[0.5, -2.0, 4.0], 1.0, &mut u);
        assert_eq!(u, [1.0, 0.5, 0.25]);
        assert_eq!(down, 2);
    }
}
