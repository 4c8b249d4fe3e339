//! Any number of bands (crate::sh): orthonormality, agreement with the
//! nine-coefficient closed forms, exact latlong texel integrals, rotation of
//! any order, Funk-Hecke irradiance.

mod common;
use common::*;
use sh9::layout::{EnvLayout, Layout, LayoutKind};
use sh9::projection::{project_detailed, project_f64};
use sh9::sh::{self, basis::Basis, rotate, ShN};
use sh9::ImageView;
use std::f64::consts::PI;

/// A product rule on the sphere exact for polynomials of degree <= 2 nz - 1
/// in z and trigonometric degree < nphi in phi: `(direction, weight)`.
fn product_rule(nz: usize, nphi: usize) -> Vec<([f64; 3], f64)> {
    let (nodes, weights) = gauss_legendre(nz);
    let mut out = Vec::new();
    for (t, w) in nodes.iter().zip(weights.iter()) {
        let s = (1.0 - t * t).sqrt();
        for k in 0..nphi {
            let phi = 2.0 * PI * (k as f64 + 0.5) / nphi as f64;
            out.push((
                [s * phi.cos(), s * phi.sin(), *t],
                w * 2.0 * PI / nphi as f64,
            ));
        }
    }
    out
}

/// Orthonormality up to l = 16 (289 functions): products have degree <= 32,
/// integrated exactly by 17 Gauss nodes in z and 66 uniform phi nodes, so
/// the Gram matrix is the identity to rounding (1e-12: sums of ~1,100
/// terms of size <= ~10).
#[test]
fn orthonormal_to_degree_16() {
    let bands = 17;
    let n = bands * bands;
    let basis = Basis::new(bands);
    let mut gram = vec![0.0f64; n * n];
    let mut y = vec![0.0; n];
    for (d, w) in product_rule(17, 66) {
        basis.eval(d, &mut y);
        for i in 0..n {
            let wi = w * y[i];
            for j in i..n {
                gram[i * n + j] += wi * y[j];
            }
        }
    }
    for i in 0..n {
        for j in i..n {
            let want = if i == j { 1.0 } else { 0.0 };
            let g = gram[i * n + j];
            assert!(
                (g - want).abs() < 1e-12,
                "<{}, {}> = {g}",
                sh::name(i),
                sh::name(j)
            );
        }
    }
}

fn test_image(l: &EnvLayout) -> Vec<f32> {
    // Smooth but not band-limited, different per channel, with a bright lobe.
    render(l, |d| {
        let lobe = (8.0 * (dot(d, normalize([0.3, 0.8, -0.5])) - 1.0)).exp();
        [
            0.5 + 0.3 * d[0] + 4.0 * lobe,
            0.7 + 0.2 * d[1] * d[2] + 2.0 * lobe,
            0.4 + 0.5 * (3.0 * d[2]).sin() + lobe,
        ]
    })
}

/// The first nine of any N are the nine-coefficient projection, bit for
/// bit, for every layout.
#[test]
fn first_nine_are_bit_identical() {
    for kind in LayoutKind::ALL {
        let l = layout(kind, 24);
        let data = test_image(&l);
        let img = ImageView::new(l.width(), l.height(), &data).unwrap();
        let nine = project_detailed(&img, &l).unwrap().coeffs;
        for bands in [1, 2, 3, 5, 9] {
            let c = sh::project(&img, &l, bands).unwrap();
            assert_eq!(c.c.len(), bands * bands);
            for i in 0..(bands * bands).min(9) {
                assert_eq!(
                    c.c[i],
                    nine.c[i],
                    "{} N={bands} {}",
                    kind.name(),
                    sh::name(i)
                );
            }
        }
    }
}

