//! `sh9 bench --stream` and `--resample`: the streaming load of big maps
//! against decoding alone, and the resampled inputs the benchmark scripts
//! under `benchmarks/` time.

use crate::cmd::bench::median_ms;
use crate::error::{CliError, Result};
use sh9::projection::StreamProjector;
use sh9::Layout;
use sh9_io::env::{stream_env, LoadOptions, Source};
use std::path::{Path, PathBuf};

/// `WIDTHxHEIGHT`, both at least 1.
pub fn parse_size(s: &str) -> std::result::Result<(usize, usize), String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("{s:?}: expected WIDTHxHEIGHT, e.g. 16384x8192"))?;
    let n = |v: &str| v.trim().parse::<usize>().ok().filter(|&v| v > 0);
    match (n(w), n(h)) {
        (Some(w), Some(h)) => Ok((w, h)),
        _ => Err(format!("{s:?}: expected WIDTHxHEIGHT, e.g. 16384x8192")),
    }
}

/// Writes the first of `files` box-resampled to `size` as `out`.
pub fn resample(files: &[PathBuf], (w, h): (usize, usize), out: &Path) -> Result<()> {
    let first = files
        .first()
        .ok_or_else(|| CliError::usage("--resample needs a file in --files"))?;
    let opts = LoadOptions {
        limits: sh9_io::Limits {
            max_pixels: u64::MAX,
        },
        ..Default::default()
    };
    let img = sh9_io::load_env(Source::Path(first), &opts)?.image;
    sh9_io::save(
        out,
        &img.resample_box(w, h),
        &sh9_io::SaveOptions::default(),
    )?;
    Ok(())
}

/// Medians of the streaming load per file: a plain read of the file, the
/// decode with the rows dropped, the projection alone (a block fed at every
/// row, no decode), and the decode with the streamed projection. The two
/// run on two threads, so on an idle machine the last tends to
/// max(decode, projection): the bound column.
pub fn table(files: &[PathBuf], repeats: usize) -> Result<()> {
    println!("| file | size | streamed | read ms | decode alone ms | project alone ms | decode + project ms | ratio | full overlap max(decode, project)/decode |");
    println!("|---|---|---|---|---|---|---|---|---|");
    let opts = LoadOptions {
        limits: sh9_io::Limits {
            max_pixels: u64::MAX,
        },
        ..Default::default()
    };
    for f in files {
        let read = median_ms(repeats, || {
            std::hint::black_box(std::fs::read(f).map(|b| b.len()).unwrap_or(0));
        });
        let mut info = None;
        let decode = median_ms(repeats, || {
            let env = stream_env(Source::Path(f), &opts, &mut |_, _, rows| {
                std::hint::black_box(rows);
            });
            info = env.ok();
        });
        let Some(env) = info else {
            return Err(CliError::runtime(format!(
                "{}: cannot be loaded",
                f.display()
            )));
        };
        let project = median_ms(repeats, || {
            std::hint::black_box(project_alone(&env.layout));
        });
        let full = median_ms(repeats, || {
            let mut proj: Option<StreamProjector> = None;
            let _ = stream_env(Source::Path(f), &opts, &mut |layout, y0, rows| {
                // As `sh9 coeffs` projects (`input::project_streamed`).
                let p = proj.get_or_insert_with(|| {
                    StreamProjector::new(layout.clone()).with_parallel(false)
                });
                let _ = p.feed(y0, rows);
            });
            std::hint::black_box(proj.map(|p| p.finish()));
        });
        println!(
            "| {} | {}x{} | {} | {read:.1} | {decode:.1} | {project:.1} | {full:.1} | {:.2} | {:.2} |",
            f.display(),
            env.width,
            env.height,
            env.streamed,
            full / decode,
            decode.max(project) / decode
        );
    }
    Ok(())
}

/// The streamed projection's work on its own: one block of
/// [`sh9_io::env::STREAM_ROWS`] rows fed at every row of the layout (the
/// arithmetic does not depend on the values).
fn project_alone(layout: &sh9::layout::EnvLayout) -> Option<sh9::projection::Projection> {
    let (w, h) = (layout.width(), layout.height());
    let rows = sh9_io::env::STREAM_ROWS;
    let block = vec![0.5f32; 3 * w * rows];
    let mut proj = StreamProjector::new(layout.clone());
    for y0 in (0..h).step_by(rows) {
        let k = rows.min(h - y0);
        proj.feed(y0, &block[..3 * w * k]).ok()?;
    }
    proj.finish().ok()
}

#[cfg(test)]
mod tests {
    use super::parse_size;

    #[test]
    fn sizes_parse_as_width_by_height() {
        assert_eq!(parse_size("16384x8192"), Ok((16384, 8192)));
        assert_eq!(parse_size("3X4"), Ok((3, 4)));
        for bad in ["0x5", "12", "axb", "5x", "-1x2"] {
            assert!(parse_size(bad).is_err(), "{bad}");
        }
    }
}
