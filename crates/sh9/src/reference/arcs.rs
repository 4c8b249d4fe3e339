//! The brute-force sum for a latlong input, row by row in O(1) per row:
//! the same discrete sum as [`super::texels`], reorganised, not
//! approximated. Cost O(T H) for T normals and H input rows, against
//! O(T W H) texel by texel.
//!
//! ## Why a row is three range sums
//! A latlong row y has one polar angle (`st = sin theta_y`, `ct = cos
//! theta_y`), one solid angle `dOmega_y` for all its texels, and columns at
//! `phi_x` ([`crate::layout::latlong`]). Write the normal as `n = (rho sin
//! Phi, ny, rho cos Phi)`. Then `n . l_x = a cos(phi_x - Phi) + b` with
//! `a = rho st >= 0` and `b = ny ct`, so the row's part of
//!
//! `E(n) = sum_x L_x max(0, n . l_x) dOmega_y`
//!
//! is `dOmega_y sum_{x in A} L_x (a (cos Phi cos phi_x + sin Phi sin phi_x) + b)`
//! over the arc `A = {x : cos(phi_x - Phi) > -b/a}`: with `psi = acos(-b/a)`,
//! the columns whose centres lie in the open interval `(Phi - psi, Phi +
//! psi)`, a contiguous (circular) run of columns. (`-b/a >= 1`: no column;
//! `<= -1`: all of them.) With prefix sums over the row of `L`,
//! `L cos phi` and `L sin phi` each arc sum is a difference of two prefix
//! entries, so a (normal, row) pair costs O(1) for any W.
//!
//! This holds for any unit normal, so every output layout (latlong, cube,
//! disc, a list of normals) takes this path when the input is latlong.
//!
//! ## Rounding (the error bound `tests/reference.rs` checks)
//! Prefix sums are `f64` over at most W terms each bounded by `|L|` (the
//! `cos`/`sin` factors are at most 1), so an arc sum is off by at most
//! about `2 W 2^-53 sum_x |L_x|`; weighted by `a, b <= 1` and `dOmega_y`
//! and added over rows, E is off by at most about `6 W 2^-53 Phi`, with
//! `Phi = sum |L| dOmega` (1.4e-12 Phi at W = 2048). The arc ends come from
//! `acos` and a floor; a column on the wrong side of an end by rounding has
//! `|n . l_x|` of the order of the rounding of its end (about 1e-15), and
//! `max(0, t)` is continuous, so it moves E by at most that times its
//! `L dOmega`. The texel-by-texel `f32` kernel's bound is 4e-6 Phi; this
//! path is closer to the exact discrete sum than that one.

use super::blocks::{self, RowSums};
use super::Cancelled;
use crate::image::ImageView;
use crate::layout::LatLong;
use std::f64::consts::PI;

/// Target texels per block of rows whose prefix sums are held at once:
/// 2^15 texels x 72 bytes = 2.4 MB (L2-sized), so memory stays bounded for
/// any map size while the cost of a block is spread over all normals.
pub(super) const BLOCK_TEXELS: usize = 1 << 15;

/// One prefix entry: the sums over the columns before it of
/// `[L_r, L_g, L_b, L_r cos phi, .., L_r sin phi, ..]`.
type Prefix = [f64; 9];

/// A latlong input prepared for the row-by-row brute-force sum: its
/// radiance and its row and column tables. Prefix sums are built a block
/// of rows at a time while summing (memory O(W) beyond the input).
#[derive(Clone, Debug)]
pub struct LatLongRows {
    w: usize,
    h: usize,
    /// RGB per texel, row major (a copy of the input).
    radiance: Vec<f32>,
    /// `(sin phi, cos phi)` per column.
    cols: Vec<(f64, f64)>,
    /// `(sin theta, cos theta, dOmega)` per row.
    rows: Vec<(f64, f64, f64)>,
}

/// A normal in the cylindrical form the rows need.
#[derive(Clone, Copy)]
pub(super) struct Normal {
    /// `sqrt(nx^2 + nz^2)`.
    rho: f64,
    ny: f64,
    /// `sin Phi`, `cos Phi` (both 0 at a pole).
    sp: f64,
    cp: f64,
    /// Column coordinate of Phi: `W (Phi / 2 pi + 1/2) - 1/2`.
    uc: f64,
}

impl LatLongRows {
    /// The input `img` in the latlong `layout` (the caller checked that
    /// the sizes agree: [`super::Source::from_image`]).
    pub(super) fn new(img: &ImageView, layout: &LatLong) -> Self {
        let (w, h) = (img.width, img.height);
        let mut radiance = Vec::with_capacity(3 * w * h);
        for y in 0..h {
            radiance.extend_from_slice(img.row(y));
        }
        Self {
            w,
            h,
            radiance,
            cols: (0..w).map(|x| layout.column(x)).collect(),
            rows: (0..h).map(|y| layout.row(y)).collect(),
        }
    }

