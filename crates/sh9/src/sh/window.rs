//! Windowing of any number of bands with the families of
//! [`crate::window::Window`] (the weights are defined for every l there),
//! the minimum of E, and the automatic window, for N bands.
//!
//! ## The minimum of E beyond l = 2
//! For l <= 2, `E(n)` is the quadratic form `n^T M n` and its minimum over
//! the sphere is solved exactly ([`crate::ringing`]). That stays exact for
//! **N <= 4 bands**: `A_3 = 0` (odd l > 1, see [`super::irradiance`]), so
//! band 3 adds nothing to E and the irradiance of 4 bands is the quadratic
//! form of the first nine (fewer bands zero-pad them). From **N = 5** on,
//! `A_4 != 0` and E is a polynomial of degree 4 or more on the sphere, whose
//! critical points have no closed form: [`min_irradiance`] then takes the
//! smallest value over [`SAMPLES`] Fibonacci-sphere normals, each channel's
//! best refined by a local search — a value E reaches (an upper bound of the
//! true minimum, found reliably when the basin of the minimum is wider than
//! the sample spacing of ~0.035 rad, i.e. for the smooth E of real maps),
//! not a proof, and [`MinE::exact`] says which it is.
//!
//! [`auto`] is the nine-coefficient [`crate::window::auto`] for N bands:
//! the largest cutoff whose windowed E has that minimum >= 0 (exact for
//! N <= 4, sampled from N = 5 on), with the same search and the same choice
//! across families ([`auto_best`]).

use super::irradiance::{a_l, irradiance_coeffs, Evaluator};
use super::ShN;
use crate::error::Error;
use crate::ringing::Minimum;
use crate::window::{self, fibonacci, Change, Window};

/// Normals sampled for the minimum of E from N = 5 bands on (spacing
/// `sqrt(4 pi / SAMPLES)` ~ 0.035 rad).
pub const SAMPLES: usize = 10_000;

/// Bands up to which the minimum of E is the exact l <= 2 solution.
pub const EXACT_MIN_BANDS: usize = 4;

/// The coefficients with band l scaled by `window.weight(l, cutoff)`.
pub fn apply(c: &ShN, window: Window, cutoff: f64) -> ShN {
    c.scale_bands(|l| window.weight(l, cutoff))
}

/// The minimum of E per channel, and whether it is exact (see the module
/// docs) or the smallest value found by sampling.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MinE {
    /// Per channel R, G, B: the value and a unit normal where E reaches it.
    pub channels: [Minimum; 3],
    /// Whether the values are the exact minima (N <= [`EXACT_MIN_BANDS`]).
    pub exact: bool,
}

impl MinE {
    /// The smallest minimum over the three channels.
    pub fn worst(&self) -> f64 {
        self.channels
            .iter()
            .map(|m| m.value)
            .fold(f64::INFINITY, f64::min)
    }
}

/// The minimum over the sphere of `E(n) = sum A_l L_lm Y_lm(n)` per
/// channel for raw `L_lm`: exact for N <= [`EXACT_MIN_BANDS`], sampled
/// and refined beyond ([`min_sampled`] with [`SAMPLES`] normals).
pub fn min_irradiance(c: &ShN) -> MinE {
    if c.bands() <= EXACT_MIN_BANDS {
        MinE {
            channels: crate::ringing::min_irradiance(&c.nine()),
            exact: true,
        }
    } else {
        MinE {
            channels: min_sampled(c, SAMPLES),
            exact: false,
        }
    }
}

/// The smallest irradiance per channel over `n` Fibonacci-sphere normals,
/// each channel's best refined by a shrinking-step local search (see the
/// module docs: an upper bound of the minimum, exact only where the search
/// reached the basin of the global minimum).
pub fn min_sampled(l: &ShN, n: usize) -> [Minimum; 3] {
    BandSums::new(l, n).min(l, super::irradiance::a_l)
}

/// `sum_m L_lm Y_lm(d)` per band, channel and sample direction: E of any
/// band weights `g_l` at the samples is then `sum_l g_l` of these, `O(N)`
/// per sample, so the automatic window re-weights without re-evaluating the
/// basis for every cutoff it tries.
struct BandSums {
    dirs: Vec<[f64; 3]>,
    bands: usize,
    /// `[sample * bands + l][channel]`.
    sums: Vec<[f64; 3]>,
}

impl BandSums {
    fn new(c: &ShN, n: usize) -> Self {
        let bands = c.bands();
        let basis = super::basis::Basis::new(bands);
        let dirs: Vec<[f64; 3]> = fibonacci(n).collect();
        let mut y = vec![0.0; bands * bands];
        let mut sums = vec![[0.0; 3]; n * bands];
        for (d, out) in dirs.iter().zip(sums.chunks_exact_mut(bands)) {
            basis.eval(*d, &mut y);
            for (l, o) in out.iter_mut().enumerate() {
                for i in l * l..(l + 1) * (l + 1) {
                    for ch in 0..3 {
                        o[ch] += y[i] * c.c[i][ch];
                    }
                }
            }
        }
        Self { dirs, bands, sums }
    }

