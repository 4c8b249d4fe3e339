//! Errors and exit codes.
//!
//! Exit codes (documented in the README and in `sh9 --help`):
//! - 0: success;
//! - 1: the work failed: unreadable, corrupt or invalid input, or an output
//!   that could not be written;
//! - 2: usage error: unknown flag, bad value, conflicting options.

use std::fmt;

#[derive(Debug)]
pub enum CliError {
    /// Exit 2: the command line is wrong.
    Usage(String),
    /// Exit 1: the input or the environment is wrong.
    Runtime(String),
    /// Standard output was closed by its reader (`| head`): stop quietly,
    /// exit 0, print nothing.
    BrokenPipe,
}

impl CliError {
    /// Exit 2 with `msg` (a string or any library error).
    pub fn usage(msg: impl fmt::Display) -> Self {
        CliError::Usage(msg.to_string())
    }
    /// Exit 1 with `msg` (a string or any library error).
    pub fn runtime(msg: impl fmt::Display) -> Self {
        CliError::Runtime(msg.to_string())
    }
    pub fn exit_code(&self) -> i32 {
        match self {
            CliError::Usage(_) => 2,
            CliError::Runtime(_) => 1,
            CliError::BrokenPipe => 0,
        }
    }
    /// Whether main prints it (everything but a closed pipe).
    pub fn is_quiet(&self) -> bool {
        matches!(self, CliError::BrokenPipe)
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // One line, always: fold any newline a lower layer produced.
        let msg = match self {
            CliError::Usage(m) | CliError::Runtime(m) => m,
            CliError::BrokenPipe => "standard output closed",
        };
        write!(f, "{}", msg.replace('\n', " "))
    }
}

impl std::error::Error for CliError {}

impl From<sh9_io::IoError> for CliError {
    fn from(e: sh9_io::IoError) -> Self {
        let hint = e
            .is_too_large()
            .then(|| crate::input::hint(sh9_io::env::Hint::MaxPixels));
        match hint.flatten() {
            Some(h) => CliError::Runtime(format!("{e}; {h}")),
            None => CliError::Runtime(e.to_string()),
        }
    }
}

impl From<sh9_io::LoadError> for CliError {
    fn from(e: sh9_io::LoadError) -> Self {
        use sh9_io::LoadError as L;
        match e {
            L::BadExposure { exposure } => CliError::Usage(format!(
                "--exposure must be a positive number, got {exposure}"
            )),
            L::FacesLayout { .. } => CliError::Usage(e.to_string()),
            _ => CliError::Runtime(e.with_hint(crate::input::hint)),
        }
    }
}

pub type Result<T> = std::result::Result<T, CliError>;
