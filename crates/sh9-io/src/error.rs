//! The one error type of the crate.
//!
//! Every variant carries the file name (as the caller gave it, or the `name`
//! passed to [`crate::load_bytes`]) and `Display` always renders exactly one
//! line of the form `FILE: what went wrong`, so command-line tools can print
//! it as is and batch jobs can log it next to thousands of others.

use std::fmt;

use crate::Format;

/// Everything that can go wrong while reading or writing an image.
#[derive(Debug)]
#[non_exhaustive]
pub enum IoError {
    /// The file does not exist.
    NotFound {
        /// The file as the caller named it.
        file: String,
    },
    /// The file exists but could not be read (a directory, an unlistable
    /// folder...).
    Unreadable {
        /// The file as the caller named it.
        file: String,
        /// Why, in words (from the operating system or the check).
        reason: String,
    },
    /// Reading failed in the operating system (permission, I/O error); the
    /// `io::Error` is kept as [`std::error::Error::source`].
    Read {
        /// The file as the caller named it.
        file: String,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// Not a regular file (a FIFO, a device, a socket): refused before any
    /// read, since reading one may block forever or never end.
    NotRegular {
        /// The file as the caller named it.
        file: String,
        /// What it is instead ("FIFO (named pipe)", "socket", ...).
        kind: &'static str,
    },
    /// The file claims more pixels than the limit (checked before the
    /// decoder allocates anything), or is larger than any image within the
    /// limit can be. `width`/`height` are 0 when only the file size is known.
    TooLarge {
        /// The file as the caller named it.
        file: String,
        /// Width the header claims, in pixels (0 if unknown).
        width: u64,
        /// Height the header claims, in pixels (0 if unknown).
        height: u64,
        /// Bytes of the file when the refusal is by file size, else 0.
        bytes: u64,
        /// The pixel limit in force ([`crate::Limits`]).
        limit: u64,
    },
    /// The file (or byte buffer) is empty.
    Empty {
        /// The file as the caller named it.
        file: String,
    },
    /// The content matches none of the formats sh9 reads.
    UnknownFormat {
        /// The file as the caller named it.
        file: String,
    },
    /// The data ends before the header says it should.
    Truncated {
        /// The file as the caller named it.
        file: String,
        /// The format the content was recognised as.
        format: Format,
        /// What was expected where the data ended.
        detail: String,
    },
    /// The data is malformed (bad header, corrupt run-length data, ...).
    Corrupt {
        /// The file as the caller named it.
        file: String,
        /// The format the content was recognised as.
        format: Format,
        /// What is malformed, in words.
        detail: String,
    },
    /// Zero, absurd or inconsistent image dimensions.
    Dimensions {
        /// The file as the caller named it.
        file: String,
        /// The dimensions and what is wrong with them.
        detail: String,
    },
    /// A valid file using a feature sh9 does not support.
    Unsupported {
        /// The file as the caller named it.
        file: String,
        /// The format the content was recognised as.
        format: Format,
        /// The feature that is not supported.
        detail: String,
    },
    /// The output cannot be written (bad extension, directory missing,
    /// invalid pixel buffer...).
    Write {
        /// The output file as the caller named it.
        file: String,
        /// Why it cannot be written, in words.
        reason: String,
    },
    /// Writing failed in the operating system (permission, disk full); the
    /// `io::Error` is kept as [`std::error::Error::source`].
    WriteFailed {
        /// The output file as the caller named it.
        file: String,
        /// The operating system's error.
        source: std::io::Error,
    },
}

impl IoError {
    /// The file name this error is about.
    pub fn file(&self) -> &str {
        match self {
            IoError::NotFound { file }
            | IoError::Unreadable { file, .. }
            | IoError::Read { file, .. }
            | IoError::NotRegular { file, .. }
            | IoError::TooLarge { file, .. }
            | IoError::WriteFailed { file, .. }
            | IoError::Empty { file }
            | IoError::UnknownFormat { file }
            | IoError::Truncated { file, .. }
            | IoError::Corrupt { file, .. }
            | IoError::Dimensions { file, .. }
            | IoError::Unsupported { file, .. }
            | IoError::Write { file, .. } => file,
        }
    }

    pub(crate) fn truncated(file: &str, format: Format, detail: impl Into<String>) -> Self {
        IoError::Truncated {
            file: file.to_owned(),
            format,
            detail: detail.into(),
        }
    }

    pub(crate) fn corrupt(file: &str, format: Format, detail: impl Into<String>) -> Self {
        IoError::Corrupt {
            file: file.to_owned(),
            format,
            detail: detail.into(),
        }
    }

