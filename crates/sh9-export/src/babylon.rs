//! Babylon.js: `SphericalHarmonics` and `SphericalPolynomial` (Maths/
//! sphericalPolynomial.ts), in the convention Babylon's own pipeline writes
//! them (`CubeMapToSphericalPolynomialTools`, used by `HDRCubeTexture` and
//! `.env` files) and its renderer reads them.
//!
//! - Babylon's harmonics basis carries the Condon-Shortley phase
//!   (`SH3ylmBasisConstants = [sqrt(1/4pi), -sqrt(3/4pi), sqrt(3/4pi),
//!   -sqrt(3/4pi), sqrt(15/4pi), -sqrt(15/4pi), sqrt(5/16pi), -sqrt(15/4pi),
//!   sqrt(15/16pi)]`), so `l1_1, l11, l2_1, l21` are sh9's negated.
//! - The renderer: PBRMaterial's default (`brdf.useSphericalHarmonics`)
//!   uploads `texture.sphericalPolynomial.preScaledHarmonics` and its shader
//!   (`computeEnvironmentIrradiance`, harmonicsFunctions.fx) sums them times
//!   the basis, as the Lambertian outgoing radiance for albedo 1, `E/pi`.
//!   Those harmonics are the ones a polynomial was built from
//!   (`FromHarmonics` keeps them) or, for a polynomial from `FromArray`,
//!   `SphericalHarmonics.FromPolynomial` of it (six-digit constants).
//! - So `sphericalHarmonics` holds the harmonics of `E/pi`,
//!   `A_l L_lm / pi` (RH2001 eq. 7 divided by pi: what Babylon's pipeline
//!   holds after `convertIncidentRadianceToIrradiance` and
//!   `convertIrradianceToLambertianRadiance`), and `sphericalPolynomial`
//!   holds `FromHarmonics` of them (exact constants `A_l K / pi` where
//!   Babylon has six digits, and `pi 0.282095 = 0.886227` where Babylon
//!   writes 0.886277), so that `FromPolynomial` gives them back.
//! - Caveat (Babylon's, measured in tests/engines): the polynomial itself,
//!   evaluated as `ZZ + X x + ... + ZX zx` (the shader path used with
//!   `brdf.useSphericalHarmonics = false`), applies the cosine lobe a second
//!   time. Babylon's own textures behave the same way there; sh9's export is
//!   a drop-in for what Babylon computes from the same map.

use crate::convention::{poly_coeffs, with_cs_phase};
use crate::frames::{to_frame, BABYLON};
use crate::Source;
use serde_json::json;
use sh9::irradiance::irradiance_coeffs;
use std::f64::consts::PI;

/// The harmonics of `E/pi`, `A_l L_lm / pi` (sh9's sign; Babylon's needs
/// [`with_cs_phase`]).
pub fn lambertian(c: &sh9::ShCoeffs) -> sh9::ShCoeffs {
    irradiance_coeffs(c).scaled(1.0 / PI)
}

/// The nine polynomial coefficients `x, y, z, xx, yy, zz, yz, zx, xy`
/// (Babylon `SphericalPolynomial.FromArray` order) that Babylon's
/// `FromHarmonics` makes of harmonics `h` given in sh9's sign:
/// the polynomial of `sum A_l h_lm Y_lm / pi`. Called with
/// [`lambertian`]`(c)` for the export; with `c` itself it is the exact
/// polynomial of `E/pi`.
pub fn polynomial(h: &sh9::ShCoeffs) -> [[f64; 3]; 9] {
    // f = A_l K_i h_i / pi; spread the constant f0 - f6 over x^2+y^2+z^2 = 1.
    let f = poly_coeffs(h, 1.0 / PI);
    std::array::from_fn(|k| {
        std::array::from_fn(|ch| {
            let g = |i: usize| f[i][ch];
            match k {
                0 => g(3),
                1 => g(1),
                2 => g(2),
                3 => g(0) - g(6) + g(8),
                4 => g(0) - g(6) - g(8),
                5 => g(0) + 2.0 * g(6),
                6 => g(5),
                7 => g(7),
                _ => g(4),
            }
        })
    })
}

/// The `sh9.babylon/1` JSON document of `src` (see the module
/// documentation), ending with a newline.
pub fn export(src: &Source) -> String {
    let c = to_frame(&src.coeffs, &BABYLON);
    let lamb = lambertian(&c);
    let harm = with_cs_phase(&lamb);
    let doc = json!({
        "format": "sh9.babylon/1",
        "sh9_version": env!("CARGO_PKG_VERSION"),
        "source": src.name,
        "usage": "texture.sphericalPolynomial = BABYLON.SphericalPolynomial.FromArray(doc.sphericalPolynomial.values)",
        "frame": BABYLON.name,
        "frame_description": BABYLON.description,
        "sphericalHarmonics": {
            "class": "BABYLON.SphericalHarmonics (SphericalHarmonics.FromArray)",
            "order": ["l00", "l1_1", "l10", "l11", "l2_2", "l2_1", "l20", "l21", "l22"],
            "sign": "with the Condon-Shortley phase, as Babylon's SH3ylmBasisConstants: l1_1, l11, l2_1, l21 are sh9's L1-1, L11, L2-1, L21 negated",
            "scale": "A_l L_lm / pi, the harmonics of E/pi (as Babylon's pipeline holds them after convertIncidentRadianceToIrradiance and convertIrradianceToLambertianRadiance): Babylon's renderer sums them times its basis as the Lambertian outgoing radiance for albedo 1",
            "values": harm.c.to_vec(),
        },
        "sphericalPolynomial": {
            "class": "BABYLON.SphericalPolynomial (SphericalPolynomial.FromArray)",
            "order": ["x", "y", "z", "xx", "yy", "zz", "yz", "zx", "xy"],
            "sign": "plain monomial coefficients (no basis, no sign convention)",
            "scale": "SphericalPolynomial.FromHarmonics of sphericalHarmonics (exact constants), as Babylon's own pipeline writes it: the renderer's default path (brdf.useSphericalHarmonics) turns it back into those harmonics and draws E/pi; evaluated as a polynomial (useSphericalHarmonics = false) it applies the cosine lobe a second time, as Babylon does with its own textures",
            "values": polynomial(&lamb).to_vec(),
        },
        "notes": src.notes,
    });
    crate::json_text(&doc)
}
