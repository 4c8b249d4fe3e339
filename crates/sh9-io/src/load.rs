//! Loading: find the format from the content (magic bytes), with the file
//! extension only as a fallback hint, and dispatch to the decoder.

use std::path::Path;

use crate::validate::Limits;
use crate::{exr, hdr, ldr, pfm, Format, Image, IoError};

/// A decoded image and what the decoder wants the user to know.
#[derive(Clone, Debug, PartialEq)]
pub struct Loaded {
    /// The pixels, linear RGB, top row first.
    pub image: Image,
    /// The format the content was decoded as.
    pub format: Format,
    /// One-line notes, each naming the file (LDR clipping, EXPOSURE applied,
    /// extension disagreeing with the content...).
    pub warnings: Vec<String>,
}

/// Decodes an image held in memory. `name` (a file name or any label) is used
/// in messages and, when the magic bytes say nothing, its extension is used
/// as a hint. Works on every target, including wasm32. Uses the default
/// [`Limits`]; see [`load_bytes_with`].
///
/// # Errors
/// [`IoError::Empty`] for no bytes; [`IoError::UnknownFormat`] when the
/// content is none of the formats read; [`IoError::TooLarge`] when the
/// header claims more than the pixel limit; [`IoError::Truncated`],
/// [`IoError::Corrupt`], [`IoError::Dimensions`] or
/// [`IoError::Unsupported`] from the decoder.
pub fn load_bytes(bytes: &[u8], name: &str) -> Result<Loaded, IoError> {
    load_bytes_with(bytes, name, Limits::default())
}

/// [`load_bytes`] with an explicit size limit: a header claiming more than
/// `limits.max_pixels` is refused ([`IoError::TooLarge`]) before the decoder
/// allocates anything.
///
/// # Errors
/// As [`load_bytes`].
pub fn load_bytes_with(bytes: &[u8], name: &str, limits: Limits) -> Result<Loaded, IoError> {
    if bytes.is_empty() {
        return Err(IoError::Empty {
            file: name.to_owned(),
        });
    }
    let hint = Format::from_extension(Path::new(name));
    let (format, strict) = match Format::sniff(bytes) {
        Some(f) => (f, true),
        // Some Radiance writers omit the `#?RADIANCE` line; accept such a
        // file only when its name says .hdr and it starts like a header.
        None if hint == Some(Format::Hdr) && looks_like_headerless_hdr(bytes) => {
            (Format::Hdr, false)
        }
        None => {
            return Err(IoError::UnknownFormat {
                file: name.to_owned(),
            })
        }
    };
    let (image, mut warnings) = match format {
        Format::Hdr => hdr::decode(bytes, name, strict, limits)?,
        Format::Exr => exr::decode(bytes, name, limits)?,
        Format::Pfm => pfm::decode(bytes, name, limits)?,
        Format::Png | Format::Jpeg => ldr::decode(bytes, name, format, limits)?,
    };
    if let Some(note) = extension_note(name, format) {
        warnings.insert(0, note);
    }
    Ok(Loaded {
        image,
        format,
        warnings,
    })
}

/// The note when the content's format is not the one the name's extension
/// suggests (the first warning of a load).
pub(crate) fn extension_note(name: &str, format: Format) -> Option<String> {
    let hint = Format::from_extension(Path::new(name))?;
    (hint != format).then(|| {
        format!(
            "{name}: content is {} although the name suggests {}",
            format.long_name(),
            hint.long_name()
        )
    })
}

fn looks_like_headerless_hdr(bytes: &[u8]) -> bool {
    [&b"FORMAT="[..], b"EXPOSURE=", b"-Y ", b"+Y ", b"#"]
        .iter()
        .any(|p| bytes.starts_with(p))
}

#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
/// Reads and decodes an image file (see [`load_bytes`]), default limits.
///
/// # Errors
/// [`IoError::NotFound`], [`IoError::Unreadable`] (a directory),
/// [`IoError::NotRegular`], [`IoError::Read`] or [`IoError::TooLarge`] (by
/// file size) before decoding; then the errors of [`load_bytes`].
pub fn load(path: &Path) -> Result<Loaded, IoError> {
    load_with(path, Limits::default())
}

#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
/// Reads and decodes an image file with explicit limits. Only regular files
/// are read (a FIFO or a device is refused before it is opened, so nothing
/// blocks), and one larger than [`Limits::max_file_bytes`] is refused before
/// it is read.
///
/// # Errors
/// As [`load`].
pub fn load_with(path: &Path, limits: Limits) -> Result<Loaded, IoError> {
    let name = path.display().to_string();
    let bytes = crate::special::read_regular(path, &name, limits.max_file_bytes())?;
    load_bytes_with(&bytes, &name, limits)
}
