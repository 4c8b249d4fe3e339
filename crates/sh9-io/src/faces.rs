//! Six cube-face files as one image: the faces `px nx py ny pz nz` stacked
//! top to bottom (sh9's `faces` layout), shared by the CLI and the Python
//! bindings.

use crate::validate::Limits;
use crate::{load_with, Image, IoError};
use std::path::{Path, PathBuf};

/// Face file stems in stacking order (also accepted: `posx`, `negx`, ...).
pub const FACE_NAMES: [&str; 6] = ["px", "nx", "py", "ny", "pz", "nz"];

/// The six face files in a directory, in [`FACE_NAMES`] order: any image
/// extension, stems `px`/`posx` etc., case-insensitive.
///
/// # Errors
/// [`IoError::Unreadable`], naming the directory, when it cannot be listed
/// or lacks one of the six faces.
pub fn find_cube_faces(dir: &Path) -> Result<Vec<PathBuf>, IoError> {
    let name = dir.display().to_string();
    let entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| IoError::Unreadable {
            file: name.clone(),
            reason: format!("cannot list directory: {e}"),
        })?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    FACE_NAMES
        .iter()
        .map(|n| {
            let alt = format!("{}{}", if n.starts_with('p') { "pos" } else { "neg" }, &n[1..]);
            entries
                .iter()
                .find(|p| {
                    p.file_stem()
                        .and_then(|s| s.to_str())
                        .is_some_and(|s| s.eq_ignore_ascii_case(n) || s.eq_ignore_ascii_case(&alt))
                })
                .cloned()
                .ok_or_else(|| IoError::Unreadable {
                    file: name.clone(),
                    reason: format!(
                        "is a directory but holds no cube face '{n}' (expected px nx py ny pz nz with an image extension)"
                    ),
                })
        })
        .collect()
}

/// Loads six square faces of one size (paths in [`FACE_NAMES`] order) and
/// stacks them top to bottom; returns the image and the decoders' warnings.
/// Default limits.
///
/// # Errors
/// As [`load_cube_faces_with`].
pub fn load_cube_faces(paths: &[PathBuf]) -> Result<(Image, Vec<String>), IoError> {
    load_cube_faces_with(paths, Limits::default())
}

/// [`load_cube_faces`] within `limits` for the stacked image: each face may
/// have a sixth of the pixels. Each face is appended as soon as it is
/// decoded, so at most the stacked image and one face are held.
///
/// # Errors
/// [`IoError::Dimensions`] for other than six paths, a face that is not
/// square or faces of different sizes (naming the face); any error of
/// [`crate::load_with`] for a face, with a sixth of the pixel limit.
pub fn load_cube_faces_with(
    paths: &[PathBuf],
    limits: Limits,
) -> Result<(Image, Vec<String>), IoError> {
    if paths.len() != 6 {
        return Err(IoError::Dimensions {
            file: paths
                .first()
                .map(|p| p.display().to_string())
                .unwrap_or_default(),
            detail: format!("a cube map needs 6 faces, got {}", paths.len()),
        });
    }
    let mut faces = FaceReader::new(paths.to_vec(), limits);
    let mut data = Vec::new();
    while let Some(face) = faces.next_face()? {
        if data.is_empty() {
            data.reserve_exact(6 * face.data.len());
        }
        data.extend_from_slice(&face.data);
    }
    let f = faces.size().unwrap_or(0);
    Ok((
        Image {
            width: f,
            height: 6 * f,
            data,
        },
        faces.notes,
    ))
}

/// Six face files decoded one at a time, in order, each checked against
/// the first (square, one size): [`load_cube_faces_with`] stacks them and
/// the streaming load ([`crate::env::stream_env`]) hands each on as it
/// comes, so both fail on the same face with the same message.
pub(crate) struct FaceReader {
    paths: Vec<PathBuf>,
    limits: Limits,
    next: usize,
    /// The first face's index and size.
    first: Option<(usize, usize)>,
    /// The decoders' notes so far, face by face.
    pub notes: Vec<String>,
}

impl FaceReader {
    /// `paths` holds six faces (checked by the caller); `limits` is for the
    /// stacked image, so each face may have a sixth of its pixels.
    pub fn new(paths: Vec<PathBuf>, limits: Limits) -> Self {
        let face_limits = Limits {
            max_pixels: limits.max_pixels / 6,
        };
        FaceReader {
            paths,
            limits: face_limits,
            next: 0,
            first: None,
            notes: Vec::new(),
        }
    }

    /// The face size, once the first face is decoded.
    pub fn size(&self) -> Option<usize> {
        self.first.map(|(_, f)| f)
    }

    /// Decodes the next face; `None` after the last.
    pub fn next_face(&mut self) -> Result<Option<Image>, IoError> {
        let i = self.next;
        let Some(p) = self.paths.get(i) else {
            return Ok(None);
        };
        self.next += 1;
        let loaded = load_with(p, self.limits)?;
        self.notes.extend(loaded.warnings);
        let img = loaded.image;
        let bad = |detail: String| IoError::Dimensions {
            file: p.display().to_string(),
            detail,
        };
        if img.width != img.height {
            return Err(bad(format!(
                "cube face is {}x{}, faces must be square",
                img.width, img.height
            )));
        }
        match self.first {
            None => self.first = Some((i, img.width)),
            Some((i0, f)) if img.width != f => {
                return Err(bad(format!(
                    "cube face is {}x{} but {} is {f}x{f}; all six faces must have one size",
                    img.width,
                    img.height,
                    self.paths[i0].display()
                )))
            }
            Some(_) => {}
        }
        Ok(Some(img))
    }
}
