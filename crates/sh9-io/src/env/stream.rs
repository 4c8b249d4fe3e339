//! [`stream_env`]: [`super::load_env`] for a consumer of row blocks.

use std::path::{Path, PathBuf};

use sh9::layout::{EnvLayout, LayoutKind};

use super::policy::RowPolicy;
use super::{check_exposure, load_env, resolve_layout, LoadError, LoadOptions, Source, Warning};
use crate::rows::{self, FaceRows, RowSource};
use crate::validate::Limits;
use crate::{Format, IoError};

/// Rows per block handed to the consumer (4 of the projection's fixed
/// 16-row blocks: 12.6 MB of f32 for a 16384-wide map).
pub const STREAM_ROWS: usize = 64;

/// Decoded blocks queued for the consumer. A deeper queue (6) gave no
/// measurable gain under load (the niced process gets a fixed share of the
/// cores, so the two threads cannot overlap there) and doubled the peak of
/// a 16k map (59 -> 110 MB).
const QUEUE: usize = 2;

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
    /// Whether the rows came a block at a time (Radiance HDR, PFM,
    /// scanline OpenEXR, six faces) or as one block after a whole decode
    /// (every other source).
    pub streamed: bool,
}

/// Loads a map exactly as [`load_env`] does (decode, pixel policy, exposure,
/// layout) and hands its rows to `rows(layout, y0, data)`, `data` being
/// whole rows of linear RGB from row `y0` on, each row once, top row first
/// within a block; blocks may come in any order (a PFM file, stored
/// bottom-up, gives its bottom block first). Radiance HDR, PFM and
/// single-part scanline OpenEXR files are decoded [`STREAM_ROWS`] rows at a
/// time (an OpenEXR chunk at a time) and six faces one face at a time, on
/// a thread of their own a block or two ahead of the consumer, so memory
/// stays a few blocks whatever the map's size; other sources (tiled or
/// multi-part EXR, PNG/JPEG, bytes, the embedded map) are decoded whole and
/// handed over as one block. When it returns an error, rows handed over so
/// far are void.
///
/// # Errors
/// The [`LoadError`] [`load_env`] gives for the same source and options.
pub fn stream_env(
    source: Source<'_>,
    opts: &LoadOptions,
    rows: &mut dyn FnMut(&EnvLayout, usize, &[f32]),
) -> Result<StreamedEnv, LoadError> {
    check_exposure(opts.exposure)?;
    if let Some(open) = open_rows(source, opts.limits)? {
        let (w, h) = open.source.size();
        // A layout the size does not fit is reported after the decode and
        // the policy, as load_env does: load whole.
        if let Ok(layout) = resolve_layout(&open.name, opts.layout, open.forced, w, h) {
            return stream_rows(open, layout, opts, rows);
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

/// A source opened for streaming, named as [`super::decode`] names it.
struct OpenRows {
    name: String,
    format: Option<Format>,
    forced: Option<LayoutKind>,
    source: Box<dyn RowSource>,
}

/// The row source for `source`, or `None` when it is decoded whole.
fn open_rows(source: Source<'_>, limits: Limits) -> Result<Option<OpenRows>, LoadError> {
    let faces = |name: String, paths: Vec<PathBuf>| -> Result<Option<OpenRows>, LoadError> {
        if paths.len() != 6 {
            return Ok(None);
        }
        Ok(Some(OpenRows {
            name,
            format: None,
            forced: Some(LayoutKind::Faces),
            source: Box::new(FaceRows::open(paths, limits)?),
        }))
    };
    match source {
        Source::Path(p) if p.is_dir() => faces(p.display().to_string(), crate::find_cube_faces(p)?),
        Source::Path(p) => {
            let name = p.display().to_string();
            Ok(
                rows::open_file(p, &name, limits)?.map(|(format, source)| OpenRows {
                    name,
                    format: Some(format),
                    forced: None,
                    source,
                }),
            )
        }
        Source::Faces(paths) => {
            let dir = paths
                .first()
                .and_then(|f| f.parent())
                .unwrap_or(Path::new("."));
            faces(format!("faces:{}", dir.display()), paths.to_vec())
        }
        _ => Ok(None),
    }
}

fn stream_rows(
    open: OpenRows,
    layout: EnvLayout,
    opts: &LoadOptions,
    rows: &mut dyn FnMut(&EnvLayout, usize, &[f32]),
) -> Result<StreamedEnv, LoadError> {
    let OpenRows {
        name,
        format,
        source: src,
        ..
    } = open;
    let (width, height) = src.size();
    let policy = RowPolicy::new(opts.pixels, opts.exposure, width);
    let finished = if opts.decode_thread {
        decode_overlapped(src, policy, &layout, rows)?
    } else {
        decode_inline(src, policy, &layout, rows)?
    };
    let Some((src, policy)) = finished else {
        let fmt = format.unwrap_or(Format::Hdr);
        return Err(IoError::corrupt(&name, fmt, "the decoder stopped early").into());
    };
    let mut warnings: Vec<Warning> = src.finish()?.into_iter().map(Warning::Decoder).collect();
    policy.finish(&name, &mut warnings)?;
    Ok(StreamedEnv {
        name,
        format,
        width,
        height,
        layout,
        warnings,
        streamed: true,
    })
}

/// A row source and its policy after the last block: `None` when the
/// decoder stopped early.
type Finished = Option<(Box<dyn RowSource>, RowPolicy)>;

/// Decodes on a thread of its own, a block or two ahead of the consumer
/// (the projection), so the two overlap; the consumer sends each block back
/// to be decoded into again (no fresh allocation, zeroing or page faults per
/// block). At most QUEUE + 2 blocks are alive (one decoding, QUEUE queued,
/// one consumed); an error ends the stream.
fn decode_overlapped(
    mut src: Box<dyn RowSource>,
    mut policy: RowPolicy,
    layout: &EnvLayout,
    rows: &mut dyn FnMut(&EnvLayout, usize, &[f32]),
) -> Result<Finished, IoError> {
    let (send, recv) = std::sync::mpsc::sync_channel::<Result<(usize, Vec<f32>), IoError>>(QUEUE);
    let (give_back, take_back) = std::sync::mpsc::channel::<Vec<f32>>();
    std::thread::scope(|scope| {
        let clean = src.clean();
        let decoder = scope.spawn(move || loop {
            let mut block = take_back.try_recv().unwrap_or_default();
            match src.next_rows(STREAM_ROWS, &mut block) {
                Ok(Some(y0)) => {
                    policy.rows(y0, &mut block, clean);
                    if send.send(Ok((y0, block))).is_err() {
                        return None;
                    }
                }
                Ok(None) => return Some((src, policy)),
                Err(e) => {
                    let _ = send.send(Err(e));
                    return None;
                }
            }
        });
        for item in recv {
            let (y0, block) = item?;
            rows(layout, y0, &block);
            let _ = give_back.send(block);
        }
        Ok(decoder.join().ok().flatten())
    })
}

/// Decodes on the caller's thread, one block at a time into the same
/// buffer, between the consumer's blocks: one thread in all.
fn decode_inline(
    mut src: Box<dyn RowSource>,
    mut policy: RowPolicy,
    layout: &EnvLayout,
    rows: &mut dyn FnMut(&EnvLayout, usize, &[f32]),
) -> Result<Finished, IoError> {
    let clean = src.clean();
    let mut block = Vec::new();
    while let Some(y0) = src.next_rows(STREAM_ROWS, &mut block)? {
        policy.rows(y0, &mut block, clean);
        rows(layout, y0, &block);
    }
    Ok(Some((src, policy)))
}
