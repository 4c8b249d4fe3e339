//! Radiance RGBE (`.hdr`) decoder and encoder, hand-written.
//!
//! Decoding follows Greg Ward's format description (Graphics Gems II and the
//! Radiance `color.c` / `header.c` sources as documented):
//!
//! * header: a `#?PROGRAM` line (`#?RADIANCE`, `#?RGBE`...), then
//!   `KEY=value` / comment lines up to an empty line. `FORMAT` must be
//!   `32-bit_rle_rgbe` (XYZE is refused clearly). `EXPOSURE` values are
//!   cumulative multipliers that were applied to the pixels, so the decoder
//!   *divides* by their product to return radiance, and says so in the
//!   warnings whenever the product is not 1. Other keys are ignored.
//! * resolution string: `-Y H +X W` (the standard, top row first). The three
//!   other row-major variants (`+Y`, `-X`) are read and flipped into the
//!   top-first, left-to-right layout; column-major ones (`+X W -Y H`...) are
//!   refused with a clear error.
//! * scanlines: new-style (adaptive) RLE for widths 8..=32767, otherwise
//!   flat / old-style RLE (`1,1,1,n` repeat pixels with growing shift). Each
//!   scanline is detected individually, as Radiance does.
//! * pixel value: `mantissa * 2^(exponent - 136)` (no half-step offset),
//!   matching stb_image, the `image` crate and three.js; the encoder rounds
//!   to nearest so the round trip is unbiased.
//!
//! Every malformed input is an error naming the scanline; nothing panics.

use std::io::Write;

use crate::validate::{check_dimensions, Limits};
use crate::{Format, Image, IoError};

/// Headers longer than this are treated as corrupt (real ones are < 1 KiB).
pub(crate) const MAX_HEADER: usize = 64 * 1024;

/// Decodes a Radiance file. With `require_magic` false, the `#?` first line
/// may be missing (used when only the extension says `.hdr`).
pub(crate) fn decode(
    bytes: &[u8],
    file: &str,
    require_magic: bool,
    limits: Limits,
) -> Result<(Image, Vec<String>), IoError> {
    let mut warnings = Vec::new();
    let header = parse_header(bytes, file, require_magic, &mut warnings)?;
    let (w, h) = (header.width, header.height);
    // Before decode_pixels allocates: old-style run lengths let 139 KB claim
    // 23168x11584 (3 GB decoded).
    check_dimensions(file, w, h, limits)?;
    let mut img = decode_pixels(&bytes[header.data_start..], file, w, h, &mut warnings)?;
    if header.flip_y {
        img.flip_vertical();
    }
    if header.flip_x {
        img.flip_horizontal();
    }
    let bad = match exposure_scale(header.exposure) {
        Some(scale) => scale_rows(&mut img.data, scale),
        None => 0,
    };
    warnings.extend(exposure_note(file, header.exposure, bad)?);
    Ok((img, warnings))
}

/// The factor that divides out the header's EXPOSURE (Radiance: the pixels
/// were multiplied by it), when there is one to apply.
pub(crate) fn exposure_scale(exposure: f64) -> Option<f32> {
    (exposure != 1.0 && exposure.is_finite() && exposure > 0.0).then_some((1.0 / exposure) as f32)
}

/// Multiplies RGB samples by `scale`; returns the pixels that came out
/// non-finite (all of them when the factor itself is not finite). RGBE
/// pixels are always finite, so a non-finite result is the header's doing.
pub(crate) fn scale_rows(data: &mut [f32], scale: f32) -> usize {
    if !scale.is_finite() {
        return data.len() / 3;
    }
    for v in data.iter_mut() {
        *v *= scale;
    }
    data.chunks_exact(3)
        .filter(|p| p.iter().any(|v| !v.is_finite()))
        .count()
}

/// The note on the header's EXPOSURE once it was divided out of every
/// pixel (`bad` of them non-finite: refused as the header's doing, not
/// reported later as NaN pixels).
pub(crate) fn exposure_note(
    file: &str,
    exposure: f64,
    bad: usize,
) -> Result<Option<String>, IoError> {
    if exposure == 1.0 {
        return Ok(None);
    }
    if !(exposure.is_finite() && exposure > 0.0) {
        return Ok(Some(format!(
            "{file}: ignored nonsensical EXPOSURE={exposure} in the header"
        )));
    }
    if bad > 0 {
        return Err(IoError::corrupt(
            file,
            Format::Hdr,
            format!(
                "the header's EXPOSURE={exposure} makes {bad} pixel(s) non-finite when divided out"
            ),
        ));
    }
    Ok(Some(format!(
        "{file}: pixels divided by the header's EXPOSURE={exposure} to recover radiance"
    )))
}

