//! The per-texel tables of a disc layout, stored for one quadrant and read
//! a row at a time.
//!
//! Both radial maps are symmetric under `X -> -X` and `Y -> -Y`: the solid
//! angle of a texel depends on `(|X|, |Y|)` only ([`super::disc_tables`]
//! gives the eight mirror images the same bits), and the direction of a
//! mirror image is the direction with the sign of its x or y component
//! flipped (`s * (-X) = -(s * X)` exactly in floating point). So the tables
//! hold the quadrant `X >= 0, Y >= 0` (`ceil(n / 2)^2` texels, a quarter of
//! the image) and [`DiscTables::visit_row`] unfolds a row of the image from
//! one row of the quadrant, left to right, with the bits a full `n x n`
//! table would hold: the projection reads a quarter of the memory and the
//! layout never writes the other three quarters.

use super::disc_cells::CellRule;
use super::disc_rim::RimDirs;
use super::disc_tables::{fill_rows, quadrant_row};
#[cfg(test)]
use super::disc_tables::{Cell, Centres, Octant, Place};
use super::radial::{Kernel, RadialMap};

/// Per-texel tables of a disc layout: exact solid angles and the direction
/// of each texel (the centre direction, or the mean direction for rim
/// texels), stored as f32 (the input radiance is f32; a unit vector in f32 is
/// off by at most 6e-8, far below the projection's discretisation error).
/// Precomputing them takes the radial map out of the projection's inner loop.
/// The directions are stored one component per array, and the solid angles
/// once more in f32, for the f32-lane projection (`projection::disc_lanes`).
#[derive(Debug)]
pub(crate) struct DiscTables {
    /// Image side.
    pub n: usize,
    /// Entries per quadrant row: the quadrant side `ceil(n / 2)` rounded up
    /// to a multiple of [`ROW_PAD`], plus [`ROW_PAD`] (zeros past the disc).
    stride: usize,
    /// `n / 2`: image column `h + q` is quadrant column `q`, image column
    /// `n - 1 - h - q` its mirror image (the same for rows, mirrored).
    h: usize,
    /// Solid angles of the quadrant, `m x stride`, row `q` the rows `Y = +-b`.
    omega: Vec<f64>,
    /// `omega` rounded to f32 (0 exactly where `omega` is 0).
    omega32: Vec<f32>,
    /// Directions of the quadrant (both components `>= 0`), `m x stride`,
    /// one array per component.
    dirs: [Vec<f32>; 3],
    /// Per quadrant row, how many of its texels (a prefix) touch the disc.
    len: Vec<usize>,
    /// Per quadrant row, the solid angle of one image row (every texel of
    /// the row with a positive solid angle, mirror images included, summed
    /// in f64 from the centre outwards) and how many such texels it has.
    row_total: Vec<(f64, u64)>,
}

/// Padding of the quadrant rows: the f32-lane projection reads its rows in
/// whole steps of this many texels (past the disc: zero solid angles).
pub(crate) const ROW_PAD: usize = 8;

/// One row of a disc image as the f32-lane projection reads it: the
/// quadrant row's tables (a prefix of `len` texels, quadrant column `p` the
/// image columns `right + p` and `left - p`) and the row's sign of Y.
pub(crate) struct PairRow<'a> {
    /// Image column of quadrant column 0 on the right (`x >= 0`) side.
    pub right: usize,
    /// Image column of quadrant column 0 on the left side (`== right` for
    /// the centre column of an odd side).
    pub left: usize,
    /// Whether the row is in the bottom half (`Y < 0`: flip the y of every
    /// direction).
    pub flip_y: bool,
    /// Quadrant columns that touch the disc (a prefix of the row).
    pub len: usize,
    /// The f64 solid angles (`len` of them), their f32 roundings and the
    /// x, y and z components of the directions (`x, y >= 0`), the last
    /// four padded with zeros to a multiple of [`ROW_PAD`] past `len + 1`.
    pub omega: &'a [f64],
    pub omega32: &'a [f32],
    pub dirs: [&'a [f32]; 3],
    /// The row's total solid angle and its texels with a positive one.
    pub total: (f64, u64),
}

