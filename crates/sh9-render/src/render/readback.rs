//! Reading a frame back: the texture-to-buffer copy, buffer mapping, the
//! half-float decode and the straight-alpha fix-up of transparent frames.

use super::target::Target;
use super::{OutputKind, Renderer};
use crate::camera::Camera;
use crate::error::RenderError;
use crate::gpu::Gpu;
use crate::tonemap;

/// A read-back image, row 0 at the top, RGBA interleaved.
#[derive(Clone, Debug, PartialEq)]
pub enum ImageData {
    /// sRGB-encoded (straight alpha).
    Rgba8(Vec<u8>),
    /// Linear (straight alpha).
    RgbaF32(Vec<f32>),
}

/// A rendered image on the CPU, row 0 at the top, straight alpha.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderedImage {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// RGBA pixels, 8-bit sRGB or linear f32 as the output kind asked.
    pub data: ImageData,
    /// The camera that took it.
    pub camera: Camera,
}

impl RenderedImage {
    /// 8-bit RGBA pixel `(x, y)`; `None` for float images.
    ///
    /// # Panics
    /// When `(x, y)` lies outside the image.
    pub fn rgba8(&self, x: u32, y: u32) -> Option<[u8; 4]> {
        match &self.data {
            ImageData::Rgba8(d) => {
                let i = 4 * (y as usize * self.width as usize + x as usize);
                Some([d[i], d[i + 1], d[i + 2], d[i + 3]])
            }
            ImageData::RgbaF32(_) => None,
        }
    }

    /// Writes the image: `.png` needs [`OutputKind::Srgb8`], `.exr`
    /// [`OutputKind::LinearFloat`]. Atomic (through `sh9-io`).
    ///
    /// # Errors
    /// As [`crate::output::save`].
    pub fn save(&self, path: &std::path::Path) -> Result<(), RenderError> {
        crate::output::save(self, path)
    }
}

impl Renderer {
    /// Copies the last frame drawn into `target` back to the CPU.
    ///
    /// # Errors
    /// [`RenderError::Invalid`] when nothing was drawn into `target`;
    /// [`RenderError::Gpu`] when wgpu reports a validation or out-of-memory error, or mapping the readback buffer fails.
    pub fn read(&self, target: &Target) -> Result<RenderedImage, RenderError> {
        let camera = target.camera.ok_or_else(|| {
            RenderError::Invalid("nothing has been drawn into this target".into())
        })?;
        let mut enc = self
            .gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("readback"),
            });
        enc.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture: &target.resolve,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &target.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(target.padded_row),
                    rows_per_image: Some(target.height),
                },
            },
            wgpu::Extent3d {
                width: target.width,
                height: target.height,
                depth_or_array_layers: 1,
            },
        );
        self.gpu.queue.submit([enc.finish()]);
        let bytes = map_read(&self.gpu, &target.readback)?;
        Ok(RenderedImage {
            width: target.width,
            height: target.height,
            data: unpack(target, &bytes),
            camera,
        })
    }
}

/// The image in `bytes` (rows padded to `target.padded_row`), unpadded,
/// decoded and, for a transparent background, with straight alpha.
fn unpack(target: &Target, bytes: &[u8]) -> ImageData {
    let (w, h) = (target.width as usize, target.height as usize);
    let row = target.padded_row as usize;
    match target.output {
        OutputKind::Srgb8 => {
            let mut out = Vec::with_capacity(w * h * 4);
            for y in 0..h {
                out.extend_from_slice(&bytes[y * row..y * row + 4 * w]);
            }
            if target.transparent {
                unpremultiply_srgb8(&mut out);
            }
            ImageData::Rgba8(out)
        }
        OutputKind::LinearFloat => {
            let mut out = Vec::with_capacity(w * h * 4);
            for y in 0..h {
                for c in bytes[y * row..y * row + 8 * w].chunks_exact(2) {
                    out.push(f16_to_f32(u16::from_le_bytes([c[0], c[1]])));
                }
            }
            if target.transparent {
                unpremultiply_linear(&mut out);
            }
            ImageData::RgbaF32(out)
        }
    }
}

