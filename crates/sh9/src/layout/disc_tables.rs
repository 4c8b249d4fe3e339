//! Per-texel tables of a disc layout: the exact solid angle and the
//! direction of every texel of an `n x n` image (see [`super::radial`] for
//! the maps and the disc coordinates).
//!
//! ## Exact texel solid angles by Green's theorem
//! For a radial map with solid-angle density `g(r)` (sr per unit disc area)
//! and `G(r) = integral_0^r g(s) s ds`, the field `F = G(r) / r^2 * (X, Y)`
//! has divergence `g`, so the solid angle of any region R of the disc is the
//! boundary flux `integral over dR of h (X dY - Y dX)`, `h = G / r^2` (Green's
//! theorem in the plane). For a texel rectangle clipped by the disc the
//! boundary is the part of its four edges inside the disc plus arcs of the
//! rim, where `h = G(1)` and `X dY - Y dX = dphi`:
//!
//! `Omega = Xb V(Xb) - Xa V(Xa) + Yb H(Yb) - Ya H(Ya) + G(1) * arc`
//!
//! with `V(c)` the integral of `h` along the inside part of the vertical edge
//! `X = c`, `H(c)` likewise for horizontal edges. `G(1) = 2` for both maps
//! (the rim integral alone must give 4 pi). Each edge integral is computed
//! once and shared by the two texels it separates, so the texel solid angles
//! sum to 4 pi to rounding whatever the quadrature error.
//!
//! ## Symmetry: one edge table for the whole disc
//! In units of `1 / n` every edge lies on a line `|c| = k / n` and spans
//! `[m, m + 2] / n`, with `k` and `m` of the parity of `n`. `h` depends on
//! `r^2 = c^2 + t^2` only, so the integral is the same on the lines `X = +-c`
//! and `Y = +-c` (the disc's 8-fold symmetry) and on the mirrored span
//! `[-m - 2, -m]`. One table indexed by `(|k|, canonical m)` serves all four
//! edges of every texel: `(n/2 + 1) x ceil(n/2)` integrals, an eighth of the
//! `2 n (n + 1)` edges. The table build ([`quadrant_row`]) computes each
//! texel where it is stored, a quadrant row at a time, from the same
//! integrals ([`edge_integral`] gives the table's bits), so the shared
//! edges still cancel bit for bit.
//!
//! ## Quadrature and its error bound
//! Each edge integral is 3-node Gauss-Legendre on pieces of at most 1/64.
//! Its error on a piece of length L is `L^7 (3!)^4 / (7 (6!)^3) f^(6)(xi) =
//! L^7 / 2016000 * f^(6)(xi)` (Abramowitz & Stegun 25.4.30) for
//! `f(t) = h(c^2 + t^2)`. `h` is a power series in `u = r^2` with
//! coefficients `|a_k| = pi^2k / (2k)!`, so `|f^(6)|` is at most the sixth
//! derivative at t = 1 of the majorant `sum_k |a_k| (1 + t^2)^(k-1)` (every
//! coefficient non-negative; `c^2 <= 1`). The test `quadrature_error_bound`
//! computes that majorant (about 1.5e3) and the bound: below 2e-16 on a
//! 1/64 piece and below 1e-22 on a texel edge of a 1000 x 1000 probe, far
//! under the 1e-6 per texel the layout promises (`tests/disc_tables.rs`
//! checks every texel against the previous 4-node table).
//!
//! ## Inside texels
//! Where its proven bound allows (n >= 140: the bound over all `n^2`
//! texels under 1e-11 sr), the texels the rim does not cut take the
//! corrected midpoint rule of [`super::disc_cells`] instead (two power
//! series per texel; the mirror ball's are `16 / n^2` exactly), and only the
//! texels the rim cuts keep the edge integrals, computed one by one
//! ([`edge_integral`], the same bits as the table).

