//! Lighting from a picture of a diffuse object: the nine coefficients per
//! channel recovered from the radiance of a convex Lambertian surface of
//! known shape (Ramamoorthi & Hanrahan, "On the relationship between
//! radiance and irradiance: determining the illumination from images of a
//! convex Lambertian object", JOSA A 18(10), 2001 — the companion of the
//! SIGGRAPH paper this crate implements).
//!
//! Model: a pixel seeing the surface at unit normal `n` has radiance
//!
//! `B(n) = rho / pi * E(n) = rho / pi * sum_lm A_l L_lm Y_lm(n)`
//!
//! (RH2001 eq. 7-8, [`crate::irradiance`](mod@crate::irradiance)), linear in the 27 unknowns
//! `L_lm` (nine per channel). The estimator is weighted linear least
//! squares, each pixel weighted by the solid angle of normals it covers
//! ([`samples`]), solved by QR ([`linalg`]); options: a Huber robust fit by
//! iteratively reweighted least squares ([`robust`]), Tikhonov
//! regularisation toward zero or a prior, a known albedo or an overall scale.
//! The result carries the residual statistics, the singular values and
//! vectors of the design (which combinations the normals determine poorly),
//! and a standard error per coefficient. No I/O: the images come in as
//! [`crate::ImageView`]s, masks as `&[bool]`.
//!
//! Frame: the coefficients are in the frame of the normals. For a sphere
//! ([`sphere`]) that is sh9's probe frame as `sh9 render`'s default camera
//! sees it: x right, y up on the image, +z the direction the camera looks
//! (the ball's visible side faces -z).

mod error;
mod estimate;
pub mod linalg;
pub mod robust;
pub mod samples;
pub mod sphere;

pub use error::{Exclusions, FitError};
pub use estimate::{fit, Conditioning, Fit, Residuals};
pub use samples::{buffer_samples, sphere_samples, PixelPolicy, Sample, SampleSet};
pub use sphere::{circle_from_image, circle_from_mask, Circle, SphereCamera, SphereGeometry};

use crate::coeffs::ShCoeffs;

/// What is known of the surface's reflectance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Albedo {
    /// Linear albedo per channel, each in (0, 1].
    Known([f64; 3]),
    /// Unknown: the fit reports the lighting a white (albedo 1) surface
    /// would need; the true lighting is these coefficients divided by the
    /// albedo, channel by channel (an overall scale per channel).
    Unknown,
}

impl Albedo {
    /// The albedo the model uses (1 when unknown).
    pub fn values(&self) -> [f64; 3] {
        match self {
            Albedo::Known(a) => *a,
            Albedo::Unknown => [1.0; 3],
        }
    }
}

/// Huber's robust loss (Huber 1964): residuals up to `k` times the robust
/// scale count squared, larger ones linearly, so a specular highlight or an
/// occluder pulls on the fit with a bounded force.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Robust {
    /// The tuning constant in units of the residual scale; 1.345 gives 95%
    /// asymptotic efficiency on Gaussian noise, the usual choice.
    pub k: f64,
}

impl Default for Robust {
    fn default() -> Self {
        Self { k: 1.345 }
    }
}

/// Tikhonov regularisation: minimise
/// `sum w_i (B_i - x_i . L)^2 + lambda * t * |L - prior|^2`, with
/// `t = trace(X^T W X) / 9` (the mean squared singular value of the design),
/// so `lambda` is dimensionless: 1e-3 damps directions the normals determine
/// a thousand times worse than average and leaves the others alone.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tikhonov {
    /// Dimensionless strength (0 leaves the fit unregularised).
    pub lambda: f64,
    /// Raw L_lm to shrink toward ([`ShCoeffs::zero`] for "toward zero").
    pub prior: ShCoeffs,
}

/// How to fit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FitOptions {
    /// The surface's albedo, or the choice to fit the lighting of a white one.
    pub albedo: Albedo,
    /// Huber reweighting of outliers, or plain least squares (`None`).
    pub robust: Option<Robust>,
    /// Regularisation toward a prior, or none.
    pub tikhonov: Option<Tikhonov>,
    /// Refuse an unregularised fit whose condition number exceeds this.
    pub max_condition: f64,
}

impl Default for FitOptions {
    fn default() -> Self {
        Self {
            albedo: Albedo::Unknown,
            robust: None,
            tikhonov: None,
            // A hemisphere of normals gives about 6 (docs/fit.md); 1e6
            // means a cone of normals so narrow that a part in a million
            // of noise would swamp some combination.
            max_condition: 1e6,
        }
    }
}

impl FitOptions {
    /// Checks the parameters' ranges.
    ///
    /// # Errors
    /// [`FitError::BadParameter`] for an albedo outside (0, 1] ("albedo"),
    /// a robust `k` that is not a positive number ("robust k"), or a
    /// negative or non-finite Tikhonov `lambda` or prior ("lambda").
    pub fn validate(&self) -> Result<(), FitError> {
        if let Albedo::Known(a) = self.albedo {
            if a.iter().any(|&v| !(v.is_finite() && v > 0.0 && v <= 1.0)) {
                return Err(FitError::BadParameter {
                    name: "albedo",
                    reason: format!("{a:?}: expected three numbers in (0, 1]"),
                });
            }
        }
        if let Some(r) = self.robust {
            if !(r.k.is_finite() && r.k > 0.0) {
                return Err(FitError::BadParameter {
                    name: "robust k",
                    reason: format!("{}: expected a positive number", r.k),
                });
            }
        }
        if let Some(t) = self.tikhonov {
            if !(t.lambda.is_finite() && t.lambda >= 0.0 && t.prior.is_finite()) {
                return Err(FitError::BadParameter {
                    name: "lambda",
                    reason: format!(
                        "{}: expected a finite number >= 0 and a finite prior",
                        t.lambda
                    ),
                });
            }
        }
        Ok(())
    }
}
