//! The Rust mirror of the WGSL `Uniforms` struct in `shaders/sh9.wgsl`.

use crate::math::{self, Mat4};
use crate::tonemap::ToneMap;
use bytemuck::{Pod, Zeroable};

/// `FLAG_MIRRORED` of the shader: the model matrix mirrors (det < 0).
pub const FLAG_MIRRORED: u32 = 1;
/// `FLAG_SRGB_IN_SHADER`: encode sRGB in the shader, for non-sRGB targets.
pub const FLAG_SRGB_IN_SHADER: u32 = 2;

/// `TONEMAP_NONE`: no tone mapping (float targets).
pub const TONEMAP_NONE: u32 = 3;

/// Byte-for-byte the WGSL struct (416 bytes); matrices are stored as
/// columns (see [`math::to_wgsl_cols`]).
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct Uniforms {
    /// Clip-from-world, columns.
    pub view_proj: [[f32; 4]; 4],
    /// World-from-object, columns.
    pub model: [[f32; 4]; 4],
    /// Probe-from-object for normals, columns: the inverse transpose of the
    /// model's 3x3 part (object to scene), then
    /// [`sh9::frame::PROBE_FROM_SCENE`] (scene to probe), so the shader's
    /// normals are in the frame of the irradiance matrices.
    pub normal_matrix: [[f32; 4]; 4],
    /// Red irradiance matrix of RH2001 eq. 12 (symmetric).
    pub irr_r: [[f32; 4]; 4],
    /// Green irradiance matrix.
    pub irr_g: [[f32; 4]; 4],
    /// Blue irradiance matrix.
    pub irr_b: [[f32; 4]; 4],
    /// Linear base colour (albedo) and alpha, multiplied with the texture.
    pub base_color: [f32; 4],
    /// Linear multiplier before tone mapping.
    pub exposure: f32,
    /// The shader's `TONEMAP_*` operator number.
    pub tonemap: u32,
    /// [`FLAG_MIRRORED`] | [`FLAG_SRGB_IN_SHADER`].
    pub flags: u32,
    /// Padding to the WGSL struct's 16-byte alignment.
    pub _pad: u32,
}

const _: () = assert!(std::mem::size_of::<Uniforms>() == 416);

/// Byte offset of `irr_r` (then `irr_g`, `irr_b`, 64 bytes each): where
/// dynamic lighting copies the GPU-projected matrices.
pub const IRRADIANCE_OFFSET: u64 = 192;

impl Uniforms {
    /// Uniforms for one draw. `view_proj` and `model` are row-major;
    /// `irradiance` are the three RH2001 eq. 12 matrices (R, G, B).
    pub fn new(
        view_proj: &Mat4,
        model: &Mat4,
        irradiance: &[sh9::Mat4; 3],
        base_color: [f32; 4],
        exposure: f32,
        tonemap: u32,
        flags: u32,
    ) -> Self {
        let mirrored = sh9::rotation::det(&math::upper3(model)) < 0.0;
        Uniforms {
            view_proj: math::to_wgsl_cols(view_proj),
            model: math::to_wgsl_cols(model),
            normal_matrix: math::to_wgsl_cols(&probe_normal_matrix(model)),
            irr_r: math::to_wgsl_cols(&irradiance[0]),
            irr_g: math::to_wgsl_cols(&irradiance[1]),
            irr_b: math::to_wgsl_cols(&irradiance[2]),
            base_color,
            exposure,
            tonemap,
            flags: flags | if mirrored { FLAG_MIRRORED } else { 0 },
            _pad: 0,
        }
    }
}

/// The normal matrix of `model` (row-major) followed by the scene-to-probe
/// mirror: it takes an object-space normal to the probe frame, in which
/// the shader evaluates `E(n) = n^T M n`. The mirror only negates the third
/// row (exact in f32).
pub fn probe_normal_matrix(model: &Mat4) -> Mat4 {
    let mut n = math::normal_matrix(model);
    let p = sh9::frame::mat3_mul(&sh9::frame::PROBE_FROM_SCENE, &math::upper3(&n));
    for (row, p_row) in n.iter_mut().zip(p) {
        row[..3].copy_from_slice(&p_row);
    }
    n
}

/// The shader's tone-mapping code for an operator.
pub fn tonemap_code(t: ToneMap) -> u32 {
    match t {
        ToneMap::Linear => 0,
        ToneMap::Reinhard => 1,
        ToneMap::AcesFit => 2,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_match_the_wgsl_comment() {
        let u = Uniforms::zeroed();
        let base = &u as *const Uniforms as usize;
        let off = |p: *const u8| p as usize - base;
        assert_eq!(
            off(u.irr_r.as_ptr() as *const u8),
            IRRADIANCE_OFFSET as usize
        );
        assert_eq!(off(u.base_color.as_ptr() as *const u8), 384);
        assert_eq!(off(&u.exposure as *const f32 as *const u8), 400);
        assert_eq!(off(&u.flags as *const u32 as *const u8), 408);
    }

    #[test]
    fn normals_reach_the_shader_in_the_probe_frame() {
        // A normal facing the default camera (scene +Z) is the probe's -z;
        // scene X and Y are the probe's x and y.
        let n = probe_normal_matrix(&math::IDENTITY4);
        let apply = |v: [f64; 3]| -> [f64; 3] {
            std::array::from_fn(|i| (0..3).map(|k| n[i][k] * v[k]).sum())
        };
        assert_eq!(apply([0.0, 0.0, 1.0]), [0.0, 0.0, -1.0]);
        assert_eq!(apply([1.0, 0.0, 0.0]), [1.0, 0.0, 0.0]);
        assert_eq!(apply([0.0, 1.0, 0.0]), [0.0, 1.0, 0.0]);
    }

    #[test]
    fn mirrored_flag() {
        let mut m = math::IDENTITY4;
        m[0][0] = -1.0;
        let z = [[[0.0; 4]; 4]; 3];
        let u = Uniforms::new(&math::IDENTITY4, &m, &z, [1.0; 4], 1.0, 0, 0);
        assert_eq!(u.flags & FLAG_MIRRORED, FLAG_MIRRORED);
    }
}
