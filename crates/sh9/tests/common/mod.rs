//! Helpers shared by the core's integration tests.
#![allow(dead_code)]

use sh9::layout::{EnvLayout, Layout, LayoutKind};
use sh9::{ImageView, ShCoeffs};
use std::f64::consts::PI;

/// Fills an image of `layout` with `f(direction)` at texel centres (zero
/// where the layout has no direction).
pub fn render(layout: &EnvLayout, f: impl Fn([f64; 3]) -> [f64; 3]) -> Vec<f32> {
    let (w, h) = (layout.width(), layout.height());
    let mut data = vec![0.0f32; 3 * w * h];
    for y in 0..h {
        for x in 0..w {
            if let Some(d) = layout.texel_direction(x, y) {
                let v = f(d);
                for ch in 0..3 {
                    data[3 * (y * w + x) + ch] = v[ch] as f32;
                }
            }
        }
    }
    data
}

pub fn layout(kind: LayoutKind, size: usize) -> EnvLayout {
    EnvLayout::with_size(kind, size).unwrap()
}

/// Coefficients of `f` by a high-order product quadrature (Gauss-Legendre in
/// cos theta, uniform in phi), accurate to ~1e-12 for smooth `f`.
pub fn reference_coeffs(f: impl Fn([f64; 3]) -> [f64; 3]) -> ShCoeffs {
    let (nodes, weights) = gauss_legendre(64);
    let nphi = 128;
    let mut out = ShCoeffs::zero();
    for (t, w) in nodes.iter().zip(weights.iter()) {
        let s = (1.0 - t * t).sqrt();
        for k in 0..nphi {
            let phi = 2.0 * PI * (k as f64 + 0.5) / nphi as f64;
            let d = [s * phi.cos(), s * phi.sin(), *t];
            let v = f(d);
            let y = sh9::basis::eval(d);
            let dw = w * 2.0 * PI / nphi as f64;
            for i in 0..9 {
                for ch in 0..3 {
                    out.c[i][ch] += y[i] * v[ch] * dw;
                }
            }
        }
    }
    out
}

pub use sh9::quadrature::gauss_legendre;

/// Max over the 27 values of |a - b|, relative to the largest |b|.
pub fn rel_max(a: &ShCoeffs, b: &ShCoeffs) -> f64 {
    let fa = a.to_flat();
    let fb = b.to_flat();
    let scale = fb.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    fa.iter()
        .zip(fb.iter())
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

pub fn normalize(v: [f64; 3]) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    [v[0] / n, v[1] / n, v[2] / n]
}

pub fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The core's Fibonacci sphere (one definition for every test).
#[allow(unused_imports)]
pub use sh9::quadrature::fibonacci_sphere as fibonacci;

/// The proven worst-case difference between the f32-lane projection
/// (`sh9::projection::project_detailed` on latlong and cube maps) and the
/// all-f64 one (`project_f64`), per coefficient and channel, derived here
/// from the block size and the f32 and f64 unit roundoffs (the derivation:
/// `sh9::projection::lanes`'s module documentation):
///
/// - f32: every term is the exact pixel times at most three factors
///   rounded to f32, in at most three multiplications (6 roundings), and a
///   lane adds at most `n = TERMS_PER_LANE` terms (`n - 1` roundings), so a
///   block sum is within `g32(n + 5) sum |term|` (Higham, lemma 3.1 and
///   eq. 4.4; `g(k) = k u / (1 - k u)`, `u = 2^-24`);
/// - f64: each term passes through fewer than `W + H + 64` f64 roundings
///   on either path (the row's lanes and blocks, the closed forms, the row
///   blocks and their merge), so each path is within `g64(W + H + 64)` of
///   the exact sum of its terms, twice that between the two;
/// - every coefficient is a sum of terms whose weights are at most
///   `C_lm dOmega` in magnitude, `C = (k00, k1, k1, k1, k2m, k2m, 4 k20,
///   k2m, 2 k22)` (the latlong closed forms: `|3 pss scc - p1 s1| <=
///   4 p1 dphi`, `|pss (s1 - scc) - pcc s1| <= 2 p1 dphi`; a cube face's
///   moments: `|u_p|, |u_p u_q| <= 1`), so with `F = sum |L| dOmega` the
///   bound is `(g32(n + 5) + 2 g64(W + H + 64)) C_lm F`;
/// - underflow: an f32 product below 2^-126 is off by at most 2^-150
///   absolute (additions of such values are exact), at most three per
///   term, and the f64 factors a block sum is multiplied by afterwards are
///   at most 2 (a row's polar integrals, a face's `t'`, 0 and ±1), which
///   adds `6 * 2^-150 C_lm` per texel (`N` texels).
pub fn lanes_bound(l: &EnvLayout, data: &[f32]) -> [[f64; 3]; 9] {
    use sh9::projection::lanes::{TERMS_PER_LANE, TERM_ROUNDINGS};
    let g = |k: f64, u: f64| k * u / (1.0 - k * u);
    let k32 = (TERMS_PER_LANE + TERM_ROUNDINGS - 1) as f64;
    let k64 = (l.width() + l.height() + 64) as f64;
    let gamma = g(k32, 0.5 * f32::EPSILON as f64) + 2.0 * g(k64, 0.5 * f64::EPSILON);
    let c = bound_factors();
    let mut flux = [0.0f64; 3];
    for y in 0..l.height() {
        for x in 0..l.width() {
            let w = l.texel_solid_angle(x, y);
            for ch in 0..3 {
                flux[ch] += (data[3 * (y * l.width() + x) + ch] as f64).abs() * w;
            }
        }
    }
    let tiny = 6.0 * 2f64.powi(-150) * (l.width() * l.height()) as f64;
    std::array::from_fn(|i| std::array::from_fn(|ch| c[i] * (gamma * flux[ch] + tiny)))
}

/// `C_lm` of [`lanes_bound`], from the basis constants.
pub fn bound_factors() -> [f64; 9] {
    use sh9::basis::{k00, k1, k20, k22, k2_mixed};
    let (a, b, m) = (k00(), k1(), k2_mixed());
    [a, b, b, b, m, m, 4.0 * k20(), m, 2.0 * k22()]
}

/// Runs `f` on a pool of `n` threads.
pub fn on_threads<R: Send>(n: usize, f: impl FnOnce() -> R + Send) -> R {
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .unwrap()
        .install(f)
}

/// The plain brute-force sum `sum_t L_t max(0, n . l_t) dOmega_t` per
/// normal, in `f64` from the layout's texel directions and solid angles
/// (not from `sh9::reference`), and `Phi = sum |L| dOmega` per channel.
pub fn plain_brute(
    img: &ImageView,
    l: &EnvLayout,
    normals: &[[f64; 3]],
) -> (Vec<[f64; 3]>, [f64; 3]) {
    let mut e = vec![[0.0; 3]; normals.len()];
    let mut phi = [0.0; 3];
    for y in 0..l.height() {
        for x in 0..l.width() {
            let (Some(d), w) = (l.texel_direction(x, y), l.texel_solid_angle(x, y)) else {
                continue;
            };
            let p = img.pixel(x, y).map(|v| v as f64);
            for ch in 0..3 {
                phi[ch] += p[ch].abs() * w;
            }
            for (n, s) in normals.iter().zip(e.iter_mut()) {
                let c = dot(*n, d).max(0.0) * w;
                for ch in 0..3 {
                    s[ch] += c * p[ch];
                }
            }
        }
    }
    (e, phi)
}
