//! three.js: `SphericalHarmonics3.fromArray` (27 floats, coefficient-major:
//! `L00.r, L00.g, L00.b, L1-1.r, ...`), usable as `new LightProbe(sh)`.
//!
//! three.js (src/math/SphericalHarmonics3.js) uses sh9's basis exactly: the
//! same order and the constants `0.282095, 0.488603 y, 0.488603 z, 0.488603 x,
//! 1.092548 xy, 1.092548 yz, 0.315392 (3z^2 - 1), 1.092548 xz, 0.546274
//! (x^2 - y^2)`, no Condon-Shortley phase, and it stores raw `L_lm`:
//! `getIrradianceAt` applies the cosine-lobe factors itself (0.886227 =
//! pi * 0.282095, 2 * 0.511664, ...) and the light-probe shader chunk
//! multiplies by `BRDF_Lambert = albedo / pi`. The only conversion is the
//! frame ([`crate::frames::THREEJS`]).

use crate::frames::{to_frame, THREEJS};
use crate::Source;
use serde_json::json;

/// The `sh9.threejs/1` JSON document: 27 raw `L_lm` in three.js's frame,
/// coefficient-major as `SphericalHarmonics3.fromArray` reads them.
pub fn export(src: &Source) -> String {
    let c = to_frame(&src.coeffs, &THREEJS);
    let doc = json!({
        "format": "sh9.threejs/1",
        "sh9_version": env!("CARGO_PKG_VERSION"),
        "source": src.name,
        "class": "THREE.SphericalHarmonics3",
        "usage": "scene.add(new THREE.LightProbe(new THREE.SphericalHarmonics3().fromArray(doc.coefficients)))",
        "frame": THREEJS.name,
        "frame_description": THREEJS.description,
        "sign": "no Condon-Shortley phase: three.js's basis is sh9's (SphericalHarmonics3.getAt: 0.488603 * y, ... all positive)",
        "scale": "raw L_lm (input radiance x sr); three.js applies the cosine lobe (getIrradianceAt / shGetIrradianceAt) and albedo/pi itself",
        "order": sh9::basis::NAMES,
        "coefficients": c.to_flat().to_vec(),
        "notes": src.notes,
    });
    crate::json_text(&doc)
}