/// The general machinery (recurrence basis, latlong integrals by recurrence
/// and a frame rotation) equals the closed forms for l <= 2: 1e-12 of the
/// largest coefficient (the same sums over ~1,000 texels in another order
/// and form, each rounding ~1e-16 relative; measured 2.0e-15 at most, on
/// the latlong, where the texel integrals differ most in form). The closed
/// forms in f64 (`project_f64`): the f32-lane kernels that `sh9 coeffs`
/// runs are checked against them to their own bound in `lanes_bound.rs`.
#[test]
fn general_path_equals_closed_forms_for_l_up_to_2() {
    for kind in LayoutKind::ALL {
        let l = layout(kind, 24);
        let data = test_image(&l);
        let img = ImageView::new(l.width(), l.height(), &data).unwrap();
        let nine = project_f64(&img, &l).unwrap().coeffs;
        let general = sh::project_generic(&img, &l, 3).unwrap().nine();
        let e = rel_max(&general, &nine);
        assert!(e < 1e-12, "{}: {e}", kind.name());
    }
}

/// Latlong texels integrate the basis exactly: against an independent
/// 12x12-point Gauss rule over every texel of a 16x8 map (exact to ~1e-15
/// for the degree-8 integrand over a texel), 9 bands, 1e-12 of the largest.
/// Every band through the general f64 machinery (`project_generic`; l <= 2
/// of `sh::project` are the f32-lane nine, within `lanes_bound.rs`'s bound).
#[test]
fn latlong_texel_integrals_are_exact() {
    let (w, h, bands) = (16, 8, 9);
    let l = EnvLayout::new(LayoutKind::LatLong, w, h).unwrap();
    let data: Vec<f32> = (0..3 * w * h)
        .map(|i| ((i * 37 % 101) as f32) / 50.0)
        .collect();
    let img = ImageView::new(w, h, &data).unwrap();
    let got = sh::project_generic(&img, &l, bands).unwrap();
    let rule = sh9::quadrature::gauss_legendre(12);
    let basis = Basis::new(bands);
    let mut want = vec![[0.0f64; 3]; bands * bands];
    let mut y = vec![0.0; bands * bands];
    for row in 0..h {
        let (t0, t1) = (PI * row as f64 / h as f64, PI * (row + 1) as f64 / h as f64);
        for col in 0..w {
            let a = 2.0 * PI * (col as f64 / w as f64 - 0.5);
            let b = a + 2.0 * PI / w as f64;
            let p = img.pixel(col, row);
            for (ti, tw) in rule.0.iter().zip(rule.1.iter()) {
                let t = 0.5 * (t0 + t1) + 0.5 * (t1 - t0) * ti;
                for (pi_, pw) in rule.0.iter().zip(rule.1.iter()) {
                    let phi = 0.5 * (a + b) + 0.5 * (b - a) * pi_;
                    let dw = tw * pw * 0.25 * (t1 - t0) * (b - a) * t.sin();
                    // The latlong convention: theta from +y, phi from +z to +x.
                    let d = [t.sin() * phi.sin(), t.cos(), t.sin() * phi.cos()];
                    basis.eval(d, &mut y);
                    for i in 0..bands * bands {
                        for ch in 0..3 {
                            want[i][ch] += y[i] * dw * p[ch] as f64;
                        }
                    }
                }
            }
        }
    }
    let want = ShN::from_rows(want).unwrap();
    let scale = want.c.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    for i in 0..bands * bands {
        for ch in 0..3 {
            assert!(
                (got.c[i][ch] - want.c[i][ch]).abs() < 1e-12 * scale,
                "{}: {} vs {}",
                sh::name(i),
                got.c[i][ch],
                want.c[i][ch]
            );
        }
    }
}

fn some_rotation() -> sh9::frame::Mat3 {
    sh9::rotation::from_yaw_pitch_roll(37.0, -61.0, 113.0)
}

fn sample_coeffs(bands: usize) -> ShN {
    let rows = (0..bands * bands)
        .map(|i| std::array::from_fn(|ch| ((i * 3 + ch) as f64 * 0.731).sin() + 0.1 * ch as f64))
        .collect();
    ShN::from_rows(rows).unwrap()
}

