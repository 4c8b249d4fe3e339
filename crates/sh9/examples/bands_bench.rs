//! The cost of projecting N bands (issue #17: `O((L+1)^2 S)`, within 1.5x
//! of `(L+1)^2 / 9 = N^2 / 9` times the nine-coefficient projection).
//!
//! For each layout, the nine-coefficient projection (`sh9::project`, the
//! baseline) and `sh9::sh::project` with N bands are timed **interleaved**:
//! every repetition runs the baseline and then each N once, so a change of
//! the machine's load hits all of them alike. Layout tables (exact solid
//! angles, built once per map) are outside the timing, as in a batch.
//! The image content does not change the cost; a smooth synthetic map is
//! used. Times are the **CPU time** of the process (the sum over its
//! threads of the run time in `/proc/self/task/*/schedstat`, in ns): on a
//! loaded machine a run's wall time mostly measures how long it waited for
//! a core, its CPU time what it computed. Prints a Markdown table with
//! min and median CPU time, `t(N)/t(9)` of the minima, `N^2/9` and their
//! ratio (the bound: <= 1.5), and the load average before and
//! after (from /proc/loadavg). Run it with `RAYON_NUM_THREADS=1`: the CPU
//! time of two threads also counts their spinning while they wait.
//!
//! Run (release, BENCHMARKS.md section "Projection with N bands"):
//! `nice -n 19 cargo run --release -p sh9 --example bands_bench [REPS]`

use sh9::layout::{EnvLayout, Layout, LayoutKind};
use sh9::ImageView;

const BANDS: [usize; 4] = [4, 5, 9, 17];

fn loadavg() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "?".into())
}

/// CPU time of this process so far, in seconds: the sum of the first field
/// (time on a CPU, ns) of every thread's schedstat.
fn cpu_seconds() -> f64 {
    let mut ns = 0u64;
    if let Ok(dir) = std::fs::read_dir("/proc/self/task") {
        for t in dir.flatten() {
            if let Ok(s) = std::fs::read_to_string(t.path().join("schedstat")) {
                ns += s
                    .split_whitespace()
                    .next()
                    .and_then(|v| v.parse::<u64>().ok())
                    .unwrap_or(0);
            }
        }
    }
    ns as f64 * 1e-9
}

/// CPU seconds of one call of `f`.
fn timed(f: impl FnOnce()) -> f64 {
    let t0 = cpu_seconds();
    f();
    cpu_seconds() - t0
}

fn image(l: &EnvLayout) -> Vec<f32> {
    let mut data = vec![0.0f32; 3 * l.width() * l.height()];
    for y in 0..l.height() {
        l.for_each_in_row(y, &mut |x, d, _| {
            let i = 3 * (y * l.width() + x);
            data[i] = (1.0 + d[0] + 0.5 * d[1] * d[2]) as f32;
            data[i + 1] = (1.0 + (3.0 * d[2]).sin()) as f32;
            data[i + 2] = (1.5 - d[1]) as f32;
        });
    }
    data
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let reps: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(7);
    let maps = [
        (LayoutKind::LatLong, 1024, 512),
        (LayoutKind::VCross, 768, 1024),
        (LayoutKind::Angular, 1000, 1000),
        (LayoutKind::Faces, 256, 1536),
    ];
    println!(
        "threads {}, {reps} interleaved repetitions, load average before: {}",
        rayon::current_num_threads(),
        loadavg()
    );
    println!();
    println!("| map | N | CPU t(9) min / median | CPU t(N) min / median | t(N)/t(9) (min) | N^2/9 | ratio / (N^2/9) |");
    println!("|---|---|---|---|---|---|---|");
    for (kind, w, h) in maps {
        let l = EnvLayout::new(kind, w, h).expect("layout");
        let data = image(&l);
        let img = ImageView::new(w, h, &data).expect("image");
        let mut base = Vec::new();
        let mut t: Vec<Vec<f64>> = vec![Vec::new(); BANDS.len()];
        for _ in 0..reps {
            base.push(timed(|| {
                std::hint::black_box(sh9::project(&img, &l).expect("nine"));
            }));
            for (k, &n) in BANDS.iter().enumerate() {
                t[k].push(timed(|| {
                    std::hint::black_box(sh9::sh::project(&img, &l, n).expect("bands"));
                }));
            }
        }
        let b_min = base.iter().copied().fold(f64::INFINITY, f64::min);
        let b_med = median(&mut base);
        for (k, &n) in BANDS.iter().enumerate() {
            let n_min = t[k].iter().copied().fold(f64::INFINITY, f64::min);
            let n_med = median(&mut t[k]);
            let ratio = n_min / b_min;
            let model = (n * n) as f64 / 9.0;
            println!(
                "| {} {w}x{h} | {n} | {:.2} / {:.2} ms | {:.2} / {:.2} ms | {:.2} | {:.2} | {:.2} |",
                kind.name(),
                1e3 * b_min,
                1e3 * b_med,
                1e3 * n_min,
                1e3 * n_med,
                ratio,
                model,
                ratio / model
            );
        }
    }
    println!();
    println!("load average after: {}", loadavg());
}
