//! What one image is made of, apart from the scene: size, camera, lighting,
//! background, exposure, tone map and output encoding.

use crate::background::Background;
use crate::camera::OrbitCamera;
use crate::pipeline::Shading;
use crate::tonemap::ToneMap;
use sh9::frame::{self, Mat3};
use sh9::ShCoeffs;

/// What the renderer produces.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum OutputKind {
    /// Tone-mapped 8-bit sRGB (PNG).
    #[default]
    Srgb8,
    /// Linear radiance x exposure, half float on the GPU, f32 on readback
    /// (OpenEXR). The tone map is not applied.
    LinearFloat,
}

impl OutputKind {
    /// The texture format rendered into (`rgba8unorm-srgb` or `rgba16float`).
    pub fn format(self) -> wgpu::TextureFormat {
        match self {
            OutputKind::Srgb8 => wgpu::TextureFormat::Rgba8UnormSrgb,
            OutputKind::LinearFloat => wgpu::TextureFormat::Rgba16Float,
        }
    }
}

/// The lighting: the three RH2001 eq. 12 matrices, plus the rotation the
/// background lookup must use so that it matches them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lighting {
    /// The R, G, B matrices `M` with `E(n) = (n, 1)^T M (n, 1)`, probe frame.
    pub matrices: [sh9::Mat4; 3],
    /// The rotation that was applied to the environment (identity if none).
    pub rotation: Mat3,
}

impl Lighting {
    /// Lighting of coefficients `c` (probe frame), unrotated.
    pub fn from_coeffs(c: &ShCoeffs) -> Lighting {
        Lighting {
            matrices: sh9::irradiance::matrices(c),
            rotation: frame::IDENTITY,
        }
    }

    /// The environment rotated by `r` (a feature at direction `v` moves to
    /// `r v`): the coefficients of `L'(d) = L(r^T d)`
    /// ([`sh9::rotation::rotate`], exact for l <= 2) and the same `r` for
    /// the background lookup. Build `r` with
    /// [`sh9::rotation::from_yaw_pitch_roll`] for `--rotate-env`.
    pub fn rotated(c: &ShCoeffs, r: &Mat3) -> Lighting {
        let rc = sh9::rotation::rotate(c, r);
        Lighting {
            matrices: sh9::irradiance::matrices(&rc),
            rotation: *r,
        }
    }

    /// Already-rotated matrices with the rotation the background needs.
    pub fn from_matrices(matrices: [sh9::Mat4; 3], rotation: Mat3) -> Lighting {
        Lighting { matrices, rotation }
    }
}

/// Everything about one image except the scene.
#[derive(Clone, Debug)]
pub struct RenderSettings {
    /// Image width in pixels, 1 ..= [`super::MAX_SIZE`] and the adapter's limit.
    pub width: u32,
    /// Image height in pixels, same range.
    pub height: u32,
    /// Where the camera is (framing the scene by default).
    pub camera: OrbitCamera,
    /// The irradiance the surfaces are shaded with.
    pub lighting: Lighting,
    /// What the pixels that miss the scene show.
    pub background: Background,
    /// Linear multiplier before tone mapping (see
    /// [`crate::tonemap::exposure_from_ev`] for stops).
    pub exposure: f32,
    /// Tone-mapping operator for 8-bit output (ignored for linear float).
    pub tonemap: ToneMap,
    /// 8-bit sRGB (PNG) or linear float (OpenEXR).
    pub output: OutputKind,
    /// Samples per pixel; 4 by default, lowered to 1 if the adapter cannot.
    pub msaa: u32,
    /// Lit by the environment, or albedo only (benchmark baseline).
    pub shading: Shading,
}

impl RenderSettings {
    /// `width x height`, lit by `lighting`, with the defaults: framing
    /// orbit camera, transparent background, exposure 1, no tone map,
    /// sRGB 8-bit output, 4x MSAA, irradiance shading.
    pub fn new(width: u32, height: u32, lighting: Lighting) -> RenderSettings {
        RenderSettings {
            width,
            height,
            camera: OrbitCamera::default(),
            lighting,
            background: Background::Transparent,
            exposure: 1.0,
            tonemap: ToneMap::Linear,
            output: OutputKind::Srgb8,
            msaa: 4,
            shading: Shading::Irradiance,
        }
    }
}
