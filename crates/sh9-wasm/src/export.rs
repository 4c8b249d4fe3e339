//! The export panel's texts: the engine and shader formats of
//! [`sh9_export`], and sh9's own JSON document (schema `sh9.coeffs/1`,
//! the fields `sh9 coeffs --json` writes, the README, "The JSON document").

use serde_json::{json, Value};
use sh9::{basis, Frame, ShCoeffs};

use crate::ViewerError;

/// The text of export format `id`: `json` (sh9's own document) or any name
/// [`sh9_export::Format::from_name`] accepts.
///
/// # Errors
/// [`ViewerError::NonFiniteCoefficients`] for a NaN or infinite value;
/// [`ViewerError::UnknownFormat`] for an unknown `id`.
pub fn export_text(
    id: &str,
    c: &ShCoeffs,
    name: &str,
    notes: &[String],
) -> Result<String, ViewerError> {
    if !c.is_finite() {
        return Err(ViewerError::NonFiniteCoefficients);
    }
    if id.eq_ignore_ascii_case("json") {
        return Ok(json_document(c, name, notes));
    }
    let format = sh9_export::Format::from_name(id)
        .ok_or_else(|| ViewerError::UnknownFormat(id.to_owned()))?;
    // Formats without an engine frame (shaders, glTF) are written in the
    // probe frame: the world frame of the page and of sh9.wgsl.
    let src = sh9_export::Source {
        name,
        coeffs: *c,
        frame: Frame::Probe,
        notes: notes.to_vec(),
    };
    Ok(sh9_export::export(format, &src))
}

/// The `sh9.coeffs/1` document of coefficients that came from the page
/// (no layout or size fields: they may have been edited or rotated).
pub fn json_document(c: &ShCoeffs, name: &str, notes: &[String]) -> String {
    let f = Frame::Probe;
    let doc = json!({
        "schema": "sh9.coeffs/1",
        "sh9_version": env!("CARGO_PKG_VERSION"),
        "frame": f.name(),
        "frame_description": f.description(),
        "order": basis::NAMES,
        "basis": "real SH l<=2, no Condon-Shortley phase, orthonormal: Y00=0.282095, Y1-1=0.488603 y, Y10=0.488603 z, Y11=0.488603 x, Y2-2=1.092548 xy, Y2-1=1.092548 yz, Y20=0.315392 (3z^2-1), Y21=1.092548 xz, Y22=0.546274 (x^2-y^2)",
        "values": "raw",
        "values_description": "raw L_lm = sum of L * Y_lm * solid angle (input radiance units x sr)",
        "input": name,
        "coefficients": c.c.iter().map(|r| json!(r)).collect::<Vec<Value>>(),
        "irradiance_matrices": sh9::matrices(c).iter().map(|m| json!(m)).collect::<Vec<Value>>(),
        "irradiance_matrices_description": "per channel R,G,B a symmetric 4x4 M (row-major) with E(n) = (x,y,z,1) M (x,y,z,1)^T = irradiance for unit normal n in this frame (RH2001 eq. 11-12); surface radiance = albedo * E / pi",
        "notes": notes,
    });
    let mut s = serde_json::to_string_pretty(&doc).unwrap_or_else(|_| "{}".into());
    s.push('\n');
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> ShCoeffs {
        let mut c = ShCoeffs::zero();
        for i in 0..9 {
            c.c[i] = [0.1 * i as f64 + 1.0, -0.5, 0.25];
        }
        c
    }

    #[test]
    fn json_round_trips_the_numbers() {
        let text = export_text("json", &sample(), "m.hdr", &["edited".into()]).unwrap();
        let v: Value = serde_json::from_str(&text).unwrap();
        assert_eq!(v["schema"], "sh9.coeffs/1");
        for i in 0..9 {
            for ch in 0..3 {
                assert_eq!(
                    v["coefficients"][i][ch].as_f64().unwrap(),
                    sample().c[i][ch]
                );
            }
        }
        assert_eq!(v["notes"][0], "edited");
    }

    #[test]
    fn threejs_is_the_coefficients_in_threes_frame() {
        // three.js stores raw L_lm in its frame (sh9-export docs): compare
        // with the core's own change of frame.
        let text = export_text("threejs", &sample(), "m.hdr", &[]).unwrap();
        let v: Value = serde_json::from_str(&text).unwrap();
        let want = sh9::frame::convert(&sample(), Frame::Probe, Frame::ThreeJs).to_flat();
        let got: Vec<f64> = v["coefficients"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert_eq!(got.len(), 27);
        for (a, b) in got.iter().zip(want.iter()) {
            // Both go through exact quadrature; f64 rounding only.
            assert!((a - b).abs() < 1e-12, "{a} {b}");
        }
    }

    #[test]
    fn every_page_format_exports_and_unknown_fails() {
        for id in ["threejs", "babylon", "gltf", "json", "glsl", "wgsl"] {
            assert!(
                !export_text(id, &sample(), "m", &[]).unwrap().is_empty(),
                "{id}"
            );
        }
        assert!(export_text("nope", &sample(), "m", &[]).is_err());
        let mut bad = sample();
        bad.c[0][0] = f64::NAN;
        assert!(export_text("json", &bad, "m", &[]).is_err());
    }
}
