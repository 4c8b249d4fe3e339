//! The f32-lane kernels of the latlong and cube projections: fixed blocks
//! of texels summed in f32 lanes, each block's lane sums merged in f64 in a
//! fixed order.
//!
//! ## Structure (the same on every CPU and thread count)
//! A row is cut into blocks of [`BLOCK_TEXELS`] texels (the last one may
//! be shorter). Inside a block, texels go in steps of [`LANE_TEXELS`]:
//! lane `i` of every sum takes texel `8 s + i` of step `s`, so each f32
//! lane adds at most [`TERMS_PER_LANE`] terms. The block's lane sums are
//! converted to f64 (exact) and added to the row's f64 lane sums; the lanes
//! are folded in lane order at the end of the row; the fewer than eight
//! texels left after the last whole step are added in f64. No fused
//! multiply-add is used (Rust never contracts `a * b + c`), so the code
//! compiled for AVX2 and the baseline SSE2 code give the same bits.
//!
//! ## Error bound (checked in `tests/lanes_bound.rs`)
//! With `u = 2^-24` (f32 unit roundoff) and `g(k) = k u / (1 - k u)`:
//! every f32 term is a product of the pixel (exact) and at most three
//! factors rounded to f32 (a table value, and the column coordinate `s`
//! twice on a cube), in at most three f32 multiplications: at most 6
//! roundings; a lane adds its at most `n = TERMS_PER_LANE` terms with
//! `n - 1` roundings. So (Higham, *Accuracy and Stability of Numerical
//! Algorithms*, 2nd ed., lemma 3.1 and eq. 4.4) every block sum `S` of the
//! terms `x_t` satisfies `|S - sum x_t| <= g(n + 5) sum |x_t|`. Carried
//! through the closed forms of `latlong_row` and the cube's
//! moments (each coefficient is a combination of block sums whose weights
//! are bounded by the texel solid angles times the basis factors):
//!
//! `|L_lm(f32 lanes) - L_lm(exact)| <= g(n + 5) C_lm F`, with
//! `F = sum |L| dOmega` over the map (per channel) and
//! `C_lm` = [`bound_factors`] (`k00, k1, k1, k1, k2m, k2m, 4 k20, k2m,
//! 2 k22`: the largest weight of each coefficient's block sums, the 4 and 2
//! from the `3 z^2 - 1` and `x^2 - y^2` closed forms), plus the f64
//! rounding of the merges and closed forms, below `g64(W + H + 64) C_lm F`
//! (fewer than `W + H + 64` f64 roundings per term: 8e-12 for a 65536-wide
//! map). With `n = 16`: `g(21) = 1.25e-6`. An f32 product below
//! the normal range (2^-126) adds at most 2^-150 absolute, so inputs that
//! small add `6 * 2^-150 C_lm` per texel to the bound.
//!
//! ## No overflow
//! Every f32 term is at most `|L| dOmega` (the tables are `dOmega` times
//! factors of at most 1), and a lane sums one texel of every step of a
//! block: `W / 8` texels of a latlong row (at most 16), each of at most
//! `(2 pi / W)(pi / H)` sr, or `f / 8` of a face row, each of at most
//! `(2 / f)^2` sr (the texel's area at distance at least 1). Either way
//! the lane's texels span under 1 sr, so for finite inputs no f32 lane sum
//! reaches `f32::MAX`: the f32 path never overflows where f64 does not.

use crate::basis::{self, N_COEFFS};
use crate::layout::latlong::ColumnLanes;

/// Texels per f32 lane step (eight f32 lanes per channel: one AVX2 register).
pub const LANE_TEXELS: usize = 8;
/// Texels per f32 block, after which the lane sums go to f64.
pub const BLOCK_TEXELS: usize = 128;
/// Terms each f32 lane adds before its sum is merged in f64.
pub const TERMS_PER_LANE: usize = BLOCK_TEXELS / LANE_TEXELS;
/// Roundings a term carries besides the lane's additions (see the module
/// documentation): the bound is `g(TERMS_PER_LANE + TERM_ROUNDINGS - 1)`.
pub const TERM_ROUNDINGS: usize = 6;

