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
//! (x 1/pi), `SphericalPolynomial.FromHarmonics(..)` (x A_l K / pi, with the
//! Condon-Shortley basis). For the rendered value to be RH2001's E/pi the
//! array must therefore hold `pi * L_lm` with the Condon-Shortley phase,
//! which is what sh9 writes. Other readers may differ: the JSON says so in
//! `extras.sh9`.

use crate::convention::with_cs_phase;
use crate::frames::{generic, to_frame};
use crate::Source;
use serde_json::json;
use std::f64::consts::PI;

/// The 9 x 3 `irradianceCoefficients`.
pub fn coefficients(src: &Source) -> [[f64; 3]; 9] {
    with_cs_phase(&to_frame(&src.coeffs, &generic(src.frame)))
        .scaled(PI)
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
                            "scale": "pi * L_lm (L_lm = raw radiance coefficients): Babylon's loader divides by pi and convolves, giving E/pi",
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