impl DiscTables {
    /// The tables of an `n x n` map of `map`, a quadrant row at a time (in
    /// parallel with the `parallel` feature; each row is computed alone).
    pub fn new(n: usize, map: RadialMap) -> Self {
        let k = Kernel::new(map);
        let rule = CellRule::new(n, &k);
        let rim = RimDirs::new(n, &k);
        let (m, h) = (n.div_ceil(2), n / 2);
        let stride = m.next_multiple_of(ROW_PAD) + ROW_PAD;
        let mut omega = vec![0.0; m * stride];
        let mut omega32 = vec![0.0f32; m * stride];
        let z = || vec![0.0f32; m * stride];
        let mut dirs = [z(), z(), z()];
        let mut len = vec![0usize; m];
        let mut row_total = vec![(0.0, 0u64); m];
        let c = stride;
        let [dx, dy, dz] = &mut dirs;
        let mut rows: Vec<_> = omega
            .chunks_mut(c)
            .zip(omega32.chunks_mut(c))
            .zip(dx.chunks_mut(c).zip(dy.chunks_mut(c)).zip(dz.chunks_mut(c)))
            .zip(len.iter_mut().zip(row_total.iter_mut()))
            .collect();
        fill_rows(&mut rows, 1, |q, slot| {
            let (((om, om32), ((dx, dy), dz)), (len, total)) = &mut slot[0];
            let (l, inside) = quadrant_row(n, q, &k, rule.as_ref(), om);
            **len = l;
            let dirs = Dirs { n, q, inside };
            dirs.fill(&k, &rim, [&mut dx[..l], &mut dy[..l], &mut dz[..l]]);
            for (p, (&w, w32)) in om.iter().zip(om32.iter_mut()).take(l).enumerate() {
                *w32 = w as f32;
                if w > 0.0 {
                    // The centre column of an odd side is one texel, every
                    // other quadrant column two.
                    let k = if p == 0 && n % 2 == 1 { 1 } else { 2 };
                    total.0 += k as f64 * w;
                    total.1 += k;
                }
            }
        });
        drop(rows);
        Self {
            n,
            stride,
            h,
            omega,
            omega32,
            dirs,
            len,
            row_total,
        }
    }

    /// Row `y` for the f32-lane projection ([`PairRow`]).
    #[inline]
    pub fn pair_row(&self, y: usize) -> PairRow<'_> {
        let (q, flip_y) = self.fold_row(y);
        let r = q * self.stride..(q + 1) * self.stride;
        let len = self.len[q];
        PairRow {
            right: self.h,
            left: self.n - 1 - self.h,
            flip_y,
            len,
            omega: &self.omega[q * self.stride..q * self.stride + len],
            omega32: &self.omega32[r.clone()],
            dirs: [
                &self.dirs[0][r.clone()],
                &self.dirs[1][r.clone()],
                &self.dirs[2][r],
            ],
            total: self.row_total[q],
        }
    }

    /// The direction of quadrant texel `i` (an index into the tables).
    #[inline]
    fn dir_at(&self, i: usize) -> [f32; 3] {
        [self.dirs[0][i], self.dirs[1][i], self.dirs[2][i]]
    }

    /// The quadrant column of image column `x`, and whether x is mirrored.
    #[inline]
    fn fold_col(&self, x: usize) -> (usize, bool) {
        if x >= self.h {
            (x - self.h, false)
        } else {
            (self.n - 1 - self.h - x, true)
        }
    }

    /// The quadrant row of image row `y` (top = +Y), and whether y is mirrored.
    #[inline]
    fn fold_row(&self, y: usize) -> (usize, bool) {
        if y + self.h < self.n {
            (self.n - 1 - self.h - y, false)
        } else {
            (y - self.h, true)
        }
    }

    /// The solid angle of texel `(x, y)`.
    #[inline]
    pub fn solid_angle(&self, x: usize, y: usize) -> f64 {
        let ((p, _), (q, _)) = (self.fold_col(x), self.fold_row(y));
        self.omega[q * self.stride + p]
    }

    #[inline]
    pub fn direction(&self, x: usize, y: usize) -> Option<[f64; 3]> {
        let ((p, fx), (q, fy)) = (self.fold_col(x), self.fold_row(y));
        let i = q * self.stride + p;
        if self.omega[i] <= 0.0 {
            return None;
        }
        let d = self.dir_at(i);
        let flip = |v: f32, f: bool| if f { -v as f64 } else { v as f64 };
        Some([flip(d[0], fx), flip(d[1], fy), d[2] as f64])
    }

    /// Calls `f(x, direction, solid_angle)` for every texel of row `y` with
    /// a positive solid angle, left to right (the order and the bits of a
    /// scan of the whole row of an `n x n` table).
    #[inline]
    pub fn visit_row(&self, y: usize, mut f: impl FnMut(usize, [f32; 3], f64)) {
        let (q, fy) = self.fold_row(y);
        let len = self.len[q];
        let (r0, om) = (
            q * self.stride,
            &self.omega[q * self.stride..q * self.stride + len],
        );
        let sy = |v: f32| if fy { -v } else { v };
        // Odd n: quadrant column 0 is the centre column, visited once, unmirrored.
        let first = self.n % 2;
        let left = self.n - 1 - self.h;
        for p in (first..len).rev() {
            if om[p] > 0.0 {
                let d = self.dir_at(r0 + p);
                f(left - p, [-d[0], sy(d[1]), d[2]], om[p]);
            }
        }
        for (p, &w) in om.iter().enumerate() {
            if w > 0.0 {
                let d = self.dir_at(r0 + p);
                f(self.h + p, [d[0], sy(d[1]), d[2]], w);
            }
        }
    }

    /// Visits row `y` by mirror pairs, for the projection: `f(xl, xr, d,
    /// w)` for each pair of texels `xl < xr` mirrored in `X = 0`, `d` the
    /// direction of `xr` (that of `xl` is `d` with `-d[0]`, the same solid
    /// angle `w > 0`), and with `xl == xr` for the centre column of an odd
    /// side; from the centre outwards.
    #[inline]
    pub fn visit_pairs(&self, y: usize, mut f: impl FnMut(usize, usize, [f32; 3], f64)) {
        let (q, fy) = self.fold_row(y);
        let len = self.len[q];
        let (r0, om) = (
            q * self.stride,
            &self.omega[q * self.stride..q * self.stride + len],
        );
        let sy = |v: f32| if fy { -v } else { v };
        let left = self.n - 1 - self.h;
        for (p, &w) in om.iter().enumerate() {
            if w > 0.0 {
                let d = self.dir_at(r0 + p);
                f(left - p, self.h + p, [d[0], sy(d[1]), d[2]], w);
            }
        }
    }

    pub fn for_each_in_row(&self, y: usize, f: &mut dyn FnMut(usize, [f64; 3], f64)) {
        self.visit_row(y, |x, d, w| {
            f(x, [d[0] as f64, d[1] as f64, d[2] as f64], w)
        });
    }
}

