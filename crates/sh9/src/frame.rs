//! Coordinate frames and the change of frame of coefficients.
//!
//! sh9's canonical frame is [`Frame::Probe`]: the frame of RH2001's table
//! and prefilter program and of Debevec's light probes — x right, y up, +z
//! the centre of an angular light probe (right-handed). Every layout maps its
//! texels into this frame (see [`crate::layout`]).
//!
//! Other frames are given by the orthogonal 3x3 matrix `R` that takes a
//! probe-frame direction to the same physical direction in that frame,
//! `d_frame = R d_probe`. A change of frame of a band-limited (l <= 2)
//! function is exact: see [`transform`].

use crate::basis;
use crate::coeffs::ShCoeffs;
use crate::quadrature::gauss_legendre;
use std::f64::consts::PI;

/// A 3x3 matrix, row-major.
pub type Mat3 = [[f64; 3]; 3];

/// The frames sh9 reads and writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Frame {
    /// RH2001 / Debevec light-probe frame (canonical): x right, y up, +z the
    /// centre of the angular probe, the centre column of a latlong.
    Probe,
    /// The y-up world frame of three.js (and glTF viewers built on it) in
    /// which three.js displays the same latlong image as an equirectangular
    /// environment (`EquirectangularReflectionMapping`, three.js's
    /// `equirectUv`: `u = atan2(d.z, d.x) / 2pi + 1/2`, `v = asin(d.y) / pi +
    /// 1/2`): the latlong's centre column is +X there and the column a
    /// quarter turn to its right is +Z, so `X = z_probe, Y = y_probe,
    /// Z = x_probe` (an improper change of axes, det = -1, which is why
    /// three.js environments look mirrored relative to HDR Shop's).
    ThreeJs,
}

impl Frame {
    /// Every frame, in the order the front ends list them.
    pub const ALL: [Frame; 2] = [Frame::Probe, Frame::ThreeJs];

    /// The frame's name in outputs (the `frame` field of `sh9.coeffs/1`).
    pub fn name(self) -> &'static str {
        match self {
            Frame::Probe => "probe",
            Frame::ThreeJs => "threejs",
        }
    }

    /// The frame a name (or alias, any case) stands for: "probe", "rh2001",
    /// "paper", "debevec"; "threejs", "three", "yup", "y-up", "gltf".
    /// `None` for any other name.
    pub fn from_name(s: &str) -> Option<Self> {
        match s.to_ascii_lowercase().as_str() {
            "probe" | "rh2001" | "paper" | "debevec" => Some(Frame::Probe),
            "threejs" | "three" | "yup" | "y-up" | "gltf" => Some(Frame::ThreeJs),
            _ => None,
        }
    }

    /// One-line description for outputs.
    pub fn description(self) -> &'static str {
        match self {
            Frame::Probe => "RH2001/Debevec light-probe frame: x right, y up, +z = centre of the angular probe = centre column of the latlong",
            Frame::ThreeJs => "three.js y-up world frame for the same equirectangular image: X = z_probe, Y = y_probe, Z = x_probe",
        }
    }

    /// `R` with `d_frame = R d_probe`.
    pub fn from_probe(self) -> Mat3 {
        match self {
            Frame::Probe => IDENTITY,
            Frame::ThreeJs => [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]],
        }
    }
}

/// Where a scene sits in the probe frame when sh9 draws it (`sh9 render`,
/// the viewer's 3D view, `sh9 fit --sphere`, Python's `render_sphere`):
/// `d_probe = PROBE_FROM_SCENE d_scene`.
///
/// A scene's own axes are glTF's: +Y up, +Z the front of the asset, and the
/// default camera sits on the +Z side looking down -Z with +X to the right
/// of the image. The probe frame's layouts put the centre of a map at +z
/// with +x to its right and +y up (the layout table of README.md). Taking
/// the scene's X, Y as the probe's x, y and its Z as -z makes both hold at
/// once: the camera sees the front of the mesh, behind it the centre of the
/// map, right and up as the map's file shows them (not mirrored), and a
/// latlong's seam (-z) behind the camera. The matrix is a mirror (det -1):
/// the probe frame reads a map mirrored against a right-handed scene (the
/// `--frame threejs` change of axes is one too), and this mirror undoes
/// that. From the scene frame to three.js's world it leaves a proper
/// quarter turn about +y (three.js shows the same image un-mirrored), and
/// it is the z mirror Babylon.js's glTF loader puts between a glTF asset
/// and Babylon's frame, in which the `--format babylon` export is the probe
/// frame.
///
/// The coefficients, JSON documents and exports stay in the probe frame;
/// this is only how the drawing places a scene in it. The matrix is its own
/// inverse (and its own transpose), so it also gives `d_scene` from
/// `d_probe`.
pub const PROBE_FROM_SCENE: Mat3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];

