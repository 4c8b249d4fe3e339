//! The direction frame each engine's coefficients assume, as the orthogonal
//! matrix `R` with `d_engine = R d_probe` for the same physical direction of
//! the same equirectangular image (sh9's probe frame: x right, y up, +z = the
//! image's centre column, moving right from the centre turns toward +x, top
//! row = +y). Coefficients are carried over exactly with
//! [`sh9::rotation::rotate`] (`L_engine(d) = L_probe(R^T d)`).
//!
//! How each was determined (see `docs/conventions.md` and the tests):
//! - three.js: `equirectUv(d)`, `u = atan2(d.z, d.x) / 2pi + 1/2`,
//!   `v = asin(d.y) / pi + 1/2` (src/nodes/utils/EquirectUV / the
//!   `equirectUv` GLSL chunk): centre column = +X, quarter turn right = +Z,
//!   so `X = z_p, Y = y_p, Z = x_p` (det -1). Tested end to end with three.js.
//! - Babylon.js: an `.hdr` goes through `HDRTools.GetCubeMapTextureData`
//!   (`PanoramaToCubeMapTools`, `theta = atan2(z, x)`, rows flipped) and the
//!   cube faces of `CubeMapToSphericalPolynomialTools._FileFaces`; running
//!   that code on spots at known pixels gives the identity: a left-handed
//!   frame seen from inside is sh9's probe frame. Tested with Babylon's code.
//! - Filament: cmgen's `equirectangularToCubemap` maps
//!   `x_img = (atan2(s.x, s.z)/pi + 1)/2`, `y_img = (1 - asin(s.y) 2/pi)/2`
//!   (the probe frame), then mirrors by default (`mirrorCubemap`:
//!   `dst(N) = src(-N.x, N.y, N.z)`, "so that the reflection map appears
//!   un-mirrored"; `--no-mirror` skips it). sh9 matches the default:
//!   `X = -x_p, Y = y_p, Z = z_p`. Not runnable here: tested against those
//!   formulas.
//! - Unity: Skybox/Panoramic `ToRadialCoords`,
//!   `uv = (0.5, 1) - (atan2(z, x) / 2pi, acos(y) / pi)`: centre column =
//!   +X, right of centre = -Z, so `X = z_p, Y = y_p, Z = -x_p` (det +1,
//!   Unity is left-handed). Not runnable here: tested against that formula.

use sh9::frame::Mat3;
use sh9::{Frame, ShCoeffs};

/// A named frame.
#[derive(Clone, Copy, Debug)]
pub struct EngineFrame {
    /// Short name written in the `frame` field of every export.
    pub name: &'static str,
    /// One line saying how the engine's axes relate to the probe frame.
    pub description: &'static str,
    /// `d_engine = r d_probe`.
    pub r: Mat3,
}

/// three.js (and glTF viewers built on it): `X = z_p, Y = y_p, Z = x_p`.
pub const THREEJS: EngineFrame = EngineFrame {
    name: "threejs",
    description: "three.js world frame of the same image as an equirectangular environment (equirectUv): X = z_probe, Y = y_probe, Z = x_probe",
    r: [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]],
};

/// Babylon.js, an `.hdr` as `HDRCubeTexture`: the probe frame itself.
pub const BABYLON: EngineFrame = EngineFrame {
    name: "babylon",
    description: "Babylon.js left-handed world frame of the same .hdr as an HDRCubeTexture (PanoramaToCubeMapTools + CubeMapToSphericalPolynomialTools): X = x_probe, Y = y_probe, Z = z_probe",
    r: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
};

/// Filament with cmgen's default mirrored cubemap: `X = -x_p`.
pub const FILAMENT: EngineFrame = EngineFrame {
    name: "filament",
    description: "Filament frame of cmgen's default (mirrored) cubemap of the same equirectangular image: X = -x_probe, Y = y_probe, Z = z_probe (for cmgen --no-mirror negate L11, L2-2, L21)",
    r: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
};

/// Unity, Skybox/Panoramic at rotation 0: `X = z_p, Y = y_p, Z = -x_p`.
pub const UNITY: EngineFrame = EngineFrame {
    name: "unity",
    description: "Unity left-handed world frame of the same image in a Skybox/Panoramic (latitude-longitude) material, rotation 0: X = z_probe, Y = y_probe, Z = -x_probe",
    r: [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]],
};

/// A frame of `sh9::Frame` (for the formats that let the caller choose).
pub fn generic(frame: Frame) -> EngineFrame {
    EngineFrame {
        name: frame.name(),
        description: frame.description(),
        r: frame.from_probe(),
    }
}

/// Probe-frame coefficients expressed in `f` (exact, closed form).
pub fn to_frame(c: &ShCoeffs, f: &EngineFrame) -> ShCoeffs {
    sh9::rotation::rotate(c, &f.r)
}
