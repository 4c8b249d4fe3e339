//! Any number of bands, beyond the projection: maps of E and of the
//! radiance reconstruction in every layout (`sh9::sh::map`), the minimum of
//! E and the automatic window (`sh9::sh::window`).
//!
//! The expected values come from the addition theorem, independently of
//! the basis code: a unit point light at `s` has `L_lm = Y_lm(s)`, so its
//! N-band reconstruction is `sum_{l<N} (2l+1)/(4 pi) P_l(s.d)` and its
//! irradiance `sum_{l<N} A_l (2l+1)/(4 pi) P_l(s.n)`, with `P_l` by the
//! three-term recurrence below and `A_l` from their closed forms.

mod common;
use common::*;
use sh9::irrmap::{irradiance_image, Quantity};
use sh9::layout::{Layout, LayoutKind};
use sh9::sh::{self, basis::Basis, ShN};
use sh9::window::Window;
use std::f64::consts::PI;

/// `P_l(u)`, Legendre polynomials by `(k+1) P_{k+1} = (2k+1) u P_k - k P_{k-1}`.
fn legendre(l: usize, u: f64) -> f64 {
    let (mut p0, mut p1) = (1.0, u);
    if l == 0 {
        return 1.0;
    }
    for k in 1..l {
        let p2 = ((2 * k + 1) as f64 * u * p1 - k as f64 * p0) / (k + 1) as f64;
        p0 = p1;
        p1 = p2;
    }
    p1
}

/// `A_l` for l <= 8 from their closed forms (RH2001 eq. 9 and its
/// continuation for even l, `2 pi (-1)^(l/2+1) ((l-1)!!/l!!) / ((l-1)(l+2))`,
/// written out by hand): pi, 2pi/3, pi/4, 0, -pi/24, 0, pi/64, 0, and for
/// l = 8 `-2 pi (35/128) / 70 = -pi/128`.
fn a_closed(l: usize) -> f64 {
    [
        PI,
        2.0 * PI / 3.0,
        PI / 4.0,
        0.0,
        -PI / 24.0,
        0.0,
        PI / 64.0,
        0.0,
        -2.0 * PI * (35.0 / 128.0) / 70.0,
    ][l]
}

fn point_light(s: [f64; 3], bands: usize) -> ShN {
    let mut y = vec![0.0; bands * bands];
    Basis::new(bands).eval(s, &mut y);
    ShN::from_rows(y.iter().map(|v| [*v, 0.5 * v, 2.0 * v]).collect()).unwrap()
}

/// Zonal sum `sum_{l<bands} f(l) (2l+1)/(4 pi) P_l(u)`.
fn zonal(bands: usize, u: f64, f: impl Fn(usize) -> f64) -> f64 {
    (0..bands)
        .map(|l| f(l) * (2 * l + 1) as f64 / (4.0 * PI) * legendre(l, u))
        .sum()
}

/// Three bands: every layout and quantity is the nine-coefficient map bit
/// for bit (the default output of `sh9 irradiance` must not change).
#[test]
fn three_band_maps_are_the_nine_coefficient_maps_bit_for_bit() {
    let c = point_light(normalize([0.3, 0.8, -0.5]), 3);
    for kind in LayoutKind::ALL {
        let l = layout(kind, 12);
        for q in Quantity::ALL {
            assert_eq!(
                sh::map::image(&c, &l, q),
                irradiance_image(&c.nine(), &l, q),
                "{} {q:?}",
                kind.name()
            );
        }
    }
}

/// Six bands in every layout against the addition theorem: the f64 values
/// to 1e-12 (rounding of 36-term sums of O(1) values), the f32 image to
/// 1e-6 of the peak (f32 rounding of the texel values).
#[test]
fn n_band_maps_match_the_addition_theorem() {
    let s = normalize([0.3, 0.8, -0.5]);
    let bands = 6;
    let c = point_light(s, bands);
    for kind in LayoutKind::ALL {
        let l = layout(kind, 10);
        for q in Quantity::ALL {
            let f = |ll: usize| match q {
                Quantity::Irradiance => a_closed(ll),
                Quantity::Radiance => a_closed(ll) / PI,
                Quantity::Reconstruction => 1.0,
            };
            let vals = sh::map::values(&c, &l, q);
            let img = sh::map::image(&c, &l, q);
            let peak = zonal(bands, 1.0, f).abs();
            // The directions the layout itself gives its texels (the disc
            // layouts keep them in f32 tables, renormalised by the map);
            // texels without one stay 0.
            let mut dirs = vec![None; l.width() * l.height()];
            for y in 0..l.height() {
                l.for_each_in_row(y, &mut |x, d, _| {
                    dirs[y * l.width() + x] = Some(normalize(d))
                });
            }
            for (i, d) in dirs.iter().enumerate() {
                let Some(d) = *d else {
                    assert_eq!(vals[i], [0.0; 3]);
                    assert_eq!(&img[3 * i..3 * i + 3], &[0.0f32; 3]);
                    continue;
                };
                let want = zonal(bands, dot(s, d), f);
                for (ch, k) in [1.0, 0.5, 2.0].iter().enumerate() {
                    assert!(
                        (vals[i][ch] - k * want).abs() < 1e-12,
                        "{} {q:?}: {} vs {}",
                        kind.name(),
                        vals[i][ch],
                        k * want
                    );
                    assert!((img[3 * i + ch] as f64 - k * want).abs() < 1e-6 * k * peak);
                }
            }
        }
    }
}

