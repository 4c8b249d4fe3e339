//! The normals of a sphere seen in an image: the ball's circle (centre and
//! radius in pixels) and the camera give every pixel's surface normal, and
//! the solid angle of normals each pixel covers (the weight that makes the
//! fit an integral over the sphere of normals, not over image area).
//!
//! Frame: sh9's probe frame as `sh9 render`'s default camera (yaw 0, pitch
//! 0) sees it: **x right and y up on the image, +z the direction the camera
//! looks** (away from it, behind the ball); the normal at the centre of the
//! ball is -z. The geometry is worked out in the camera's own right-handed
//! frame (x right, y up, +z towards the camera, the scene frame of
//! `sh9 render`) and each normal is taken into the probe frame by
//! [`crate::frame::PROBE_FROM_SCENE`], as the renderer does: so a ball
//! rendered by `sh9 render` fits back to the coefficients it was lit by.
//!
//! Pixel coordinates are continuous: pixel `(x, y)` (row 0 at the top)
//! covers `[x, x + 1) x [y, y + 1)` and its centre is `(x + 0.5, y + 0.5)`,
//! as in `sh9_render::camera::Camera::ray`.

use super::error::FitError;

/// The ball's outline in the image, in pixels (continuous coordinates).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Circle {
    /// Centre, pixels from the image's left edge.
    pub cx: f64,
    /// Centre, pixels from the image's top edge.
    pub cy: f64,
    /// Radius of the outline in pixels.
    pub r: f64,
}

/// How the image was taken.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SphereCamera {
    /// Parallel projection along the view direction (a long lens, or a
    /// render with an orthographic camera).
    Orthographic,
    /// A pinhole camera looking along the view direction with this vertical field of view
    /// (degrees), square pixels, the optical axis through the image centre
    /// (`sh9 render`'s camera).
    Perspective {
        /// Vertical field of view of the whole image, in degrees (0..180).
        fov_y_deg: f64,
    },
}

/// A sphere in an image, ready to give normals.
#[derive(Clone, Debug)]
pub struct SphereGeometry {
    /// The ball's outline in the image.
    pub circle: Circle,
    /// The projection the image was taken with.
    pub camera: SphereCamera,
    /// Image width in pixels.
    pub width: usize,
    /// Image height in pixels.
    pub height: usize,
    /// Perspective: unit direction to the centre, and the sine of the
    /// angular radius (the sphere is placed at distance 1).
    centre: [f64; 3],
    sin_alpha: f64,
}

fn normalize(v: [f64; 3]) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|c| c / n)
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

impl SphereGeometry {
    /// Checks the circle (finite, radius >= 2 px, entirely inside the image
    /// to half a pixel) and the field of view (0 < fov < 180).
    ///
    /// # Errors
    /// [`FitError::BadParameter`] for a non-finite circle, a radius under
    /// 2 pixels (`name` "circle") or a field of view outside (0, 180)
    /// degrees ("fov"); [`FitError::CircleOutside`] when the circle leaves
    /// the `width x height` image by more than half a pixel.
    pub fn new(
        circle: Circle,
        camera: SphereCamera,
        width: usize,
        height: usize,
    ) -> Result<Self, FitError> {
        let Circle { cx, cy, r } = circle;
        if !(cx.is_finite() && cy.is_finite() && r.is_finite() && r >= 2.0) {
            return Err(FitError::BadParameter {
                name: "circle",
                reason: format!(
                    "centre {cx},{cy} radius {r}: expected finite numbers, radius >= 2 pixels"
                ),
            });
        }
        let (w, h) = (width as f64, height as f64);
        let tol = 0.5;
        if cx - r < -tol || cy - r < -tol || cx + r > w + tol || cy + r > h + tol {
            return Err(FitError::CircleOutside {
                circle: [cx, cy, r],
                width,
                height,
            });
        }
        let mut g = Self {
            circle,
            camera,
            width,
            height,
            centre: [0.0, 0.0, -1.0],
            sin_alpha: 0.0,
        };
        if let SphereCamera::Perspective { fov_y_deg } = camera {
            if !(fov_y_deg > 0.0 && fov_y_deg < 180.0) {
                return Err(FitError::BadParameter {
                    name: "fov",
                    reason: format!("{fov_y_deg} degrees: expected 0 < fov < 180"),
                });
            }
            // The centre of the outline is taken as the direction of the
            // centre of the sphere, and the angular radius as the mean angle
            // from it to the four ends of the outline's axes. Both are exact
            // for a ball on the optical axis (its outline is then a circle);
            // off axis the outline is an ellipse and this is an
            // approximation (docs/fit.md).
            let c = g.ray(cx, cy);
            let ends = [(cx + r, cy), (cx - r, cy), (cx, cy + r), (cx, cy - r)];
            let alpha = ends
                .iter()
                .map(|&(u, v)| dot(c, g.ray(u, v)).clamp(-1.0, 1.0).acos())
                .sum::<f64>()
                / 4.0;
            g.centre = c;
            g.sin_alpha = alpha.sin();
        }
        Ok(g)
    }