/// Ivanic-Ruedenberg for l <= 2 equals the closed form of crate::rotation,
/// for a rotation and a reflection (1e-14 of the largest: both are a few
/// products of O(1) matrix entries and coefficients, each rounding ~1e-16;
/// measured 1.9e-16).
#[test]
fn rotation_equals_closed_form_for_l_up_to_2() {
    let c = sample_coeffs(3);
    let refl = sh9::frame::Frame::ThreeJs.from_probe();
    for r in [some_rotation(), refl] {
        let a = rotate::rotate(&c, &r).nine();
        let b = sh9::rotation::rotate(&c.nine(), &r);
        let e = rel_max(&a, &b);
        assert!(e < 1e-14, "{e}");
    }
}

/// Rotating the lighting and projecting it again, for a band-limited
/// lighting of degree 8 given as samples of an exact quadrature (the
/// "map" is the rule's nodes with their weights): `rotate(c, R)` must equal
/// the projection of `L(R^T d)`. The rule (17 Gauss nodes in z, exact to
/// degree 33; 40 uniform phi nodes, exact to trigonometric degree 39) is
/// exact for the degree-16 products, so the two differ by rounding only:
/// sums over 680 nodes of 81 O(1) terms, ~1e-16 each. Measured relative L2
/// 5.4e-15 (rotation) and 7.9e-15 (reflection); the bound 1e-12 leaves a
/// factor ~100 for other libm's trigonometry, and is far inside the
/// issue's 1e-6.
#[test]
fn rotation_matches_rotating_the_map_and_projecting() {
    let bands = 9;
    let c = sample_coeffs(bands);
    let basis = Basis::new(bands);
    let mut y = Vec::new();
    let rule = product_rule(17, 40);
    let refl = sh9::frame::Frame::ThreeJs.from_probe();
    for r in [some_rotation(), refl] {
        let rt = sh9::frame::transpose(&r);
        let mut sums = vec![[0.0f64; 3]; bands * bands];
        let mut yy = vec![0.0; bands * bands];
        for (d, w) in &rule {
            let src = sh9::frame::mat3_mul_vec(&rt, *d);
            let v = c.eval(&basis, src, &mut y);
            basis.eval(*d, &mut yy);
            for i in 0..bands * bands {
                for ch in 0..3 {
                    sums[i][ch] += yy[i] * w * v[ch];
                }
            }
        }
        let want = ShN::from_rows(sums).unwrap();
        let got = rotate::rotate(&c, &r);
        let e = got.rel_l2(&want);
        assert!(e < 1e-12, "relative L2 {e}");
    }
}

