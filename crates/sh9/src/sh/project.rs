//! Projection of an environment map onto `N` bands (RH2001 eq. 10 with any
//! number of bands): `L_lm = sum over texels of L Y_lm dOmega`, with the
//! same exact texel solid angles and layout tables as the nine-coefficient
//! projection ([`crate::projection`]).
//!
//! - **l <= 2** always comes from the nine-coefficient fast path, so the
//!   first nine of any `N` are today's nine bit for bit.
//! - **l >= 3**, latlong: the basis integrated exactly over each texel
//!   (the private `sh::latlong` module): per texel `2N - 1` multiply-adds per channel (the
//!   column sums of the azimuthal integrals), then `O(N^2)` per row.
//! - **l >= 3**, other layouts: the basis by recurrence
//!   ([`super::basis`]) at each texel's direction, `O(N^2)` per texel.
//!
//! Rows are summed in fixed blocks merged in order (as the nine-coefficient
//! path), so the result is the same bits on any thread count.

use super::basis::{Basis, LANES};
use super::latlong::{LatLongTables, PRIMED_TO_PROBE};
use super::legendre::tri_len;
use super::{check_bands, n_coeffs, rotate, BandsError, ShN};
use crate::image::ImageView;
use crate::layout::{DiscLayout, EnvLayout, Layout};
use crate::projection::{project_detailed, rows_reduce_with};

type Sums = Vec<[f64; 3]>;

fn merge(mut a: Sums, b: Sums) -> Sums {
    for (x, y) in a.iter_mut().zip(b.iter()) {
        for ch in 0..3 {
            x[ch] += y[ch];
        }
    }
    a
}

fn check_size(img: &ImageView, layout: &EnvLayout) -> Result<(), BandsError> {
    if img.width != layout.width() || img.height != layout.height() {
        return Err(BandsError::SizeMismatch {
            layout: layout.kind().name(),
            image: (img.width, img.height),
            expected: (layout.width(), layout.height()),
        });
    }
    Ok(())
}

/// Projects `img` onto `bands` bands: raw `L_lm` in storage order.
/// `bands <= 3` is the nine-coefficient projection truncated, bit for bit.
///
/// # Errors
/// [`BandsError::OutOfRange`] for a band count outside 1 ..=
/// [`super::MAX_BANDS`]; [`BandsError::SizeMismatch`] when `img` is not
/// the size of `layout`.
pub fn project(img: &ImageView, layout: &EnvLayout, bands: usize) -> Result<ShN, BandsError> {
    check_bands(bands)?;
    check_size(img, layout)?;
    let nine = project_detailed(img, layout)
        .map_err(|_| BandsError::SizeMismatch {
            layout: layout.kind().name(),
            image: (img.width, img.height),
            expected: (layout.width(), layout.height()),
        })?
        .coeffs;
    let mut out = ShN::from_nine(&nine).with_bands(bands)?;
    if bands > 3 {
        let high = project_bands(img, layout, bands, 3);
        out.c[9..].copy_from_slice(&high.c[9..]);
    }
    Ok(out)
}

/// Every band, l <= 2 included, through the general machinery (no
/// nine-coefficient fast path): for tests and benchmarks.
///
/// # Errors
/// As [`project`].
pub fn project_generic(
    img: &ImageView,
    layout: &EnvLayout,
    bands: usize,
) -> Result<ShN, BandsError> {
    check_bands(bands)?;
    check_size(img, layout)?;
    Ok(project_bands(img, layout, bands, 0))
}

/// Bands `lo..bands` (lower ones left zero).
fn project_bands(img: &ImageView, layout: &EnvLayout, bands: usize, lo: usize) -> ShN {
    let n = n_coeffs(bands);
    let zero = || vec![[0.0f64; 3]; n];
    let sums = match layout {
        EnvLayout::LatLong(_) => {
            let t = LatLongTables::new(img.width, img.height, bands);
            let primed = rows_reduce_with(img.height, |y| latlong_row(img, &t, y, lo), zero, merge);
            let primed = ShN::from_rows(primed).expect("bands checked");
            return rotate::rotate(&primed, &PRIMED_TO_PROBE);
        }
        EnvLayout::Angular(d) | EnvLayout::MirrorBall(d) => {
            let basis = Basis::new(bands);
            rows_reduce_with(img.height, |y| disc_row(img, d, y, &basis, lo), zero, merge)
        }
        EnvLayout::Cube(c) => {
            let basis = Basis::new(bands);
            rows_reduce_with(
                img.height,
                |y| {
                    let mut acc = TexelAcc::new(&basis, lo);
                    let row = img.row(y);
                    c.visit_row(y, |x, d, w| acc.add(d, w, &row[3 * x..3 * x + 3]));
                    acc.finish()
                },
                zero,
                merge,
            )
        }
    };
    ShN::from_rows(sums).expect("bands checked")
}

