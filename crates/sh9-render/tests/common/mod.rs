//! Shared helpers of the GPU tests.
#![allow(dead_code)]

use sh9_render::*;

/// A renderer on the best adapter, or `None` when there is no adapter: a
/// `SKIP <test>: <reason>` line on stderr, or with `SH9_REQUIRE_GPU=1` a
/// failure (CI sets it after installing Mesa; sh9_testkit::gpu::skip).
pub fn renderer() -> Option<Renderer> {
    match Gpu::new(&GpuOptions::default()).and_then(Renderer::new) {
        Ok(r) => Some(r),
        Err(e) => {
            sh9_testkit::gpu::skip(&format!("no GPU renderer: {e}"));
            None
        }
    }
}

/// Grace Cathedral's nine coefficients as printed in RH2001.
pub fn grace() -> sh9::ShCoeffs {
    sh9::ShCoeffs::from_array(sh9_testkit::GRACE_TABLE)
}

/// One coefficient set to `v` (grey), all others zero.
pub fn only(name: &str, v: f64) -> sh9::ShCoeffs {
    let mut c = sh9::ShCoeffs::zero();
    c.c[sh9::basis::index_of_name(name).expect("coefficient name")] = [v; 3];
    c
}

pub fn mesh_path(rel: &str) -> std::path::PathBuf {
    sh9_testkit::mesh(rel)
}

/// Where a test may write files (`target/.../sh9-render-tests/NAME`).
pub fn out_dir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join("sh9-render-tests").join(name);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The core's Fibonacci sphere (one definition for every test).
#[allow(unused_imports)]
pub use sh9::quadrature::fibonacci_sphere as fibonacci;

/// The best adapter's device, or `None` when there is none (a SKIP line,
/// or a failure with `SH9_REQUIRE_GPU=1`, as [`renderer`]).
pub fn gpu() -> Option<Gpu> {
    match Gpu::new(&GpuOptions::default()) {
        Ok(g) => {
            eprintln!("adapter: {}", g.info);
            Some(g)
        }
        Err(e) => {
            sh9_testkit::gpu::skip(&format!("no GPU adapter: {e}"));
            None
        }
    }
}

pub fn probe_path(rel: &str) -> std::path::PathBuf {
    sh9_testkit::probe(rel)
}

/// Relative L2 distance `|a - b| / |b|` over all 27 numbers.
pub fn rel_l2(a: &sh9::ShCoeffs, b: &sh9::ShCoeffs) -> f64 {
    let (fa, fb) = (a.to_flat(), b.to_flat());
    let num: f64 = fa.iter().zip(&fb).map(|(x, y)| (x - y).powi(2)).sum();
    let den: f64 = fb.iter().map(|y| y * y).sum();
    (num / den).sqrt()
}
