//! Standard output, for every subcommand: the one place that decides what a
//! failed write means (issue 10, item 6). A full disk or an I/O error
//! (`> /dev/full`) is exit 1 with one line; a closed pipe (`| head`) ends the
//! command quietly, as the reader asked for no more.

use crate::error::{CliError, Result};
use std::io::Write;

/// Writes `text` to standard output and flushes it.
pub fn write(text: &str) -> Result<()> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())
        .and_then(|()| out.flush())
        .map_err(error)
}

/// Writes `text` and a newline.
pub fn line(text: &str) -> Result<()> {
    write(&format!("{text}\n"))
}

/// The CLI error of a failed write to standard output.
pub fn error(e: std::io::Error) -> CliError {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        return CliError::BrokenPipe;
    }
    let reason = e.to_string();
    // "No space left on device (os error 28)": the number says nothing more.
    let reason = match reason.find(" (os error") {
        Some(k) => &reason[..k],
        None => &reason,
    };
    CliError::runtime(format!("standard output: cannot write: {reason}"))
}
