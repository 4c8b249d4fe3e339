//! A CPU reference renderer for one sphere: per pixel, the camera ray
//! ([`Camera::ray`], the same rays the rasteriser samples), an analytic
//! ray-sphere intersection for the exact normal (taken into the probe frame
//! by [`sh9::frame::PROBE_FROM_SCENE`], as the GPU's normal matrix does),
//! irradiance by the nine-term
//! sum [`sh9::irradiance::irradiance`] (not the quadratic form the shader
//! uses), the same Lambertian shading, exposure, tone map and sRGB encoding
//! as the GPU path. Used by the tests to check the GPU images.

use crate::background::Background;
use crate::camera::Camera;
use crate::math;
use crate::tonemap::{self, ToneMap};
use sh9::ShCoeffs;
use std::f64::consts::PI;

/// What the reference needs to know.
#[derive(Clone, Debug)]
pub struct SphereRef<'a> {
    /// Centre in scene units.
    pub center: [f64; 3],
    /// Radius in world units.
    pub radius: f64,
    /// Linear albedo.
    pub albedo: [f32; 3],
    /// Lighting coefficients (already rotated, if the environment is).
    pub coeffs: &'a ShCoeffs,
    /// The environment rotation, for the background lookup.
    pub rotation: sh9::frame::Mat3,
    /// What the rays that miss the sphere see.
    pub background: &'a Background,
    /// Linear multiplier before tone mapping.
    pub exposure: f32,
    /// Tone-mapping operator before sRGB encoding.
    pub tonemap: ToneMap,
}

/// An 8-bit sRGB RGBA image with the per-pixel hit mask.
#[derive(Clone, Debug)]
pub struct RefImage {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// sRGB RGBA, 4 bytes per pixel, row 0 at the top.
    pub rgba8: Vec<u8>,
    /// Per pixel, whether its centre ray hits the sphere.
    pub hit: Vec<bool>,
}

impl RefImage {
    /// The RGBA bytes of pixel `(x, y)`.
    ///
    /// # Panics
    /// When `(x, y)` is outside the image.
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let i = 4 * (y as usize * self.width as usize + x as usize);
        [
            self.rgba8[i],
            self.rgba8[i + 1],
            self.rgba8[i + 2],
            self.rgba8[i + 3],
        ]
    }

    /// The pixel and all 8 neighbours see the sphere: away from the
    /// silhouette, where rasterised coverage is exactly 1.
    pub fn interior(&self, x: u32, y: u32) -> bool {
        if x == 0 || y == 0 || x + 1 >= self.width || y + 1 >= self.height {
            return false;
        }
        (y - 1..=y + 1)
            .all(|yy| (x - 1..=x + 1).all(|xx| self.hit[(yy * self.width + xx) as usize]))
    }
}

/// Ray parameter of the first hit of the ray `o + t d` (unit `d`) with the
/// sphere, if any.
pub fn intersect(o: [f64; 3], d: [f64; 3], c: [f64; 3], r: f64) -> Option<f64> {
    let oc = math::sub(o, c);
    let b = math::dot(oc, d);
    let disc = b * b - (math::dot(oc, oc) - r * r);
    if disc < 0.0 {
        return None;
    }
    let t = -b - disc.sqrt();
    (t > 0.0).then_some(t)
}

fn finish(radiance: [f32; 3], exposure: f32, t: ToneMap) -> [u8; 3] {
    let m = tonemap::tonemap(radiance.map(|v| v * exposure), t);
    m.map(tonemap::encode_srgb8)
}

/// Renders the sphere seen by `camera` into a `width x height` image.
pub fn render_sphere(s: &SphereRef, camera: &Camera, width: u32, height: u32) -> RefImage {
    let mut rgba8 = Vec::with_capacity(width as usize * height as usize * 4);
    let mut hit = Vec::with_capacity(width as usize * height as usize);
    for y in 0..height {
        for x in 0..width {
            let d = camera.ray(f64::from(x), f64::from(y), width, height);
            match intersect(camera.eye, d, s.center, s.radius) {
                Some(t) => {
                    let p = math::add(camera.eye, math::scale(d, t));
                    let n = math::normalize(math::sub(p, s.center));
                    let e = sh9::irradiance::irradiance(s.coeffs, sh9::frame::probe_from_scene(n));
                    let rad: [f32; 3] = std::array::from_fn(|c| {
                        (f64::from(s.albedo[c]) * e[c].max(0.0) / PI) as f32
                    });
                    let c = finish(rad, s.exposure, s.tonemap);
                    rgba8.extend_from_slice(&[c[0], c[1], c[2], 255]);
                    hit.push(true);
                }
                None => {
                    let px = match s.background {
                        Background::Transparent => [0, 0, 0, 0],
                        Background::Color(c) => [c[0], c[1], c[2], 255],
                        Background::Environment(env) => {
                            let c = finish(env.radiance(&s.rotation, d), s.exposure, s.tonemap);
                            [c[0], c[1], c[2], 255]
                        }
                    };
                    rgba8.extend_from_slice(&px);
                    hit.push(false);
                }
            }
        }
    }
    RefImage {
        width,
        height,
        rgba8,
        hit,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ray_sphere() {
        let t = intersect([0.0, 0.0, 5.0], [0.0, 0.0, -1.0], [0.0; 3], 1.0).unwrap();
        assert!((t - 4.0).abs() < 1e-12);
        assert!(intersect([0.0, 2.0, 5.0], [0.0, 0.0, -1.0], [0.0; 3], 1.0).is_none());
    }
}
