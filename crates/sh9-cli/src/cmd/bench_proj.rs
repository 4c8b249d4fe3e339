//! `sh9 bench`'s in-memory table: the projection against streaming reads
//! of the same buffer, on each thread count (issue 12 item 1).
//!
//! Every timing of a map is interleaved: each repetition times, on every
//! thread count in turn, the projection, the all-f64 projection, the read
//! of the whole buffer and the read of the texels the layout uses, so a
//! change of the machine's load falls on all of them alike. Before each
//! timed call every thread of the pool runs once (`broadcast`), so a
//! worker that went to sleep between calls is awake when the clock starts
//! for the projection and for the reads alike; the reads split the rows in
//! the projection's fixed blocks of [`sh9::projection::StreamProjector::BLOCK_ROWS`].

use crate::error::{CliError, Result};
use rayon::prelude::*;
use rayon::ThreadPool;
use sh9::layout::{CubeFace, EnvLayout, LayoutKind};
use sh9::projection::StreamProjector;
use sh9::ImageView;
use std::time::Instant;

/// The streaming-read baseline: one pass over the buffer summing each
/// channel in f64 (the least any projection must do: read every float once
/// and accumulate it), with 12 accumulators (four texels of three
/// channels) so the loop is bound by the reads, not by the latency of one
/// chain of additions.
pub(crate) fn streaming_sum(data: &[f32]) -> [f64; 3] {
    let mut a = [0.0f64; 12];
    let mut chunks = data.chunks_exact(12);
    for c in &mut chunks {
        for i in 0..12 {
            a[i] += c[i] as f64;
        }
    }
    let mut s = [0.0f64; 3];
    for (i, v) in a.iter().enumerate() {
        s[i % 3] += v;
    }
    for (i, v) in chunks.remainder().iter().enumerate() {
        s[i % 3] += *v as f64;
    }
    s
}

/// A deterministic, non-constant test image (values in [0.1, 2.1)).
fn synthetic(w: usize, h: usize) -> Vec<f32> {
    let mut v = Vec::with_capacity(3 * w * h);
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    for _ in 0..3 * w * h {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        v.push(0.1 + (state >> 40) as f32 / (1u64 << 23) as f32);
    }
    v
}