/// The directions of one quadrant row: the centre directions of the
/// texels inside the disc (the bits of `Centres::dir`, the tests' reference: `u` from the
/// integer coordinates, the batched radial map), the rim texels' mean
/// directions.
struct Dirs {
    n: usize,
    q: usize,
    /// Texels the rim does not cut (a prefix).
    inside: usize,
}

impl Dirs {
    fn fill(&self, k: &Kernel, rim: &RimDirs, out: [&mut [f32]; 3]) {
        let (n, odd) = (self.n, (self.n % 2) as i64);
        let (nf, n2) = (n as f64, (n * n) as f64);
        let b = 2 * self.q as i64 + 1 - odd; // Y of the row's centres, in 1/n
        let a = |p: usize| 2 * p as i64 + 1 - odd;
        let u: Vec<f64> = (0..self.inside)
            .map(|p| (a(p) * a(p) + b * b) as f64 / n2)
            .collect();
        let (mut s, mut c) = (vec![0.0; u.len()], vec![0.0; u.len()]);
        k.radial_many(&u, &mut s, &mut c);
        let [dx, dy, dz] = out;
        let j = n - 1 - n / 2 - self.q; // the image row (top half)
        for p in 0..dx.len() {
            let d = if p < self.inside {
                [s[p] * (a(p) as f64 / nf), s[p] * (b as f64 / nf), c[p]]
            } else {
                rim.get(n / 2 + p, j)
            };
            (dx[p], dy[p], dz[p]) = (d[0] as f32, d[1] as f32, d[2] as f32);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The unfolded quadrant against the direct construction of every
    /// texel of the `n x n` image (the previous full table: the octant's
    /// solid angle of the texel's own cell, the centre direction of its own
    /// signed coordinates or the rim direction of its own position), bit
    /// for bit, for even and odd sides; and `visit_row` visits exactly the
    /// texels with a positive solid angle, left to right.
    #[test]
    fn quadrant_rows_are_the_full_table_bit_for_bit() {
        for map in [RadialMap::Angular, RadialMap::MirrorBall] {
            for n in [1, 2, 3, 4, 5, 16, 17, 36, 37, 140, 141, 256] {
                let t = DiscTables::new(n, map);
                let k = Kernel::new(map);
                let octant = Octant::new(n, &k);
                let (centres, rim) = (Centres::new(n, &k), RimDirs::new(n, &k));
                for j in 0..n {
                    let mut seen = Vec::new();
                    t.visit_row(j, |x, d, w| seen.push((x, d, w)));
                    let mut want = Vec::new();
                    for i in 0..n {
                        let cell = Cell::new(n, i, j);
                        let place = cell.place(n);
                        let w = if place == Place::Outside {
                            0.0
                        } else {
                            octant.get(cell)
                        };
                        assert_eq!(t.solid_angle(i, j).to_bits(), w.to_bits());
                        if w <= 0.0 {
                            assert!(t.direction(i, j).is_none());
                            continue;
                        }
                        let b = n as i64 - 2 * j as i64 - 1;
                        let d = match place {
                            Place::Rim => rim.get(i, j),
                            _ => centres.dir(2 * i as i64 + 1 - n as i64, b, n as f64),
                        };
                        let d = [d[0] as f32, d[1] as f32, d[2] as f32];
                        let got = t.direction(i, j).expect("positive solid angle");
                        assert_eq!(got, d.map(|v| v as f64), "{map:?} n {n} ({i}, {j})");
                        want.push((i, d, w));
                    }
                    assert_eq!(seen, want, "{map:?} n {n} row {j}");
                    // The pairs and the centre column are the same texels.
                    let mut paired = Vec::new();
                    t.visit_pairs(j, |xl, xr, d, w| {
                        assert_eq!(xl, n - 1 - xr);
                        if xl != xr {
                            paired.push((xl, [-d[0], d[1], d[2]], w));
                        }
                        paired.push((xr, d, w));
                    });
                    paired.sort_by_key(|e| e.0);
                    assert_eq!(paired, want, "{map:?} n {n} row {j} (pairs)");
                }
            }
        }
    }
}
