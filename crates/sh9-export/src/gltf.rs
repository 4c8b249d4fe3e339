//! glTF `EXT_lights_image_based`: the `irradianceCoefficients` (9 x 3) of a
//! light, in the frame the caller chooses (default: sh9's probe frame, the
//! frame of an OpenGL-convention cube map made from the same image, which is
//! what the extension's `specularImages` use).
//!
//! The extension's text says only "spherical harmonic coefficients for
//! irradiance up to l=2" (README, Irradiance Coefficients), with no basis,
//! sign or scale. Its Status names Babylon.js as the implementation; its
//! loader (loaders/glTF/2.0/Extensions/EXT_lights_image_based.ts) does
//! `SphericalHarmonics.FromArray(irradianceCoefficients)`,
//! `scaleInPlace(intensity)`, `convertIrradianceToLambertianRadiance()`
//! (x 1/pi) and `SphericalPolynomial.FromHarmonics(..)`, which keeps those
//! harmonics; Babylon's renderer (PBRMaterial, default
//! `brdf.useSphericalHarmonics`) then evaluates them as they are, with its
//! Condon-Shortley basis (`preScaledHarmonics`, harmonicsFunctions.fx), as
//! the Lambertian outgoing radiance `E/pi`. So the array holds the
//! irradiance coefficients `E_lm = A_l L_lm` (RH2001 eq. 7), the
//! Condon-Shortley phase applied, which is what the extension's name for
//! them says. (Earlier sh9 builds wrote `pi L_lm`, which Babylon's polynomial
//! path read as E/pi but its renderer drew as the radiance; the
//! tests/engines render test found it.) Other readers may differ: the JSON
//! says so in `extras.sh9`.

use crate::convention::with_cs_phase;
use crate::frames::{generic, to_frame};
use crate::Source;
use serde_json::json;
use sh9::irradiance::irradiance_coeffs;

/// The 9 x 3 `irradianceCoefficients`: `E_lm = A_l L_lm` with the
/// Condon-Shortley phase.
pub fn coefficients(src: &Source) -> [[f64; 3]; 9] {
    with_cs_phase(&irradiance_coeffs(&to_frame(
        &src.coeffs,
        &generic(src.frame),
    )))
    .c
}

/// A glTF JSON fragment with one `EXT_lights_image_based` light holding
/// [`coefficients`], its frame, sign and scale in `extras.sh9`.
pub fn export(src: &Source) -> String {
    let f = generic(src.frame);
    let doc = json!({
        "extensions": {
            "EXT_lights_image_based": {
                "lights": [{
                    "name": src.name,
                    "intensity": 1.0,
                    "rotation": [0.0, 0.0, 0.0, 1.0],
                    "irradianceCoefficients": coefficients(src).to_vec(),
                    "extras": {
                        "sh9": {
                            "sh9_version": env!("CARGO_PKG_VERSION"),
                            "frame": f.name,
                            "frame_description": f.description,
                            "sign": "with the Condon-Shortley phase (L1-1, L11, L2-1, L21 negated relative to sh9), as Babylon.js's loader reads them",
                            "scale": "irradiance coefficients E_lm = A_l L_lm (RH2001 eq. 7; L_lm = raw radiance coefficients): Babylon's loader divides by pi and its renderer evaluates them as E/pi",
                            "missing": "specularImages and specularImageSize (required by the extension) are not produced by sh9",
                            "notes": src.notes,
                        }
                    }
                }]
            }
        }
    });
    crate::json_text(&doc)
}
