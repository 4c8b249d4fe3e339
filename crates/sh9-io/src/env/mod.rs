//! One way in: an environment map from a file, a folder of six faces, six
//! face files, bytes or the embedded default, decoded within a size limit,
//! with the pixel policy, the exposure and the layout applied in one order
//! for every front end (the `sh9` CLI, the Python bindings, the viewer):
//!
//! 1. decode ([`crate::load_with`], [`crate::load_cube_faces_with`]) under
//!    [`Limits`], collecting the decoder's notes;
//! 2. the NaN/Inf / negative-pixel policy ([`PixelPolicy`]);
//! 3. the exposure factor (refused if it overflows a pixel);
//! 4. the layout: the one asked for, else the one the source forces (six
//!    faces), else detected from the aspect ratio (a square image is a
//!    Debevec angular probe), built once per size (the private `cache` module).
//!
//! [`stream_env`] is the same load for a consumer that takes rows (the
//! projection): Radiance HDR files are decoded and handed over a block of
//! rows at a time, the policy and the exposure applied to each block and
//! decided from the totals, with the same results, notes and errors;
//! every other source is loaded whole by [`load_env`] and handed over as
//! one block.
//!
//! Errors are [`LoadError`]s: one line naming the file, no front end's
//! flag; [`LoadError::hint`] gives the typed hint each front end words.

mod cache;
mod error;
mod policy;
#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
mod stream;

pub use error::{Hint, LoadError};
pub use policy::{
    apply as apply_pixel_policy, apply_exposure, check_exposure, decide as decide_pixel_policy,
    sanitize_into, scan_pixels, PixelPolicy, Warning,
};
#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
pub use stream::{stream_env, StreamedEnv, STREAM_ROWS};

use sh9::layout::{EnvLayout, LayoutKind};

use crate::validate::Limits;
use crate::{Format, Image};

#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
use std::path::{Path, PathBuf};

/// Where an environment map comes from.
#[derive(Clone, Copy, Debug)]
pub enum Source<'a> {
    /// An image file, or a directory holding six faces `px nx py ny pz nz`.
    #[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
    Path(&'a Path),
    /// Six face files in the order px nx py ny pz nz.
    #[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
    Faces(&'a [PathBuf]),
    /// An encoded image in memory; `name` is used in messages and its
    /// extension as a format hint.
    Bytes {
        /// The file's content.
        bytes: &'a [u8],
        /// A file name or label for messages; its extension is a hint.
        name: &'a str,
    },
    /// The map built into sh9 ([`crate::embedded_default`]), named
    /// `embedded:FILE`.
    Embedded,
}

/// How to load a map.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoadOptions {
    /// The layout, or `None` to detect it from the aspect ratio.
    pub layout: Option<LayoutKind>,
    /// Factor the radiance is multiplied by (after the pixel policy).
    pub exposure: f64,
    /// What to do with NaN/Inf and negative pixels.
    pub pixels: PixelPolicy,
    /// Size limits for the decoders.
    pub limits: Limits,
    /// Whether [`stream_env`] decodes a streamed file on a thread of its
    /// own, a block or two ahead of the consumer (`true`, the default: the
    /// decode and the consumer's work overlap), or on the caller's thread
    /// between the consumer's blocks (`false`: one thread in all, for a
    /// caller asked for one thread, or one that already keeps every core
    /// busy with other files). The result is the same bits either way.
    pub decode_thread: bool,
}

impl Default for LoadOptions {
    fn default() -> Self {
        LoadOptions {
            layout: None,
            exposure: 1.0,
            pixels: PixelPolicy::Refuse,
            limits: Limits::default(),
            decode_thread: true,
        }
    }
}

/// A decoded image before the policy, exposure and layout.
#[derive(Clone, Debug)]
pub struct Decoded {
    /// What to call it in messages and outputs.
    pub name: String,
    /// The format it was decoded from (`None` for six faces).
    pub format: Option<Format>,
    /// The pixels as stored (linear RGB, top row first), before any policy.
    pub image: Image,
    /// The layout the source forces (`faces` for six faces).
    pub forced: Option<LayoutKind>,
    /// The decoders' notes so far.
    pub warnings: Vec<Warning>,
}

/// A loaded, validated environment map with its layout.
#[derive(Clone, Debug)]
pub struct LoadedEnv {
    /// What to call it in messages and outputs (file name, `faces:DIR`,
    /// `embedded:FILE` or the bytes' label).
    pub name: String,
    /// The format it was decoded from (`None` for six faces).
    pub format: Option<Format>,
    /// Linear RGB radiance, top row first, after the pixel policy and the
    /// exposure.
    pub image: Image,
    /// The layout of `image`, with its exact texel solid angles.
    pub layout: EnvLayout,
    /// Every note for the user, in the order they arose.
    pub warnings: Vec<Warning>,
}

