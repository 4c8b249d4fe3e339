//! The f32-lane kernel of the disc layouts (angular, mirror ball): RH2001
//! eq. 10 over one row by mirror pairs (as [`super::disc`]), the pairs
//! summed in f32 lanes inside fixed blocks merged in f64 in a fixed order.
//!
//! ## Structure (the same on every CPU and thread count)
//! Texels `x` and `n - 1 - x` of a row are mirror images in `X = 0` (the
//! same solid angle `w`, directions `(x, y, z)` and `(-x, y, z)`), so with
//! `E = L_right + L_left` and `O = L_right - L_left` a pair adds
//! `w P_i(d) E` to the coefficients even in x and `w P_i(d) O` to the odd
//! ones, where `P_i` is the polynomial part of basis function `i` (RH2001
//! eq. 3 without its constant): `1, y, z, x, x y, y z, z^2, x z, x^2 - y^2`.
//! The pairs of a row (from the centre outwards; the centre column of an
//! odd side is one texel, added in f64) go in blocks of [`BLOCK_TEXELS`]
//! pairs, each in steps of [`LANE_TEXELS`] lanes as in [`super::lanes`]:
//! each f32 lane adds at most [`super::lanes::TERMS_PER_LANE`] terms before the block's
//! lane sums go to f64, the lanes are folded in lane order at the end of
//! the row; the tables are zero-padded to whole steps
//! ([`crate::layout::PairRow`]). The constants, the row's sign of
//! Y (`y`, `x y`, `y z` are odd in y) and `Y20 = k20 (3 S_zz - S_1)` are
//! applied to the row's f64 sums. No fused multiply-add is used, so every
//! instruction set gives the same bits.
//!
//! ## Error bound (checked in `tests/lanes_bound.rs`)
//! Against [`super::project_f64`] (the same tables, every product in f64):
//! a term `fl(fl(w) P_i) fl(E)` carries at most 6 roundings: `w` to f32,
//! at most two products for `P_i`, one subtraction (`x^2 - y^2`, relative
//! to `x^2 + y^2 <= 1`), `E` or `O` (relative to `|L_right| + |L_left|`)
//! and the product; the direction is the tables' f32 in both. So each term
//! errs by at most `g(6) w (|L_right| + |L_left|)` times a factor of at most
//! 1, and a lane's sum of at most `TERMS_PER_LANE` of them by
//! `g(TERMS_PER_LANE + 5)` of the sum of their magnitudes (Higham,
//! *Accuracy and Stability of Numerical Algorithms*, 2nd ed., lemma 3.1
//! and eq. 4.4), the bound of [`super::lanes`] with [`super::lanes::TERM_ROUNDINGS`]:
//! `|L_lm(lanes) - L_lm(f64)| <= g(TERMS_PER_LANE + 5) C_lm F`, `F = sum |L|
//! dOmega`, `C_lm` = [`super::lanes::bound_factors`] (the `4 k20` from
//! `3 S_zz - S_1`), plus the f64 roundings of merges and constants (fewer
//! than `W + H + 64` per term). An f32 product below the normal range adds
//! at most `2^-150` per rounding, as in [`super::lanes`]. No overflow: every
//! f32 term is at most `2 |L|max w`, and a lane's 16 pairs span under 1 sr.
//! The solid angle and the texel count of a row are the tables' f64 totals.

use super::lanes::{fold, widen, Lane, WideLanes, BLOCK_TEXELS, LANE_TEXELS};
use super::Accumulator;
use crate::basis::{self, N_COEFFS};
use crate::layout::{DiscLayout, PairRow, ROW_PAD};

// The tables' padding is whole steps.
const _: () = assert!(ROW_PAD.is_multiple_of(LANE_TEXELS));

/// One block of pairs, one plane per channel.
type Planes = [[f32; BLOCK_TEXELS]; 3];

/// Basis functions (storage order) by parity in x: the even ones take
/// `E = L_right + L_left`, the odd ones `O = L_right - L_left`.
const ODD_IN_X: [bool; N_COEFFS] = [false, false, false, true, true, false, false, true, false];
/// Basis functions odd in y: negated in the bottom half.
const ODD_IN_Y: [bool; N_COEFFS] = [false, true, false, false, true, true, false, false, false];