/// `C_lm` of the error bound, in storage order (module documentation).
pub fn bound_factors() -> [f64; N_COEFFS] {
    let k = basis::consts();
    [
        k.k00,
        k.k1,
        k.k1,
        k.k1,
        k.k2m,
        k.k2m,
        4.0 * k.k20,
        k.k2m,
        2.0 * k.k22,
    ]
}

/// Floats of one latlong step: eight texels of three channels.
const STEP_FLOATS: usize = 3 * LANE_TEXELS;

/// One latlong block (`v`: whole steps of interleaved RGB, `t`: the column
/// tables over the same floats): the sums of `v`, `v cos`, `v sin`,
/// `v cos^2`, `v sin cos`, lane by lane.
#[inline(always)]
fn latlong_block(v: &[f32], t: [&[f32]; 4]) -> [[f32; STEP_FLOATS]; 5] {
    let mut a = [[0.0f32; STEP_FLOATS]; 5];
    let steps = v
        .chunks_exact(STEP_FLOATS)
        .zip(t[0].chunks_exact(STEP_FLOATS))
        .zip(t[1].chunks_exact(STEP_FLOATS))
        .zip(t[2].chunks_exact(STEP_FLOATS))
        .zip(t[3].chunks_exact(STEP_FLOATS));
    for ((((p, c), sn), cc), sc) in steps {
        for i in 0..STEP_FLOATS {
            a[0][i] += p[i];
            a[1][i] += p[i] * c[i];
            a[2][i] += p[i] * sn[i];
            a[3][i] += p[i] * cc[i];
            a[4][i] += p[i] * sc[i];
        }
    }
    a
}

/// Floats in a 64-byte cache line.
const LINE_FLOATS: usize = 16;

/// Pixel bytes above which a map is taken to be read from memory, not from
/// the last-level cache, and its rows are touched ahead of the kernels
/// ([`touch_lines`]): 32 MiB, the L3 of the machine of BENCHMARKS.md (8 to
/// 64 MiB is usual). A map that fits gains nothing from the touch and pays
/// for its loads (a 1024x512 latlong, 6 MB: about 10% slower).
const FROM_MEMORY_BYTES: usize = 32 << 20;

/// Whether the rows of a `width x height` RGB f32 map are touched ahead.
pub(crate) fn from_memory(width: usize, height: usize) -> bool {
    12 * width * height > FROM_MEMORY_BYTES
}

/// Loads one float of every cache line of `v` in a tight loop, ahead of a
/// kernel's arithmetic over it: the loads do not depend on each other, so
/// the core has many of the row's lines in flight at once and the kernel
/// then finds them in its cache (the kernels' own loads, spread between
/// their multiply-adds, keep few in flight: a 4096-wide latlong map read
/// from memory took twice as long without this). The loaded values have
/// no part in any result; `black_box` only keeps the loads.
#[inline(always)]
pub(crate) fn touch_lines(v: &[f32]) {
    // Four lines a step into four sums: no chain of additions to wait on.
    let mut t = [0.0f32; 4];
    let mut steps = v.chunks_exact(4 * LINE_FLOATS);
    for c in &mut steps {
        for (k, tk) in t.iter_mut().enumerate() {
            *tk += c[k * LINE_FLOATS];
        }
    }
    for c in steps.remainder().chunks(LINE_FLOATS) {
        t[0] += c[0];
    }
    std::hint::black_box(t);
}

