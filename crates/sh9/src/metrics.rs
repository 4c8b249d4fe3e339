//! How far a nine-coefficient irradiance map is from the exact one.
//!
//! Definitions (per colour channel, and for luminance
//! `Y = 0.2126 R + 0.7152 G + 0.0722 B`, Rec. 709 / sRGB primaries), over the
//! texels of the output map that hold a direction, each weighted by its
//! solid angle `w` (so "mean" is a mean over the sphere of normals, not over
//! texels, and does not favour the poles of a latlong map):
//!
//! - `Phi = integral of L over the sphere = 2 sqrt(pi) L00` ("total
//!   intensity"; `Y00 = 1 / (2 sqrt(pi))`, so `L00 = Phi / (2 sqrt(pi))`);
//! - `max  = max |E_sh - E| / Phi`;
//! - `mean = (sum w |E_sh - E|) / (sum w) / Phi`;
//! - `rms  = sqrt((sum w (E_sh - E)^2) / (sum w)) / Phi`;
//! - `rel_max`, `rel_mean`: `|E_sh - E| / E`, max and weighted mean over the
//!   texels where `E > REL_THRESHOLD * max E` (1%: dimmer normals would make
//!   the ratio meaningless);
//! - `negative_fraction`: the fraction of the sphere (by solid angle) where
//!   `E_sh < 0`, and `negative_texels` its texel count.
//!
//! Why Phi: RH2001's bound (9% worst case, 3% average) is the error of the
//! order-2 clamped cosine for a point source, relative to that source's
//! intensity `I`. For a point source `I = Phi` and also `I = max E`, so the
//! figures are the same under either reading; for real lighting Phi is the
//! one that makes the bound a bound (`|E_sh - E| <= 0.094 Phi` for any
//! non-negative lighting, by linearity over point sources), so it is the
//! normalisation used here. Derivation of 9.4% / 3.1%: tests/reference.rs.

use crate::coeffs::ShCoeffs;
use crate::error::Error;
use crate::layout::{EnvLayout, Layout};

/// Rec. 709 luminance weights.
pub const REC709: [f64; 3] = [0.2126, 0.7152, 0.0722];

/// `E > REL_THRESHOLD * max E` selects the texels of the relative error.
pub const REL_THRESHOLD: f64 = 0.01;

/// Names of the four statistics rows.
pub const CHANNELS: [&str; 4] = ["r", "g", "b", "luminance"];

/// Rec. 709 luminance `Y` of a linear RGB value (same unit as `v`).
pub fn luminance(v: [f64; 3]) -> f64 {
    REC709[0] * v[0] + REC709[1] * v[1] + REC709[2] * v[2]
}

/// `[R, G, B, Y]` of an RGB value.
fn with_luminance(v: [f64; 3]) -> [f64; 4] {
    [v[0], v[1], v[2], luminance(v)]
}

/// `Phi = integral of L dOmega = 2 sqrt(pi) L00` per channel, and for
/// luminance: `[R, G, B, Y]`.
pub fn total_intensity(c: &ShCoeffs) -> [f64; 4] {
    let k = 2.0 * std::f64::consts::PI.sqrt();
    with_luminance(c.c[0].map(|v| k * v))
}

/// The statistics of one channel (fractions, not percent).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ErrorStats {
    /// `max |E_sh - E| / Phi`.
    pub max: f64,
    /// The normal where `max` is reached (unit, in the map's frame).
    pub max_dir: [f64; 3],
    /// Solid-angle weighted mean of `|E_sh - E|`, over `Phi`.
    pub mean: f64,
    /// Solid-angle weighted root mean square of `E_sh - E`, over `Phi`.
    pub rms: f64,
    /// Largest `|E_sh - E| / E` where `E > REL_THRESHOLD * max E`.
    pub rel_max: f64,
    /// Weighted mean of `|E_sh - E| / E` over the same normals (0 if none).
    pub rel_mean: f64,
    /// Fraction of the sphere of normals, by solid angle, where `E_sh < 0`.
    pub negative_fraction: f64,
    /// Number of texels (or samples) where `E_sh < 0`.
    pub negative_texels: usize,
}

