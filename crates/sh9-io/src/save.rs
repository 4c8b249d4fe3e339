//! Encoding and saving: float formats keep linear radiance (after the
//! exposure multiplier); 8-bit formats get exposure, tone mapping and sRGB.

use std::io::Write;
use std::path::Path;

use crate::color::{encode_srgb8, tonemap, ToneMap};
use crate::{exr, hdr, ldr, pfm, Format, Image, IoError};

/// How [`save`] / [`encode`] turn radiance into output samples.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SaveOptions {
    /// Linear multiplier applied to every sample, for all formats. Default 1.
    pub exposure: f32,
    /// Tone-mapping operator for 8-bit outputs (PNG/JPEG), applied after the
    /// exposure and before sRGB encoding. Ignored for float outputs.
    pub tonemap: ToneMap,
}

impl Default for SaveOptions {
    fn default() -> Self {
        SaveOptions {
            exposure: 1.0,
            tonemap: ToneMap::Linear,
        }
    }
}

const EXTENSIONS: &str = "use .exr, .hdr, .pfm, .png, .jpg or .jpeg";

fn check_image(img: &Image, file: &str) -> Result<(), IoError> {
    if !img.is_consistent() {
        return Err(IoError::write(
            file,
            format!(
                "image data has {} samples, {}x{} RGB needs {}",
                img.data.len(),
                img.width,
                img.height,
                img.width.saturating_mul(img.height).saturating_mul(3)
            ),
        ));
    }
    if img.width == 0 || img.height == 0 {
        return Err(IoError::write(
            file,
            format!("cannot write an empty {}x{} image", img.width, img.height),
        ));
    }
    Ok(())
}

/// Refuses a NaN or infinite sample in an image about to be written as
/// `file` (`channels` samples per pixel, `width` pixels per row): names the
/// count and the first pixel. Encoders write any float (tests make NaN
/// files with them); a front end calls this before writing a result, so
/// no output map of sh9 holds one (issue 10).
///
/// # Errors
///
/// [`IoError::Write`] naming `file` when a sample is NaN or infinite.
pub fn check_finite_samples(
    file: &str,
    data: &[f32],
    channels: usize,
    width: usize,
) -> Result<(), IoError> {
    let bad = data.iter().filter(|v| !v.is_finite()).count();
    let Some(k) = data.iter().position(|v| !v.is_finite()) else {
        return Ok(());
    };
    let px = k / channels;
    Err(IoError::write(
        file,
        format!(
            "{bad} samples are not finite (first {} at pixel x={} y={}): the values overflow 32-bit floats",
            data[k],
            px % width.max(1),
            px / width.max(1)
        ),
    ))
}

/// Exposure, tone mapping and sRGB encoding to interleaved 8-bit RGB.
fn to_srgb8(img: &Image, opts: &SaveOptions) -> Vec<u8> {
    let e = opts.exposure;
    let mut out = Vec::with_capacity(img.data.len());
    for px in img.data.chunks_exact(3) {
        let t = tonemap([px[0] * e, px[1] * e, px[2] * e], opts.tonemap);
        out.extend(t.iter().map(|&v| encode_srgb8(v)));
    }
    out
}

fn encode_into(
    img: &Image,
    format: Format,
    opts: &SaveOptions,
    file: &str,
    w: &mut dyn Write,
) -> Result<(), IoError> {
    check_image(img, file)?;
    let io = |e: std::io::Error| IoError::from_write(file, &e);
    let exposed;
    let float_img = if format.is_hdr() && opts.exposure != 1.0 {
        let mut c = img.clone();
        c.scale(opts.exposure);
        exposed = c;
        &exposed
    } else {
        img
    };
    match format {
        Format::Hdr => hdr::encode(float_img, w).map_err(io),
        Format::Pfm => pfm::encode(float_img, w).map_err(io),
        Format::Exr => w.write_all(&exr::encode_rgb(float_img, file)?).map_err(io),
        Format::Png => ldr::encode_png(file, img.width, img.height, 3, &to_srgb8(img, opts), w),
        Format::Jpeg => ldr::encode_jpeg(file, img.width, img.height, &to_srgb8(img, opts), w),
    }
}

/// Encodes `img` in memory (no filesystem; works on wasm32). `name` is used
/// in messages.
///
/// # Errors
/// [`IoError::Write`] when `img.data` does not hold `3 * width * height`
/// samples or the image is empty, or when the encoder refuses the image;
/// [`IoError::WriteFailed`] when writing the bytes fails.
pub fn encode(
    img: &Image,
    format: Format,
    opts: &SaveOptions,
    name: &str,
) -> Result<Vec<u8>, IoError> {
    let mut out = Vec::new();
    encode_into(img, format, opts, name, &mut out)?;
    Ok(out)
}

