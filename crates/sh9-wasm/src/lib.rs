//! # sh9-wasm — the sh9 core in the browser
//!
//! wasm-bindgen bindings of the math crate [`sh9`] (built without rayon) and
//! the decoders of [`sh9_io`] for the browser viewer (`web/`, served by
//! `sh9 view`). The page runs the heavy calls (decoding, projection, the
//! exact irradiance map) in a web worker and the light ones (matrices,
//! rotation, the SH irradiance map) on its main thread.
//!
//! The crate is also an rlib that builds natively: everything is written as
//! plain Rust in [`envmap`], [`maps`] and [`rotation`] (tested with
//! `cargo test -p sh9-wasm`), and [`bindings`] only converts types at the
//! JavaScript boundary.
//!
//! Conventions are sh9's: coefficients are 27 numbers, coefficient-major
//! (`[L00.r, L00.g, L00.b, L1-1.r, ...]`), raw `L_lm` in the probe frame
//! (x right, y up, +z the centre of the angular probe).
#![forbid(unsafe_code)]

pub mod bindings;
pub mod envmap;
pub mod error;
pub mod export;
pub mod gpu;
pub mod maps;
pub mod preview;
pub mod rotation;
pub mod shaping;

pub use envmap::{DecodeOptions, EnvMap};
pub use error::ViewerError;
