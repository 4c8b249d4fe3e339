//! Latitude-longitude (equirectangular) maps, 2:1.
//!
//! Orientation (the Debevec / HDR Shop latlong convention, and that of the
//! latlong files in the RH2001 probe set): the top row is +y, the centre
//! column is +z (the angular probe's centre), moving right from the centre
//! turns toward +x. With `u = (x + 0.5) / W`, `v = (y + 0.5) / H`:
//! `phi = 2 pi (u - 1/2)`, `theta = pi v` (polar angle from +y), and
//! `d = (sin theta sin phi, cos theta, sin theta cos phi)`.
//!
//! Solid angle of row j (exact, the band between two cones divided into W
//! equal wedges): `dOmega = (2 pi / W) (cos theta_j - cos theta_{j+1})`,
//! `theta_j = pi j / H`.
//!
//! For the projection's fast path the layout also keeps the exact integrals
//! over each row's band (`integral f(theta) sin(theta) dtheta`) of the polar
//! factors of the basis and over each column (`integral g(phi) dphi`) of the
//! azimuthal ones, so a latlong texel contributes the exact integral of
//! `Y_lm` over its footprint (box reconstruction of the image), not a
//! midpoint estimate. See [`crate::projection`].

use super::{Layout, LayoutKind, PixelPos};
use std::f64::consts::PI;

/// A `w x h` latitude-longitude map with its exact row solid angles and
/// the per-row and per-column basis integrals of the fast projection.
#[derive(Clone, Debug)]
pub struct LatLong {
    w: usize,
    h: usize,
    /// sin/cos of phi at column centres.
    col: Vec<(f64, f64)>,
    /// (sin theta, cos theta, dOmega) per row.
    rows: Vec<(f64, f64, f64)>,
    /// Exact band integrals per row, see [`RowIntegrals`].
    row_int: Vec<RowIntegrals>,
    /// Exact column integrals of phi, structure of arrays: cos, sin,
    /// cos^2, sin cos (the integral of 1 is `2 pi / W` for every column).
    col_int: ColumnIntegrals,
    /// The same in f32, repeated per channel, for the f32-lane kernel.
    lanes: ColumnLanes,
}

/// Column tables of a latlong row in f32, each value repeated for the three
/// channels (`3 W` floats): the integrals over each column of `cos phi`,
/// `sin phi`, `cos^2 phi`, `sin phi cos phi`.
#[derive(Clone, Debug, Default)]
pub(crate) struct ColumnLanes {
    /// `[cos, sin, cos^2, sin cos]`, `3 W` floats each.
    pub(crate) t: [Vec<f32>; 4],
}

impl ColumnLanes {
    /// The f32 tables of the exact f64 column integrals.
    pub(crate) fn new(cols: &[&[f64]; 4]) -> Self {
        let expand = |c: &[f64]| c.iter().flat_map(|&v| [v as f32; 3]).collect();
        Self {
            t: [
                expand(cols[0]),
                expand(cols[1]),
                expand(cols[2]),
                expand(cols[3]),
            ],
        }
    }
}

/// Exact integrals over each latlong column `[a, b]` of the azimuthal
/// factors: `cos = sin b - sin a`, `sin = cos a - cos b`,
/// `cos^2 = (b - a)/2 + (sin 2b - sin 2a)/4`, `sin cos = (sin^2 b - sin^2 a)/2`.
#[derive(Clone, Debug)]
pub struct ColumnIntegrals {
    /// Width of every column in radians, `2 pi / W` (the integral of 1).
    pub dphi: f64,
    /// Per column, the integral of `cos phi`.
    pub cos: Vec<f64>,
    /// Per column, the integral of `sin phi`.
    pub sin: Vec<f64>,
    /// Per column, the integral of `cos^2 phi`.
    pub cos2: Vec<f64>,
    /// Per column, the integral of `sin phi cos phi`.
    pub sincos: Vec<f64>,
}

/// Integrals over one latlong row's band `[t0, t1]` of `f(theta) sin(theta)
/// dtheta` for the polar factors of the l <= 2 basis (st = sin theta, ct =
/// cos theta). Closed forms:
/// `p1 = cos t0 - cos t1`, `pc = (st1^2 - st0^2) / 2`, `ps = [t/2 - sin(2t)/4]`,
/// `psc = (st1^3 - st0^3) / 3`, `pcc = (ct0^3 - ct1^3) / 3`, `pss = p1 - pcc`.
#[derive(Clone, Copy, Debug)]
pub struct RowIntegrals {
    /// `f = 1`: `cos t0 - cos t1`, the row's solid angle per radian of azimuth.
    pub p1: f64,
    /// `f = cos theta`.
    pub pc: f64,
    /// `f = sin theta`.
    pub ps: f64,
    /// `f = sin theta cos theta`.
    pub psc: f64,
    /// `f = sin^2 theta`.
    pub pss: f64,
    /// `f = cos^2 theta`.
    pub pcc: f64,
}

