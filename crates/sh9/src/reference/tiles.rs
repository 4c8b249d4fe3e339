//! The brute-force sum for a disc layout (angular map, mirror ball) by
//! tiles of texels: the same discrete sum as [`super::texels`], regrouped,
//! not approximated, at a cost per normal of the tree nodes near the great
//! circle `n . l = 0` and the texels of the tiles it crosses, instead of
//! every texel.
//!
//! ## Why a whole tile is one dot product
//! `E(n) = sum_t L_t dOmega_t max(0, n . l_t)`. Cut the image into tiles
//! of 8 x 8 texels under a quadtree (`tile_tree`); each node
//! holds the box `[lo_k, hi_k]` (k = x, y, z) of its texels' unit
//! directions and their sum `S = sum_t L_t dOmega_t l_t` (a 3-vector per
//! channel, `f64`). For every direction `l` in the box,
//! `n . l = sum_k n_k l_k >= sum_k min(n_k lo_k, n_k hi_k) = lo_n` and
//! `<= sum_k max(n_k lo_k, n_k hi_k) = hi_n`. If `lo_n > 0` every texel of
//! the node has `n . l_t > 0` and the node adds
//! `sum_t L_t dOmega_t (n . l_t) = n . S`; if `hi_n < 0` it adds nothing.
//! Otherwise its children are tried, and a straddled tile is summed texel
//! by texel with the `f32` kernel of [`super::texels`]
//! (`texels::add_chunks`). Away from the great circle whole
//! subtrees go at once, so a normal costs about the tiles along one great
//! circle (about 300 of the 12,300 tiles of a 1000 x 1000 disc) plus the
//! nodes above them, against every texel for the plain sum.
//!
//! ## Order, threads
//! Normals are walked [`NORMALS_PER_WALK`] at a time (one parallel task
//! each): the walk visits the nodes depth first, and every normal meets
//! them in that order and adds its terms in it, whichever normals share
//! the walk, so each E is the same on any thread count; a straddled
//! tile's texels are read once for all the normals of the walk that
//! straddle it.
//!
//! ## The margin
//! The tests are `lo_n > MARGIN` and `hi_n < -MARGIN`. The box holds the
//! layout's `f64` directions exactly (min and max are exact), and `lo_n`,
//! `hi_n` are three products and two additions of terms at most `|n_k|`,
//! off by at most about `3 2^-53 sum_k |n_k| < 1e-15` for a unit normal:
//! `MARGIN = 1e-12` is three orders above, so a node taken as lit or dark
//! is so for every texel's `f64` direction. (The sign test does not depend
//! on the length of n.)
//!
//! ## Rounding (the bound `tests/brute_tiles.rs` checks)
//! A lit node's `n . S` is `f64` over `f64` sums of at most S terms: off
//! by about `S 2^-53 Phi` (`Phi = sum |L| dOmega`), 1e-10 Phi at S = 1e6.
//! Straddled tiles are summed as the plain kernel sums a block: the
//! products `max(0, n . w) L` in `f32` (off by at most about
//! `4 2^-24 |L| dOmega` each), `f32` partial sums per lane over at most
//! [`RUN_CHUNKS`] chunks, then `f64`. So E is off by at most about
//! `(4 + RUN_CHUNKS) 2^-24 Phi = 1.2e-6 Phi`, and far less in practice
//! (only the texels of straddled tiles are summed in `f32`). For
//! non-negative radiance `Phi <= 4 max_n E(n)` (the mean of `max(0, n .
//! l)` over the sphere of normals is 1/4, so the mean of E is `Phi / 4`
//! and the largest E is at least that): the bound is 4.8e-6 of the largest
//! E, inside the 1e-5 issue 12 asks.

use super::texels::{add_chunks, by_tasks, fold, Chunk, LANES};
use super::tile_tree::{Tree, TILE_CHUNKS};
use super::Cancelled;
use crate::error::Error;
use crate::image::ImageView;
use crate::layout::EnvLayout;

/// Slack on the box tests for rounding (see the module docs).
const MARGIN: f64 = 1e-12;
/// `f32` chunks summed into a normal's lane sums before an `f64` merge
/// (the error bound).
pub const RUN_CHUNKS: usize = 16;
/// Normals per walk of the tree (and per parallel task, and progress
/// step): a straddled tile is read from memory once per walk, so larger
/// walks read less (at 256, the 512 normals of a 32x16 map read the
/// 20 MB of texels of a 1000x1000 map about twice in all, against 500 KB
/// per normal walked alone); the per-normal state is 256 x 240 bytes, in
/// L2 cache.
pub const NORMALS_PER_WALK: usize = 256;

/// An input prepared for the brute-force sum by tiles of texels.
#[derive(Clone, Debug)]
pub struct TexelTiles {
    tree: Tree,
}

impl TexelTiles {
    /// Every texel of `img` with a non-zero solid angle.
    ///
    /// # Errors
    /// [`Error::ImageLayoutMismatch`] when the image and layout sizes differ.
    pub fn from_image(img: &ImageView, layout: &EnvLayout) -> Result<Self, Error> {
        Error::check_image_layout(img, layout)?;
        Ok(Self {
            tree: Tree::new(img, layout),
        })
    }

