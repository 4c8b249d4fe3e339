//! The three 4x4 irradiance matrices of RH2001 eq. 12 (one per channel),
//! row-major, with `E(n) = (x, y, z, 1) M (x, y, z, 1)^T` for a unit normal
//! in the chosen frame.

use crate::frames::{generic, to_frame};
use crate::Source;
use serde_json::json;

/// The `sh9.matrix/1` JSON document: the R, G and B matrices of E in
/// `src.frame`, row-major, with the formula, frame and scale stated.
pub fn export(src: &Source) -> String {
    let f = generic(src.frame);
    let ms = sh9::matrices(&to_frame(&src.coeffs, &f));
    let doc = json!({
        "format": "sh9.matrix/1",
        "sh9_version": env!("CARGO_PKG_VERSION"),
        "source": src.name,
        "frame": f.name,
        "frame_description": f.description,
        "formula": "E(n) = (x, y, z, 1) M (x, y, z, 1)^T, M symmetric, row-major (Ramamoorthi & Hanrahan 2001, eq. 11-12)",
        "sign": "no sign convention left (the matrix entries are plain quadratic-form coefficients)",
        "scale": "irradiance E (input radiance x sr); Lambertian outgoing radiance = albedo * E / pi",
        "R": ms[0],
        "G": ms[1],
        "B": ms[2],
        "notes": src.notes,
    });
    crate::json_text(&doc)
}
