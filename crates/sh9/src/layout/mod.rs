//! Environment-map layouts: texel -> direction, direction -> texel, and the
//! exact solid angle of every texel.
//!
//! Every direction is in sh9's canonical frame (see [`crate::frame`]): the
//! RH2001 / Debevec light-probe frame, x right, y up, +z the centre of an
//! angular light probe. Pixel coordinates are continuous, `(0, 0)` the top-left
//! corner of the image and texel `(i, j)` covering `[i, i+1) x [j, j+1)`.

mod cube;
mod disc;
mod disc_cells;
mod disc_rim;
mod disc_rows;
mod disc_tables;
pub mod latlong;
mod names;
mod radial;

pub use cube::{CubeArrangement, CubeFace, CubeLayout};
pub use disc::DiscLayout;
pub(crate) use disc_rows::{PairRow, ROW_PAD};
pub use latlong::LatLong;
pub use names::{UnknownLayout, LAYOUT_NAMES};
pub use radial::RadialMap;

use crate::error::Error;
use crate::image::ImageView;

/// The layouts sh9 reads and writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LayoutKind {
    /// Equirectangular 2:1.
    LatLong,
    /// Debevec angular light probe (square): `theta = pi * r`.
    Angular,
    /// Mirror ball / sphere map (square), orthographic view along -z.
    MirrorBall,
    /// Vertical cross, 3 faces wide and 4 tall (HDR Shop).
    VCross,
    /// Horizontal cross, 4 faces wide and 3 tall.
    HCross,
    /// Six separate faces stacked top to bottom in the order px nx py ny pz nz
    /// (width w, height 6w).
    Faces,
}

impl LayoutKind {
    /// Every layout, in the order names and help list them.
    pub const ALL: [LayoutKind; 6] = [
        LayoutKind::LatLong,
        LayoutKind::Angular,
        LayoutKind::MirrorBall,
        LayoutKind::VCross,
        LayoutKind::HCross,
        LayoutKind::Faces,
    ];

    /// The canonical name, written in JSON and messages; the aliases the
    /// parsers also take are in [`LAYOUT_NAMES`].
    pub fn name(self) -> &'static str {
        match self {
            LayoutKind::LatLong => "latlong",
            LayoutKind::Angular => "angular",
            LayoutKind::MirrorBall => "mirrorball",
            LayoutKind::VCross => "vcross",
            LayoutKind::HCross => "hcross",
            LayoutKind::Faces => "faces",
        }
    }

    /// Detects the layout from the image size: 2:1 latlong, 3:4 vertical
    /// cross, 4:3 horizontal cross, 1:6 stacked faces. A square image is
    /// ambiguous between angular and mirror ball: `square_default` decides
    /// (sh9's CLI documents `angular`, the Debevec probe format).
    ///
    /// # Errors
    /// [`Error::EmptyImage`] for a zero side, [`Error::UnknownLayout`] when
    /// the aspect ratio fits none of these.
    pub fn detect(width: usize, height: usize, square_default: LayoutKind) -> Result<Self, Error> {
        if width == 0 || height == 0 {
            return Err(Error::EmptyImage { width, height });
        }
        if width == 2 * height {
            Ok(LayoutKind::LatLong)
        } else if width == height {
            Ok(square_default)
        } else if 4 * width == 3 * height && width.is_multiple_of(3) {
            Ok(LayoutKind::VCross)
        } else if 3 * width == 4 * height && height.is_multiple_of(3) {
            Ok(LayoutKind::HCross)
        } else if height == 6 * width {
            Ok(LayoutKind::Faces)
        } else {
            Err(Error::UnknownLayout { width, height })
        }
    }

    /// The image size of this layout with `size` as its characteristic
    /// dimension: the height of a latlong, the side of a square, the face
    /// edge of a cube layout.
    pub fn dims_for(self, size: usize) -> (usize, usize) {
        match self {
            LayoutKind::LatLong => (2 * size, size),
            LayoutKind::Angular | LayoutKind::MirrorBall => (size, size),
            LayoutKind::VCross => (3 * size, 4 * size),
            LayoutKind::HCross => (4 * size, 3 * size),
            LayoutKind::Faces => (size, 6 * size),
        }
    }
}

