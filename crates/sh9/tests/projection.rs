//! Projection against closed forms.

mod common;
use common::*;
use sh9::layout::{EnvLayout, Layout, LayoutKind};
use sh9::projection::{project_detailed, project_f64, project_generic, project_samples, Sample};
use sh9::{ImageView, ShCoeffs};
use std::f64::consts::PI;

fn project_fn(kind: LayoutKind, size: usize, f: impl Fn([f64; 3]) -> [f64; 3]) -> ShCoeffs {
    let l = layout(kind, size);
    let data = render(&l, f);
    let img = ImageView::new(l.width(), l.height(), &data).unwrap();
    project_detailed(&img, &l).unwrap().coeffs
}

#[test]
fn constant_environment_has_only_l00() {
    // L = c everywhere: L00 = c * integral Y00 = c * sqrt(4 pi), all others 0.
    // In f64 (`project_f64`) L00 is exact to rounding for every layout
    // (exact solid angles, 1e-9). The others: latlong integrates the basis
    // exactly over each texel and cube grids are symmetric, so they vanish
    // to rounding (1e-9); disc layouts take the basis at texel centres,
    // whose midpoint-rule error is O(h^2) (measured 1.7e-3 of L00 at 32x32,
    // so ~2e-6 at 1000x1000; bound 1e-5). The f32-lane path of latlong and
    // cube maps (`project_detailed`) is within the proven lanes bound of
    // that (`common::lanes_bound`, 1.25e-6 of the flux).
    let f = |_: [f64; 3]| [1.0, 2.0, 0.5];
    for kind in LayoutKind::ALL {
        let (size, tol) = match kind {
            LayoutKind::Angular | LayoutKind::MirrorBall => (1000, 1e-5),
            _ => (32, 1e-9),
        };
        let l = layout(kind, size);
        let data = render(&l, f);
        let img = ImageView::new(l.width(), l.height(), &data).unwrap();
        let exact = project_f64(&img, &l).unwrap().coeffs;
        let fast = project_detailed(&img, &l).unwrap().coeffs;
        let bound = lanes_bound(&l, &data);
        let want = (4.0 * PI).sqrt();
        for (ch, s) in [1.0, 2.0, 0.5].iter().enumerate() {
            for (c, extra) in [(&exact, 0.0), (&fast, bound[0][ch])] {
                let e = (c.c[0][ch] - s * want).abs();
                assert!(e < 1e-9 + extra, "{}: {:?}", kind.name(), c.c[0]);
            }
            for i in 1..9 {
                for (c, extra) in [(&exact, 0.0), (&fast, bound[i][ch])] {
                    let rel = c.c[i][ch].abs() / (s * want);
                    assert!(
                        rel < tol + extra / (s * want),
                        "{} L{i}: {}",
                        kind.name(),
                        c.c[i][ch]
                    );
                }
            }
        }
    }
}

#[test]
fn single_basis_function_environment() {
    // L = Y_i: coefficient i is its norm (1, orthonormal basis), others 0.
    // Midpoint-rule error with exact solid angles is O(h^2): at these sizes
    // below 2e-3 (latlong 512x256 texels of ~0.012 rad; disc/cube maps
    // similar or finer).
    for kind in LayoutKind::ALL {
        let size = match kind {
            LayoutKind::LatLong => 256,
            LayoutKind::Angular | LayoutKind::MirrorBall => 512,
            _ => 128,
        };
        for i in 0..9 {
            let c = project_fn(kind, size, |d| {
                let y = sh9::basis::eval(d)[i];
                [y, 2.0 * y, -y]
            });
            for j in 0..9 {
                let want = if i == j { 1.0 } else { 0.0 };
                for (ch, s) in [1.0, 2.0, -1.0].iter().enumerate() {
                    let got = c.c[j][ch];
                    assert!(
                        (got - s * want).abs() < 2e-3,
                        "{} Y{i} -> L{j} ch{ch} = {got}",
                        kind.name()
                    );
                }
            }
        }
    }
}