fn add3(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// The texel columns `[x0, x1)` the projection reads in each row: a cube
/// map's face rectangles, every texel of the other layouts.
fn used_spans(layout: &EnvLayout, w: usize, h: usize) -> Vec<Vec<(usize, usize)>> {
    let mut spans = vec![Vec::new(); h];
    match layout {
        EnvLayout::Cube(c) => {
            for face in CubeFace::ALL {
                let [x0, y0, x1, y1] = c.face_rect(face);
                for row in &mut spans[y0..y1] {
                    row.push((x0, x1));
                }
            }
            for row in &mut spans {
                row.sort_unstable();
            }
        }
        _ => spans.iter_mut().for_each(|r| r.push((0, w))),
    }
    spans
}

/// Milliseconds of one call of `f` on `pool`, its threads woken first.
fn time_on(pool: &ThreadPool, f: &(impl Fn() + Sync)) -> f64 {
    pool.broadcast(|_| ());
    pool.install(|| {
        let s = Instant::now();
        f();
        s.elapsed().as_secs_f64() * 1e3
    })
}

/// Minimum and median.
fn min_median(mut t: Vec<f64>) -> (f64, f64) {
    t.sort_by(|a, b| a.partial_cmp(b).unwrap());
    (t[0], t[t.len() / 2])
}

/// The timings of one map on one thread count: (min, median) ms.
struct Times {
    proj: (f64, f64),
    f64: (f64, f64),
    read: (f64, f64),
    used: (f64, f64),
}

/// Times the four jobs on every pool, interleaved, `repeats` times after
/// one untimed round.
fn time_map(
    img: &ImageView,
    layout: &EnvLayout,
    pools: &[ThreadPool],
    repeats: usize,
) -> Vec<Times> {
    let (w, data) = (img.width, img.data);
    let block = StreamProjector::BLOCK_ROWS;
    let spans = used_spans(layout, w, img.height);
    let jobs: [&(dyn Fn() + Sync); 4] = [
        &|| {
            std::hint::black_box(sh9::project(img, layout).unwrap());
        },
        // The same sums with every product in f64 (no f32 lanes).
        &|| {
            std::hint::black_box(sh9::projection::project_f64(img, layout).unwrap());
        },
        &|| {
            let s = data
                .par_chunks(3 * w * block)
                .map(streaming_sum)
                .reduce(|| [0.0; 3], add3);
            std::hint::black_box(s);
        },
        &|| {
            let s = data
                .par_chunks(3 * w * block)
                .zip(spans.par_chunks(block))
                .map(|(rows, sp)| {
                    let rows = rows.chunks_exact(3 * w).zip(sp);
                    rows.fold([0.0; 3], |a, (row, sp)| {
                        sp.iter().fold(a, |a, &(x0, x1)| {
                            add3(a, streaming_sum(&row[3 * x0..3 * x1]))
                        })
                    })
                })
                .reduce(|| [0.0; 3], add3);
            std::hint::black_box(s);
        },
    ];
    let mut t = vec![[(); 4].map(|_| Vec::new()); pools.len()];
    for rep in 0..=repeats.max(1) {
        for (tp, pool) in t.iter_mut().zip(pools) {
            for (tj, job) in tp.iter_mut().zip(jobs) {
                let ms = time_on(pool, &job);
                if rep > 0 {
                    tj.push(ms);
                }
            }
        }
    }
    t.into_iter()
        .map(|[p, f, r, u]| Times {
            proj: min_median(p),
            f64: min_median(f),
            read: min_median(r),
            used: min_median(u),
        })
        .collect()
}

/// Prints the in-memory table: each map on each thread count of `threads`.
pub(crate) fn table(threads: &[usize], repeats: usize) -> Result<()> {
    println!("| map | threads | layout build ms | projection ms (median) | ns/texel | all-f64 projection ms | streaming read ms | ratio projection/read | read of the texels used ms | ratio projection/that read | projection ms (min) | speed-up over the first thread count: projection, read (medians; minima) |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    let pools = threads
        .iter()
        .map(|&n| rayon::ThreadPoolBuilder::new().num_threads(n).build())
        .collect::<std::result::Result<Vec<_>, _>>()
        .map_err(|e| CliError::runtime(e.to_string()))?;
    for (kind, w, h) in [
        (LayoutKind::LatLong, 1024, 512),
        (LayoutKind::LatLong, 4096, 2048),
        (LayoutKind::Angular, 1000, 1000),
        (LayoutKind::VCross, 768, 1024),
        (LayoutKind::VCross, 3072, 4096),
    ] {
        let data = synthetic(w, h);
        let img = ImageView::new(w, h, &data).map_err(CliError::runtime)?;
        let layout = EnvLayout::new(kind, w, h).map_err(CliError::runtime)?;
        let times = time_map(&img, &layout, &pools, repeats);
        for ((pool, n), t) in pools.iter().zip(threads).zip(&times) {
            let build = pool.install(|| {
                crate::cmd::bench::median_ms(repeats.min(5), || {
                    std::hint::black_box(EnvLayout::new(kind, w, h).unwrap());
                })
            });
            let t0 = &times[0];
            println!(
                "| {} {w}x{h} | {n} | {build:.2} | {:.3} | {:.2} | {:.3} | {:.3} | {:.2} | {:.3} | {:.2} | {:.3} | {:.2}, {:.2} ({:.2}, {:.2}) |",
                kind.name(),
                t.proj.1,
                t.proj.1 * 1e6 / (w * h) as f64,
                t.f64.1,
                t.read.1,
                t.proj.1 / t.read.1,
                t.used.1,
                t.proj.1 / t.used.1,
                t.proj.0,
                t0.proj.1 / t.proj.1,
                t0.read.1 / t.read.1,
                t0.proj.0 / t.proj.0,
                t0.read.0 / t.read.0,
            );
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn streaming_sum_adds_channels() {
        assert_eq!(
            streaming_sum(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]),
            [5.0, 7.0, 9.0]
        );
        // Past one 12-float step: the accumulators and the remainder.
        let v: Vec<f32> = (0..30).map(|i| i as f32).collect();
        let want = [0, 1, 2].map(|c| (0..10).map(|t| (3 * t + c) as f64).sum::<f64>());
        assert_eq!(streaming_sum(&v), want);
    }

    #[test]
    fn a_vertical_cross_uses_half_its_texels() {
        // 3 x 4 cells of 4 texels: one face in each cell row but the
        // second, which has three; 6 faces of 16 texels.
        let layout = EnvLayout::new(LayoutKind::VCross, 12, 16).unwrap();
        let spans = used_spans(&layout, 12, 16);
        let used: usize = spans.iter().flatten().map(|(a, b)| b - a).sum();
        assert_eq!(used, 6 * 16);
        assert_eq!(spans[0], vec![(4, 8)]);
        assert_eq!(spans[5], vec![(0, 4), (4, 8), (8, 12)]);
        let ll = EnvLayout::new(LayoutKind::LatLong, 8, 4).unwrap();
        assert_eq!(used_spans(&ll, 8, 4), vec![vec![(0, 8)]; 4]);
    }
}
