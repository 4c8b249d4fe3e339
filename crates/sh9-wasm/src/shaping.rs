//! Ringing and windowing for the page: the exact minimum of E(n) over the
//! sphere ([`sh9::ringing`]) and the band windows ([`sh9::window`]), with
//! the window named as the page's select names it.

use sh9::window::{self, Window};
use sh9::ShCoeffs;

use crate::ViewerError;

fn window_of(name: &str) -> Result<Window, ViewerError> {
    Window::from_name(name).ok_or_else(|| ViewerError::UnknownWindow(name.to_owned()))
}

/// Per channel: `[min E, x, y, z]` of the direction where it is reached.
pub fn min_irradiance(c: &ShCoeffs) -> [f64; 12] {
    let m = sh9::ringing::min_irradiance(c);
    let mut out = [0.0; 12];
    for ch in 0..3 {
        out[4 * ch] = m[ch].value;
        out[4 * ch + 1..4 * ch + 4].copy_from_slice(&m[ch].dir);
    }
    out
}

/// The coefficients windowed by the family `name` at `cutoff` bands.
///
/// # Errors
/// [`ViewerError::BadCutoff`] unless `cutoff` is positive and finite;
/// [`ViewerError::UnknownWindow`] for an unknown family.
pub fn apply(c: &ShCoeffs, name: &str, cutoff: f64) -> Result<ShCoeffs, ViewerError> {
    if !(cutoff > 0.0 && cutoff.is_finite()) {
        return Err(ViewerError::BadCutoff(cutoff));
    }
    Ok(window::apply(c, window_of(name)?, cutoff))
}

/// `(cutoff, coefficients)`: the mildest window of the family with E >= 0;
/// cutoff `None` when none is needed.
///
/// # Errors
/// [`ViewerError::UnknownWindow`] for an unknown family;
/// [`ViewerError::Core`] when no window helps (a negative mean radiance).
pub fn auto(c: &ShCoeffs, name: &str) -> Result<(Option<f64>, ShCoeffs), ViewerError> {
    let a = window::auto(c, window_of(name)?)?;
    Ok((a.cutoff, a.coeffs))
}

/// `[energy_rel, max_abs_diff, max_rel_diff]` ([`window::change`]).
pub fn change(before: &ShCoeffs, after: &ShCoeffs) -> [f64; 3] {
    let ch = window::change(before, after);
    [ch.energy_rel, ch.max_abs_diff, ch.max_rel_diff]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_point_light_rings_and_the_auto_window_fixes_it() {
        // Nine coefficients of a unit point light at +y: L_lm = Y_lm(+y).
        // By the addition theorem its nine-term irradiance at angle t from
        // +y is E(t) = sum_l A_l (2l+1)/(4 pi) P_l(cos t)
        //            = 1/4 + cos(t)/2 + (5/32)(3 cos^2 t - 1),
        // smallest where dE/dcos = 1/2 + (15/16) cos t = 0, cos t = -8/15,
        // with E = -19/480 (RH2001's ringing opposite the light).
        let y = sh9::basis::eval([0.0, 1.0, 0.0]);
        let c = ShCoeffs::from_array(std::array::from_fn(|i| [y[i]; 3]));
        let m = min_irradiance(&c);
        for ch in 0..3 {
            // The minimiser is solved to f64 precision (bisection).
            assert!((m[4 * ch] + 19.0 / 480.0).abs() < 1e-12, "{m:?}");
            assert!((m[4 * ch + 2] + 8.0 / 15.0).abs() < 1e-6, "{m:?}");
        }
        // The automatic window must bring every channel to >= 0 (within the
        // bisection's 1e-6 relative tolerance on the cutoff).
        let (cutoff, w) = auto(&c, "hann").unwrap();
        assert!(cutoff.is_some());
        let after = min_irradiance(&w);
        assert!(after[0] >= -1e-6 * c.c[0][0], "{after:?}");
        assert!(change(&c, &w)[0] < 0.0);
        assert!(apply(&c, "nope", 2.0).is_err() && apply(&c, "hann", 0.0).is_err());
    }
}