/// `E` and `O` of pairs `b0..b1` of `row` as one plane per channel (`0`
/// where the solid angle is 0 and past the disc, so that a texel outside
/// the disc never enters a sum, whatever its value).
#[inline(always)]
fn pair_planes(row: &[f32], r: &PairRow, (b0, b1): (usize, usize), e: &mut Planes, o: &mut Planes) {
    let b1 = b1.min(r.len);
    let k = b1.saturating_sub(b0);
    if k > 0 {
        // Quadrant columns b0..b1 are image columns right + p (left to
        // right) and left - p (right to left).
        let rs = &row[3 * (r.right + b0)..3 * (r.right + b1)];
        let ls = &row[3 * (r.left + 1 - b1)..3 * (r.left + 1 - b0)];
        let pairs = rs.chunks_exact(3).zip(ls.chunks_exact(3).rev());
        for (i, ((a, b), &w)) in pairs.zip(&r.omega32[b0..b1]).enumerate() {
            for ch in 0..3 {
                let keep = w != 0.0;
                e[ch][i] = if keep { a[ch] + b[ch] } else { 0.0 };
                o[ch][i] = if keep { a[ch] - b[ch] } else { 0.0 };
            }
        }
    }
    for ch in 0..3 {
        e[ch][k..].fill(0.0);
        o[ch][k..].fill(0.0);
    }
}

/// One block: the lane sums `a[channel][basis][lane]` of `w P_i E` (or `O`)
/// over whole steps of pairs (`e`, `o` per channel, `t` = w, x, y, z).
#[inline(always)]
fn pair_block(e: &[&[f32]; 3], o: &[&[f32]; 3], t: [&[f32]; 4]) -> [[Lane; N_COEFFS]; 3] {
    let mut out = [[[0.0f32; LANE_TEXELS]; N_COEFFS]; 3];
    let steps = t[0]
        .chunks_exact(LANE_TEXELS)
        .zip(t[1].chunks_exact(LANE_TEXELS))
        .zip(t[2].chunks_exact(LANE_TEXELS))
        .zip(t[3].chunks_exact(LANE_TEXELS))
        .enumerate();
    for (s, (((w, x), y), z)) in steps {
        let mut f = [[0.0f32; LANE_TEXELS]; N_COEFFS];
        for l in 0..LANE_TEXELS {
            let (wx, wy, wz) = (w[l] * x[l], w[l] * y[l], w[l] * z[l]);
            f[0][l] = w[l];
            f[1][l] = wy;
            f[2][l] = wz;
            f[3][l] = wx;
            f[4][l] = wx * y[l];
            f[5][l] = wy * z[l];
            f[6][l] = wz * z[l];
            f[7][l] = wx * z[l];
            f[8][l] = wx * x[l] - wy * y[l];
        }
        let at = s * LANE_TEXELS..(s + 1) * LANE_TEXELS;
        for ch in 0..3 {
            let (ev, od) = (&e[ch][at.clone()], &o[ch][at.clone()]);
            for (i, fi) in f.iter().enumerate() {
                let v = if ODD_IN_X[i] { od } else { ev };
                for l in 0..LANE_TEXELS {
                    out[ch][i][l] += fi[l] * v[l];
                }
            }
        }
    }
    out
}

/// The f64 sums `S_i = sum w P_i(d) V` of one pair or texel (`ev`, `od`:
/// its `E` and `O`), added to `s`.
#[inline]
fn add_f64(s: &mut [[f64; 3]; N_COEFFS], w: f64, d: [f32; 3], ev: [f64; 3], od: [f64; 3]) {
    let [x, y, z] = d.map(|v| v as f64);
    let f = [
        w,
        w * y,
        w * z,
        w * x,
        w * x * y,
        w * y * z,
        w * z * z,
        w * x * z,
        w * (x * x - y * y),
    ];
    for (i, fi) in f.iter().enumerate() {
        let v = if ODD_IN_X[i] { od } else { ev };
        for ch in 0..3 {
            s[i][ch] += fi * v[ch];
        }
    }
}

