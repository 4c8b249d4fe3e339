//! The orbit camera, its matrices and its per-pixel rays.
//!
//! The camera lives in the scene frame (the renderer's "world"): a mesh's own axes, glTF's (+Y up,
//! +Z the front of the asset). At yaw 0, pitch 0 the camera sits on the +Z
//! side of the target looking down -Z (the OpenGL/glTF default view), so it
//! sees the front of the asset. The scene sits in the probe frame by
//! [`sh9::frame::PROBE_FROM_SCENE`] (X, Y, Z -> x, y, -z): the default view
//! looks towards the map's centre (+z), with the map's right (+x) to the
//! right and a latlong's seam (-z) behind the camera. Positive yaw moves
//! the camera towards +X (orbits to the right around +Y), positive pitch
//! raises it (looks down on the object). Pitch is limited to [-90, 90]; the
//! screen's right vector is always horizontal, `(cos yaw, 0, -sin yaw)`, so
//! the poles are well defined: at pitch -90 the camera looks up +Y from
//! below with +X to the right and +Z up on screen; at pitch 90 it looks
//! down with +X to the right and -Z (the probe's +z) up on screen, the
//! view `sh9 figures` uses for RH2001's z-up drawings of the basis.

use crate::math::{self, Mat4, Vec3};
use crate::mesh::Bounds;

/// The framing margin, shared with the viewer (web/src/math/camera.ts
/// uses the same two constants and formula; tests/framing/cases.json holds
/// the cases both are tested on): every corner of the scene's box lies
/// inside this fraction of each half field of view, a 5% margin per side.
pub const FRAME_FILL: f64 = 0.95;
/// ... and the camera is never nearer than this many bounding-sphere radii.
pub const FRAME_MIN_RADII: f64 = 1.05;

/// User-facing camera parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitCamera {
    /// Orbit angle around +y in degrees; positive moves the camera towards +x.
    pub yaw_deg: f64,
    /// Elevation in degrees, -90 ..= 90; positive looks down on the target.
    pub pitch_deg: f64,
    /// Distance from the target; `None` frames the scene bounds.
    pub distance: Option<f64>,
    /// Vertical field of view.
    pub fov_deg: f64,
    /// Orbit centre; `None` = centre of the scene bounds.
    pub target: Option<Vec3>,
}

impl Default for OrbitCamera {
    fn default() -> Self {
        OrbitCamera {
            yaw_deg: 0.0,
            pitch_deg: 0.0,
            distance: None,
            fov_deg: 40.0,
            target: None,
        }
    }
}

/// A resolved pinhole camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Camera position in scene units.
    pub eye: Vec3,
    /// The point looked at.
    pub target: Vec3,
    /// Unit vector to the right on screen (always horizontal).
    pub right: Vec3,
    /// Unit vector up on screen.
    pub up: Vec3,
    /// Unit vector from the eye towards the target.
    pub forward: Vec3,
    /// Vertical field of view in degrees.
    pub fov_y_deg: f64,
    /// width / height.
    pub aspect: f64,
    /// Near clipping distance, world units.
    pub near: f64,
    /// Far clipping distance, world units.
    pub far: f64,
}

impl OrbitCamera {
    /// Resolves against the scene bounds and image size. The default
    /// distance is the smallest at which all eight corners of the bounding
    /// box lie inside the view with a 5% margin on each side (so a wide row
    /// of spheres fills a wide image).
    pub fn resolve(&self, bounds: &Bounds, width: u32, height: u32) -> Camera {
        let aspect = f64::from(width.max(1)) / f64::from(height.max(1));
        let fov = self.fov_deg.clamp(1.0, 170.0);
        let half_v = (fov.to_radians() / 2.0).tan();
        let half_h = half_v * aspect;
        let radius = bounds.radius().max(1e-6);
        let target = self.target.unwrap_or_else(|| bounds.center());
        let (yaw, pitch) = (
            self.yaw_deg.to_radians(),
            self.pitch_deg.clamp(-90.0, 90.0).to_radians(),
        );
        let dir = [
            pitch.cos() * yaw.sin(),
            pitch.sin(),
            pitch.cos() * yaw.cos(),
        ];
        let forward = math::scale(dir, -1.0);
        let right = [yaw.cos(), 0.0, -yaw.sin()];
        let up = math::normalize(math::cross(right, forward));
        let distance = self
            .distance
            .unwrap_or_else(|| frame_box(bounds, target, right, up, forward, half_h, half_v));
        let distance = distance.max(1e-6);
        let eye = math::add(target, math::scale(dir, distance));
        // Depth range around the scene's bounding sphere as seen from here.
        let to_center = math::length(math::sub(bounds.center(), eye));
        let far = (to_center + radius) * 1.01 + 1e-3;
        let near = (to_center - radius).max(far * 1e-4) * 0.99;
        Camera {
            eye,
            target,
            right,
            up,
            forward,
            fov_y_deg: fov,
            aspect,
            near,
            far,
        }
    }
}