/// On a real latlong probe: a yaw by whole columns is an exact permutation
/// of the texels, so projecting the shifted image equals rotating the
/// coefficients of the original (8 bands). The shifted image holds the
/// same f32 values, so only the order of the sums over 131,072 texels and
/// the rotation's rounding differ: measured 1.4e-15 relative L2; the bound
/// 1e-9 is loose on purpose, since the exact column shift makes any real
/// error (a wrong sign or axis) O(1). All bands in f64 (`project_generic`):
/// the f32 lanes' blocks do not move with the columns, so their rounding
/// (up to 1.25e-6 of the flux) would not cancel.
#[test]
fn real_probe_yaw_by_columns_equals_rotation() {
    let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/probes/latlong/grace_latlong_512x256.hdr");
    let img = sh9_io::load(&path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .image;
    let (w, h) = (img.width, img.height);
    let l = EnvLayout::new(LayoutKind::LatLong, w, h).unwrap();
    let view = ImageView::new(w, h, &img.data).unwrap();
    let bands = 8;
    let c = sh::project_generic(&view, &l, bands).unwrap();
    let k = 37; // columns
    let mut shifted = vec![0.0f32; img.data.len()];
    for y in 0..h {
        for x in 0..w {
            let to = (x + k) % w;
            shifted[3 * (y * w + to)..3 * (y * w + to) + 3]
                .copy_from_slice(&img.data[3 * (y * w + x)..3 * (y * w + x) + 3]);
        }
    }
    let sv = ImageView::new(w, h, &shifted).unwrap();
    let cs = sh::project_generic(&sv, &l, bands).unwrap();
    // Moving texels right by k columns turns phi (from +z toward +x, about +y)
    // by 2 pi k / W: a rotation about +y by that angle.
    let r = sh9::rotation::rot_y(2.0 * PI * k as f64 / w as f64);
    let e = rotate::rotate(&c, &r).rel_l2(&cs);
    assert!(e < 1e-9, "relative L2 {e}");
}

/// Irradiance with N bands: lighting of degree <= 2 gives the nine-term
/// irradiance, and its radiance reconstruction the nine-term sum, to 1e-14
/// absolute (the same degree-2 polynomial, by recurrence and in closed
/// form, of values up to 2.5: a few roundings of ~2e-16 each; measured
/// 4.4e-16).
#[test]
fn irradiance_of_any_order() {
    let c = sample_coeffs(3);
    for d in fibonacci(50) {
        let a = sh::irradiance::irradiance(&c, d);
        let b = sh9::irradiance::irradiance(&c.nine(), d);
        for ch in 0..3 {
            assert!((a[ch] - b[ch]).abs() < 1e-14, "{a:?} {b:?}");
        }
    }
    // Radiance of a degree-2 function reconstructs it (1e-14, as above).
    for d in fibonacci(20) {
        let a = sh::irradiance::radiance(&c, d);
        let b = c.nine().radiance(d);
        for ch in 0..3 {
            assert!((a[ch] - b[ch]).abs() < 1e-14);
        }
    }
}

/// Windowing of any order applies the core's weights band by band.
#[test]
fn window_of_any_order() {
    let c = sample_coeffs(6);
    let w = sh9::window::Window::Hann;
    let got = sh::window::apply(&c, w, 5.5);
    assert_eq!(got.nine(), sh9::window::apply(&c.nine(), w, 5.5));
    for i in 0..36 {
        let (l, _) = sh::lm(i);
        assert_eq!(got.c[i], c.c[i].map(|v| v * w.weight(l, 5.5)));
    }
}

/// The sampled minimum of E with three bands agrees with the exact solver
/// (1e-9 of max(1, |E_min|): the local search stops at 1e-9 steps, and a
/// minimum is flat, so the value is far closer).
#[test]
fn sampled_minimum_agrees_with_exact_for_three_bands() {
    let c = sample_coeffs(3);
    let exact = sh9::ringing::min_irradiance(&c.nine());
    let sampled = sh::window::min_sampled(&c, 4000);
    for ch in 0..3 {
        let scale = exact[ch].value.abs().max(1.0);
        assert!(
            (exact[ch].value - sampled[ch].value).abs() < 1e-9 * scale,
            "{} vs {}",
            exact[ch].value,
            sampled[ch].value
        );
    }
}

#[test]
fn projection_refuses_bad_bands_and_sizes() {
    let l = layout(LayoutKind::LatLong, 8);
    let data = vec![0.0f32; 3 * 16 * 8];
    let img = ImageView::new(16, 8, &data).unwrap();
    assert!(matches!(
        sh::project(&img, &l, 0),
        Err(sh::BandsError::OutOfRange { .. })
    ));
    assert!(matches!(
        sh::project(&img, &l, 33),
        Err(sh::BandsError::OutOfRange { .. })
    ));
    let l2 = layout(LayoutKind::LatLong, 4);
    assert!(matches!(
        sh::project(&img, &l2, 4),
        Err(sh::BandsError::SizeMismatch { .. })
    ));
}
