//! The one directory walk of a batch (`sh9 coeffs --jsonl DIR`): which
//! entries under a folder are environment maps, in a fixed order, without
//! ever looping or blocking.
//!
//! - Entries are visited depth first, each folder's entries sorted by path
//!   (byte order), so the order of a batch never depends on the file system.
//! - A folder holding the six faces `px nx py ny pz nz` (what
//!   [`crate::find_cube_faces`] accepts) is one cube map, as `sh9 coeffs DIR`
//!   reads it; it is not walked further.
//! - A file is a candidate by its extension ([`crate::Format::from_extension`]);
//!   other files are ignored.
//! - Symbolic links are followed, but never into a folder already visited
//!   (same device and inode): a link cycle or two links to one folder give
//!   each file once, and the walk stays linear in the number of entries.
//! - A candidate that is not a regular file (a FIFO, a device, a socket
//!   named `x.hdr`), a dangling link with an image name and a folder that
//!   cannot be listed become [`WalkItem::Refused`]: the batch reports them
//!   and goes on. Nothing is opened, so nothing blocks.

use std::collections::HashMap;
use std::fs;
use std::path::{Path, PathBuf};

use crate::{Format, IoError};

/// One entry a walk found.
#[derive(Debug)]
#[non_exhaustive]
pub enum WalkItem {
    /// An image file (by its extension), to load as a path.
    Image(PathBuf),
    /// A folder of six cube faces, to load as one map (a path too).
    Faces(PathBuf),
    /// A candidate that cannot be read; the error names it.
    Refused(PathBuf, IoError),
    /// A folder reached again through a link (`path`), already walked as
    /// `first`; skipped.
    Revisited {
        /// The path the folder was reached at again.
        path: PathBuf,
        /// The path it was walked at first.
        first: PathBuf,
    },
}

impl WalkItem {
    /// The path to load, for [`WalkItem::Image`] and [`WalkItem::Faces`].
    pub fn input(&self) -> Option<&Path> {
        match self {
            WalkItem::Image(p) | WalkItem::Faces(p) => Some(p),
            _ => None,
        }
    }
}

#[cfg(unix)]
type Identity = (u64, u64);
#[cfg(not(unix))]
type Identity = PathBuf;

/// Walks `root` (see the module comment). `root` itself may be a faces
/// folder (one item) or a file (itself, whatever its extension). Never
/// fails: what cannot be read is a [`WalkItem::Refused`] in its place.
pub fn walk_maps(root: &Path) -> Vec<WalkItem> {
    let mut items = Vec::new();
    // Every folder walked, by identity, with the path it was first seen at.
    let mut visited: HashMap<Identity, PathBuf> = HashMap::new();
    // Explicit stack, children pushed in reverse: depth first, sorted, and
    // no recursion however deep the tree.
    let mut stack = vec![root.to_path_buf()];
    while let Some(path) = stack.pop() {
        let name = path.display().to_string();
        let meta = match fs::metadata(&path) {
            Ok(m) => m,
            Err(e) => {
                if path == root || Format::from_extension(&path).is_some() {
                    items.push(WalkItem::Refused(path, IoError::from_read(&name, &e)));
                }
                continue;
            }
        };
        if meta.is_dir() {
            let Some(id) = crate::file_identity(&path) else {
                continue;
            };
            if let Some(first) = visited.get(&id) {
                let first = first.clone();
                items.push(WalkItem::Revisited { path, first });
                continue;
            }
            visited.insert(id, path.clone());
            if crate::find_cube_faces(&path).is_ok() {
                items.push(WalkItem::Faces(path));
                continue;
            }
            match list(&path) {
                Ok(children) => stack.extend(children.into_iter().rev()),
                Err(e) => items.push(WalkItem::Refused(path, e)),
            }
        } else if path == root || Format::from_extension(&path).is_some() {
            match crate::special_kind(&meta.file_type()) {
                None => items.push(WalkItem::Image(path)),
                Some(kind) => items.push(WalkItem::Refused(
                    path,
                    IoError::NotRegular { file: name, kind },
                )),
            }
        }
    }
    items
}

/// A folder's entries, sorted.
fn list(dir: &Path) -> Result<Vec<PathBuf>, IoError> {
    let mut entries: Vec<PathBuf> = fs::read_dir(dir)
        .map_err(|e| IoError::Unreadable {
            file: dir.display().to_string(),
            reason: format!("cannot list directory: {e}"),
        })?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    entries.sort();
    Ok(entries)
}

#[cfg(all(test, unix))]
mod tests {
    use super::*;
    use std::os::unix::fs::symlink;

    fn touch(p: &Path) {
        fs::write(p, b"x").unwrap();
    }

    fn inputs(items: &[WalkItem]) -> Vec<PathBuf> {
        items
            .iter()
            .filter_map(|i| i.input().map(Path::to_path_buf))
            .collect()
    }

    #[test]
    fn sorted_depth_first_and_only_image_names() {
        let d = tempfile::tempdir().unwrap();
        fs::create_dir(d.path().join("b")).unwrap();
        touch(&d.path().join("b/z.hdr"));
        touch(&d.path().join("c.exr"));
        touch(&d.path().join("a.pfm"));
        touch(&d.path().join("notes.txt"));
        let got = inputs(&walk_maps(d.path()));
        let want: Vec<PathBuf> = ["a.pfm", "b/z.hdr", "c.exr"]
            .iter()
            .map(|n| d.path().join(n))
            .collect();
        assert_eq!(got, want);
    }

    #[test]
    fn self_referencing_links_give_each_file_once() {
        // Two links back to the root: the walk used to be exponential.
        let d = tempfile::tempdir().unwrap();
        touch(&d.path().join("m.hdr"));
        symlink(d.path(), d.path().join("loop1")).unwrap();
        symlink(d.path(), d.path().join("loop2")).unwrap();
        let items = walk_maps(d.path());
        assert_eq!(inputs(&items), vec![d.path().join("m.hdr")]);
        let revisits = items
            .iter()
            .filter(|i| matches!(i, WalkItem::Revisited { .. }))
            .count();
        assert_eq!(revisits, 2);
    }

    #[test]
    fn a_faces_folder_is_one_item() {
        let d = tempfile::tempdir().unwrap();
        let f = d.path().join("cube");
        fs::create_dir(&f).unwrap();
        for n in crate::FACE_NAMES {
            touch(&f.join(format!("{n}.hdr")));
        }
        let items = walk_maps(d.path());
        assert!(matches!(&items[..], [WalkItem::Faces(p)] if *p == f));
    }

    #[test]
    fn a_dangling_link_with_an_image_name_is_refused() {
        let d = tempfile::tempdir().unwrap();
        symlink(d.path().join("gone.hdr"), d.path().join("x.hdr")).unwrap();
        let items = walk_maps(d.path());
        assert!(matches!(&items[..], [WalkItem::Refused(p, _)] if p.ends_with("x.hdr")));
    }
}
