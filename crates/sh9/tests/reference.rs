//! The brute-force reference (`sh9::reference`) and the error figures of
//! RH2001 section 3, checked against closed forms.

use sh9::layout::{EnvLayout, Layout, LayoutKind};
use sh9::metrics::{compare_maps, compare_samples, total_intensity};
use sh9::projection::Sample;
use sh9::reference::{
    irradiance_at, irradiance_at_f64, irradiance_at_with, map_normals, reference_irradiance,
    reference_map, Cancelled, Texels,
};
use sh9::{irrmap, ImageView, ShCoeffs};
use std::f64::consts::PI;
use std::sync::atomic::{AtomicUsize, Ordering};

fn layout(kind: LayoutKind, size: usize) -> EnvLayout {
    EnvLayout::with_size(kind, size).unwrap()
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn normalize(v: [f64; 3]) -> [f64; 3] {
    let n = dot(v, v).sqrt();
    v.map(|c| c / n)
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

use sh9::quadrature::fibonacci_sphere as fibonacci;

/// `f(direction)` at every texel centre of `layout` (0 where none).
fn render(layout: &EnvLayout, f: impl Fn([f64; 3]) -> [f64; 3]) -> Vec<f32> {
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

/// The texels of an image whose radiance is not zero (zero texels add
/// exactly nothing to the brute-force sum, so a sparse source stays cheap).
fn nonzero_texels(img: &ImageView, layout: &EnvLayout) -> Texels<f32> {
    let mut s = Vec::new();
    for y in 0..img.height {
        layout.for_each_in_row(y, &mut |x, d, w| {
            let p = img.pixel(x, y);
            if p.iter().any(|&v| v != 0.0) {
                s.push(Sample {
                    dir: d,
                    solid_angle: w,
                    radiance: p.map(|v| v as f64),
                });
            }
        });
    }
    Texels::from_samples(s)
}

// ---------------------------------------------------------------------------
// RH2001's point-source bound, in closed form.
//
// A point source of intensity I in direction s: L = I delta(l - s). Exact
// irradiance E(n) = I max(c, 0) with c = n.s. Its SH coefficients are
// L_lm = I Y_lm(s); by the addition theorem
// sum_m Y_lm(s) Y_lm(n) = (2l+1)/(4 pi) P_l(c), so the order-2 irradiance is
// E_sh(n) = I sum_{l<=2} A_l (2l+1)/(4 pi) P_l(c), A = (pi, 2pi/3, pi/4):
//   l = 0: pi * 1/(4 pi)        = 1/4
//   l = 1: (2pi/3) * 3/(4 pi)   = 1/2,   times P_1 = c
//   l = 2: (pi/4) * 5/(4 pi)    = 5/16,  times P_2 = (3c^2 - 1)/2
// E_sh / I = 1/4 + c/2 + (5/32)(3c^2 - 1) = 15c^2/32 + c/2 + 3/32.
// The error d(c) = E_sh/I - max(c, 0) = 15c^2/32 - |c|/2 + 3/32 (even in c).
//   d(0) = 3/32 = 0.09375; d(+-1) = 2/32; minimum at |c| = 8/15:
//   d = 3/32 - 2/15 = -0.0396. So max |d| = 3/32 = 9.4% (RH2001: "9%"),
//   reached on the great circle n.s = 0.
// Mean over the sphere (dn = 2 pi dc): (1/2) int_{-1}^{1} |d| dc =
// int_0^1 |d(c)| dc. d has roots r = (8 -+ sqrt(19)) / 15 in [0, 1]
// (15c^2 - 16c + 3 = 0); with D(c) = 5c^3/32 - c^2/4 + 3c/32 (D(0) = 0,
// D(1) = 0): mean = 2 D(r1) - 2 D(r2) = 0.0307 (RH2001: "3%").
// ---------------------------------------------------------------------------

fn point_error(c: f64) -> f64 {
    15.0 * c * c / 32.0 - c.abs() / 2.0 + 3.0 / 32.0
}

fn point_mean_error() -> f64 {
    let d = |c: f64| 5.0 * c * c * c / 32.0 - c * c / 4.0 + 3.0 * c / 32.0;
    let r1 = (8.0 - 19f64.sqrt()) / 15.0;
    let r2 = (8.0 + 19f64.sqrt()) / 15.0;
    2.0 * d(r1) - 2.0 * d(r2)
}

#[test]
fn closed_form_constants() {
    // The closed form itself: roots are roots, the max is 3/32, the mean is
    // the figure RH2001 rounds to 3% (and a crude numerical integral of
    // |d| agrees: midpoint rule on 1e6 intervals, error << 1e-6).
    let r1 = (8.0 - 19f64.sqrt()) / 15.0;
    assert!(point_error(r1).abs() < 1e-15);
    assert!((point_error(0.0) - 0.09375).abs() < 1e-15);
    let n = 1_000_000;
    let num: f64 = (0..n)
        .map(|k| point_error((k as f64 + 0.5) / n as f64).abs())
        .sum::<f64>()
        / n as f64;
    assert!((num - point_mean_error()).abs() < 1e-8, "{num}");
    assert!(
        (point_mean_error() - 0.0307).abs() < 5e-5,
        "{}",
        point_mean_error()
    );
}

/// A source of total intensity 1 in one latlong texel; returns the image,
/// its layout and the source direction (the texel centre).
fn one_texel_source() -> (Vec<f32>, EnvLayout, [f64; 3]) {
    let l = layout(LayoutKind::LatLong, 512);
    let (x, y) = (700, 180);
    let s = l.texel_direction(x, y).unwrap();
    let mut data = vec![0.0f32; 3 * l.width() * l.height()];
    let v = (1.0 / l.texel_solid_angle(x, y)) as f32;
    let i = 3 * (y * l.width() + x);
    data[i..i + 3].copy_from_slice(&[v, v, v]);
    (data, l, s)
}

#[test]
fn point_source_max_error_is_three_32nds() {
    let (data, l, s) = one_texel_source();
    let img = ImageView::new(l.width(), l.height(), &data).unwrap();
    let coeffs = sh9::project(&img, &l).unwrap();
    let phi = total_intensity(&coeffs);
    // Normals on a great circle through s, 3600 steps: t = k * 2pi/3600
    // includes t = pi/2 (k = 900), where n.s = 0 and the error peaks.
    let u = normalize(cross(s, [0.0, 1.0, 0.0]));
    let normals: Vec<[f64; 3]> = (0..3600)
        .map(|k| {
            let (st, ct) = (k as f64 * 2.0 * PI / 3600.0).sin_cos();
            normalize(std::array::from_fn(|i| ct * s[i] + st * u[i]))
        })
        .collect();
    let exact = irradiance_at(&nonzero_texels(&img, &l), &normals);
    let sh: Vec<[f64; 3]> = normals
        .iter()
        .map(|n| sh9::irradiance(&coeffs, *n))
        .collect();
    // The brute force of a one-texel source is I max(n.s, 0) exactly (the
    // midpoint rule puts it at the centre); f32 rounding 1e-6.
    for (n, e) in normals.iter().zip(&exact) {
        assert!((e[0] - dot(*n, s).max(0.0)).abs() < 1e-6);
    }
    // Pointwise the SH error follows d(c). The projection integrates Y_lm
    // over the texel's footprint instead of taking its centre value, an
    // O(h^2) difference: (pi/512)^2 / 24 = 1.6e-6 times the Hessian of the
    // basis (a few units): 2e-5.
    for ((n, a), e) in normals.iter().zip(&sh).zip(&exact) {
        let d = a[1] - e[1];
        assert!((d - point_error(dot(*n, s))).abs() < 2e-5, "{n:?}: {d}");
    }
    let rep = compare_samples(
        normals
            .iter()
            .zip(sh.iter().zip(&exact))
            .map(|(n, (a, e))| (*n, 1.0, *a, *e)),
        phi,
    );
    // phi = 1 up to the solid-angle rounding of one texel (f32 radiance).
    assert!((phi[1] - 1.0).abs() < 1e-6, "{phi:?}");
    for st in &rep.stats {
        // Same 2e-5 as above.
        assert!((st.max - 3.0 / 32.0).abs() < 2e-5, "max {}", st.max);
        assert!(
            dot(st.max_dir, s).abs() < 1e-3,
            "max at n.s = {}",
            dot(st.max_dir, s)
        );
    }
}

#[test]
fn point_source_mean_error_over_the_sphere() {
    let (data, l, _) = one_texel_source();
    let img = ImageView::new(l.width(), l.height(), &data).unwrap();
    let coeffs = sh9::project(&img, &l).unwrap();
    let out = layout(LayoutKind::LatLong, 128);
    let (idx, dirs) = map_normals(&out);
    let e = irradiance_at(&nonzero_texels(&img, &l), &dirs);
    let mut exact = vec![[0.0; 3]; out.width() * out.height()];
    for (i, v) in idx.into_iter().zip(e) {
        exact[i] = v;
    }
    let sh = irrmap::irradiance_values(&coeffs, &out);
    let rep = compare_maps(&sh, &exact, &out, total_intensity(&coeffs)).unwrap();
    // Solid-angle-weighted midpoint rule of |d(n.s)| over a 256x128 map:
    // |d| has kinks on three circles, the quadrature error is O(h^2) with
    // h = pi/256 the texel size: (pi/256)^2 = 1.5e-4 relative, 5e-6
    // absolute on 0.0307; 2e-5 allows a constant of 4.
    let want = point_mean_error();
    for st in &rep.stats {
        assert!((st.mean - want).abs() < 2e-5, "mean {} vs {want}", st.mean);
        // The grid does not hit n.s = 0 exactly: within h/2 of it the error
        // is d(0) - |c|/2 at worst, 3/32 - pi/512.
        assert!(st.max <= 3.0 / 32.0 + 1e-4 && st.max > 3.0 / 32.0 - PI / 512.0);
        // E_sh / I = 15c^2/32 + c/2 + 3/32 is negative between its roots
        // c = (-8 -+ sqrt(19)) / 15: the ringing of RH2001's order-2
        // point source, on a band of the sphere of fraction (dc / 2)
        // sqrt(19) / 15 = 0.29. Texels straddling the two boundary circles
        // (length <= 4 pi, texel size h = pi/128) misclassify at most a
        // fraction h / 2 = 0.012 of the sphere.
        let want = 19f64.sqrt() / 15.0;
        assert!(
            (st.negative_fraction - want).abs() < 0.012,
            "{}",
            st.negative_fraction
        );
    }
}

#[test]
fn tiny_disc_approaches_the_point_bound() {
    // A disc of angular radius rho = 0.02 rad (about 3 texels of a 1024x512
    // map, ~35 texels). Away from the horizon of the disc, E and E_sh are
    // the point source's up to O(rho^2) (the disc is symmetric about s, so
    // the first-order terms cancel). On the horizon n.s = 0, where the
    // point-source error 3/32 peaks, the exact E of a uniform disc is the
    // mean of max(u, 0) over it, u the coordinate across the horizon:
    // (2 rho^3 / 3) / (pi rho^2) = 2 rho / (3 pi) of I. So the max error is
    // 3/32 - 2 rho / (3 pi) = 0.0895, to within 0.1 rho (the rasterised
    // disc is not exactly round, and the 256x128 output grid does not hit
    // n.s = 0 exactly), and the mean is the point's within rho^2 / 2.
    let rho: f64 = 0.02;
    let l = layout(LayoutKind::LatLong, 512);
    let s = normalize([0.3, 0.5, 0.81]);
    let data = render(&l, |d| {
        if dot(d, s) > rho.cos() {
            [1.0, 2.0, 3.0]
        } else {
            [0.0; 3]
        }
    });
    let img = ImageView::new(l.width(), l.height(), &data).unwrap();
    let coeffs = sh9::project(&img, &l).unwrap();
    let out = layout(LayoutKind::LatLong, 128);
    let (idx, dirs) = map_normals(&out);
    let e = irradiance_at(&nonzero_texels(&img, &l), &dirs);
    let mut exact = vec![[0.0; 3]; out.width() * out.height()];
    for (i, v) in idx.into_iter().zip(e) {
        exact[i] = v;
    }
    let sh = irrmap::irradiance_values(&coeffs, &out);
    let rep = compare_maps(&sh, &exact, &out, total_intensity(&coeffs)).unwrap();
    for st in &rep.stats {
        let want = 3.0 / 32.0 - 2.0 * rho / (3.0 * PI);
        assert!(
            (st.max - want).abs() < 0.1 * rho,
            "max {} vs {want}",
            st.max
        );
        assert!(
            (st.mean - point_mean_error()).abs() < rho * rho / 2.0,
            "mean {}",
            st.mean
        );
    }
    // All three channels have the same shape, so the same relative figures.
    let st = rep.stats;
    assert!((st[0].max - st[2].max).abs() < 1e-6 && (st[0].mean - st[2].mean).abs() < 1e-6);
}

// ---------------------------------------------------------------------------
// Lighting of order <= 2: the nine coefficients are the whole signal, so
// both methods must agree with the analytic irradiance up to discretisation.
// ---------------------------------------------------------------------------

/// L = sum c_lm Y_lm, positive everywhere: L00 Y00 (10, 9, 8 times
/// 0.2821) exceeds the sum of |c_lm| max|Y_lm| of the others (max |Y_1m| =
/// 0.489, |Y_2,-2|, |Y_2,-1|, |Y_21|, |Y_22| <= 0.546, |Y_20| <= 0.631): at most
/// 1.9 for R, 1.6 for G, 1.6 for B, against 2.8, 2.5, 2.3.
fn band_limited() -> ShCoeffs {
    ShCoeffs::from_array([
        [10.0, 9.0, 8.0],
        [0.8, -0.5, 0.3],
        [-0.6, 0.4, 0.2],
        [0.5, 0.7, -0.9],
        [0.3, -0.2, 0.1],
        [-0.4, 0.3, 0.2],
        [0.5, -0.3, 0.4],
        [0.2, 0.4, -0.3],
        [-0.3, 0.2, 0.5],
    ])
}

/// The analytic irradiance of `c`: E = sum A_l c_lm Y_lm (RH2001 eq. 8),
/// written out here with the A_l (pi, 2pi/3, pi/4) of the Funk-Hecke
/// derivation rather than through the library's `irradiance`.
fn analytic_e(c: &ShCoeffs, n: [f64; 3]) -> [f64; 3] {
    let y = sh9::basis::eval(n);
    let a = [
        PI,
        2.0 * PI / 3.0,
        2.0 * PI / 3.0,
        2.0 * PI / 3.0,
        PI / 4.0,
        PI / 4.0,
        PI / 4.0,
        PI / 4.0,
        PI / 4.0,
    ];
    std::array::from_fn(|ch| (0..9).map(|i| a[i] * c.c[i][ch] * y[i]).sum())
}

#[test]
fn order_two_lighting_agrees_to_discretisation() {
    let c = band_limited();
    let normals = fibonacci(400);
    for (kind, size) in [
        (LayoutKind::LatLong, 256),
        (LayoutKind::VCross, 96),
        (LayoutKind::Faces, 96),
        (LayoutKind::Angular, 384),
        (LayoutKind::MirrorBall, 384),
    ] {
        let l = layout(kind, size);
        let data = render(&l, |d| c.radiance(d));
        assert!(
            data.iter().all(|&v| v >= 0.0),
            "test lighting must be positive"
        );
        let img = ImageView::new(l.width(), l.height(), &data).unwrap();
        let exact = reference_irradiance(&img, &l, &normals).unwrap();
        let coeffs = sh9::project(&img, &l).unwrap();
        let phi = 2.0 * PI.sqrt() * c.c[0][0];
        for (n, e) in normals.iter().zip(&exact) {
            let a = analytic_e(&c, *n);
            let s = sh9::irradiance(&coeffs, *n);
            for ch in 0..3 {
                // Midpoint rule over texels of ~pi/256 rad: the integrand
                // L max(n.l, 0) is smooth but for the kink on the horizon,
                // error O(h^2) = (pi/256)^2 = 1.5e-4 of Phi times a constant
                // below 1 for this smooth L (measured: 2e-6 latlong and
                // cubes, 2e-5 mirror ball, whose rim texels are stretched):
                // 1e-4 of Phi for the brute force and the projection.
                let tol = 1e-4 * phi;
                assert!(
                    (e[ch] - a[ch]).abs() < tol,
                    "{kind:?} brute {n:?} ch{ch}: {} vs {}",
                    e[ch],
                    a[ch]
                );
                assert!(
                    (s[ch] - a[ch]).abs() < tol,
                    "{kind:?} sh {n:?} ch{ch}: {} vs {}",
                    s[ch],
                    a[ch]
                );
            }
        }
    }
}

#[test]
fn f32_kernel_matches_f64_double_loop() {
    // A rough, all-positive map on a cube layout (no row structure to lean
    // on); the reference is the plainest possible f64 double loop.
    let l = layout(LayoutKind::HCross, 24);
    let data = render(&l, |d| {
        let h = ((d[0] * 12.9898 + d[1] * 78.233 + d[2] * 37.719).sin() * 43758.5453)
            .fract()
            .abs();
        [h * 10.0, (1.0 - h) * 3.0, 0.5 + h * h]
    });
    let img = ImageView::new(l.width(), l.height(), &data).unwrap();
    let normals = fibonacci(97);
    let mut plain = vec![[0.0f64; 3]; normals.len()];
    let mut phi = [0.0f64; 3];
    for y in 0..l.height() {
        for x in 0..l.width() {
            let w = l.texel_solid_angle(x, y);
            let Some(d) = l.texel_direction(x, y) else {
                continue;
            };
            if w == 0.0 {
                continue;
            }
            let p = img.pixel(x, y);
            for ch in 0..3 {
                phi[ch] += p[ch] as f64 * w;
            }
            for (n, e) in normals.iter().zip(plain.iter_mut()) {
                let c = dot(*n, d).max(0.0) * w;
                for ch in 0..3 {
                    e[ch] += c * p[ch] as f64;
                }
            }
        }
    }
    let t32 = Texels::<f32>::from_image(&img, &l).unwrap();
    let t64 = Texels::<f64>::from_image(&img, &l).unwrap();
    assert_eq!(t32.len(), 6 * 24 * 24);
    assert!((t32.solid_angle_sum() - 4.0 * PI).abs() < 1e-9);
    let a = irradiance_at(&t32, &normals);
    let b = irradiance_at_f64(&t64, &normals);
    for ((p, x), y) in plain.iter().zip(&a).zip(&b) {
        for ch in 0..3 {
            // f32 kernel: the module's bound 4e-6 of Phi (see reference.rs).
            assert!(
                (x[ch] - p[ch]).abs() < 4e-6 * phi[ch],
                "f32 {} vs {}",
                x[ch],
                p[ch]
            );
            // f64 kernel: same sum in another order, rounding only.
            assert!(
                (y[ch] - p[ch]).abs() < 1e-12 * phi[ch],
                "f64 {} vs {}",
                y[ch],
                p[ch]
            );
        }
    }
}

#[test]
fn progress_counts_every_normal_and_can_cancel() {
    let l = layout(LayoutKind::LatLong, 16);
    let data = vec![1.0f32; 3 * l.width() * l.height()];
    let img = ImageView::new(l.width(), l.height(), &data).unwrap();
    let t = Texels::<f32>::from_image(&img, &l).unwrap();
    let normals = fibonacci(1000);
    let done = AtomicUsize::new(0);
    let r = irradiance_at_with(&t, &normals, &|k| {
        done.fetch_add(k, Ordering::Relaxed);
        true
    });
    assert!(r.is_ok());
    assert_eq!(done.load(Ordering::Relaxed), 1000);
    let calls = AtomicUsize::new(0);
    let r = irradiance_at_with(&t, &normals, &|_| calls.fetch_add(1, Ordering::Relaxed) < 2);
    assert_eq!(r, Err(Cancelled));
    // Tasks already running may finish, the rest are skipped.
    assert!(calls.load(Ordering::Relaxed) < 1000 / sh9::reference::NORMALS_PER_TASK);
}

#[test]
fn constant_map_gives_pi_l_and_zero_outside_the_disc() {
    // Constant radiance 2: E = 2 pi at every normal (the texel solid angles
    // are exact, sum 4 pi to 1e-12; the cosine sum over a hemisphere of
    // texels is a midpoint rule, error O(h^2)).
    let l = layout(LayoutKind::LatLong, 128);
    let data = vec![2.0f32; 3 * l.width() * l.height()];
    let img = ImageView::new(l.width(), l.height(), &data).unwrap();
    let out = layout(LayoutKind::Angular, 16);
    let map = reference_map(&img, &l, &out).unwrap();
    for y in 0..16 {
        for x in 0..16 {
            let v = map[y * 16 + x];
            if out.texel_solid_angle(x, y) > 0.0 {
                assert!((v[0] - 2.0 * PI).abs() < 2e-3 * 2.0 * PI, "{v:?}");
            } else {
                assert_eq!(v, [0.0; 3]);
            }
        }
    }
}

#[test]
fn size_mismatch_is_an_error() {
    let l = layout(LayoutKind::LatLong, 8);
    let data = vec![0.0f32; 3 * 8 * 8];
    let img = ImageView::new(8, 8, &data).unwrap();
    let e = reference_irradiance(&img, &l, &[[0.0, 0.0, 1.0]]).unwrap_err();
    assert!(matches!(e, sh9::Error::ImageLayoutMismatch { .. }), "{e:?}");
    assert!(e.to_string().contains("8x8"), "{e}");
}