    /// Number of texels (S).
    pub fn len(&self) -> usize {
        self.w * self.h
    }

    /// True for an empty map (never for a valid layout).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Sum of the solid angles (4 pi to rounding).
    pub fn solid_angle_sum(&self) -> f64 {
        self.rows.iter().map(|r| r.2).sum::<f64>() * self.w as f64
    }

    /// The prefix sums of row y: `W + 1` entries, the first zero.
    fn prefix(&self, y: usize, out: &mut Vec<Prefix>) {
        out.clear();
        let mut s = [0.0f64; 9];
        out.push(s);
        let row = &self.radiance[3 * self.w * y..3 * self.w * (y + 1)];
        for (p, &(sp, cp)) in row.chunks_exact(3).zip(&self.cols) {
            for ch in 0..3 {
                let l = p[ch] as f64;
                s[ch] += l;
                s[3 + ch] += l * cp;
                s[6 + ch] += l * sp;
            }
            out.push(s);
        }
    }

    fn prepare(&self, n: [f64; 3]) -> Normal {
        let rho = n[0].hypot(n[2]);
        let (sp, cp) = if rho > 0.0 {
            (n[0] / rho, n[2] / rho)
        } else {
            (0.0, 0.0)
        };
        let phi = n[0].atan2(n[2]);
        let uc = self.w as f64 * (phi / (2.0 * PI) + 0.5) - 0.5;
        Normal {
            rho,
            ny: n[1],
            sp,
            cp,
            uc,
        }
    }

    /// Adds row y's part of E(n) to `e`, from the row's prefix sums `p`.
    #[inline]
    fn add_row(&self, y: usize, p: &[Prefix], n: &Normal, e: &mut [f64; 3]) {
        let (st, ct, dw) = self.rows[y];
        let (a, b) = (n.rho * st, n.ny * ct);
        let w = self.w as i64;
        // The arc [start, start + len) of columns with a cos(phi - Phi) + b > 0.
        let (start, len) = if a > 0.0 {
            let c = -b / a;
            if c >= 1.0 {
                return;
            } else if c <= -1.0 {
                (0, w)
            } else {
                // psi in radians to columns: W / (2 pi) columns per radian.
                let half = c.acos() * (self.w as f64 / (2.0 * PI));
                let lo = (n.uc - half).floor() as i64 + 1;
                let hi = (n.uc + half).ceil() as i64 - 1;
                let len = (hi - lo + 1).min(w);
                if len <= 0 {
                    return;
                }
                (lo.rem_euclid(w), len)
            }
        } else if b > 0.0 {
            (0, w)
        } else {
            return;
        };
        let s = arc_sum(p, start as usize, len as usize);
        for ch in 0..3 {
            let v = a * (n.cp * s[3 + ch] + n.sp * s[6 + ch]) + b * s[ch];
            e[ch] += v * dw;
        }
    }

    /// Irradiance E(n) (input radiance x sr) at each unit normal, with
    /// progress (in normals: each block of rows reports its share) and
    /// cancellation as in [`super::irradiance_at_with`]. Each normal sums
    /// its rows in order, so the result is the same on any thread count.
    ///
    /// # Errors
    /// [`Cancelled`] when `progress` returned `false`.
    pub fn irradiance_at_with(
        &self,
        normals: &[[f64; 3]],
        progress: &(dyn Fn(usize) -> bool + Sync),
    ) -> Result<Vec<[f64; 3]>, Cancelled> {
        blocks::irradiance(self, normals, progress)
    }
}

impl RowSums for LatLongRows {
    type Normal = Normal;
    type Table = Vec<Prefix>;
    fn rows(&self) -> usize {
        self.h
    }
    fn block_rows(&self) -> usize {
        (BLOCK_TEXELS / self.w.max(1)).clamp(1, self.h.max(1))
    }
    fn normal(&self, n: [f64; 3]) -> Normal {
        self.prepare(n)
    }
    fn build(&self, y: usize, t: &mut Vec<Prefix>) {
        self.prefix(y, t)
    }
    fn add(&self, y: usize, t: &Vec<Prefix>, n: &Normal, e: &mut [f64; 3]) {
        self.add_row(y, t, n, e)
    }
}

/// The sums over the circular run of `len` columns from `start` (`len <=
/// W`, `start < W`), from the row's prefix sums.
#[inline]
fn arc_sum(p: &[Prefix], start: usize, len: usize) -> Prefix {
    let w = p.len() - 1;
    let end = start + len;
    let mut s = [0.0; 9];
    if end <= w {
        for k in 0..9 {
            s[k] = p[end][k] - p[start][k];
        }
    } else {
        for k in 0..9 {
            s[k] = (p[w][k] - p[start][k]) + p[end - w][k];
        }
    }
    s
}
