//! Irradiance environment maps from the nine coefficients, in any layout:
//! `E(n) = n^T M n` per texel (RH2001 eq. 11-12), O(T) for T output texels.
//!
//! Two entry points:
//! - [`irradiance_values`]: `f64` values per texel through the 4x4 form, for
//!   measurements ([`crate::metrics`]);
//! - [`irradiance_image`] / [`irradiance_image_into`]: the `f32` RGB image to
//!   write, fast. A latlong map takes a row-separable path (below); other
//!   layouts evaluate the 4x4 form per texel. Rows run in parallel with
//!   rayon (feature `parallel`).
//!
//! Every [`Quantity`]: `E`, `E / pi`, or the reconstruction `sum L_lm Y_lm`
//! (also a 4x4 form for l <= 2). Any number of bands: [`crate::sh::map`].
//!
//! Latlong fast path. With `n = (st sp, ct, st cp)` (see
//! [`crate::layout::latlong`]; st, ct constant along a row, sp, cp per column)
//! and the symmetric M of one channel,
//!
//! ```text
//! E = M00 x^2 + M11 y^2 + M22 z^2 + 2 M01 xy + 2 M02 xz + 2 M12 yz
//!   + 2 M03 x + 2 M13 y + 2 M23 z + M33.
//! ```
//!
//! Substituting and using `sp^2 = 1 - cp^2`:
//! `E = a0 + a1 sp + a2 cp + a3 cp^2 + a4 sp cp` with, per row,
//! `a0 = M11 ct^2 + 2 M13 ct + M33 + M00 st^2`, `a1 = 2 st (M01 ct + M03)`,
//! `a2 = 2 st (M12 ct + M23)`, `a3 = (M22 - M00) st^2`, `a4 = 2 M02 st^2`:
//! four multiply-adds per channel and texel against per-column tables. The
//! row coefficients are formed in `f64` and the texel sums in `f32` (the
//! precision of the image written; the terms are at most a few times the
//! coefficients, so the rounding is ~1e-6 of them, checked against the
//! nine-term sum in tests/irr_map.rs).

use crate::coeffs::ShCoeffs;
use crate::error::Error;
use crate::irradiance::{eval_matrix, matrices, Mat4};
use crate::layout::{EnvLayout, LatLong, Layout};
use std::f64::consts::PI;

/// What an irradiance map holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Quantity {
    /// Irradiance `E` (input radiance units x sr): `pi L` under a constant
    /// environment of radiance L. The default, as in RH2001.
    #[default]
    Irradiance,
    /// `E / pi`: the outgoing radiance of a white Lambertian surface (what
    /// many engines store; multiply by albedo to shade). Equals L under a
    /// constant environment of radiance L.
    Radiance,
    /// The environment's own radiance as the coefficients reconstruct it,
    /// `L(d) = sum_lm L_lm Y_lm(d)` (band-limited; no clamped cosine). Not
    /// a multiple of E. Named apart from [`Quantity::Radiance`], which has
    /// meant `E / pi` since the first release.
    Reconstruction,
}

impl Quantity {
    /// Every quantity, in the order the front ends list them.
    pub const ALL: [Quantity; 3] = [
        Quantity::Irradiance,
        Quantity::Radiance,
        Quantity::Reconstruction,
    ];