    pub(crate) fn unsupported(file: &str, format: Format, detail: impl Into<String>) -> Self {
        IoError::Unsupported {
            file: file.to_owned(),
            format,
            detail: detail.into(),
        }
    }

    pub(crate) fn dimensions(file: &str, detail: impl Into<String>) -> Self {
        IoError::Dimensions {
            file: file.to_owned(),
            detail: detail.into(),
        }
    }

    pub(crate) fn write(file: &str, reason: impl Into<String>) -> Self {
        IoError::Write {
            file: file.to_owned(),
            reason: reason.into(),
        }
    }

    /// Maps an `std::io::Error` met while reading `file` (public so that the
    /// front ends word a missing or unreadable file of any kind as sh9-io
    /// does: `FILE: no such file`).
    pub fn from_read(file: &str, e: &std::io::Error) -> Self {
        match e.kind() {
            std::io::ErrorKind::NotFound => IoError::NotFound {
                file: file.to_owned(),
            },
            _ => IoError::Read {
                file: file.to_owned(),
                source: clone_io(e),
            },
        }
    }

    /// Whether raising the pixel limit (`--max-pixels` and its equivalents)
    /// would let this file through: front ends add their own hint.
    pub fn is_too_large(&self) -> bool {
        matches!(self, IoError::TooLarge { .. })
    }

    /// Maps an `std::io::Error` met while writing `file`.
    pub(crate) fn from_write(file: &str, e: &std::io::Error) -> Self {
        IoError::WriteFailed {
            file: file.to_owned(),
            source: clone_io(e),
        }
    }
}

/// An owned copy of an `io::Error` (kind and message; the OS code when there
/// is one), for errors built from a borrowed one.
fn clone_io(e: &std::io::Error) -> std::io::Error {
    match e.raw_os_error() {
        Some(code) => std::io::Error::from_raw_os_error(code),
        None => std::io::Error::new(e.kind(), e.to_string()),
    }
}

/// The words for an OS error in sh9's messages: short ones for the common
/// kinds, the system's text otherwise.
fn io_reason(e: &std::io::Error, writing: bool) -> String {
    match e.kind() {
        std::io::ErrorKind::NotFound if writing => "directory does not exist".to_owned(),
        std::io::ErrorKind::PermissionDenied => "permission denied".to_owned(),
        _ => e.to_string(),
    }
}

impl fmt::Display for IoError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let text = match self {
            IoError::NotFound { file } => format!("{file}: no such file"),
            IoError::Unreadable { file, reason } => format!("{file}: cannot read: {reason}"),
            IoError::Read { file, source } => {
                format!("{file}: cannot read: {}", io_reason(source, false))
            }
            IoError::NotRegular { file, kind } => {
                format!("{file}: is {kind}, not a regular file; sh9 reads only regular files")
            }
            IoError::TooLarge {
                file,
                width,
                height,
                bytes,
                limit,
            } => {
                if *bytes > 0 {
                    format!("{file}: file of {bytes} bytes is larger than any image within the limit of {limit} pixels")
                } else {
                    let n = u128::from(*width) * u128::from(*height);
                    format!("{file}: image claims {width}x{height} = {n} pixels, more than the limit of {limit} pixels")
                }
            }
            IoError::Empty { file } => format!("{file}: empty file"),
            IoError::UnknownFormat { file } => format!(
                "{file}: not an image sh9 can read (expected Radiance .hdr, OpenEXR, PFM, PNG or JPEG)"
            ),
            IoError::Truncated {
                file,
                format,
                detail,
            } => format!("{file}: truncated {}: {detail}", format.long_name()),
            IoError::Corrupt {
                file,
                format,
                detail,
            } => format!("{file}: corrupt {}: {detail}", format.long_name()),
            IoError::Dimensions { file, detail } => format!("{file}: {detail}"),
            IoError::Unsupported {
                file,
                format,
                detail,
            } => format!("{file}: unsupported {}: {detail}", format.long_name()),
            IoError::Write { file, reason } => format!("{file}: {reason}"),
            IoError::WriteFailed { file, source } => {
                format!("{file}: cannot write: {}", io_reason(source, true))
            }
        };
        // One line, whatever a file name or an upstream message contains.
        let one_line: String = text
            .chars()
            .map(|c| if c == '\n' || c == '\r' { ' ' } else { c })
            .collect();
        f.write_str(&one_line)
    }
}

impl std::error::Error for IoError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            IoError::Read { source, .. } | IoError::WriteFailed { source, .. } => Some(source),
            _ => None,
        }
    }
}
