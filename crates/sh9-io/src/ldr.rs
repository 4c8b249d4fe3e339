//! PNG and JPEG through the `image` crate: 8- and 16-bit, grey or colour
//! (alpha ignored), treated as sRGB and linearised. Also the 8-bit sRGB
//! encoders used for previews and renders.

use std::io::{Cursor, Write};

use image::{
    codecs::{jpeg::JpegEncoder, png::PngEncoder},
    DynamicImage, ExtendedColorType, ImageDecoder, ImageEncoder, ImageError, ImageFormat,
    ImageReader, Limits,
};

use crate::color::{decode_srgb8, srgb_eotf};
use crate::validate::{check_dimensions, Limits as Budget};
use crate::{Format, Image, IoError};

/// JPEG quality for previews.
const JPEG_QUALITY: u8 = 92;

fn map_err(file: &str, fmt: Format, e: ImageError) -> IoError {
    match e {
        ImageError::IoError(io) if io.kind() == std::io::ErrorKind::UnexpectedEof => {
            IoError::truncated(file, fmt, "data ends early")
        }
        ImageError::Limits(l) => {
            IoError::dimensions(file, format!("image too large to decode ({l})"))
        }
        ImageError::Unsupported(u) => IoError::unsupported(file, fmt, u.to_string()),
        other => {
            let msg = other.to_string();
            let lower = msg.to_ascii_lowercase();
            if lower.contains("eof")
                || lower.contains("end of file")
                || lower.contains("truncat")
                || lower.contains("no more data")
            {
                IoError::truncated(file, fmt, msg)
            } else {
                IoError::corrupt(file, fmt, msg)
            }
        }
    }
}

pub(crate) fn decode(
    bytes: &[u8],
    file: &str,
    fmt: Format,
    limits: Budget,
) -> Result<(Image, Vec<String>), IoError> {
    let (image, bits, mut warnings) = match fmt {
        Format::Jpeg => decode_jpeg(bytes, file, limits)?,
        _ => decode_png(bytes, file, limits)?,
    };
    warnings.push(format!(
        "{file}: {bits}-bit {} is display-referred (read as sRGB): LDR maps clip bright sources, so the coefficients underestimate them",
        fmt.long_name()
    ));
    Ok((image, warnings))
}

fn srgb8_to_linear(w: usize, h: usize, rgb: &[u8]) -> Image {
    let mut lut = [0.0f32; 256];
    for (i, v) in lut.iter_mut().enumerate() {
        *v = decode_srgb8(i as u8);
    }
    let mut data = vec![0.0f32; w * h * 3];
    for (d, &s) in data.iter_mut().zip(rgb) {
        *d = lut[usize::from(s)];
    }
    Image {
        width: w,
        height: h,
        data,
    }
}

/// Strict first, so that a cut-off file is an error; a complete file that
/// only strict mode rejects (stray bytes between segments...) is decoded
/// leniently, with a warning.
fn decode_jpeg(
    bytes: &[u8],
    file: &str,
    limits: Budget,
) -> Result<(Image, u32, Vec<String>), IoError> {
    use zune_core::{bytestream::ZCursor, colorspace::ColorSpace, options::DecoderOptions};
    let fmt = Format::Jpeg;
    let run = |strict: bool| -> Result<(Image, u32), IoError> {
        let opts = DecoderOptions::default()
            .set_strict_mode(strict)
            .set_max_width(usize::MAX)
            .set_max_height(usize::MAX)
            .jpeg_set_out_colorspace(ColorSpace::RGB);
        let mut d = zune_jpeg::JpegDecoder::new_with_options(ZCursor::new(bytes), opts);
        d.decode_headers()
            .map_err(|e| jpeg_err(file, bytes, &e.to_string()))?;
        let (w, h) = d
            .dimensions()
            .ok_or_else(|| IoError::corrupt(file, fmt, "no frame header"))?;
        check_dimensions(file, w, h, limits)?;
        let px = d
            .decode()
            .map_err(|e| jpeg_err(file, bytes, &e.to_string()))?;
        if px.len() != w * h * 3 {
            return Err(IoError::unsupported(
                file,
                fmt,
                "colour space that cannot be converted to RGB",
            ));
        }
        Ok((srgb8_to_linear(w, h, &px), 8))
    };
    // zune-jpeg fills a missing tail with grey even in strict mode when the
    // cut falls in the last MCU row, so check for the end marker first.
    if !jpeg_has_eoi(bytes) {
        return Err(IoError::truncated(
            file,
            fmt,
            "data ends before the end-of-image marker",
        ));
    }
    match run(true) {
        Ok((img, bits)) => Ok((img, bits, Vec::new())),
        Err(e @ (IoError::Truncated { .. } | IoError::Dimensions { .. })) => Err(e),
        Err(strict_err) => match run(false) {
            Ok((img, bits)) => {
                let why = match &strict_err {
                    IoError::Corrupt { detail, .. } | IoError::Unsupported { detail, .. } => {
                        detail.clone()
                    }
                    other => other.to_string(),
                };
                Ok((
                    img,
                    bits,
                    vec![format!(
                        "{file}: JPEG does not follow the standard strictly ({why}); decoded leniently"
                    )],
                ))
            }
            Err(_) => Err(strict_err),
        },
    }
}