    /// The pinhole ray through continuous image point `(u, v)`.
    fn ray(&self, u: f64, v: f64) -> [f64; 3] {
        let fov = match self.camera {
            SphereCamera::Perspective { fov_y_deg } => fov_y_deg,
            SphereCamera::Orthographic => return [0.0, 0.0, -1.0],
        };
        let t = (fov.to_radians() / 2.0).tan();
        let aspect = self.width as f64 / self.height as f64;
        let nx = 2.0 * u / self.width as f64 - 1.0;
        let ny = 1.0 - 2.0 * v / self.height as f64;
        normalize([nx * t * aspect, ny * t, -1.0])
    }

    /// The outward unit normal (probe frame) where the ray through `(u, v)`
    /// first meets the sphere, if it does.
    pub fn normal_at(&self, u: f64, v: f64) -> Option<[f64; 3]> {
        self.camera_normal_at(u, v)
            .map(crate::frame::probe_from_scene)
    }

    /// [`SphereGeometry::normal_at`] in the camera's frame (x right, y up,
    /// +z towards the camera).
    fn camera_normal_at(&self, u: f64, v: f64) -> Option<[f64; 3]> {
        let Circle { cx, cy, r } = self.circle;
        match self.camera {
            SphereCamera::Orthographic => {
                let (x, y) = ((u - cx) / r, -(v - cy) / r);
                let zz = 1.0 - x * x - y * y;
                (zz >= 0.0).then(|| [x, y, zz.sqrt()])
            }
            SphereCamera::Perspective { .. } => {
                // |t d - C|^2 = R^2 with |C| = 1: t^2 - 2 t (d.C) + 1 - R^2 = 0.
                let d = self.ray(u, v);
                let b = dot(d, self.centre);
                let disc = b * b - 1.0 + self.sin_alpha * self.sin_alpha;
                if disc < 0.0 {
                    return None;
                }
                let t = b - disc.sqrt();
                let p = d.map(|c| c * t);
                Some(normalize([
                    p[0] - self.centre[0],
                    p[1] - self.centre[1],
                    p[2] - self.centre[2],
                ]))
            }
        }
    }

