//! `sh9 bench-irradiance` (hidden): the speed figures of docs/irradiance.md,
//! each against a baseline measured in the same run.
//!
//! 1. A 1024x512 irradiance map from the nine coefficients against writing
//!    the same buffer with a plain fill loop (one thread and all threads).
//! 2. The brute-force 64x32 latlong map from a 1024x512 input, with the
//!    `f32` and `f64` texel kernels.
//! 3. The measured speed ratio brute force / nine coefficients at several
//!    output sizes T and input sizes S, next to RH2001's prediction T/9.
//!
//! Input: the embedded default map (Poly Haven royal_esplanade, 1024x512),
//! box-downsampled for the smaller S. Run in release mode:
//! `cargo run --release -p sh9-cli -- bench-irradiance`.

use crate::error::{CliError, Result};
use clap::Args as ClapArgs;
use sh9::irrmap::{irradiance_image_into, Quantity};
use sh9::layout::{EnvLayout, Layout, LayoutKind};
use sh9::reference::{irradiance_at, irradiance_at_f64, map_normals, Texels};
use sh9::{ImageView, ShCoeffs};
use std::hint::black_box;
use std::time::Instant;

const EXAMPLES: &str = "Examples:
  cargo run --release -p sh9-cli -- bench-irradiance   # the docs' figures
  sh9 bench-irradiance --quick                         # a smoke run";

#[derive(ClapArgs, Debug)]
#[command(before_help = EXAMPLES)]
pub struct Args {
    /// Fewer repetitions and sizes (a smoke run, not for reporting).
    #[arg(long)]
    pub quick: bool,
}

/// Process CPU time (user + system) in seconds, from /proc/self/stat
/// (Linux; clock ticks of 1/100 s). `None` elsewhere.
fn cpu_seconds() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the parenthesised command name; utime and stime are
    // fields 14 and 15 of the whole line, 12 and 13 after ") ".
    let rest = s.rsplit_once(") ")?.1;
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

/// Median wall time of `reps` runs of `f`, in seconds.
fn median_time(reps: usize, mut f: impl FnMut()) -> f64 {
    let mut t: Vec<f64> = (0..reps)
        .map(|_| {
            let t0 = Instant::now();
            f();
            t0.elapsed().as_secs_f64()
        })
        .collect();
    t.sort_by(|a, b| a.total_cmp(b));
    t[t.len() / 2]
}

fn one_thread<R: Send>(f: impl FnOnce() -> R + Send) -> Result<R> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .map_err(|e| CliError::runtime(format!("cannot build a thread pool: {e}")))?;
    Ok(pool.install(f))
}

/// The plain fill loop: one constant RGB per texel, in texel order.
fn fill_texels(buf: &mut [f32], v: [f32; 3]) {
    for px in buf.chunks_exact_mut(3) {
        px.copy_from_slice(&v);
    }
}

fn ms(s: f64) -> String {
    format!("{:.3}", 1e3 * s)
}

fn map_vs_fill(c: &ShCoeffs, reps: usize) -> Result<()> {
    let out = EnvLayout::with_size(LayoutKind::LatLong, 512).map_err(CliError::runtime)?;
    let mut buf = vec![0.0f32; 3 * out.width() * out.height()];
    println!("## Irradiance map 1024x512 from nine coefficients vs a fill of the same buffer\n");
    println!("median of {reps} runs, f32 RGB buffer of {} MB, allocated and touched once before timing\n", buf.len() * 4 / 1_000_000);
    println!("| threads | fill texel loop (ms) | slice fill (ms) | SH map (ms) | SH map / texel loop | SH map / slice fill |");
    println!("|---|---|---|---|---|---|");
    let row = |threads: String, buf: &mut Vec<f32>| {
        let v = black_box([0.25f32, 0.5, 0.75]);
        let t_loop = median_time(reps, || {
            fill_texels(buf, v);
            black_box(&*buf);
        });
        let t_fill = median_time(reps, || {
            buf.fill(black_box(0.5));
            black_box(&*buf);
        });
        let t_map = median_time(reps, || {
            irradiance_image_into(c, &out, Quantity::Irradiance, buf).expect("sized buffer");
            black_box(&*buf);
        });
        println!(
            "| {threads} | {} | {} | {} | {:.2} | {:.2} |",
            ms(t_loop),
            ms(t_fill),
            ms(t_map),
            t_map / t_loop,
            t_map / t_fill
        );
    };
    one_thread(|| row("1".into(), &mut buf))?;
    row(
        format!("{} (rayon)", rayon::current_num_threads()),
        &mut buf,
    );
    println!("\nThe fill loops are single-threaded in both rows (a memory-bound store); the map runs on the threads shown.\n");
    Ok(())
}

