//! Unity: `UnityEngine.Rendering.SphericalHarmonicsL2`, indexed
//! `sh[rgb, coefficient]` with the coefficient order "the single 0th degree
//! term, the three 1st degree terms, the five 2nd degree terms" (Unity
//! scripting reference, `SphericalHarmonicsL2.this[int,int]`) = sh9's order.
//!
//! What Unity stores: the coefficients pre-multiplied so that the shader
//! evaluates `sh0 + sh1 y + sh2 z + sh3 x + sh4 xy + sh5 yz + sh6 (3z^2-1) +
//! sh7 xz + sh8 (x^2-y^2)` (the packing into `unity_SHAr..unity_SHC`:
//! `SHAr = (sh3, sh1, sh2, sh0 - sh6)`, `SHBr = (sh4, sh5, 3 sh6, sh7)`,
//! `SHC = (sh8.r, sh8.g, sh8.b, 1)`, evaluated by `SHEvalLinearL0L1` +
//! `SHEvalLinearL2` in UnityCG.cginc), and that value is the ambient
//! radiance for albedo 1 = E/pi. `AddAmbientLight(c)` adds `c` to `sh[., 0]`
//! (constant radiance c: E/pi = c). The stored numbers are Sloan's
//! `kNormalizationConstants = {c0, -c1, c1, -c1, c2, -c2, c3, -c2, c4}`
//! times Condon-Shortley raw coefficients, `c_i = A_l K_i / pi`; the signs
//! cancel, leaving `A_l K_i L_i / pi` (sh9's constants). Frame:
//! [`crate::frames::UNITY`].

use crate::convention::poly_coeffs;
use crate::frames::{to_frame, UNITY};
use crate::Source;
use serde_json::json;
use std::f64::consts::PI;

/// `sh[rgb][i]` in Unity's frame.
pub fn values(src: &Source) -> [[f64; 9]; 3] {
    let f = poly_coeffs(&to_frame(&src.coeffs, &UNITY), 1.0 / PI);
    std::array::from_fn(|ch| std::array::from_fn(|i| f[i][ch]))
}

/// The `sh9.unity/1` JSON document: [`values`] indexed `[rgb][i]` and the
/// packed `unity_SHAr .. unity_SHC` shader constants.
pub fn export(src: &Source) -> String {
    let sh = values(src);
    let sha: Vec<[f64; 4]> = (0..3)
        .map(|c| [sh[c][3], sh[c][1], sh[c][2], sh[c][0] - sh[c][6]])
        .collect();
    let shb: Vec<[f64; 4]> = (0..3)
        .map(|c| [sh[c][4], sh[c][5], 3.0 * sh[c][6], sh[c][7]])
        .collect();
    let shc = [sh[0][8], sh[1][8], sh[2][8], 1.0];
    let doc = json!({
        "format": "sh9.unity/1",
        "sh9_version": env!("CARGO_PKG_VERSION"),
        "source": src.name,
        "class": "UnityEngine.Rendering.SphericalHarmonicsL2",
        "usage": "var sh = new SphericalHarmonicsL2(); for (int c = 0; c < 3; c++) for (int i = 0; i < 9; i++) sh[c, i] = coefficients[c][i]; RenderSettings.ambientProbe = sh;",
        "indexing": "coefficients[rgb][i] = sh[rgb, i], i in sh9 order L00 L1-1 L10 L11 L2-2 L2-1 L20 L21 L22",
        "frame": UNITY.name,
        "frame_description": UNITY.description,
        "sign": "as Unity stores them: Sloan's signed kNormalizationConstants times a Condon-Shortley projection = plain monomial coefficients",
        "scale": "E/pi pre-multiplied (A_l * K_lm * L_lm / pi): ShadeSH9(n) returns the ambient radiance for albedo 1",
        "coefficients": sh.to_vec(),
        "shader_constants": {
            "unity_SHAr": sha[0], "unity_SHAg": sha[1], "unity_SHAb": sha[2],
            "unity_SHBr": shb[0], "unity_SHBg": shb[1], "unity_SHBb": shb[2],
            "unity_SHC": shc,
        },
        "notes": src.notes,
    });
    crate::json_text(&doc)
}
