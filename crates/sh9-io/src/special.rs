//! Files that are not what they seem: FIFOs, devices and sockets (reading
//! one may block forever or never end), files too large for any image within
//! the limit, and two paths naming one file (an output that would overwrite
//! an input).

use std::fs::{self, FileType};
use std::io::Read;
use std::path::Path;

use crate::IoError;

/// What a non-regular, non-directory file is, in words with its article
/// ("a FIFO (named pipe)"; `None` for a regular file or a directory). The one
/// list of special kinds: the image loaders, the walk, the output checks and
/// sh9-mesh's reference rules all word them from here.
pub fn special_kind(ft: &FileType) -> Option<&'static str> {
    if ft.is_file() || ft.is_dir() {
        return None;
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if ft.is_fifo() {
            return Some("a FIFO (named pipe)");
        }
        if ft.is_char_device() {
            return Some("a character device");
        }
        if ft.is_block_device() {
            return Some("a block device");
        }
        if ft.is_socket() {
            return Some("a socket");
        }
    }
    Some("a special file")
}

/// Opens a regular file of at most `max_bytes` bytes for reading, with its
/// length. A directory, a FIFO, a device or a socket is refused from its
/// metadata, before it is opened (opening a FIFO blocks until a writer
/// comes); a larger file is refused from its size. Shared by
/// [`read_regular`] and the streaming decoders.
pub(crate) fn open_regular(
    path: &Path,
    name: &str,
    max_bytes: u64,
) -> Result<(fs::File, u64), IoError> {
    let meta = fs::metadata(path).map_err(|e| IoError::from_read(name, &e))?;
    if meta.is_dir() {
        return Err(IoError::Unreadable {
            file: name.to_owned(),
            reason: "is a directory".to_owned(),
        });
    }
    if let Some(kind) = special_kind(&meta.file_type()) {
        return Err(IoError::NotRegular {
            file: name.to_owned(),
            kind,
        });
    }
    if meta.len() > max_bytes {
        return Err(too_large(name, max_bytes, meta.len()));
    }
    let f = fs::File::open(path).map_err(|e| IoError::from_read(name, &e))?;
    Ok((f, meta.len()))
}

/// A file of `bytes` bytes over the limit `max_bytes`.
pub(crate) fn too_large(name: &str, max_bytes: u64, bytes: u64) -> IoError {
    IoError::TooLarge {
        file: name.to_owned(),
        width: 0,
        height: 0,
        bytes,
        limit: max_bytes.saturating_sub(64 << 20) / 32,
    }
}

/// Reads a whole regular file of at most `max_bytes` bytes. A directory, a
/// FIFO, a device or a socket is refused from its metadata, before it is
/// opened (opening a FIFO blocks until a writer comes); a larger file is
/// refused from its size, and the read itself stops at `max_bytes + 1` in
/// case the file grows meanwhile.
///
/// # Errors
/// [`IoError::NotFound`]; [`IoError::Unreadable`] for a directory;
/// [`IoError::NotRegular`] for a FIFO, device or socket;
/// [`IoError::TooLarge`] (with `bytes` set) above `max_bytes`;
/// [`IoError::Read`] when opening or reading fails.
pub fn read_regular(path: &Path, name: &str, max_bytes: u64) -> Result<Vec<u8>, IoError> {
    let (f, len) = open_regular(path, name, max_bytes)?;
    let mut bytes = Vec::with_capacity(len as usize);
    f.take(max_bytes.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|e| IoError::from_read(name, &e))?;
    if bytes.len() as u64 > max_bytes {
        return Err(too_large(name, max_bytes, bytes.len() as u64));
    }
    Ok(bytes)
}

/// The identity of an existing file (device and inode on Unix), through
/// symbolic links; `None` if it does not exist.
#[cfg(unix)]
pub fn file_identity(path: &Path) -> Option<(u64, u64)> {
    use std::os::unix::fs::MetadataExt;
    fs::metadata(path).ok().map(|m| (m.dev(), m.ino()))
}

/// The identity of an existing file; without inodes, its canonical path.
#[cfg(not(unix))]
pub fn file_identity(path: &Path) -> Option<std::path::PathBuf> {
    fs::canonicalize(path).ok()
}

/// Refuses to write `output` when it is the same file as one of `inputs`
/// (same device and inode, through links: `-o in.hdr`, `-o ./link-to-in`),
/// or an existing file that is not a regular file (a FIFO, a device).
/// Call it before any work, so nothing is computed for nothing.
///
/// # Errors
/// [`IoError::Write`], naming `output`, when it is a directory, a special
/// file or one of the inputs.
pub fn check_output(output: &Path, inputs: &[&Path]) -> Result<(), IoError> {
    let file = output.display().to_string();
    if let Ok(m) = fs::metadata(output) {
        if m.is_dir() {
            return Err(IoError::write(&file, "is a directory"));
        }
        if let Some(kind) = special_kind(&m.file_type()) {
            return Err(IoError::write(
                &file,
                format!("is {kind}, not a regular file; sh9 writes only regular files"),
            ));
        }
    }
    let Some(out_id) = file_identity(output) else {
        return Ok(());
    };
    for input in inputs {
        if file_identity(input).as_ref() == Some(&out_id) {
            return Err(IoError::write(
                &file,
                format!(
                    "is the input {}; writing it would destroy the input (choose another output)",
                    input.display()
                ),
            ));
        }
    }
    Ok(())
}
