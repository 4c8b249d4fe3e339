//! The direct brute-force sum, texel by texel (every input layout): cost
//! O(T S) for T normals and S input texels.
//!
//! Layout of the work: the texels are precomputed once as
//! `w_t = l_t dOmega_t` and `L_t` in chunks of [`LANES`] (structure of arrays
//! inside a chunk), so the inner loop per texel is one dot product, one max
//! and three multiply-adds, over fixed-size arrays the compiler vectorises.
//! Each task takes [`NORMALS_PER_TASK`] normals and walks the texels in
//! blocks of [`CHUNKS_PER_BLOCK`] chunks, so a block is read from L1/L2
//! cache once per normal of the task rather than from memory.
//!
//! Precision: the stored `w_t` and `L_t` are `f32` (`L_t` is `f32` in the
//! input image anyway); a product `max(n.w, 0) L` is formed in `f32`,
//! partial sums run in `f32` per lane over one block (at most
//! `CHUNKS_PER_BLOCK` terms) and lanes and blocks are added in `f64`. With
//! non-negative radiance every term is non-negative, so the rounding error
//! of E is below about `(4 + CHUNKS_PER_BLOCK) * 2^-24 = 4e-6` of
//! `sum L dOmega` (each term carries a relative error of at most that). The
//! test `f32_kernel_matches_f64_double_loop` checks it against a plain `f64`
//! double loop. The `f64` variant ([`irradiance_at_f64`]) is kept for
//! tests and for the benchmark that measured the choice (2.5x slower; see
//! docs/irradiance.md).

use super::Cancelled;
use crate::error::Error;
use crate::image::ImageView;
use crate::layout::{EnvLayout, Layout};
use std::ops::{Add, Mul};

/// Texels per chunk: the width of the per-lane accumulators. 16 `f32`
/// lanes (four SSE registers per array) measured fastest on x86-64 with
/// the baseline target (0.44 ns per texel-normal pair and core, against
/// 0.9 for 8 lanes and 1.0 for 4; see docs/irradiance.md).
pub const LANES: usize = 16;
/// Chunks per cache block: 64 chunks x 16 texels x 6 f32 = 24 KiB, in L1.
pub const CHUNKS_PER_BLOCK: usize = 64;
/// Normals per parallel task (and per progress step).
pub const NORMALS_PER_TASK: usize = 16;

/// The float type of the precomputed texels.
pub trait Real:
    Copy + Send + Sync + Default + Add<Output = Self> + Mul<Output = Self> + PartialOrd
{
    /// `v` rounded to this type.
    fn from_f64(v: f64) -> Self;
    /// The value widened (exactly) to `f64`.
    fn to_f64(self) -> f64;
}

impl Real for f32 {
    #[inline(always)]
    fn from_f64(v: f64) -> Self {
        v as f32
    }
    #[inline(always)]
    fn to_f64(self) -> f64 {
        self as f64
    }
}

impl Real for f64 {
    #[inline(always)]
    fn from_f64(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn to_f64(self) -> f64 {
        self
    }
}

/// [`LANES`] texels: `w[axis][lane] = l * dOmega`, `l[channel][lane] = L`.
#[derive(Clone, Copy, Debug, Default)]
pub struct Chunk<T> {
    /// `w[axis][lane]`: the texel-centre direction times its solid angle (sr).
    pub w: [[T; LANES]; 3],
    /// `l[channel][lane]`: the texel's radiance (input units).
    pub l: [[T; LANES]; 3],
}

/// The input map, precomputed for the brute-force sum. Padding lanes of the
/// last chunk are zero (they add nothing).
#[derive(Clone, Debug)]
pub struct Texels<T> {
    chunks: Vec<Chunk<T>>,
    count: usize,
    solid_angle_sum: f64,
}

impl<T: Real> Texels<T> {
    /// Every texel of `img` with a non-zero solid angle.
    ///
    /// # Errors
    /// [`Error::ImageLayoutMismatch`] when the image and layout sizes differ.
    pub fn from_image(img: &ImageView, layout: &EnvLayout) -> Result<Self, Error> {
        Error::check_image_layout(img, layout)?;
        let mut b = Builder::default();
        for y in 0..img.height {
            let row = img.row(y);
            layout.for_each_in_row(y, &mut |x, d, w| {
                let p = &row[3 * x..3 * x + 3];
                b.push(d, w, [p[0] as f64, p[1] as f64, p[2] as f64]);
            });
        }
        Ok(b.finish())
    }

    /// From explicit samples `(unit direction, solid angle, radiance)`, for
    /// custom layouts.
    pub fn from_samples(samples: impl IntoIterator<Item = crate::projection::Sample>) -> Self {
        let mut b = Builder::default();
        for s in samples {
            b.push(s.dir, s.solid_angle, s.radiance);
        }
        b.finish()
    }

    /// Number of texels (S in RH2001's O(T S)).
    pub fn len(&self) -> usize {
        self.count
    }

    /// True when no texel has a non-zero solid angle.
    pub fn is_empty(&self) -> bool {
        self.count == 0
    }

    /// Sum of the solid angles (4 pi for a whole map).
    pub fn solid_angle_sum(&self) -> f64 {
        self.solid_angle_sum
    }

    /// The texels, [`LANES`] to a chunk, the last one zero-padded.
    pub fn chunks(&self) -> &[Chunk<T>] {
        &self.chunks
    }
}

#[derive(Default)]
struct Builder<T> {
    chunks: Vec<Chunk<T>>,
    count: usize,
    solid_angle_sum: f64,
}

impl<T: Real> Builder<T> {
    fn push(&mut self, d: [f64; 3], dw: f64, l: [f64; 3]) {
        let lane = self.count % LANES;
        if lane == 0 {
            self.chunks.push(Chunk::default());
        }
        let c = self.chunks.last_mut().expect("a chunk was just pushed");
        for k in 0..3 {
            c.w[k][lane] = T::from_f64(d[k] * dw);
            c.l[k][lane] = T::from_f64(l[k]);
        }
        self.count += 1;
        self.solid_angle_sum += dw;
    }