fn brute_64x32(img: &ImageView, layout: &EnvLayout) -> Result<()> {
    let out = EnvLayout::with_size(LayoutKind::LatLong, 32).map_err(CliError::runtime)?;
    let (_, normals) = map_normals(&out);
    println!(
        "## Brute force: 64x32 latlong map from a {}x{} latlong input\n",
        img.width, img.height
    );
    println!("| kernel | threads | setup (ms) | sum wall (s) | sum CPU (s) | ns per texel pair and core |");
    println!("|---|---|---|---|---|---|");
    let t0 = Instant::now();
    let t32 = Texels::<f32>::from_image(img, layout).map_err(CliError::runtime)?;
    let setup32 = t0.elapsed().as_secs_f64();
    let t0 = Instant::now();
    let t64 = Texels::<f64>::from_image(img, layout).map_err(CliError::runtime)?;
    let setup64 = t0.elapsed().as_secs_f64();
    let pairs = (normals.len() * t32.len()) as f64;
    let threads = rayon::current_num_threads();
    let run = |name: &str, setup: f64, f: &dyn Fn() -> Vec<[f64; 3]>| {
        let c0 = cpu_seconds();
        let t0 = Instant::now();
        black_box(f());
        let wall = t0.elapsed().as_secs_f64();
        let cpu = cpu_seconds().zip(c0).map(|(a, b)| a - b);
        println!(
            "| {name} | {threads} | {} | {wall:.3} | {} | {} |",
            ms(setup),
            cpu.map_or("n/a".into(), |c| format!("{c:.2}")),
            cpu.map_or("n/a".into(), |c| format!("{:.3}", 1e9 * c / pairs)),
        );
    };
    run("f32", setup32, &|| irradiance_at(&t32, &normals));
    run("f64", setup64, &|| irradiance_at_f64(&t64, &normals));
    println!(
        "\nT = {} normals, S = {} texels, T S = {} pairs. CPU time counts every thread of the process (1/100 s ticks).\n",
        normals.len(),
        t32.len(),
        pairs
    );
    Ok(())
}

fn ratios(full: &sh9_io::Image, quick: bool) -> Result<()> {
    println!("## Speed ratio: brute force / nine coefficients, against RH2001's T/9\n");
    println!("SH = projection of the input + the map; brute = texel setup + sum; wall time, {} threads.\n", rayon::current_num_threads());
    println!(
        "| input S | output T | SH (ms) | brute (ms) | measured ratio | T/9 | measured / (T/9) |"
    );
    println!("|---|---|---|---|---|---|---|");
    let in_sizes: &[usize] = if quick { &[128] } else { &[128, 256, 512] };
    let out_sizes: &[usize] = if quick { &[16] } else { &[16, 32, 64] };
    for &ih in in_sizes {
        let img = if ih == full.height {
            full.clone()
        } else {
            full.resample_box(2 * ih, ih)
        };
        let layout = EnvLayout::new(LayoutKind::LatLong, img.width, img.height)
            .map_err(CliError::runtime)?;
        let view = ImageView::new(img.width, img.height, &img.data).map_err(CliError::runtime)?;
        for &oh in out_sizes {
            let out = EnvLayout::with_size(LayoutKind::LatLong, oh).map_err(CliError::runtime)?;
            let mut buf = vec![0.0f32; 3 * out.width() * out.height()];
            let reps = if quick { 3 } else { 9 };
            let t_sh = median_time(reps, || {
                let c = sh9::project(&view, &layout).expect("sizes match");
                irradiance_image_into(&c, &out, Quantity::Irradiance, &mut buf)
                    .expect("sized buffer");
                black_box(&buf);
            });
            let t_brute = median_time(if quick { 1 } else { 3 }, || {
                let t = Texels::<f32>::from_image(&view, &layout).expect("sizes match");
                black_box(irradiance_at(&t, &map_normals(&out).1));
            });
            let t = (out.width() * out.height()) as f64;
            let ratio = t_brute / t_sh;
            println!(
                "| {}x{} ({}) | {}x{} ({}) | {} | {} | {:.0} | {:.0} | {:.2} |",
                img.width,
                img.height,
                img.width * img.height,
                out.width(),
                out.height(),
                t as usize,
                ms(t_sh),
                ms(t_brute),
                ratio,
                t / 9.0,
                ratio / (t / 9.0)
            );
        }
    }
    println!();
    Ok(())
}

pub fn run(args: Args) -> Result<()> {
    if cfg!(debug_assertions) {
        eprintln!("warning: a debug build; figures are only meaningful with --release");
    }
    let (name, bytes) = sh9_io::embedded_default();
    let full = sh9_io::load_bytes(bytes, name)?.image;
    let layout =
        EnvLayout::new(LayoutKind::LatLong, full.width, full.height).map_err(CliError::runtime)?;
    let view = ImageView::new(full.width, full.height, &full.data).map_err(CliError::runtime)?;
    let c = sh9::project(&view, &layout).map_err(CliError::runtime)?;
    println!(
        "# sh9 bench-irradiance (input: embedded {name}, {}x{})\n",
        full.width, full.height
    );
    map_vs_fill(&c, if args.quick { 5 } else { 51 })?;
    brute_64x32(&view, &layout)?;
    ratios(&full, args.quick)?;
    Ok(())
}
