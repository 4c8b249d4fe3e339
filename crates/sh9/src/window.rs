//! Windowing (band-wise tapering) of the coefficients to control ringing,
//! and the automatic choice of the mildest window that makes E(n) >= 0.
//!
//! A window multiplies band l by a weight `w_l` (`w_0 = 1`): a convolution
//! with a zonal kernel, so it is rotation-invariant and keeps the total power
//! (band 0). The families follow Sloan, "Deringing Spherical Harmonics"
//! (SIGGRAPH Asia 2017 technical brief) and Filament's cmgen, with a cutoff
//! `w` in band units (`x = l / w`; weights are 0 for `l >= w`):
//! - `Hann`: `w_l = (1 + cos(pi x)) / 2`
//! - `Lanczos`: `w_l = sinc(pi x) = sin(pi x) / (pi x)`
//! - `Sinc4`: `w_l = sinc(pi x)^4`, cmgen's `--sh-window` (CubemapSH::sincWindow)
//!
//! A larger cutoff is a milder window (all weights tend to 1). [`auto`]
//! searches the largest cutoff for which the exact minimum of E over the
//! sphere ([`crate::ringing`]) is >= 0 in every channel; one cutoff serves
//! all three channels so the colour of the light does not shift by band.

use crate::coeffs::ShCoeffs;
use crate::error::Error;
use crate::irradiance::{irradiance, irradiance_coeffs};
use crate::ringing::min_irradiance;
use std::f64::consts::PI;

/// A window family (the formulas are in the module documentation).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Window {
    /// `w_l = (1 + cos(pi l / w)) / 2`.
    Hann,
    /// `w_l = sinc(pi l / w)`.
    Lanczos,
    /// `w_l = sinc(pi l / w)^4` (Filament cmgen's window).
    Sinc4,
}

impl Window {
    /// Every family, in the order names and help list them.
    pub const ALL: [Window; 3] = [Window::Hann, Window::Lanczos, Window::Sinc4];

    /// The family's name in outputs and options ("hann", "lanczos", "sinc4").
    pub fn name(self) -> &'static str {
        match self {
            Window::Hann => "hann",
            Window::Lanczos => "lanczos",
            Window::Sinc4 => "sinc4",
        }
    }

    /// The family a name (or alias, any case) stands for: "hann" or
    /// "hanning", "lanczos" or "sinc", "sinc4". `None` for any other name.
    pub fn from_name(s: &str) -> Option<Self> {
        match s.to_ascii_lowercase().as_str() {
            "hann" | "hanning" => Some(Window::Hann),
            "lanczos" | "sinc" => Some(Window::Lanczos),
            "sinc4" => Some(Window::Sinc4),
            _ => None,
        }
    }

    /// Weight of band `l` for cutoff `w` (> 0).
    pub fn weight(self, l: usize, w: f64) -> f64 {
        if l == 0 {
            return 1.0;
        }
        let x = l as f64 / w;
        // x >= 1 (or NaN from a zero cutoff): the band is cut off.
        if x >= 1.0 || x.is_nan() {
            return 0.0;
        }
        let sinc = |t: f64| (PI * t).sin() / (PI * t);
        match self {
            Window::Hann => 0.5 * (1.0 + (PI * x).cos()),
            Window::Lanczos => sinc(x),
            Window::Sinc4 => sinc(x).powi(4),
        }
    }
}

/// The coefficients with band l scaled by `window.weight(l, cutoff)`.
pub fn apply(c: &ShCoeffs, window: Window, cutoff: f64) -> ShCoeffs {
    let mut out = *c;
    for (i, row) in out.c.iter_mut().enumerate() {
        let w = window.weight(crate::basis::BAND[i], cutoff);
        for v in row.iter_mut() {
            *v *= w;
        }
    }
    out
}

/// Fibonacci-sphere normals at which [`change`] compares E before and after.
pub const CHANGE_SAMPLES: usize = 20_000;

/// How much a window changed the irradiance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Change {
    /// Relative change of the irradiance's energy `integral E^2` over the
    /// sphere (Parseval on the irradiance coefficients); <= 0 for a window.
    pub energy_rel: f64,
    /// max over the sphere of |E'(n) - E(n)| over all channels (sampled at
    /// 20,000 Fibonacci-sphere directions), in irradiance units.
    pub max_abs_diff: f64,
    /// `max_abs_diff` divided by the largest |E(n)| seen at those directions.
    pub max_rel_diff: f64,
}

