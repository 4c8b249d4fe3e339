//! Projection of an environment map onto the nine basis functions
//! (RH2001 eq. 10, the "prefiltering" step):
//!
//! `L_lm = sum over texels of L(texel) Y_lm(direction) dOmega(texel)`,
//!
//! O(9 S) for S texels, accumulated in f64, multithreaded over rows with
//! rayon (feature `parallel`, on by default), no per-texel allocation.
//! Latlong maps take a separable fast path (the basis factors into a polar
//! part per row and cos/sin of phi per column, so each texel needs 5
//! multiply-adds per channel instead of 9 plus the basis).

use crate::basis::{self, BasisConsts, N_COEFFS};
use crate::coeffs::ShCoeffs;
use crate::error::Error;
use crate::image::ImageView;
use crate::layout::{EnvLayout, LatLong, Layout};

mod cube_row;
mod disc;
mod disc_lanes;
pub mod lanes;
mod stream;
pub use stream::StreamProjector;

/// One radiance sample of a custom layout.
#[derive(Clone, Copy, Debug)]
pub struct Sample {
    /// Unit direction in sh9's frame.
    pub dir: [f64; 3],
    /// Solid angle (sr) this sample stands for.
    pub solid_angle: f64,
    /// Linear RGB radiance.
    pub radiance: [f64; 3],
}

/// Running sums of `L * Y_lm * dOmega`.
#[derive(Clone, Copy, Debug, Default)]
pub struct Accumulator {
    sums: [[f64; 3]; N_COEFFS],
    solid_angle: f64,
    count: u64,
}

impl Accumulator {
    /// An empty accumulator: zero sums, no samples.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds one sample.
    #[inline(always)]
    pub fn add(&mut self, dir: [f64; 3], solid_angle: f64, radiance: [f64; 3]) {
        let y = basis::eval(dir);
        for (s, yi) in self.sums.iter_mut().zip(y.iter()) {
            let w = yi * solid_angle;
            s[0] += w * radiance[0];
            s[1] += w * radiance[1];
            s[2] += w * radiance[2];
        }
        self.solid_angle += solid_angle;
        self.count += 1;
    }

    /// Combines two partial sums.
    pub fn merge(mut self, other: Self) -> Self {
        for (a, b) in self.sums.iter_mut().zip(other.sums.iter()) {
            for ch in 0..3 {
                a[ch] += b[ch];
            }
        }
        self.solid_angle += other.solid_angle;
        self.count += other.count;
        self
    }

    /// Total solid angle added (4 pi for a whole sphere).
    pub fn solid_angle(&self) -> f64 {
        self.solid_angle
    }

    /// Number of samples added.
    pub fn count(&self) -> u64 {
        self.count
    }

    /// The raw L_lm.
    pub fn coeffs(&self) -> ShCoeffs {
        ShCoeffs { c: self.sums }
    }
}

/// Result of projecting a map.
#[derive(Clone, Copy, Debug)]
pub struct Projection {
    /// Raw L_lm (RH2001 eq. 10) in input radiance units times sr.
    pub coeffs: ShCoeffs,
    /// Sum of the solid angles of the texels that took part (4 pi).
    pub solid_angle_sum: f64,
}

/// Projects `img` (laid out as `layout`) onto the nine basis functions.
///
/// # Errors
/// [`Error::ImageLayoutMismatch`] when the image and layout sizes differ.
pub fn project(img: &ImageView, layout: &EnvLayout) -> Result<ShCoeffs, Error> {
    project_detailed(img, layout).map(|p| p.coeffs)
}

/// [`project`], also returning the solid-angle sum.
///
/// # Errors
/// [`Error::ImageLayoutMismatch`] when the image and layout sizes differ.
pub fn project_detailed(img: &ImageView, layout: &EnvLayout) -> Result<Projection, Error> {
    Error::check_image_layout(img, layout)?;
    let acc = rows_reduce(img.height, |y| row_sum(layout, img.row(y), y));
    Ok(Projection {
        coeffs: acc.coeffs(),
        solid_angle_sum: acc.solid_angle(),
    })
}

/// [`project_detailed`] with every product and sum in f64 (no f32 lanes):
/// the reference the f32-lane kernels' error bound ([`lanes`]) is proved
/// against; slower than the f32 lanes.
///
/// # Errors
/// [`Error::ImageLayoutMismatch`] when the image and layout sizes differ.
pub fn project_f64(img: &ImageView, layout: &EnvLayout) -> Result<Projection, Error> {
    Error::check_image_layout(img, layout)?;
    let acc = rows_reduce(img.height, |y| row_sum_f64(layout, img.row(y), y));
    Ok(Projection {
        coeffs: acc.coeffs(),
        solid_angle_sum: acc.solid_angle(),
    })
}

