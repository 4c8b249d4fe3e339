//! What is behind the scene: the environment map itself, a flat colour, or
//! nothing (transparent).
//!
//! The environment background is looked up on the CPU: for every pixel the
//! renderer computes the camera ray through the pixel centre
//! ([`crate::camera::Camera::ray`], in the scene frame), takes it into the
//! probe frame ([`sh9::frame::PROBE_FROM_SCENE`]: the scene's -Z is the
//! map's centre +z), rotates it into the map (`R^T d` for an environment
//! rotated by `R`) and calls
//! [`sh9::layout::sample_bilinear`] — the very direction -> texel mapping of
//! the layout that projected the coefficients. The result (linear radiance,
//! one texel per pixel) is uploaded as a float texture and drawn first by
//! `fs_background`, through the same exposure and tone mapping as the
//! surface. The lookup is the same for every layout (latlong, angular,
//! mirror ball, crosses) and costs a few ms per megapixel.

use crate::camera::Camera;
use crate::error::RenderError;
use crate::math;
use sh9::frame::{self, Mat3};
use sh9::layout::{EnvLayout, Layout};
use sh9::ImageView;

/// A loaded environment map in any of sh9's layouts.
#[derive(Clone, Debug)]
pub struct EnvMap {
    /// Linear RGB, interleaved, row 0 at the top.
    pub data: Vec<f32>,
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// How pixels map to directions of the probe frame.
    pub layout: EnvLayout,
}

impl EnvMap {
    /// Checks that `data` is `width x height` RGB and that `layout` has
    /// that size.
    ///
    /// # Errors
    /// [`RenderError::Core`] (with [`sh9::Error::BufferLength`] or
    /// [`sh9::Error::SizeOverflow`]) for a buffer of the wrong length;
    /// [`RenderError::Invalid`] when the layout is another size.
    pub fn new(
        data: Vec<f32>,
        width: usize,
        height: usize,
        layout: EnvLayout,
    ) -> Result<EnvMap, RenderError> {
        ImageView::new(width, height, &data)?;
        if layout.width() != width || layout.height() != height {
            return Err(RenderError::Invalid(format!(
                "environment image is {width}x{height} but its layout is {}x{}",
                layout.width(),
                layout.height()
            )));
        }
        Ok(EnvMap {
            data,
            width,
            height,
            layout,
        })
    }

    /// Radiance seen in scene direction `d` (a camera ray) when the
    /// environment is rotated by `rotation` in the probe frame (a feature at
    /// direction `v` of the map appears at `rotation v`): the map at
    /// `rotation^T PROBE_FROM_SCENE d` ([`sh9::frame::PROBE_FROM_SCENE`]).
    pub fn radiance(&self, rotation: &Mat3, d: [f64; 3]) -> [f32; 3] {
        let view = ImageView {
            width: self.width,
            height: self.height,
            data: &self.data,
        };
        let probe = frame::probe_from_scene(d);
        let local = frame::mat3_mul_vec(&frame::transpose(rotation), probe);
        sh9::layout::sample_bilinear(&view, &self.layout, math::normalize(local))
    }
}

/// The background of a rendering.
#[derive(Clone, Debug, Default)]
pub enum Background {
    /// The environment itself, seen through every pixel, rotated like the
    /// lighting.
    Environment(std::sync::Arc<EnvMap>),
    /// A display colour, 8-bit sRGB as in `#rrggbb`; written unchanged (not
    /// exposed or tone-mapped) into PNGs, decoded to linear for EXR.
    Color([u8; 3]),
    /// Alpha 0 where no surface is.
    #[default]
    Transparent,
}

impl Background {
    /// Parses `env`, `transparent` or `#rrggbb` (the `#` optional). `env`
    /// needs the environment map, so the caller supplies it.
    ///
    /// # Errors
    /// [`RenderError::BackgroundNeedsEnvironment`] for `env` without a map,
    /// [`RenderError::BadBackground`] for anything else not listed.
    pub fn parse(s: &str, env: Option<std::sync::Arc<EnvMap>>) -> Result<Background, RenderError> {
        let t = s.trim();
        if t.eq_ignore_ascii_case("env") || t.eq_ignore_ascii_case("environment") {
            return env
                .map(Background::Environment)
                .ok_or(RenderError::BackgroundNeedsEnvironment);
        }
        if t.eq_ignore_ascii_case("transparent") || t.eq_ignore_ascii_case("none") {
            return Ok(Background::Transparent);
        }
        let hex = t.strip_prefix('#').unwrap_or(t);
        if hex.len() == 6 && hex.chars().all(|c| c.is_ascii_hexdigit()) {
            let v = u32::from_str_radix(hex, 16)
                .map_err(|_| RenderError::BadBackground(s.to_owned()))?;
            return Ok(Background::Color([
                (v >> 16) as u8,
                (v >> 8) as u8,
                v as u8,
            ]));
        }
        Err(RenderError::BadBackground(s.to_owned()))
    }
}

/// Linear RGBA radiance of the environment through every pixel centre of a
/// `width x height` image, row 0 at the top.
pub fn environment_pixels(
    env: &EnvMap,
    rotation: &Mat3,
    camera: &Camera,
    width: u32,
    height: u32,
) -> Vec<f32> {
    let mut out = Vec::with_capacity(width as usize * height as usize * 4);
    for y in 0..height {
        for x in 0..width {
            let d = camera.ray(f64::from(x), f64::from(y), width, height);
            let c = env.radiance(rotation, d);
            out.extend_from_slice(&[c[0], c[1], c[2], 1.0]);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_backgrounds() {
        assert!(matches!(
            Background::parse("#ff8000", None),
            Ok(Background::Color([255, 128, 0]))
        ));
        assert!(matches!(
            Background::parse("transparent", None),
            Ok(Background::Transparent)
        ));
        assert!(Background::parse("env", None).is_err());
        assert!(Background::parse("#12345", None).is_err());
    }
}