/// How much the window that turned `before` into `after` changed the
/// irradiance (both raw `L_lm`; see [`Change`] for the measures).
pub fn change(before: &ShCoeffs, after: &ShCoeffs) -> Change {
    let energy = |c: &ShCoeffs| c.to_flat().iter().map(|v| v * v).sum::<f64>();
    let (eb, ea) = (irradiance_coeffs(before), irradiance_coeffs(after));
    change_of(energy(&eb), energy(&ea), |d| {
        (irradiance(before, d), irradiance(after, d))
    })
}

/// The [`Change`] from the energies of the irradiance coefficients before
/// and after (`integral E^2` by Parseval) and `at(n)`, the irradiance
/// before and after at a normal: the one measure of nine coefficients and
/// of N bands ([`crate::sh::window::change`]).
pub(crate) fn change_of(
    e_before: f64,
    e_after: f64,
    mut at: impl FnMut([f64; 3]) -> ([f64; 3], [f64; 3]),
) -> Change {
    let energy_rel = if e_before > 0.0 {
        (e_after - e_before) / e_before
    } else {
        0.0
    };
    let (mut dmax, mut emax) = (0.0f64, 0.0f64);
    for d in fibonacci(CHANGE_SAMPLES) {
        let (a, b) = at(d);
        for ch in 0..3 {
            dmax = dmax.max((a[ch] - b[ch]).abs());
            emax = emax.max(a[ch].abs());
        }
    }
    Change {
        energy_rel,
        max_abs_diff: dmax,
        max_rel_diff: if emax > 0.0 { dmax / emax } else { 0.0 },
    }
}

/// `n` nearly uniform unit vectors (the Fibonacci sphere): point k at
/// `z = 1 - 2 (k + 1/2) / n`, azimuth `k pi (3 - sqrt 5)` (the golden angle).
pub(crate) fn fibonacci(n: usize) -> impl Iterator<Item = [f64; 3]> {
    crate::quadrature::fibonacci_sphere(n).into_iter()
}

/// Result of [`auto`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AutoWindow {
    /// The cutoff chosen; `None` when E(n) >= 0 already (no window applied).
    pub cutoff: Option<f64>,
    /// The windowed coefficients (raw `L_lm`; the input when `cutoff` is `None`).
    pub coeffs: ShCoeffs,
    /// How much the window changed the irradiance (zero when none was applied).
    pub change: Change,
}

/// The smallest value of min E over the three channels.
fn worst_min(c: &ShCoeffs) -> f64 {
    min_irradiance(c)
        .iter()
        .map(|m| m.value)
        .fold(f64::INFINITY, f64::min)
}

