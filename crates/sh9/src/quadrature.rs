//! Quadrature: Gauss-Legendre nodes and weights on [-1, 1], computed by
//! Newton iteration on the Legendre recurrence (Press et al., Numerical
//! Recipes 3rd ed. 4.6.1, `gauleg`; the method, not the code), and the
//! Fibonacci sphere, sh9's one set of nearly uniform sample directions.

use std::f64::consts::PI;

/// `n` nodes and weights of Gauss-Legendre quadrature on [-1, 1]; exact for
/// polynomials of degree <= 2n - 1.
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    let m = n.div_ceil(2);
    for i in 0..m {
        // Initial guess: Chebyshev-like approximation of the i-th root.
        let mut z = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut pp = 0.0;
        for _ in 0..100 {
            let (mut p1, mut p2) = (1.0, 0.0);
            for j in 0..n {
                let p3 = p2;
                p2 = p1;
                p1 = ((2.0 * j as f64 + 1.0) * z * p2 - j as f64 * p3) / (j as f64 + 1.0);
            }
            pp = n as f64 * (z * p1 - p2) / (z * z - 1.0);
            let z1 = z;
            z = z1 - p1 / pp;
            if (z - z1).abs() < 1e-15 {
                break;
            }
        }
        x[i] = -z;
        x[n - 1 - i] = z;
        w[i] = 2.0 / ((1.0 - z * z) * pp * pp);
        w[n - 1 - i] = w[i];
    }
    (x, w)
}

/// A fixed Gauss-Legendre rule mapped onto intervals.
#[derive(Clone, Debug)]
pub struct GaussRule {
    x: Vec<f64>,
    w: Vec<f64>,
}

impl GaussRule {
    /// The `n`-point Gauss-Legendre rule on [-1, 1] (exact for polynomials
    /// of degree `2n - 1`).
    pub fn new(n: usize) -> Self {
        let (x, w) = gauss_legendre(n);
        Self { x, w }
    }

    /// Integral of `f` over [a, b].
    #[inline]
    pub fn integrate(&self, a: f64, b: f64, mut f: impl FnMut(f64) -> f64) -> f64 {
        let h = 0.5 * (b - a);
        let c = 0.5 * (b + a);
        let mut s = 0.0;
        for (xi, wi) in self.x.iter().zip(self.w.iter()) {
            s += wi * f(c + h * xi);
        }
        s * h
    }
}

/// `n` nearly uniform unit vectors, the Fibonacci sphere (González 2010,
/// "Measurement of areas on a sphere using Fibonacci and latitude-longitude
/// lattices"): point k at height `z = 1 - 2 (k + 1/2) / n`, equal-area
/// bands, and azimuth `k * pi (3 - sqrt 5)`, the golden angle. Each point
/// stands for `4 pi / n` sr. Used wherever sh9 samples the sphere (sampled
/// minima, window changes, exposure of figures, tests).
pub fn fibonacci_sphere(n: usize) -> Vec<[f64; 3]> {
    (0..n)
        .map(|k| {
            let z = 1.0 - 2.0 * (k as f64 + 0.5) / n as f64;
            let r = (1.0 - z * z).sqrt();
            // (k pi)(3 - sqrt 5), in this order: the same bits as the
            // copies this function replaced, so sampled results are unchanged.
            let phi = k as f64 * PI * (3.0 - 5f64.sqrt());
            [r * phi.cos(), r * phi.sin(), z]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_for_polynomials() {
        let r = GaussRule::new(5);
        // degree 9 polynomial: exact; integral of x^8 over [0,2] = 2^9/9.
        let v = r.integrate(0.0, 2.0, |x| x.powi(8));
        assert!((v - 512.0 / 9.0).abs() < 1e-11);
        let (_, w) = gauss_legendre(7);
        assert!((w.iter().sum::<f64>() - 2.0).abs() < 1e-14);
    }

    #[test]
    fn fibonacci_sphere_is_unit_and_balanced() {
        let d = fibonacci_sphere(1000);
        assert_eq!(d.len(), 1000);
        let mut sum = [0.0f64; 3];
        for v in &d {
            // Unit length to rounding.
            assert!((v.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-14);
            (0..3).for_each(|i| sum[i] += v[i]);
        }
        // The heights are symmetric about 0 (exactly, up to rounding); the
        // x, y sums of a golden-angle spiral stay small (< 1% of n here).
        assert!(sum[2].abs() < 1e-9, "{sum:?}");
        assert!(sum[0].abs() < 10.0 && sum[1].abs() < 10.0, "{sum:?}");
    }
}