/// Statistics for R, G, B and luminance (index as [`CHANNELS`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ErrorReport {
    /// The statistics of R, G, B and luminance.
    pub stats: [ErrorStats; 4],
    /// Phi per row, see the module docs.
    pub total_intensity: [f64; 4],
    /// The largest exact E per row.
    pub exact_max: [f64; 4],
    /// Texels (or samples) compared.
    pub texels: usize,
    /// Their solid-angle sum in sr (4 pi for a whole map).
    pub solid_angle: f64,
}

impl ErrorReport {
    /// The luminance row, `stats[3]`.
    pub fn luminance(&self) -> &ErrorStats {
        &self.stats[3]
    }
}

/// Compares two maps of the layout `layout` (row-major values, as
/// [`crate::irrmap::irradiance_values`] and
/// [`crate::reference::reference_map`] produce them); `phi` from
/// [`total_intensity`].
///
/// # Errors
/// [`Error::MapLength`] unless both maps hold one value per texel of
/// `layout`.
pub fn compare_maps(
    approx: &[[f64; 3]],
    exact: &[[f64; 3]],
    layout: &EnvLayout,
    phi: [f64; 4],
) -> Result<ErrorReport, Error> {
    let n = layout.width() * layout.height();
    if approx.len() != n || exact.len() != n {
        return Err(Error::MapLength {
            approx: approx.len(),
            exact: exact.len(),
            width: layout.width(),
            height: layout.height(),
        });
    }
    let w = layout.width();
    let mut samples = Vec::with_capacity(n);
    for y in 0..layout.height() {
        layout.for_each_in_row(y, &mut |x, d, dw| samples.push((y * w + x, d, dw)));
    }
    Ok(compare_samples(
        samples
            .into_iter()
            .map(|(i, d, dw)| (d, dw, approx[i], exact[i])),
        phi,
    ))
}

/// Compares values at arbitrary normals: items `(normal, weight, E_sh,
/// E_exact)`; `weight` is the solid angle a normal stands for.
pub fn compare_samples(
    items: impl IntoIterator<Item = ([f64; 3], f64, [f64; 3], [f64; 3])>,
    phi: [f64; 4],
) -> ErrorReport {
    let items: Vec<_> = items
        .into_iter()
        .map(|(d, w, a, e)| (d, w, with_luminance(a), with_luminance(e)))
        .collect();
    let mut exact_max = [f64::NEG_INFINITY; 4];
    for (_, _, _, e) in &items {
        for k in 0..4 {
            exact_max[k] = exact_max[k].max(e[k]);
        }
    }
    let mut st = [ErrorStats::default(); 4];
    let mut sum_w = 0.0;
    let mut abs_sum = [0.0f64; 4];
    let mut sq_sum = [0.0f64; 4];
    let mut rel_sum = [0.0f64; 4];
    let mut rel_w = [0.0f64; 4];
    let mut neg_w = [0.0f64; 4];
    for (d, w, a, e) in &items {
        sum_w += w;
        for k in 0..4 {
            let diff = a[k] - e[k];
            let ad = diff.abs();
            if ad > st[k].max {
                st[k].max = ad;
                st[k].max_dir = *d;
            }
            abs_sum[k] += w * ad;
            sq_sum[k] += w * diff * diff;
            if e[k] > REL_THRESHOLD * exact_max[k] && e[k] > 0.0 {
                let r = ad / e[k];
                st[k].rel_max = st[k].rel_max.max(r);
                rel_sum[k] += w * r;
                rel_w[k] += w;
            }
            if a[k] < 0.0 {
                neg_w[k] += w;
                st[k].negative_texels += 1;
            }
        }
    }
    for k in 0..4 {
        let p = phi[k];
        st[k].max /= p;
        st[k].mean = abs_sum[k] / sum_w / p;
        st[k].rms = (sq_sum[k] / sum_w).sqrt() / p;
        st[k].rel_mean = if rel_w[k] > 0.0 {
            rel_sum[k] / rel_w[k]
        } else {
            0.0
        };
        st[k].negative_fraction = neg_w[k] / sum_w;
    }
    ErrorReport {
        stats: st,
        total_intensity: phi,
        exact_max,
        texels: items.len(),
        solid_angle: sum_w,
    }
}