/// The largest cutoff `w` with `ok(w)`, for a test that passes for small
/// cutoffs (strong windows) and fails for large ones: scans down
/// geometrically from 64 bands (weights within 0.2% of 1 for l <= 2; the
/// caller checks the unwindowed case first) to 1 (band 0 only), then
/// bisects between the last failing and the first passing cutoff to 1e-6
/// relative. `None` when even a cutoff of 1 fails. Shared by the nine
/// coefficients ([`auto`]) and any number of bands (`crate::sh::window`).
pub(crate) fn largest_passing_cutoff(ok: impl Fn(f64) -> bool) -> Option<f64> {
    let mut hi = 64.0; // fails (checked in the loop)
    let mut lo = None;
    let mut w = hi;
    while w > 1.0 {
        if ok(w) {
            lo = Some(w);
            break;
        }
        hi = w;
        w /= 1.05;
    }
    let mut lo = match lo {
        Some(l) => l,
        None if ok(1.0) => 1.0,
        None => return None,
    };
    while (hi - lo) > 1e-6 * lo {
        let mid = 0.5 * (lo + hi);
        if ok(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(lo)
}

/// The mildest window of the family (largest cutoff) with E(n) >= 0 in
/// every channel: a geometric scan of the cutoff down from 64 bands, then
/// bisection (`largest_passing_cutoff`), on the exact minimum of E
/// ([`crate::ringing`]). Fails when even band 0 alone is negative (a
/// negative mean radiance).
///
/// # Errors
/// [`Error::NegativeMean`] when band 0 alone is negative somewhere.
pub fn auto(c: &ShCoeffs, window: Window) -> Result<AutoWindow, Error> {
    if worst_min(c) >= 0.0 {
        return Ok(AutoWindow {
            cutoff: None,
            coeffs: *c,
            change: change(c, c),
        });
    }
    let lo = largest_passing_cutoff(|w| worst_min(&apply(c, window, w)) >= 0.0)
        .ok_or(Error::NegativeMean)?;
    let out = apply(c, window, lo);
    Ok(AutoWindow {
        cutoff: Some(lo),
        coeffs: out,
        change: change(c, &out),
    })
}

/// `--window auto` across families: of each family's mildest window
/// ([`auto`]), the one that changes the irradiance least (smallest max
/// |E' - E| over the sphere, [`Change::max_abs_diff`]); the first of
/// `families` wins a tie. Shared by the nine coefficients ([`auto_best`])
/// and any number of bands.
pub(crate) fn choose_family<T>(
    families: &[Window],
    mut run: impl FnMut(Window) -> Result<T, Error>,
    max_abs_diff: impl Fn(&T) -> f64,
) -> Result<(Window, T), Error> {
    let mut best: Option<(Window, T)> = None;
    for &f in families {
        let r = run(f)?;
        let better = match &best {
            None => true,
            Some((_, b)) => max_abs_diff(&r) < max_abs_diff(b),
        };
        if better {
            best = Some((f, r));
        }
    }
    best.ok_or(Error::NoWindowFamily)
}

/// The mildest window over `families` (e.g. [`Window::ALL`]): each family
/// at its largest cutoff with E(n) >= 0 ([`auto`]), then the family whose
/// window changes E least (smallest max |E' - E|); the first wins a tie.
///
/// # Errors
/// [`Error::NegativeMean`] as [`auto`]; [`Error::NoWindowFamily`] for an
/// empty `families`.
pub fn auto_best(c: &ShCoeffs, families: &[Window]) -> Result<(Window, AutoWindow), Error> {
    choose_family(families, |f| auto(c, f), |a| a.change.max_abs_diff)
}

/// What [`Windowing::auto_windowed`] chose: the family, the cutoff (`None`
/// when E(n) >= 0 already and no window was applied), the coefficients and
/// how much E changed.
#[derive(Clone, Debug)]
pub struct AutoChoice<T> {
    /// The family chosen.
    pub family: Window,
    /// The cutoff chosen, `None` when none was needed.
    pub cutoff: Option<f64>,
    /// The windowed coefficients (the input when `cutoff` is `None`).
    pub coeffs: T,
    /// How much the window changed E.
    pub change: Change,
}

/// One windowing interface over the nine coefficients ([`ShCoeffs`], this
/// module) and any number of bands ([`crate::sh::ShN`],
/// [`crate::sh::window`]), so that a front end applies a window, measures
/// it and chooses one automatically with one code path.
pub trait Windowing: Sized {
    /// The smallest minimum of E(n) over the three channels (exact for the
    /// nine coefficients; for N bands as [`crate::sh::window::min_irradiance`]).
    fn worst_min_irradiance(&self) -> f64;
    /// The coefficients with `window` at `cutoff` ([`apply`]).
    fn windowed(&self, window: Window, cutoff: f64) -> Self;
    /// How much E changed from `before` to `self` ([`change`]).
    fn change_from(&self, before: &Self) -> Change;
    /// The automatic window ([`auto_best`]) over `families`.
    ///
    /// # Errors
    /// As [`auto_best`].
    fn auto_windowed(&self, families: &[Window]) -> Result<AutoChoice<Self>, Error>;
}

impl Windowing for ShCoeffs {
    fn worst_min_irradiance(&self) -> f64 {
        worst_min(self)
    }
    fn windowed(&self, window: Window, cutoff: f64) -> Self {
        apply(self, window, cutoff)
    }
    fn change_from(&self, before: &Self) -> Change {
        change(before, self)
    }
    fn auto_windowed(&self, families: &[Window]) -> Result<AutoChoice<Self>, Error> {
        let (family, a) = auto_best(self, families)?;
        Ok(AutoChoice {
            family,
            cutoff: a.cutoff,
            coeffs: a.coeffs,
            change: a.change,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::basis;

    fn point_light(s: [f64; 3]) -> ShCoeffs {
        let y = basis::eval(s);
        ShCoeffs::from_array(std::array::from_fn(|i| [y[i]; 3]))
    }

    #[test]
    fn weights_match_closed_forms() {
        // Hann at x = 1/2: (1 + cos(pi/2))/2 = 1/2; Lanczos at x = 1/2:
        // sin(pi/2)/(pi/2) = 2/pi; sinc4 = (2/pi)^4. Band 0 is always 1,
        // l >= cutoff is 0.
        assert!((Window::Hann.weight(1, 2.0) - 0.5).abs() < 1e-15);
        assert!((Window::Lanczos.weight(1, 2.0) - 2.0 / PI).abs() < 1e-15);
        assert!((Window::Sinc4.weight(1, 2.0) - (2.0 / PI).powi(4)).abs() < 1e-15);
        for w in Window::ALL {
            assert_eq!(w.weight(0, 0.5), 1.0);
            assert_eq!(w.weight(2, 2.0), 0.0);
            assert!(w.weight(2, 1e9) > 0.999_999);
            assert_eq!(Window::from_name(w.name()), Some(w));
        }
    }

    #[test]
    fn window_keeps_band0_and_scales_bands() {
        let c = point_light([0.0, 0.0, 1.0]);
        let w = apply(&c, Window::Hann, 4.0);
        assert_eq!(w.c[0], c.c[0]);
        let w1 = 0.5 * (1.0 + (PI / 4.0).cos());
        assert!((w.c[2][0] - w1 * c.c[2][0]).abs() < 1e-15);
    }

    #[test]
    fn auto_makes_point_light_non_negative_and_is_mildest() {
        // A point light rings to -19/480 of its power (see ringing.rs); the
        // auto window must end at >= 0, and a slightly milder one (cutoff +1%)
        // must still ring, i.e. the search found the boundary.
        for win in Window::ALL {
            let c = point_light([0.6, 0.0, 0.8]);
            let a = auto(&c, win).unwrap();
            let cut = a.cutoff.expect("a point light needs a window");
            assert!(worst_min(&a.coeffs) >= 0.0);
            assert!(
                worst_min(&apply(&c, win, cut * 1.01)) < 0.0,
                "{win:?} cutoff {cut} not the mildest"
            );
            assert!(a.change.energy_rel < 0.0 && a.change.max_abs_diff > 0.0);
        }
    }

    #[test]
    fn auto_leaves_non_ringing_light_alone() {
        let mut c = ShCoeffs::zero();
        c.c[0] = [1.0; 3];
        c.c[2] = [0.1; 3];
        let a = auto(&c, Window::Hann).unwrap();
        assert!(a.cutoff.is_none());
        assert_eq!(a.coeffs, c);
        assert_eq!(a.change.max_abs_diff, 0.0);
    }

    #[test]
    fn auto_refuses_negative_mean() {
        let mut c = ShCoeffs::zero();
        c.c[0] = [-1.0; 3];
        assert!(auto(&c, Window::Lanczos).is_err());
    }

    #[test]
    fn auto_best_takes_the_family_that_changes_e_least() {
        // A point light needs a window in every family; the choice must be
        // the family whose own auto window has the smallest max |dE|, and
        // its result that family's auto result exactly.
        let c = point_light([0.0, 0.6, 0.8]);
        let (f, a) = auto_best(&c, &Window::ALL).unwrap();
        let each: Vec<_> = Window::ALL.iter().map(|&w| auto(&c, w).unwrap()).collect();
        let smallest = each
            .iter()
            .map(|x| x.change.max_abs_diff)
            .fold(f64::INFINITY, f64::min);
        assert_eq!(a.change.max_abs_diff, smallest);
        let k = Window::ALL.iter().position(|&w| w == f).unwrap();
        assert_eq!(a, each[k]);
        // One family: that family.
        let (f1, a1) = auto_best(&c, &[Window::Sinc4]).unwrap();
        assert_eq!((f1, a1), (Window::Sinc4, auto(&c, Window::Sinc4).unwrap()));
        // No ringing: no window, whichever family.
        let mut calm = ShCoeffs::zero();
        calm.c[0] = [1.0; 3];
        assert_eq!(auto_best(&calm, &Window::ALL).unwrap().1.cutoff, None);
        assert!(matches!(auto_best(&c, &[]), Err(Error::NoWindowFamily)));
        let mut neg = ShCoeffs::zero();
        neg.c[0] = [-1.0; 3];
        assert!(matches!(
            auto_best(&neg, &Window::ALL),
            Err(Error::NegativeMean)
        ));
    }
}