    /// The quantity's name in outputs and options ("irradiance", "radiance", "reconstruction").
    pub fn name(self) -> &'static str {
        match self {
            Quantity::Irradiance => "irradiance",
            Quantity::Radiance => "radiance",
            Quantity::Reconstruction => "reconstruction",
        }
    }

    /// The quantity a name (or alias, any case) stands for: "irradiance" or
    /// "e"; "radiance", "e/pi" or "lambertian". `None` for any other name.
    pub fn from_name(s: &str) -> Option<Self> {
        match s.to_ascii_lowercase().as_str() {
            "irradiance" | "e" => Some(Quantity::Irradiance),
            "radiance" | "e/pi" | "lambertian" => Some(Quantity::Radiance),
            "reconstruction" | "reconstructed" => Some(Quantity::Reconstruction),
            _ => None,
        }
    }

    /// Factor applied to E: 1 or 1/pi; `None` for the reconstruction, which
    /// is not a multiple of E.
    pub fn scale(self) -> Option<f64> {
        match self {
            Quantity::Irradiance => Some(1.0),
            Quantity::Radiance => Some(1.0 / PI),
            Quantity::Reconstruction => None,
        }
    }

    /// The factor band l's raw `L_lm` is multiplied by to give this
    /// quantity's coefficients: `A_l` (Funk-Hecke, any l), `A_l / pi`, or 1.
    pub fn band_factor(self, l: usize) -> f64 {
        match self.scale() {
            Some(s) => s * crate::sh::irradiance::a_l(l),
            None => 1.0,
        }
    }

    /// One-line definition with its unit, for outputs.
    pub fn description(self) -> &'static str {
        match self {
            Quantity::Irradiance => "irradiance E(n) = integral of L(l) max(n.l, 0) dl (input radiance units x sr)",
            Quantity::Radiance => "E(n) / pi = outgoing radiance of a white Lambertian surface with normal n (input radiance units)",
            Quantity::Reconstruction => "L(d) = sum_lm L_lm Y_lm(d) = the environment's radiance as the coefficients reconstruct it, band-limited (input radiance units)",
        }
    }
}

/// `E(n)` in `f64` at every texel of `layout` (row major; `[0, 0, 0]` where
/// the layout holds no direction), through the 4x4 form of RH2001 eq. 12.
pub fn irradiance_values(c: &ShCoeffs, layout: &EnvLayout) -> Vec<[f64; 3]> {
    let ms = matrices(c);
    let w = layout.width();
    let mut out = vec![[0.0; 3]; w * layout.height()];
    for_rows(&mut out, w, |y, row| {
        layout.for_each_in_row(y, &mut |x, d, _| {
            row[x] = std::array::from_fn(|ch| eval_matrix(&ms[ch], d));
        });
    });
    out
}

/// The `f32` RGB image (3 floats per texel, row major, top row first) of
/// `quantity` in `layout`; zero where the layout holds no direction.
pub fn irradiance_image(c: &ShCoeffs, layout: &EnvLayout, quantity: Quantity) -> Vec<f32> {
    let mut out = vec![0.0f32; 3 * layout.width() * layout.height()];
    fill_image(c, layout, quantity, &mut out);
    out
}

/// [`irradiance_image`] into a caller's buffer of `3 * width * height`
/// floats (every element is written).
///
/// # Errors
/// [`Error::BufferLength`] when `out` does not hold `3 * width * height`
/// floats of the layout; `out` is then left untouched.
pub fn irradiance_image_into(
    c: &ShCoeffs,
    layout: &EnvLayout,
    quantity: Quantity,
    out: &mut [f32],
) -> Result<(), Error> {
    let (w, h) = (layout.width(), layout.height());
    if out.len() != 3 * w * h {
        return Err(Error::BufferLength {
            len: out.len(),
            width: w,
            height: h,
        });
    }
    fill_image(c, layout, quantity, out);
    Ok(())
}

/// Writes every texel of `out`, which holds `3 * width * height` floats.
fn fill_image(c: &ShCoeffs, layout: &EnvLayout, quantity: Quantity, out: &mut [f32]) {
    let w = layout.width();
    let ms = quantity_matrices(c, quantity);
    match layout {
        EnvLayout::LatLong(ll) => latlong(&ms, ll, out),
        other => {
            for_rows(out, 3 * w, |y, row| {
                row.fill(0.0);
                other.for_each_in_row(y, &mut |x, d, _| {
                    for ch in 0..3 {
                        row[3 * x + ch] = eval_matrix(&ms[ch], d) as f32;
                    }
                });
            });
        }
    }
}