/// The sums over one latlong row of `L` times 1 and the four column tables
/// (`s[k][channel]`, not yet scaled by the column width): f32 blocks, f64
/// merge, the last texels in f64 from `exact` (the f64 column integrals).
#[multiversion::multiversion(targets("x86_64+avx512f+avx512vl+avx2", "x86_64+avx2"))]
pub(crate) fn latlong_sums(row: &[f32], t: &ColumnLanes, exact: [&[f64]; 4]) -> [[f64; 3]; 5] {
    let n = t.t[0].len();
    let row = &row[..n];
    let tt = [&t.t[0][..n], &t.t[1][..n], &t.t[2][..n], &t.t[3][..n]];
    let mut wide = [[0.0f64; STEP_FLOATS]; 5];
    let whole = n / STEP_FLOATS * STEP_FLOATS;
    let mut b0 = 0;
    while b0 < whole {
        let b1 = (b0 + 3 * BLOCK_TEXELS).min(whole);
        let part = latlong_block(
            &row[b0..b1],
            [
                &tt[0][b0..b1],
                &tt[1][b0..b1],
                &tt[2][b0..b1],
                &tt[3][b0..b1],
            ],
        );
        for (w, p) in wide.iter_mut().zip(part.iter()) {
            for i in 0..STEP_FLOATS {
                w[i] += p[i] as f64;
            }
        }
        b0 = b1;
    }
    let mut out = [[0.0f64; 3]; 5];
    for (o, w) in out.iter_mut().zip(wide.iter()) {
        for i in 0..STEP_FLOATS {
            o[i % 3] += w[i];
        }
    }
    for j in whole..n {
        let (x, ch) = (j / 3, j % 3);
        let v = row[j] as f64;
        out[0][ch] += v;
        for k in 0..4 {
            out[k + 1][ch] += v * exact[k][x];
        }
    }
    out
}

/// The six sums of a face row, per channel: `sum L w0`, `sum L w1`,
/// `sum L w1 s`, `sum L w2`, `sum L w2 s`, `sum L w2 s^2`.
pub(crate) type FaceSums = [[f64; 3]; 6];

pub(super) type Lane = [f32; LANE_TEXELS];

/// The f64 lane sums of `K` sums per channel (`[channel][sum][lane]`).
pub(super) type WideLanes<const K: usize> = [[[f64; LANE_TEXELS]; K]; 3];

/// Adds one block's f32 lane sums to the f64 ones (each conversion exact).
#[inline(always)]
pub(super) fn widen<const K: usize>(wide: &mut WideLanes<K>, part: &[[Lane; K]; 3]) {
    for (wc, pc) in wide.iter_mut().zip(part.iter()) {
        for (wk, pk) in wc.iter_mut().zip(pc.iter()) {
            for i in 0..LANE_TEXELS {
                wk[i] += pk[i] as f64;
            }
        }
    }
}

/// Folds the lanes of each sum in lane order: `out[sum][channel]`.
#[inline(always)]
pub(super) fn fold<const K: usize>(wide: &WideLanes<K>) -> [[f64; 3]; K] {
    let mut out = [[0.0f64; 3]; K];
    for (ch, wc) in wide.iter().enumerate() {
        for (k, wk) in wc.iter().enumerate() {
            for &x in wk {
                out[k][ch] += x;
            }
        }
    }
    out
}

#[inline(always)]
fn mul(a: &Lane, b: &Lane) -> Lane {
    std::array::from_fn(|i| a[i] * b[i])
}

#[inline(always)]
fn add_to(acc: &mut Lane, x: &Lane) {
    for i in 0..LANE_TEXELS {
        acc[i] += x[i];
    }
}

/// Splits up to [`BLOCK_TEXELS`] interleaved RGB texels into one plane per
/// channel (a loop the compiler vectorises with shuffles).
#[inline(always)]
fn split_planes(px: &[f32], plane: &mut [[f32; BLOCK_TEXELS]; 3]) {
    let [pr, pg, pb] = plane;
    for (((r, g), b), p) in pr
        .iter_mut()
        .zip(pg.iter_mut())
        .zip(pb.iter_mut())
        .zip(px.chunks_exact(3))
    {
        *r = p[0];
        *g = p[1];
        *b = p[2];
    }
}

