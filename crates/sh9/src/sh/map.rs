//! Maps of any number of bands in any layout: the irradiance
//! `E(n) = sum_lm A_l L_lm Y_lm(n)` with the exact `A_l` of every l, `E/pi`,
//! or the radiance reconstruction `L(d) = sum_lm L_lm Y_lm(d)`
//! ([`crate::irrmap::Quantity`]), at the direction of every texel.
//!
//! Up to three bands this is [`crate::irrmap`] itself (the 4x4 forms of
//! RH2001 eq. 11-12, the latlong fast path), so a three-band map is the
//! nine-coefficient map bit for bit. From four bands on every texel
//! evaluates the basis by recurrence ([`super::basis`]) against the
//! coefficients multiplied by [`Quantity::band_factor`]: `O(N^2)` per
//! texel, rows in parallel (feature `parallel`). The texel direction is
//! renormalised in `f64` first (the disc layouts store theirs in `f32`, and
//! degree l scales with `|d|^l`).

use super::irradiance::Evaluator;
use super::ShN;
use crate::error::Error;
use crate::irrmap::{self, for_rows, Quantity};
use crate::layout::{normalize, EnvLayout, Layout};

/// The coefficients of `quantity` for raw `L_lm`: band l times
/// [`Quantity::band_factor`].
pub fn quantity_coeffs(c: &ShN, quantity: Quantity) -> ShN {
    c.scale_bands(|l| quantity.band_factor(l))
}

/// `quantity` in `f64` at every texel of `layout` (row major; `[0, 0, 0]`
/// where the layout holds no direction).
pub fn values(c: &ShN, layout: &EnvLayout, quantity: Quantity) -> Vec<[f64; 3]> {
    let q = quantity_coeffs(c, quantity);
    let w = layout.width();
    let mut out = vec![[0.0; 3]; w * layout.height()];
    for_rows(&mut out, w, |y, row| {
        let mut ev = Evaluator::new(q.bands());
        layout.for_each_in_row(y, &mut |x, d, _| row[x] = ev.eval(&q, normalize(d)));
    });
    out
}

/// The `f32` RGB image (3 floats per texel, row major, top row first) of
/// `quantity` in `layout`; zero where the layout holds no direction. Up
/// to three bands: [`crate::irrmap::irradiance_image`] of the first nine.
pub fn image(c: &ShN, layout: &EnvLayout, quantity: Quantity) -> Vec<f32> {
    if c.bands() <= 3 {
        return irrmap::irradiance_image(&c.nine(), layout, quantity);
    }
    let mut out = vec![0.0f32; 3 * layout.width() * layout.height()];
    fill(c, layout, quantity, &mut out);
    out
}

/// [`image`] into a caller's buffer of `3 * width * height` floats.
///
/// # Errors
/// [`Error::BufferLength`] when `out` has another length.
pub fn image_into(
    c: &ShN,
    layout: &EnvLayout,
    quantity: Quantity,
    out: &mut [f32],
) -> Result<(), Error> {
    if c.bands() <= 3 {
        return irrmap::irradiance_image_into(&c.nine(), layout, quantity, out);
    }
    let (w, h) = (layout.width(), layout.height());
    if out.len() != 3 * w * h {
        return Err(Error::BufferLength {
            len: out.len(),
            width: w,
            height: h,
        });
    }
    fill(c, layout, quantity, out);
    Ok(())
}

/// Every texel of `out` (`3 * width * height` floats), four bands or more.
fn fill(c: &ShN, layout: &EnvLayout, quantity: Quantity, out: &mut [f32]) {
    let q = quantity_coeffs(c, quantity);
    for_rows(out, 3 * layout.width(), |y, row| {
        row.fill(0.0);
        let mut ev = Evaluator::new(q.bands());
        layout.for_each_in_row(y, &mut |x, d, _| {
            let v = ev.eval(&q, normalize(d));
            for ch in 0..3 {
                row[3 * x + ch] = v[ch] as f32;
            }
        });
    });
}
