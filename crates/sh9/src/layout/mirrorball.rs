//! Mirror ball (sphere map): an orthographic photograph of a mirrored sphere
//! seen from +z, the view direction being -z. The ball's normal at disc point
//! (X, Y) is `n = (X, Y, sqrt(1 - r^2))`; the reflected direction of the view
//! ray `v = (0, 0, -1)` is `d = v - 2 (v.n) n = (2 nz X, 2 nz Y, 2 nz^2 - 1)`:
//! the centre sees +z (behind the camera), the rim sees -z, x right, y up —
//! the same frame as the angular probe, with `theta = 2 asin(r)`.
//!
//! Solid-angle density: `g(r) = sin(theta) theta'(r) / r = 4` per unit disc
//! area (`sin(2 asin r) = 2 r sqrt(1 - r^2)`, `theta' = 2 / sqrt(1 - r^2)`), so
//! `G(r) = 2 r^2`, `h = 2`, and a texel's solid angle is exactly 4 times the
//! area of its intersection with the disc (total `4 * pi = 4 pi`).

use super::disc::{self, RadialMap};
use super::{normalize, Layout, LayoutKind, PixelPos};
use std::sync::Arc;

/// An `n x n` mirror-ball photograph with its exact texel solid angles.
#[derive(Clone, Debug)]
pub struct MirrorBall {
    n: usize,
    /// Solid angles and directions; shared so that cloning a layout (e.g.
    /// from a cache) is cheap.
    tables: Arc<disc::DiscTables>,
}

struct BallMap;
impl RadialMap for BallMap {
    fn g(&self, _r: f64) -> f64 {
        4.0
    }
    fn dir(&self, xx: f64, yy: f64) -> [f64; 3] {
        ball_dir(xx, yy)
    }
    fn h(&self, _r: f64) -> f64 {
        2.0
    }
}

impl MirrorBall {
    /// Row `y` of the per-texel direction (f32) and solid-angle tables.
    #[inline]
    pub fn row_tables(&self, y: usize) -> (&[[f32; 3]], &[f64]) {
        self.tables.row(y)
    }

    /// The layout of an `n x n` ball image; builds the direction and exact
    /// solid-angle tables (O(n^2) work, shared by clones).
    pub fn new(n: usize) -> Self {
        Self {
            n,
            tables: Arc::new(disc::DiscTables::new(n, &BallMap)),
        }
    }
}

#[inline]
fn ball_dir(xx: f64, yy: f64) -> [f64; 3] {
    let r2 = xx * xx + yy * yy;
    if r2 >= 1.0 {
        return [0.0, 0.0, -1.0];
    }
    let nz = (1.0 - r2).sqrt();
    [2.0 * nz * xx, 2.0 * nz * yy, 2.0 * nz * nz - 1.0]
}

impl Layout for MirrorBall {
    fn kind(&self) -> LayoutKind {
        LayoutKind::MirrorBall
    }
    fn width(&self) -> usize {
        self.n
    }
    fn height(&self) -> usize {
        self.n
    }
    fn texel_direction(&self, x: usize, y: usize) -> Option<[f64; 3]> {
        self.tables.direction(x, y)
    }
    fn texel_solid_angle(&self, x: usize, y: usize) -> f64 {
        self.tables.omega[y * self.n + x]
    }
    fn direction_to_pixel(&self, d: [f64; 3]) -> PixelPos {
        let d = normalize(d);
        // theta = 2 asin(r)  =>  r = sin(theta / 2) = sqrt((1 - cos theta) / 2)
        let r = (0.5 * (1.0 - d[2].clamp(-1.0, 1.0))).sqrt();
        let p = (d[0] * d[0] + d[1] * d[1]).sqrt();
        let (xx, yy) = if p > 0.0 {
            (r * d[0] / p, r * d[1] / p)
        } else {
            (0.0, 0.0)
        };
        let (px, py) = disc::to_pixel(self.n, xx, yy);
        PixelPos {
            x: px,
            y: py,
            region: [0, 0, self.n, self.n],
            wrap_x: false,
        }
    }
    fn for_each_in_row(&self, y: usize, f: &mut dyn FnMut(usize, [f64; 3], f64)) {
        self.tables.for_each_in_row(y, f);
    }
}