/// Smallest camera distance from `target` along `-forward` at which every
/// corner of `b` projects inside `[-FRAME_FILL, FRAME_FILL]` of both half-extents
/// (`half_h`, `half_v` are the tangents of the half fields of view). For a
/// corner `p` (relative to the target) at depth `D + p.forward`, the
/// condition `|p.right| <= t (D + p.forward)` gives
/// `D >= |p.right| / t - p.forward`, likewise for up.
fn frame_box(
    b: &Bounds,
    target: Vec3,
    right: Vec3,
    up: Vec3,
    forward: Vec3,
    half_h: f64,
    half_v: f64,
) -> f64 {
    let (th, tv) = (FRAME_FILL * half_h, FRAME_FILL * half_v);
    let mut d: f64 = 0.0;
    for k in 0..8 {
        let c = [
            if k & 1 == 0 { b.min[0] } else { b.max[0] },
            if k & 2 == 0 { b.min[1] } else { b.max[1] },
            if k & 4 == 0 { b.min[2] } else { b.max[2] },
        ];
        let p = math::sub(c, target);
        let z = math::dot(p, forward);
        d = d
            .max(math::dot(p, right).abs() / th - z)
            .max(math::dot(p, up).abs() / tv - z);
    }
    // Never inside the box's bounding sphere.
    d.max(FRAME_MIN_RADII * b.radius())
}

impl Camera {
    /// Camera-from-world (right-handed, camera looking down -z).
    pub fn view(&self) -> Mat4 {
        let (r, u, f, e) = (self.right, self.up, self.forward, self.eye);
        [
            [r[0], r[1], r[2], -math::dot(r, e)],
            [u[0], u[1], u[2], -math::dot(u, e)],
            [-f[0], -f[1], -f[2], math::dot(f, e)],
            [0.0, 0.0, 0.0, 1.0],
        ]
    }

    /// Clip-from-camera: perspective with WebGPU's depth range [0, 1].
    pub fn projection(&self) -> Mat4 {
        let t = 1.0 / (self.fov_y_deg.to_radians() / 2.0).tan();
        let (n, f) = (self.near, self.far);
        [
            [t / self.aspect, 0.0, 0.0, 0.0],
            [0.0, t, 0.0, 0.0],
            [0.0, 0.0, f / (n - f), n * f / (n - f)],
            [0.0, 0.0, -1.0, 0.0],
        ]
    }

    /// Clip-from-world: [`Camera::projection`] times [`Camera::view`].
    pub fn view_proj(&self) -> Mat4 {
        math::mul4(&self.projection(), &self.view())
    }

    /// Unit world direction of the ray through the centre of pixel `(x, y)`
    /// of a `width x height` image (row 0 at the top) — the same rays the
    /// rasteriser samples at pixel centres.
    pub fn ray(&self, x: f64, y: f64, width: u32, height: u32) -> Vec3 {
        let t = (self.fov_y_deg.to_radians() / 2.0).tan();
        let ndc_x = 2.0 * (x + 0.5) / f64::from(width) - 1.0;
        let ndc_y = 1.0 - 2.0 * (y + 0.5) / f64::from(height);
        let d = math::add(
            self.forward,
            math::add(
                math::scale(self.right, ndc_x * t * self.aspect),
                math::scale(self.up, ndc_y * t),
            ),
        );
        math::normalize(d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_bounds() -> Bounds {
        Bounds {
            min: [-1.0; 3],
            max: [1.0; 3],
        }
    }

    #[test]
    fn default_view_looks_down_minus_z() {
        let c = OrbitCamera::default().resolve(&unit_bounds(), 100, 100);
        assert!(c.eye[2] > 0.0 && c.eye[0].abs() < 1e-12);
        assert!((c.forward[2] + 1.0).abs() < 1e-12);
        assert!((c.right[0] - 1.0).abs() < 1e-12);
        assert!((c.up[1] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn ray_projects_to_its_pixel() {
        let cam = OrbitCamera {
            yaw_deg: 30.0,
            pitch_deg: 20.0,
            ..Default::default()
        };
        let c = cam.resolve(&unit_bounds(), 320, 200);
        let vp = c.view_proj();
        for (x, y) in [(0.0, 0.0), (160.0, 100.0), (319.0, 17.0)] {
            let d = c.ray(x, y, 320, 200);
            let p = math::add(
                c.eye,
                math::scale(d, math::length(math::sub(c.target, c.eye))),
            );
            let h = [p[0], p[1], p[2], 1.0];
            let clip: Vec<f64> = (0..4)
                .map(|i| (0..4).map(|k| vp[i][k] * h[k]).sum())
                .collect();
            let px = (clip[0] / clip[3] + 1.0) / 2.0 * 320.0 - 0.5;
            let py = (1.0 - clip[1] / clip[3]) / 2.0 * 200.0 - 0.5;
            assert!(
                (px - x).abs() < 1e-9 && (py - y).abs() < 1e-9,
                "{px},{py} vs {x},{y}"
            );
            let z = clip[2] / clip[3];
            assert!((0.0..=1.0).contains(&z));
        }
    }

    #[test]
    fn pitch_minus_90_is_z_up() {
        let c = OrbitCamera {
            pitch_deg: -90.0,
            ..Default::default()
        }
        .resolve(&unit_bounds(), 10, 10);
        assert!((c.up[2] - 1.0).abs() < 1e-12 && (c.right[0] - 1.0).abs() < 1e-12);
        assert!((c.forward[1] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn positive_yaw_moves_right() {
        let c = OrbitCamera {
            yaw_deg: 90.0,
            ..Default::default()
        }
        .resolve(&unit_bounds(), 10, 10);
        assert!(c.eye[0] > 1.0);
    }
}