/// The note on bytes after the last scanline.
pub(crate) fn trailing_note(file: &str, bytes: u64) -> String {
    format!("{file}: ignored {bytes} bytes after the last scanline")
}

pub(crate) struct Header {
    pub width: usize,
    pub height: usize,
    pub flip_x: bool,
    pub flip_y: bool,
    pub exposure: f64,
    pub data_start: usize,
}

pub(crate) fn parse_header(
    bytes: &[u8],
    file: &str,
    require_magic: bool,
    warnings: &mut Vec<String>,
) -> Result<Header, IoError> {
    let fmt = Format::Hdr;
    let mut pos = 0usize;
    let mut exposure = 1.0f64;
    let mut first = true;
    loop {
        let (line, next) = next_line(bytes, pos).ok_or_else(|| {
            if bytes.len() > MAX_HEADER {
                IoError::corrupt(file, fmt, "no end of header in the first 64 KiB")
            } else {
                IoError::truncated(file, fmt, "file ends inside the header")
            }
        })?;
        if next > MAX_HEADER {
            return Err(IoError::corrupt(
                file,
                fmt,
                "no end of header in the first 64 KiB",
            ));
        }
        pos = next;
        if first && require_magic && !line.starts_with(b"#?") {
            return Err(IoError::corrupt(file, fmt, "missing #? signature line"));
        }
        first = false;
        if line.is_empty() {
            break;
        }
        if line.starts_with(b"#") {
            continue;
        }
        if looks_like_resolution(line) {
            // Some writers omit the blank line; the resolution string is
            // unambiguous, so accept it.
            return finish_header(file, line, pos, exposure);
        }
        if let Some(v) = line.strip_prefix(b"FORMAT=") {
            let v = String::from_utf8_lossy(v);
            let v = v.trim();
            if v != "32-bit_rle_rgbe" {
                return Err(IoError::unsupported(
                    file,
                    fmt,
                    format!(
                        "pixel format {} (only 32-bit_rle_rgbe is read)",
                        quote(v.as_bytes())
                    ),
                ));
            }
        } else if let Some(v) = line.strip_prefix(b"EXPOSURE=") {
            match String::from_utf8_lossy(v).trim().parse::<f64>() {
                Ok(e) => exposure *= e,
                Err(_) => warnings.push(format!(
                    "{file}: ignored unreadable header line {}",
                    quote(line)
                )),
            }
        }
    }
    let (line, next) = next_line(bytes, pos)
        .ok_or_else(|| IoError::truncated(file, fmt, "file ends before the resolution line"))?;
    finish_header(file, line, next, exposure)
}

fn finish_header(
    file: &str,
    line: &[u8],
    data_start: usize,
    exposure: f64,
) -> Result<Header, IoError> {
    let fmt = Format::Hdr;
    let bad = || {
        IoError::corrupt(
            file,
            fmt,
            format!(
                "bad resolution line {} (expected like \"-Y 512 +X 1024\")",
                quote(line)
            ),
        )
    };
    let text = std::str::from_utf8(line).map_err(|_| bad())?;
    let t: Vec<&str> = text.split_ascii_whitespace().collect();
    if t.len() != 4 {
        return Err(bad());
    }
    let (a, b) = (t[0].as_bytes(), t[2].as_bytes());
    if a.len() != 2 || b.len() != 2 {
        return Err(bad());
    }
    let n1: usize = t[1].parse().map_err(|_| bad())?;
    let n2: usize = t[3].parse().map_err(|_| bad())?;
    let sign = |c: u8| match c {
        b'-' => Ok(true),
        b'+' => Ok(false),
        _ => Err(bad()),
    };
    let (s1, s2) = (sign(a[0])?, sign(b[0])?);
    let (flip_x, flip_y, width, height) = match (a[1], b[1]) {
        // "-Y H +X W": rows top to bottom, pixels left to right.
        (b'Y', b'X') => (s2, !s1, n2, n1),
        (b'X', b'Y') => {
            return Err(IoError::unsupported(
                file,
                fmt,
                format!(
                    "column-major resolution line {} (only -Y H +X W and its flips are read)",
                    quote(line)
                ),
            ))
        }
        _ => return Err(bad()),
    };
    if width == 0 || height == 0 {
        return Err(IoError::dimensions(
            file,
            format!("image has zero size ({width}x{height})"),
        ));
    }
    Ok(Header {
        width,
        height,
        flip_x,
        flip_y,
        exposure,
        data_start,
    })
}

