//! The JavaScript API (wasm-bindgen). Thin: each function converts its
//! arguments, calls the plain Rust in the other modules and converts back.
//! Errors become a JS `Error` whose message is the one-line text.
//!
//! Coefficient arrays are 27 `f64`, coefficient-major
//! (`[L00.r, L00.g, L00.b, L1-1.r, ...]`), raw L_lm in the probe frame.

use crate::envmap::{DecodeOptions, EnvMap};
use crate::{export, gpu, maps, preview, rotation, shaping, ViewerError};
use sh9::layout::Layout;
use sh9::ShCoeffs;
use wasm_bindgen::prelude::*;

fn js_err(e: ViewerError) -> JsError {
    JsError::new(&e.to_string())
}

/// 27 numbers -> coefficients.
///
/// # Errors
/// [`ViewerError::CoefficientCount`] for another length,
/// [`ViewerError::NonFiniteCoefficients`] for a NaN or infinite value.
pub fn coeffs_from(v: &[f64]) -> Result<ShCoeffs, ViewerError> {
    let a: &[f64; 27] = v
        .try_into()
        .map_err(|_| ViewerError::CoefficientCount(v.len()))?;
    let c = ShCoeffs::from_flat(a);
    if !c.is_finite() {
        return Err(ViewerError::NonFiniteCoefficients);
    }
    Ok(c)
}

/// A decoded environment map held on the wasm side.
#[wasm_bindgen(js_name = EnvMap)]
pub struct JsEnvMap {
    inner: EnvMap,
}

#[wasm_bindgen(js_class = EnvMap)]
impl JsEnvMap {
    /// Decodes a dropped file. `layout`: a layout name or undefined to
    /// detect it; `sanitize`: replace NaN/Inf pixels instead of refusing;
    /// `max_pixels`: the pixel limit (undefined: sh9-io's default, 16384 x
    /// 8192), checked against the header before decoding.
    pub fn decode(
        bytes: &[u8],
        name: &str,
        layout: Option<String>,
        sanitize: bool,
        max_pixels: Option<f64>,
    ) -> Result<JsEnvMap, JsError> {
        let opts = DecodeOptions {
            layout,
            sanitize,
            // A JS number: finite and >= 1 is a limit, anything else the default.
            max_pixels: max_pixels
                .filter(|n| n.is_finite() && *n >= 1.0)
                .map(|n| n as u64),
        };
        EnvMap::decode(bytes, name, &opts)
            .map(|inner| JsEnvMap { inner })
            .map_err(js_err)
    }

    /// The map built into sh9 (Poly Haven "Royal Esplanade", CC0).
    pub fn embedded() -> JsEnvMap {
        JsEnvMap {
            inner: EnvMap::embedded_default(),
        }
    }

    #[wasm_bindgen(getter)]
    pub fn name(&self) -> String {
        self.inner.name.clone()
    }
    #[wasm_bindgen(getter)]
    pub fn format(&self) -> String {
        self.inner.format.clone()
    }
    #[wasm_bindgen(getter)]
    pub fn width(&self) -> usize {
        self.inner.image.width
    }
    #[wasm_bindgen(getter)]
    pub fn height(&self) -> usize {
        self.inner.image.height
    }
    #[wasm_bindgen(getter)]
    pub fn layout(&self) -> String {
        self.inner.layout.kind().name().to_owned()
    }
    #[wasm_bindgen(getter)]
    pub fn warnings(&self) -> Vec<String> {
        self.inner.warnings.clone()
    }

    /// 28 numbers: the 27 raw L_lm, then the solid-angle sum (4 pi).
    pub fn project(&self) -> Result<Vec<f64>, JsError> {
        let (c, sa) = self.inner.project().map_err(js_err)?;
        let mut v = c.to_flat().to_vec();
        v.push(sa);
        Ok(v)
    }

    /// The same map resampled to `width x height` (same layout).
    pub fn resampled(&self, width: usize, height: usize) -> Result<JsEnvMap, JsError> {
        self.inner
            .resampled(width, height)
            .map(|inner| JsEnvMap { inner })
            .map_err(js_err)
    }

    /// The environment as a `2h x h` RGBA f32 latlong (background texture).
    #[wasm_bindgen(js_name = displayLatlong)]
    pub fn display_latlong(&self, h: usize) -> Result<Vec<f32>, JsError> {
        self.inner.display_latlong(h).map_err(js_err)
    }

    /// The map as `project.wgsl` reads it (texture layers and the core's
    /// tables); an error says why the GPU cannot project it (layout, or a
    /// layer larger than `max_dim`, the adapter's texture limit).
    #[wasm_bindgen(js_name = gpuUpload)]
    pub fn gpu_upload(&self, max_dim: usize) -> Result<GpuUpload, JsError> {
        gpu::upload(&self.inner, max_dim)
            .map(|inner| GpuUpload { inner })
            .map_err(js_err)
    }

