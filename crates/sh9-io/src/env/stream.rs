//! [`stream_env`]: [`super::load_env`] for a consumer of row blocks.

use sh9::layout::EnvLayout;

use super::policy::RowPolicy;
use super::{check_exposure, load_env, resolve_layout, LoadError, LoadOptions, Source, Warning};
use crate::hdr_stream::HdrRows;
use crate::{Format, IoError};

/// Rows per block handed to the consumer (4 of the projection's fixed
/// 16-row blocks: 12.6 MB of f32 for a 16384-wide map).
pub const STREAM_ROWS: usize = 64;

/// What [`stream_env`] loaded (the rows went to the consumer).
#[derive(Clone, Debug)]
pub struct StreamedEnv {
    /// What to call it in messages and outputs.
    pub name: String,
    /// The format it was decoded from (`None` for six faces).
    pub format: Option<Format>,
    /// The image size.
    pub width: usize,
    /// The image size.
    pub height: usize,
    /// The layout the rows were handed over with.
    pub layout: EnvLayout,
    /// The notes [`load_env`] gives for the same source.
    pub warnings: Vec<Warning>,
    /// Whether the rows came a block at a time (Radiance HDR files) or as
    /// one block after a whole decode (every other source).
    pub streamed: bool,
}

/// Loads a map exactly as [`load_env`] does (decode, pixel policy, exposure,
/// layout) and hands its rows to `rows(layout, y0, data)`, `data` being
/// whole rows of linear RGB from row `y0` on, each row once, top row first
/// within a block; blocks of a file stored bottom-up come bottom block
/// first. A Radiance HDR file is decoded [`STREAM_ROWS`] rows at a time,
/// so memory stays a few blocks whatever the map's size; other sources
/// (EXR, PFM, PNG/JPEG, faces, bytes) are decoded whole and handed over as
/// one block. When it returns an error, rows handed over so far are void.
///
/// # Errors
/// The [`LoadError`] [`load_env`] gives for the same source and options.
pub fn stream_env(
    source: Source<'_>,
    opts: &LoadOptions,
    rows: &mut dyn FnMut(&EnvLayout, usize, &[f32]),
) -> Result<StreamedEnv, LoadError> {
    check_exposure(opts.exposure)?;
    if let Source::Path(path) = source {
        if !path.is_dir() {
            let name = path.display().to_string();
            if let Some(hdr) = HdrRows::open(path, &name, opts.limits)? {
                // A layout the size does not fit is reported after the
                // decode and the policy, as load_env does: load whole.
                if let Ok(layout) =
                    resolve_layout(&name, opts.layout, None, hdr.width(), hdr.height())
                {
                    return stream_hdr(hdr, name, layout, opts, rows);
                }
            }
        }
    }
    let env = load_env(source, opts)?;
    rows(&env.layout, 0, &env.image.data);
    Ok(StreamedEnv {
        name: env.name,
        format: env.format,
        width: env.image.width,
        height: env.image.height,
        layout: env.layout,
        warnings: env.warnings,
        streamed: false,
    })
}

fn stream_hdr(
    mut hdr: HdrRows,
    name: String,
    layout: EnvLayout,
    opts: &LoadOptions,
    rows: &mut dyn FnMut(&EnvLayout, usize, &[f32]),
) -> Result<StreamedEnv, LoadError> {
    let (width, height) = (hdr.width(), hdr.height());
    let mut policy = RowPolicy::new(opts.pixels, opts.exposure, width);
    // Decoding runs on its own thread, a block or two ahead of the policy
    // and the consumer (the projection), so the two overlap; blocks come
    // in file order and an error ends the stream.
    let (send, recv) = std::sync::mpsc::sync_channel::<Result<(usize, Vec<f32>), IoError>>(2);
    let finished = std::thread::scope(|scope| {
        let decoder = scope.spawn(move || loop {
            let mut block = Vec::new();
            match hdr.next_rows(STREAM_ROWS, &mut block) {
                Ok(Some((y0, _))) => {
                    if send.send(Ok((y0, block))).is_err() {
                        return None;
                    }
                }
                Ok(None) => return Some(hdr),
                Err(e) => {
                    let _ = send.send(Err(e));
                    return None;
                }
            }
        });
        for item in recv {
            let (y0, mut block) = item?;
            policy.rows(y0, &mut block);
            rows(&layout, y0, &block);
        }
        Ok::<_, IoError>(decoder.join().ok().flatten())
    })?;
    let Some(hdr) = finished else {
        return Err(IoError::corrupt(&name, Format::Hdr, "the decoder stopped early").into());
    };
    let mut warnings: Vec<Warning> = hdr.finish()?.into_iter().map(Warning::Decoder).collect();
    policy.finish(&name, &mut warnings)?;
    Ok(StreamedEnv {
        name,
        format: Some(Format::Hdr),
        width,
        height,
        layout,
        warnings,
        streamed: true,
    })
}
