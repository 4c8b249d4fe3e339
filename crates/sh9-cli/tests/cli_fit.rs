//! `sh9 fit` end to end: a perspective ball rendered with `sh9 render`'s
//! camera rays fitted back, an 8-bit sRGB ball, the output forms, and one
//! test per bad input (one line on stderr naming the file, exit status).

use serde_json::Value;
use sh9::ShCoeffs;
use sh9_testkit::cli::run;
use sh9_testkit::cli::Out;
use std::f64::consts::PI;
use std::path::Path;

fn grace() -> ShCoeffs {
    // RH2001's Grace Cathedral table.
    ShCoeffs::from_array(sh9_testkit::GRACE_TABLE)
}

const ALBEDO: [f64; 3] = [0.8, 0.6, 0.4];

fn coeffs_of(doc: &Value) -> ShCoeffs {
    let rows = doc["coefficients"].as_array().unwrap();
    ShCoeffs::from_array(std::array::from_fn(|j| {
        std::array::from_fn(|c| rows[j][c].as_f64().unwrap())
    }))
}

/// A unit ball at distance 4 on the axis of a 40-degree pinhole camera
/// (sh9 render's default camera: `Camera::ray`, the rasteriser's rays; the
/// visible side faces the probe's -z), its
/// radiance `albedo / pi * E(n)` in linear float, black around it. Returns
/// the image and the outline's radius in pixels: `tan(asin(1/4)) /
/// tan(20 deg) * H/2`.
#[cfg(feature = "gpu")]
fn perspective_ball(size: usize) -> (sh9_io::Image, f64) {
    use sh9_render::camera::Camera;
    use sh9_render::cpu_ref::intersect;
    let d = 4.0;
    let cam = Camera {
        eye: [0.0, 0.0, d],
        target: [0.0; 3],
        right: [1.0, 0.0, 0.0],
        up: [0.0, 1.0, 0.0],
        forward: [0.0, 0.0, -1.0],
        fov_y_deg: 40.0,
        aspect: 1.0,
        near: 0.1,
        far: 10.0,
    };
    let mut img = sh9_io::Image::new(size, size);
    for y in 0..size {
        for x in 0..size {
            let ray = cam.ray(x as f64, y as f64, size as u32, size as u32);
            if let Some(t) = intersect(cam.eye, ray, [0.0; 3], 1.0) {
                let p = [ray[0] * t, ray[1] * t, d + ray[2] * t];
                // The scene's normal in the probe frame (README,
                // "Rendering frame": X, Y, Z -> x, y, -z).
                let e = sh9::irradiance(&grace(), [p[0], p[1], -p[2]]);
                img.set(
                    x,
                    y,
                    std::array::from_fn(|c| (ALBEDO[c] * e[c] / PI) as f32),
                );
            }
        }
    }
    let alpha = (1.0f64 / d).asin();
    let r = alpha.tan() / 20f64.to_radians().tan() * size as f64 / 2.0;
    (img, r)
}

fn save(img: &sh9_io::Image, path: &Path) {
    sh9_io::save(path, img, &sh9_io::SaveOptions::default()).unwrap();
}