/// The sums of row `y` of an image laid out as `layout` (`row`: its
/// `3 * width` floats): the one per-row kernel of [`project_detailed`] and
/// [`StreamProjector`], so both give the same bits. Latlong and cube rows
/// go through the f32-lane kernels ([`lanes`]), disc rows through
/// [`disc_lanes`].
pub(crate) fn row_sum(layout: &EnvLayout, row: &[f32], y: usize) -> Accumulator {
    match layout {
        EnvLayout::LatLong(ll) => {
            let cols = ll.column_integrals();
            let exact = [
                &cols.cos[..],
                &cols.sin[..],
                &cols.cos2[..],
                &cols.sincos[..],
            ];
            if lanes::from_memory(ll.width(), ll.height()) {
                lanes::touch_lines(row);
            }
            let mut s = lanes::latlong_sums(row, ll.column_lanes(), exact);
            for ch in 0..3 {
                s[0][ch] *= cols.dphi;
            }
            latlong_row(s, ll, y)
        }
        EnvLayout::Cube(c) => cube_row::cube_row(row, c, y),
        EnvLayout::Angular(d) | EnvLayout::MirrorBall(d) => disc_lanes::disc_row_lanes(row, d, y),
    }
}

/// The all-f64 per-row kernel of [`project_f64`].
fn row_sum_f64(layout: &EnvLayout, row: &[f32], y: usize) -> Accumulator {
    match layout {
        EnvLayout::LatLong(ll) => latlong_row(column_sums(row, ll.column_integrals()), ll, y),
        EnvLayout::Angular(d) | EnvLayout::MirrorBall(d) => disc::disc_row(row, d, y),
        EnvLayout::Cube(c) => {
            let mut acc = Accumulator::new();
            c.visit_row(y, |x, d, w| {
                let p = &row[3 * x..3 * x + 3];
                acc.add(d, w, [p[0] as f64, p[1] as f64, p[2] as f64]);
            });
            acc
        }
    }
}

/// Projects any layout through the generic per-texel path (no fast path);
/// exposed for tests and benchmarks.
pub fn project_generic(img: &ImageView, layout: &(impl Layout + ?Sized)) -> Projection {
    let acc = rows_reduce(img.height, |y| generic_row(img, layout, y));
    Projection {
        coeffs: acc.coeffs(),
        solid_angle_sum: acc.solid_angle(),
    }
}

/// Sums over one latlong row of `L` times the column integrals of
/// `1, cos, sin, cos^2, sin cos` (`s[k][channel]`), all in f64 (the
/// [`project_f64`] kernel; [`lanes::latlong_sums`] is the f32-lane one). Two columns per step with
/// separate accumulators: independent dependency chains the compiler can
/// pair into SIMD lanes (measured 2x faster than one column per step).
#[inline]
fn column_sums(row: &[f32], cols: &crate::layout::latlong::ColumnIntegrals) -> [[f64; 3]; 5] {
    let n = cols.cos.len();
    let (c, sn, cc, sc) = (
        &cols.cos[..n],
        &cols.sin[..n],
        &cols.cos2[..n],
        &cols.sincos[..n],
    );
    let row = &row[..3 * n];
    let mut a = [[0.0f64; 3]; 5];
    let mut b = [[0.0f64; 3]; 5];
    for i in 0..n / 2 {
        let p = &row[6 * i..6 * i + 6];
        let (j0, j1) = (2 * i, 2 * i + 1);
        for ch in 0..3 {
            let v0 = p[ch] as f64;
            let v1 = p[3 + ch] as f64;
            a[0][ch] += v0;
            b[0][ch] += v1;
            a[1][ch] += v0 * c[j0];
            b[1][ch] += v1 * c[j1];
            a[2][ch] += v0 * sn[j0];
            b[2][ch] += v1 * sn[j1];
            a[3][ch] += v0 * cc[j0];
            b[3][ch] += v1 * cc[j1];
            a[4][ch] += v0 * sc[j0];
            b[4][ch] += v1 * sc[j1];
        }
    }
    if n % 2 == 1 {
        let j = n - 1;
        let p = &row[3 * j..3 * j + 3];
        for ch in 0..3 {
            let v = p[ch] as f64;
            a[0][ch] += v;
            a[1][ch] += v * c[j];
            a[2][ch] += v * sn[j];
            a[3][ch] += v * cc[j];
            a[4][ch] += v * sc[j];
        }
    }
    for k in 0..5 {
        for ch in 0..3 {
            a[k][ch] += b[k][ch];
        }
    }
    // The integral of 1 over a column is the same 2 pi / W for all columns.
    for ch in 0..3 {
        a[0][ch] *= cols.dphi;
    }
    a
}

/// Projects a stream of samples (for custom layouts).
pub fn project_samples(samples: impl IntoIterator<Item = Sample>) -> ShCoeffs {
    let mut acc = Accumulator::new();
    for s in samples {
        acc.add(s.dir, s.solid_angle, s.radiance);
    }
    acc.coeffs()
}

/// Rows per task. Fixed (not derived from the thread count) so that the
/// summation order, and hence every bit of the result, is the same on any
/// number of threads and from run to run: partial sums of fixed row blocks
/// are merged in row order.
pub(crate) const ROWS_PER_TASK: usize = 16;