/// Maps a buffer for reading, waits, copies it out and unmaps.
pub(crate) fn map_read(gpu: &Gpu, buf: &wgpu::Buffer) -> Result<Vec<u8>, RenderError> {
    let (tx, rx) = std::sync::mpsc::channel();
    buf.slice(..).map_async(wgpu::MapMode::Read, move |r| {
        let _ = tx.send(r);
    });
    gpu.wait()?;
    gpu.take_errors()?;
    match rx.recv() {
        Ok(Ok(())) => {}
        Ok(Err(e)) => return Err(RenderError::Gpu(format!("reading back: {e}"))),
        Err(_) => {
            return Err(RenderError::Gpu(
                "reading back: the map callback never ran".into(),
            ))
        }
    }
    let out = buf
        .slice(..)
        .get_mapped_range()
        .map_err(|e| RenderError::Gpu(format!("reading back: {e}")))?
        .to_vec();
    buf.unmap();
    Ok(out)
}

/// MSAA resolve averages linear, premultiplied colour over the samples; with
/// a transparent background an edge pixel of coverage `a` holds
/// `srgb(a * c)`. Restore straight alpha: `srgb(lin(v) / a)`.
fn unpremultiply_srgb8(px: &mut [u8]) {
    for p in px.chunks_exact_mut(4) {
        let a = f32::from(p[3]) / 255.0;
        if p[3] > 0 && p[3] < 255 {
            for v in &mut p[..3] {
                let lin = tonemap::srgb_decode(f32::from(*v) / 255.0) / a;
                *v = tonemap::encode_srgb8(lin);
            }
        }
    }
}

/// The linear counterpart of [`unpremultiply_srgb8`]: `c / a` at edges.
fn unpremultiply_linear(px: &mut [f32]) {
    for p in px.chunks_exact_mut(4) {
        let a = p[3];
        if a > 0.0 && a < 1.0 {
            for v in &mut p[..3] {
                *v /= a;
            }
        }
    }
}

/// IEEE half to single precision.
pub(crate) fn f16_to_f32(h: u16) -> f32 {
    let sign = if h & 0x8000 != 0 { -1.0 } else { 1.0 };
    let exp = i32::from((h >> 10) & 0x1f);
    let frac = f32::from(h & 0x3ff);
    sign * match exp {
        0 => frac * 2f32.powi(-24),
        31 => {
            if frac == 0.0 {
                f32::INFINITY
            } else {
                f32::NAN
            }
        }
        e => (1.0 + frac / 1024.0) * 2f32.powi(e - 15),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_floats() {
        assert_eq!(f16_to_f32(0x3c00), 1.0);
        assert_eq!(f16_to_f32(0xc000), -2.0);
        assert_eq!(f16_to_f32(0x3555), 0.333_251_95);
        assert_eq!(f16_to_f32(0x0001), 2f32.powi(-24));
        assert!(f16_to_f32(0x7c00).is_infinite());
    }

    #[test]
    fn unpremultiply_edges() {
        let mut p = [tonemap::encode_srgb8(0.25), 0, 255, 128];
        unpremultiply_srgb8(&mut p);
        // 0.25 / (128/255) ~ 0.498
        assert!((i32::from(p[0]) - i32::from(tonemap::encode_srgb8(0.498))).abs() <= 1);
        assert_eq!(p[3], 128);
    }

    #[test]
    fn unpremultiply_linear_edges() {
        // Coverage 1/2: the stored 0.25 is half of the straight 0.5; opaque
        // and empty pixels are left alone.
        let mut p = [0.25, 0.0, 1.0, 0.5, 0.3, 0.3, 0.3, 1.0, 0.0, 0.0, 0.0, 0.0];
        unpremultiply_linear(&mut p);
        assert_eq!(
            p,
            [0.5, 0.0, 2.0, 0.5, 0.3, 0.3, 0.3, 1.0, 0.0, 0.0, 0.0, 0.0]
        );
    }
}