/// The sums of row `y` of a disc layout (`row`: its `3 n` floats).
#[multiversion::multiversion(targets("x86_64+avx512f+avx512vl+avx2", "x86_64+avx2"))]
pub(super) fn disc_row_lanes(row: &[f32], disc: &DiscLayout, y: usize) -> Accumulator {
    let r = disc.pair_row(y);
    // Odd side: quadrant column 0 is the centre column, one texel.
    let first = usize::from(r.left == r.right && r.len > 0);
    // Whole steps over the pairs; the tables are zero-padded past them.
    let end = first + (r.len - first).next_multiple_of(LANE_TEXELS);
    let mut wide: WideLanes<N_COEFFS> = [[[0.0; LANE_TEXELS]; N_COEFFS]; 3];
    let (mut e, mut o) = ([[0.0f32; BLOCK_TEXELS]; 3], [[0.0f32; BLOCK_TEXELS]; 3]);
    let mut b0 = first;
    while b0 < end {
        let b1 = (b0 + BLOCK_TEXELS).min(end);
        pair_planes(row, &r, (b0, b1), &mut e, &mut o);
        let k = b1 - b0;
        let part = pair_block(
            &[&e[0][..k], &e[1][..k], &e[2][..k]],
            &[&o[0][..k], &o[1][..k], &o[2][..k]],
            [
                &r.omega32[b0..b1],
                &r.dirs[0][b0..b1],
                &r.dirs[1][b0..b1],
                &r.dirs[2][b0..b1],
            ],
        );
        widen(&mut wide, &part);
        b0 = b1;
    }
    let mut s = fold(&wide);
    if first == 1 && r.omega32[0] != 0.0 {
        let v: [f64; 3] = std::array::from_fn(|c| row[3 * r.right + c] as f64);
        let d = [r.dirs[0][0], r.dirs[1][0], r.dirs[2][0]];
        add_f64(&mut s, r.omega[0], d, v, v);
    }
    finish(s, r.flip_y, r.total)
}

/// The row's coefficients from its sums `S_i`: the basis constants, the
/// sign of Y, `Y20 = k20 (3 S_zz - S_1)`.
fn finish(s: [[f64; 3]; N_COEFFS], flip_y: bool, (omega, count): (f64, u64)) -> Accumulator {
    let k = basis::consts();
    let c = [k.k00, k.k1, k.k1, k.k1, k.k2m, k.k2m, k.k20, k.k2m, k.k22];
    let mut acc = Accumulator::new();
    for i in 0..N_COEFFS {
        let sign = if flip_y && ODD_IN_Y[i] { -1.0 } else { 1.0 };
        for ch in 0..3 {
            let v = if i == 6 {
                3.0 * s[6][ch] - s[0][ch]
            } else {
                s[i][ch]
            };
            acc.sums[i][ch] = sign * c[i] * v;
        }
    }
    acc.solid_angle = omega;
    acc.count = count;
    acc
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::layout::{Layout, RadialMap};

    /// The lane kernel against the all-f64 pair kernel over every row:
    /// within the module's bound (`g(21) C_lm F` with `F` the row's
    /// `sum |L| w`, plus 1e-14 of it for the f64 side), on even and odd
    /// sides small enough to hit the f64 tail, the centre column and
    /// whole blocks; the solid angle and count the same.
    #[test]
    fn lanes_match_the_f64_pairs_per_row() {
        let g = |k: f64| {
            let u = 0.5 * f32::EPSILON as f64;
            k * u / (1.0 - k * u)
        };
        let c = super::super::lanes::bound_factors();
        for map in [RadialMap::Angular, RadialMap::MirrorBall] {
            for n in [1, 2, 5, 16, 17, 40, 301] {
                let d = DiscLayout::new(map, n);
                let row: Vec<f32> = (0..3 * n)
                    .map(|i| 0.5 + ((i * 37 + 11) % 101) as f32 / 50.0)
                    .collect();
                for y in 0..d.height() {
                    let got = disc_row_lanes(&row, &d, y);
                    let want = super::super::disc::disc_row(&row, &d, y);
                    let mut flux = [0.0f64; 3];
                    d.visit_row(y, |x, _, w| {
                        for ch in 0..3 {
                            flux[ch] += (row[3 * x + ch] as f64).abs() * w;
                        }
                    });
                    for i in 0..N_COEFFS {
                        for ch in 0..3 {
                            let bound = (g(21.0) + 1e-14) * c[i] * flux[ch];
                            let e = (got.sums[i][ch] - want.sums[i][ch]).abs();
                            assert!(e <= bound, "{map:?} n {n} y {y} {i}: {e} > {bound}");
                        }
                    }
                    assert!((got.solid_angle - want.solid_angle).abs() <= 1e-15);
                    assert_eq!(got.count, want.count);
                }
            }
        }
    }
}