    fn finish(self) -> Texels<T> {
        Texels {
            chunks: self.chunks,
            count: self.count,
            solid_angle_sum: self.solid_angle_sum,
        }
    }
}

/// The sum over one block of chunks for one normal, in `T`, lane by lane.
#[inline(always)]
pub(super) fn block_sum<T: Real>(n: [T; 3], block: &[Chunk<T>]) -> [f64; 3] {
    let mut acc = [[T::default(); LANES]; 3];
    add_chunks(n, block, &mut acc);
    fold(&acc)
}

/// Adds `max(0, n . w) L` of every texel of `chunks` to the lane sums `acc`.
#[inline(always)]
pub(super) fn add_chunks<T: Real>(n: [T; 3], chunks: &[Chunk<T>], acc: &mut [[T; LANES]; 3]) {
    let zero = T::default();
    for c in chunks {
        for lane in 0..LANES {
            let d = n[0] * c.w[0][lane] + n[1] * c.w[1][lane] + n[2] * c.w[2][lane];
            let d = if d > zero { d } else { zero };
            acc[0][lane] = acc[0][lane] + d * c.l[0][lane];
            acc[1][lane] = acc[1][lane] + d * c.l[1][lane];
            acc[2][lane] = acc[2][lane] + d * c.l[2][lane];
        }
    }
}

/// The lane sums of each channel added in `f64`, lane 0 first.
#[inline(always)]
pub(super) fn fold<T: Real>(acc: &[[T; LANES]; 3]) -> [f64; 3] {
    acc.map(|a| a.iter().fold(0.0f64, |s, v| s + v.to_f64()))
}

/// E for a task's normals, block by block over all texels.
fn task<T: Real>(texels: &Texels<T>, normals: &[[f64; 3]], out: &mut [[f64; 3]]) {
    let ns: Vec<[T; 3]> = normals.iter().map(|n| n.map(T::from_f64)).collect();
    out.iter_mut().for_each(|e| *e = [0.0; 3]);
    for block in texels.chunks.chunks(CHUNKS_PER_BLOCK) {
        for (n, e) in ns.iter().zip(out.iter_mut()) {
            let s = block_sum(*n, block);
            for ch in 0..3 {
                e[ch] += s[ch];
            }
        }
    }
}

/// Irradiance E(n) (input radiance x sr) at each unit normal, by the
/// brute-force sum, calling `progress(k)` after each task of `k` normals;
/// when it returns `false` the remaining tasks are skipped and the result
/// is `Err(Cancelled)`. Multithreaded with rayon (feature `parallel`).
///
/// # Errors
/// [`Cancelled`] when `progress` returned `false`.
pub fn irradiance_at_with<T: Real>(
    texels: &Texels<T>,
    normals: &[[f64; 3]],
    progress: &(dyn Fn(usize) -> bool + Sync),
) -> Result<Vec<[f64; 3]>, Cancelled> {
    by_tasks(normals, NORMALS_PER_TASK, progress, &|ns, o| {
        task(texels, ns, o)
    })
}

/// A task of [`by_tasks`]: E at its normals into its slice of the result.
pub(super) type NormalTask<'a> = dyn Fn(&[[f64; 3]], &mut [[f64; 3]]) + Sync + 'a;

/// Runs `task` on the normals `per_task` at a time (in parallel
/// with the feature `parallel`), each task filling its own slice of the
/// result, so every normal's E is computed the same way on any thread
/// count; `progress(k)` after each task, and `Err(Cancelled)` (the
/// remaining tasks skipped) once it returned `false`.
pub(super) fn by_tasks(
    normals: &[[f64; 3]],
    per_task: usize,
    progress: &(dyn Fn(usize) -> bool + Sync),
    task: &NormalTask<'_>,
) -> Result<Vec<[f64; 3]>, Cancelled> {
    let mut out = vec![[0.0; 3]; normals.len()];
    let stop = std::sync::atomic::AtomicBool::new(false);
    let run = |ns: &[[f64; 3]], o: &mut [[f64; 3]]| {
        use std::sync::atomic::Ordering::Relaxed;
        if stop.load(Relaxed) {
            return;
        }
        task(ns, o);
        if !progress(ns.len()) {
            stop.store(true, Relaxed);
        }
    };
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        normals
            .par_chunks(per_task)
            .zip(out.par_chunks_mut(per_task))
            .for_each(|(ns, o)| run(ns, o));
    }
    #[cfg(not(feature = "parallel"))]
    for (ns, o) in normals.chunks(per_task).zip(out.chunks_mut(per_task)) {
        run(ns, o);
    }
    if stop.into_inner() {
        Err(Cancelled)
    } else {
        Ok(out)
    }
}

/// [`irradiance_at_with`] without progress reporting.
pub fn irradiance_at<T: Real>(texels: &Texels<T>, normals: &[[f64; 3]]) -> Vec<[f64; 3]> {
    match irradiance_at_with(texels, normals, &|_| true) {
        Ok(v) => v,
        Err(Cancelled) => unreachable!("the progress callback never cancels"),
    }
}

/// The `f64` kernel (same algorithm, `f64` texels), for tests and benchmarks.
pub fn irradiance_at_f64(texels: &Texels<f64>, normals: &[[f64; 3]]) -> Vec<[f64; 3]> {
    irradiance_at(texels, normals)
}