#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
/// Saves `img` atomically, the format chosen by the extension: `.exr`
/// (float32 RGB, ZIP), `.hdr` (Radiance RGBE, RLE), `.pfm` (colour,
/// little-endian), `.png` / `.jpg` / `.jpeg` (8-bit sRGB preview after
/// exposure and tone mapping).
///
/// # Errors
/// [`IoError::Write`] for a missing or unknown extension, an inconsistent
/// or empty image, a target that is a directory or special file; any
/// error of [`crate::write_atomic`] (the target is then untouched).
pub fn save(path: &Path, img: &Image, opts: &SaveOptions) -> Result<(), IoError> {
    let file = path.display().to_string();
    let format = output_format(path)?;
    check_image(img, &file)?;
    crate::write_atomic(path, |w| encode_into(img, format, opts, &file, w))
}

/// The output format for `path`'s extension, or an error naming the file.
///
/// # Errors
/// [`IoError::Write`] when `path` has no extension or one sh9 cannot write.
pub fn output_format(path: &Path) -> Result<Format, IoError> {
    let file = path.display().to_string();
    match path.extension() {
        None => Err(IoError::write(
            &file,
            format!("no extension to choose the output format ({EXTENSIONS})"),
        )),
        Some(ext) => Format::from_extension(path).ok_or_else(|| {
            IoError::write(
                &file,
                format!(
                    "cannot write .{} files ({EXTENSIONS})",
                    ext.to_string_lossy()
                ),
            )
        }),
    }
}

fn check_len(
    file: &str,
    width: usize,
    height: usize,
    len: usize,
    per: usize,
    what: &str,
) -> Result<(), IoError> {
    let need = width.checked_mul(height).and_then(|n| n.checked_mul(per));
    if need != Some(len) {
        return Err(IoError::write(
            file,
            format!(
                "pixel buffer has {len} {what}, {width}x{height} RGBA needs {}",
                need.map_or("more than usize".to_owned(), |n| n.to_string())
            ),
        ));
    }
    if width == 0 || height == 0 {
        return Err(IoError::write(
            file,
            format!("cannot write an empty {width}x{height} image"),
        ));
    }
    Ok(())
}

/// Encodes 8-bit RGBA (`rgba.len() == width * height * 4`, row 0 at the
/// top, already display-encoded) as PNG in memory. `name` is used in messages.
///
/// # Errors
/// [`IoError::Write`] when `rgba` does not hold `4 * width * height`
/// values, the image is empty, or the encoder refuses it.
pub fn encode_rgba8_png(
    width: usize,
    height: usize,
    rgba: &[u8],
    name: &str,
) -> Result<Vec<u8>, IoError> {
    check_len(name, width, height, rgba.len(), 4, "bytes")?;
    let mut out = Vec::new();
    ldr::encode_png(name, width, height, 4, rgba, &mut out)?;
    Ok(out)
}

/// Encodes linear float RGBA (`rgba.len() == width * height * 4`, row 0 at
/// the top) as float32 OpenEXR in memory. `name` is used in messages.
///
/// # Errors
/// [`IoError::Write`] when `rgba` does not hold `4 * width * height`
/// values, the image is empty, or the encoder refuses it.
pub fn encode_rgba_f32_exr(
    width: usize,
    height: usize,
    rgba: &[f32],
    name: &str,
) -> Result<Vec<u8>, IoError> {
    check_len(name, width, height, rgba.len(), 4, "floats")?;
    exr::encode_rgba(width, height, rgba, name)
}

#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
/// Saves 8-bit RGBA (`rgba.len() == width * height * 4`, row 0 at the top,
/// already display-encoded) as a PNG, atomically.
///
/// # Errors
/// [`IoError::Write`] when `rgba` does not hold `4 * width * height`
/// values, the image is empty, or the encoder refuses it.
/// Then any error of [`crate::write_atomic`].
pub fn save_rgba8_png(
    path: &Path,
    width: usize,
    height: usize,
    rgba: &[u8],
) -> Result<(), IoError> {
    let file = path.display().to_string();
    check_len(&file, width, height, rgba.len(), 4, "bytes")?;
    crate::write_atomic(path, |w| ldr::encode_png(&file, width, height, 4, rgba, w))
}

#[cfg(not(all(target_arch = "wasm32", target_os = "unknown")))]
/// Saves linear float RGBA (`rgba.len() == width * height * 4`, row 0 at the
/// top) as a float32 OpenEXR, atomically.
///
/// # Errors
/// As [`encode_rgba_f32_exr`], then any error of [`crate::write_atomic`].
pub fn save_rgba_f32_exr(
    path: &Path,
    width: usize,
    height: usize,
    rgba: &[f32],
) -> Result<(), IoError> {
    let file = path.display().to_string();
    let bytes = encode_rgba_f32_exr(width, height, rgba, &file)?;
    crate::write_atomic(path, |w| {
        w.write_all(&bytes)
            .map_err(|e| IoError::from_write(&file, &e))
    })
}
