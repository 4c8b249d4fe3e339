//! Cube maps: six separate faces, vertical cross, horizontal cross.
//!
//! ## Faces
//! Face images follow the OpenGL cube-map convention (OpenGL 4.6 spec, table
//! 8.19, which three.js CubeTextureLoader, Filament and cmft also use for
//! separate faces): with `s` running left to right and `t` top to bottom over
//! the face image, both in [-1, 1],
//!
//! | face | direction |
//! |------|-----------|
//! | +X   | `( 1, -t, -s)` |
//! | -X   | `(-1, -t,  s)` |
//! | +Y   | `( s,  1,  t)` |
//! | -Y   | `( s, -1, -t)` |
//! | +Z   | `( s, -t,  1)` |
//! | -Z   | `(-s, -t, -1)` |
//!
//! taken directly as sh9's canonical frame. This is the frame of the Debevec
//! cross and angular files: in the HDR Shop vertical cross the faces are
//! exactly these images, the back (-Z) face rotated by 180 degrees.
//!
//! ## Arrangements (face edge `f` pixels)
//! - vertical cross (3f x 4f): row 0 `+Y` (col 1); row 1 `-X +Z +X`; row 2
//!   `-Y` (col 1); row 3 `-Z` (col 1) rotated 180 degrees.
//! - horizontal cross (4f x 3f): row 0 `+Y` (col 1); row 1 `-X +Z +X -Z`;
//!   row 2 `-Y` (col 1).
//! - stacked faces (f x 6f): `+X -X +Y -Y +Z -Z` top to bottom (the order
//!   `px nx py ny pz nz`).
//!
//! ## Solid angle
//! A texel spanning `[s0, s1] x [t0, t1]` on the face plane at distance 1
//! subtends exactly `A(s0,t0) - A(s0,t1) - A(s1,t0) + A(s1,t1)` with
//! `A(x, y) = atan2(x y, sqrt(x^2 + y^2 + 1))`, the solid angle of the
//! rectangle from the face centre to the corner (x, y) (e.g. M. Mathar,
//! "Solid angle of a rectangular plate", 2014, eq. 27; as used by cmft's and
//! AMD CubeMapGen's texel solid angle). Summed over a face it gives 4 pi / 6.

use super::{normalize, Layout, LayoutKind, PixelPos};
use std::sync::Arc;

/// One face of a cube map, named by the axis its centre looks along (the
/// table above gives its directions).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CubeFace {
    /// +X, file name `px`.
    PX = 0,
    /// -X, file name `nx`.
    NX = 1,
    /// +Y (up), file name `py`.
    PY = 2,
    /// -Y (down), file name `ny`.
    NY = 3,
    /// +Z (the probe centre), file name `pz`.
    PZ = 4,
    /// -Z, file name `nz`.
    NZ = 5,
}

impl CubeFace {
    /// The six faces in file order `px nx py ny pz nz` (the discriminants).
    pub const ALL: [CubeFace; 6] = [
        CubeFace::PX,
        CubeFace::NX,
        CubeFace::PY,
        CubeFace::NY,
        CubeFace::PZ,
        CubeFace::NZ,
    ];

    /// `px`, `nx`, ...: the file names sh9 looks for.
    pub fn name(self) -> &'static str {
        ["px", "nx", "py", "ny", "pz", "nz"][self as usize]
    }

    /// Direction (not normalised) of face coordinates `(s, t)`.
    #[inline]
    pub fn dir(self, s: f64, t: f64) -> [f64; 3] {
        match self {
            CubeFace::PX => [1.0, -t, -s],
            CubeFace::NX => [-1.0, -t, s],
            CubeFace::PY => [s, 1.0, t],
            CubeFace::NY => [s, -1.0, -t],
            CubeFace::PZ => [s, -t, 1.0],
            CubeFace::NZ => [-s, -t, -1.0],
        }
    }

    /// The face a direction falls on, and its `(s, t)` coordinates.
    pub fn of_dir(d: [f64; 3]) -> (CubeFace, f64, f64) {
        let [x, y, z] = d;
        let (ax, ay, az) = (x.abs(), y.abs(), z.abs());
        if ax >= ay && ax >= az {
            if x > 0.0 {
                (CubeFace::PX, -z / ax, -y / ax)
            } else {
                (CubeFace::NX, z / ax, -y / ax)
            }
        } else if ay >= az {
            if y > 0.0 {
                (CubeFace::PY, x / ay, z / ay)
            } else {
                (CubeFace::NY, x / ay, -z / ay)
            }
        } else if z > 0.0 {
            (CubeFace::PZ, x / az, -y / az)
        } else {
            (CubeFace::NZ, -x / az, -y / az)
        }
    }
}

