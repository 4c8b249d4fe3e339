//! `sh9::fit`: lighting recovered from images of a diffuse sphere.
//! Analytic cases first (known coefficients, full sphere of normals), then
//! the shared Debevec probes rendered by the exact integral.

use sh9::fit::{
    self, Albedo, Circle, FitError, FitOptions, PixelPolicy, Robust, Sample, SphereCamera,
    SphereGeometry, Tikhonov,
};
use sh9::metrics::luminance;
use sh9::{irradiance, ImageView, ShCoeffs};
use std::f64::consts::PI;

/// RH2001's Grace Cathedral table (any plausible lighting would do).
fn grace() -> ShCoeffs {
    ShCoeffs::from_array(sh9_testkit::GRACE_TABLE)
}

const SIZE: usize = 64;

/// The orthographic ball used throughout: centre (32, 32), radius 30 px.
fn ball() -> SphereGeometry {
    SphereGeometry::new(
        Circle {
            cx: 32.0,
            cy: 32.0,
            r: 30.0,
        },
        SphereCamera::Orthographic,
        SIZE,
        SIZE,
    )
    .unwrap()
}

/// The normal of pixel (x, y) of [`ball`], written out independently of
/// the code under test: the probe frame as `sh9 render`'s default camera
/// sees it, x right, y up, the visible side facing -z (towards the viewer).
fn ball_normal(x: usize, y: usize) -> Option<[f64; 3]> {
    let (u, v) = (
        (x as f64 + 0.5 - 32.0) / 30.0,
        -(y as f64 + 0.5 - 32.0) / 30.0,
    );
    let zz = 1.0 - u * u - v * v;
    (zz > 0.0).then(|| [u, v, -zz.sqrt()])
}

/// A `SIZE`^2 image of the ball with radiance `f(n)`, black around it.
fn render(f: impl Fn([f64; 3]) -> [f64; 3]) -> Vec<f32> {
    render_px(|_, n| f(n))
}

/// [`render`] with the pixel index passed too.
fn render_px(f: impl Fn(usize, [f64; 3]) -> [f64; 3]) -> Vec<f32> {
    let mut data = vec![0.0f32; 3 * SIZE * SIZE];
    for y in 0..SIZE {
        for x in 0..SIZE {
            if let Some(n) = ball_normal(x, y) {
                let v = f(y * SIZE + x, n);
                for c in 0..3 {
                    data[3 * (y * SIZE + x) + c] = v[c] as f32;
                }
            }
        }
    }
    data
}

fn samples_of(data: &[f32]) -> Vec<Sample> {
    let img = ImageView::new(SIZE, SIZE, data).unwrap();
    fit::sphere_samples(&img, &ball(), None, 1.0, &PixelPolicy::default())
        .unwrap()
        .samples
}

fn lambertian(l: &ShCoeffs, albedo: [f64; 3]) -> impl Fn([f64; 3]) -> [f64; 3] + '_ {
    move |n| {
        let e = irradiance(l, n);
        std::array::from_fn(|c| albedo[c] * e[c] / PI)
    }
}

#[test]
fn known_coefficients_are_fitted_back() {
    // (a) The ball rendered from known coefficients by rho/pi * E(n)
    // (nine-term sum, RH2001 eq. 8) with a known albedo: the fit must
    // return them. Tolerance 1e-6 relative: the image is f32 (6e-8
    // relative rounding per pixel), the rest is f64 rounding.
    let albedo = [0.8, 0.5, 0.3];
    let data = render(lambertian(&grace(), albedo));
    let s = samples_of(&data);
    let opts = FitOptions {
        albedo: Albedo::Known(albedo),
        ..Default::default()
    };
    let f = fit::fit(&s, &opts).unwrap();
    let err = f.coeffs.rel_l2(&grace());
    assert!(err < 1e-6, "relative error {err:e}");
    // Unknown albedo: the coefficients a white ball would need, i.e. the
    // true ones times the albedo per channel.
    let f = fit::fit(&s, &FitOptions::default()).unwrap();
    let want = ShCoeffs::from_array(std::array::from_fn(|j| {
        std::array::from_fn(|c| grace().c[j][c] * albedo[c])
    }));
    assert!(f.coeffs.rel_l2(&want) < 1e-6);
    // The robust fit of a clean image is the plain fit.
    let rob = FitOptions {
        robust: Some(Robust::default()),
        ..opts
    };
    let f = fit::fit(&s, &rob).unwrap();
    assert!(f.coeffs.rel_l2(&grace()) < 1e-6);
}