/// `PROBE_FROM_SCENE d`: a scene-frame direction (a mesh normal, a camera
/// ray) in the probe frame, or back (the matrix is its own inverse).
pub fn probe_from_scene(d: [f64; 3]) -> [f64; 3] {
    mat3_mul_vec(&PROBE_FROM_SCENE, d)
}

/// The 3x3 identity matrix.
pub const IDENTITY: Mat3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// The matrix-vector product `m v` (`m` row-major).
pub fn mat3_mul_vec(m: &Mat3, v: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2])
}

/// The transpose `m^T` (the inverse of a rotation).
pub fn transpose(m: &Mat3) -> Mat3 {
    std::array::from_fn(|i| std::array::from_fn(|j| m[j][i]))
}

/// The matrix product `a b` (apply `b` first).
pub fn mat3_mul(a: &Mat3, b: &Mat3) -> Mat3 {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

/// Coefficients of `L'(d) = L(R^T d)`: the same lighting expressed in the frame
/// `R` takes probe directions to (or, read actively, the lighting rotated by
/// `R`). `R` must be orthogonal (a rotation or a reflection).
///
/// Exact for l <= 2: `L'` is again of order <= 2, and its projection is
/// computed by a product quadrature (8-point Gauss-Legendre in cos(theta),
/// 16 equal steps in phi) that integrates every product of two l <= 2
/// harmonics — polynomials of degree 4 on the sphere — exactly.
pub fn transform(c: &ShCoeffs, r: &Mat3) -> ShCoeffs {
    let rt = transpose(r);
    let (nodes, weights) = gauss_legendre(8);
    let nphi = 16;
    let mut out = ShCoeffs::zero();
    for (t, w) in nodes.iter().zip(weights.iter()) {
        let s = (1.0 - t * t).sqrt();
        for k in 0..nphi {
            let phi = 2.0 * PI * (k as f64 + 0.5) / nphi as f64;
            let d = [s * phi.cos(), s * phi.sin(), *t];
            let l = c.radiance(mat3_mul_vec(&rt, d));
            let y = basis::eval(d);
            let dw = w * 2.0 * PI / nphi as f64;
            for i in 0..9 {
                for ch in 0..3 {
                    out.c[i][ch] += y[i] * l[ch] * dw;
                }
            }
        }
    }
    out
}

/// Converts coefficients from one frame to another.
pub fn convert(c: &ShCoeffs, from: Frame, to: Frame) -> ShCoeffs {
    if from == to {
        return *c;
    }
    // d_to = R_to d_probe = R_to R_from^T d_from
    let r = mat3_mul(&to.from_probe(), &transpose(&from.from_probe()));
    transform(c, &r)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::det;

    #[test]
    fn probe_from_scene_puts_the_front_camera_before_the_map_centre() {
        // The default camera looks down the scene's -Z: it sees the map's
        // centre +z; its right +X is the map's right +x; up stays up.
        assert_eq!(probe_from_scene([0.0, 0.0, -1.0]), [0.0, 0.0, 1.0]);
        assert_eq!(probe_from_scene([1.0, 0.0, 0.0]), [1.0, 0.0, 0.0]);
        assert_eq!(probe_from_scene([0.0, 1.0, 0.0]), [0.0, 1.0, 0.0]);
        // Its own inverse and transpose; a mirror.
        assert_eq!(mat3_mul(&PROBE_FROM_SCENE, &PROBE_FROM_SCENE), IDENTITY);
        assert_eq!(transpose(&PROBE_FROM_SCENE), PROBE_FROM_SCENE);
        assert_eq!(det(&PROBE_FROM_SCENE), -1.0);
    }

    #[test]
    fn scene_to_threejs_is_a_quarter_turn_about_y() {
        // three.js from scene = (three.js from probe)(probe from scene):
        // a rotation (det +1) about +y by -90 degrees, exactly.
        let m = mat3_mul(&Frame::ThreeJs.from_probe(), &PROBE_FROM_SCENE);
        assert_eq!(det(&m), 1.0);
        assert_eq!(m, [[0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]]);
    }
}