/// The name under which the embedded default map appears.
pub fn embedded_name() -> String {
    format!("embedded:{}", crate::embedded_default().0)
}

/// Decodes a source within `limits`, without the pixel policy (for callers
/// that want the pixels as stored, e.g. Python's `sh9.load`).
///
/// # Errors
/// [`LoadError::Io`] with any error of [`crate::load_with`],
/// [`crate::load_bytes_with`], [`crate::find_cube_faces`] or
/// [`crate::load_cube_faces_with`].
pub fn decode(source: Source<'_>, limits: Limits) -> Result<Decoded, LoadError> {
    let (name, bytes) = match source {
        #[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
        Source::Path(p) if p.is_dir() => {
            let faces = crate::find_cube_faces(p)?;
            return decode_faces(p.display().to_string(), &faces, limits);
        }
        #[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
        Source::Path(p) => {
            let loaded = crate::load_with(p, limits)?;
            return Ok(from_loaded(p.display().to_string(), loaded));
        }
        #[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
        Source::Faces(faces) => {
            let dir = faces
                .first()
                .and_then(|f| f.parent())
                .unwrap_or(Path::new("."));
            return decode_faces(format!("faces:{}", dir.display()), faces, limits);
        }
        Source::Bytes { bytes, name } => (name.to_owned(), bytes),
        Source::Embedded => (embedded_name(), crate::embedded_default().1),
    };
    let loaded = crate::load_bytes_with(bytes, &name, limits)?;
    Ok(from_loaded(name, loaded))
}

fn from_loaded(name: String, loaded: crate::Loaded) -> Decoded {
    Decoded {
        name,
        format: Some(loaded.format),
        image: loaded.image,
        forced: None,
        warnings: loaded.warnings.into_iter().map(Warning::Decoder).collect(),
    }
}

#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
fn decode_faces(name: String, faces: &[PathBuf], limits: Limits) -> Result<Decoded, LoadError> {
    let (image, notes) = crate::load_cube_faces_with(faces, limits)?;
    Ok(Decoded {
        name,
        format: None,
        image,
        forced: Some(LayoutKind::Faces),
        warnings: notes.into_iter().map(Warning::Decoder).collect(),
    })
}

/// Loads a map: decode, pixel policy, exposure, layout (module docs).
///
/// # Errors
/// [`LoadError::BadExposure`] before anything is read; then the errors of
/// [`decode`] and of [`finish`].
pub fn load_env(source: Source<'_>, opts: &LoadOptions) -> Result<LoadedEnv, LoadError> {
    check_exposure(opts.exposure)?;
    let decoded = decode(source, opts.limits)?;
    finish(decoded, opts)
}

/// Steps 2-4 on an already decoded image.
///
/// # Errors
/// [`LoadError::NonFinitePixels`] (refuse policy),
/// [`LoadError::BadExposure`] or [`LoadError::ExposureOverflow`], and the
/// errors of [`resolve_layout`].
pub fn finish(decoded: Decoded, opts: &LoadOptions) -> Result<LoadedEnv, LoadError> {
    let Decoded {
        name,
        format,
        mut image,
        forced,
        mut warnings,
    } = decoded;
    apply_pixel_policy(&name, &mut image, opts.pixels, &mut warnings)?;
    apply_exposure(&name, &mut image, opts.exposure)?;
    let layout = resolve_layout(&name, opts.layout, forced, image.width, image.height)?;
    Ok(LoadedEnv {
        name,
        format,
        image,
        layout,
        warnings,
    })
}

/// The layout of a `width x height` image named `name`: the one asked for,
/// else the one the source forces, else detected from the aspect ratio
/// (square = Debevec angular probe). Built once per size (the cache).
///
/// # Errors
/// [`LoadError::FacesLayout`] when six faces are asked to be another
/// layout; [`LoadError::UnknownLayout`] when none is given and the size
/// fits none; [`LoadError::LayoutMismatch`] when the size does not fit the
/// layout asked for.
pub fn resolve_layout(
    name: &str,
    asked: Option<LayoutKind>,
    forced: Option<LayoutKind>,
    width: usize,
    height: usize,
) -> Result<EnvLayout, LoadError> {
    let kind = match (asked, forced) {
        (Some(k), Some(f)) if k != f => {
            return Err(LoadError::FacesLayout {
                file: name.to_owned(),
                asked: k,
            })
        }
        (Some(k), _) => k,
        (None, Some(f)) => f,
        (None, None) => LayoutKind::detect(width, height, LayoutKind::Angular).map_err(|_| {
            LoadError::UnknownLayout {
                file: name.to_owned(),
                width,
                height,
            }
        })?,
    };
    cache::layout(kind, width, height).map_err(|source| LoadError::LayoutMismatch {
        file: name.to_owned(),
        source,
    })
}
