//! The brute-force ("standard method") irradiance that RH2001 compares its
//! nine coefficients against: for every normal n, the hemispherical integral
//! over every input texel,
//!
//! `E(n) = sum over texels t of L(t) max(n . l_t, 0) dOmega_t`,
//!
//! with `l_t` the texel-centre direction and `dOmega_t` the texel's exact
//! solid angle ([`crate::layout`]). This is the midpoint rule over the
//! texels, the same discretisation RH2001 (section 3) used for its
//! reference maps. It is computed exactly on the discrete input (no
//! sampling), by one of two paths that [`Source::from_image`] picks:
//!
//! - **latlong input** ([`arcs`]): each input row's part of the sum is three
//!   range sums over one arc of columns, O(1) per (normal, row) from prefix
//!   sums in `f64`; cost O(T H) for T normals and H rows, any output layout.
//! - **cube input** (vertical and horizontal crosses, stacked faces)
//!   ([`segments`]): along one image row inside one face the texel's
//!   face-plane point is affine in the column, so the lit texels are one run
//!   and its part is two range sums, O(1) per (normal, face row); cost
//!   O(T 6f) for faces of f x f.
//! - **disc layouts** (angular, mirror ball: no such structure along a row)
//!   ([`tiles`]): the image in tiles of 8 x 8 texels under a quadtree
//!   (`tile_tree`), each node with the box of its texel directions and
//!   its texels' `f64` sum `S` of `L dOmega l`; a node whose box lies wholly
//!   on one side of the great circle `n . l = 0` adds `n . S` or nothing,
//!   and only the tiles the circle crosses are summed texel by texel, with
//!   the `f32` kernel of [`texels`]. Cost per normal: the tiles along one
//!   great circle and the nodes above them, about `sqrt(S)` times a
//!   constant ([`cost_in_pairs`]).
//!
//! [`Source::texels`] keeps the plain sum over every texel ([`texels`]:
//! vectorised in `f32` lanes, cost O(T S) for S texels), for comparisons
//! and benchmarks.

pub mod arcs;
mod blocks;
pub mod segments;
pub mod texels;
mod tile_tree;
pub mod tiles;

pub use arcs::LatLongRows;
pub use segments::CubeSegments;
pub use texels::{
    irradiance_at, irradiance_at_f64, irradiance_at_with, Chunk, Real, Texels, CHUNKS_PER_BLOCK,
    LANES, NORMALS_PER_TASK,
};
pub use tiles::{TexelTiles, NORMALS_PER_WALK, RUN_CHUNKS};

use crate::error::Error;
use crate::image::ImageView;
use crate::layout::{EnvLayout, Layout};

/// The brute-force sum was stopped by the progress callback.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Cancelled;

impl std::fmt::Display for Cancelled {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("cancelled")
    }
}

impl std::error::Error for Cancelled {}

/// An input map prepared for the brute-force sum, on the fastest exact path
/// its layout allows.
#[derive(Clone, Debug)]
pub enum Source {
    /// A latlong input: row by row ([`arcs`]).
    LatLong(LatLongRows),
    /// A cube input: face row by face row ([`segments`]).
    Cube(CubeSegments),
    /// A disc layout: by tiles of texels ([`tiles`]).
    Tiles(TexelTiles),
    /// Texel by texel ([`texels`]): [`Source::texels`], the plain sum.
    Texels(Texels<f32>),
}

impl Source {
    /// `img` laid out as `layout`.
    ///
    /// # Errors
    /// [`Error::ImageLayoutMismatch`] when the image and layout sizes differ.
    pub fn from_image(img: &ImageView, layout: &EnvLayout) -> Result<Self, Error> {
        Error::check_image_layout(img, layout)?;
        Ok(match layout {
            EnvLayout::LatLong(l) => Source::LatLong(LatLongRows::new(img, l)),
            EnvLayout::Cube(c) => Source::Cube(CubeSegments::new(img, c)),
            _ => Source::Tiles(TexelTiles::from_image(img, layout)?),
        })
    }

    /// `img` laid out as `layout`, always on the texel-by-texel path (the
    /// plain sum, for comparisons and benchmarks).
    ///
    /// # Errors
    /// [`Error::ImageLayoutMismatch`] when the image and layout sizes differ.
    pub fn texels(img: &ImageView, layout: &EnvLayout) -> Result<Self, Error> {
        Ok(Source::Texels(Texels::from_image(img, layout)?))
    }

    /// Number of input texels with a non-zero solid angle (S).
    pub fn len(&self) -> usize {
        match self {
            Source::LatLong(r) => r.len(),
            Source::Cube(c) => c.len(),
            Source::Tiles(c) => c.len(),
            Source::Texels(t) => t.len(),
        }
    }

    /// True when no texel has a non-zero solid angle.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The path's name, as outputs report it: `"latlong rows"`, `"cube
    /// rows"`, `"texel tiles"` or `"texels"`.
    pub fn path(&self) -> &'static str {
        match self {
            Source::LatLong(_) => "latlong rows",
            Source::Cube(_) => "cube rows",
            Source::Tiles(_) => "texel tiles",
            Source::Texels(_) => "texels",
        }
    }

    /// Irradiance E(n) (input radiance x sr) at each unit normal, with
    /// progress and cancellation as in [`irradiance_at_with`]. The result is
    /// the same on any thread count.
    ///
    /// # Errors
    /// [`Cancelled`] when `progress` returned `false`.
    pub fn irradiance_at_with(
        &self,
        normals: &[[f64; 3]],
        progress: &(dyn Fn(usize) -> bool + Sync),
    ) -> Result<Vec<[f64; 3]>, Cancelled> {
        match self {
            Source::LatLong(r) => r.irradiance_at_with(normals, progress),
            Source::Cube(c) => c.irradiance_at_with(normals, progress),
            Source::Tiles(c) => c.irradiance_at_with(normals, progress),
            Source::Texels(t) => irradiance_at_with(t, normals, progress),
        }
    }

    /// [`Source::irradiance_at_with`] without progress reporting.
    pub fn irradiance_at(&self, normals: &[[f64; 3]]) -> Vec<[f64; 3]> {
        match self.irradiance_at_with(normals, &|_| true) {
            Ok(v) => v,
            Err(Cancelled) => unreachable!("the progress callback never cancels"),
        }
    }
}

