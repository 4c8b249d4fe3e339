//! The driver of the row-by-row exact paths ([`super::arcs`] for latlong,
//! [`super::segments`] for cube layouts): an input whose rows each reduce
//! to a few prefix-sum tables is summed a block of rows at a time (the
//! tables of one block built in parallel, then every normal adds the
//! block's rows in order), so memory stays O(block) and each normal's sum
//! runs in the same order on any thread count.

use super::Cancelled;

/// Normals per parallel task within a block.
#[cfg(feature = "parallel")]
const NORMALS_PER_TASK: usize = 64;

/// An input summed row by row from per-row tables.
pub(super) trait RowSums: Sync {
    /// A normal prepared once for every row.
    type Normal: Send + Sync;
    /// One row's tables (reused across blocks).
    type Table: Default + Send + Sync;
    /// Rows of the input.
    fn rows(&self) -> usize;
    /// Rows per block.
    fn block_rows(&self) -> usize;
    /// The prepared form of unit normal `n`.
    fn normal(&self, n: [f64; 3]) -> Self::Normal;
    /// Fills `t` with row `y`'s tables.
    fn build(&self, y: usize, t: &mut Self::Table);
    /// Adds row `y`'s part of E(n) to `e`.
    fn add(&self, y: usize, t: &Self::Table, n: &Self::Normal, e: &mut [f64; 3]);
}

/// Irradiance E(n) at each unit normal, with progress in normals (each block
/// of rows reports its share, the shares adding up to `normals.len()`) and
/// cancellation after any block.
pub(super) fn irradiance<R: RowSums>(
    r: &R,
    normals: &[[f64; 3]],
    progress: &(dyn Fn(usize) -> bool + Sync),
) -> Result<Vec<[f64; 3]>, Cancelled> {
    let pre: Vec<R::Normal> = normals.iter().map(|&n| r.normal(n)).collect();
    let mut out = vec![[0.0; 3]; normals.len()];
    let (h, step) = (r.rows(), r.block_rows().max(1));
    let mut reported = 0;
    let mut tables: Vec<R::Table> = Vec::new();
    for y0 in (0..h).step_by(step) {
        let y1 = (y0 + step).min(h);
        tables.resize_with(y1 - y0, Default::default);
        build_block(r, y0, &mut tables[..y1 - y0]);
        sum_block(r, y0, &tables[..y1 - y0], &pre, &mut out);
        let done = normals.len() * y1 / h;
        let more = progress(done - reported);
        reported = done;
        if !more && y1 < h {
            return Err(Cancelled);
        }
    }
    Ok(out)
}

fn build_block<R: RowSums>(r: &R, y0: usize, tables: &mut [R::Table]) {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        tables
            .par_iter_mut()
            .enumerate()
            .for_each(|(i, t)| r.build(y0 + i, t));
    }
    #[cfg(not(feature = "parallel"))]
    for (i, t) in tables.iter_mut().enumerate() {
        r.build(y0 + i, t);
    }
}

fn sum_block<R: RowSums>(
    r: &R,
    y0: usize,
    tables: &[R::Table],
    pre: &[R::Normal],
    out: &mut [[f64; 3]],
) {
    let run = |ns: &[R::Normal], es: &mut [[f64; 3]]| {
        for (n, e) in ns.iter().zip(es.iter_mut()) {
            for (i, t) in tables.iter().enumerate() {
                r.add(y0 + i, t, n, e);
            }
        }
    };
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        pre.par_chunks(NORMALS_PER_TASK)
            .zip(out.par_chunks_mut(NORMALS_PER_TASK))
            .for_each(|(ns, es)| run(ns, es));
    }
    #[cfg(not(feature = "parallel"))]
    run(pre, out);
}
