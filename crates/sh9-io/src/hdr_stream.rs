//! A Radiance HDR file decoded a block of scanlines at a time, for maps too
//! large to hold decoded (a 16384 x 8192 latlong is 1.5 GiB of f32, and its
//! file 0.3-0.5 GB): the file is read through a window of a few scanlines,
//! each scanline decoded by the same code as the whole-file decoder
//! ([`crate::hdr`]), flipped and divided by the header's EXPOSURE the same
//! way, so every row, every error and every note is the whole decoder's.
//! A scanline that does not decode in the window is retried on a larger
//! window until the file's end, so a malformed file fails with the whole
//! decoder's message too.

use std::fs::File;
use std::io::Read;
use std::path::Path;

use crate::hdr::{self, Header};
use crate::rows::RowSource;
use crate::validate::{check_dimensions, Limits};
use crate::{Format, IoError};

/// Bytes read from the file at a time (at least).
const READ_CHUNK: usize = 1 << 20;

/// An open Radiance file, positioned at its next scanline.
pub(crate) struct HdrRows {
    name: String,
    file: File,
    /// Bytes the limits allow, and bytes read so far.
    max_bytes: u64,
    read: u64,
    buf: Vec<u8>,
    pos: usize,
    eof: bool,
    header: Header,
    scan: Vec<u8>,
    table: [f32; 256],
    /// Scanlines decoded (in file order).
    done: usize,
    /// Pixels the EXPOSURE division made non-finite.
    bad: usize,
    /// Header notes, then the extension note first.
    pub notes: Vec<String>,
}

impl HdrRows {
    /// Opens `path` when its content is Radiance HDR with the `#?` line;
    /// `Ok(None)` for anything else (the caller decodes it whole).
    pub fn open(path: &Path, name: &str, limits: Limits) -> Result<Option<Self>, IoError> {
        let max_bytes = limits.max_file_bytes();
        let (file, _) = crate::special::open_regular(path, name, max_bytes)?;
        let mut rows = HdrRows {
            name: name.to_owned(),
            file,
            max_bytes,
            read: 0,
            buf: Vec::new(),
            pos: 0,
            eof: false,
            header: Header {
                width: 0,
                height: 0,
                flip_x: false,
                flip_y: false,
                exposure: 1.0,
                data_start: 0,
            },
            scan: Vec::new(),
            table: hdr::exponent_table(),
            done: 0,
            bad: 0,
            notes: Vec::new(),
        };
        rows.fill(hdr::MAX_HEADER + 1)?;
        if Format::sniff(&rows.buf) != Some(Format::Hdr) {
            return Ok(None);
        }
        let header = hdr::parse_header(&rows.buf, name, true, &mut rows.notes)?;
        check_dimensions(name, header.width, header.height, limits)?;
        if let Some(note) = crate::load::extension_note(name, Format::Hdr) {
            rows.notes.insert(0, note);
        }
        rows.pos = header.data_start;
        rows.scan = vec![0u8; 4 * header.width];
        rows.header = header;
        Ok(Some(rows))
    }

    /// Reads until `need` bytes are buffered from `pos` or the file ends.
    fn fill(&mut self, need: usize) -> Result<(), IoError> {
        if self.pos > 0 && self.buf.len() - self.pos < need {
            self.buf.drain(..self.pos);
            self.pos = 0;
        }
        while !self.eof && self.buf.len() - self.pos < need {
            let want = (need - (self.buf.len() - self.pos)).max(READ_CHUNK);
            let start = self.buf.len();
            let got = (&mut self.file)
                .take(want as u64)
                .read_to_end(&mut self.buf)
                .map_err(|e| IoError::from_read(&self.name, &e))?;
            self.read += got as u64;
            if self.read > self.max_bytes {
                return Err(crate::special::too_large(
                    &self.name,
                    self.max_bytes,
                    self.read,
                ));
            }
            if got == 0 || self.buf.len() - start < want {
                self.eof = true;
            }
        }
        Ok(())
    }

    /// Decodes the next scanline (file order) into `scan`.
    fn scanline(&mut self) -> Result<(), IoError> {
        // One scanline takes at most 8 bytes a pixel (a pixel and a repeat
        // code each) plus its 4-byte marker.
        let mut need = 8 * self.header.width + 64;
        loop {
            self.fill(need)?;
            let (w, h) = (self.header.width, self.header.height);
            match hdr::read_scanline(
                &self.buf,
                self.pos,
                &mut self.scan,
                w,
                self.done,
                h,
                &self.name,
            ) {
                Ok(p) => {
                    self.pos = p;
                    self.done += 1;
                    return Ok(());
                }
                Err(e) if self.eof => return Err(e),
                Err(_) => need = 2 * need.max(self.buf.len() - self.pos),
            }
        }
    }
}

impl RowSource for HdrRows {
    fn size(&self) -> (usize, usize) {
        (self.header.width, self.header.height)
    }

    /// RGBE samples are `mantissa * 2^(e - 136)` with unsigned 8-bit
    /// mantissas and a finite table ([`hdr::exponent_table`]): finite and
    /// non-negative. Dividing out the header's EXPOSURE (positive) keeps
    /// them non-negative, and a pixel it makes infinite fails the decode
    /// in [`RowSource::finish`] (the whole decoder's error), before the
    /// policy's decisions.
    fn clean(&self) -> bool {
        true
    }

    /// Scanlines as the whole decoder leaves them (flipped, EXPOSURE
    /// divided out).
    fn next_rows(&mut self, max_rows: usize, out: &mut Vec<f32>) -> Result<Option<usize>, IoError> {
        let (w, h) = (self.header.width, self.header.height);
        let k = max_rows.min(h - self.done);
        if k == 0 {
            return Ok(None);
        }
        let first = self.done;
        out.resize(3 * w * k, 0.0);
        for r in 0..k {
            self.scanline()?;
            let at = if self.header.flip_y { k - 1 - r } else { r };
            let row = &mut out[3 * w * at..3 * w * (at + 1)];
            hdr::rgbe_to_rgb(&self.scan, &self.table, row);
            if self.header.flip_x {
                crate::image::flip_row(row);
            }
        }
        if let Some(scale) = hdr::exposure_scale(self.header.exposure) {
            self.bad += hdr::scale_rows(out, scale);
        }
        let y0 = if self.header.flip_y {
            h - first - k
        } else {
            first
        };
        Ok(Some(y0))
    }

    /// After the last scanline: the notes the whole decoder gives (trailing
    /// bytes, then the EXPOSURE), or its error for the EXPOSURE.
    fn finish(mut self: Box<Self>) -> Result<Vec<String>, IoError> {
        let mut rest = (self.buf.len() - self.pos) as u64;
        if !self.eof {
            let more = std::io::copy(
                &mut (&mut self.file).take(self.max_bytes),
                &mut std::io::sink(),
            )
            .map_err(|e| IoError::from_read(&self.name, &e))?;
            rest += more;
        }
        if rest > 0 {
            self.notes.push(hdr::trailing_note(&self.name, rest));
        }
        self.notes.extend(hdr::exposure_note(
            &self.name,
            self.header.exposure,
            self.bad,
        )?);
        Ok(self.notes)
    }
}
