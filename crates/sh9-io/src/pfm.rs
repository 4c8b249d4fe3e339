//! Portable float map (`.pfm`) decoder and encoder.
//!
//! Header: `PF` (RGB) or `Pf` (grey), whitespace, `width height`, whitespace,
//! a scale whose sign gives the byte order (negative = little-endian), then a
//! single whitespace byte and `width * height * channels` 32-bit floats.
//! Rows are stored bottom to top; the decoder flips them so row 0 is the top.
//! The magnitude of the scale is ignored (a warning says so when it is not 1).

use std::io::Write;

use crate::validate::{check_dimensions, Limits};
use crate::{Format, Image, IoError};

/// Trailing bytes after the pixels that are tolerated (with a warning), e.g.
/// a stray newline; more means the header and the data disagree.
const TRAILING_SLACK: usize = 16;

/// What a PFM header says, checked against the file's length.
#[derive(Clone, Debug)]
pub(crate) struct Header {
    pub width: usize,
    pub height: usize,
    /// 3 for `PF`, 1 for `Pf`.
    pub channels: usize,
    /// Byte order of the floats.
    pub little: bool,
    /// Where the pixels start (after a tolerated CRLF).
    pub data_start: usize,
    /// The header's notes (scale magnitude, trailing bytes).
    pub notes: Vec<String>,
}

impl Header {
    /// Bytes of one stored row.
    pub fn row_bytes(&self) -> usize {
        self.width * self.channels * 4
    }
}

/// Parses the header at the start of `bytes`, a file of `file_len` bytes
/// (`bytes` may be only its beginning, as long as it holds the header and
/// the byte after it), and checks the pixel data's length against it: the
/// checks [`decode`] makes before reading a pixel, so the streaming
/// reader ([`crate::pfm_stream`]) fails the same way.
pub(crate) fn parse_header(
    bytes: &[u8],
    file_len: usize,
    file: &str,
    limits: Limits,
) -> Result<Header, IoError> {
    let fmt = Format::Pfm;
    let mut notes = Vec::new();
    let channels = match bytes.get(..2) {
        Some(b"PF") => 3usize,
        Some(b"Pf") => 1usize,
        _ => return Err(IoError::corrupt(file, fmt, "missing PF/Pf signature")),
    };
    let mut p = 2usize;
    let mut token = |what: &str| -> Result<String, IoError> {
        let start_ws = p;
        while p < bytes.len() && bytes[p].is_ascii_whitespace() {
            p += 1;
        }
        if p == start_ws {
            return Err(IoError::corrupt(
                file,
                fmt,
                format!("no whitespace before the {what}"),
            ));
        }
        let start = p;
        while p < bytes.len() && !bytes[p].is_ascii_whitespace() && p - start <= 32 {
            p += 1;
        }
        if p >= bytes.len() {
            return Err(IoError::truncated(
                file,
                fmt,
                format!("file ends inside the header (reading the {what})"),
            ));
        }
        Ok(String::from_utf8_lossy(&bytes[start..p]).into_owned())
    };
    let ws = token("width")?;
    let hs = token("height")?;
    let ss = token("scale")?;
    let bad = |what: &str, v: &str| {
        IoError::corrupt(
            file,
            fmt,
            format!("bad {what} {:?} in the header", truncate(v)),
        )
    };
    let w: usize = ws.parse().map_err(|_| bad("width", &ws))?;
    let h: usize = hs.parse().map_err(|_| bad("height", &hs))?;
    let scale: f32 = ss.parse().map_err(|_| bad("scale", &ss))?;
    if scale == 0.0 || !scale.is_finite() {
        return Err(bad("scale", &ss));
    }
    check_dimensions(file, w, h, limits)?;
    let little = scale < 0.0;
    if scale.abs() != 1.0 {
        notes.push(format!(
            "{file}: ignored the PFM scale magnitude {} (only its sign, the byte order, is used)",
            scale.abs()
        ));
    }
    // Exactly one whitespace byte ends the header.
    let sep = bytes[p];
    p += 1;
    let row_bytes = w * channels * 4;
    let expected = row_bytes * h;
    let mut data_len = file_len - p;
    // Tolerate a CRLF header written on Windows when the size proves it.
    if sep == b'\r' && data_len == expected + 1 && bytes.get(p) == Some(&b'\n') {
        p += 1;
        data_len -= 1;
    }
    if data_len < expected {
        let full_rows = data_len / row_bytes;
        return Err(IoError::truncated(
            file,
            fmt,
            format!(
                "row {} of {h} (counting from the bottom, as stored) ends early",
                full_rows + 1
            ),
        ));
    }
    let extra = data_len - expected;
    if extra > TRAILING_SLACK {
        return Err(IoError::dimensions(
            file,
            format!(
                "header says {w}x{h} ({expected} bytes of pixels) but the file holds {data_len} bytes after the header"
            ),
        ));
    } else if extra > 0 {
        notes.push(format!("{file}: ignored {extra} bytes after the pixels"));
    }
    Ok(Header {
        width: w,
        height: h,
        channels,
        little,
        data_start: p,
        notes,
    })
}

/// One stored row (`width * channels` floats) as linear RGB.
pub(crate) fn decode_row(header: &Header, src: &[u8], dst: &mut [f32]) {
    let little = header.little;
    let read = |b: &[u8]| {
        let a = [b[0], b[1], b[2], b[3]];
        if little {
            f32::from_le_bytes(a)
        } else {
            f32::from_be_bytes(a)
        }
    };
    if header.channels == 3 {
        for (d, s) in dst.iter_mut().zip(src.chunks_exact(4)) {
            *d = read(s);
        }
    } else {
        for (d, s) in dst.chunks_exact_mut(3).zip(src.chunks_exact(4)) {
            d.fill(read(s));
        }
    }
}

pub(crate) fn decode(
    bytes: &[u8],
    file: &str,
    limits: Limits,
) -> Result<(Image, Vec<String>), IoError> {
    let header = parse_header(bytes, bytes.len(), file, limits)?;
    let (w, h, row_bytes) = (header.width, header.height, header.row_bytes());
    let data = &bytes[header.data_start..];
    let mut out = vec![0.0f32; w * h * 3];
    for (y, dst) in out.chunks_exact_mut(w * 3).enumerate() {
        let stored = h - 1 - y;
        decode_row(
            &header,
            &data[stored * row_bytes..(stored + 1) * row_bytes],
            dst,
        );
    }
    Ok((
        Image {
            width: w,
            height: h,
            data: out,
        },
        header.notes,
    ))
}

fn truncate(s: &str) -> String {
    s.chars().take(32).collect()
}

/// Writes a colour (`PF`) little-endian PFM, rows bottom to top.
pub(crate) fn encode(img: &Image, out: &mut dyn Write) -> std::io::Result<()> {
    let (w, h) = (img.width, img.height);
    write!(out, "PF\n{w} {h}\n-1.0\n")?;
    let mut buf = Vec::with_capacity(w * 12);
    for row in img.data.chunks_exact(3 * w.max(1)).take(h).rev() {
        buf.clear();
        for v in row {
            buf.extend_from_slice(&v.to_le_bytes());
        }
        out.write_all(&buf)?;
    }
    Ok(())
}
