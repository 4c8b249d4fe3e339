//! One image row of a cube map through the face moments.
//!
//! On a face stored with pixel coordinates `(s', t')` the unit direction of
//! a texel is `d = E u` with `u = l (s', t', 1)`, `l = 1 / |(s', t', 1)|`
//! and `E` the face's signed permutation ([`crate::layout::CubeLayout`]'s
//! face table). Every `Y_lm(d)` is a constant times 1, a component of `d`
//! or a product of two (RH2001 eq. 3), so the row's coefficients need only
//! the moments of `u` over the face row, `sum L u_p dOmega` and
//! `sum L u_p u_q dOmega`; along a row `t'` is constant, so those are six
//! sums over the texels (the `lanes::face_sums`):
//! `S0 = sum L dOmega`, `S1 = sum L dOmega l`, `S2 = sum L dOmega l s'`,
//! `S3 = sum L dOmega l^2`, `S4 = sum L dOmega l^2 s'`,
//! `S5 = sum L dOmega l^2 s'^2`, giving
//! `u = (S2, t' S1, S1)` and `uu = [[S5, t' S4, S4], [t' S4, t'^2 S3, t' S3],
//! [S4, t' S3, S3]]`; then `sum L d_m dOmega = E_mp u_p` and
//! `sum L d_m d_n dOmega = E_mp E_nq uu_pq`. `E` has one nonzero entry,
//! ±1, in each row, so this step is exact selection: `d_m = E_mp u_p` for
//! that entry's column `p` ([`selection`], found once per face row). It
//! gives the value the full products summed gave (the zero terms only
//! changed the sign of a zero, which the sums starting at +0 absorb), for
//! finite moments.

use super::{lanes, Accumulator};
use crate::basis::{self, BasisConsts};
use crate::layout::{CubeLayout, Layout};

/// The sums of image row `y` of a cube map laid out as `c`.
pub(super) fn cube_row(row: &[f32], c: &CubeLayout, y: usize) -> Accumulator {
    let k = basis::consts();
    let f = c.face_size();
    let touch = lanes::from_memory(c.width(), c.height());
    let mut acc = Accumulator::new();
    for fr in c.face_rows(y) {
        let (w, s, exact, t, omega) = c.lanes_row(fr.jj);
        let px = &row[3 * fr.x0..3 * (fr.x0 + f)];
        if touch {
            lanes::touch_lines(px);
        }
        let sums = lanes::face_sums(px, w, s, exact);
        let sel = selection(&fr.e);
        for ch in 0..3 {
            let m: [f64; 6] = std::array::from_fn(|q| sums[q][ch]);
            add_face(&mut acc, ch, &k, &m, t, &sel);
        }
        acc.solid_angle += omega;
        acc.count += f as u64;
    }
    acc
}

/// For each axis `a` of `d`, the column `p` of the nonzero entry of row
/// `a` of `E` and that entry (±1).
fn selection(e: &[[f64; 3]; 3]) -> [(usize, f64); 3] {
    std::array::from_fn(|a| {
        let p = (0..3).find(|&p| e[a][p] != 0.0).unwrap_or(0);
        (p, e[a][p])
    })
}

/// Adds one face row's contribution (its six sums `m` of channel `ch`) to
/// the nine coefficients; `sel`: the face's [`selection`].
fn add_face(
    acc: &mut Accumulator,
    ch: usize,
    k: &BasisConsts,
    m: &[f64; 6],
    t: f64,
    sel: &[(usize, f64); 3],
) {
    let [s0, s1, s2, s3, s4, s5] = *m;
    let u = [s2, t * s1, s1];
    let uu = [
        [s5, t * s4, s4],
        [t * s4, t * t * s3, t * s3],
        [s4, t * s3, s3],
    ];
    let d = |a: usize| sel[a].1 * u[sel[a].0];
    let dd = |a: usize, b: usize| sel[a].1 * sel[b].1 * uu[sel[a].0][sel[b].0];
    let (x, y, z) = (0, 1, 2);
    let add = [
        k.k00 * s0,
        k.k1 * d(y),
        k.k1 * d(z),
        k.k1 * d(x),
        k.k2m * dd(x, y),
        k.k2m * dd(y, z),
        k.k20 * (3.0 * dd(z, z) - s0),
        k.k2m * dd(x, z),
        k.k22 * (dd(x, x) - dd(y, y)),
    ];
    for (sum, a) in acc.sums.iter_mut().zip(add) {
        sum[ch] += a;
    }
}