/// A continuous pixel position for a direction, with the rectangle the
/// bilinear lookup must stay inside (a cube face, the whole image) and
/// whether x wraps around (latlong).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelPos {
    /// Continuous column, pixel edges at integers (texel `x` spans `[x, x+1)`).
    pub x: f64,
    /// Continuous row from the top, pixel edges at integers.
    pub y: f64,
    /// `[x0, y0, x1, y1)` in whole texels.
    pub region: [usize; 4],
    /// True when the lookup wraps around horizontally (latlong's seam).
    pub wrap_x: bool,
}

/// One environment-map layout at one resolution.
pub trait Layout: Send + Sync {
    /// Which layout this is.
    fn kind(&self) -> LayoutKind;
    /// Image width in texels.
    fn width(&self) -> usize;
    /// Image height in texels.
    fn height(&self) -> usize;

    /// Unit direction through the centre of texel `(x, y)`; `None` for texels
    /// that hold no direction (outside the disc of a probe, the unused parts
    /// of a cross). For disc texels whose centre lies just outside the disc
    /// while part of the texel lies inside, the direction of the nearest disc
    /// point is returned, since their solid angle is not zero.
    fn texel_direction(&self, x: usize, y: usize) -> Option<[f64; 3]>;

    /// The exact solid angle (sr) the texel subtends; 0 where it holds none.
    fn texel_solid_angle(&self, x: usize, y: usize) -> f64;

    /// The continuous pixel position a unit direction maps to.
    fn direction_to_pixel(&self, d: [f64; 3]) -> PixelPos;

    /// Calls `f(x, direction, solid_angle)` for every texel of row `y` that
    /// has a non-zero solid angle. Layouts override it with a faster loop.
    fn for_each_in_row(&self, y: usize, f: &mut dyn FnMut(usize, [f64; 3], f64)) {
        for x in 0..self.width() {
            let w = self.texel_solid_angle(x, y);
            if w > 0.0 {
                if let Some(d) = self.texel_direction(x, y) {
                    f(x, d, w);
                }
            }
        }
    }
}

/// Any of sh9's layouts, as one concrete type.
#[derive(Clone, Debug)]
pub enum EnvLayout {
    /// [`LayoutKind::LatLong`].
    LatLong(LatLong),
    /// A [`DiscLayout`] under [`RadialMap::Angular`].
    Angular(DiscLayout),
    /// A [`DiscLayout`] under [`RadialMap::MirrorBall`].
    MirrorBall(DiscLayout),
    /// [`LayoutKind::VCross`], [`LayoutKind::HCross`] or [`LayoutKind::Faces`].
    Cube(CubeLayout),
}

impl EnvLayout {
    /// The layout of `kind` for an image of `width x height`; errors when the
    /// size does not fit the layout.
    ///
    /// # Errors
    /// [`Error::EmptyImage`] for a zero side, [`Error::LayoutSize`] when the
    /// size does not fit `kind`.
    pub fn new(kind: LayoutKind, width: usize, height: usize) -> Result<Self, Error> {
        if width == 0 || height == 0 {
            return Err(Error::EmptyImage { width, height });
        }
        let bad = |need: &'static str| {
            Err(Error::LayoutSize {
                kind,
                width,
                height,
                need,
            })
        };
        Ok(match kind {
            LayoutKind::LatLong => {
                if width != 2 * height {
                    return bad("twice as wide as tall (2:1)");
                }
                EnvLayout::LatLong(LatLong::new(width, height))
            }
            LayoutKind::Angular => {
                if width != height {
                    return bad("square");
                }
                EnvLayout::Angular(DiscLayout::new(RadialMap::Angular, width))
            }
            LayoutKind::MirrorBall => {
                if width != height {
                    return bad("square");
                }
                EnvLayout::MirrorBall(DiscLayout::new(RadialMap::MirrorBall, width))
            }
            LayoutKind::VCross => {
                if !width.is_multiple_of(3) || 4 * width != 3 * height {
                    return bad("3:4 with a width divisible by 3");
                }
                EnvLayout::Cube(CubeLayout::new(CubeArrangement::VCross, width / 3))
            }
            LayoutKind::HCross => {
                if !height.is_multiple_of(3) || 3 * width != 4 * height {
                    return bad("4:3 with a height divisible by 3");
                }
                EnvLayout::Cube(CubeLayout::new(CubeArrangement::HCross, height / 3))
            }
            LayoutKind::Faces => {
                if height != 6 * width {
                    return bad("six square faces stacked (1:6)");
                }
                EnvLayout::Cube(CubeLayout::new(CubeArrangement::Stacked, width))
            }
        })
    }

    /// The layout of `kind` at characteristic size `size` (see
    /// [`LayoutKind::dims_for`]).
    ///
    /// # Errors
    /// [`Error::EmptyImage`] for `size == 0`.
    pub fn with_size(kind: LayoutKind, size: usize) -> Result<Self, Error> {
        let (w, h) = kind.dims_for(size);
        Self::new(kind, w, h)
    }

    fn inner(&self) -> &dyn Layout {
        match self {
            EnvLayout::LatLong(l) => l,
            EnvLayout::Angular(l) | EnvLayout::MirrorBall(l) => l,
            EnvLayout::Cube(l) => l,
        }
    }
}

