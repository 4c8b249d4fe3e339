//! Reading the files a mesh names (glTF buffers and images, OBJ `mtllib`,
//! MTL `map_Kd`), and the mesh file itself, under one policy:
//!
//! - only regular files are read: a FIFO, a device (`/dev/zero`), a socket
//!   or a directory is refused before it is opened, so nothing blocks or
//!   reads forever (checked again on the open handle);
//! - a reference is resolved against the mesh's folder and must stay in it:
//!   no absolute path, no `..` that climbs out, no symbolic link leading
//!   out (the canonical path must lie under the canonical folder), unless
//!   [`MeshLimits::allow_outside_paths`](crate::MeshLimits) is set;
//! - a read takes at most the bytes left in the load's budget, so an
//!   endless or huge file is refused with [`MeshError::Limit`] after
//!   reading no more than the budget.
//!
//! Between the check and the open a file can still be swapped (a race the
//! second check on the handle narrows but cannot close without unsafe
//! code); the policy is about hostile files, not hostile local users.

use crate::error::MeshError;
use crate::limits::Budget;
use std::fmt;
use std::io::Read;
use std::path::{Component, Path, PathBuf};

/// Why a reference was not read.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Refusal {
    /// An absolute path (or a Windows drive or root).
    Absolute,
    /// It leads outside the mesh's folder (`..`, or a link).
    OutsideFolder,
    /// Not a regular file: what it is ("a FIFO (named pipe)", "a character
    /// device", "a directory", ...).
    NotRegularFile(&'static str),
    /// It could not be found or read (the operating system's reason).
    Unreadable(String),
    /// Not a file name: a URL scheme other than `data:`, an invalid
    /// percent escape.
    NotAPath(&'static str),
}

impl fmt::Display for Refusal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Refusal::Absolute => write!(
                f,
                "an absolute path (only paths relative to the mesh's folder are read)"
            ),
            Refusal::OutsideFolder => write!(f, "a path outside the mesh's folder"),
            Refusal::NotRegularFile(kind) => write!(f, "{kind}, not a regular file"),
            Refusal::Unreadable(why) => write!(f, "cannot be read: {why}"),
            Refusal::NotAPath(why) => write!(f, "not a file name ({why})"),
        }
    }
}

impl std::error::Error for Refusal {}

/// What a file system entry is, when it is not a regular file: a directory,
/// or one of sh9-io's special kinds (the one list, `sh9_io::special_kind`).
fn special_kind(meta: &std::fs::Metadata) -> Option<&'static str> {
    if meta.is_dir() {
        return Some("a directory");
    }
    sh9_io::special_kind(&meta.file_type())
}

/// Decodes `%XX` escapes of a glTF URI (RFC 3986); other bytes stay.
pub(crate) fn percent_decode(uri: &str) -> Result<String, Refusal> {
    let b = uri.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = b
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or(Refusal::NotAPath("invalid percent escape"))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| Refusal::NotAPath("not UTF-8 once decoded"))
}

/// The path `reference` names, relative to `folder`, under the policy.
pub(crate) fn resolve(
    folder: &Path,
    reference: &str,
    allow_outside: bool,
) -> Result<PathBuf, Refusal> {
    let rel = Path::new(reference);
    let absolute = rel.is_absolute()
        || rel
            .components()
            .any(|c| matches!(c, Component::RootDir | Component::Prefix(_)));
    if allow_outside {
        return Ok(folder.join(rel));
    }
    if absolute {
        return Err(Refusal::Absolute);
    }
    // Lexically: never climb above the folder.
    let mut depth = 0i64;
    for c in rel.components() {
        match c {
            Component::ParentDir => depth -= 1,
            Component::Normal(_) => depth += 1,
            _ => {}
        }
        if depth < 0 {
            return Err(Refusal::OutsideFolder);
        }
    }
    let path = folder.join(rel);
    // Through links: the file that would be opened must lie in the folder.
    // A missing file is reported by the read with the OS's reason.
    if let (Ok(real), Ok(root)) = (path.canonicalize(), folder.canonicalize()) {
        if !real.starts_with(&root) {
            return Err(Refusal::OutsideFolder);
        }
    }
    Ok(path)
}