/// Zonal closed form for a uniform disc light of radiance `l0`, angular
/// radius `alpha`, centred on unit `a`: `L_lm = 2 pi l0 g_l Y_lm(a)` with
/// `g_l = integral_{cos alpha}^1 P_l(u) du`: `g0 = 1 - c`, `g1 = (1 - c^2)/2`,
/// `g2 = c (1 - c^2) / 2` (c = cos alpha). (Funk-Hecke: a zonal function's
/// coefficients are `sqrt(4pi/(2l+1)) f_l Y_lm(a)`.)
fn disc_closed_form(a: [f64; 3], alpha: f64, l0: f64) -> ShCoeffs {
    let c = alpha.cos();
    let g = [1.0 - c, 0.5 * (1.0 - c * c), 0.5 * c * (1.0 - c * c)];
    let y = sh9::basis::eval(a);
    let mut out = ShCoeffs::zero();
    for i in 0..9 {
        let v = 2.0 * PI * l0 * g[sh9::basis::BAND[i]] * y[i];
        out.c[i] = [v, v, v];
    }
    out
}

#[test]
fn disc_light_matches_closed_form() {
    // A 10-degree disc light, rasterised into a latlong with 16x16
    // supersampled coverage per texel (the texel's radiance is its covered
    // fraction). Remaining error: coverage quantisation on the rim (1/256 of
    // a texel on ~500 rim texels), ~1e-3 of the largest coefficient.
    let a = normalize([0.3, 0.5, 0.8]);
    let alpha = 10f64.to_radians();
    let (w, h) = (1024usize, 512usize);
    let l = EnvLayout::new(LayoutKind::LatLong, w, h).unwrap();
    let mut data = vec![0.0f32; 3 * w * h];
    let ca = alpha.cos();
    let ss = 16;
    for y in 0..h {
        for x in 0..w {
            let d = l.texel_direction(x, y).unwrap();
            if dot(d, a) < (alpha + 0.02).cos() {
                continue;
            }
            let mut hit = 0;
            for sy in 0..ss {
                for sx in 0..ss {
                    let u = (x as f64 + (sx as f64 + 0.5) / ss as f64) / w as f64;
                    let v = (y as f64 + (sy as f64 + 0.5) / ss as f64) / h as f64;
                    let (phi, theta) = (2.0 * PI * (u - 0.5), PI * v);
                    let dd = [
                        theta.sin() * phi.sin(),
                        theta.cos(),
                        theta.sin() * phi.cos(),
                    ];
                    if dot(dd, a) >= ca {
                        hit += 1;
                    }
                }
            }
            let f = hit as f32 / (ss * ss) as f32;
            data[3 * (y * w + x)..3 * (y * w + x) + 3].copy_from_slice(&[f, f, f]);
        }
    }
    let img = ImageView::new(w, h, &data).unwrap();
    let got = project_detailed(&img, &l).unwrap().coeffs;
    let want = disc_closed_form(a, alpha, 1.0);
    let err = rel_max(&got, &want);
    assert!(err < 2e-3, "rel max error {err}\n{got:?}\n{want:?}");
}

#[test]
fn all_layouts_agree_on_a_smooth_environment() {
    // A smooth, not band-limited environment: a broad lobe plus a colour
    // gradient. Every layout at a comparable resolution must match the
    // high-order quadrature to 1e-4 relative (the bound; midpoint
    // rule with exact solid angles, O(h^2)).
    let a = normalize([0.2, 0.7, -0.4]);
    let f = |d: [f64; 3]| {
        let lobe = (2.0 * (dot(d, a) - 1.0)).exp();
        [
            1.0 + 3.0 * lobe,
            0.5 + d[0] * 0.2 + 2.0 * lobe,
            0.8 + 0.3 * d[1] * d[2],
        ]
    };
    let want = reference_coeffs(f);
    for (kind, size) in [
        (LayoutKind::LatLong, 512),
        (LayoutKind::Angular, 1024),
        (LayoutKind::MirrorBall, 1024),
        (LayoutKind::VCross, 256),
        (LayoutKind::HCross, 256),
        (LayoutKind::Faces, 256),
    ] {
        let got = project_fn(kind, size, f);
        let err = got.rel_l2(&want);
        assert!(err < 1e-4, "{}: rel L2 {err}", kind.name());
    }
}

