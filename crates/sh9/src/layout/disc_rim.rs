//! The rim of a disc layout: the length of the rim inside a texel (the arc
//! term of [`super::disc_tables`]' Green's sum) and the representative
//! direction of each texel the rim cuts.

use super::disc_tables::{fill_rows, Cell, Place};
use super::radial::Kernel;

/// Subsamples per side for the mean direction of a rim texel.
const RIM_SUB: usize = 16;

/// Representative directions of the texels the rim cuts: the normalised
/// solid-angle-weighted mean direction over the part of the texel inside
/// the disc (16 x 16 subsamples). The centre of such a texel may lie outside
/// the disc, and near the rim of an angular probe the map is so compressed
/// that the centre point misrepresents the texel. Computed for the quadrant
/// `X >= 0, Y >= 0` only; the other three are its mirror images (the sign of
/// X or Y flips, the maps being radial).
pub(super) struct RimDirs {
    n: usize,
    /// Per row of the top half, the `(column, direction)` of its rim texels
    /// in the right half, sorted by column.
    rows: Vec<Vec<(usize, [f64; 3])>>,
}

impl RimDirs {
    pub fn new(n: usize, k: &Kernel) -> Self {
        let mut rows = vec![Vec::new(); n.div_ceil(2)];
        fill_rows(&mut rows, 1, |j, slot| {
            // From the right edge inwards: past the rim texels every texel
            // of the row is inside.
            for i in (n / 2..n).rev() {
                let cell = Cell::new(n, i, j);
                match cell.place(n) {
                    Place::Inside => break,
                    Place::Outside => {}
                    Place::Rim => {
                        if let Some(d) = mean_direction(n, cell, k) {
                            slot[0].push((i, d));
                        }
                    }
                }
            }
            slot[0].reverse(); // sorted by column
        });
        Self { n, rows }
    }

    /// The rim direction of texel `(i, j)`, from its quadrant image.
    pub fn get(&self, i: usize, j: usize) -> [f64; 3] {
        let (iq, jq) = (i.max(self.n - 1 - i), j.min(self.n - 1 - j));
        let row = &self.rows[jq];
        let Ok(at) = row.binary_search_by_key(&iq, |e| e.0) else {
            return [0.0, 0.0, -1.0];
        };
        let mut d = row[at].1;
        if iq != i {
            d[0] = -d[0];
        }
        if jq != j {
            d[1] = -d[1];
        }
        d
    }
}

fn mean_direction(n: usize, cell: Cell, k: &Kernel) -> Option<[f64; 3]> {
    let s = 2.0 / n as f64;
    let (xa, ya) = (cell.xa as f64 / n as f64, cell.ya as f64 / n as f64);
    let mut acc = [0.0f64; 3];
    // A row of subsamples at a time through the batched map (the bits of
    // Kernel::g and Kernel::dir per subsample), summed in the same order.
    let (mut xs, mut us) = ([0.0; RIM_SUB], [0.0; RIM_SUB]);
    let (mut rs, mut rc) = ([0.0; RIM_SUB], [0.0; RIM_SUB]);
    for sj in 0..RIM_SUB {
        let yy = ya + (sj as f64 + 0.5) * s / RIM_SUB as f64;
        let mut len = 0;
        for si in 0..RIM_SUB {
            let xx = xa + (si as f64 + 0.5) * s / RIM_SUB as f64;
            let u = xx * xx + yy * yy;
            if u < 1.0 {
                (xs[len], us[len]) = (xx, u);
                len += 1;
            }
        }
        k.radial_many(&us[..len], &mut rs[..len], &mut rc[..len]);
        for i in 0..len {
            let g = k.g_from_radial(rs[i]);
            let d = [rs[i] * xs[i], rs[i] * yy, rc[i]];
            for c in 0..3 {
                acc[c] += g * d[c];
            }
        }
    }
    let len = (acc[0] * acc[0] + acc[1] * acc[1] + acc[2] * acc[2]).sqrt();
    (len > 0.0).then(|| [acc[0] / len, acc[1] / len, acc[2] / len])
}

/// Length (in radians) of the unit circle inside the rectangle
/// `[xa, xb] x [ya, yb]`.
pub(super) fn rim_arc(xa: f64, xb: f64, ya: f64, yb: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let corners = [(xa, ya), (xa, yb), (xb, ya), (xb, yb)];
    if corners.iter().all(|&(x, y)| x * x + y * y < 1.0) {
        return 0.0;
    }
    let mut ang: Vec<f64> = Vec::with_capacity(10);
    for x in [xa, xb] {
        if x.abs() <= 1.0 {
            let a = x.acos();
            ang.push(a);
            ang.push(TAU - a);
        }
    }
    for y in [ya, yb] {
        if y.abs() <= 1.0 {
            let a = y.asin();
            ang.push(a.rem_euclid(TAU));
            ang.push((PI - a).rem_euclid(TAU));
        }
    }
    ang.push(0.0);
    ang.push(TAU);
    ang.sort_by(f64::total_cmp);
    let mut arc = 0.0;
    for w in ang.windows(2) {
        let (a, b) = (w[0], w[1]);
        if b - a <= 0.0 {
            continue;
        }
        let (s, c) = (0.5 * (a + b)).sin_cos();
        if c >= xa && c <= xb && s >= ya && s <= yb {
            arc += b - a;
        }
    }
    arc
}
