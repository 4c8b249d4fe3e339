//! The weighted least-squares estimate of the 27 coefficients, with its
//! conditioning, residuals and standard errors.
//!
//! Per channel `c` and sample `i` (normal `n_i`, radiance `b_i`, solid-angle
//! weight `w_i`, robust weight `u_i`, 1 without `--robust`): the design row is
//! `x_i = rho_c / pi * (A_l Y_lm(n_i))_lm` and the estimate minimises
//! `sum_i w_i u_i (b_i - x_i . L)^2` (+ the Tikhonov term). The rows
//! `sqrt(w_i u_i) [x_i | b_i]` are folded into a QR factor ([`linalg`]); the
//! solution is `R L = Q^T b`.
//!
//! Standard errors: the pixels' noise is modelled as independent with one
//! variance `sigma^2` per channel (the weights are solid angles, not inverse
//! variances), so the covariance of the estimate is the sandwich
//! `sigma^2 P (sum (w_i u_i)^2 x_i x_i^T) P` with `P = (X^T W X)^-1 =
//! R^-1 R^-T` (including the Tikhonov rows when regularised), and
//! `sigma^2 = sum u_i r_i^2 / (sum u_i - 9)`.

use super::linalg::{self, StreamingQr};
use super::robust;
use super::{FitError, FitOptions, Sample};
use crate::basis::{self, N_COEFFS};
use crate::coeffs::ShCoeffs;
use crate::irradiance::a_hat;
use std::f64::consts::PI;

/// How well the normals determine the coefficients: the singular values of
/// the design `W^1/2 [A_l Y_lm(n_i)]` (albedo 1/pi left out), descending,
/// and their right singular vectors as combinations of `L00 .. L22`. Over
/// the whole sphere of normals the singular values would be exactly
/// `A_l` (pi, 2pi/3 x3, pi/4 x5), because the `Y_lm` are orthonormal.
#[derive(Clone, Debug, PartialEq)]
pub struct Conditioning {
    /// Singular values of the weighted design, largest first (radiance per
    /// unit `L_lm`, so `pi` for `L00` over the full sphere).
    pub singular_values: [f64; N_COEFFS],
    /// `singular_vectors[k]` is the unit combination of `L00 .. L22` that
    /// belongs to `singular_values[k]`.
    pub singular_vectors: [[f64; N_COEFFS]; N_COEFFS],
    /// Largest over smallest singular value.
    pub condition: f64,
    /// Sum of the sample weights: the solid angle of normals seen (2 pi for
    /// a full hemisphere).
    pub solid_angle: f64,
}

/// Residual statistics per channel (radiance units).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Residuals {
    /// Root mean square of `b_i - x_i . L` over the used pixels.
    pub rms: [f64; 3],
    /// `rms` over the mean radiance.
    pub relative_rms: [f64; 3],
    /// Largest `|b_i - x_i . L|` over the used pixels.
    pub max_abs: [f64; 3],
    /// The noise estimate behind the standard errors.
    pub sigma: [f64; 3],
    /// Pixels the robust fit gave a weight below 1 (0 without it).
    pub downweighted: [usize; 3],
    /// IRLS iterations (1 without the robust fit).
    pub iterations: [usize; 3],
}

/// A fitted set of coefficients.
#[derive(Clone, Debug, PartialEq)]
pub struct Fit {
    /// Raw `L_lm` (radiance x sr), in the frame of the normals.
    pub coeffs: ShCoeffs,
    /// One standard error per coefficient (same units).
    pub std_errors: ShCoeffs,
    /// How well the fitted model reproduces the pixels.
    pub residuals: Residuals,
    /// How well the normals determine the coefficients.
    pub conditioning: Conditioning,
    /// Pixels used.
    pub used: usize,
    /// The robust weights per sample and channel (all 1 without `robust`).
    pub robust_weights: Vec<[f64; 3]>,
}

/// Design row of a normal, without the albedo: `A_l Y_lm(n)`.
fn design(n: [f64; 3]) -> [f64; N_COEFFS] {
    let y = basis::eval(n);
    std::array::from_fn(|j| a_hat(j) * y[j])
}

fn dot9(a: &[f64; N_COEFFS], b: &[f64; N_COEFFS]) -> f64 {
    a.iter().zip(b).map(|(p, q)| p * q).sum()
}

