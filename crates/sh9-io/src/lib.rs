//! Image decoding and encoding for sh9.
//!
//! Reads Radiance `.hdr`, OpenEXR, PFM, PNG and JPEG into a linear RGB
//! [`Image`] (top row first) and writes `.hdr`, `.exr`, `.pfm`, `.png`,
//! `.jpg`. The format of an input is found from its content, the extension
//! being only a fallback hint. Every error is an [`IoError`] whose message is
//! one line naming the file; no input makes the decoders panic.
//!
//! Independent of the `sh9` math crate. Builds for `wasm32-unknown-unknown`:
//! [`load_bytes`] and [`encode`] work there; the filesystem functions
//! ([`load`], [`save`], [`write_atomic`]...) are only compiled for targets
//! with a filesystem.
#![forbid(unsafe_code)]

mod color;
mod embedded;
mod error;
mod exr;
mod format;
mod hdr;
mod image;
mod ldr;
mod load;
mod pfm;
mod save;
mod validate;

#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
mod atomic;
#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
mod faces;

pub use crate::color::{decode_srgb8, encode_srgb8, srgb_eotf, srgb_oetf, tonemap, ToneMap};
pub use crate::embedded::{embedded_default, EMBEDDED_NAME};
pub use crate::error::IoError;
pub use crate::format::Format;
pub use crate::image::Image;
pub use crate::load::{load_bytes, Loaded};
pub use crate::save::{encode, encode_rgba8_png, encode_rgba_f32_exr, output_format, SaveOptions};
pub use crate::validate::{check_pixels, sanitize, PixelReport, MAX_PIXELS};

#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
pub use crate::atomic::{check_writable, write_atomic};
#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
pub use crate::faces::{find_cube_faces, load_cube_faces, FACE_NAMES};
#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
pub use crate::load::load;
#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
pub use crate::save::{save, save_rgba8_png, save_rgba_f32_exr};
