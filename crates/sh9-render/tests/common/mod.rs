//! Shared helpers of the GPU tests.
#![allow(dead_code)]

use sh9_render::*;

/// A renderer on the best adapter, or `None` (test skipped, reason printed)
/// when there is no adapter. With `SH9_REQUIRE_GPU=1` a missing adapter
/// fails the test instead (CI sets it after installing Mesa).
pub fn renderer() -> Option<Renderer> {
    match Gpu::new(&GpuOptions::default()).and_then(Renderer::new) {
        Ok(r) => Some(r),
        Err(e) => {
            if std::env::var("SH9_REQUIRE_GPU").is_ok_and(|v| v == "1") {
                panic!("SH9_REQUIRE_GPU=1 but no GPU renderer: {e}");
            }
            eprintln!("SKIPPED (no GPU adapter): {e}");
            None
        }
    }
}

/// Grace Cathedral's nine coefficients as printed in RH2001.
pub fn grace() -> sh9::ShCoeffs {
    sh9::ShCoeffs::from_array([
        [0.79, 0.44, 0.54],
        [0.39, 0.35, 0.60],
        [-0.34, -0.18, -0.27],
        [-0.29, -0.06, 0.01],
        [-0.11, -0.05, -0.12],
        [-0.26, -0.22, -0.47],
        [-0.16, -0.09, -0.15],
        [0.56, 0.21, 0.14],
        [0.21, -0.05, -0.30],
    ])
}

/// One coefficient set to `v` (grey), all others zero.
pub fn only(name: &str, v: f64) -> sh9::ShCoeffs {
    let mut c = sh9::ShCoeffs::zero();
    c.c[sh9::basis::index_of_name(name).expect("coefficient name")] = [v; 3];
    c
}

pub fn mesh_path(rel: &str) -> std::path::PathBuf {
    std::path::PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/meshes/"
    ))
    .join(rel)
}

/// Where a test may write files (`target/.../sh9-render-tests/NAME`).
pub fn out_dir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join("sh9-render-tests").join(name);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Fibonacci-sphere directions.
pub fn fibonacci(n: usize) -> Vec<[f64; 3]> {
    (0..n)
        .map(|k| {
            let z = 1.0 - 2.0 * (k as f64 + 0.5) / n as f64;
            let r = (1.0 - z * z).sqrt();
            let phi = k as f64 * std::f64::consts::PI * (3.0 - 5f64.sqrt());
            [r * phi.cos(), r * phi.sin(), z]
        })
        .collect()
}

/// The best adapter's device, or `None` (skipped, reason printed) when there
/// is none; with `SH9_REQUIRE_GPU=1` a missing adapter fails the test.
pub fn gpu() -> Option<Gpu> {
    match Gpu::new(&GpuOptions::default()) {
        Ok(g) => {
            eprintln!("adapter: {}", g.info);
            Some(g)
        }
        Err(e) => {
            if std::env::var("SH9_REQUIRE_GPU").is_ok_and(|v| v == "1") {
                panic!("SH9_REQUIRE_GPU=1 but no GPU adapter: {e}");
            }
            eprintln!("SKIPPED (no GPU adapter): {e}");
            None
        }
    }
}

pub fn probe_path(rel: &str) -> std::path::PathBuf {
    std::path::PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/probes/"
    ))
    .join(rel)
}

/// Relative L2 distance `|a - b| / |b|` over all 27 numbers.
pub fn rel_l2(a: &sh9::ShCoeffs, b: &sh9::ShCoeffs) -> f64 {
    let (fa, fb) = (a.to_flat(), b.to_flat());
    let num: f64 = fa.iter().zip(&fb).map(|(x, y)| (x - y).powi(2)).sum();
    let den: f64 = fb.iter().map(|y| y * y).sum();
    (num / den).sqrt()
}