impl LatLong {
    /// The layout of a `w x h` map (any size; 2:1 is the usual one) and its
    /// exact tables (O(w + h) work).
    pub fn new(w: usize, h: usize) -> Self {
        let col = (0..w)
            .map(|x| {
                let phi = 2.0 * PI * ((x as f64 + 0.5) / w as f64 - 0.5);
                phi.sin_cos()
            })
            .collect();
        let dphi = 2.0 * PI / w as f64;
        let rows = (0..h)
            .map(|y| {
                let t = PI * (y as f64 + 0.5) / h as f64;
                // cos t0 - cos t1 with t0 = t - pi/(2H), t1 = t + pi/(2H):
                // = 2 sin(t) sin(pi / (2H)), free of cancellation at the poles.
                let band = 2.0 * t.sin() * (0.5 * PI / h as f64).sin();
                (t.sin(), t.cos(), dphi * band)
            })
            .collect();
        let row_int = (0..h)
            .map(|y| {
                let t0 = PI * y as f64 / h as f64;
                let t1 = PI * (y as f64 + 1.0) / h as f64;
                let (s0, c0) = t0.sin_cos();
                let (s1, c1) = t1.sin_cos();
                let p1 = rows_band(y, h);
                let pcc = (c0 * c0 * c0 - c1 * c1 * c1) / 3.0;
                RowIntegrals {
                    p1,
                    pc: 0.5 * (s1 * s1 - s0 * s0),
                    ps: 0.5 * (t1 - t0) - 0.25 * ((2.0 * t1).sin() - (2.0 * t0).sin()),
                    psc: (s1 * s1 * s1 - s0 * s0 * s0) / 3.0,
                    pss: p1 - pcc,
                    pcc,
                }
            })
            .collect();
        let mut col_int = ColumnIntegrals {
            dphi: 2.0 * PI / w as f64,
            cos: Vec::with_capacity(w),
            sin: Vec::with_capacity(w),
            cos2: Vec::with_capacity(w),
            sincos: Vec::with_capacity(w),
        };
        for x in 0..w {
            let a = 2.0 * PI * (x as f64 / w as f64 - 0.5);
            let b = 2.0 * PI * ((x as f64 + 1.0) / w as f64 - 0.5);
            let (sa, ca) = a.sin_cos();
            let (sb, cb) = b.sin_cos();
            col_int.cos.push(sb - sa);
            col_int.sin.push(ca - cb);
            col_int
                .cos2
                .push(0.5 * (b - a) + 0.25 * ((2.0 * b).sin() - (2.0 * a).sin()));
            col_int.sincos.push(0.5 * (sb * sb - sa * sa));
        }
        let lanes = ColumnLanes::new(&[&col_int.cos, &col_int.sin, &col_int.cos2, &col_int.sincos]);
        Self {
            w,
            h,
            col,
            rows,
            row_int,
            col_int,
            lanes,
        }
    }

    /// Exact polar integrals of row y.
    #[inline]
    pub fn row_integrals(&self, y: usize) -> &RowIntegrals {
        &self.row_int[y]
    }

    /// Exact azimuthal integrals over the columns.
    #[inline]
    pub fn column_integrals(&self) -> &ColumnIntegrals {
        &self.col_int
    }

    /// The column integrals in f32 lanes (the projection's kernel).
    #[inline]
    pub(crate) fn column_lanes(&self) -> &ColumnLanes {
        &self.lanes
    }

    /// `(sin phi, cos phi)` of column x.
    #[inline]
    pub fn column(&self, x: usize) -> (f64, f64) {
        self.col[x]
    }

    /// `(sin theta, cos theta, dOmega)` of row y.
    #[inline]
    pub fn row(&self, y: usize) -> (f64, f64, f64) {
        self.rows[y]
    }
}

/// `cos t0 - cos t1` of row y, as `2 sin(t) sin(pi / (2H))`.
fn rows_band(y: usize, h: usize) -> f64 {
    let t = PI * (y as f64 + 0.5) / h as f64;
    2.0 * t.sin() * (0.5 * PI / h as f64).sin()
}

impl Layout for LatLong {
    fn kind(&self) -> LayoutKind {
        LayoutKind::LatLong
    }
    fn width(&self) -> usize {
        self.w
    }
    fn height(&self) -> usize {
        self.h
    }
    fn texel_direction(&self, x: usize, y: usize) -> Option<[f64; 3]> {
        let (sp, cp) = self.col[x];
        let (st, ct, _) = self.rows[y];
        Some([st * sp, ct, st * cp])
    }
    fn texel_solid_angle(&self, _x: usize, y: usize) -> f64 {
        self.rows[y].2
    }
    fn direction_to_pixel(&self, d: [f64; 3]) -> PixelPos {
        let phi = d[0].atan2(d[2]);
        let theta = d[1].clamp(-1.0, 1.0).acos();
        let u = phi / (2.0 * PI) + 0.5;
        let v = theta / PI;
        PixelPos {
            x: u * self.w as f64,
            y: v * self.h as f64,
            region: [0, 0, self.w, self.h],
            wrap_x: true,
        }
    }
    fn for_each_in_row(&self, y: usize, f: &mut dyn FnMut(usize, [f64; 3], f64)) {
        let (st, ct, w) = self.rows[y];
        for (x, &(sp, cp)) in self.col.iter().enumerate() {
            f(x, [st * sp, ct, st * cp], w);
        }
    }
}
