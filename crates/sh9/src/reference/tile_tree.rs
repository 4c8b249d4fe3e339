//! The tree behind [`super::tiles`]: the input image cut into tiles of
//! [`TILE`] x [`TILE`] texels, a quadtree over the tiles, and per node the
//! box of its texel directions and the `f64` sum
//! `S = sum_t L_t dOmega_t l_t` of its texels.
//!
//! ## Boxes
//! A node's box is `[lo_k, hi_k]` per axis k, the smallest and largest
//! component k of its texels' unit directions `l_t` (the layout's `f64`
//! directions, so the box holds every `l_t` exactly). A parent's box is
//! the union of its children's.
//!
//! ## Storage and order
//! Tile `(tx, ty)` holds texels `x` in `[8 tx, 8 tx + 8)`, `y` in
//! `[8 ty, 8 ty + 8)`, stored row-major inside the tile as four `f32`
//! chunks of 16 lanes (two image rows a chunk), at chunks `4 (ty W_t +
//! tx) ..` for `W_t` tiles a row; lanes without a texel are zero and add
//! nothing. The tiles are
//! filled one tile row at a time (in parallel, feature `parallel`: tile
//! rows own disjoint tiles), each tile's texels and partial sums in image
//! order, so the tree is the same on any thread count. Nodes are stored
//! depth first over the tiles in Morton order, with the index just past
//! their subtree (`skip`), so the sum walks them forward without a stack;
//! empty nodes (no texel with a solid angle, such as a disc map's corners)
//! are not stored.

use super::texels::{Chunk, LANES};
use crate::image::ImageView;
use crate::layout::{EnvLayout, Layout};

/// Tile side in texels: 8 x 8 = 64 texels, four chunks of [`LANES`].
pub(super) const TILE: usize = 8;
/// Chunks per tile.
pub(super) const TILE_CHUNKS: usize = TILE * TILE / LANES;

/// The per-tile results of the fill: texel count, box, `S`.
#[derive(Clone, Copy)]
struct TileSum {
    count: u32,
    omega: f64,
    lo: [f64; 3],
    hi: [f64; 3],
    s: [[f64; 3]; 3],
}

impl Default for TileSum {
    fn default() -> Self {
        Self {
            count: 0,
            omega: 0.0,
            lo: [f64::INFINITY; 3],
            hi: [f64::NEG_INFINITY; 3],
            s: [[0.0; 3]; 3],
        }
    }
}

impl TileSum {
    fn merge(&mut self, o: &TileSum) {
        self.count += o.count;
        self.omega += o.omega;
        for k in 0..3 {
            self.lo[k] = self.lo[k].min(o.lo[k]);
            self.hi[k] = self.hi[k].max(o.hi[k]);
            for ch in 0..3 {
                self.s[ch][k] += o.s[ch][k];
            }
        }
    }
}

/// The tree, depth first, with the tile texels.
#[derive(Clone, Debug, Default)]
pub(super) struct Tree {
    /// `[lo_x, lo_y, lo_z, hi_x, hi_y, hi_z]` per node.
    pub boxes: Vec<[f64; 6]>,
    /// Index just past the node's subtree (`i + 1` for a leaf).
    pub skip: Vec<u32>,
    /// `sum[channel][axis] = sum_t L_t dOmega_t l_t[axis]` over the node's texels.
    pub sums: Vec<[[f64; 3]; 3]>,
    /// A leaf's first chunk (its tile's; unused for other nodes).
    pub first: Vec<u32>,
    /// The tiles' texels as `f32` chunks.
    pub chunks: Vec<Chunk<f32>>,
    /// Levels of the quadtree below the root.
    pub depth: usize,
    /// Texels (S) and the sum of their solid angles.
    pub count: usize,
    pub solid_angle_sum: f64,
}

/// Fills tile row `ty` (its chunks and tile sums) from image rows
/// `8 ty .. 8 ty + 8`: each row's texels listed first, then summed one
/// tile's run at a time.
fn fill_row(
    img: &ImageView,
    layout: &EnvLayout,
    ty: usize,
    chunks: &mut [Chunk<f32>],
    tiles: &mut [TileSum],
) {
    let mut texels: Vec<(usize, [f64; 3], f64)> = Vec::with_capacity(img.width);
    for y in TILE * ty..(TILE * ty + TILE).min(img.height) {
        let row = img.row(y);
        texels.clear();
        layout.for_each_in_row(y, &mut |x, d, dw| texels.push((x, d, dw)));
        for run in texels.chunk_by(|a, b| a.0 / TILE == b.0 / TILE) {
            let tx = run[0].0 / TILE;
            let base = tx * TILE_CHUNKS;
            let acc = tile_run(
                run,
                row,
                (y % TILE) * TILE,
                &mut chunks[base..base + TILE_CHUNKS],
            );
            tiles[tx].merge(&acc);
        }
    }
}