fn scale_matrix(m: &Mat4, s: f64) -> Mat4 {
    m.map(|r| r.map(|v| v * s))
}

/// The 4x4 forms of `quantity`: E's matrices (RH2001 eq. 12) scaled, or,
/// for the reconstruction `sum L_lm Y_lm`, E's matrices of the coefficients
/// divided by `A_l` (eq. 12 folds `A_l` into M, so `L_lm / A_l` gives the
/// plain sum; `A_l > 0` for l <= 2).
fn quantity_matrices(c: &ShCoeffs, quantity: Quantity) -> [Mat4; 3] {
    match quantity.scale() {
        Some(s) => matrices(c).map(|m| scale_matrix(&m, s)),
        None => {
            let mut plain = *c;
            for (i, row) in plain.c.iter_mut().enumerate() {
                let a = crate::irradiance::A[crate::basis::BAND[i]];
                for v in row.iter_mut() {
                    *v /= a;
                }
            }
            matrices(&plain)
        }
    }
}

/// Per-column tables of the latlong path: `sp, cp, cp^2, sp cp`.
struct Columns {
    sp: Vec<f32>,
    cp: Vec<f32>,
    cc: Vec<f32>,
    sc: Vec<f32>,
}

fn latlong(ms: &[Mat4; 3], ll: &LatLong, out: &mut [f32]) {
    let w = ll.width();
    let mut cols = Columns {
        sp: Vec::with_capacity(w),
        cp: Vec::with_capacity(w),
        cc: Vec::with_capacity(w),
        sc: Vec::with_capacity(w),
    };
    for x in 0..w {
        let (sp, cp) = ll.column(x);
        cols.sp.push(sp as f32);
        cols.cp.push(cp as f32);
        cols.cc.push((cp * cp) as f32);
        cols.sc.push((sp * cp) as f32);
    }
    for_rows(out, 3 * w, |y, row| {
        let (st, ct, _) = ll.row(y);
        let a: [[f32; 5]; 3] = std::array::from_fn(|ch| row_coeffs(&ms[ch], st, ct));
        latlong_row(&a, &cols, row);
    });
}

/// `a0..a4` of one row (see the module docs).
fn row_coeffs(m: &Mat4, st: f64, ct: f64) -> [f32; 5] {
    [
        m[1][1] * ct * ct + 2.0 * m[1][3] * ct + m[3][3] + m[0][0] * st * st,
        2.0 * st * (m[0][1] * ct + m[0][3]),
        2.0 * st * (m[1][2] * ct + m[2][3]),
        (m[2][2] - m[0][0]) * st * st,
        2.0 * m[0][2] * st * st,
    ]
    .map(|v| v as f32)
}

#[inline(always)]
fn latlong_row(a: &[[f32; 5]; 3], c: &Columns, row: &mut [f32]) {
    let iter = row.chunks_exact_mut(3).zip(
        c.sp.iter()
            .zip(c.cp.iter())
            .zip(c.cc.iter().zip(c.sc.iter())),
    );
    for (px, ((&sp, &cp), (&cc, &sc))) in iter {
        for ch in 0..3 {
            let k = &a[ch];
            px[ch] = k[0] + k[1] * sp + k[2] * cp + k[3] * cc + k[4] * sc;
        }
    }
}

/// Runs `f(y, row)` over the rows of `buf` (`row_len` elements each), in
/// parallel with feature `parallel`.
pub(crate) fn for_rows<E: Send>(
    buf: &mut [E],
    row_len: usize,
    f: impl Fn(usize, &mut [E]) + Sync + Send,
) {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        // At least ~16k elements per task keeps rayon's overhead small.
        let min_rows = (16384 / row_len.max(1)).max(1);
        buf.par_chunks_mut(row_len)
            .enumerate()
            .with_min_len(min_rows)
            .for_each(|(y, row)| f(y, row));
    }
    #[cfg(not(feature = "parallel"))]
    for (y, row) in buf.chunks_mut(row_len).enumerate() {
        f(y, row);
    }
}