use super::disc_cells::CellRule;
use super::disc_rim::rim_arc;
use super::radial::Kernel;
#[cfg(test)]
use super::radial::RadialMap;
use crate::quadrature::gauss_legendre;

/// Gauss-Legendre nodes per piece of an edge.
pub(crate) const EDGE_NODES: usize = 3;
/// Pieces per unit length of an edge (pieces are at most `1 / PIECES_PER_UNIT`).
pub(crate) const PIECES_PER_UNIT: f64 = 64.0;

/// Where a texel lies against the disc.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum Place {
    Inside,
    Rim,
    Outside,
}

/// Texel `(i, j)` in integer disc units (`1 / n`): `[xa, xa + 2] x [ya, ya + 2]`.
#[derive(Clone, Copy)]
pub(super) struct Cell {
    pub xa: i64,
    pub ya: i64,
}

impl Cell {
    pub fn new(n: usize, i: usize, j: usize) -> Self {
        let n = n as i64;
        Cell {
            xa: 2 * i as i64 - n,
            ya: n - 2 * j as i64 - 2,
        }
    }

    /// The image of this cell in the octant `0 <= Y <= X` (in integer units
    /// a span `[a, a + 2]` with `a < -1` mirrors to `[-a - 2, -a]`), so that
    /// the eight mirror images of a texel get the same solid angle bit for
    /// bit (the same sum in the same order).
    fn canonical(self) -> Self {
        let fold = |a: i64| if a < -1 { -a - 2 } else { a };
        let (x, y) = (fold(self.xa), fold(self.ya));
        Cell {
            xa: x.max(y),
            ya: x.min(y),
        }
    }

    /// Exact, in integers: inside when the far corner is in the disc, outside
    /// when the nearest point is not, else cut by the rim.
    pub fn place(self, n: usize) -> Place {
        let n2 = (n * n) as i64;
        let far = |a: i64| a.abs().max((a + 2).abs());
        let near = |a: i64| {
            if a < 0 && a + 2 > 0 {
                0
            } else {
                a.abs().min((a + 2).abs())
            }
        };
        let (fx, fy, nx, ny) = (far(self.xa), far(self.ya), near(self.xa), near(self.ya));
        if fx * fx + fy * fy <= n2 {
            Place::Inside
        } else if nx * nx + ny * ny >= n2 {
            Place::Outside
        } else {
            Place::Rim
        }
    }
}

/// The edge integrals, one per `(|k|, canonical m)` (see the module notes):
/// the tests' reference for `edge_integral` and `quadrant_row`.
#[cfg(test)]
pub(super) struct EdgeTable {
    n: usize,
    cols: usize,
    v: Vec<f64>,
}

#[cfg(test)]
impl EdgeTable {
    pub fn new(n: usize, k: &Kernel) -> Self {
        let (x, w) = gauss_legendre(EDGE_NODES);
        let odd = (n % 2) as i64;
        let rows = n / 2 + 1;
        let cols = n.div_ceil(2);
        let nf = n as f64;
        let mut v = vec![0.0; rows * cols];
        fill_rows(&mut v, cols, |p, row| {
            let kk = 2 * p as i64 + odd;
            if kk >= n as i64 {
                return;
            }
            let c = kk as f64 / nf;
            let c2 = c * c;
            let half = (((n as i64 - kk) * (n as i64 + kk)) as f64).sqrt() / nf;
            // The nodes of every piece of the line, h on all of them at once,
            // then the sums of gauss_pieces in its order.
            let mut spans = Vec::with_capacity(cols);
            let mut u = Vec::with_capacity(cols * EDGE_NODES);
            for q in 0..cols {
                let m = 2 * q as i64 - odd;
                let lo = (m as f64 / nf).max(-half);
                let hi = ((m + 2) as f64 / nf).min(half);
                if hi > lo {
                    let (pieces, step) = split(lo, hi);
                    for piece in 0..pieces {
                        let mid = lo + (piece as f64 + 0.5) * step;
                        u.extend(x.iter().map(|xi| {
                            let t = mid + 0.5 * step * xi;
                            c2 + t * t
                        }));
                    }
                    spans.push((q, pieces, step));
                }
            }
            let mut f = vec![0.0; u.len()];
            k.h_many(&u, &mut f);
            let mut f = f.chunks_exact(EDGE_NODES);
            for (q, pieces, step) in spans {
                let mut total = 0.0;
                for _ in 0..pieces {
                    let fs = f.next().expect("one chunk per piece");
                    let mut s = 0.0;
                    for (wi, fi) in w.iter().zip(fs) {
                        s += wi * fi;
                    }
                    total += s * (0.5 * step);
                }
                row[q] = total;
            }
        });
        Self { n, cols, v }
    }

