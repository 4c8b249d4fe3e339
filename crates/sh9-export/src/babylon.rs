//! Babylon.js: `SphericalHarmonics` and `SphericalPolynomial` (Maths/
//! sphericalPolynomial.ts), as Babylon reads them.
//!
//! - Babylon's harmonics basis carries the Condon-Shortley phase
//!   (`SH3ylmBasisConstants = [sqrt(1/4pi), -sqrt(3/4pi), sqrt(3/4pi),
//!   -sqrt(3/4pi), sqrt(15/4pi), -sqrt(15/4pi), sqrt(5/16pi), -sqrt(15/4pi),
//!   sqrt(15/16pi)]`), so `l1_1, l11, l2_1, l21` are sh9's negated.
//! - `sphericalHarmonics` holds raw incident radiance `L_lm`: the input of
//!   `SphericalPolynomial.FromHarmonics`, which multiplies by the cosine-lobe
//!   factors and 1/pi (`1.02333 = (2pi/3) 0.488603`, `0.886277` [sic: pi *
//!   0.282095 = 0.886227, a 5.6e-5 relative slip in Babylon's constant], ...
//!   then `scaleInPlace(1/pi)`).
//! - `sphericalPolynomial` holds the exact polynomial of `E / pi` in
//!   `FromArray` order `x, y, z, xx, yy, zz, yz, zx, xy`: the shader
//!   (`computeEnvironmentIrradiance`, harmonicsFunctions.fx) returns
//!   `ZZ + X x + Y y + Z z + (XX-ZZ) x^2 + (YY-ZZ) y^2 + XY xy + YZ yz + ZX zx`,
//!   the Lambertian outgoing radiance for albedo 1, which Babylon multiplies
//!   by the surface albedo.

use crate::convention::{poly_coeffs, with_cs_phase};
use crate::frames::{to_frame, BABYLON};
use crate::Source;
use serde_json::json;
use std::f64::consts::PI;

/// The nine polynomial coefficients `x, y, z, xx, yy, zz, yz, zx, xy` of
/// `E(n)/pi` (Babylon `SphericalPolynomial.FromArray` order).
pub fn polynomial(c: &sh9::ShCoeffs) -> [[f64; 3]; 9] {
    // f = A_l K_i L_i / pi; spread the constant f0 - f6 over x^2+y^2+z^2 = 1.
    let f = poly_coeffs(c, 1.0 / PI);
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
    let harm = with_cs_phase(&c);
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
            "scale": "raw incident radiance L_lm (input radiance x sr): the input of SphericalPolynomial.FromHarmonics, which applies the cosine lobe and 1/pi",
            "values": harm.c.to_vec(),
        },
        "sphericalPolynomial": {
            "class": "BABYLON.SphericalPolynomial (SphericalPolynomial.FromArray)",
            "order": ["x", "y", "z", "xx", "yy", "zz", "yz", "zx", "xy"],
            "sign": "plain monomial coefficients (no basis, no sign convention)",
            "scale": "E/pi: computeEnvironmentIrradiance(n) of this polynomial is the Lambertian outgoing radiance for albedo 1 (Babylon multiplies by the albedo)",
            "values": polynomial(&c).to_vec(),
        },
        "notes": src.notes,
    });
    crate::json_text(&doc)
}
