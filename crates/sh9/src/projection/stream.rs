//! The projection fed row blocks: for maps decoded a few rows at a time
//! (a 16384 x 8192 latlong is 1.5 GiB of f32 decoded whole, the projection
//! needs one row at a time).
//!
//! The result is the same bits as [`super::project_detailed`] on the whole
//! image: rows go through the same per-row kernel ([`super::row_sum`]),
//! each fixed block of [`super::ROWS_PER_TASK`] rows is summed in row
//! order, and the blocks are merged in block order at the end, whatever the
//! order the rows arrive in (a PFM or a `+Y` Radiance file stores the
//! bottom row first) and on any thread count. A block whose rows arrive in
//! pieces is held until it is whole (at most one block of rows per piece
//! boundary).

use super::{block_sum, row_sum, Accumulator, Projection, ROWS_PER_TASK};
use crate::error::Error;
use crate::layout::{EnvLayout, Layout};

/// Accumulates the projection of an image fed as row ranges.
#[derive(Debug)]
pub struct StreamProjector {
    layout: EnvLayout,
    width: usize,
    height: usize,
    /// The sum of each block once all its rows arrived.
    blocks: Vec<Option<Accumulator>>,
    /// Blocks that arrived in part: their rows so far (copied) and which.
    pending: Vec<Pending>,
    /// Whether the whole blocks of one feed are summed on rayon's pool.
    #[cfg_attr(not(feature = "parallel"), allow(dead_code))]
    parallel: bool,
}

#[derive(Debug)]
struct Pending {
    block: usize,
    data: Vec<f32>,
    have: Vec<bool>,
}

impl StreamProjector {
    /// Rows per block of the fixed-order reduction; feeding whole blocks
    /// (`y0` a multiple of it) avoids copying rows.
    pub const BLOCK_ROWS: usize = ROWS_PER_TASK;

    /// A projector for an image of `layout`'s size.
    pub fn new(layout: EnvLayout) -> Self {
        let (width, height) = (layout.width(), layout.height());
        Self {
            layout,
            width,
            height,
            blocks: vec![None; height.div_ceil(ROWS_PER_TASK)],
            pending: Vec::new(),
            parallel: true,
        }
    }

    /// Whether the whole blocks of one feed are summed in parallel on
    /// rayon's pool (`true`, the default, with the `parallel` feature) or
    /// on the caller's thread alone (`false`: for a caller whose other
    /// cores are busy decoding the next rows, where the pool's workers
    /// would only take turns with the decoder). The same bits either way.
    pub fn with_parallel(mut self, parallel: bool) -> Self {
        self.parallel = parallel;
        self
    }

    /// The layout the rows are projected as.
    pub fn layout(&self) -> &EnvLayout {
        &self.layout
    }

    /// Feeds rows `y0 .. y0 + k` (`data`: `k` whole rows of `3 * width`
    /// linear RGB floats, top row first within the piece). Pieces may come
    /// in any order; each row once. Whole blocks in a piece are summed in
    /// parallel with the `parallel` feature.
    ///
    /// # Errors
    /// [`Error::StreamRows`] for a piece that is not whole rows, runs past
    /// the last row or repeats a row.
    pub fn feed(&mut self, y0: usize, data: &[f32]) -> Result<(), Error> {
        let (stride, height) = (3 * self.width, self.height);
        let bad = |what, rows| Error::StreamRows {
            what,
            first: y0,
            rows,
            height,
        };
        if !data.len().is_multiple_of(stride) {
            return Err(bad("not whole rows", data.len() / stride));
        }
        let k = data.len() / stride;
        if y0 + k > height {
            return Err(bad("past the last row", k));
        }
        let end = y0 + k;
        let mut y = y0;
        let mut whole = Vec::new();
        while y < end {
            let b = y / ROWS_PER_TASK;
            let (b0, b1) = (b * ROWS_PER_TASK, ((b + 1) * ROWS_PER_TASK).min(height));
            let stop = b1.min(end);
            if self.blocks[b].is_some() {
                return Err(bad("rows fed twice", k));
            }
            if y == b0 && stop == b1 {
                whole.push(b);
            } else {
                self.add_part(b, y, &data[(y - y0) * stride..(stop - y0) * stride])
                    .map_err(|()| bad("rows fed twice", k))?;
            }
            y = stop;
        }
        self.sum_whole(y0, data, &whole);
        Ok(())
    }