/// How six faces are placed in one image.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CubeArrangement {
    /// Vertical cross, `3f x 4f`, -Z at the bottom rotated 180 degrees.
    VCross,
    /// Horizontal cross, `4f x 3f`.
    HCross,
    /// The faces stacked top to bottom, `f x 6f`, in file order.
    Stacked,
}

/// Where a face sits: (column, row) in face units and whether it is rotated
/// by 180 degrees.
#[derive(Clone, Copy, Debug)]
struct Placement {
    col: usize,
    row: usize,
    rot180: bool,
}

impl CubeArrangement {
    fn placement(self, f: CubeFace) -> Placement {
        use CubeFace::*;
        let p = |col, row, rot180| Placement { col, row, rot180 };
        match self {
            CubeArrangement::VCross => match f {
                PY => p(1, 0, false),
                NX => p(0, 1, false),
                PZ => p(1, 1, false),
                PX => p(2, 1, false),
                NY => p(1, 2, false),
                NZ => p(1, 3, true),
            },
            CubeArrangement::HCross => match f {
                PY => p(1, 0, false),
                NX => p(0, 1, false),
                PZ => p(1, 1, false),
                PX => p(2, 1, false),
                NZ => p(3, 1, false),
                NY => p(1, 2, false),
            },
            CubeArrangement::Stacked => p(0, f as usize, false),
        }
    }

    fn grid(self) -> (usize, usize) {
        match self {
            CubeArrangement::VCross => (3, 4),
            CubeArrangement::HCross => (4, 3),
            CubeArrangement::Stacked => (1, 6),
        }
    }
}

/// A cube map in one of the three arrangements.
#[derive(Clone, Debug)]
pub struct CubeLayout {
    arr: CubeArrangement,
    f: usize,
    /// face cell (col, row) -> face, `None` for unused cells.
    cells: Vec<Option<(CubeFace, bool)>>,
    /// Solid angle of each texel of one face (the same for every face and
    /// symmetric under 180-degree rotation). Shared by clones (the loaders
    /// cache layouts and the streamed projection holds one: a 2048-pixel
    /// face's two tables are 67 MB).
    omega: Arc<[f64]>,
    /// Face coordinate of texel centres, `s_i = (2 i + 1) / f - 1`.
    centers: Vec<f64>,
    /// `1 / sqrt(s^2 + t^2 + 1)` at each texel centre of a face: the unit
    /// direction of a face texel is its signed, permuted `(s, t, 1)` times
    /// this (the same table serves all six faces). Shared by clones.
    inv_len: Arc<[f64]>,
    /// The f32 tables of the f32-lane projection kernel (shared by clones).
    lanes: FaceLanes,
    /// Sum of the solid angles of each row of a face.
    row_omega: Vec<f64>,
}

/// Per-texel f32 tables of one cube face (shared by the six faces; `f x f`
/// each, row-major): `dOmega`, `dOmega l` and `dOmega l^2` with
/// `l = 1 / |(s, t, 1)|`, and `s` per column.
#[derive(Clone, Debug)]
pub(crate) struct FaceLanes {
    /// `[dOmega, dOmega l, dOmega l^2]`, `f^2` floats each.
    pub(crate) w: [Arc<[f32]>; 3],
    /// Face coordinate `s` of each column's centre.
    pub(crate) s: Vec<f32>,
}

/// `A(x, y) = atan2(x y, sqrt(x^2 + y^2 + 1))`.
#[inline]
fn corner_area(x: f64, y: f64) -> f64 {
    (x * y).atan2((x * x + y * y + 1.0).sqrt())
}

