//! The binding's error type and how it becomes a Python exception.
//!
//! - bad arguments (shape, dtype, layout, frame, NaN/Inf pixels, sizes that
//!   fit no layout) -> `ValueError`;
//! - file problems (missing, unreadable, corrupt, unsupported) -> `OSError`
//!   (`FileNotFoundError` for a missing file).
//!
//! Messages are the one-line messages of the `sh9` CLI, naming the file.

use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyRuntimeError, PyValueError};
use pyo3::PyErr;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Value,
    NotFound,
    Os,
    Runtime,
}

#[derive(Clone, Debug)]
pub struct Error {
    pub kind: Kind,
    pub msg: String,
}

pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    pub fn value(msg: impl std::fmt::Display) -> Self {
        Error {
            kind: Kind::Value,
            msg: msg.to_string(),
        }
    }

    pub fn os(msg: impl Into<String>) -> Self {
        Error {
            kind: Kind::Os,
            msg: msg.into(),
        }
    }

    pub fn runtime(msg: impl Into<String>) -> Self {
        Error {
            kind: Kind::Runtime,
            msg: msg.into(),
        }
    }

    /// The Python exception class name (reported per file by batches).
    pub fn type_name(&self) -> &'static str {
        match self.kind {
            Kind::Value => "ValueError",
            Kind::NotFound => "FileNotFoundError",
            Kind::Os => "OSError",
            Kind::Runtime => "RuntimeError",
        }
    }
}

impl From<sh9_io::IoError> for Error {
    fn from(e: sh9_io::IoError) -> Self {
        let kind = match e {
            sh9_io::IoError::NotFound { .. } => Kind::NotFound,
            _ => Kind::Os,
        };
        Error {
            kind,
            msg: e.to_string(),
        }
    }
}

impl From<sh9_io::LoadError> for Error {
    fn from(e: sh9_io::LoadError) -> Self {
        match e {
            sh9_io::LoadError::Io(io) => {
                let hint = io
                    .is_too_large()
                    .then(|| crate::options::hint(sh9_io::env::Hint::MaxPixels))
                    .flatten();
                let mut err = Error::from(io);
                if let Some(h) = hint {
                    err.msg = format!("{}; {h}", err.msg);
                }
                err
            }
            other => Error::value(other.with_hint(crate::options::hint)),
        }
    }
}

impl From<Error> for PyErr {
    fn from(e: Error) -> Self {
        match e.kind {
            Kind::Value => PyValueError::new_err(e.msg),
            Kind::NotFound => PyFileNotFoundError::new_err(e.msg),
            Kind::Os => PyOSError::new_err(e.msg),
            Kind::Runtime => PyRuntimeError::new_err(e.msg),
        }
    }
}