#[test]
fn full_sphere_of_normals_has_singular_values_a_l() {
    // Normals over the whole sphere with equal weights (a Fibonacci
    // lattice): the Y_lm are orthonormal, so the design W^1/2 [A_l Y_lm]
    // has singular values A_l: pi, 2pi/3 (x3), pi/4 (x5). The lattice's
    // quadrature error for degree-4 products is below 1e-3 at 20000 points.
    let n = 20000;
    let s: Vec<Sample> = sh9::quadrature::fibonacci_sphere(n)
        .into_iter()
        .enumerate()
        .map(|(k, normal)| Sample {
            normal,
            radiance: [1.0; 3],
            weight: 4.0 * PI / n as f64,
            pixel: k,
        })
        .collect();
    let f = fit::fit(&s, &FitOptions::default()).unwrap();
    let sv = f.conditioning.singular_values;
    let want = [PI, 2.0 * PI / 3.0, 2.0 * PI / 3.0, 2.0 * PI / 3.0];
    for (k, w) in want.iter().enumerate() {
        assert!((sv[k] - w).abs() < 1e-3, "{sv:?}");
    }
    for v in &sv[4..] {
        assert!((v - PI / 4.0).abs() < 1e-3, "{sv:?}");
    }
    assert!((f.conditioning.solid_angle - 4.0 * PI).abs() < 1e-9);
}

#[test]
fn hemisphere_conditioning() {
    // The visible hemisphere (less the 1-pixel rim: normals within 15
    // degrees of the silhouette are not seen, 4.69 of the 2 pi sr)
    // determines all nine coefficients, but not equally well. The
    // singular vectors come in the pattern docs/fit.md explains: the
    // best-determined is mostly L00 - L10 (the mean brightness facing the
    // camera, which is the probe's -z); the worst, at 1/53 of it, is
    // L00 + 1.6 L10 + 1.7 L20, a combination that is nearly constant over
    // the front hemisphere.
    let data = render(lambertian(&grace(), [1.0; 3]));
    let f = fit::fit(&samples_of(&data), &FitOptions::default()).unwrap();
    let c = &f.conditioning;
    // Measured 53.0; a change of the weights or the rim rule moves it.
    assert!((c.condition - 53.0).abs() < 0.5, "{}", c.condition);
    assert!((c.solid_angle - 4.694).abs() < 1e-3, "{}", c.solid_angle);
    let worst = c.singular_vectors[8];
    // Only the zonal terms L00, L10, L20 (indices 0, 2, 6).
    for (j, v) in worst.iter().enumerate() {
        if ![0, 2, 6].contains(&j) {
            assert!(v.abs() < 1e-6, "{worst:?}");
        }
    }
    // L10 and L20 with the same sign (the vector's overall sign is the
    // SVD's choice).
    assert!(
        worst[2].abs() > 0.5 && worst[6].abs() > 0.5 && worst[2] * worst[6] > 0.0,
        "{worst:?}"
    );
}

/// Reduction factors of the seven shared probes (sh9_testkit::probes::DEBEVEC
/// order): small maps, so that the exact integral over every texel for each
/// of the ball's ~2800 normals stays well under a second.
const FACTORS: [usize; 7] = [20, 16, 16, 16, 8, 25, 16];

#[test]
fn debevec_probes_exact_integral() {
    for ((rel, kind), factor) in sh9_testkit::probes::DEBEVEC.into_iter().zip(FACTORS) {
        let (img, layout) = sh9_testkit::probes::small(rel, kind, factor).expect(rel);
        let view = ImageView::new(img.width, img.height, &img.data).unwrap();
        let proj = sh9::project(&view, &layout).unwrap();
        let texels = sh9::reference::Texels::<f32>::from_image(&view, &layout).unwrap();
        let mut normals = Vec::new();
        for y in 0..SIZE {
            for x in 0..SIZE {
                normals.push(ball_normal(x, y).unwrap_or([0.0, 0.0, 1.0]));
            }
        }
        let e = sh9::reference::irradiance_at(&texels, &normals);
        let data = render_px(|i, _| e[i].map(|v| v / PI));
        let s = samples_of(&data);
        let f = fit::fit(
            &s,
            &FitOptions {
                albedo: Albedo::Known([1.0; 3]),
                ..Default::default()
            },
        )
        .unwrap();
        let phi = sh9::metrics::total_intensity(&proj)[3];
        let (mut e_fit, mut e_sh) = (0.0f64, 0.0f64);
        for smp in &s {
            let exact = luminance(e[smp.pixel]);
            let p = luminance(irradiance(&proj, smp.normal));
            let q = luminance(irradiance(&f.coeffs, smp.normal));
            e_fit = e_fit.max((q - p).abs() / phi);
            e_sh = e_sh.max((p - exact).abs() / phi);
        }
        // The bound: the fitted irradiance is within the SH approximation
        // error (the max over these normals of |E_SH - E_exact| / Phi,
        // luminance, what `sh9 compare` reports over the whole sphere) of
        // the probe's own projection. Measured ratios 0.39-0.57.
        assert!(
            e_fit <= e_sh,
            "{rel}: fit vs projection {e_fit:.4}, SH error {e_sh:.4}"
        );
    }
}