/// Folds `row(i)` for every sample into one QR factor, in fixed-size chunks
/// merged in order (the same result on any number of threads).
fn fold<const N: usize>(
    samples: &[Sample],
    row: impl Fn(usize, &Sample) -> [f64; N] + Sync,
) -> StreamingQr<N> {
    const CHUNK: usize = 4096;
    let one = |k: usize, chunk: &[Sample]| {
        let mut qr = StreamingQr::<N>::default();
        for (j, s) in chunk.iter().enumerate() {
            qr.add_row(row(k * CHUNK + j, s));
        }
        qr
    };
    #[cfg(feature = "parallel")]
    let parts: Vec<StreamingQr<N>> = {
        use rayon::prelude::*;
        samples
            .par_chunks(CHUNK)
            .enumerate()
            .map(|(k, c)| one(k, c))
            .collect()
    };
    #[cfg(not(feature = "parallel"))]
    let parts: Vec<StreamingQr<N>> = samples
        .chunks(CHUNK)
        .enumerate()
        .map(|(k, c)| one(k, c))
        .collect();
    let mut total = StreamingQr::<N>::default();
    for p in &parts {
        total.merge(p);
    }
    total
}

/// The singular values and vectors of the unweighted-by-albedo design.
fn conditioning(samples: &[Sample]) -> Conditioning {
    let qr = fold::<N_COEFFS>(samples, |_, s| {
        let x = design(s.normal);
        let sw = s.weight.sqrt();
        x.map(|v| v * sw)
    });
    let (sv, vecs) = linalg::svd_jacobi(&qr.r);
    Conditioning {
        singular_values: sv,
        singular_vectors: vecs,
        condition: sv[0] / sv[N_COEFFS - 1],
        solid_angle: samples.iter().map(|s| s.weight).sum(),
    }
}

/// One channel's weighted solve: the coefficients and the triangular
/// factor of the (regularised) weighted design.
struct ChannelSolve {
    l: [f64; N_COEFFS],
    r: [[f64; N_COEFFS]; N_COEFFS],
}

fn solve_channel(
    samples: &[Sample],
    ch: usize,
    scale: f64,
    u: &[[f64; 3]],
    opts: &FitOptions,
) -> Option<ChannelSolve> {
    let mut qr = fold::<10>(samples, |i, s| {
        let sw = (s.weight * u[i][ch]).sqrt();
        let x = design(s.normal);
        std::array::from_fn(|j| {
            if j < N_COEFFS {
                sw * scale * x[j]
            } else {
                sw * s.radiance[ch]
            }
        })
    });
    if let Some(t) = opts.tikhonov {
        // trace(X^T W X) = the squared Frobenius norm of R.
        let trace: f64 = (0..N_COEFFS)
            .map(|i| (i..N_COEFFS).map(|j| qr.r[i][j] * qr.r[i][j]).sum::<f64>())
            .sum();
        let root = (t.lambda * trace / N_COEFFS as f64).sqrt();
        for j in 0..N_COEFFS {
            let mut row = [0.0; 10];
            row[j] = root;
            row[9] = root * t.prior.c[j][ch];
            qr.add_row(row);
        }
    }
    let r: [[f64; N_COEFFS]; N_COEFFS] =
        std::array::from_fn(|i| std::array::from_fn(|j| qr.r[i][j]));
    let y: [f64; N_COEFFS] = std::array::from_fn(|i| qr.r[i][9]);
    let l = linalg::back_substitute(&r, &y)?;
    Some(ChannelSolve { l, r })
}

/// Residuals `b_i - x_i . L` of one channel.
fn residuals_of(samples: &[Sample], ch: usize, scale: f64, l: &[f64; N_COEFFS]) -> Vec<f64> {
    samples
        .iter()
        .map(|s| s.radiance[ch] - scale * dot9(&design(s.normal), l))
        .collect()
}

