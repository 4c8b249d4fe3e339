//! # sh9 — the math core
//!
//! Ramamoorthi & Hanrahan, "An Efficient Representation for Irradiance
//! Environment Maps", SIGGRAPH 2001 (RH2001): the irradiance a distant
//! environment casts on a Lambertian surface is, to within a few percent, a
//! function of just nine spherical-harmonic coefficients per colour channel.
//!
//! This crate holds the mathematics and nothing else (no file, GPU or
//! terminal I/O): the basis ([`basis`]), environment-map layouts with exact
//! texel solid angles ([`layout`]), the projection ([`project`]), irradiance
//! by the nine-term sum and by the 4x4 quadratic form ([`irradiance`](mod@irradiance)).
//!
//! ## Conventions (see the README's Conventions section)
//! - Frame: the RH2001 / Debevec light-probe frame — x right, y up, +z the
//!   centre of an angular light probe. See [`frame`] for conversions.
//! - Order `L00, L1-1, L10, L11, L2-2, L2-1, L20, L21, L22`, real SH without
//!   the Condon-Shortley phase, orthonormal on the sphere.
//! - Projected values are raw `L_lm = integral L(w) Y_lm(w) dw`.
#![forbid(unsafe_code)]
#![warn(missing_docs)]
#![warn(clippy::missing_errors_doc, clippy::missing_panics_doc)]

pub mod basis;
pub mod coeffs;
pub mod error;
pub mod fit;
pub mod frame;
pub mod gpu_tables;
pub mod image;
pub mod irradiance;
pub mod irrmap;
pub mod layout;
pub mod metrics;
pub mod projection;
pub mod quadrature;
pub mod reference;
pub mod ringing;
pub mod rotation;
pub mod sh;
pub mod window;

pub use coeffs::ShCoeffs;
pub use error::Error;
pub use frame::Frame;
pub use image::ImageView;
pub use irradiance::{irradiance, matrices, Mat4};
pub use layout::{EnvLayout, Layout, LayoutKind};
pub use projection::{project, project_samples, Accumulator};
