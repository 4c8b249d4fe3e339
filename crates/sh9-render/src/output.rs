//! Writing rendered images: 8-bit PNG or linear float OpenEXR, atomically
//! (a temporary file renamed into place, through `sh9-io`).

use crate::error::RenderError;
use crate::render::{ImageData, OutputKind, RenderedImage};
use std::path::Path;

/// The kind of rendering a file name asks for: `.png` -> 8-bit sRGB,
/// `.exr` -> linear float.
///
/// # Errors
/// [`RenderError::Invalid`] for any other extension.
pub fn output_kind_for(path: &Path) -> Result<OutputKind, RenderError> {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("png") => Ok(OutputKind::Srgb8),
        Some("exr") => Ok(OutputKind::LinearFloat),
        _ => Err(RenderError::Invalid(format!(
            "{}: output must be .png (8-bit, tone-mapped) or .exr (linear float)",
            path.display()
        ))),
    }
}

/// Writes `img` to `path`, atomically: PNG for 8-bit images, OpenEXR for
/// float ones.
///
/// # Errors
/// [`RenderError::Invalid`] for an extension other than `.png`/`.exr` or
/// one that does not match how the image was rendered;
/// [`RenderError::Output`] when writing fails or a float image holds a NaN
/// or infinite sample (the target is untouched).
pub fn save(img: &RenderedImage, path: &Path) -> Result<(), RenderError> {
    let want = output_kind_for(path)?;
    let (w, h) = (img.width as usize, img.height as usize);
    let r = match (&img.data, want) {
        (ImageData::Rgba8(d), OutputKind::Srgb8) => sh9_io::save_rgba8_png(path, w, h, d),
        (ImageData::RgbaF32(d), OutputKind::LinearFloat) => {
            // No NaN/Inf render is written (issue 10): a huge --exposure or
            // lighting beyond f32 is an error, not a NaN image.
            sh9_io::check_finite_samples(&path.display().to_string(), d, 4, w)
                .and_then(|()| sh9_io::save_rgba_f32_exr(path, w, h, d))
        }
        _ => {
            return Err(RenderError::Invalid(format!(
                "{}: the image was rendered for the other output format",
                path.display()
            )))
        }
    };
    r.map_err(RenderError::Output)
}
