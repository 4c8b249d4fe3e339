//! Test support shared by sh9's crates (a dev-dependency only; never
//! published): where the shared probes are, RH2001's Grace Cathedral table,
//! the `sh9` subprocess helpers of the CLI tests, small probes and
//! deterministic noise for the fit tests, and the visible SKIP line of GPU
//! tests. Fibonacci-sphere directions are the core's
//! (`sh9::sphere::fibonacci`), which library code uses too.
#![forbid(unsafe_code)]

pub mod cli;
pub mod gpu;
pub mod noise;
pub mod paths;
pub mod probes;

pub use paths::{mesh, probe, probe_str, shared};

/// RH2001's Grace Cathedral coefficients (the paper's table 1: L00, L1-1,
/// L10, L11, L2-2, L2-1, L20, L21, L22; RGB), as printed, two decimals.
pub const GRACE_TABLE: [[f64; 3]; 9] = [
    [0.79, 0.44, 0.54],
    [0.39, 0.35, 0.60],
    [-0.34, -0.18, -0.27],
    [-0.29, -0.06, 0.01],
    [-0.11, -0.05, -0.12],
    [-0.26, -0.22, -0.47],
    [-0.16, -0.09, -0.15],
    [0.56, 0.21, 0.14],
    [0.21, -0.05, -0.30],
];

/// [`GRACE_TABLE`] as coefficients (any plausible lighting where a test
/// needs one; the paper's units where it tests against the paper).
pub fn grace() -> sh9::ShCoeffs {
    sh9::ShCoeffs::from_array(GRACE_TABLE)
}