/// One row's texels `(x, l_t, dOmega_t)` inside one tile: written to the
/// tile's lanes from `slot0` on, and their count, box and `S`.
fn tile_run(
    run: &[(usize, [f64; 3], f64)],
    row: &[f32],
    slot0: usize,
    chunks: &mut [Chunk<f32>],
) -> TileSum {
    let mut acc = TileSum::default();
    for &(x, d, dw) in run {
        let slot = slot0 + x % TILE;
        let (c, lane) = (&mut chunks[slot / LANES], slot % LANES);
        let l = [row[3 * x], row[3 * x + 1], row[3 * x + 2]];
        acc.count += 1;
        acc.omega += dw;
        for k in 0..3 {
            let w = d[k] * dw;
            c.w[k][lane] = w as f32;
            c.l[k][lane] = l[k];
            if d[k] < acc.lo[k] {
                acc.lo[k] = d[k];
            }
            if d[k] > acc.hi[k] {
                acc.hi[k] = d[k];
            }
            for ch in 0..3 {
                acc.s[ch][k] += l[ch] as f64 * w;
            }
        }
    }
    acc
}

/// Every tile of `img`, tile row by tile row.
fn fill(
    img: &ImageView,
    layout: &EnvLayout,
    tw: usize,
    th: usize,
) -> (Vec<Chunk<f32>>, Vec<TileSum>) {
    let mut chunks = vec![Chunk::default(); tw * th * TILE_CHUNKS];
    let mut tiles = vec![TileSum::default(); tw * th];
    let (cw, run) = (tw * TILE_CHUNKS, |(ty, (c, t))| {
        fill_row(img, layout, ty, c, t)
    });
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        chunks
            .par_chunks_mut(cw)
            .zip(tiles.par_chunks_mut(tw))
            .enumerate()
            .for_each(run);
    }
    #[cfg(not(feature = "parallel"))]
    chunks
        .chunks_mut(cw)
        .zip(tiles.chunks_mut(tw))
        .enumerate()
        .for_each(run);
    (chunks, tiles)
}

impl Tree {
    /// The tree of the texels of `img` in `layout` (sizes checked by the
    /// caller).
    pub(super) fn new(img: &ImageView, layout: &EnvLayout) -> Self {
        let (tw, th) = (img.width.div_ceil(TILE), img.height.div_ceil(TILE));
        let (chunks, tiles) = fill(img, layout, tw, th);
        let mut tree = Tree {
            chunks,
            ..Tree::default()
        };
        let mut levels = 0;
        while (1usize << levels) < tw.max(th) {
            levels += 1;
        }
        tree.depth = levels as usize;
        let grid = Grid {
            tw,
            th,
            levels,
            tiles: &tiles,
        };
        grid.node(&mut tree, 0, 0, 0);
        tree.count = tiles.iter().map(|t| t.count as usize).sum();
        tree.solid_angle_sum = tiles.iter().map(|t| t.omega).sum();
        tree
    }
}

/// The tiles, while the tree is laid out.
struct Grid<'a> {
    tw: usize,
    th: usize,
    /// The quadtree's depth: `2^levels >= max(tw, th)` tiles a side.
    levels: u32,
    tiles: &'a [TileSum],
}

impl Grid<'_> {
    /// Appends node `(i, j)` at `level` and its subtree if it holds
    /// texels; returns its box, count and `S`.
    fn node(&self, tree: &mut Tree, level: u32, i: usize, j: usize) -> TileSum {
        let shift = self.levels - level;
        if (i << shift) >= self.tw || (j << shift) >= self.th {
            return TileSum::default();
        }
        let at = tree.boxes.len();
        tree.boxes.push([0.0; 6]);
        tree.skip.push(0);
        tree.sums.push([[0.0; 3]; 3]);
        tree.first.push(0);
        let mut t = TileSum::default();
        if level == self.levels {
            t = self.tiles[j * self.tw + i];
            tree.first[at] = ((j * self.tw + i) * TILE_CHUNKS) as u32;
        } else {
            for k in 0..4 {
                let c = self.node(tree, level + 1, 2 * i + (k & 1), 2 * j + (k >> 1));
                t.merge(&c);
            }
        }
        if t.count == 0 {
            // Nothing below: drop the node and any empty children.
            tree.boxes.truncate(at);
            tree.skip.truncate(at);
            tree.sums.truncate(at);
            tree.first.truncate(at);
            return t;
        }
        tree.boxes[at] = [t.lo[0], t.lo[1], t.lo[2], t.hi[0], t.hi[1], t.hi[2]];
        tree.sums[at] = t.s;
        tree.skip[at] = tree.boxes.len() as u32;
        t
    }
}