fn looks_like_resolution(line: &[u8]) -> bool {
    line.len() >= 2 && matches!(line[0], b'-' | b'+') && matches!(line[1], b'X' | b'Y')
}

/// The line starting at `pos` (without `\n` and a trailing `\r`) and the
/// position after its newline.
fn next_line(bytes: &[u8], pos: usize) -> Option<(&[u8], usize)> {
    let rest = bytes.get(pos..)?;
    let limit = rest.len().min(MAX_HEADER + 1);
    let n = rest[..limit].iter().position(|&b| b == b'\n')?;
    let mut line = &rest[..n];
    if let Some(l) = line.strip_suffix(b"\r") {
        line = l;
    }
    Some((line, pos + n + 1))
}

/// A header fragment, quoted and made printable, for error messages.
fn quote(s: &[u8]) -> String {
    let mut out = String::from("\"");
    for &b in s.iter().take(40) {
        if (0x20..0x7f).contains(&b) && b != b'"' {
            out.push(b as char);
        } else {
            out.push_str(&format!("\\x{b:02x}"));
        }
    }
    if s.len() > 40 {
        out.push_str("...");
    }
    out.push('"');
    out
}

/// `2^(e - 136)` for each exponent byte, 0 for exponent 0.
pub(crate) fn exponent_table() -> [f32; 256] {
    let mut t = [0.0f32; 256];
    for (e, v) in t.iter_mut().enumerate().skip(1) {
        *v = (2.0f64).powi(e as i32 - 136) as f32;
    }
    t
}

fn decode_pixels(
    data: &[u8],
    file: &str,
    w: usize,
    h: usize,
    warnings: &mut Vec<String>,
) -> Result<Image, IoError> {
    let table = exponent_table();
    let total = w * h * 3;
    // Do not trust the header for the allocation: a tiny file claiming a huge
    // image must fail on truncation, not on a multi-GiB allocation. New-style
    // RLE expands at most ~48 floats per byte; legitimate files need less.
    let estimate = data.len().saturating_mul(48).saturating_add(3 * w);
    let mut out: Vec<f32> = Vec::with_capacity(total.min(estimate));
    // Planar scanline buffer: R[0..w], G[w..2w], B[2w..3w], E[3w..4w].
    let mut scan = vec![0u8; 4 * w];
    let mut p = 0usize;
    for y in 0..h {
        p = read_scanline(data, p, &mut scan, w, y, h, file)?;
        let start = out.len();
        out.resize(start + 3 * w, 0.0);
        rgbe_to_rgb(&scan, &table, &mut out[start..]);
    }
    if p < data.len() {
        warnings.push(trailing_note(file, (data.len() - p) as u64));
    }
    Ok(Image {
        width: w,
        height: h,
        data: out,
    })
}

/// A planar RGBE scanline (`R[0..w] G[w..2w] B[2w..3w] E[3w..4w]`) as
/// interleaved RGB floats.
pub(crate) fn rgbe_to_rgb(scan: &[u8], table: &[f32; 256], out: &mut [f32]) {
    let w = scan.len() / 4;
    let (r, rest) = scan.split_at(w);
    let (g, rest) = rest.split_at(w);
    let (b, e) = rest.split_at(w);
    for ((((px, &r), &g), &b), &e) in out.chunks_exact_mut(3).zip(r).zip(g).zip(b).zip(e) {
        let f = table[e as usize];
        px[0] = f32::from(r) * f;
        px[1] = f32::from(g) * f;
        px[2] = f32::from(b) * f;
    }
}