    /// The map reduced to point lights on a `2n x n` grid, for the exact
    /// irradiance map.
    pub fn lights(&self, n: usize) -> Result<Lights, JsError> {
        maps::bin_lights(&self.inner, n.max(1))
            .map(|inner| Lights { inner })
            .map_err(js_err)
    }
}

/// A map ready for the WebGPU projector ([`gpu::GpuUpload`]).
#[wasm_bindgen]
pub struct GpuUpload {
    inner: gpu::GpuUpload,
}

#[wasm_bindgen]
impl GpuUpload {
    /// `latlong` or `cube`.
    #[wasm_bindgen(getter)]
    pub fn shape(&self) -> String {
        self.inner.shape.to_owned()
    }
    #[wasm_bindgen(getter)]
    pub fn width(&self) -> usize {
        self.inner.width
    }
    #[wasm_bindgen(getter)]
    pub fn height(&self) -> usize {
        self.inner.height
    }
    /// RGBA f32 texels, layer after layer (1 latlong layer or 6 cube faces).
    #[wasm_bindgen(getter)]
    pub fn texels(&self) -> Vec<f32> {
        self.inner.texels.clone()
    }
    /// Latlong rows (binding 3) or cube solid angles (binding 5).
    #[wasm_bindgen(getter, js_name = tableA)]
    pub fn table_a(&self) -> Vec<f32> {
        self.inner.table_a.clone()
    }
    /// Latlong columns (binding 4); empty for a cube.
    #[wasm_bindgen(getter, js_name = tableB)]
    pub fn table_b(&self) -> Vec<f32> {
        self.inner.table_b.clone()
    }
}

/// The WGSL constants `project.wgsl` expects before its text (basis:
/// RH2001 eq. 3; c1..c5: eq. 12), from the core.
#[wasm_bindgen(js_name = projectShaderConstants)]
pub fn project_shader_constants() -> String {
    sh9::gpu_tables::wgsl_constants()
}

/// The `Rotation` uniform of `project.wgsl` (108 f32) for the environment
/// rotated by (yaw, pitch) degrees: the lighting turns on the GPU.
#[wasm_bindgen(js_name = rotationUniform)]
pub fn rotation_uniform(yaw_deg: f64, pitch_deg: f64) -> Vec<f32> {
    sh9::gpu_tables::rotation_uniform(&rotation::rotation_matrix(yaw_deg, pitch_deg)).to_vec()
}

/// Point lights of a map ([`maps::PointLights`]).
#[wasm_bindgen]
pub struct Lights {
    inner: maps::PointLights,
}

#[wasm_bindgen]
impl Lights {
    /// Exact irradiance of the map rotated by (yaw, pitch), as a `w x h`
    /// RGB f32 latlong.
    #[wasm_bindgen(js_name = exactMap)]
    pub fn exact_map(
        &self,
        yaw_deg: f64,
        pitch_deg: f64,
        w: usize,
        h: usize,
    ) -> Result<Vec<f32>, JsError> {
        let r = rotation::rotation_matrix(yaw_deg, pitch_deg);
        maps::exact_irradiance_map(&self.inner, &r, w, h).map_err(js_err)
    }
}

/// The three RH2001 eq. 12 matrices (R, G, B), each 4x4 row-major: 48 numbers.
#[wasm_bindgen]
pub fn matrices(c: &[f64]) -> Result<Vec<f64>, JsError> {
    let c = coeffs_from(c).map_err(js_err)?;
    Ok(sh9::matrices(&c)
        .iter()
        .flatten()
        .flatten()
        .copied()
        .collect())
}

/// Coefficients of the environment rotated by (yaw, pitch) degrees.
#[wasm_bindgen(js_name = rotateCoeffs)]
pub fn rotate_coeffs(c: &[f64], yaw_deg: f64, pitch_deg: f64) -> Result<Vec<f64>, JsError> {
    let c = coeffs_from(c).map_err(js_err)?;
    Ok(rotation::rotate(&c, yaw_deg, pitch_deg).to_flat().to_vec())
}

/// The rotation matrix (row-major 3x3) of (yaw, pitch) degrees.
#[wasm_bindgen(js_name = rotationMatrix)]
pub fn rotation_matrix(yaw_deg: f64, pitch_deg: f64) -> Vec<f64> {
    rotation::rotation_matrix(yaw_deg, pitch_deg)
        .iter()
        .flatten()
        .copied()
        .collect()
}

