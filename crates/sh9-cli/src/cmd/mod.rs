//! One module per subcommand; each has an `Args` struct and `run`.
pub mod bench;
pub mod bench_irr;
pub mod coeffs;
pub mod coeffs_gpu;
pub mod compare;
pub mod eval;
pub mod export;
#[cfg(feature = "gpu")]
pub mod figures;
pub mod fit;
pub mod fit_output;
pub mod irradiance;
#[cfg(not(feature = "gpu"))]
pub mod no_gpu;
#[cfg(feature = "gpu")]
pub mod render;
pub mod view;