/// Texel pairs one (normal, row) step of the latlong path (or one (normal,
/// face row) step of the cube path, which has no `acos`) costs: measured
/// 23 ns of CPU per step (`sh9 irradiance --method brute --size 256` on a
/// 1024x512 map, 131072 x 512 steps in 1.55 s user time, load 9-10) against
/// 0.4 ns per texel pair of the `f32` kernel (BENCHMARKS.md, section 2):
/// 58, rounded up to a power of two.
pub const ROW_STEP_PAIRS: u128 = 64;

/// Texel pairs of the direct kernel one normal costs on the tile path, per
/// `sqrt(S)` of its S input texels (the tiles along a great circle and the
/// nodes above them grow as the image side): measured 22-28 ms on one
/// thread for the 512 normals of a 32x16 map from the 1000x1000
/// `grace_probe.hdr` read as an angular map (S = 787,320), against
/// 245-340 ms for the plain sum over every texel (load 4-5): 11x, so
/// `S / 11 = 72,000 = 81 sqrt(S)` pairs a normal; 81 rounded up to a power
/// of two.
pub const TILE_SQRT_PAIRS: u128 = 128;

/// The cost of the brute-force sum of an input in `layout` at `normals`
/// normals, in texel pairs of the direct kernel, on the path
/// [`Source::from_image`] takes: `normals x H x` [`ROW_STEP_PAIRS`] for a
/// latlong input of H rows, `normals x 6f x` [`ROW_STEP_PAIRS`] for a cube
/// of f x f faces, otherwise (disc layouts, by tiles) `normals x min(P,`
/// [`TILE_SQRT_PAIRS`] `x ceil(sqrt P))` for an image of P pixels (an upper
/// bound of the S texels with a solid angle, a disc's corners included,
/// so that the limit needs no walk over the layout's texels: 13% above
/// the count of S for a 1000x1000 disc). For limits on a job's size.
pub fn cost_in_pairs(layout: &EnvLayout, normals: usize) -> u128 {
    let per_normal = match layout {
        EnvLayout::LatLong(l) => l.height() as u128 * ROW_STEP_PAIRS,
        EnvLayout::Cube(c) => 6 * c.face_size() as u128 * ROW_STEP_PAIRS,
        _ => {
            let p = layout.width() as u128 * layout.height() as u128;
            p.min(TILE_SQRT_PAIRS * (p as f64).sqrt().ceil() as u128)
        }
    };
    normals as u128 * per_normal
}

/// Brute-force irradiance of the map `img` (laid out as `layout`) at each
/// unit normal, in the frame of the layout (sh9's canonical frame).
///
/// # Errors
/// [`Error::ImageLayoutMismatch`] when `img` is not the size of `layout`.
pub fn reference_irradiance(
    img: &ImageView,
    layout: &EnvLayout,
    normals: &[[f64; 3]],
) -> Result<Vec<[f64; 3]>, Error> {
    Ok(Source::from_image(img, layout)?.irradiance_at(normals))
}

/// The unit normals of an output map's texels: `(texel index y * w + x,
/// direction)` for every texel that holds a direction and a non-zero solid
/// angle.
pub fn map_normals(out: &EnvLayout) -> (Vec<usize>, Vec<[f64; 3]>) {
    let w = out.width();
    let mut idx = Vec::new();
    let mut dirs = Vec::new();
    for y in 0..out.height() {
        out.for_each_in_row(y, &mut |x, d, _| {
            idx.push(y * w + x);
            dirs.push(d);
        });
    }
    (idx, dirs)
}

/// Brute-force irradiance map: E at every texel of the layout `out`, row
/// major, `[0, 0, 0]` where `out` holds no direction, with progress and
/// cancellation as in [`irradiance_at_with`].
///
/// # Errors
/// [`Cancelled`] when `progress` returned `false`.
pub fn reference_map_with(
    source: &Source,
    out: &EnvLayout,
    progress: &(dyn Fn(usize) -> bool + Sync),
) -> Result<Vec<[f64; 3]>, Cancelled> {
    let (idx, dirs) = map_normals(out);
    let e = source.irradiance_at_with(&dirs, progress)?;
    let mut map = vec![[0.0; 3]; out.width() * out.height()];
    for (i, v) in idx.into_iter().zip(e) {
        map[i] = v;
    }
    Ok(map)
}

/// Brute-force irradiance map of `img` in the layout `out` (see
/// [`reference_map_with`]).
///
/// # Errors
/// [`Error::ImageLayoutMismatch`] when `img` is not the size of `layout`.
pub fn reference_map(
    img: &ImageView,
    layout: &EnvLayout,
    out: &EnvLayout,
) -> Result<Vec<[f64; 3]>, Error> {
    let s = Source::from_image(img, layout)?;
    Ok(reference_map_with(&s, out, &|_| true)?)
}