/// One cube block (`plane`: its texels, one slice per channel, a multiple
/// of [`LANE_TEXELS`] long, at most [`BLOCK_TEXELS`]; `w`, `s`: the tables
/// over the same texels), lane by lane: `a[channel][sum][lane]`. The three
/// channels go in one pass (eighteen accumulators of eight lanes), so the
/// four tables are loaded once for the three channels.
#[inline(always)]
fn face_block(plane: [&[f32]; 3], w: [&[f32]; 3], s: &[f32]) -> [[Lane; 6]; 3] {
    let mut a = [[[0.0f32; LANE_TEXELS]; 6]; 3];
    let steps = plane[0]
        .chunks_exact(LANE_TEXELS)
        .zip(plane[1].chunks_exact(LANE_TEXELS))
        .zip(plane[2].chunks_exact(LANE_TEXELS))
        .zip(w[0].chunks_exact(LANE_TEXELS))
        .zip(w[1].chunks_exact(LANE_TEXELS))
        .zip(w[2].chunks_exact(LANE_TEXELS))
        .zip(s.chunks_exact(LANE_TEXELS));
    for ((((((r, g), b), w0), w1), w2), ss) in steps {
        let lane = |x: &[f32]| -> Lane { x.try_into().unwrap() };
        let (w0, w1, w2, ss) = (lane(w0), lane(w1), lane(w2), lane(ss));
        for (ac, v) in a.iter_mut().zip([lane(r), lane(g), lane(b)]) {
            let x1 = mul(&v, &w1);
            let x2 = mul(&v, &w2);
            let x2s = mul(&x2, &ss);
            add_to(&mut ac[0], &mul(&v, &w0));
            add_to(&mut ac[1], &x1);
            add_to(&mut ac[2], &mul(&x1, &ss));
            add_to(&mut ac[3], &x2);
            add_to(&mut ac[4], &x2s);
            add_to(&mut ac[5], &mul(&x2s, &ss));
        }
    }
    a
}

/// The [`FaceSums`] of one face row: `px` its `3 f` floats, `w` the three
/// f32 tables' row, `s` the column coordinates, `exact` the f64 sources of
/// the tables' row (`dOmega`, `l`, `s`) for the last texels.
#[multiversion::multiversion(targets("x86_64+avx512f+avx512vl+avx2", "x86_64+avx2"))]
pub(crate) fn face_sums(px: &[f32], w: [&[f32]; 3], s: &[f32], exact: [&[f64]; 3]) -> FaceSums {
    let f = s.len();
    let px = &px[..3 * f];
    let w = [&w[0][..f], &w[1][..f], &w[2][..f]];
    let whole = f / LANE_TEXELS * LANE_TEXELS;
    let mut wide = [[[0.0f64; LANE_TEXELS]; 6]; 3];
    let mut plane = [[0.0f32; BLOCK_TEXELS]; 3];
    let mut b0 = 0;
    while b0 < whole {
        let b1 = (b0 + BLOCK_TEXELS).min(whole);
        split_planes(&px[3 * b0..3 * b1], &mut plane);
        let q = b1 - b0;
        let part = face_block(
            [&plane[0][..q], &plane[1][..q], &plane[2][..q]],
            [&w[0][b0..b1], &w[1][b0..b1], &w[2][b0..b1]],
            &s[b0..b1],
        );
        widen(&mut wide, &part);
        b0 = b1;
    }
    let mut out: FaceSums = fold(&wide);
    let [omega, len, cs] = exact;
    for i in whole..f {
        let (w0, w1) = (omega[i], omega[i] * len[i]);
        let (w2, es) = (w1 * len[i], cs[i]);
        for ch in 0..3 {
            let v = px[3 * i + ch] as f64;
            let (x1, x2) = (v * w1, v * w2);
            out[0][ch] += v * w0;
            out[1][ch] += x1;
            out[2][ch] += x1 * es;
            out[3][ch] += x2;
            out[4][ch] += x2 * es;
            out[5][ch] += x2 * es * es;
        }
    }
    out
}