/// The nine-term irradiance as a `w x h` RGB f32 latlong.
#[wasm_bindgen(js_name = shIrradianceMap)]
pub fn sh_irradiance_map(c: &[f64], w: usize, h: usize) -> Result<Vec<f32>, JsError> {
    let c = coeffs_from(c).map_err(js_err)?;
    maps::sh_irradiance_map(&c, w, h).map_err(js_err)
}

/// `[mean, max, min_r, min_g, min_b]` of two irradiance maps of the
/// lighting `c` (27 numbers), normalised by its total intensity as
/// `sh9 compare` does ([`maps::error_stats`]).
#[wasm_bindgen(js_name = errorStats)]
pub fn error_stats(
    sh: &[f32],
    exact: &[f32],
    w: usize,
    h: usize,
    c: &[f64],
) -> Result<Vec<f64>, JsError> {
    let c = coeffs_from(c).map_err(js_err)?;
    let s = maps::error_stats(sh, exact, w, h, &c).map_err(js_err)?;
    Ok(vec![s.mean, s.max, s.min_sh[0], s.min_sh[1], s.min_sh[2]])
}

/// RGBA8 preview of a linear RGB image times `scale` with the shader's
/// tone-map code (0 linear, 1 Reinhard, 2 ACES fit).
#[wasm_bindgen(js_name = previewRgba8)]
pub fn preview_rgba8(rgb: &[f32], scale: f32, tonemap: u32) -> Vec<u8> {
    preview::preview_rgba8(rgb, scale, preview::tonemap_of_code(tonemap))
}

/// RGBA8 heat map of |E_sh - E| / `full_scale` ([`preview::error_rgba8`]).
#[wasm_bindgen(js_name = errorRgba8)]
pub fn error_rgba8(sh: &[f32], exact: &[f32], full_scale: f32) -> Vec<u8> {
    preview::error_rgba8(sh, exact, full_scale)
}

/// Export text: `threejs`, `babylon`, `gltf`, `glsl`, `wgsl`, ... (any
/// crates/sh9-export format) or `json` (sh9.coeffs/1).
#[wasm_bindgen(js_name = exportText)]
pub fn export_text(
    format: &str,
    c: &[f64],
    name: &str,
    notes: Vec<String>,
) -> Result<String, JsError> {
    let c = coeffs_from(c).map_err(js_err)?;
    export::export_text(format, &c, name, &notes).map_err(js_err)
}

/// Per channel `[min E, x, y, z]`: the exact minimum of the nine-term
/// irradiance over the sphere and where it is.
#[wasm_bindgen(js_name = minIrradiance)]
pub fn min_irradiance(c: &[f64]) -> Result<Vec<f64>, JsError> {
    let c = coeffs_from(c).map_err(js_err)?;
    Ok(shaping::min_irradiance(&c).to_vec())
}

/// The coefficients windowed by `window` (hann, lanczos, sinc4) at `cutoff` bands.
#[wasm_bindgen(js_name = windowApply)]
pub fn window_apply(c: &[f64], window: &str, cutoff: f64) -> Result<Vec<f64>, JsError> {
    let c = coeffs_from(c).map_err(js_err)?;
    Ok(shaping::apply(&c, window, cutoff)
        .map_err(js_err)?
        .to_flat()
        .to_vec())
}

/// 28 numbers: the cutoff of the mildest window with E >= 0 (NaN when no
/// window is needed), then the windowed coefficients.
#[wasm_bindgen(js_name = windowAuto)]
pub fn window_auto(c: &[f64], window: &str) -> Result<Vec<f64>, JsError> {
    let c = coeffs_from(c).map_err(js_err)?;
    let (cutoff, w) = shaping::auto(&c, window).map_err(js_err)?;
    let mut v = vec![cutoff.unwrap_or(f64::NAN)];
    v.extend_from_slice(&w.to_flat());
    Ok(v)
}

/// `[energy_rel, max_abs_diff, max_rel_diff]` of a window's effect.
#[wasm_bindgen(js_name = windowChange)]
pub fn window_change(before: &[f64], after: &[f64]) -> Result<Vec<f64>, JsError> {
    let b = coeffs_from(before).map_err(js_err)?;
    let a = coeffs_from(after).map_err(js_err)?;
    Ok(shaping::change(&b, &a).to_vec())
}

/// Coefficient names in storage order.
#[wasm_bindgen(js_name = coeffNames)]
pub fn coeff_names() -> Vec<String> {
    sh9::basis::NAMES.iter().map(|s| s.to_string()).collect()
}

/// The sh9 version this module was built from.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coeffs_from_checks_length_and_values() {
        assert!(coeffs_from(&[0.0; 26]).is_err());
        let mut v = [0.0; 27];
        v[5] = f64::NAN;
        assert!(coeffs_from(&v).is_err());
        v[5] = 2.0;
        assert_eq!(coeffs_from(&v).unwrap().c[1][2], 2.0);
    }
}