/// The ball under [`grace`] (albedo 1) with Gaussian noise of 1% of each
/// channel's mean radiance added to every pixel.
fn noisy_samples(seed: u64) -> Vec<Sample> {
    let mut s = samples_of(&render(lambertian(&grace(), [1.0; 3])));
    sh9_testkit::noise::add_noise(&mut s, 0.01, seed);
    s
}

fn known_white() -> FitOptions {
    FitOptions {
        albedo: Albedo::Known([1.0; 3]),
        ..Default::default()
    }
}

#[test]
fn noise_error_within_the_reported_standard_errors() {
    // (c) With 1% Gaussian noise every one of the 27 errors lies within
    // 4 reported standard errors (for correct standard errors a 4-sigma
    // excursion has probability 6e-5 each, 0.2% for any of 27), and the
    // mean squared normalised error is near 1 (a chi-square with 27 degrees
    // of freedom over 27 lies in [0.4, 1.8] with probability > 99.5%), so
    // the errors are neither too small nor too large.
    let truth = grace();
    let mut chi2 = 0.0;
    let mut count = 0.0;
    for seed in [1u64, 2, 3] {
        let f = fit::fit(&noisy_samples(seed), &known_white()).unwrap();
        for j in 0..9 {
            for c in 0..3 {
                let z = (f.coeffs.c[j][c] - truth.c[j][c]) / f.std_errors.c[j][c];
                assert!(z.abs() < 4.0, "seed {seed} L{j} ch{c}: {z} standard errors");
                chi2 += z * z;
                count += 1.0;
            }
        }
    }
    let m = chi2 / count;
    eprintln!("mean squared normalised error {m}");
    assert!((0.4..1.8).contains(&m), "{m}");
}

/// Adds a specular highlight to the 2% of the pixels whose normals are
/// nearest `h`: three times the brightest pixel, as a glossy ball shows a
/// window.
fn add_highlight(s: &mut [Sample], h: [f64; 3]) -> usize {
    let peak = s.iter().flat_map(|p| p.radiance).fold(0.0f64, f64::max);
    let mut order: Vec<usize> = (0..s.len()).collect();
    let dot = |n: [f64; 3]| n[0] * h[0] + n[1] * h[1] + n[2] * h[2];
    order.sort_by(|&a, &b| dot(s[b].normal).total_cmp(&dot(s[a].normal)));
    let k = s.len() / 50;
    for &i in &order[..k] {
        s[i].radiance = s[i].radiance.map(|v| v + 3.0 * peak);
    }
    k
}

#[test]
fn robust_fit_resists_a_specular_highlight() {
    // (d) A highlight on 2% of the pixels: the robust (Huber) fit stays
    // within 2x the error of the clean fit, the plain fit does not.
    let truth = grace();
    let clean = fit::fit(&noisy_samples(7), &known_white()).unwrap();
    let e0 = clean.coeffs.rel_l2(&truth);
    let mut s = noisy_samples(7);
    add_highlight(&mut s, [0.35, 0.45, -0.82]); // on the visible side (-z)
    let plain = fit::fit(&s, &known_white()).unwrap();
    let robust = fit::fit(
        &s,
        &FitOptions {
            robust: Some(Robust::default()),
            ..known_white()
        },
    )
    .unwrap();
    let (ep, er) = (plain.coeffs.rel_l2(&truth), robust.coeffs.rel_l2(&truth));
    eprintln!(
        "clean {e0:e} plain {ep:e} robust {er:e} down {:?} iters {:?}",
        robust.residuals.downweighted, robust.residuals.iterations
    );
    assert!(er <= 2.0 * e0, "robust {er} vs clean {e0}");
    assert!(ep > 2.0 * e0, "plain {ep} vs clean {e0}");
}

#[test]
fn tikhonov_pulls_toward_the_prior() {
    let s = noisy_samples(3);
    let prior = grace().scaled(0.5);
    let reg = |lambda: f64| FitOptions {
        tikhonov: Some(Tikhonov { lambda, prior }),
        ..known_white()
    };
    let plain = fit::fit(&s, &known_white()).unwrap();
    // lambda = 0 adds rows of zeros: the plain fit, to rounding.
    let f0 = fit::fit(&s, &reg(0.0)).unwrap();
    assert!(f0.coeffs.rel_l2(&plain.coeffs) < 1e-12);
    // A huge lambda returns the prior (its weight 1e9 times the data's).
    let big = fit::fit(&s, &reg(1e9)).unwrap();
    assert!(big.coeffs.rel_l2(&prior) < 1e-6);
    // In between, the fit lies between them.
    let mid = fit::fit(&s, &reg(0.1)).unwrap();
    let (a, b) = (mid.coeffs.rel_l2(&plain.coeffs), mid.coeffs.rel_l2(&prior));
    assert!(a > 1e-3 && b > 1e-3, "{a} {b}");
}