impl CubeLayout {
    /// The layout of `arr` with faces of `f x f` pixels; computes the exact
    /// solid angle of every face texel (O(f^2) work).
    pub fn new(arr: CubeArrangement, f: usize) -> Self {
        let (gc, gr) = arr.grid();
        let mut cells = vec![None; gc * gr];
        for face in CubeFace::ALL {
            let p = arr.placement(face);
            cells[p.row * gc + p.col] = Some((face, p.rot180));
        }
        let edge = |i: usize| 2.0 * i as f64 / f as f64 - 1.0;
        let mut omega = vec![0.0; f * f];
        for j in 0..f {
            for i in 0..f {
                let (s0, s1, t0, t1) = (edge(i), edge(i + 1), edge(j), edge(j + 1));
                omega[j * f + i] = corner_area(s0, t0) - corner_area(s0, t1) - corner_area(s1, t0)
                    + corner_area(s1, t1);
            }
        }
        let centers: Vec<f64> = (0..f)
            .map(|i| (2 * i + 1) as f64 / f as f64 - 1.0)
            .collect();
        let mut inv_len = vec![0.0; f * f];
        for j in 0..f {
            for i in 0..f {
                let (s, t) = (centers[i], centers[j]);
                inv_len[j * f + i] = 1.0 / (s * s + t * t + 1.0).sqrt();
            }
        }
        let table = |g: fn(f64, f64) -> f64| -> Arc<[f32]> {
            let t = omega.iter().zip(inv_len.iter());
            t.map(|(&w, &l)| g(w, l) as f32).collect()
        };
        let lanes = FaceLanes {
            w: [
                table(|w, _| w),
                table(|w, l| w * l),
                table(|w, l| w * l * l),
            ],
            s: centers.iter().map(|&c| c as f32).collect(),
        };
        let row_omega = omega
            .chunks_exact(f.max(1))
            .map(|r| r.iter().sum())
            .collect();
        Self {
            lanes,
            row_omega,
            inv_len: inv_len.into(),
            arr,
            f,
            cells,
            omega: omega.into(),
            centers,
        }
    }

    /// Face edge in pixels.
    pub fn face_size(&self) -> usize {
        self.f
    }

    /// How the faces are placed in the image.
    pub fn arrangement(&self) -> CubeArrangement {
        self.arr
    }

    /// Pixel rectangle `[x0, y0, x1, y1)` of a face.
    pub fn face_rect(&self, face: CubeFace) -> [usize; 4] {
        let p = self.arr.placement(face);
        [
            p.col * self.f,
            p.row * self.f,
            (p.col + 1) * self.f,
            (p.row + 1) * self.f,
        ]
    }

    #[inline]
    fn cell(&self, x: usize, y: usize) -> Option<(CubeFace, bool, usize, usize)> {
        let (gc, _) = self.arr.grid();
        let (cx, cy) = (x / self.f, y / self.f);
        let (face, rot) = self.cells[cy * gc + cx]?;
        let (mut i, mut j) = (x % self.f, y % self.f);
        if rot {
            i = self.f - 1 - i;
            j = self.f - 1 - j;
        }
        Some((face, rot, i, j))
    }
}

/// One face's part of an image row, for the f32-lane projection: where it
/// starts, its row in the face's own pixel frame and the face's frame.
#[derive(Clone, Copy, Debug)]
pub(crate) struct FaceRow {
    /// First pixel column of the face in the image row.
    pub x0: usize,
    /// Row within the face image as stored (top row 0).
    pub jj: usize,
    /// `d = l E (s', t', 1)` for the stored pixel's face coordinates
    /// `s' = centers[k]`, `t' = centers[jj]` (a signed permutation: the
    /// face's table above, negated in s and t for a face stored rotated).
    pub e: [[f64; 3]; 3],
}