/// Up to four bands the minimum of E is the exact l <= 2 solution (band 3
/// has A_3 = 0): equal to the solver on the first nine, whatever band 3
/// holds, and flagged exact.
#[test]
fn min_of_e_is_exact_up_to_four_bands() {
    let mut c = point_light(normalize([0.6, 0.0, 0.8]), 4);
    for row in &mut c.c[9..] {
        *row = [5.0, -3.0, 1.0];
    }
    let m = sh::window::min_irradiance(&c);
    assert!(m.exact);
    assert_eq!(m.channels, sh9::ringing::min_irradiance(&c.nine()));
    for bands in [1, 2] {
        let low = c.with_bands(bands).unwrap();
        let m = sh::window::min_irradiance(&low);
        assert!(m.exact);
        assert_eq!(m.channels, sh9::ringing::min_irradiance(&low.nine()));
    }
}

/// From five bands on the minimum is sampled and refined: for a point
/// light (a zonal E) it must reach the minimum of the zonal sum over the
/// angle, found independently by a fine 1-D scan then golden-section
/// search, to 1e-9 of the peak (the local search stops at 1e-9 steps and
/// the minimum is flat there), at the right angle (1e-4 rad).
#[test]
fn sampled_min_of_e_reaches_the_zonal_minimum() {
    let s = normalize([0.0, 0.6, 0.8]);
    for bands in [5, 7, 9] {
        let c = point_light(s, bands);
        let e = |t: f64| zonal(bands, t.cos(), a_closed);
        let k = (0..=20_000)
            .min_by(|a, b| e(*a as f64 * PI / 2e4).total_cmp(&e(*b as f64 * PI / 2e4)))
            .unwrap();
        let (mut lo, mut hi) = (
            (k as f64 - 1.0).max(0.0) * PI / 2e4,
            (k as f64 + 1.0).min(2e4) * PI / 2e4,
        );
        let g = (5f64.sqrt() - 1.0) / 2.0;
        for _ in 0..80 {
            let (a, b) = (hi - g * (hi - lo), lo + g * (hi - lo));
            if e(a) < e(b) {
                hi = b;
            } else {
                lo = a;
            }
        }
        let (t_min, e_min) = (0.5 * (lo + hi), e(0.5 * (lo + hi)));
        assert!(e_min < 0.0, "a point light rings at N = {bands}");
        let m = sh::window::min_irradiance(&c);
        assert!(!m.exact);
        let peak = e(0.0);
        for (ch, k) in [1.0, 0.5, 2.0].iter().enumerate() {
            let got = m.channels[ch];
            assert!(
                (got.value - k * e_min).abs() < 1e-9 * k * peak,
                "N = {bands} ch {ch}: {} vs {}",
                got.value,
                k * e_min
            );
            // The zonal minimum is a circle at angle t_min from s.
            assert!((dot(got.dir, s).acos() - t_min).abs() < 1e-4);
        }
    }
}

/// The automatic window of N bands ends with min E >= 0 and is the
/// mildest (1% milder rings again), for every family; three bands are the
/// nine-coefficient search bit for bit; the choice across families is the
/// one that changes E least.
#[test]
fn auto_window_of_any_order() {
    let s = normalize([0.6, 0.0, 0.8]);
    for bands in [4, 5, 9] {
        let c = point_light(s, bands);
        for f in Window::ALL {
            let a = sh::window::auto(&c, f).unwrap();
            let cut = a.cutoff.expect("a point light rings");
            assert_eq!(a.exact_min, bands <= 4);
            assert!(sh::window::min_irradiance(&a.coeffs).worst() >= 0.0);
            let milder = sh::window::apply(&c, f, cut * 1.01);
            assert!(
                sh::window::min_irradiance(&milder).worst() < 0.0,
                "N = {bands} {f:?}: cutoff {cut} is not the mildest"
            );
            assert!(a.change.energy_rel < 0.0 && a.change.max_abs_diff > 0.0);
        }
        let (best, a) = sh::window::auto_best(&c, &Window::ALL).unwrap();
        for f in Window::ALL {
            let other = sh::window::auto(&c, f).unwrap();
            assert!(
                a.change.max_abs_diff <= other.change.max_abs_diff,
                "{best:?} vs {f:?}"
            );
        }
    }
    let c3 = point_light(s, 3);
    for f in Window::ALL {
        let a = sh::window::auto(&c3, f).unwrap();
        let nine = sh9::window::auto(&c3.nine(), f).unwrap();
        assert_eq!(a.cutoff, nine.cutoff);
        assert_eq!(a.coeffs.nine(), nine.coeffs);
        assert_eq!(a.change, nine.change);
    }
    let mut neg = ShN::zero(5).unwrap();
    neg.c[0] = [-1.0; 3];
    assert!(matches!(
        sh::window::auto(&neg, Window::Hann),
        Err(sh9::Error::NegativeMean)
    ));
}
