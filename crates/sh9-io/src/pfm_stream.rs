//! A PFM file read a block of rows at a time: the header is parsed and the
//! file's length checked by the whole decoder's code ([`crate::pfm`]), so
//! every error about the size comes before the first row, as there; then
//! raw rows are read in file order (bottom row first) and converted by the
//! same per-row code.

use std::fs::File;
use std::io::Read;
use std::path::Path;

use crate::pfm::{self, Header};
use crate::rows::RowSource;
use crate::validate::Limits;
use crate::{Format, IoError};

/// An open PFM file, positioned at its next stored row.
pub(crate) struct PfmRows {
    name: String,
    file: File,
    header: Header,
    /// Stored rows read so far (from the bottom of the image).
    done: usize,
    raw: Vec<u8>,
    notes: Vec<String>,
}

impl PfmRows {
    /// Opens a PFM file of `len` bytes whose first bytes are `probe`;
    /// `Ok(None)` when `probe` does not hold the whole header (decode the
    /// file whole: it has a very long run of whitespace).
    pub fn open(
        path: &Path,
        name: &str,
        probe: &[u8],
        len: u64,
        limits: Limits,
    ) -> Result<Option<Self>, IoError> {
        let Ok(len) = usize::try_from(len) else {
            return Ok(None);
        };
        let header = match pfm::parse_header(probe, len, name, limits) {
            // A header that reaches the probe's end may be whole in the file.
            Err(IoError::Truncated { .. }) if probe.len() < len => return Ok(None),
            Err(e) => return Err(e),
            Ok(h) if h.data_start >= probe.len() && probe.len() < len => return Ok(None),
            Ok(h) => h,
        };
        let mut notes: Vec<String> = crate::load::extension_note(name, Format::Pfm)
            .into_iter()
            .collect();
        notes.extend(header.notes.iter().cloned());
        let (file, _) = crate::special::open_regular(path, name, limits.max_file_bytes())?;
        let mut rows = PfmRows {
            name: name.to_owned(),
            file,
            header,
            done: 0,
            raw: Vec::new(),
            notes,
        };
        let skip = rows.header.data_start as u64;
        let got = std::io::copy(&mut (&mut rows.file).take(skip), &mut std::io::sink())
            .map_err(|e| IoError::from_read(name, &e))?;
        if got != skip {
            return Err(rows.ended_early());
        }
        Ok(Some(rows))
    }

    /// The file shrank while being read: the whole decoder's message for a
    /// short file.
    fn ended_early(&self) -> IoError {
        IoError::truncated(
            &self.name,
            Format::Pfm,
            format!(
                "row {} of {} (counting from the bottom, as stored) ends early",
                self.done + 1,
                self.header.height
            ),
        )
    }
}

impl RowSource for PfmRows {
    fn size(&self) -> (usize, usize) {
        (self.header.width, self.header.height)
    }

    fn next_rows(&mut self, max_rows: usize, out: &mut Vec<f32>) -> Result<Option<usize>, IoError> {
        let (w, h) = (self.header.width, self.header.height);
        let k = max_rows.min(h - self.done);
        if k == 0 {
            return Ok(None);
        }
        let row_bytes = self.header.row_bytes();
        self.raw.resize(k * row_bytes, 0);
        if let Err(e) = self.file.read_exact(&mut self.raw) {
            return Err(match e.kind() {
                std::io::ErrorKind::UnexpectedEof => self.ended_early(),
                _ => IoError::from_read(&self.name, &e),
            });
        }
        out.resize(3 * w * k, 0.0);
        // Stored row `done + r` is image row `h - 1 - done - r`: the block's
        // last stored row is its top row.
        for (r, src) in self.raw.chunks_exact(row_bytes).enumerate() {
            let at = k - 1 - r;
            pfm::decode_row(&self.header, src, &mut out[3 * w * at..3 * w * (at + 1)]);
        }
        let y0 = h - self.done - k;
        self.done += k;
        Ok(Some(y0))
    }

    fn finish(self: Box<Self>) -> Result<Vec<String>, IoError> {
        Ok(self.notes)
    }
}