    /// The minimum of `E = sum g_l L_lm Y_lm` per channel: the smallest at
    /// the samples, refined by a shrinking-step local search on `e`, the
    /// same function as coefficients (`g_l` times the raw ones).
    fn min(&self, raw: &ShN, g: impl Fn(usize) -> f64) -> [Minimum; 3] {
        let gl: Vec<f64> = (0..self.bands).map(&g).collect();
        let mut best = [Minimum {
            value: f64::INFINITY,
            dir: [0.0, 0.0, 1.0],
        }; 3];
        for (d, s) in self.dirs.iter().zip(self.sums.chunks_exact(self.bands)) {
            for ch in 0..3 {
                let v: f64 = s.iter().zip(gl.iter()).map(|(x, w)| x[ch] * w).sum();
                if v < best[ch].value {
                    best[ch] = Minimum { value: v, dir: *d };
                }
            }
        }
        let e = raw.scale_bands(g);
        let mut ev = Evaluator::new(self.bands);
        for (ch, b) in best.iter_mut().enumerate() {
            // Step of the order of the sample spacing, halved on no progress.
            let mut step = (4.0 / self.dirs.len() as f64).sqrt();
            while step > 1e-9 {
                let mut moved = false;
                for axis in 0..3 {
                    for sgn in [-1.0, 1.0] {
                        let mut d = b.dir;
                        d[axis] += sgn * step;
                        let d = crate::layout::normalize(d);
                        let v = ev.eval(&e, d)[ch];
                        if v < b.value {
                            *b = Minimum { value: v, dir: d };
                            moved = true;
                        }
                    }
                }
                if !moved {
                    step *= 0.5;
                }
            }
        }
        best
    }
}

/// How much a window changed the irradiance of N bands (the meaning of
/// [`crate::window::change`], which it is for N = 3): the relative change
/// of `integral E^2` by Parseval on `A_l L_lm`, and the max |E' - E| over
/// [`window::CHANGE_SAMPLES`] Fibonacci-sphere normals, absolute and over the largest |E|
/// seen there. `before` and `after` have the same bands.
pub fn change(before: &ShN, after: &ShN) -> Change {
    if before.bands() == 3 && after.bands() == 3 {
        return window::change(&before.nine(), &after.nine());
    }
    let eb = irradiance_coeffs(before);
    let ea = irradiance_coeffs(after);
    let energy = |c: &ShN| c.c.iter().flatten().map(|v| v * v).sum::<f64>();
    let mut ev = Evaluator::new(before.bands().max(after.bands()));
    window::change_of(energy(&eb), energy(&ea), |d| {
        (ev.eval(&eb, d), ev.eval(&ea, d))
    })
}

/// Result of [`auto`]: as [`crate::window::AutoWindow`] for N bands.
#[derive(Clone, Debug, PartialEq)]
pub struct AutoWindowN {
    /// The cutoff chosen; `None` when E(n) >= 0 already (no window applied).
    pub cutoff: Option<f64>,
    /// The windowed coefficients (the input when no window was needed).
    pub coeffs: ShN,
    /// How much the window changed E ([`change`]).
    pub change: Change,
    /// Whether the minimum of E that decided was exact (N <= 4).
    pub exact_min: bool,
}

/// The mildest window of the family (largest cutoff) with min E >= 0 in
/// every channel, the minimum as [`min_irradiance`] finds it; the search
/// of the nine-coefficient [`crate::window::auto`], which this is for
/// N = 3 (bit for bit).
///
/// # Errors
/// [`Error::NegativeMean`] when band 0 alone is negative somewhere.
pub fn auto(c: &ShN, family: Window) -> Result<AutoWindowN, Error> {
    if c.bands() == 3 {
        let a = window::auto(&c.nine(), family)?;
        return Ok(AutoWindowN {
            cutoff: a.cutoff,
            coeffs: ShN::from_nine(&a.coeffs),
            change: a.change,
            exact_min: true,
        });
    }
    let exact_min = c.bands() <= EXACT_MIN_BANDS;
    if min_irradiance(c).worst() >= 0.0 {
        return Ok(AutoWindowN {
            cutoff: None,
            coeffs: c.clone(),
            change: change(c, c),
            exact_min,
        });
    }
    // Exact: the l <= 2 solver on the windowed nine. Sampled: the band sums
    // of the samples once, re-weighted per cutoff (BandSums).
    let sampled = (!exact_min).then(|| BandSums::new(c, SAMPLES));
    let ok = |w: f64| match &sampled {
        None => min_irradiance(&apply(c, family, w)).worst() >= 0.0,
        Some(b) => {
            let m = b.min(c, |l| a_l(l) * family.weight(l, w));
            m.iter().all(|x| x.value >= 0.0)
        }
    };
    let cut = window::largest_passing_cutoff(ok).ok_or(Error::NegativeMean)?;
    let out = apply(c, family, cut);
    Ok(AutoWindowN {
        cutoff: Some(cut),
        change: change(c, &out),
        coeffs: out,
        exact_min,
    })
}

/// [`crate::window::auto_best`] for N bands: each family's [`auto`], then
/// the one that changes E least (smallest max |E' - E|).
///
/// # Errors
/// As [`auto`]; [`Error::NoWindowFamily`] for an empty `families`.
pub fn auto_best(c: &ShN, families: &[Window]) -> Result<(Window, AutoWindowN), Error> {
    window::choose_family(families, |f| auto(c, f), |a| a.change.max_abs_diff)
}

impl window::Windowing for ShN {
    fn worst_min_irradiance(&self) -> f64 {
        min_irradiance(self).worst()
    }
    fn windowed(&self, w: Window, cutoff: f64) -> Self {
        apply(self, w, cutoff)
    }
    fn change_from(&self, before: &Self) -> Change {
        change(before, self)
    }
    fn auto_windowed(&self, families: &[Window]) -> Result<window::AutoChoice<Self>, Error> {
        let (family, a) = auto_best(self, families)?;
        Ok(window::AutoChoice {
            family,
            cutoff: a.cutoff,
            coeffs: a.coeffs,
            change: a.change,
        })
    }
}
