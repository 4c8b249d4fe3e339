//! Helpers shared by the core's integration tests.
#![allow(dead_code)]

use sh9::layout::{EnvLayout, Layout, LayoutKind};
use sh9::ShCoeffs;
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