/// Fits the nine coefficients per channel to `samples` (see the module
/// documentation for the model and [`FitOptions`] for the choices).
///
/// # Errors
/// [`FitError::BadParameter`] when `opts` is out of range (see
/// [`FitOptions::validate`]) or a sample has a non-positive or non-finite
/// weight or a non-finite radiance; [`FitError::TooFewPixels`] for fewer
/// than nine samples; [`FitError::IllConditioned`] when the condition
/// number exceeds [`FitOptions::max_condition`] without Tikhonov
/// regularisation, or the system is singular.
pub fn fit(samples: &[Sample], opts: &FitOptions) -> Result<Fit, FitError> {
    opts.validate()?;
    if samples.len() < N_COEFFS {
        return Err(FitError::TooFewPixels {
            used: samples.len(),
            needed: N_COEFFS,
        });
    }
    if let Some(s) = samples.iter().find(|s| {
        !(s.weight.is_finite() && s.weight > 0.0) || s.radiance.iter().any(|v| !v.is_finite())
    }) {
        return Err(FitError::BadParameter {
            name: "samples",
            reason: format!(
                "pixel {} has weight {} and radiance {:?}: weights must be > 0 and values finite",
                s.pixel, s.weight, s.radiance
            ),
        });
    }
    let cond = conditioning(samples);
    let within = cond.condition <= opts.max_condition; // false for NaN too
    if opts.tikhonov.is_none() && !within {
        return Err(FitError::IllConditioned {
            condition: cond.condition,
            limit: opts.max_condition,
        });
    }
    let albedo = opts.albedo.values();
    let mut u = vec![[1.0; 3]; samples.len()];
    let mut coeffs = ShCoeffs::zero();
    let mut std_errors = ShCoeffs::zero();
    let mut res = Residuals::default();
    for ch in 0..3 {
        let scale = albedo[ch] / PI;
        let (solve, r, iters, down) = channel(samples, ch, scale, &mut u, opts)?;
        let se = std_errors_of(samples, ch, scale, &u, &solve.r, &r);
        let n = samples.len() as f64;
        let mean = samples.iter().map(|s| s.radiance[ch]).sum::<f64>() / n;
        let rms = (r.iter().map(|v| v * v).sum::<f64>() / n).sqrt();
        res.rms[ch] = rms;
        res.relative_rms[ch] = rms / mean.abs();
        res.max_abs[ch] = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        res.sigma[ch] = se.1;
        res.downweighted[ch] = down;
        res.iterations[ch] = iters;
        for j in 0..N_COEFFS {
            coeffs.c[j][ch] = solve.l[j];
            std_errors.c[j][ch] = se.0[j];
        }
    }
    Ok(Fit {
        coeffs,
        std_errors,
        residuals: res,
        conditioning: cond,
        used: samples.len(),
        robust_weights: u,
    })
}

/// One channel: the plain solve, then (robust) Huber IRLS until the
/// coefficients change by less than 1e-12 of their size, at most 100
/// iterations. Returns the solve, its residuals, the iteration count and
/// how many pixels ended with a weight below 1.
fn channel(
    samples: &[Sample],
    ch: usize,
    scale: f64,
    u: &mut [[f64; 3]],
    opts: &FitOptions,
) -> Result<(ChannelSolve, Vec<f64>, usize, usize), FitError> {
    let singular = || FitError::IllConditioned {
        condition: f64::INFINITY,
        limit: opts.max_condition,
    };
    let mut solve = solve_channel(samples, ch, scale, u, opts).ok_or_else(singular)?;
    let mut r = residuals_of(samples, ch, scale, &solve.l);
    let Some(rb) = opts.robust else {
        return Ok((solve, r, 1, 0));
    };
    let mut w = vec![1.0; samples.len()];
    let (mut iters, mut down) = (1, 0);
    while iters < 100 {
        let s = robust::mad_scale(&r);
        if s == 0.0 {
            break;
        }
        down = robust::huber_weights(&r, rb.k * s, &mut w);
        for (ui, wi) in u.iter_mut().zip(&w) {
            ui[ch] = *wi;
        }
        let next = solve_channel(samples, ch, scale, u, opts).ok_or_else(singular)?;
        iters += 1;
        let size = solve.l.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let change = (0..N_COEFFS).fold(0.0f64, |m, j| m.max((next.l[j] - solve.l[j]).abs()));
        solve = next;
        r = residuals_of(samples, ch, scale, &solve.l);
        if change <= 1e-12 * size {
            break;
        }
    }
    Ok((solve, r, iters, down))
}

/// The standard errors of one channel's coefficients (sandwich covariance,
/// module documentation) and the noise estimate sigma.
fn std_errors_of(
    samples: &[Sample],
    ch: usize,
    scale: f64,
    u: &[[f64; 3]],
    r_factor: &[[f64; N_COEFFS]; N_COEFFS],
    resid: &[f64],
) -> ([f64; N_COEFFS], f64) {
    let Some(rinv) = linalg::invert_upper(r_factor) else {
        return ([f64::NAN; N_COEFFS], f64::NAN);
    };
    let p = linalg::mul(&rinv, &linalg::transpose(&rinv));
    let mut m = [[0.0; N_COEFFS]; N_COEFFS];
    let (mut su, mut sr) = (0.0, 0.0);
    for (i, s) in samples.iter().enumerate() {
        let wu = s.weight * u[i][ch];
        let x = design(s.normal).map(|v| v * scale * wu);
        for a in 0..N_COEFFS {
            for b in a..N_COEFFS {
                m[a][b] += x[a] * x[b];
            }
        }
        su += u[i][ch];
        sr += u[i][ch] * resid[i] * resid[i];
    }
    for a in 0..N_COEFFS {
        for b in 0..a {
            m[a][b] = m[b][a];
        }
    }
    let dof = su - N_COEFFS as f64;
    let sigma2 = if dof > 0.0 { sr / dof } else { f64::NAN };
    let cov = linalg::mul(&linalg::mul(&p, &m), &p);
    (
        std::array::from_fn(|j| (sigma2 * cov[j][j]).max(0.0).sqrt()),
        sigma2.sqrt(),
    )
}
