//! Exact per-texel integrals of the basis of any degree over latlong
//! texels, for the projection.
//!
//! A latlong texel is the rectangle `[t0, t1] x [a, b]` in (theta from +y,
//! phi from +z toward +x), see [`crate::layout::latlong`]. In the frame
//! `(x', y', z') = (z, x, y)` — a cyclic permutation of the axes, a proper
//! rotation — that rectangle is a polar-angle x azimuth rectangle about the
//! z' axis with the same `theta` and `phi`, so there the basis separates:
//! `integral Y'_lm dOmega = N_lm [integral P_l^|m|(cos t) sin t dt] [integral trig(|m| phi) dphi]`
//! with the polar integrals by recurrence ([`crate::sh::legendre`]) and the
//! azimuthal ones in closed form: `integral_a^b cos(m phi) = (sin mb - sin ma)/m`,
//! `integral_a^b sin(m phi) = (cos ma - cos mb)/m`, `integral 1 = b - a`.
//! The projection sums those per row, then turns the coefficients from the
//! primed frame back to sh9's frame with one rotation ([`crate::sh::rotate`]).

use super::basis::norm;
use super::legendre::{polar_integrals, tri_len};
use crate::frame::Mat3;
use std::f64::consts::PI;

/// Tables for one latlong size and band count.
#[derive(Clone, Debug)]
pub(crate) struct LatLongTables {
    pub bands: usize,
    /// Per column `x`, `2 bands - 1` azimuthal integrals: index 0 is
    /// `integral 1`, `2m - 1` is `integral cos(m phi)`, `2m` is
    /// `integral sin(m phi)`; row-major `[x][k]`.
    pub cols: Vec<f64>,
    /// Per row, `N_lm integral P_l^m(cos t) sin t dt` at triangular index.
    pub rows: Vec<f64>,
}

/// `d_probe = P^T d'`: the rotation taking coefficients of the primed frame
/// `(x', y', z') = (z, x, y)` back to sh9's frame. With `d' = P d`,
/// `L'_lm = integral L(d) Y_lm(P d) dd` are the coefficients of `L` turned by
/// `P`, so `L = rotate(L', P^T)`.
pub(crate) const PRIMED_TO_PROBE: Mat3 = [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]];

impl LatLongTables {
    pub fn new(w: usize, h: usize, bands: usize) -> Self {
        let k = 2 * bands - 1;
        let mut cols = vec![0.0; w * k];
        for x in 0..w {
            let a = 2.0 * PI * (x as f64 / w as f64 - 0.5);
            let b = 2.0 * PI * ((x as f64 + 1.0) / w as f64 - 0.5);
            let c = &mut cols[x * k..(x + 1) * k];
            c[0] = 2.0 * PI / w as f64;
            for m in 1..bands {
                let mf = m as f64;
                let (sa, ca) = (mf * a).sin_cos();
                let (sb, cb) = (mf * b).sin_cos();
                c[2 * m - 1] = (sb - sa) / mf;
                c[2 * m] = (ca - cb) / mf;
            }
        }
        let n = tri_len(bands);
        let mut rows = vec![0.0; h * n];
        let mut scratch = vec![0.0; 2 * n];
        let mut norms = vec![0.0; n];
        for l in 0..bands {
            for m in 0..=l {
                norms[l * (l + 1) / 2 + m] = norm(l, m);
            }
        }
        for y in 0..h {
            let t0 = PI * y as f64 / h as f64;
            let t1 = PI * (y as f64 + 1.0) / h as f64;
            let r = &mut rows[y * n..(y + 1) * n];
            polar_integrals(bands, t0, t1, r, &mut scratch);
            for (v, k) in r.iter_mut().zip(norms.iter()) {
                *v *= k;
            }
        }
        Self { bands, cols, rows }
    }

    /// The polar integrals of row y.
    pub fn row(&self, y: usize) -> &[f64] {
        let n = tri_len(self.bands);
        &self.rows[y * n..(y + 1) * n]
    }
}
