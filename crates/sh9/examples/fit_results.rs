//! The RESULTS.md table of `sh9 fit` (docs/fit.md): for every shared
//! Debevec probe, a diffuse ball (albedo 1, orthographic, 128 px, radius
//! 60) rendered by the exact integral over the probe's texels (the
//! brute-force `sh9::reference`, not SH), fitted clean and with 1% Gaussian
//! noise, compared with the probe's own projection.
//!
//! Run: `bash scripts/fit_results.sh` (prints a Markdown table).

use sh9::fit::{self, Albedo, Circle, FitOptions, PixelPolicy, SphereCamera, SphereGeometry};
use sh9::metrics::{luminance, total_intensity};
use sh9::{irradiance, ImageView, ShCoeffs};
use std::f64::consts::PI;

const SIZE: usize = 128;
const R: f64 = 60.0;

/// Reduction factors of the seven shared probes (sh9_testkit::probes::DEBEVEC
/// order).
const FACTORS: [usize; 7] = [10, 8, 8, 8, 4, 10, 8];

/// Max and mean over `normals` of |E_a - E_b| / Phi (luminance).
fn irr_err(a: &ShCoeffs, b: &ShCoeffs, normals: &[[f64; 3]], phi: f64) -> (f64, f64) {
    let d: Vec<f64> = normals
        .iter()
        .map(|n| (luminance(irradiance(a, *n)) - luminance(irradiance(b, *n))).abs() / phi)
        .collect();
    (
        d.iter().copied().fold(0.0, f64::max),
        d.iter().sum::<f64>() / d.len() as f64,
    )
}

fn main() {
    let geom = SphereGeometry::new(
        Circle {
            cx: 64.0,
            cy: 64.0,
            r: R,
        },
        SphereCamera::Orthographic,
        SIZE,
        SIZE,
    )
    .unwrap();
    let sphere = sh9::quadrature::fibonacci_sphere(4000);
    println!("| probe (reduced map) | pixels | condition | coeff. error clean | E error max / mean, visible, clean | coeff. error 1% noise | E error max / mean, visible, noise | noise: max \\|error\\| / std. error | SH error max (visible) | E error max, whole sphere, clean |");
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for ((rel, kind), factor) in sh9_testkit::probes::DEBEVEC.into_iter().zip(FACTORS) {
        let (img, layout) = sh9_testkit::probes::small(rel, kind, factor).expect(rel);
        let view = ImageView::new(img.width, img.height, &img.data).unwrap();
        let proj = sh9::project(&view, &layout).unwrap();
        let texels = sh9::reference::Texels::<f64>::from_image(&view, &layout).unwrap();
        let mut normals = vec![[0.0, 0.0, 1.0]; SIZE * SIZE];
        for (i, n) in normals.iter_mut().enumerate() {
            if let Some(m) = geom.normal_at((i % SIZE) as f64 + 0.5, (i / SIZE) as f64 + 0.5) {
                *n = m;
            }
        }
        let e = sh9::reference::irradiance_at(&texels, &normals);
        let data: Vec<f32> = e.iter().flat_map(|v| v.map(|x| (x / PI) as f32)).collect();
        let iv = ImageView::new(SIZE, SIZE, &data).unwrap();
        let set = fit::sphere_samples(&iv, &geom, None, 1.0, &PixelPolicy::default()).unwrap();
        let opts = FitOptions {
            albedo: Albedo::Known([1.0; 3]),
            ..Default::default()
        };
        let clean = fit::fit(&set.samples, &opts).unwrap();
        let mut noisy = set.samples.clone();
        sh9_testkit::noise::add_noise(&mut noisy, 0.01, 42);
        let nf = fit::fit(&noisy, &opts).unwrap();
        let phi = total_intensity(&proj)[3];
        let vis: Vec<[f64; 3]> = set.samples.iter().map(|s| s.normal).collect();
        let (cm, ca) = irr_err(&clean.coeffs, &proj, &vis, phi);
        let (nm, na) = irr_err(&nf.coeffs, &proj, &vis, phi);
        let sh_err = set
            .samples
            .iter()
            .map(|s| (luminance(irradiance(&proj, s.normal)) - luminance(e[s.pixel])).abs() / phi)
            .fold(0.0, f64::max);
        let (whole, _) = irr_err(&clean.coeffs, &proj, &sphere, phi);
        let z = (0..9)
            .flat_map(|j| (0..3).map(move |c| (j, c)))
            .map(|(j, c)| {
                ((nf.coeffs.c[j][c] - clean.coeffs.c[j][c]) / nf.std_errors.c[j][c]).abs()
            })
            .fold(0.0, f64::max);
        println!(
            "| {rel} ({}x{}) | {} | {:.1} | {:.1}% | {:.2}% / {:.2}% | {:.1}% | {:.2}% / {:.2}% | {:.2} | {:.2}% | {:.1}% |",
            img.width, img.height, clean.used, clean.conditioning.condition,
            100.0 * clean.coeffs.rel_l2(&proj), 100.0 * cm, 100.0 * ca,
            100.0 * nf.coeffs.rel_l2(&proj), 100.0 * nm, 100.0 * na, z, 100.0 * sh_err, 100.0 * whole
        );
    }
}