    /// The integral of `h` along the line `|c| = line / n` over
    /// `[start, start + 2] / n`.
    #[inline]
    fn get(&self, line: i64, start: i64) -> f64 {
        let m = if start >= -1 { start } else { -start - 2 };
        let p = (line.unsigned_abs() >> 1) as usize;
        let q = ((m + 1) >> 1) as usize;
        debug_assert!(p <= self.n / 2 && q < self.cols);
        self.v[p * self.cols + q]
    }

    /// Green's-theorem solid angle of a texel (rim arc included).
    fn omega(&self, cell: Cell, place: Place) -> f64 {
        green_omega(self.n, cell, place, |line, start| self.get(line, start))
    }
}

/// Green's-theorem solid angle of a texel (rim arc included), with `edge(line,
/// start)` the integral of `h` along the line `|c| = line / n` over
/// `[start, start + 2] / n`.
fn green_omega(n: usize, cell: Cell, place: Place, edge: impl Fn(i64, i64) -> f64) -> f64 {
    let Cell { xa, ya } = cell;
    let (xb, yb) = (xa + 2, ya + 2);
    let edges = xb as f64 * edge(xb, ya) - xa as f64 * edge(xa, ya) + yb as f64 * edge(yb, xa)
        - ya as f64 * edge(ya, xa);
    let mut om = edges / n as f64;
    if place == Place::Rim {
        let s = |a: i64| a as f64 / n as f64;
        // G(1) = 2 for both maps (module notes).
        om += 2.0 * rim_arc(s(xa), s(xb), s(ya), s(yb));
    }
    om.max(0.0)
}

/// One entry of `EdgeTable` (the tests' table) computed alone, in the same arithmetic (the
/// same bits: [`Kernel::h`] is [`Kernel::h_many`] lane by lane), for the
/// few texels the rim cuts when the inside ones take [`CellRule`].
fn edge_integral(n: usize, k: &Kernel, (x, w): (&[f64], &[f64]), line: i64, start: i64) -> f64 {
    let kk = line.abs();
    if kk >= n as i64 {
        return 0.0;
    }
    let m = if start >= -1 { start } else { -start - 2 };
    let nf = n as f64;
    let c = kk as f64 / nf;
    let c2 = c * c;
    let half = (((n as i64 - kk) * (n as i64 + kk)) as f64).sqrt() / nf;
    let lo = (m as f64 / nf).max(-half);
    let hi = ((m + 2) as f64 / nf).min(half);
    if hi <= lo {
        return 0.0;
    }
    gauss_pieces(lo, hi, x, w, |t| k.h(c2 + t * t))
}

/// The pieces of `[lo, hi]` (at most `1 / PIECES_PER_UNIT` long) and their length.
fn split(lo: f64, hi: f64) -> (usize, f64) {
    let pieces = ((hi - lo) * PIECES_PER_UNIT).ceil().max(1.0) as usize;
    (pieces, (hi - lo) / pieces as f64)
}

