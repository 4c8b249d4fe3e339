//! Crash-safe output: write to a temporary file next to the target, fsync,
//! then rename over it, so a reader never sees a half-written image and an
//! error leaves nothing behind.
//!
//! Temporary files are named `.NAME.PID.N.sh9tmp` beside the destination
//! `NAME` (hidden, with the writing process's id): one left by a killed run
//! (SIGKILL, power loss) is recognisable and safe to delete. Every live one
//! is registered, so a signal handler can remove them
//! ([`remove_temporary_files`]) before the process exits.

use std::fs::{self, File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;

use crate::IoError;

static COUNTER: AtomicU64 = AtomicU64::new(0);

/// The temporary files being written now, and how many outputs this process
/// has renamed into place. Renames happen under the lock, so a signal
/// handler that takes it sees either a temporary file or a finished output.
struct Registry {
    pending: Vec<PathBuf>,
    committed: usize,
    closed: bool,
}

static REGISTRY: Mutex<Registry> = Mutex::new(Registry {
    pending: Vec::new(),
    committed: 0,
    closed: false,
});

fn registry() -> std::sync::MutexGuard<'static, Registry> {
    REGISTRY.lock().unwrap_or_else(|p| p.into_inner())
}

/// Removes every temporary file this process is writing and stops new ones
/// from being created or renamed into place; returns how many outputs were
/// already complete. For a signal handler about to exit: the lock is kept
/// closed, so no output appears after it returns.
pub fn remove_temporary_files() -> usize {
    let mut r = registry();
    for p in r.pending.drain(..) {
        let _ = fs::remove_file(p);
    }
    r.closed = true;
    r.committed
}

/// The directory a path's file lives in (`.` for a bare file name).
fn parent_dir(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// Removes the temporary file unless disarmed (also on panic in the writer).
struct TempGuard {
    path: PathBuf,
    armed: bool,
}

impl Drop for TempGuard {
    fn drop(&mut self) {
        let mut r = registry();
        if self.armed {
            let _ = fs::remove_file(&self.path);
        }
        r.pending.retain(|p| p != &self.path);
    }
}

fn interrupted(file: &str) -> IoError {
    IoError::write(file, "interrupted; nothing was written")
}

fn create_temp(dir: &Path, name: &str, file: &str) -> Result<(File, PathBuf), IoError> {
    let pid = std::process::id();
    let mut last = None;
    for _ in 0..64 {
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let tmp = dir.join(format!(".{name}.{pid}.{n}.sh9tmp"));
        let mut r = registry();
        if r.closed {
            return Err(interrupted(file));
        }
        match OpenOptions::new().write(true).create_new(true).open(&tmp) {
            Ok(f) => {
                r.pending.push(tmp.clone());
                return Ok((f, tmp));
            }
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => last = Some(e),
            Err(e) => return Err(dir_error(file, dir, &e)),
        }
    }
    Err(IoError::from_write(
        file,
        &last.unwrap_or_else(|| std::io::Error::other("cannot create a temporary file")),
    ))
}

fn dir_error(file: &str, dir: &Path, e: &std::io::Error) -> IoError {
    let d = dir.display();
    let reason = match e.kind() {
        std::io::ErrorKind::NotFound => format!("directory {d} does not exist"),
        std::io::ErrorKind::PermissionDenied => {
            format!("directory {d} is not writable (permission denied)")
        }
        _ => format!("cannot write in directory {d}: {e}"),
    };
    IoError::write(file, reason)
}

fn file_name(path: &Path, file: &str) -> Result<String, IoError> {
    path.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| IoError::write(file, "not a file name"))
}

/// Writes a file atomically: `f` writes into a buffered temporary file in the
/// target's directory, which is then flushed, fsynced and renamed over
/// `path`. If `f` or any step fails (or panics) the temporary file is
/// removed and `path` is untouched.
///
/// # Errors
/// [`IoError::Write`] when `path` is a directory, a special file or has no
/// file name, or when the process is being interrupted; [`IoError::WriteFailed`]
/// when creating, writing, syncing or renaming the temporary file fails;
/// any error `f` returns.
pub fn write_atomic(
    path: &Path,
    f: impl FnOnce(&mut dyn Write) -> Result<(), IoError>,
) -> Result<(), IoError> {
    let file = path.display().to_string();
    crate::special::check_output(path, &[])?;
    let name = file_name(path, &file)?;
    let dir = parent_dir(path);
    let (tmp_file, tmp_path) = create_temp(&dir, &name, &file)?;
    let mut guard = TempGuard {
        path: tmp_path,
        armed: true,
    };
    let mut w = BufWriter::new(tmp_file);
    f(&mut w)?;
    let tmp_file = w
        .into_inner()
        .map_err(|e| IoError::from_write(&file, e.error()))?;
    tmp_file
        .sync_all()
        .map_err(|e| IoError::from_write(&file, &e))?;
    drop(tmp_file);
    {
        let mut r = registry();
        if r.closed {
            return Err(interrupted(&file));
        }
        fs::rename(&guard.path, path).map_err(|e| IoError::from_write(&file, &e))?;
        r.committed += 1;
        guard.armed = false;
    }
    // Make the rename itself durable where the platform allows it.
    #[cfg(unix)]
    if let Ok(d) = File::open(&dir) {
        let _ = d.sync_all();
    }
    Ok(())
}

/// Fails fast, before long work, if `path` cannot be written: its directory
/// must exist and accept new files, and `path` must not be a directory.
///
/// # Errors
/// [`IoError::Write`] when `path` is a directory or a special file, has no
/// file name, or its directory is missing or not a directory;
/// [`IoError::WriteFailed`] when a trial file cannot be created there.
pub fn check_writable(path: &Path) -> Result<(), IoError> {
    let file = path.display().to_string();
    crate::special::check_output(path, &[])?;
    let name = file_name(path, &file)?;
    let dir = parent_dir(path);
    match fs::metadata(&dir) {
        Ok(m) if m.is_dir() => {}
        Ok(_) => {
            return Err(IoError::write(
                &file,
                format!("{} is not a directory", dir.display()),
            ))
        }
        Err(e) => return Err(dir_error(&file, &dir, &e)),
    }
    // The only reliable writability test is to try.
    let (probe, probe_path) = create_temp(&dir, &name, &file)?;
    drop(probe);
    let _ = fs::remove_file(&probe_path);
    Ok(())
}