#[test]
fn latlong_fast_path_equals_generic_path() {
    let l = layout(LayoutKind::LatLong, 64);
    let data = render(&l, |d| {
        [
            d[0] * d[0] + 0.1,
            (3.0 * d[1]).sin() + 2.0,
            d[2] * d[0] + 1.0,
        ]
    });
    let img = ImageView::new(l.width(), l.height(), &data).unwrap();
    let fast = project_detailed(&img, &l).unwrap();
    let slow = project_generic(&img, &l);
    // The fast path integrates the basis exactly over each texel, the
    // generic one takes its value at the centre: they differ by the midpoint
    // rule's O(h^2) error (texels of pi/64 rad: ~1e-3 relative), while the
    // solid angles are identical.
    let err = fast.coeffs.rel_l2(&slow.coeffs);
    assert!(err < 2e-3 && err > 0.0, "{err}");
    assert!((fast.solid_angle_sum - slow.solid_angle_sum).abs() < 1e-12);
}

#[test]
fn sample_stream_equals_buffer_projection() {
    let l = layout(LayoutKind::VCross, 8);
    let f = |d: [f64; 3]| [1.0 + d[0], 1.0 - d[1], d[2] * d[2]];
    let data = render(&l, f);
    let img = ImageView::new(l.width(), l.height(), &data).unwrap();
    // The f64 path takes the same products per texel as the samples (the
    // f32-lane path is checked against it in `lanes_bound.rs`).
    let a = project_f64(&img, &l).unwrap().coeffs;
    let mut samples = Vec::new();
    for y in 0..l.height() {
        for x in 0..l.width() {
            if let Some(d) = l.texel_direction(x, y) {
                let p = img.pixel(x, y);
                samples.push(Sample {
                    dir: d,
                    solid_angle: l.texel_solid_angle(x, y),
                    radiance: [p[0] as f64, p[1] as f64, p[2] as f64],
                });
            }
        }
    }
    let b = project_samples(samples);
    assert!(a.rel_l2(&b) < 1e-13);
}

#[test]
fn size_mismatch_is_an_error() {
    let l = layout(LayoutKind::LatLong, 8);
    let data = vec![0.0f32; 3 * 10 * 5];
    let img = ImageView::new(10, 5, &data).unwrap();
    let e = project_detailed(&img, &l).unwrap_err();
    assert!(
        matches!(e, sh9::Error::ImageLayoutMismatch { image: (10, 5), .. }),
        "{e:?}"
    );
    assert!(e.to_string().contains("10x5"), "{e}");
    assert!(matches!(
        ImageView::new(10, 5, &data[1..]),
        Err(sh9::Error::BufferLength { len: 149, .. })
    ));
}

#[test]
fn frame_transform_is_exact_and_invertible() {
    use sh9::frame::{convert, transform, Frame};
    let f = |d: [f64; 3]| {
        [
            1.0 + d[0] + d[1] * d[2],
            0.5 + d[2] * d[2],
            2.0 - d[1] + d[0] * d[1],
        ]
    };
    let c = reference_coeffs(f);
    // 90 degrees about y: (x, y, z) -> (z, y, -x)
    let r = [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]];
    let rotated = transform(&c, &r);
    // L'(d) = L(R^T d): compare with projecting the rotated function directly
    let rt = sh9::frame::transpose(&r);
    let direct = reference_coeffs(|d| f(sh9::frame::mat3_mul_vec(&rt, d)));
    assert!(rotated.rel_l2(&direct) < 1e-12);
    // three.js frame and back
    let t = convert(&c, Frame::Probe, Frame::ThreeJs);
    let back = convert(&t, Frame::ThreeJs, Frame::Probe);
    assert!(back.rel_l2(&c) < 1e-12);
    // x <-> z swap: L11 (x) and L10 (z) trade places, L1-1 (y) stays.
    for ch in 0..3 {
        assert!((t.c[3][ch] - c.c[2][ch]).abs() < 1e-12);
        assert!((t.c[2][ch] - c.c[3][ch]).abs() < 1e-12);
        assert!((t.c[1][ch] - c.c[1][ch]).abs() < 1e-12);
    }
}

#[test]
fn projection_is_bit_identical_on_any_thread_count() {
    // Fixed row blocks merged in order: 1, 2 and 3 threads give the same
    // bits (researchers diff outputs across machines).
    let l = layout(LayoutKind::Angular, 97);
    let data = render(&l, |d| {
        [1.0 + d[0] * d[1], 2.0 + d[2], (3.0 * d[0]).sin() + 2.0]
    });
    let img = ImageView::new(l.width(), l.height(), &data).unwrap();
    let run = |n: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
            .install(|| project_detailed(&img, &l).unwrap().coeffs)
    };
    let one = run(1);
    for n in [2, 3] {
        assert_eq!(run(n).to_flat(), one.to_flat(), "{n} threads");
    }
}