/// Gauss-Legendre on `[lo, hi]` split as `EdgeTable` splits an edge, the
/// same arithmetic with any rule (for [`edge_integral`] and the tests).
fn gauss_pieces(lo: f64, hi: f64, x: &[f64], w: &[f64], f: impl Fn(f64) -> f64) -> f64 {
    let (pieces, step) = split(lo, hi);
    let mut total = 0.0;
    for piece in 0..pieces {
        let mid = lo + (piece as f64 + 0.5) * step;
        let mut s = 0.0;
        for (xi, wi) in x.iter().zip(w) {
            s += wi * f(mid + 0.5 * step * xi);
        }
        total += s * (0.5 * step);
    }
    total
}

/// Fills `out` by rows of `len` (`f(row index, row)`), in parallel with the
/// `parallel` feature; every entry is computed alone, so the result does not
/// depend on the thread count.
pub(super) fn fill_rows<T: Send>(out: &mut [T], len: usize, f: impl Fn(usize, &mut [T]) + Sync) {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        out.par_chunks_mut(len.max(1))
            .enumerate()
            .for_each(|(j, row)| f(j, row));
    }
    #[cfg(not(feature = "parallel"))]
    out.chunks_mut(len.max(1))
        .enumerate()
        .for_each(|(j, row)| f(j, row));
}

/// The solid angles of the texels of the octant `0 <= Y <= X` (canonical
/// cells, [`Cell::canonical`]), `m x m` with `m = ceil(n / 2)`, indexed by
/// `((xa + 1) / 2, (ya + 1) / 2)`; every other texel is one of their mirror
/// images. The tests' reference for [`quadrant_row`] (the previous build).
#[cfg(test)]
pub(super) struct Octant {
    m: usize,
    omega: Vec<f64>,
}

#[cfg(test)]
impl Octant {
    /// The octant of an `n x n` map of `k`: inside texels by [`CellRule`]
    /// where its bound allows, else (and for the texels the rim cuts) by
    /// the edge integrals.
    pub fn new(n: usize, k: &Kernel) -> Self {
        match CellRule::new(n, k) {
            Some(rule) => Self::by_rule(n, k, &rule),
            None => Self::by_edges(n, &EdgeTable::new(n, k)),
        }
    }

    /// Every texel by the shared edge table.
    pub fn by_edges(n: usize, edges: &EdgeTable) -> Self {
        let m = n.div_ceil(2);
        let odd = (n % 2) as i64;
        let mut omega = vec![0.0; m * m];
        fill_rows(&mut omega, m, |ix, row| {
            for (iy, out) in row.iter_mut().enumerate().take(ix + 1) {
                let cell = Cell {
                    xa: 2 * ix as i64 - odd,
                    ya: 2 * iy as i64 - odd,
                };
                let place = cell.place(n);
                if place != Place::Outside {
                    *out = edges.omega(cell, place);
                }
            }
        });
        Self { m, omega }
    }

    /// Inside texels by `rule` (their centres' `u` and `X^2 Y^2`, a row at
    /// a time), rim texels by their own edge integrals.
    fn by_rule(n: usize, k: &Kernel, rule: &CellRule) -> Self {
        let m = n.div_ceil(2);
        let odd = (n % 2) as i64;
        let nf = n as f64;
        let (x, w) = gauss_legendre(EDGE_NODES);
        let mut omega = vec![0.0; m * m];
        fill_rows(&mut omega, m, |ix, row| {
            let cell = |iy: usize| Cell {
                xa: 2 * ix as i64 - odd,
                ya: 2 * iy as i64 - odd,
            };
            // Inside texels are a prefix of the row (0 <= Y <= X).
            let inside = (0..=ix)
                .take_while(|&iy| cell(iy).place(n) == Place::Inside)
                .count();
            let cx = (cell(0).xa + 1) as f64 / nf;
            let (mut u, mut xy2) = (Vec::with_capacity(inside), Vec::with_capacity(inside));
            for iy in 0..inside {
                let cy = (cell(iy).ya + 1) as f64 / nf;
                // (X^2)(Y^2): the same bits for a cell and its transpose
                // (quadrant_row evaluates both).
                u.push(cx * cx + cy * cy);
                xy2.push((cx * cx) * (cy * cy));
            }
            rule.omega_many(&u, &xy2, &mut row[..inside]);
            for (iy, out) in row.iter_mut().enumerate().take(ix + 1).skip(inside) {
                let c = cell(iy);
                let place = c.place(n);
                if place != Place::Outside {
                    let edge = |line, start| edge_integral(n, k, (&x, &w), line, start);
                    *out = green_omega(n, c, place, edge);
                }
            }
        });
        Self { m, omega }
    }

