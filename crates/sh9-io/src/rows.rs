//! Decoders that give an image a block of whole rows at a time, for maps
//! too large to hold decoded (a 16384 x 8192 latlong is 1.5 GiB of f32):
//! Radiance HDR ([`crate::hdr_stream`]), PFM ([`crate::pfm_stream`]),
//! scanline OpenEXR ([`crate::exr_stream`]) and six face files (one face at
//! a time). Each gives the rows, notes and errors of its whole-file decoder;
//! [`crate::env::stream_env`] applies the policy and feeds the consumer.
//! Sources that cannot be read in row order (tiled or multi-part EXR, PNG,
//! JPEG, headerless Radiance files) are not opened here: the caller decodes
//! them whole.

use std::io::Read;
use std::path::{Path, PathBuf};

use crate::faces::FaceReader;
use crate::validate::Limits;
use crate::{Format, IoError};

/// A decoder handing out an image's rows a block at a time.
pub(crate) trait RowSource: Send {
    /// Width and height of the image.
    fn size(&self) -> (usize, usize);

    /// Decodes up to `max_rows` more rows into `out` (resized to whole rows
    /// of linear RGB, top row first within the block) and returns the image
    /// row of the block's first row; `None` after the last row. Blocks may
    /// come in any order (a bottom-up file gives its bottom block first);
    /// each row comes once.
    fn next_rows(&mut self, max_rows: usize, out: &mut Vec<f32>) -> Result<Option<usize>, IoError>;

    /// Whether every sample handed out is finite and non-negative whenever
    /// the decode as a whole succeeds (then the pixel policy need not scan
    /// the rows: it would find nothing).
    fn clean(&self) -> bool {
        false
    }

    /// After the last row: the whole decoder's notes, in its order, or the
    /// error it gives only at the end.
    fn finish(self: Box<Self>) -> Result<Vec<String>, IoError>;
}

/// A row source and the format its content was recognised as.
pub(crate) type Opened = (Format, Box<dyn RowSource>);

/// Bytes read to recognise a file and parse a PFM header.
const PROBE_BYTES: usize = 4096;

/// Opens `path` as a row source when its content is a format read in row
/// order; `Ok(None)` otherwise (decode it whole). The format comes from the
/// content, as [`crate::load_with`] decides it.
///
/// # Errors
/// The errors [`crate::load_with`] gives for the file before its first row
/// (missing, special, too large, a bad header).
pub(crate) fn open_file(
    path: &Path,
    name: &str,
    limits: Limits,
) -> Result<Option<Opened>, IoError> {
    let max_bytes = limits.max_file_bytes();
    let (file, len) = crate::special::open_regular(path, name, max_bytes)?;
    let mut probe = Vec::with_capacity(PROBE_BYTES);
    file.take(PROBE_BYTES as u64)
        .read_to_end(&mut probe)
        .map_err(|e| IoError::from_read(name, &e))?;
    let Some(format) = Format::sniff(&probe) else {
        return Ok(None);
    };
    let source: Box<dyn RowSource> = match format {
        Format::Hdr => match crate::hdr_stream::HdrRows::open(path, name, limits)? {
            Some(rows) => Box::new(rows),
            None => return Ok(None),
        },
        Format::Pfm => match crate::pfm_stream::PfmRows::open(path, name, &probe, len, limits)? {
            Some(rows) => Box::new(rows),
            None => return Ok(None),
        },
        #[cfg(feature = "exr")]
        Format::Exr => match crate::exr_stream::ExrRows::open(path, name, limits)? {
            Some(rows) => Box::new(rows),
            None => return Ok(None),
        },
        _ => return Ok(None),
    };
    Ok(Some((format, source)))
}

/// Six face files, decoded one at a time (each whole: a face is a sixth of
/// the map) and handed out a block of rows at a time; the image is the
/// faces stacked top to bottom (the `faces` layout).
pub(crate) struct FaceRows {
    faces: FaceReader,
    /// The face being handed out and the next row in it.
    face: Vec<f32>,
    at: usize,
    /// Faces handed out completely.
    done: usize,
    size: usize,
}

impl FaceRows {
    /// Decodes the first face (for the size); `paths` holds six faces.
    pub fn open(paths: Vec<PathBuf>, limits: Limits) -> Result<Self, IoError> {
        let mut faces = FaceReader::new(paths, limits);
        let face = faces.next_face()?.map(|f| f.data).unwrap_or_default();
        let size = faces.size().unwrap_or(0);
        Ok(FaceRows {
            faces,
            face,
            at: 0,
            done: 0,
            size,
        })
    }
}

impl RowSource for FaceRows {
    fn size(&self) -> (usize, usize) {
        (self.size, 6 * self.size)
    }

    fn next_rows(&mut self, max_rows: usize, out: &mut Vec<f32>) -> Result<Option<usize>, IoError> {
        let f = self.size;
        if self.at == f {
            // Free the face handed out before decoding the next one.
            self.face = Vec::new();
            match self.faces.next_face()? {
                Some(face) => self.face = face.data,
                None => return Ok(None),
            }
            self.at = 0;
            self.done += 1;
        }
        if f == 0 {
            return Ok(None);
        }
        let k = max_rows.min(f - self.at);
        out.clear();
        out.extend_from_slice(&self.face[3 * f * self.at..3 * f * (self.at + k)]);
        let y0 = self.done * f + self.at;
        self.at += k;
        Ok(Some(y0))
    }

    fn finish(self: Box<Self>) -> Result<Vec<String>, IoError> {
        Ok(self.faces.notes)
    }
}
