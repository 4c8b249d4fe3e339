//! A quiet headless start. sh9 renders offscreen and needs no window
//! system, but the Vulkan loader's WSI layers and EGL probe Wayland, and
//! libwayland prints `error: XDG_RUNTIME_DIR is invalid or not set in the
//! environment.` when that variable is missing (containers, CI, ssh
//! sessions without a login manager), on successful runs too. Giving the
//! process a private runtime directory when none is set keeps the probe
//! quiet; a real failure still comes back as [`crate::RenderError::NoAdapter`],
//! which says what to install.

use std::path::{Path, PathBuf};

/// The variable libwayland reads; it must name an absolute path.
const VAR: &str = "XDG_RUNTIME_DIR";

/// Sets `XDG_RUNTIME_DIR` to a private directory (`$TMPDIR/sh9-runtime-UID`,
/// mode 0700 as the XDG Base Directory specification requires) when it is
/// unset or not an absolute path. Front ends call it first thing in `main`,
/// before any thread is started (changing the environment is only safe
/// while the process has one thread). Does nothing when the directory
/// cannot be made ours.
pub fn prepare_headless_env() {
    let set = std::env::var_os(VAR).is_some_and(|d| Path::new(&d).is_absolute());
    if set {
        return;
    }
    if let Some(dir) = private_dir() {
        std::env::set_var(VAR, dir);
    }
}

#[cfg(unix)]
fn private_dir() -> Option<PathBuf> {
    use std::os::unix::fs::{DirBuilderExt, MetadataExt, PermissionsExt};
    // The uid of this process: the owner of /proc/self (Linux); elsewhere
    // the pid keeps the name private to this run.
    let id = std::fs::metadata("/proc/self")
        .map(|m| m.uid().to_string())
        .unwrap_or_else(|_| format!("pid{}", std::process::id()));
    let dir = std::env::temp_dir().join(format!("sh9-runtime-{id}"));
    let _ = std::fs::DirBuilder::new().mode(0o700).create(&dir);
    let m = std::fs::symlink_metadata(&dir).ok()?;
    let mine = std::fs::metadata("/proc/self").map_or(true, |p| p.uid() == m.uid());
    (m.is_dir() && mine && m.permissions().mode() & 0o077 == 0).then_some(dir)
}

#[cfg(not(unix))]
fn private_dir() -> Option<PathBuf> {
    None
}
