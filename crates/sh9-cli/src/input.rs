//! The flags every subcommand that reads an environment map shares, turned
//! into a call of the one loading API (`sh9_io::env`): file, directory of
//! six faces, `--faces` list, or the embedded default. The policy (limits,
//! NaN/Inf, exposure, layout) lives there; this file only parses flags and
//! words the hints as flags (`hint`).

use crate::error::{CliError, Result};
use clap::Args;
use sh9::layout::{EnvLayout, LayoutKind};
use sh9::ImageView;
use sh9_io::env::{Hint, LoadOptions, PixelPolicy, Source, Warning};
use sh9_io::Image;
use std::path::{Path, PathBuf};

/// Flags shared by every command that reads an environment map.
#[derive(Args, Debug, Clone)]
pub struct EnvArgs {
    #[arg(long, value_name = "LAYOUT", value_parser = parse_layout, help = layout_help())]
    pub layout: Option<LayoutKind>,

    /// Six cube faces in the order px nx py ny pz nz (OpenGL cube-map
    /// orientation), instead of FILE.
    #[arg(long, num_args = 6, value_name = "FACE")]
    pub faces: Option<Vec<PathBuf>>,

    /// Multiply the input radiance by this factor before anything else.
    #[arg(long, default_value_t = 1.0, value_name = "FACTOR")]
    pub exposure: f64,

    /// Replace NaN/Inf pixels by 0 and clamp negative ones to 0 (reported on
    /// stderr) instead of refusing the file.
    #[arg(long)]
    pub sanitize: bool,

    /// Refuse images with more pixels than this, before decoding them
    /// (default 134217728 = 16384x8192, a 16k latlong: 1.5 GiB decoded).
    #[arg(long, value_name = "N", default_value_t = sh9_io::MAX_PIXELS as u64,
          value_parser = clap::value_parser!(u64).range(1..))]
    pub max_pixels: u64,
}

impl Default for EnvArgs {
    fn default() -> Self {
        EnvArgs {
            layout: None,
            faces: None,
            exposure: 1.0,
            sanitize: false,
            max_pixels: sh9_io::MAX_PIXELS as u64,
        }
    }
}

/// The threads this process may keep busy: the size of rayon's global pool
/// (`RAYON_NUM_THREADS`, else one per core), read once; `main` reads it
/// first, on the main thread, so that a worker of another pool (a batch's)
/// still sees the whole count.
pub fn total_threads() -> usize {
    static TOTAL: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *TOTAL.get_or_init(rayon::current_num_threads)
}

impl EnvArgs {
    /// The loading options these flags say. A streamed file decodes on a
    /// thread of its own only where that thread has a core to itself: not
    /// with one thread (`RAYON_NUM_THREADS=1` means one thread in all), and
    /// not inside a worker of a batch (`--jsonl` over many files) whose
    /// workers already take every thread (issue 12 item 6).
    pub fn load_options(&self) -> LoadOptions {
        let busy = match rayon::current_thread_index() {
            Some(_) => rayon::current_num_threads(), // a pool's worker
            None => 1,
        };
        let spare_core = total_threads() > busy;
        LoadOptions {
            layout: self.layout,
            exposure: self.exposure,
            pixels: if self.sanitize {
                PixelPolicy::Sanitize
            } else {
                PixelPolicy::Refuse
            },
            limits: sh9_io::Limits {
                max_pixels: self.max_pixels,
            },
            decode_thread: spare_core,
        }
    }
}

/// The CLI's words for a hint of sh9-io.
pub fn hint(h: Hint) -> Option<&'static str> {
    Some(match h {
        Hint::Layout => "pass --layout",
        Hint::SanitizeNonFinite => "pass --sanitize to replace them with 0",
        Hint::SanitizeNegative => "--sanitize clamps them to 0",
        Hint::MaxPixels => "pass --max-pixels to raise the limit",
        Hint::Exposure => "pass a smaller --exposure",
        _ => return None,
    })
}

/// A warning of sh9-io with the CLI's hint.
pub fn warning_text(w: &Warning) -> String {
    w.with_hint(hint)
}

pub fn parse_layout(s: &str) -> std::result::Result<LayoutKind, String> {
    s.parse::<LayoutKind>().map_err(|e| e.to_string())
}

/// The `--layout` help, from the core's one list of names and aliases.
pub fn layout_help() -> String {
    format!(
        "Layout of the input: {}. Default: detected from the aspect ratio (2:1 latlong, 3:4 vcross, 4:3 hcross, 1:6 stacked faces); a square image is taken as a Debevec angular probe unless `--layout mirrorball` is given.",
        LayoutKind::names_text()
    )
}

