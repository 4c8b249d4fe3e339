//! The brute-force sum for a cube input (vertical and horizontal crosses,
//! stacked faces), face row by face row in O(1): the same discrete sum as
//! [`super::texels`], reorganised, not approximated. Cost O(T 6f) for T
//! normals and faces of f x f texels, against O(T 6 f^2).
//!
//! ## Why a face row is two range sums
//! Along one image row inside one face, the texel centres are `D_k / |D_k|`
//! with `D_k` the face-plane point of column k ([`crate::layout::CubeLayout`]:
//! one coordinate +-1, one fixed by the row, one `s_k = (2k+1)/f - 1`, or
//! reversed in the turned -Z face of a vertical cross): `D_k = P + k Q` is
//! affine in k. The texel's term is `L_k max(0, n . D_k) g_k` with
//! `g_k = dOmega_k / |D_k|` (as `l_k = D_k / |D_k|`), and `n . D_k = alpha + beta k` (`alpha = n.P`,
//! `beta = n.Q`) is positive on one run of columns: `k > -alpha/beta` when
//! `beta > 0`, `k < -alpha/beta` when `beta < 0`, all or none when `beta =
//! 0`. Over that run the face row's part of E is `alpha S_0 + beta S_1`
//! with `S_0 = sum L g`, `S_1 = sum L g k`: differences of prefix sums.
//!
//! `|D_k|` comes from the layout's unit direction `d_k = D_k / |D_k|`: the
//! face's own axis has `|D| = 1`, so `1 / |D_k| = max |d_k|` and `D_k =
//! d_k / max |d_k|`.
//!
//! ## Rounding
//! `f64` prefix sums over at most f terms; `|beta| <= 2/f` and `k < f`, so
//! `beta S_1` rounds like `S_0`: E is off by about `4 f 2^-53 Phi` at most
//! (`Phi = sum |L| dOmega`). `P` and `Q` come from the first and last
//! columns (rounding level off the exact affine map); a column put on the
//! wrong side of a run end by rounding has `n . D` at rounding level and
//! `max(0, .)` is continuous.

use super::arcs::BLOCK_TEXELS;
use super::blocks::{self, RowSums};
use super::Cancelled;
use crate::image::ImageView;
use crate::layout::{CubeLayout, Layout};

/// One face's run of columns in an image row.
#[derive(Clone, Debug, Default)]
pub(super) struct Segment {
    /// `D_k = p + k q`.
    p: [f64; 3],
    q: [f64; 3],
    /// Prefix sums over the columns before each entry of
    /// `[L g (r, g, b), L g k (r, g, b)]`; `len + 1` entries.
    prefix: Vec<[f64; 6]>,
}

/// A cube input prepared for the face-row-by-face-row brute-force sum.
#[derive(Clone, Debug)]
pub struct CubeSegments {
    layout: CubeLayout,
    /// RGB per pixel, row major (a copy of the input).
    radiance: Vec<f32>,
    texels: usize,
}

impl CubeSegments {
    /// The input `img` in the cube `layout` (the caller checked that the
    /// sizes agree: [`super::Source::from_image`]).
    pub(super) fn new(img: &ImageView, layout: &CubeLayout) -> Self {
        let mut radiance = Vec::with_capacity(3 * img.width * img.height);
        for y in 0..img.height {
            radiance.extend_from_slice(img.row(y));
        }
        let f = layout.face_size();
        Self {
            layout: layout.clone(),
            radiance,
            texels: 6 * f * f,
        }
    }

    /// Number of face texels (S).
    pub fn len(&self) -> usize {
        self.texels
    }

    /// True for faces of no texel (never for a valid layout).
    pub fn is_empty(&self) -> bool {
        self.texels == 0
    }

    /// Irradiance E(n) (input radiance x sr) at each unit normal, with
    /// progress and cancellation as in [`super::irradiance_at_with`]; the
    /// same result on any thread count.
    ///
    /// # Errors
    /// [`Cancelled`] when `progress` returned `false`.
    pub fn irradiance_at_with(
        &self,
        normals: &[[f64; 3]],
        progress: &(dyn Fn(usize) -> bool + Sync),
    ) -> Result<Vec<[f64; 3]>, Cancelled> {
        blocks::irradiance(self, normals, progress)
    }
}

/// `d / max |d_i|`, and `max |d_i|`.
fn on_face(d: [f64; 3]) -> ([f64; 3], f64) {
    let m = d[0].abs().max(d[1].abs()).max(d[2].abs());
    (d.map(|c| c / m), m)
}

impl RowSums for CubeSegments {
    type Normal = [f64; 3];
    type Table = Vec<Segment>;
    fn rows(&self) -> usize {
        self.layout.height()
    }
    fn block_rows(&self) -> usize {
        (BLOCK_TEXELS / self.layout.width().max(1)).clamp(1, self.rows().max(1))
    }
    fn normal(&self, n: [f64; 3]) -> [f64; 3] {
        n
    }
    fn build(&self, y: usize, t: &mut Vec<Segment>) {
        let f = self.layout.face_size();
        let w = self.layout.width();
        let row = &self.radiance[3 * w * y..3 * w * (y + 1)];
        t.clear();
        let mut first = [0.0; 3];
        self.layout.visit_row(y, |x, d, dw| {
            let k = x % f;
            let (dk, m) = on_face(d);
            if k == 0 {
                first = dk;
                t.push(Segment {
                    p: dk,
                    q: [0.0; 3],
                    prefix: vec![[0.0; 6]],
                });
            }
            let seg = t.last_mut().expect("k == 0 opened a segment");
            if k + 1 == f && f > 1 {
                let inv = 1.0 / (f - 1) as f64;
                seg.q = [0, 1, 2].map(|i| (dk[i] - first[i]) * inv);
            }
            let g = dw * m;
            let mut s = *seg.prefix.last().expect("starts with one entry");
            for ch in 0..3 {
                let lg = row[3 * x + ch] as f64 * g;
                s[ch] += lg;
                s[3 + ch] += lg * k as f64;
            }
            seg.prefix.push(s);
        });
    }
    fn add(&self, _y: usize, t: &Vec<Segment>, n: &[f64; 3], e: &mut [f64; 3]) {
        let dot = |v: [f64; 3]| n[0] * v[0] + n[1] * v[1] + n[2] * v[2];
        for seg in t {
            let len = seg.prefix.len() - 1;
            let (alpha, beta) = (dot(seg.p), dot(seg.q));
            // The run [lo, hi) of columns with alpha + beta k > 0.
            let (lo, hi) = if beta == 0.0 {
                if alpha > 0.0 {
                    (0, len)
                } else {
                    (0, 0)
                }
            } else {
                // Clamped before the cast: beta may be tiny.
                let k0 = (-alpha / beta).clamp(-1.0, len as f64 + 1.0);
                if beta > 0.0 {
                    ((k0.floor() as i64 + 1).clamp(0, len as i64) as usize, len)
                } else {
                    (0, (k0.ceil() as i64).clamp(0, len as i64) as usize)
                }
            };
            if lo >= hi {
                continue;
            }
            let (a, b) = (&seg.prefix[lo], &seg.prefix[hi]);
            for ch in 0..3 {
                e[ch] += alpha * (b[ch] - a[ch]) + beta * (b[3 + ch] - a[3 + ch]);
            }
        }
    }
}
