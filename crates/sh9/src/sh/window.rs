//! Windowing of any number of bands with the families of
//! [`crate::window::Window`] (the weights are defined for every l there),
//! and what becomes of the exact minimum of E.
//!
//! ## The minimum of E beyond l = 2
//! For l <= 2, `E(n)` is the quadratic form `n^T M n` and its minimum over
//! the sphere is solved exactly ([`crate::ringing`]). With more bands `E` is
//! a polynomial of degree `N - 1` on the sphere, whose critical points have
//! no closed form; [`min_sampled`] gives the smallest value over a dense
//! Fibonacci set of normals refined by local descent — a value reached
//! (an upper bound of the true minimum), not a proof of the minimum, and it
//! is reported as such. With three bands the exact solver is used.

use super::irradiance::{irradiance_coeffs, Evaluator};
use super::ShN;
use crate::window::Window;

/// The coefficients with band l scaled by `window.weight(l, cutoff)`.
pub fn apply(c: &ShN, window: Window, cutoff: f64) -> ShN {
    c.scale_bands(|l| window.weight(l, cutoff))
}

/// A minimum of E per channel found by sampling: value and normal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampledMin {
    /// The smallest sampled value (same unit as the function sampled).
    pub value: f64,
    /// The unit normal where it was found.
    pub dir: [f64; 3],
}

/// The smallest irradiance per channel over `n` Fibonacci-sphere normals,
/// each channel's best refined by a shrinking-step local search (see the
/// module docs: an upper bound of the minimum, exact only where the search
/// reached the basin of the global minimum).
pub fn min_sampled(l: &ShN, n: usize) -> [SampledMin; 3] {
    let e = irradiance_coeffs(l);
    let mut ev = Evaluator::new(l.bands());
    let mut best = [SampledMin {
        value: f64::INFINITY,
        dir: [0.0, 0.0, 1.0],
    }; 3];
    for d in fibonacci(n) {
        let v = ev.eval(&e, d);
        for ch in 0..3 {
            if v[ch] < best[ch].value {
                best[ch] = SampledMin {
                    value: v[ch],
                    dir: d,
                };
            }
        }
    }
    for (ch, b) in best.iter_mut().enumerate() {
        // Step of the order of the sample spacing, halved on no progress.
        let mut step = (4.0 / n as f64).sqrt();
        while step > 1e-9 {
            let mut moved = false;
            for axis in 0..3 {
                for sgn in [-1.0, 1.0] {
                    let mut d = b.dir;
                    d[axis] += sgn * step;
                    let d = crate::layout::normalize(d);
                    let v = ev.eval(&e, d)[ch];
                    if v < b.value {
                        *b = SampledMin { value: v, dir: d };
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

/// `n` nearly uniform unit vectors (the Fibonacci sphere).
fn fibonacci(n: usize) -> impl Iterator<Item = [f64; 3]> {
    (0..n).map(move |k| {
        let z = 1.0 - 2.0 * (k as f64 + 0.5) / n as f64;
        let r = (1.0 - z * z).sqrt();
        let phi = k as f64 * std::f64::consts::PI * (3.0 - 5f64.sqrt());
        [r * phi.cos(), r * phi.sin(), z]
    })
}
