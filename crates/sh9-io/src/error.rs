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
    NotFound { file: String },
    /// The file exists but could not be read (permission, a directory, I/O).
    Unreadable { file: String, reason: String },
    /// The file (or byte buffer) is empty.
    Empty { file: String },
    /// The content matches none of the formats sh9 reads.
    UnknownFormat { file: String },
    /// The data ends before the header says it should.
    Truncated {
        file: String,
        format: Format,
        detail: String,
    },
    /// The data is malformed (bad header, corrupt run-length data, ...).
    Corrupt {
        file: String,
        format: Format,
        detail: String,
    },
    /// Zero, absurd or inconsistent image dimensions.
    Dimensions { file: String, detail: String },
    /// A valid file using a feature sh9 does not support.
    Unsupported {
        file: String,
        format: Format,
        detail: String,
    },
    /// The output cannot be written (bad extension, directory missing,
    /// permission, disk full, invalid pixel buffer...).
    Write { file: String, reason: String },
}

impl IoError {
    /// The file name this error is about.
    pub fn file(&self) -> &str {
        match self {
            IoError::NotFound { file }
            | IoError::Unreadable { file, .. }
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
            std::io::ErrorKind::PermissionDenied => IoError::Unreadable {
                file: file.to_owned(),
                reason: "permission denied".to_owned(),
            },
            _ => IoError::Unreadable {
                file: file.to_owned(),
                reason: e.to_string(),
            },
        }
    }

    /// Maps an `std::io::Error` met while writing `file`.
    pub(crate) fn from_write(file: &str, e: &std::io::Error) -> Self {
        let reason = match e.kind() {
            std::io::ErrorKind::NotFound => "directory does not exist".to_owned(),
            std::io::ErrorKind::PermissionDenied => "permission denied".to_owned(),
            _ => e.to_string(),
        };
        IoError::Write {
            file: file.to_owned(),
            reason: format!("cannot write: {reason}"),
        }
    }
}

impl fmt::Display for IoError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let text = match self {
            IoError::NotFound { file } => format!("{file}: no such file"),
            IoError::Unreadable { file, reason } => format!("{file}: cannot read: {reason}"),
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
        };
        // One line, whatever a file name or an upstream message contains.
        let one_line: String = text
            .chars()
            .map(|c| if c == '\n' || c == '\r' { ' ' } else { c })
            .collect();
        f.write_str(&one_line)
    }
}

impl std::error::Error for IoError {}