// sh9-render (the camera) is built with the default feature `gpu`.
#[cfg(feature = "gpu")]
#[test]
fn perspective_ball_is_fitted_back() {
    // (a) Known coefficients, sh9 render's camera, fitted back within 1e-6
    // relative (the float image's rounding, 6e-8 per pixel, is all there is).
    let dir = tempfile::tempdir().unwrap();
    let (img, r) = perspective_ball(96);
    let p = dir.path().join("ball.pfm");
    save(&img, &p);
    let circle = format!("48,48,{r}");
    let o = run(&[
        "fit",
        "--sphere",
        p.to_str().unwrap(),
        "--fov",
        "40",
        "--circle",
        &circle,
        "--albedo",
        "0.8,0.6,0.4",
        "--json",
    ]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    let doc: Value = serde_json::from_str(&o.stdout).unwrap();
    let err = coeffs_of(&doc).rel_l2(&grace());
    assert!(err < 1e-6, "relative error {err:e}");
    assert_eq!(doc["schema"], "sh9.coeffs/1");
    assert_eq!(doc["fitted"], true);
    assert_eq!(doc["fit"]["albedo"]["known"], true);
    assert_eq!(doc["fit"]["standard_errors"].as_array().unwrap().len(), 9);
    assert!(doc["fit"]["condition_number"].as_f64().unwrap() > 1.0);
    assert_eq!(doc["fit"]["singular_vectors"].as_array().unwrap().len(), 9);
}

/// The orthographic ball (centre 32,32, radius 30 of 64) as 8-bit sRGB.
fn srgb_ball() -> sh9_io::Image {
    let mut img = sh9_io::Image::new(64, 64);
    for y in 0..64 {
        for x in 0..64 {
            let (u, v) = (
                (x as f64 + 0.5 - 32.0) / 30.0,
                -(y as f64 + 0.5 - 32.0) / 30.0,
            );
            let zz = 1.0 - u * u - v * v;
            if zz > 0.0 {
                // The visible side faces the probe's -z (sh9 render's view).
                let e = sh9::irradiance(&grace(), [u, v, -zz.sqrt()]);
                // Scaled by 1/2 so that no pixel reaches 255 (clipped).
                img.set(
                    x,
                    y,
                    std::array::from_fn(|c| (0.5 * ALBEDO[c] * e[c] / PI) as f32),
                );
            }
        }
    }
    img
}

#[test]
fn srgb_8bit_ball_is_linearised_with_a_warning() {
    // (e) An 8-bit sRGB PNG: linearised, with a warning. Quantisation to
    // 8 bits (steps of up to 1.3% of a dark pixel's linear value,
    // averaging out over ~2800 pixels) leaves a few tenths of a percent:
    // the bound 1% relative has margin, the float image gives < 1e-6.
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("ball.png");
    save(&srgb_ball(), &p);
    let o = run(&[
        "fit",
        "--sphere",
        p.to_str().unwrap(),
        "--albedo",
        "0.8,0.6,0.4",
        "--json",
    ]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    assert!(o.stderr.contains("linearised"), "{}", o.stderr);
    let doc: Value = serde_json::from_str(&o.stdout).unwrap();
    let err = coeffs_of(&doc).rel_l2(&grace().scaled(0.5));
    eprintln!("8-bit relative error {err}");
    assert!(err < 1e-2, "relative error {err}");
    assert_eq!(doc["fit"]["pixels"]["clip_level"], 1.0);
}

#[test]
fn table_export_and_figure() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("ball.pfm");
    save(&srgb_ball(), &p);
    let s = p.to_str().unwrap();
    let o = run(&["fit", "--sphere", s]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    assert!(
        o.stdout.contains("Standard errors") && o.stdout.contains("condition number"),
        "{}",
        o.stdout
    );
    let o = run(&["fit", "--sphere", s, "--format", "threejs"]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    assert!(o.stdout.contains("fitted by sh9 fit"), "{}", o.stdout);
    let fig = dir.path().join("fig.png");
    let o = run(&[
        "fit",
        "--sphere",
        s,
        "--robust",
        "--figure",
        fig.to_str().unwrap(),
    ]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    let png = sh9_io::load(&fig).unwrap().image;
    assert!(png.width > 3 * 64 && png.height > 64);
}

fn one_line(o: &Out, code: i32, needle: &str) {
    assert_eq!(o.code, code, "{}", o.stderr);
    assert_eq!(o.stderr.trim_end().lines().count(), 1, "{}", o.stderr);
    assert!(o.stderr.contains(needle), "{needle} not in {}", o.stderr);
}

#[test]
fn bad_inputs() {
    // (f) Each a clear one-line error naming the file; exit 1 when the
    // input is wrong, 2 when the command line is.
    let dir = tempfile::tempdir().unwrap();
    let ball = dir.path().join("ball.pfm");
    save(&srgb_ball(), &ball);
    let b = ball.to_str().unwrap();
    // No pixels in the mask.
    let mask = dir.path().join("mask.png");
    save(&sh9_io::Image::new(64, 64), &mask);
    one_line(
        &run(&[
            "fit",
            "--sphere",
            b,
            "--circle",
            "32,32,30",
            "--mask",
            mask.to_str().unwrap(),
        ]),
        1,
        "no usable pixels",
    );
    // Mismatched sizes.
    let small = dir.path().join("small.pfm");
    save(&sh9_io::Image::new(32, 32), &small);
    one_line(
        &run(&["fit", "--radiance", b, "--normals", small.to_str().unwrap()]),
        1,
        "small.pfm: the normal image is 32x32",
    );
    one_line(
        &run(&["fit", "--sphere", b, "--mask", small.to_str().unwrap()]),
        1,
        "small.pfm: the mask is 32x32",
    );
    // Normals not unit length.
    let mut n = sh9_io::Image::new(64, 64);
    for p in n.data.chunks_exact_mut(3) {
        p.copy_from_slice(&[0.5, 0.5, 0.5]);
    }
    let np = dir.path().join("n.pfm");
    save(&n, &np);
    one_line(
        &run(&["fit", "--radiance", b, "--normals", np.to_str().unwrap()]),
        1,
        "n.pfm: 4096 normal(s) are not unit length",
    );
    // A circle outside the image.
    one_line(
        &run(&["fit", "--sphere", b, "--circle", "60,32,30"]),
        1,
        "does not lie inside the 64x64 image",
    );
    // Usage errors: a malformed circle, an albedo out of range, both inputs.
    one_line(
        &run(&["fit", "--sphere", b, "--circle", "1,2"]),
        2,
        "--circle",
    );
    one_line(
        &run(&["fit", "--sphere", b, "--albedo", "0,1,1"]),
        2,
        "--albedo",
    );
    assert_eq!(
        run(&["fit", "--sphere", b, "--radiance", b, "--normals", b]).code,
        2
    );
    // A black image: nothing to find a ball in.
    let black = dir.path().join("black.pfm");
    save(&sh9_io::Image::new(64, 64), &black);
    one_line(
        &run(&["fit", "--sphere", black.to_str().unwrap()]),
        1,
        "black.pfm: no ball found",
    );
}
