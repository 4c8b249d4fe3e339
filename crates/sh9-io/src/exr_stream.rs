//! A single-part scanline OpenEXR file read a chunk at a time through the
//! `exr` crate's block API (`exr::block`): the headers are read and checked
//! against the limits as the whole decoder ([`crate::exr`]) does, then the
//! chunks are read in file order (the crate sorts the offset table, so a
//! `DECREASING_Y` file gives its bottom chunk first), each decompressed on
//! its own (16 scanlines for ZIP, 32 for PIZ, 1 for none/RLE/ZIPS) and its
//! R, G, B (or Y) lines converted as the whole decoder converts samples.
//!
//! Not streamed (decoded whole by the caller): tiled files (a tile holds
//! part of several rows, so a row is whole only after a row of tiles and
//! mip levels follow), multi-part and deep files, subsampled channels and
//! files with no colour channels (the whole decoder's error).

use std::fs::File;
use std::io::BufReader;
use std::path::Path;

use exr::block::reader::{ChunksReader, FilteredChunksReader, SequentialBlockDecompressor};
use exr::meta::attribute::SampleType;
use exr::meta::BlockDescription;
use exr::prelude::f16;

use crate::exr::{check_layer_sizes, grey_note, map_err, pick_channels};
use crate::rows::RowSource;
use crate::validate::{check_dimensions, Limits};
use crate::{Format, IoError};

type Blocks = SequentialBlockDecompressor<FilteredChunksReader<BufReader<File>>>;

/// An open scanline OpenEXR file, positioned at its next chunk.
pub(crate) struct ExrRows {
    name: String,
    blocks: Blocks,
    width: usize,
    height: usize,
    /// Per channel of the file: the RGB slots it fills (none for alpha...).
    slots: Vec<Vec<usize>>,
    /// Rows handed out so far (a chunk that repeats rows is refused).
    seen: Vec<bool>,
    notes: Vec<String>,
    /// Scratch for converting one line.
    half: Vec<f16>,
    word: Vec<u32>,
    float: Vec<f32>,
}

impl ExrRows {
    /// Opens `path` (an OpenEXR file by its content); `Ok(None)` when it is
    /// not a single-part scanline file with full-resolution colour channels.
    pub fn open(path: &Path, name: &str, limits: Limits) -> Result<Option<Self>, IoError> {
        let (file, _) = crate::special::open_regular(path, name, limits.max_file_bytes())?;
        let reader = exr::block::read(BufReader::new(file), false).map_err(|e| map_err(name, e))?;
        check_layer_sizes(reader.headers(), name, limits)?;
        let [header] = reader.headers() else {
            return Ok(None);
        };
        if header.deep || !matches!(header.blocks, BlockDescription::ScanLines) {
            return Ok(None);
        }
        let (width, height) = (header.layer_size.0, header.layer_size.1);
        check_dimensions(name, width, height, limits)?;
        let list = &header.channels.list;
        let names: Vec<String> = list.iter().map(|c| c.name.to_string()).collect();
        let Some((picked, grey)) = pick_channels(&names) else {
            return Ok(None);
        };
        if picked
            .iter()
            .any(|&i| list[i].sampling != exr::math::Vec2(1, 1))
        {
            return Ok(None);
        }
        let mut slots = vec![Vec::new(); list.len()];
        for (slot, &i) in picked.iter().enumerate() {
            slots[i].push(slot);
        }
        let mut notes: Vec<String> = crate::load::extension_note(name, Format::Exr)
            .into_iter()
            .collect();
        if grey {
            notes.push(grey_note(name));
        }
        let blocks = reader
            .filter_chunks(false, |_, _, block| block.layer == 0)
            .map_err(|e| map_err(name, e))?
            .sequential_decompressor(false);
        Ok(Some(ExrRows {
            name: name.to_owned(),
            blocks,
            width,
            height,
            slots,
            seen: vec![false; height],
            notes,
            half: Vec::new(),
            word: Vec::new(),
            float: Vec::new(),
        }))
    }

    fn corrupt(&self, what: String) -> IoError {
        IoError::corrupt(&self.name, Format::Exr, what)
    }

    /// Converts one block's lines (each line one channel of one row, as the
    /// crate stores them) into RGB rows in `out`, row `y0` first.
    fn convert(
        &mut self,
        block: &exr::block::UncompressedBlock,
        y0: usize,
        out: &mut [f32],
    ) -> Result<(), IoError> {
        let channels = &self.blocks.meta_data().headers[0].channels;
        let w = self.width;
        for line in block.lines(channels) {
            let loc = line.location;
            let targets = &self.slots[loc.channel];
            if targets.is_empty() {
                continue;
            }
            if loc.sample_count != w || loc.position.0 != 0 {
                return Err(self.corrupt(format!("a line of {} samples", loc.sample_count)));
            }
            let kind = channels.list[loc.channel].sample_type;
            let float = &mut self.float;
            float.resize(w, 0.0);
            let read = match kind {
                SampleType::F16 => {
                    self.half.resize(w, f16::ZERO);
                    let r = line.read_samples_into_slice(&mut self.half);
                    float
                        .iter_mut()
                        .zip(&self.half)
                        .for_each(|(d, s)| *d = s.to_f32());
                    r
                }
                SampleType::F32 => line.read_samples_into_slice(float),
                SampleType::U32 => {
                    self.word.resize(w, 0);
                    let r = line.read_samples_into_slice(&mut self.word);
                    float
                        .iter_mut()
                        .zip(&self.word)
                        .for_each(|(d, s)| *d = *s as f32);
                    r
                }
            };
            read.map_err(|e| map_err(&self.name, e))?;
            let row = &mut out[3 * w * (loc.position.1 - y0)..3 * w * (loc.position.1 - y0 + 1)];
            for &slot in targets {
                for (d, s) in row.iter_mut().skip(slot).step_by(3).zip(float.iter()) {
                    *d = *s;
                }
            }
        }
        Ok(())
    }
}

impl RowSource for ExrRows {
    fn size(&self) -> (usize, usize) {
        (self.width, self.height)
    }

    /// One chunk's rows (`max_rows` is not used: a chunk is decompressed
    /// whole, at most 256 scanlines for DWAB).
    fn next_rows(
        &mut self,
        _max_rows: usize,
        out: &mut Vec<f32>,
    ) -> Result<Option<usize>, IoError> {
        let Some(block) = self.blocks.decompress_next_block() else {
            if let Some(y) = self.seen.iter().position(|s| !s) {
                return Err(self.corrupt(format!("no chunk holds row {y}")));
            }
            return Ok(None);
        };
        let block = block.map_err(|e| map_err(&self.name, e))?;
        let (y0, k) = (block.index.pixel_position.1, block.index.pixel_size.1);
        if y0 + k > self.height || self.seen[y0..y0 + k].iter().any(|&s| s) {
            return Err(self.corrupt(format!("two chunks hold row {y0}")));
        }
        self.seen[y0..y0 + k].fill(true);
        out.clear();
        out.resize(3 * self.width * k, 0.0);
        self.convert(&block, y0, out)?;
        Ok(Some(y0))
    }

    fn finish(self: Box<Self>) -> Result<Vec<String>, IoError> {
        Ok(self.notes)
    }
}