/// A loaded, validated environment map with its layout.
pub struct EnvInput {
    /// What to call it in messages and outputs (the path, or
    /// `embedded:royal_esplanade_1k.hdr`).
    pub name: String,
    /// The pixels; from [`project_streamed`] only the size (no data: the
    /// rows went into the projection and were not kept).
    pub image: Image,
    pub layout: EnvLayout,
    pub warnings: Vec<String>,
}

impl EnvInput {
    pub fn view(&self) -> ImageView<'_> {
        self.image.view()
    }
}

/// Name under which the embedded default map appears.
pub fn embedded_name() -> String {
    sh9_io::env::embedded_name()
}

/// Loads the map named by `path` (or the embedded default when `None` and
/// no `--faces`) with `sh9_io::env::load_env`.
pub fn load_env(path: Option<&Path>, args: &EnvArgs) -> Result<EnvInput> {
    let env = sh9_io::load_env(source(path, args)?, &args.load_options())?;
    Ok(EnvInput {
        name: env.name,
        image: env.image,
        layout: env.layout,
        warnings: env.warnings.iter().map(warning_text).collect(),
    })
}

/// The source FILE or `--faces` name (the embedded map for neither).
fn source<'a>(path: Option<&'a Path>, args: &'a EnvArgs) -> Result<Source<'a>> {
    Ok(match (&args.faces, path) {
        (Some(_), Some(p)) => {
            return Err(CliError::usage(format!(
                "give either FILE ({}) or --faces, not both",
                p.display()
            )))
        }
        (Some(faces), None) => Source::Faces(faces),
        (None, Some(p)) => Source::Path(p),
        (None, None) => Source::Embedded,
    })
}

/// The projection of the map at `path` (or the embedded default), loaded
/// by `sh9_io::env::stream_env`: a Radiance HDR file goes into the
/// projection a block of rows at a time, so a 16k map needs a few blocks of
/// memory instead of 1.5 GiB; other formats are loaded whole. Same policy,
/// notes, errors and bits as `load_env` then `project_detailed`. The input
/// returned holds the size but no pixels.
pub fn project_streamed(
    path: Option<&Path>,
    args: &EnvArgs,
) -> Result<(EnvInput, sh9::projection::Projection)> {
    use sh9::projection::StreamProjector;
    let source = source(path, args)?;
    let opts = args.load_options();
    // The other cores are busy, decoding this file (its decoder thread) or
    // projecting other files (a batch's workers): the blocks are projected
    // on this thread alone, instead of the pool's workers taking turns with
    // the decoder or stealing from each other (issue 12 items 2 and 6).
    let mut proj: Option<StreamProjector> = None;
    let mut fed = Ok(());
    let env = sh9_io::env::stream_env(source, &opts, &mut |layout, y0, rows| {
        let p =
            proj.get_or_insert_with(|| StreamProjector::new(layout.clone()).with_parallel(false));
        if fed.is_ok() {
            fed = p.feed(y0, rows);
        }
    })?;
    let err = |e: sh9::Error| CliError::runtime(format!("{}: {e}", env.name));
    fed.map_err(err)?;
    let projection = match proj {
        Some(p) => p.finish().map_err(err)?,
        None => StreamProjector::new(env.layout.clone())
            .finish()
            .map_err(err)?,
    };
    let input = EnvInput {
        name: env.name.clone(),
        image: Image {
            width: env.width,
            height: env.height,
            data: Vec::new(),
        },
        layout: env.layout.clone(),
        warnings: env.warnings.iter().map(warning_text).collect(),
    };
    Ok((input, projection))
}

/// Refuses an output that is the same file as any input of the map (the
/// file, the faces of a faces folder, `--faces`), through links too: a
/// usage error (exit 2) before any work, so `-o in.hdr` never destroys the
/// input (issue 10). sh9-io decides what "the same file" is.
pub fn refuse_output_onto_inputs(output: &Path, file: Option<&Path>, env: &EnvArgs) -> Result<()> {
    let mut inputs: Vec<&Path> = env.faces.iter().flatten().map(PathBuf::as_path).collect();
    inputs.extend(file);
    refuse_output_onto(output, &inputs)
}

/// [`refuse_output_onto_inputs`] for any list of inputs (a folder stands
/// for the files in it, e.g. six faces). Also refuses an existing output
/// that is not a regular file (a FIFO, a device).
pub fn refuse_output_onto(output: &Path, inputs: &[&Path]) -> Result<()> {
    let mut all: Vec<PathBuf> = Vec::new();
    for f in inputs {
        all.push(f.to_path_buf());
        if let Ok(dir) = std::fs::read_dir(f) {
            all.extend(dir.flatten().map(|e| e.path()));
        }
    }
    let refs: Vec<&Path> = all.iter().map(PathBuf::as_path).collect();
    sh9_io::check_output(output, &refs).map_err(|e| CliError::usage(e.to_string()))
}