#[test]
fn bad_input_gives_one_line_errors() {
    let data = render(lambertian(&grace(), [1.0; 3]));
    let img = ImageView::new(SIZE, SIZE, &data).unwrap();
    let pol = PixelPolicy::default();
    // An empty mask.
    let mask = vec![false; SIZE * SIZE];
    let e = fit::sphere_samples(&img, &ball(), Some(&mask), 1.0, &pol).unwrap_err();
    assert!(matches!(e, FitError::NoPixels(_)), "{e}");
    assert!(e.to_string().starts_with("no usable pixels"), "{e}");
    // Mismatched sizes: a normal image of another size.
    let normals = vec![0.0f32; 3 * 32 * 32];
    let nv = ImageView::new(32, 32, &normals).unwrap();
    let e = fit::buffer_samples(&img, &nv, None, &pol).unwrap_err();
    assert!(matches!(e, FitError::SizeMismatch { .. }), "{e}");
    // Normals not unit length (here all of length 0.5).
    let normals: Vec<f32> = (0..SIZE * SIZE).flat_map(|_| [0.0, 0.0, 0.5]).collect();
    let nv = ImageView::new(SIZE, SIZE, &normals).unwrap();
    let e = fit::buffer_samples(&img, &nv, None, &pol).unwrap_err();
    assert!(
        matches!(
            e,
            FitError::NonUnitNormals {
                count: 4096,
                first: (0, 0),
                ..
            }
        ),
        "{e}"
    );
    // A circle outside the image.
    let e = SphereGeometry::new(
        Circle {
            cx: 60.0,
            cy: 32.0,
            r: 30.0,
        },
        SphereCamera::Orthographic,
        SIZE,
        SIZE,
    )
    .unwrap_err();
    assert!(matches!(e, FitError::CircleOutside { .. }), "{e}");
    // Every pixel clipped.
    let clip = PixelPolicy {
        clip: 0.0,
        black: -1.0,
    };
    let e = fit::sphere_samples(&img, &ball(), None, 1.0, &clip).unwrap_err();
    assert!(
        matches!(e, FitError::NoPixels(x) if x.clipped > 2000),
        "{e}"
    );
    assert!(!e.to_string().contains('\n'));
}

#[test]
fn normal_buffer_of_the_ball_gives_the_same_fit() {
    // The same ball given as radiance + normal buffer (weights from the
    // equal-area bins instead of the sphere's Gauss map): an exact model,
    // so the same coefficients to 1e-6.
    let data = render(lambertian(&grace(), [1.0; 3]));
    let normals: Vec<f32> = (0..SIZE * SIZE)
        .flat_map(|i| {
            ball_normal(i % SIZE, i / SIZE)
                .map_or([0.0; 3], |n| n)
                .map(|v| v as f32)
        })
        .collect();
    let img = ImageView::new(SIZE, SIZE, &data).unwrap();
    let nv = ImageView::new(SIZE, SIZE, &normals).unwrap();
    let set = fit::buffer_samples(&img, &nv, None, &PixelPolicy::default()).unwrap();
    let f = fit::fit(&set.samples, &known_white()).unwrap();
    assert!(
        f.coeffs.rel_l2(&grace()) < 1e-6,
        "{}",
        f.coeffs.rel_l2(&grace())
    );
}

#[test]
fn a_plane_does_not_determine_the_coefficients() {
    // Every normal the same (a flat wall): only one combination is seen,
    // the fit refuses rather than inventing eight numbers...
    let s: Vec<Sample> = (0..100)
        .map(|k| Sample {
            normal: [0.0, 0.0, 1.0],
            radiance: [0.5; 3],
            weight: 1e-3,
            pixel: k,
        })
        .collect();
    let e = fit::fit(&s, &known_white()).unwrap_err();
    assert!(matches!(e, FitError::IllConditioned { .. }), "{e}");
    // ... unless regularised toward a prior, which then fills in the rest.
    let opts = FitOptions {
        tikhonov: Some(Tikhonov {
            lambda: 1e-3,
            prior: ShCoeffs::zero(),
        }),
        ..known_white()
    };
    let f = fit::fit(&s, &opts).unwrap();
    let e = irradiance(&f.coeffs, [0.0, 0.0, 1.0]);
    // The one thing seen, E(+z) = pi B, is reproduced to 1% (the
    // regularisation's small bias).
    assert!((e[0] / (PI * 0.5) - 1.0).abs() < 1e-2, "{e:?}");
}