/// Whether an end-of-image marker follows the first start-of-scan marker.
/// Inside entropy-coded data 0xFF is always stuffed (FF 00) and restart
/// markers are FF D0..D7, so the first FF D9 after the scan starts is the
/// real EOI; a file cut short has none. (Data after EOI, e.g. motion-photo
/// video, is allowed.)
fn jpeg_has_eoi(bytes: &[u8]) -> bool {
    let Some(sos) = bytes.windows(2).position(|w| w == [0xff, 0xda]) else {
        return false;
    };
    bytes[sos..].windows(2).any(|w| w == [0xff, 0xd9])
}

/// A JPEG error: truncation when the file lacks its end-of-image marker.
fn jpeg_err(file: &str, bytes: &[u8], msg: &str) -> IoError {
    if !jpeg_has_eoi(bytes) {
        IoError::truncated(
            file,
            Format::Jpeg,
            format!("data ends before the end-of-image marker ({msg})"),
        )
    } else {
        IoError::corrupt(file, Format::Jpeg, msg.to_owned())
    }
}

fn decode_png(
    bytes: &[u8],
    file: &str,
    budget: Budget,
) -> Result<(Image, u32, Vec<String>), IoError> {
    let fmt = Format::Png;
    // The png crate stops once the pixels are complete; a file cut inside
    // its final IEND chunk would otherwise pass as whole.
    const IEND: &[u8] = b"IEND\xae\x42\x60\x82";
    if !bytes.windows(IEND.len()).any(|w| w == IEND) {
        return Err(IoError::truncated(
            file,
            fmt,
            "file ends before the IEND chunk",
        ));
    }
    let mut reader = ImageReader::with_format(Cursor::new(bytes), ImageFormat::Png);
    let mut limits = Limits::default();
    // Worst case we accept: the pixel limit of 16-bit RGBA.
    limits.max_alloc = Some(budget.max_pixels.saturating_mul(8));
    reader.limits(limits);
    let decoder = reader.into_decoder().map_err(|e| map_err(file, fmt, e))?;
    let (w, h) = decoder.dimensions();
    check_dimensions(file, w as usize, h as usize, budget)?;
    let dynimg = DynamicImage::from_decoder(decoder).map_err(|e| map_err(file, fmt, e))?;
    let (w, h) = (w as usize, h as usize);
    let bits = dynimg.color().bits_per_pixel() / u16::from(dynimg.color().channel_count());
    if bits <= 8 {
        let rgb = dynimg.into_rgb8();
        return Ok((srgb8_to_linear(w, h, rgb.as_raw()), 8, Vec::new()));
    }
    let rgb = dynimg.into_rgb16();
    let mut data = vec![0.0f32; w * h * 3];
    for (d, &s) in data.iter_mut().zip(rgb.as_raw()) {
        *d = srgb_eotf(f32::from(s) / 65535.0);
    }
    Ok((
        Image {
            width: w,
            height: h,
            data,
        },
        u32::from(bits),
        Vec::new(),
    ))
}

fn dims_u32(file: &str, w: usize, h: usize) -> Result<(u32, u32), IoError> {
    match (u32::try_from(w), u32::try_from(h)) {
        (Ok(w), Ok(h)) if w > 0 && h > 0 => Ok((w, h)),
        _ => Err(IoError::write(
            file,
            format!("cannot write a {w}x{h} image"),
        )),
    }
}

/// 8-bit PNG, RGB (`channels == 3`) or RGBA (`channels == 4`).
pub(crate) fn encode_png(
    file: &str,
    w: usize,
    h: usize,
    channels: usize,
    pixels: &[u8],
    out: &mut dyn Write,
) -> Result<(), IoError> {
    let (w32, h32) = dims_u32(file, w, h)?;
    let color = if channels == 4 {
        ExtendedColorType::Rgba8
    } else {
        ExtendedColorType::Rgb8
    };
    PngEncoder::new(out)
        .write_image(pixels, w32, h32, color)
        .map_err(|e| IoError::write(file, format!("cannot encode PNG: {e}")))
}

/// 8-bit RGB JPEG.
pub(crate) fn encode_jpeg(
    file: &str,
    w: usize,
    h: usize,
    rgb: &[u8],
    out: &mut dyn Write,
) -> Result<(), IoError> {
    let (w32, h32) = dims_u32(file, w, h)?;
    if w32 > 65535 || h32 > 65535 {
        return Err(IoError::write(
            file,
            format!("JPEG cannot hold a {w}x{h} image (max 65535 per side)"),
        ));
    }
    JpegEncoder::new_with_quality(out, JPEG_QUALITY)
        .encode(rgb, w32, h32, ExtendedColorType::Rgb8)
        .map_err(|e| IoError::write(file, format!("cannot encode JPEG: {e}")))
}
