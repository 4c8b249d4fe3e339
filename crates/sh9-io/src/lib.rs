//! Image decoding and encoding for sh9.
//!
//! Reads Radiance `.hdr`, OpenEXR, PFM, PNG and JPEG into a linear RGB
//! [`Image`] (top row first) and writes `.hdr`, `.exr`, `.pfm`, `.png`,
//! `.jpg`. The format of an input is found from its content, the extension
//! being only a fallback hint. Every error is an [`IoError`] whose message is
//! one line naming the file; no input makes the decoders panic.
//!
//! [`env`](mod@env) is the one way in for every front end: an environment map from a
//! file, six faces, bytes or the embedded default, with size limits, the
//! pixel policy, the exposure and the layout (from the `sh9` math crate,
//! which has no I/O) applied in one order, and typed errors ([`LoadError`])
//! whose hints each front end words itself.
//!
//! Builds for `wasm32-unknown-unknown`: [`load_bytes`], [`env`](mod@env) with
//! [`env::Source::Bytes`] and [`encode`] work there; the filesystem
//! functions ([`load`], [`save`], [`write_atomic`]...) are only compiled for
//! targets with a filesystem.
#![forbid(unsafe_code)]
#![warn(missing_docs)]
#![warn(clippy::missing_errors_doc, clippy::missing_panics_doc)]

mod color;
mod embedded;
pub mod env;
mod error;
#[cfg(feature = "exr")]
mod exr;
#[cfg(not(feature = "exr"))]
#[path = "exr_off.rs"]
mod exr;
#[cfg(all(
    feature = "exr",
    not(all(target_arch = "wasm32", target_os = "unknown"))
))]
mod exr_stream;
mod format;
mod hdr;
#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
mod hdr_stream;
mod image;
#[cfg(feature = "ldr")]
mod ldr;
#[cfg(not(feature = "ldr"))]
#[path = "ldr_off.rs"]
mod ldr;
#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
mod pfm_stream;
#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
mod rows;
// The stand-ins are tested in every build (their tests call two of their
// functions each; the others have the same one-line body).
#[cfg(all(test, feature = "exr"))]
#[allow(dead_code)]
#[path = "exr_off.rs"]
mod exr_off;
#[cfg(all(test, feature = "ldr"))]
#[allow(dead_code)]
#[path = "ldr_off.rs"]
mod ldr_off;
mod load;
mod pfm;
mod save;
mod validate;
#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
mod walk;

#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
mod atomic;
#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
mod faces;
#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
mod special;

pub use crate::color::{decode_srgb8, encode_srgb8, srgb_eotf, srgb_oetf, tonemap, ToneMap};
pub use crate::embedded::{embedded_default, EMBEDDED_NAME};
pub use crate::env::{load_env, LoadError, LoadOptions, LoadedEnv, PixelPolicy, Source};
pub use crate::error::IoError;
pub use crate::format::Format;
pub use crate::image::Image;
pub use crate::load::{load_bytes, load_bytes_with, Loaded};
pub use crate::save::{
    check_finite_samples, encode, encode_rgba8_png, encode_rgba_f32_exr, output_format, SaveOptions,
};
pub use crate::validate::{check_pixels, sanitize, Limits, PixelReport, MAX_PIXELS};

#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
pub use crate::atomic::{check_writable, remove_temporary_files, write_atomic};
#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
pub use crate::faces::{find_cube_faces, load_cube_faces, load_cube_faces_with, FACE_NAMES};
#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
pub use crate::load::{load, load_with};
#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
pub use crate::save::{save, save_rgba8_png, save_rgba_f32_exr};
#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
pub use crate::special::{check_output, file_identity, read_regular, special_kind};
#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
pub use crate::walk::{walk_maps, WalkItem};