    /// Number of texels (S).
    pub fn len(&self) -> usize {
        self.tree.count
    }

    /// True when no texel has a non-zero solid angle.
    pub fn is_empty(&self) -> bool {
        self.tree.count == 0
    }

    /// Sum of the solid angles (4 pi for a whole map).
    pub fn solid_angle_sum(&self) -> f64 {
        self.tree.solid_angle_sum
    }

    /// Nodes of the tree (for the cost model and tests).
    pub fn nodes(&self) -> usize {
        self.tree.boxes.len()
    }

    /// Node `i` and its subtree for the normals `active` (indices into
    /// `st`): each adds the node's `n . S`, nothing, or (straddling) its
    /// children's or its texels' part. Every normal meets the nodes in the
    /// same depth-first order whichever others share the walk, so its E
    /// does not depend on the grouping; a leaf's chunks are read once for
    /// all the normals that straddle it.
    fn visit(&self, i: usize, active: &[u32], st: &mut [Walk], scratch: &mut [Vec<u32>]) {
        let t = &self.tree;
        let (next, rest) = scratch
            .split_first_mut()
            .expect("one buffer per tree level");
        next.clear();
        for &k in active {
            let w = &mut st[k as usize];
            let (lo, hi) = range(w.n, &t.boxes[i]);
            if lo > MARGIN {
                for (ch, sc) in t.sums[i].iter().enumerate() {
                    w.e[ch] += w.n[0] * sc[0] + w.n[1] * sc[1] + w.n[2] * sc[2];
                }
            } else if hi >= -MARGIN {
                next.push(k);
            }
        }
        if next.is_empty() {
            return;
        }
        let skip = t.skip[i] as usize;
        if skip == i + 1 {
            let a = t.first[i] as usize;
            for chunk in &t.chunks[a..a + TILE_CHUNKS] {
                for &k in next.iter() {
                    st[k as usize].add(chunk);
                }
            }
            return;
        }
        let mut j = i + 1;
        while j < skip {
            self.visit(j, next, st, rest);
            j = t.skip[j] as usize;
        }
    }

    /// E at each of `normals`, one walk of the tree for all of them.
    fn task(&self, normals: &[[f64; 3]], out: &mut [[f64; 3]]) {
        let mut st: Vec<Walk> = normals.iter().map(|&n| Walk::new(n)).collect();
        let all: Vec<u32> = (0..normals.len() as u32).collect();
        let mut scratch = vec![Vec::with_capacity(normals.len()); self.tree.depth + 1];
        if !self.tree.boxes.is_empty() {
            self.visit(0, &all, &mut st, &mut scratch);
        }
        for (w, e) in st.iter_mut().zip(out.iter_mut()) {
            w.flush();
            *e = w.e;
        }
    }

    /// Irradiance E(n) (input radiance x sr) at each unit normal, with
    /// progress and cancellation as in [`super::irradiance_at_with`]; the
    /// same result on any thread count.
    ///
    /// # Errors
    /// [`Cancelled`] when `progress` returned `false`.
    pub fn irradiance_at_with(
        &self,
        normals: &[[f64; 3]],
        progress: &(dyn Fn(usize) -> bool + Sync),
    ) -> Result<Vec<[f64; 3]>, Cancelled> {
        by_tasks(normals, NORMALS_PER_WALK, progress, &|ns, out| {
            self.task(ns, out)
        })
    }
}

/// The least and greatest `n . l` over the box `[lo, hi]` (`b = [lo_x,
/// lo_y, lo_z, hi_x, hi_y, hi_z]`): per axis the smaller and larger of
/// `n_k lo_k` and `n_k hi_k`.
#[inline(always)]
fn range(n: [f64; 3], b: &[f64; 6]) -> (f64, f64) {
    let (mut lo, mut hi) = (0.0, 0.0);
    for k in 0..3 {
        let (p, q) = (n[k] * b[k], n[k] * b[3 + k]);
        lo += p.min(q);
        hi += p.max(q);
    }
    (lo, hi)
}

/// One normal's state during a walk: E so far, its `f32` lane sums and
/// how many chunks they hold.
struct Walk {
    n: [f64; 3],
    nf: [f32; 3],
    e: [f64; 3],
    acc: [[f32; LANES]; 3],
    held: usize,
}

impl Walk {
    fn new(n: [f64; 3]) -> Self {
        Self {
            n,
            nf: n.map(|v| v as f32),
            e: [0.0; 3],
            acc: [[0.0; LANES]; 3],
            held: 0,
        }
    }

    /// Adds one chunk's texels; the lane sums go to E in `f64` (and are
    /// reset) after every [`RUN_CHUNKS`] chunks.
    #[inline]
    fn add(&mut self, chunk: &Chunk<f32>) {
        add_chunks(self.nf, std::slice::from_ref(chunk), &mut self.acc);
        self.held += 1;
        if self.held == RUN_CHUNKS {
            self.flush();
        }
    }

    /// Adds the lane sums to E in `f64` and clears them.
    fn flush(&mut self) {
        let v = fold(&self.acc);
        for ch in 0..3 {
            self.e[ch] += v[ch];
        }
        self.acc = [[0.0; LANES]; 3];
        self.held = 0;
    }
}