fn rows_reduce(h: usize, f: impl Fn(usize) -> Accumulator + Sync) -> Accumulator {
    rows_reduce_with(h, f, Accumulator::new, Accumulator::merge)
}

/// Sums `f(y)` over rows `0..h` with `merge`, starting from `zero()`: fixed
/// blocks of [`ROWS_PER_TASK`] rows summed in order, the blocks (in
/// parallel with the `parallel` feature) merged in order, so the result is
/// the same bits on any thread count. Shared with [`crate::sh::project`].
#[cfg(feature = "parallel")]
pub(crate) fn rows_reduce_with<T: Send>(
    h: usize,
    f: impl Fn(usize) -> T + Sync,
    zero: impl Fn() -> T + Sync,
    merge: impl Fn(T, T) -> T + Sync,
) -> T {
    use rayon::prelude::*;
    // One block per task: rayon's adaptive split leaves a thread with a
    // quarter of the rows it cannot split again unless stolen, so rows of
    // unequal work (the middle band of a cross has three faces, a disc's
    // middle rows its longest chords) left two threads at 1.5x one.
    let blocks: Vec<T> = (0..h.div_ceil(ROWS_PER_TASK))
        .into_par_iter()
        .with_max_len(1)
        .map(|b| block_sum(b, h, &f, &zero, &merge))
        .collect();
    blocks.into_iter().fold(zero(), &merge)
}

#[cfg(not(feature = "parallel"))]
pub(crate) fn rows_reduce_with<T>(
    h: usize,
    f: impl Fn(usize) -> T,
    zero: impl Fn() -> T,
    merge: impl Fn(T, T) -> T,
) -> T {
    (0..h.div_ceil(ROWS_PER_TASK))
        .map(|b| block_sum(b, h, &f, &zero, &merge))
        .fold(zero(), &merge)
}

/// Rows `[b * ROWS_PER_TASK, ...)` summed in order.
pub(crate) fn block_sum<T>(
    b: usize,
    h: usize,
    f: impl Fn(usize) -> T,
    zero: impl Fn() -> T,
    merge: impl Fn(T, T) -> T,
) -> T {
    let end = ((b + 1) * ROWS_PER_TASK).min(h);
    (b * ROWS_PER_TASK..end).map(f).fold(zero(), merge)
}

fn generic_row(img: &ImageView, layout: &(impl Layout + ?Sized), y: usize) -> Accumulator {
    let row = img.row(y);
    let mut acc = Accumulator::new();
    layout.for_each_in_row(y, &mut |x, d, w| {
        let p = &row[3 * x..3 * x + 3];
        acc.add(d, w, [p[0] as f64, p[1] as f64, p[2] as f64]);
    });
    acc
}

/// One latlong row through the separable form, with the exact integrals of
/// the basis over each texel's footprint. With `d = (st sp, ct, st cp)` the
/// basis factors into polar and azimuthal parts (k = basis constants):
/// `Y00 = k00`, `Y1-1 = k1 ct`, `Y10 = k1 st cp`, `Y11 = k1 st sp`,
/// `Y2-2 = k2m st ct sp`, `Y2-1 = k2m st ct cp`, `Y20 = k20 (3 st^2 cp^2 - 1)`,
/// `Y21 = k2m st^2 sp cp`, `Y22 = k22 (st^2 (1 - cp^2) - ct^2)`.
/// The row needs the sums over columns of `L` times the column integrals of
/// `1, cp, sp, cp^2, sp cp` (`s`, 5 multiply-adds per channel and texel),
/// then the row's polar integrals ([`crate::layout::latlong::RowIntegrals`]).
fn latlong_row(s: [[f64; 3]; 5], ll: &LatLong, y: usize) -> Accumulator {
    let k: BasisConsts = basis::consts();
    let p = ll.row_integrals(y);
    let mut acc = Accumulator::new();
    for ch in 0..3 {
        let [s1, sc, ss, scc, ssc] = [s[0][ch], s[1][ch], s[2][ch], s[3][ch], s[4][ch]];
        acc.sums[0][ch] = k.k00 * p.p1 * s1;
        acc.sums[1][ch] = k.k1 * p.pc * s1;
        acc.sums[2][ch] = k.k1 * p.ps * sc;
        acc.sums[3][ch] = k.k1 * p.ps * ss;
        acc.sums[4][ch] = k.k2m * p.psc * ss;
        acc.sums[5][ch] = k.k2m * p.psc * sc;
        acc.sums[6][ch] = k.k20 * (3.0 * p.pss * scc - p.p1 * s1);
        acc.sums[7][ch] = k.k2m * p.pss * ssc;
        acc.sums[8][ch] = k.k22 * (p.pss * (s1 - scc) - p.pcc * s1);
    }
    acc.solid_angle = p.p1 * 2.0 * std::f64::consts::PI;
    acc.count = ll.width() as u64;
    acc
}