/// Reads scanline `y` starting at byte `p` into the planar buffer; returns
/// the position after it.
pub(crate) fn read_scanline(
    d: &[u8],
    mut p: usize,
    scan: &mut [u8],
    w: usize,
    y: usize,
    h: usize,
    file: &str,
) -> Result<usize, IoError> {
    let fmt = Format::Hdr;
    let short = || IoError::truncated(file, fmt, format!("scanline {} of {h} ends early", y + 1));
    if (8..=0x7fff).contains(&w)
        && d.len() >= p + 4
        && d[p] == 2
        && d[p + 1] == 2
        && d[p + 2] & 0x80 == 0
    {
        let declared = (usize::from(d[p + 2]) << 8) | usize::from(d[p + 3]);
        if declared != w {
            return Err(IoError::corrupt(
                file,
                fmt,
                format!(
                    "scanline {} of {h} says it is {declared} pixels wide, the header says {w}",
                    y + 1
                ),
            ));
        }
        p += 4;
        for c in 0..4 {
            let dst = &mut scan[c * w..(c + 1) * w];
            let mut x = 0usize;
            while x < w {
                let code = usize::from(*d.get(p).ok_or_else(short)?);
                p += 1;
                if code > 128 {
                    let n = code - 128;
                    let v = *d.get(p).ok_or_else(short)?;
                    p += 1;
                    if x + n > w {
                        return Err(overrun(file, y, h, x, n, w));
                    }
                    dst[x..x + n].fill(v);
                    x += n;
                } else {
                    let n = code;
                    if n == 0 {
                        return Err(IoError::corrupt(
                            file,
                            fmt,
                            format!("scanline {} of {h} has a zero-length run", y + 1),
                        ));
                    }
                    if x + n > w {
                        return Err(overrun(file, y, h, x, n, w));
                    }
                    let src = d.get(p..p + n).ok_or_else(short)?;
                    dst[x..x + n].copy_from_slice(src);
                    p += n;
                    x += n;
                }
            }
        }
        return Ok(p);
    }
    // Flat or old-style RLE.
    let mut x = 0usize;
    let mut shift = 0u32;
    while x < w {
        let px = d.get(p..p + 4).ok_or_else(short)?;
        p += 4;
        if px[0] == 1 && px[1] == 1 && px[2] == 1 {
            if x == 0 {
                return Err(IoError::corrupt(
                    file,
                    fmt,
                    format!("scanline {} of {h} starts with a repeat code", y + 1),
                ));
            }
            let n = if shift <= 16 {
                usize::from(px[3]) << shift
            } else {
                usize::MAX
            };
            if n > w - x {
                return Err(overrun(file, y, h, x, n, w));
            }
            for c in 0..4 {
                let v = scan[c * w + x - 1];
                scan[c * w + x..c * w + x + n].fill(v);
            }
            x += n;
            shift += 8;
        } else {
            for c in 0..4 {
                scan[c * w + x] = px[c];
            }
            x += 1;
            shift = 0;
        }
    }
    Ok(p)
}

fn overrun(file: &str, y: usize, h: usize, x: usize, n: usize, w: usize) -> IoError {
    let n = if n == usize::MAX {
        "too many".to_owned()
    } else {
        n.to_string()
    };
    IoError::corrupt(
        file,
        Format::Hdr,
        format!(
            "corrupt run-length data in scanline {} of {h}: run of {n} pixels at x={x} overruns width {w}",
            y + 1
        ),
    )
}

/// Converts linear RGB to RGBE, rounding to nearest. NaN, infinities and
/// negatives (which RGBE cannot hold) become 0.
#[inline]
pub(crate) fn to_rgbe(rgb: [f32; 3]) -> [u8; 4] {
    let c = rgb.map(|v| if v.is_finite() && v > 0.0 { v } else { 0.0 });
    let m = c[0].max(c[1]).max(c[2]);
    if m < 1e-32 {
        return [0; 4];
    }
    // m = f * 2^e with f in [0.5, 1). m is a normal float here.
    let mut e = ((m.to_bits() >> 23) & 0xff) as i32 - 126;
    if e > 127 {
        e = 127;
    }
    let mut scale = pow2(8 - e);
    if m * scale + 0.5 >= 256.0 && e < 127 {
        e += 1;
        scale = pow2(8 - e);
    }
    let q = |v: f32| (v * scale + 0.5).min(255.0) as u8;
    [q(c[0]), q(c[1]), q(c[2]), (e + 128) as u8]
}

/// `2^k` for `k` in the normal f32 exponent range.
#[inline]
fn pow2(k: i32) -> f32 {
    f32::from_bits(((k + 127) as u32) << 23)
}