impl CubeLayout {
    /// The faces crossed by image row `y`, left to right.
    pub(crate) fn face_rows(&self, y: usize) -> impl Iterator<Item = FaceRow> + '_ {
        let (gc, _) = self.arr.grid();
        let cy = y / self.f;
        (0..gc).filter_map(move |cx| {
            let (face, rot) = self.cells[cy * gc + cx]?;
            let sign = if rot { -1.0 } else { 1.0 };
            let c = face.dir(0.0, 0.0);
            let a = face.dir(sign, 0.0);
            let b = face.dir(0.0, sign);
            let mut e = [[0.0; 3]; 3];
            for m in 0..3 {
                e[m] = [a[m] - c[m], b[m] - c[m], c[m]];
            }
            Some(FaceRow {
                x0: cx * self.f,
                jj: y % self.f,
                e,
            })
        })
    }

    /// Row `jj` of the f32 tables and of their f64 sources (`dOmega`,
    /// `1 / |(s, t, 1)|`, the centres `s`), the centre `t` of the row, and
    /// the row's total solid angle.
    #[allow(clippy::type_complexity)]
    pub(crate) fn lanes_row(&self, jj: usize) -> ([&[f32]; 3], &[f32], [&[f64]; 3], f64, f64) {
        let r = jj * self.f..(jj + 1) * self.f;
        let w = &self.lanes.w;
        (
            [&w[0][r.clone()], &w[1][r.clone()], &w[2][r.clone()]],
            &self.lanes.s,
            [&self.omega[r.clone()], &self.inv_len[r], &self.centers],
            self.centers[jj],
            self.row_omega[jj],
        )
    }

    /// Calls `f(x, unit direction, solid angle)` for the face texels of row
    /// `y`; generic so the projection's loop is monomorphic.
    #[inline]
    pub fn visit_row(&self, y: usize, mut f: impl FnMut(usize, [f64; 3], f64)) {
        let (gc, _) = self.arr.grid();
        let cy = y / self.f;
        for cx in 0..gc {
            let Some((face, rot)) = self.cells[cy * gc + cx] else {
                continue;
            };
            let j = if rot {
                self.f - 1 - y % self.f
            } else {
                y % self.f
            };
            let t = self.centers[j];
            let wrow = &self.omega[j * self.f..(j + 1) * self.f];
            let lrow = &self.inv_len[j * self.f..(j + 1) * self.f];
            for k in 0..self.f {
                let i = if rot { self.f - 1 - k } else { k };
                let d = face.dir(self.centers[i], t);
                let l = lrow[i];
                f(cx * self.f + k, [d[0] * l, d[1] * l, d[2] * l], wrow[i]);
            }
        }
    }
}

impl Layout for CubeLayout {
    fn kind(&self) -> LayoutKind {
        match self.arr {
            CubeArrangement::VCross => LayoutKind::VCross,
            CubeArrangement::HCross => LayoutKind::HCross,
            CubeArrangement::Stacked => LayoutKind::Faces,
        }
    }
    fn width(&self) -> usize {
        self.arr.grid().0 * self.f
    }
    fn height(&self) -> usize {
        self.arr.grid().1 * self.f
    }
    fn texel_direction(&self, x: usize, y: usize) -> Option<[f64; 3]> {
        let (face, _, i, j) = self.cell(x, y)?;
        Some(normalize(face.dir(self.centers[i], self.centers[j])))
    }
    fn texel_solid_angle(&self, x: usize, y: usize) -> f64 {
        match self.cell(x, y) {
            Some((_, _, i, j)) => self.omega[j * self.f + i],
            None => 0.0,
        }
    }
    fn direction_to_pixel(&self, d: [f64; 3]) -> PixelPos {
        let (face, s, t) = CubeFace::of_dir(d);
        let p = self.arr.placement(face);
        let (mut u, mut v) = (
            (s + 1.0) * 0.5 * self.f as f64,
            (t + 1.0) * 0.5 * self.f as f64,
        );
        if p.rot180 {
            u = self.f as f64 - u;
            v = self.f as f64 - v;
        }
        PixelPos {
            x: (p.col * self.f) as f64 + u,
            y: (p.row * self.f) as f64 + v,
            region: self.face_rect(face),
            wrap_x: false,
        }
    }
    fn for_each_in_row(&self, y: usize, f: &mut dyn FnMut(usize, [f64; 3], f64)) {
        self.visit_row(y, f);
    }
}