/// Per-texel accumulation of `L Y_lm dOmega` for degrees `l >= lo`, in
/// batches of [`LANES`] texels ([`Basis::accumulate`]); [`TexelAcc::finish`]
/// adds the last, short batch. Texels are batched in row order, so the
/// sums do not depend on the thread count.
struct TexelAcc<'a> {
    basis: &'a Basis,
    lo: usize,
    dirs: [[f64; 3]; LANES],
    weights: [[f64; 3]; LANES],
    len: usize,
    sums: Sums,
}

impl<'a> TexelAcc<'a> {
    fn new(basis: &'a Basis, lo: usize) -> Self {
        Self {
            basis,
            lo,
            dirs: [[0.0, 0.0, 1.0]; LANES],
            weights: [[0.0; 3]; LANES],
            len: 0,
            sums: vec![[0.0; 3]; n_coeffs(basis.bands())],
        }
    }

    #[inline(always)]
    fn add(&mut self, d: [f64; 3], w: f64, p: &[f32]) {
        self.dirs[self.len] = d;
        self.weights[self.len] = [w * p[0] as f64, w * p[1] as f64, w * p[2] as f64];
        self.len += 1;
        if self.len == LANES {
            self.flush();
        }
    }

    fn flush(&mut self) {
        // Unused lanes weigh zero (and point at +z: any unit vector).
        for k in self.len..LANES {
            self.dirs[k] = [0.0, 0.0, 1.0];
            self.weights[k] = [0.0; 3];
        }
        self.basis
            .accumulate(&self.dirs, &self.weights, self.lo, &mut self.sums);
        self.len = 0;
    }

    fn finish(mut self) -> Sums {
        if self.len > 0 {
            self.flush();
        }
        self.sums
    }
}

/// One row of a disc layout from its direction and solid-angle tables.
fn disc_row(img: &ImageView, disc: &DiscLayout, y: usize, basis: &Basis, lo: usize) -> Sums {
    let mut acc = TexelAcc::new(basis, lo);
    let row = img.row(y);
    disc.visit_row(y, |x, d, w| {
        acc.add(
            [d[0] as f64, d[1] as f64, d[2] as f64],
            w,
            &row[3 * x..3 * x + 3],
        );
    });
    acc.finish()
}

/// One latlong row in the primed frame (see [`super::latlong`]): the column
/// sums `S_k = sum_x L(x) integral trig_k over column x`, then
/// `L'_{l,+-m} = Jn_l^m S_{cos/sin m}`.
fn latlong_row(img: &ImageView, t: &LatLongTables, y: usize, lo: usize) -> Sums {
    let bands = t.bands;
    let k = 2 * bands - 1;
    let mut s = vec![[0.0f64; 3]; k];
    for (p, c) in img.row(y).chunks_exact(3).zip(t.cols.chunks_exact(k)) {
        let v = [p[0] as f64, p[1] as f64, p[2] as f64];
        for (sk, ck) in s.iter_mut().zip(c.iter()) {
            sk[0] += v[0] * ck;
            sk[1] += v[1] * ck;
            sk[2] += v[2] * ck;
        }
    }
    let j = t.row(y);
    debug_assert_eq!(j.len(), tri_len(bands));
    let mut out = vec![[0.0f64; 3]; n_coeffs(bands)];
    for l in lo..bands {
        for m in 0..=l {
            let jl = j[l * (l + 1) / 2 + m];
            let base = (l * (l + 1)) as i64;
            if m == 0 {
                out[base as usize] = s[0].map(|v| jl * v);
            } else {
                let mi = m as i64;
                out[(base + mi) as usize] = s[2 * m - 1].map(|v| jl * v);
                out[(base - mi) as usize] = s[2 * m].map(|v| jl * v);
            }
        }
    }
    out
}