/// Writes `img` as Radiance RGBE with new-style RLE scanlines (flat when the
/// width is outside 8..=32767, as the format requires).
pub(crate) fn encode(img: &Image, out: &mut dyn Write) -> std::io::Result<()> {
    let (w, h) = (img.width, img.height);
    write!(
        out,
        "#?RADIANCE\n# written by sh9-io\nFORMAT=32-bit_rle_rgbe\n\n-Y {h} +X {w}\n"
    )?;
    let rle = (8..=0x7fff).contains(&w);
    let mut planar = vec![0u8; 4 * w];
    let mut buf: Vec<u8> = Vec::with_capacity(5 * w + 4);
    for row in img.data.chunks_exact(3 * w.max(1)).take(h) {
        buf.clear();
        if rle {
            for (x, px) in row.chunks_exact(3).enumerate() {
                let e = to_rgbe([px[0], px[1], px[2]]);
                for c in 0..4 {
                    planar[c * w + x] = e[c];
                }
            }
            buf.extend_from_slice(&[2, 2, (w >> 8) as u8, (w & 0xff) as u8]);
            for c in 0..4 {
                rle_channel(&planar[c * w..(c + 1) * w], &mut buf);
            }
        } else {
            for px in row.chunks_exact(3) {
                buf.extend_from_slice(&to_rgbe([px[0], px[1], px[2]]));
            }
        }
        out.write_all(&buf)?;
    }
    Ok(())
}

/// New-style RLE of one channel of one scanline: runs of 4 or more equal
/// bytes become (128 + n, value) with n <= 127; the rest is written as
/// literal dumps (n, bytes...) with n <= 128.
fn rle_channel(src: &[u8], out: &mut Vec<u8>) {
    const MINRUN: usize = 4;
    let n = src.len();
    let mut i = 0;
    while i < n {
        let mut beg = i;
        let mut run = 0;
        while beg < n {
            run = 1;
            while beg + run < n && run < 127 && src[beg + run] == src[beg] {
                run += 1;
            }
            if run >= MINRUN {
                break;
            }
            beg += run;
        }
        if run < MINRUN {
            beg = n;
        }
        while i < beg {
            let k = (beg - i).min(128);
            out.push(k as u8);
            out.extend_from_slice(&src[i..i + k]);
            i += k;
        }
        if beg < n {
            out.push((128 + run) as u8);
            out.push(src[beg]);
            i = beg + run;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unrle(enc: &[u8], n: usize) -> Vec<u8> {
        let mut out = Vec::new();
        let mut p = 0;
        while out.len() < n {
            let c = enc[p] as usize;
            p += 1;
            if c > 128 {
                out.extend(std::iter::repeat_n(enc[p], c - 128));
                p += 1;
            } else {
                out.extend_from_slice(&enc[p..p + c]);
                p += c;
            }
        }
        assert_eq!(p, enc.len());
        out
    }

    #[test]
    fn rle_roundtrip_patterns() {
        let patterns: Vec<Vec<u8>> = vec![
            vec![7; 300],
            (0..=255).collect(),
            (0..500).map(|i| (i / 5) as u8).collect(),
            (0..500).map(|i| (i % 3) as u8).collect(),
            vec![1, 2, 2, 2, 2, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 5],
            vec![9],
        ];
        for p in patterns {
            let mut enc = Vec::new();
            rle_channel(&p, &mut enc);
            assert_eq!(unrle(&enc, p.len()), p);
        }
    }

    #[test]
    fn rgbe_values() {
        assert_eq!(to_rgbe([0.0, 0.0, 0.0]), [0, 0, 0, 0]);
        assert_eq!(to_rgbe([1.0, 0.5, 0.25]), [128, 64, 32, 129]);
        assert_eq!(to_rgbe([f32::NAN, -1.0, 1.0]), [0, 0, 128, 129]);
        let t = exponent_table();
        for v in [1e-20f32, 0.001, 0.3, 1.0, 7.5, 118_300.0, 1e30] {
            let e = to_rgbe([v, v * 0.5, v * 0.01]);
            let back = f32::from(e[0]) * t[e[3] as usize];
            assert!((back - v).abs() <= v / 256.0, "{v} -> {back}");
        }
        // Just below a power of two must not overflow the mantissa.
        let e = to_rgbe([0.9999, 0.0, 0.0]);
        assert_eq!(e, [128, 0, 0, 129]);
    }
}
