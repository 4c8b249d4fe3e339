//! The disc layouts (Debevec angular light probe, mirror ball): one
//! [`Layout`] parameterised by its [`RadialMap`]. The maps, the frame and the
//! solid-angle densities are in [`super::radial`]; the exact per-texel solid
//! angles (Green's theorem, one shared edge table by the disc's symmetry) in
//! [`super::disc_tables`], the rim in [`super::disc_rim`], the tables of one
//! quadrant and their rows in [`super::disc_rows`].

use super::disc_rows::{DiscTables, PairRow};
use super::radial::RadialMap;
use super::{normalize, Layout, LayoutKind, PixelPos};
use std::sync::Arc;

/// A square disc layout of side `n` under a radial map.
#[derive(Clone, Debug)]
pub struct DiscLayout {
    map: RadialMap,
    /// Solid angles and directions; shared so that cloning a layout (e.g.
    /// from a cache) is cheap.
    tables: Arc<DiscTables>,
}

impl DiscLayout {
    /// The `n x n` layout of `map`: builds the exact solid-angle and
    /// direction tables (in parallel with the `parallel` feature; the tables
    /// do not depend on the thread count).
    pub fn new(map: RadialMap, n: usize) -> Self {
        Self {
            map,
            tables: Arc::new(DiscTables::new(n, map)),
        }
    }

    /// The radial map.
    pub fn map(&self) -> RadialMap {
        self.map
    }

    /// Calls `f(x, direction, solid_angle)` for every texel of row `y`
    /// with a positive solid angle, left to right: the tables' f32
    /// direction and exact solid angle, with no per-texel dynamic call (the
    /// projections' inner loop).
    #[inline]
    pub fn visit_row(&self, y: usize, f: impl FnMut(usize, [f32; 3], f64)) {
        self.tables.visit_row(y, f)
    }

    /// Row `y` by pairs of texels mirrored in `X = 0` (same solid angle,
    /// directions that differ in the sign of x): `f(x_left, x_right,
    /// direction of x_right, solid_angle)`, `x_left == x_right` for the
    /// centre column of an odd side. For kernels that use the symmetry.
    #[inline]
    pub fn visit_pairs(&self, y: usize, f: impl FnMut(usize, usize, [f32; 3], f64)) {
        self.tables.visit_pairs(y, f)
    }

    /// Row `y`'s tables as the f32-lane projection reads them.
    #[inline]
    pub(crate) fn pair_row(&self, y: usize) -> PairRow<'_> {
        self.tables.pair_row(y)
    }
}

/// Pixel coordinates of disc point `(X, Y)`.
#[inline]
fn to_pixel(n: usize, xx: f64, yy: f64) -> (f64, f64) {
    ((xx + 1.0) * 0.5 * n as f64, (1.0 - yy) * 0.5 * n as f64)
}

impl Layout for DiscLayout {
    fn kind(&self) -> LayoutKind {
        self.map.kind()
    }
    fn width(&self) -> usize {
        self.tables.n
    }
    fn height(&self) -> usize {
        self.tables.n
    }
    fn texel_direction(&self, x: usize, y: usize) -> Option<[f64; 3]> {
        self.tables.direction(x, y)
    }
    fn texel_solid_angle(&self, x: usize, y: usize) -> f64 {
        self.tables.solid_angle(x, y)
    }
    fn direction_to_pixel(&self, d: [f64; 3]) -> PixelPos {
        let d = normalize(d);
        let r = self.map.radius(d[2]);
        let p = (d[0] * d[0] + d[1] * d[1]).sqrt();
        let (xx, yy) = if p > 0.0 {
            (r * d[0] / p, r * d[1] / p)
        } else {
            (0.0, 0.0)
        };
        let n = self.tables.n;
        let (px, py) = to_pixel(n, xx, yy);
        PixelPos {
            x: px,
            y: py,
            region: [0, 0, n, n],
            wrap_x: false,
        }
    }
    fn for_each_in_row(&self, y: usize, f: &mut dyn FnMut(usize, [f64; 3], f64)) {
        self.tables.for_each_in_row(y, f);
    }
}