    /// Sums blocks that lie whole in the piece starting at row `y0`.
    fn sum_whole(&mut self, y0: usize, data: &[f32], whole: &[usize]) {
        let stride = 3 * self.width;
        let (layout, h) = (&self.layout, self.height);
        let sum = |&b: &usize| {
            let f = |y: usize| row_sum(layout, &data[(y - y0) * stride..(y - y0 + 1) * stride], y);
            (b, block_sum(b, h, f, Accumulator::new, Accumulator::merge))
        };
        #[cfg(feature = "parallel")]
        let sums: Vec<(usize, Accumulator)> = if self.parallel {
            use rayon::prelude::*;
            whole.par_iter().map(sum).collect()
        } else {
            whole.iter().map(sum).collect()
        };
        #[cfg(not(feature = "parallel"))]
        let sums: Vec<(usize, Accumulator)> = whole.iter().map(sum).collect();
        for (b, acc) in sums {
            self.blocks[b] = Some(acc);
        }
    }

    /// Copies rows `y ..` of block `b` into its pending buffer; sums the
    /// block when it is complete. `Err` when a row was there already.
    fn add_part(&mut self, b: usize, y: usize, rows: &[f32]) -> Result<(), ()> {
        let stride = 3 * self.width;
        let b0 = b * ROWS_PER_TASK;
        let len = ((b + 1) * ROWS_PER_TASK).min(self.height) - b0;
        let at = match self.pending.iter().position(|p| p.block == b) {
            Some(at) => at,
            None => {
                self.pending.push(Pending {
                    block: b,
                    data: vec![0.0; len * stride],
                    have: vec![false; len],
                });
                self.pending.len() - 1
            }
        };
        let p = &mut self.pending[at];
        let k = rows.len() / stride;
        if p.have[y - b0..y - b0 + k].iter().any(|&h| h) {
            return Err(());
        }
        p.have[y - b0..y - b0 + k].fill(true);
        p.data[(y - b0) * stride..(y - b0 + k) * stride].copy_from_slice(rows);
        if p.have.iter().all(|&h| h) {
            let p = self.pending.swap_remove(at);
            self.sum_whole(b0, &p.data, &[b]);
        }
        Ok(())
    }

    /// Rows not fed yet.
    pub fn missing_rows(&self) -> usize {
        let mut missing = 0;
        for (b, s) in self.blocks.iter().enumerate() {
            if s.is_none() {
                let len = ((b + 1) * ROWS_PER_TASK).min(self.height) - b * ROWS_PER_TASK;
                let have = self
                    .pending
                    .iter()
                    .find(|p| p.block == b)
                    .map_or(0, |p| p.have.iter().filter(|&&h| h).count());
                missing += len - have;
            }
        }
        missing
    }

    /// The projection, once every row was fed.
    ///
    /// # Errors
    /// [`Error::StreamRows`] naming the first missing block when rows are
    /// missing.
    pub fn finish(self) -> Result<Projection, Error> {
        let mut acc = Accumulator::new();
        for (b, s) in self.blocks.iter().enumerate() {
            match s {
                Some(s) => acc = acc.merge(*s),
                None => {
                    return Err(Error::StreamRows {
                        what: "never fed",
                        first: b * ROWS_PER_TASK,
                        rows: self.missing_rows(),
                        height: self.height,
                    })
                }
            }
        }
        Ok(Projection {
            coeffs: acc.coeffs(),
            solid_angle_sum: acc.solid_angle(),
        })
    }
}
