//! Debevec angular light probes (RH2001's input format; Debevec, "Light
//! Probe Image Gallery"): a square image, centre = +z, rim = -z, x right, y up.
//! A disc point at radius r (1 = the rim) and angle phi = atan2(Y, X) is the
//! direction at polar angle `theta = pi r` from +z:
//! `d = (sin(theta) cos(phi), sin(theta) sin(phi), cos(theta))`, as in the
//! RH2001 prefilter program.
//!
//! Solid-angle density `g(r) = sin(pi r) pi / r`, so `G(r) = 1 - cos(pi r)` and
//! `h(r) = G / r^2 = 2 sin^2(pi r / 2) / r^2` (see [`super::disc`]).

use super::disc::{self, RadialMap};
use super::{normalize, Layout, LayoutKind, PixelPos};
use std::f64::consts::PI;
use std::sync::Arc;

/// An `n x n` angular light probe with its exact texel solid angles.
#[derive(Clone, Debug)]
pub struct Angular {
    n: usize,
    /// Solid angles and directions; shared so that cloning a layout (e.g.
    /// from a cache) is cheap.
    tables: Arc<disc::DiscTables>,
}

struct AngularMap;
impl RadialMap for AngularMap {
    fn g(&self, r: f64) -> f64 {
        if r < 1e-12 {
            PI * PI
        } else {
            PI * (PI * r).sin() / r
        }
    }
    fn dir(&self, xx: f64, yy: f64) -> [f64; 3] {
        angular_dir(xx, yy)
    }
    fn h(&self, r: f64) -> f64 {
        if r < 1e-6 {
            // limit of 2 sin^2(pi r/2)/r^2 = pi^2/2 (next term O(r^2))
            return 0.5 * PI * PI * (1.0 - PI * PI * r * r / 12.0);
        }
        let s = (0.5 * PI * r).sin();
        2.0 * s * s / (r * r)
    }
}

impl Angular {
    /// Row `y` of the per-texel direction (f32) and solid-angle tables.
    #[inline]
    pub fn row_tables(&self, y: usize) -> (&[[f32; 3]], &[f64]) {
        self.tables.row(y)
    }

    /// The layout of an `n x n` probe; builds the direction and exact
    /// solid-angle tables (O(n^2) work, shared by clones).
    pub fn new(n: usize) -> Self {
        Self {
            n,
            tables: Arc::new(disc::DiscTables::new(n, &AngularMap)),
        }
    }
}

/// Direction of disc point (X, Y) under the angular map; r clamped to 1.
#[inline]
pub(crate) fn angular_dir(xx: f64, yy: f64) -> [f64; 3] {
    let r = (xx * xx + yy * yy).sqrt();
    if r >= 1.0 {
        return [0.0, 0.0, -1.0];
    }
    let theta = PI * r;
    let (st, ct) = theta.sin_cos();
    if r == 0.0 {
        return [0.0, 0.0, 1.0];
    }
    [st * xx / r, st * yy / r, ct]
}

impl Layout for Angular {
    fn kind(&self) -> LayoutKind {
        LayoutKind::Angular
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
        let theta = d[2].clamp(-1.0, 1.0).acos();
        let r = theta / PI;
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