    #[inline]
    pub fn get(&self, cell: Cell) -> f64 {
        let c = cell.canonical();
        let (ix, iy) = (((c.xa + 1) >> 1) as usize, ((c.ya + 1) >> 1) as usize);
        self.omega[ix * self.m + iy]
    }
}

/// The solid angles of quadrant row `q` (the texels `X >= 0` of the image
/// rows `Y = +-(2 q + 1 - n % 2) / n`, from the centre out) into `out`,
/// computed where they are read instead of gathered from an `Octant`
/// (whose half below the diagonal is a transpose: a cache miss a texel):
/// the same bits as `Octant::get` (the tests' reference) for the same cells, the rule's `u` and
/// `X^2 Y^2` being symmetric in X and Y and the rim texels taking the edge
/// integrals of their canonical cell. Returns how many texels touch the
/// disc (a prefix) and how many of those the rim does not cut.
pub(super) fn quadrant_row(
    n: usize,
    q: usize,
    k: &Kernel,
    rule: Option<&CellRule>,
    out: &mut [f64],
) -> (usize, usize) {
    let odd = (n % 2) as i64;
    let nf = n as f64;
    let cell = |p: usize| Cell {
        xa: 2 * p as i64 - odd,
        ya: 2 * q as i64 - odd,
    };
    let m = n.div_ceil(2);
    let len = (0..m)
        .take_while(|&p| cell(p).place(n) != Place::Outside)
        .count();
    let inside = (0..len)
        .take_while(|&p| cell(p).place(n) == Place::Inside)
        .count();
    let mut done = 0;
    if let Some(rule) = rule {
        let cy = (cell(0).ya + 1) as f64 / nf;
        let y2 = cy * cy;
        let (u, xy2): (Vec<f64>, Vec<f64>) = (0..inside)
            .map(|p| {
                let cx = (cell(p).xa + 1) as f64 / nf;
                let x2 = cx * cx;
                (x2 + y2, x2 * y2)
            })
            .unzip();
        rule.omega_many(&u, &xy2, &mut out[..inside]);
        done = inside;
    }
    let (x, w) = gauss_legendre(EDGE_NODES);
    for (p, o) in out.iter_mut().enumerate().take(len).skip(done) {
        let c = cell(p).canonical();
        let edge = |line, start| edge_integral(n, k, (&x, &w), line, start);
        *o = green_omega(n, c, c.place(n), edge);
    }
    (len, inside)
}

/// The radial parts `(s, c)` of the centre directions of the octant's
/// texels (the direction of centre `(X, Y)` is `(s X, s Y, c)`, a function of
/// `X^2 + Y^2`), `m x m` indexed by `(|a| / 2, |b| / 2)` with `a, b` the
/// centre's coordinates in `1 / n`, first index the larger: one evaluation
/// of the map for eight texels. The tests' reference for the directions of
/// `disc_rows` (the previous build).
#[cfg(test)]
pub(super) struct Centres {
    m: usize,
    sc: Vec<(f64, f64)>,
}

