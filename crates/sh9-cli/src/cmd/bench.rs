//! `sh9 bench`: the projection's speed against a streaming read of the same
//! buffer, and end-to-end `coeffs` time against decoding alone.
//!
//! Baselines are measured in the same run, on the same buffers; figures are
//! medians of repeated runs. The output is a Markdown table for
//! BENCHMARKS.md.

use crate::error::{CliError, Result};
use clap::Args;
use sh9::layout::{EnvLayout, LayoutKind};
use sh9::ImageView;
use std::path::PathBuf;
use std::time::Instant;

const EXAMPLES: &str = "Examples:
  sh9 bench                                  # in-memory maps, 1 and 2 threads
  sh9 bench --files ../shared/probes/polyhaven/*.hdr  # also end to end per file
  sh9 bench --repeats 21 --threads 1,2,4
  # make a 16k input, then time decoding alone against decoding + projecting
  sh9 bench --files in.hdr --resample big.hdr --size 16384x8192
  sh9 bench --stream --files big.hdr";

#[derive(Args, Debug)]
#[command(before_help = EXAMPLES)]
pub struct BenchArgs {
    /// Repetitions per measurement (the median is reported).
    #[arg(long, default_value_t = 11)]
    pub repeats: usize,

    /// Thread counts to run the in-memory projection with.
    #[arg(long, value_delimiter = ',', default_value = "1,2")]
    pub threads: Vec<usize>,

    /// Files to time end to end (decode alone vs decode + project).
    #[arg(long, num_args = 1..)]
    pub files: Vec<PathBuf>,

    /// Also time a 4096x2048 map made by resampling the first file (written
    /// to a temporary Radiance HDR), end to end.
    #[arg(long)]
    pub upsample: bool,

    /// Write the first of --files box-resampled to --size as this file
    /// (format from the extension) and exit: inputs for benchmarks/*.sh.
    #[arg(long, value_name = "OUT", requires = "size")]
    pub resample: Option<PathBuf>,

    /// The size for --resample, WIDTHxHEIGHT.
    #[arg(long, value_name = "WxH", value_parser = crate::cmd::bench_stream::parse_size)]
    pub size: Option<(usize, usize)>,

    /// Only time --files through the streaming load (sh9_io::env::stream_env,
    /// what `sh9 coeffs` runs): decoding with the rows dropped vs decoding
    /// with the streamed projection, from the file.
    #[arg(long)]
    pub stream: bool,
}

pub(crate) fn median_ms(repeats: usize, mut f: impl FnMut()) -> f64 {
    // One untimed run first: page faults, the thread pool waking, caches.
    f();
    let mut t: Vec<f64> = (0..repeats.max(1))
        .map(|_| {
            let s = Instant::now();
            f();
            s.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    t.sort_by(|a, b| a.partial_cmp(b).unwrap());
    t[t.len() / 2]
}

pub fn run(args: BenchArgs) -> Result<()> {
    if let (Some(out), Some(size)) = (&args.resample, args.size) {
        return crate::cmd::bench_stream::resample(&args.files, size, out);
    }
    if args.stream {
        return crate::cmd::bench_stream::table(&args.files, args.repeats);
    }
    crate::cmd::bench_proj::table(&args.threads, args.repeats)?;
    if args.files.is_empty() {
        return Ok(());
    }
    println!();
    println!(
        "| file | size | decode ms | decode + project (sh9 coeffs work) ms | projection share |"
    );
    println!("|---|---|---|---|---|");
    let mut files: Vec<(String, Vec<u8>)> = Vec::new();
    for f in &args.files {
        let bytes = std::fs::read(f)
            .map_err(|e| sh9_io::IoError::from_read(&f.display().to_string(), &e))?;
        files.push((f.display().to_string(), bytes));
    }
    if args.upsample {
        let first = sh9_io::load_bytes(&files[0].1, &files[0].0)?.image;
        let big = first.resample_box(4096, 2048);
        let tmp = std::env::temp_dir().join(format!("sh9-bench-{}.hdr", std::process::id()));
        sh9_io::save(&tmp, &big, &sh9_io::SaveOptions::default())?;
        let bytes = std::fs::read(&tmp).map_err(|e| CliError::runtime(e.to_string()))?;
        let _ = std::fs::remove_file(&tmp);
        files.push((format!("{} resampled to 4096x2048", files[0].0), bytes));
    }
    for (name, bytes) in &files {
        let decode = median_ms(args.repeats, || {
            std::hint::black_box(sh9_io::load_bytes(bytes, name).unwrap());
        });
        let img = sh9_io::load_bytes(bytes, name)?.image;
        let full = median_ms(args.repeats, || {
            let img = sh9_io::load_bytes(bytes, name).unwrap().image;
            let kind = LayoutKind::detect(img.width, img.height, LayoutKind::Angular).unwrap();
            let layout = EnvLayout::new(kind, img.width, img.height).unwrap();
            let view = ImageView::new(img.width, img.height, &img.data).unwrap();
            std::hint::black_box(sh9::project(&view, &layout).unwrap());
        });
        println!(
            "| {name} | {}x{} | {decode:.2} | {full:.2} | {:.0}% |",
            img.width,
            img.height,
            100.0 * (full - decode).max(0.0) / full
        );
    }
    Ok(())
}
