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

use super::disc_rim::RimDirs;
use super::disc_tables::{fill_rows, Cell, Centres, Octant, Place};
use super::radial::{Kernel, RadialMap};

/// Per-texel tables of a disc layout: exact solid angles and the direction
/// of each texel (the centre direction, or the mean direction for rim
/// texels), stored as f32 (the input radiance is f32; a unit vector in f32 is
/// off by at most 6e-8, far below the projection's discretisation error).
/// Precomputing them takes the radial map out of the projection's inner loop.
#[derive(Debug)]
pub(crate) struct DiscTables {
    /// Image side.
    pub n: usize,
    /// Quadrant side, `ceil(n / 2)`.
    m: usize,
    /// `n / 2`: image column `h + q` is quadrant column `q`, image column
    /// `n - 1 - h - q` its mirror image (the same for rows, mirrored).
    h: usize,
    /// Solid angles of the quadrant, `m x m`, row `q` the rows `Y = +-b`.
    omega: Vec<f64>,
    /// Directions of the quadrant (both components `>= 0`), `m x m`.
    dirs: Vec<[f32; 3]>,
    /// Per quadrant row, how many of its texels (a prefix) touch the disc.
    len: Vec<usize>,
}

impl DiscTables {
    pub fn new(n: usize, map: RadialMap) -> Self {
        let k = Kernel::new(map);
        let octant = Octant::new(n, &k);
        let centres = Centres::new(n, &k);
        let rim = RimDirs::new(n, &k);
        let (m, h) = (n.div_ceil(2), n / 2);
        let nf = n as f64;
        let mut omega = vec![0.0; m * m];
        let mut dirs = vec![[0.0f32; 3]; m * m];
        let mut len = vec![0usize; m];
        let mut rows: Vec<_> = omega
            .chunks_mut(m.max(1))
            .zip(dirs.chunks_mut(m.max(1)))
            .zip(len.iter_mut())
            .collect();
        fill_rows(&mut rows, 1, |q, slot| {
            let ((om, dir), len) = &mut slot[0];
            let j = n - 1 - h - q; // the image row of quadrant row q (top half)
            let b = n as i64 - 2 * j as i64 - 1; // Y of its centre, in 1/n
            for (p, (om, dir)) in om.iter_mut().zip(dir.iter_mut()).enumerate() {
                let i = h + p;
                let cell = Cell::new(n, i, j);
                let place = cell.place(n);
                if place == Place::Outside {
                    break; // so is every texel farther out in this row
                }
                **len = p + 1;
                *om = octant.get(cell);
                let d = match place {
                    Place::Rim => rim.get(i, j),
                    _ => centres.dir(2 * i as i64 + 1 - n as i64, b, nf),
                };
                *dir = [d[0] as f32, d[1] as f32, d[2] as f32];
            }
        });
        drop(rows);
        Self {
            n,
            m,
            h,
            omega,
            dirs,
            len,
        }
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
        self.omega[q * self.m + p]
    }

    #[inline]
    pub fn direction(&self, x: usize, y: usize) -> Option<[f64; 3]> {
        let ((p, fx), (q, fy)) = (self.fold_col(x), self.fold_row(y));
        let i = q * self.m + p;
        if self.omega[i] <= 0.0 {
            return None;
        }
        let d = self.dirs[i];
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
        let r = q * self.m..q * self.m + len;
        let (om, dirs) = (&self.omega[r.clone()], &self.dirs[r]);
        let sy = |v: f32| if fy { -v } else { v };
        // Odd n: quadrant column 0 is the centre column, visited once, unmirrored.
        let first = self.n % 2;
        let left = self.n - 1 - self.h;
        for p in (first..len).rev() {
            if om[p] > 0.0 {
                let d = dirs[p];
                f(left - p, [-d[0], sy(d[1]), d[2]], om[p]);
            }
        }
        for (p, (&w, d)) in om.iter().zip(dirs).enumerate() {
            if w > 0.0 {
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
        let r = q * self.m..q * self.m + len;
        let (om, dirs) = (&self.omega[r.clone()], &self.dirs[r]);
        let sy = |v: f32| if fy { -v } else { v };
        let left = self.n - 1 - self.h;
        for (p, (&w, d)) in om.iter().zip(dirs).enumerate() {
            if w > 0.0 {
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
            for n in [1, 2, 3, 4, 5, 16, 17, 36, 37] {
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