/// Refuses anything that is not a regular file, without opening it.
pub(crate) fn check_regular(path: &Path) -> Result<u64, Refusal> {
    let meta = std::fs::metadata(path).map_err(|e| Refusal::Unreadable(e.to_string()))?;
    match special_kind(&meta) {
        Some(kind) => Err(Refusal::NotRegularFile(kind)),
        None => Ok(meta.len()),
    }
}

/// Reads the regular file `path`, taking its bytes from `budget` (`what`
/// names it in a refusal). The file's size is checked before reading, and
/// the read stops one byte past the budget in case the file grew.
pub(crate) fn read_file(
    path: &Path,
    what: &str,
    budget: &mut Budget,
) -> Result<Vec<u8>, ReadError> {
    let len = check_regular(path).map_err(ReadError::Refused)?;
    budget.take_bytes(len, what).map_err(ReadError::Limit)?;
    let file = std::fs::File::open(path)
        .map_err(|e| ReadError::Refused(Refusal::Unreadable(e.to_string())))?;
    let meta = file
        .metadata()
        .map_err(|e| ReadError::Refused(Refusal::Unreadable(e.to_string())))?;
    if let Some(kind) = special_kind(&meta) {
        return Err(ReadError::Refused(Refusal::NotRegularFile(kind)));
    }
    let mut bytes = Vec::with_capacity(len as usize);
    let cap = len.saturating_add(budget.bytes_left()).saturating_add(1);
    file.take(cap)
        .read_to_end(&mut bytes)
        .map_err(|e| ReadError::Refused(Refusal::Unreadable(e.to_string())))?;
    let grown = (bytes.len() as u64).saturating_sub(len);
    budget.take_bytes(grown, what).map_err(ReadError::Limit)?;
    Ok(bytes)
}

/// A failed [`read_file`]: refused by the policy, or beyond the budget.
#[derive(Debug)]
pub(crate) enum ReadError {
    Refused(Refusal),
    Limit(MeshError),
}

impl ReadError {
    /// As the error of mesh `file` naming `reference`.
    pub fn into_error(self, file: &str, reference: &str) -> MeshError {
        match self {
            ReadError::Refused(refusal) => MeshError::Reference {
                file: file.to_string(),
                reference: reference.to_string(),
                refusal,
            },
            ReadError::Limit(e) => e,
        }
    }

    /// As the error of reading the mesh `file` itself.
    pub fn into_file_error(self, file: &str) -> MeshError {
        match self {
            ReadError::Refused(refusal) => MeshError::scene(file, refusal),
            ReadError::Limit(e) => e,
        }
    }
}

/// Resolves `reference` from the mesh's `folder` and reads it: the one way
/// a loader reads a file its mesh names.
pub(crate) fn read_reference(
    folder: &Path,
    reference: &str,
    budget: &mut Budget,
) -> Result<Vec<u8>, MeshError> {
    let file = budget.file.clone();
    let path =
        resolve(folder, reference, budget.limits.allow_outside_paths).map_err(|refusal| {
            MeshError::Reference {
                file: file.clone(),
                reference: reference.to_string(),
                refusal,
            }
        })?;
    read_file(&path, &format!("'{reference}'"), budget).map_err(|e| e.into_error(&file, reference))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resolve_keeps_relative_paths_inside() {
        let d = Path::new("/nonexistent-sh9/m");
        assert_eq!(resolve(d, "a/b.bin", false).unwrap(), d.join("a/b.bin"));
        assert_eq!(
            resolve(d, "a/../b.bin", false).unwrap(),
            d.join("a/../b.bin")
        );
        assert_eq!(resolve(d, "../b.bin", false), Err(Refusal::OutsideFolder));
        assert_eq!(resolve(d, "a/../../b", false), Err(Refusal::OutsideFolder));
        assert_eq!(resolve(d, "/dev/zero", false), Err(Refusal::Absolute));
        // The flag lets both through.
        assert!(resolve(d, "/dev/zero", true).is_ok());
        assert!(resolve(d, "../b.bin", true).is_ok());
    }

    #[test]
    fn percent_decode_decodes_and_refuses_bad_escapes() {
        assert_eq!(percent_decode("a%20b.bin").unwrap(), "a b.bin");
        assert_eq!(percent_decode("%2e%2e/x").unwrap(), "../x");
        assert!(percent_decode("a%zz").is_err());
        assert!(percent_decode("a%2").is_err());
    }
}