impl Layout for EnvLayout {
    fn kind(&self) -> LayoutKind {
        self.inner().kind()
    }
    fn width(&self) -> usize {
        self.inner().width()
    }
    fn height(&self) -> usize {
        self.inner().height()
    }
    fn texel_direction(&self, x: usize, y: usize) -> Option<[f64; 3]> {
        self.inner().texel_direction(x, y)
    }
    fn texel_solid_angle(&self, x: usize, y: usize) -> f64 {
        self.inner().texel_solid_angle(x, y)
    }
    fn direction_to_pixel(&self, d: [f64; 3]) -> PixelPos {
        self.inner().direction_to_pixel(d)
    }
    fn for_each_in_row(&self, y: usize, f: &mut dyn FnMut(usize, [f64; 3], f64)) {
        self.inner().for_each_in_row(y, f)
    }
}

/// Sum of all texel solid angles (4 pi for a complete layout).
pub fn solid_angle_sum(layout: &(impl Layout + ?Sized)) -> f64 {
    let mut s = 0.0;
    for y in 0..layout.height() {
        let mut row = 0.0;
        layout.for_each_in_row(y, &mut |_, _, w| row += w);
        s += row;
    }
    s
}

/// Bilinear lookup of the radiance seen in direction `d` (unit vector).
/// Texel centres sit at half-integer pixel coordinates; the four taps are
/// clamped to the direction's region (a cube face does not bleed into its
/// neighbour or the unused part of a cross), latlong wraps in x.
pub fn sample_bilinear(img: &ImageView, layout: &(impl Layout + ?Sized), d: [f64; 3]) -> [f32; 3] {
    let p = layout.direction_to_pixel(d);
    let [x0r, y0r, x1r, y1r] = p.region;
    let fx = p.x - 0.5;
    let fy = p.y - 0.5;
    let ix = fx.floor();
    let iy = fy.floor();
    let tx = (fx - ix) as f32;
    let ty = (fy - iy) as f32;
    let wrap = |i: i64| -> usize {
        if p.wrap_x {
            let n = (x1r - x0r) as i64;
            (x0r as i64 + (i - x0r as i64).rem_euclid(n)) as usize
        } else {
            i.clamp(x0r as i64, x1r as i64 - 1) as usize
        }
    };
    let clampy = |j: i64| -> usize { j.clamp(y0r as i64, y1r as i64 - 1) as usize };
    let (xa, xb) = (wrap(ix as i64), wrap(ix as i64 + 1));
    let (ya, yb) = (clampy(iy as i64), clampy(iy as i64 + 1));
    let a = img.pixel(xa, ya);
    let b = img.pixel(xb, ya);
    let c = img.pixel(xa, yb);
    let e = img.pixel(xb, yb);
    std::array::from_fn(|ch| {
        let top = a[ch] + (b[ch] - a[ch]) * tx;
        let bot = c[ch] + (e[ch] - c[ch]) * tx;
        top + (bot - top) * ty
    })
}

/// Normalises a vector; returns +z for a zero vector.
#[inline]
pub(crate) fn normalize(v: [f64; 3]) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if n > 0.0 {
        [v[0] / n, v[1] / n, v[2] / n]
    } else {
        [0.0, 0.0, 1.0]
    }
}
