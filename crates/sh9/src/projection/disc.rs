//! The disc layouts' row kernel (RH2001 eq. 10 over one row), by mirror
//! pairs.
//!
//! Texels `x` and `n - 1 - x` of a row are mirror images in `X = 0`: the
//! same solid angle `w`, directions `(x, y, z)` and `(-x, y, z)` (see
//! [`DiscLayout::visit_pairs`]). Of the nine basis functions (RH2001 eq. 3)
//! six are even in x (`Y00, Y1-1, Y10, Y2-1, Y20, Y22`) and three odd
//! (`Y11, Y2-2, Y21`), so the pair adds
//! `Y_i(d) w (L_right + L_left)` to the even ones and
//! `Y_i(d) w (L_right - L_left)` to the odd ones: one basis evaluation and
//! 27 multiply-adds per pair instead of two and 54. The pairs of a row are
//! summed in one fixed order (from the centre outwards), so the result does
//! not depend on the thread count.

use super::Accumulator;
use crate::basis::{self, BasisConsts};
use crate::layout::DiscLayout;

/// The sums of row `y` of a disc layout (`row`: its `3 n` floats).
pub(super) fn disc_row(row: &[f32], disc: &DiscLayout, y: usize) -> Accumulator {
    let k: BasisConsts = basis::consts();
    let mut acc = Accumulator::new();
    let mut omega = 0.0;
    disc.visit_pairs(y, |xl, xr, d, w| {
        if xl == xr {
            let p = &row[3 * xr..3 * xr + 3];
            let d = [d[0] as f64, d[1] as f64, d[2] as f64];
            acc.add(d, w, [p[0] as f64, p[1] as f64, p[2] as f64]);
            return;
        }
        let (l, r) = (&row[3 * xl..3 * xl + 3], &row[3 * xr..3 * xr + 3]);
        let even: [f64; 3] = std::array::from_fn(|c| r[c] as f64 + l[c] as f64);
        let odd: [f64; 3] = std::array::from_fn(|c| r[c] as f64 - l[c] as f64);
        let [x, y, z] = [d[0] as f64, d[1] as f64, d[2] as f64];
        // basis::eval_with's forms, times the solid angle.
        let e = [
            (0, k.k00 * w),
            (1, k.k1 * y * w),
            (2, k.k1 * z * w),
            (5, k.k2m * y * z * w),
            (6, k.k20 * (3.0 * z * z - 1.0) * w),
            (8, k.k22 * (x * x - y * y) * w),
        ];
        let o = [
            (3, k.k1 * x * w),
            (4, k.k2m * x * y * w),
            (7, k.k2m * x * z * w),
        ];
        for (i, yw) in e {
            for c in 0..3 {
                acc.sums[i][c] += yw * even[c];
            }
        }
        for (i, yw) in o {
            for c in 0..3 {
                acc.sums[i][c] += yw * odd[c];
            }
        }
        omega += 2.0 * w;
        acc.count += 2;
    });
    acc.solid_angle += omega;
    acc
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::layout::{Layout, LayoutKind, RadialMap};

    /// The pair kernel against the plain per-texel sum of eq. 10 over the
    /// same row (`Accumulator::add` on every texel): the same terms in
    /// another grouping, so they agree to rounding; 1e-13 of the row's
    /// largest sum (measured: a few 1e-16). Odd and even sides, both maps,
    /// a non-symmetric image (left and right differ).
    #[test]
    fn pairs_equal_the_per_texel_sum() {
        for kind in [LayoutKind::Angular, LayoutKind::MirrorBall] {
            for n in [5, 16, 17, 64] {
                let map = match kind {
                    LayoutKind::Angular => RadialMap::Angular,
                    _ => RadialMap::MirrorBall,
                };
                let d = DiscLayout::new(map, n);
                let row: Vec<f32> = (0..3 * n)
                    .map(|i| 0.5 + ((i * 37 + 11) % 101) as f32 / 50.0)
                    .collect();
                for y in 0..d.height() {
                    let got = disc_row(&row, &d, y);
                    let mut want = Accumulator::new();
                    d.visit_row(y, |x, dir, w| {
                        let p = &row[3 * x..3 * x + 3];
                        let dir = [dir[0] as f64, dir[1] as f64, dir[2] as f64];
                        want.add(dir, w, [p[0] as f64, p[1] as f64, p[2] as f64]);
                    });
                    let big = want.sums.iter().flatten().fold(0f64, |m, v| m.max(v.abs()));
                    for (a, b) in got.sums.iter().flatten().zip(want.sums.iter().flatten()) {
                        assert!((a - b).abs() <= 1e-13 * big, "{kind:?} n {n} y {y}");
                    }
                    assert!((got.solid_angle - want.solid_angle).abs() < 1e-15);
                    assert_eq!(got.count, want.count);
                }
            }
        }
    }
}