    /// The normal at the centre of pixel `(x, y)` and the solid angle of
    /// normals the pixel covers, or `None` when the pixel centre lies
    /// within `rim` pixels of the outline (or outside it).
    ///
    /// Solid angle: the area element of the Gauss map, `|dn/du x dn/dv|`
    /// per unit pixel area, by central differences half a pixel either
    /// side (second-order accurate). For the orthographic sphere this is
    /// `1 / (r^2 n_z)`: a pixel near the rim covers many normals, one at
    /// the centre few.
    pub fn pixel(&self, x: usize, y: usize, rim: f64) -> Option<([f64; 3], f64)> {
        let (u, v) = (x as f64 + 0.5, y as f64 + 0.5);
        let Circle { cx, cy, r } = self.circle;
        if (u - cx).hypot(v - cy) > r - rim {
            return None;
        }
        let n = self.normal_at(u, v)?;
        let sub = |a: [f64; 3], b: [f64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
        let du = sub(self.normal_at(u + 0.5, v)?, self.normal_at(u - 0.5, v)?);
        let dv = sub(self.normal_at(u, v + 0.5)?, self.normal_at(u, v - 0.5)?);
        let c = [
            du[1] * dv[2] - du[2] * dv[1],
            du[2] * dv[0] - du[0] * dv[2],
            du[0] * dv[1] - du[1] * dv[0],
        ];
        let area = dot(c, c).sqrt();
        (area.is_finite() && area > 0.0).then_some((n, area))
    }
}

/// The circle of a mask: centre at the centroid of its pixels, radius from
/// its area (`pi r^2 = count`). `None` for fewer than 13 pixels (a disc of
/// radius 2).
pub fn circle_from_mask(mask: &[bool], width: usize) -> Option<Circle> {
    let (mut n, mut sx, mut sy) = (0usize, 0.0, 0.0);
    for (i, _) in mask.iter().enumerate().filter(|(_, m)| **m) {
        n += 1;
        sx += (i % width) as f64 + 0.5;
        sy += (i / width) as f64 + 0.5;
    }
    (n >= 13).then(|| Circle {
        cx: sx / n as f64,
        cy: sy / n as f64,
        r: (n as f64 / std::f64::consts::PI).sqrt(),
    })
}

/// The circle of the pixels brighter than `black` in some channel: a ball
/// rendered or shot against a black background (`sh9 render --background
/// '#000000'`). `None` when fewer than 13 pixels are.
pub fn circle_from_image(img: &crate::ImageView, black: f64) -> Option<Circle> {
    let mask: Vec<bool> = img
        .data
        .chunks_exact(3)
        .map(|p| p.iter().any(|&v| f64::from(v) > black))
        .collect();
    circle_from_mask(&mask, img.width)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orthographic_normals_and_weights() {
        let g = SphereGeometry::new(
            Circle {
                cx: 50.0,
                cy: 50.0,
                r: 40.0,
            },
            SphereCamera::Orthographic,
            100,
            100,
        )
        .unwrap();
        // Centre pixel (49.5..50.5 around 50): the normal faces the camera,
        // the probe's -z; the Gauss-map area 1 / r^2.
        let n = g.normal_at(50.0, 50.0).unwrap();
        assert_eq!(n, [0.0, 0.0, -1.0]);
        let (n, a) = g.pixel(69, 49, 1.0).unwrap();
        // Pixel centre (69.5, 49.5): x = 19.5/40, y = 0.5/40.
        assert!((n[0] - 19.5 / 40.0).abs() < 1e-15 && (n[1] - 0.5 / 40.0).abs() < 1e-15);
        // Central differences are second-order: within 1e-3 relative of
        // the exact 1 / (r^2 n_z) this far from the rim.
        let exact = 1.0 / (40.0 * 40.0 * -n[2]);
        assert!((a / exact - 1.0).abs() < 1e-3, "{a} vs {exact}");
        assert!(g.pixel(90, 50, 1.0).is_none());
    }

    #[test]
    fn perspective_centre_normal_faces_the_camera() {
        let g = SphereGeometry::new(
            Circle {
                cx: 64.0,
                cy: 64.0,
                r: 30.0,
            },
            SphereCamera::Perspective { fov_y_deg: 40.0 },
            128,
            128,
        )
        .unwrap();
        // Towards the camera is the probe's -z.
        let n = g.normal_at(64.0, 64.0).unwrap();
        assert!((n[2] + 1.0).abs() < 1e-12, "{n:?}");
        // Seen in perspective, the outline is where the view ray grazes the
        // sphere: the normal there is perpendicular to the ray, so the
        // normal just inside the outline tilts past 90 degrees from -z;
        // the image's right is +x.
        let edge = g.normal_at(64.0 + 29.99, 64.0).unwrap();
        assert!(edge[2] > -0.25 && edge[0] > 0.9, "{edge:?}");
    }

    #[test]
    fn circle_checks() {
        let bad = SphereGeometry::new(
            Circle {
                cx: 90.0,
                cy: 50.0,
                r: 40.0,
            },
            SphereCamera::Orthographic,
            100,
            100,
        );
        assert!(matches!(bad, Err(FitError::CircleOutside { .. })));
        let mut mask = vec![false; 100 * 100];
        for y in 0..100 {
            for x in 0..100 {
                let (u, v) = (x as f64 + 0.5 - 40.0, y as f64 + 0.5 - 60.0);
                mask[y * 100 + x] = u.hypot(v) < 20.0;
            }
        }
        let c = circle_from_mask(&mask, 100).unwrap();
        // A digitised disc: centroid exact by symmetry, the area within
        // about one perimeter pixel of pi r^2.
        assert!((c.cx - 40.0).abs() < 1e-9 && (c.cy - 60.0).abs() < 1e-9);
        assert!((c.r - 20.0).abs() < 0.1, "{c:?}");
    }
}