#[cfg(test)]
impl Centres {
    pub fn new(n: usize, k: &Kernel) -> Self {
        let m = n.div_ceil(2);
        let n2 = (n * n) as f64;
        let odd = (n % 2) as i64;
        let mut sc = vec![(0.0, 0.0); m * m];
        fill_rows(&mut sc, m, |ia, row| {
            let a = 2 * ia as i64 + 1 - odd;
            let u: Vec<f64> = (0..=ia as i64)
                .map(|ib| {
                    let b = 2 * ib + 1 - odd;
                    (a * a + b * b) as f64 / n2
                })
                .collect();
            let (mut s, mut c) = (vec![0.0; u.len()], vec![0.0; u.len()]);
            k.radial_many(&u, &mut s, &mut c);
            for (out, sc) in row.iter_mut().zip(s.into_iter().zip(c)) {
                *out = sc;
            }
        });
        Self { m, sc }
    }

    /// The direction of the centre `(a, b) / n`.
    #[inline]
    pub fn dir(&self, a: i64, b: i64, nf: f64) -> [f64; 3] {
        let (ia, ib) = (
            (a.unsigned_abs() >> 1) as usize,
            (b.unsigned_abs() >> 1) as usize,
        );
        let (s, c) = self.sc[ia.max(ib) * self.m + ia.min(ib)];
        [s * (a as f64 / nf), s * (b as f64 / nf), c]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// `j`-th derivative at t = 1 of the majorant
    /// `sum_k pi^2k / (2k)! (1 + t^2)^(k-1)` of `h(c^2 + t^2)` (module notes):
    /// `(1 + t^2)^K = sum_i C(K, i) t^2i`, whose j-th derivative at 1 is
    /// `sum_i C(K, i) (2i)! / (2i - j)!`.
    fn majorant_derivative(j: usize) -> f64 {
        let mut total = 0.0;
        let mut a = 1.0; // pi^2k / (2k)!
        for k in 1..60usize {
            a *= PI * PI / ((2 * k - 1) * (2 * k)) as f64;
            let mut binom = 1.0; // C(k - 1, i)
            let mut inner = 0.0;
            for i in 0..k {
                if 2 * i >= j {
                    let falling: f64 = (0..j).map(|q| (2 * i - q) as f64).product();
                    inner += binom * falling;
                }
                binom = binom * (k - 1 - i) as f64 / (i + 1) as f64;
            }
            total += a * inner;
        }
        total
    }

    /// The Gauss-Legendre error bound of the edge integrals (module notes):
    /// `L^(2m+1) (m!)^4 / ((2m+1) ((2m)!)^3) max |f^(2m)|`.
    #[test]
    fn quadrature_error_bound() {
        let m = EDGE_NODES;
        let fact = |q: usize| (1..=q).map(|v| v as f64).product::<f64>();
        let c = fact(m).powi(4) / ((2 * m + 1) as f64 * fact(2 * m).powi(3));
        assert!((c * 2016000.0 - 1.0).abs() < 1e-12, "3-node constant");
        let d = majorant_derivative(2 * m);
        assert!(d > 1e3 && d < 2e3, "majorant {d}");
        let piece = 1.0 / PIECES_PER_UNIT;
        let bound = |l: f64| l.powi(2 * m as i32 + 1) * c * d;
        assert!(bound(piece) < 2e-16, "{}", bound(piece));
        assert!(bound(2.0 / 1000.0) < 1e-22, "{}", bound(2.0 / 1000.0));
        // The smallest interior texel of a 1000 x 1000 angular probe (next
        // to the rim, density ~ pi^2 (1 - r)) has about 5e-8 sr; its four
        // edges err by 4e-22 at most, 1e-14 relative.
    }

    /// The bound is not vacuous: a cruder rule (1 node, the midpoint) on
    /// the same piece misses the precise integral by more than its bound
    /// for 3 nodes, and 3 nodes meet theirs.
    #[test]
    fn three_nodes_meet_the_bound_on_a_steep_edge() {
        let k = Kernel::new(RadialMap::Angular);
        let (c2, lo, hi) = (0.25, 0.5, 0.5 + 1.0 / PIECES_PER_UNIT);
        let f = |t: f64| k.h(c2 + t * t);
        let (x40, w40) = gauss_legendre(40);
        let precise = gauss_pieces(lo, hi, &x40, &w40, f);
        let (x3, w3) = gauss_legendre(3);
        let (x1, w1) = gauss_legendre(1);
        let e3 = (gauss_pieces(lo, hi, &x3, &w3, f) - precise).abs();
        let e1 = (gauss_pieces(lo, hi, &x1, &w1, f) - precise).abs();
        assert!(e3 < 2e-16 + 1e-17, "3 nodes {e3}");
        assert!(e1 > 1e-9, "1 node {e1}");
    }

    /// The corrected midpoint rule for the inside texels against the edge
    /// integrals (each within 1e-22 sr of the exact value,
    /// `quadrature_error_bound`), texel by texel: within the rule's own
    /// bound (`disc_cells::bound`) plus the rounding of either side; the
    /// rim texels, computed by the
    /// same edge integrals one at a time, bit for bit. Even and odd sides
    /// just above the smallest the rule takes.
    #[test]
    fn inside_texels_by_the_rule_match_the_edge_integrals() {
        let k = Kernel::new(RadialMap::Angular);
        let b = k.g_series().expect("angular series");
        for n in [255, 256] {
            let rule = CellRule::new(n, &k).expect("the rule holds at this size");
            let fast = Octant::by_rule(n, &k, &rule);
            let table = EdgeTable::new(n, &k);
            let exact = Octant::by_edges(n, &table);
            let bnd = crate::layout::disc_cells::bound(&b, 1.0 / n as f64);
            let odd = (n % 2) as i64;
            let (mut sum_fast, mut sum_exact) = (0.0, 0.0);
            for ix in 0..fast.m {
                for iy in 0..=ix {
                    let cell = Cell {
                        xa: 2 * ix as i64 - odd,
                        ya: 2 * iy as i64 - odd,
                    };
                    let (f, e) = (fast.get(cell), exact.get(cell));
                    // Rounding: the Green sum cancels four terms up to
                    // ~n times the texel; each side rounds by a few eps of
                    // what it adds up.
                    let Cell { xa, ya } = cell;
                    let terms = [(xa + 2, ya), (xa, ya), (ya + 2, xa), (ya, xa)]
                        .iter()
                        .map(|&(l, st)| (l as f64 * table.get(l, st)).abs())
                        .sum::<f64>()
                        / n as f64;
                    let eps = f64::EPSILON;
                    match cell.place(n) {
                        Place::Inside => assert!(
                            (f - e).abs() <= bnd + 8.0 * eps * (terms + f),
                            "n {n} ({ix}, {iy}): {f} vs {e}, bound {bnd}"
                        ),
                        _ => assert_eq!(f.to_bits(), e.to_bits(), "n {n} ({ix}, {iy})"),
                    }
                    sum_fast += f;
                    sum_exact += e;
                }
            }
            // An octant's sum (each texel once): the rule's total error is
            // under SUM_BOUND by construction.
            assert!((sum_fast - sum_exact).abs() < 1e-11, "n {n}");
        }
    }

    #[test]
    fn texel_places_are_exact_at_the_rim() {
        // n = 5: texel (4, 2) spans X in [0.6, 1], Y in [-0.2, 0.2]: cut.
        assert!(Cell::new(5, 4, 2).place(5) == Place::Rim);
        // n = 2: the four texels are quarter discs cut by the rim.
        assert!(Cell::new(2, 0, 0).place(2) == Place::Rim);
        // n = 10: corner texel (0, 0), nearest point (-0.8, 0.8), r > 1.
        assert!(Cell::new(10, 0, 0).place(10) == Place::Outside);
        assert!(Cell::new(10, 5, 5).place(10) == Place::Inside);
    }
}
