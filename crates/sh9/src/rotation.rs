//! Rotation of the nine coefficients in closed form, and the ways a user
//! names a rotation (yaw/pitch/roll in degrees, a 3x3 matrix, a quaternion).
//!
//! ## What "rotate by R" means
//! [`rotate`] returns the coefficients of `L'(d) = L(R^T d)`: the lighting
//! turned by `R` (a light that was in direction `s` is now in `R s`). This is
//! the same convention as [`crate::frame::transform`], which does it by exact
//! quadrature; the closed form here is cheaper and the two are tested against
//! each other.
//!
//! ## Closed form, exact for l <= 2
//! Band 0 is invariant. Band 1 is `K1 (b . d)` with `b = (L11, L1-1, L10)`
//! (the x, y, z coefficients: the basis is `K1 (y, z, x)`), so
//! `K1 b . (R^T d) = K1 (R b) . d` and `b' = R b`.
//! Band 2 on the unit sphere is a traceless quadratic form `d^T Q d`
//! (`3z^2 - 1 = 2z^2 - x^2 - y^2` when `|d| = 1`), with
//! `Q_xx = -K20 L20 + K22 L22`, `Q_yy = -K20 L20 - K22 L22`, `Q_zz = 2 K20 L20`,
//! `Q_xy = K2m L2-2 / 2`, `Q_yz = K2m L2-1 / 2`, `Q_xz = K2m L21 / 2`
//! (RH2001 eq. 3 constants, see [`crate::basis`]). Then
//! `(R^T d)^T Q (R^T d) = d^T (R Q R^T) d`, and `Q' = R Q R^T` is read back
//! into the five coefficients. Traceless symmetric 3x3 matrices and band-2
//! functions are in one-to-one correspondence, so nothing is approximated.
//! This works for any orthogonal `R` (reflections too).
//!
//! ## Yaw, pitch, roll
//! [`from_yaw_pitch_roll`]: yaw about +y, then pitch about +x, then roll about
//! +z, each about the fixed axes of the frame the coefficients are in
//! (extrinsic), so `R = Rz(roll) Rx(pitch) Ry(yaw)`. Positive angles turn
//! counter-clockwise when looking down the axis from its positive end toward
//! the origin (right-hand rule in the right-handed probe frame). Example: yaw
//! +90 takes +z to +x.

use crate::basis;
use crate::coeffs::ShCoeffs;
use crate::error::Error;
use crate::frame::{mat3_mul, mat3_mul_vec, transpose, Mat3};

/// `R` about +x by `a` radians (counter-clockwise looking from +x).
pub fn rot_x(a: f64) -> Mat3 {
    let (s, c) = a.sin_cos();
    [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]
}

/// `R` about +y by `a` radians (counter-clockwise looking from +y: +z to +x).
pub fn rot_y(a: f64) -> Mat3 {
    let (s, c) = a.sin_cos();
    [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
}

/// `R` about +z by `a` radians (counter-clockwise looking from +z: +x to +y).
pub fn rot_z(a: f64) -> Mat3 {
    let (s, c) = a.sin_cos();
    [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
}

/// Yaw about +y, then pitch about +x, then roll about +z, in degrees, about
/// fixed axes: `R = Rz(roll) Rx(pitch) Ry(yaw)` (see the module docs).
pub fn from_yaw_pitch_roll(yaw_deg: f64, pitch_deg: f64, roll_deg: f64) -> Mat3 {
    let y = rot_y(yaw_deg.to_radians());
    let p = rot_x(pitch_deg.to_radians());
    let r = rot_z(roll_deg.to_radians());
    mat3_mul(&r, &mat3_mul(&p, &y))
}

/// The rotation of a unit quaternion given as `x, y, z, w` (the order glTF
/// and three.js store). The quaternion is normalised first; a zero or
/// non-finite one is refused.
///
/// # Errors
/// [`Error::DegenerateQuaternion`] when `|q|` is below 1e-12 or not finite.
pub fn from_quaternion(q: [f64; 4]) -> Result<Mat3, Error> {
    let n = q.iter().map(|v| v * v).sum::<f64>().sqrt();
    if !n.is_finite() || n < 1e-12 {
        return Err(Error::DegenerateQuaternion(q));
    }
    let [x, y, z, w] = q.map(|v| v / n);
    // Standard unit-quaternion rotation matrix (v' = q v q*).
    Ok([
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - z * w),
            2.0 * (x * z + y * w),
        ],
        [
            2.0 * (x * y + z * w),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - x * w),
        ],
        [
            2.0 * (x * z - y * w),
            2.0 * (y * z + x * w),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ])
}

/// Largest deviation of `R^T R` from the identity.
pub fn orthogonality_error(r: &Mat3) -> f64 {
    let p = mat3_mul(&transpose(r), r);
    let mut e: f64 = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            let want = if i == j { 1.0 } else { 0.0 };
            e = e.max((p[i][j] - want).abs());
        }
    }
    e
}

/// The determinant of `r` (+1 for a rotation, -1 for a reflection).
pub fn det(r: &Mat3) -> f64 {
    r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1])
        - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
        + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0])
}

/// A rotation matrix from nine numbers, row-major. Refuses anything that is
/// not a proper rotation to 1e-6 (orthogonal, determinant +1): a typo in a
/// hand-typed matrix should be an error, not a silently sheared light.
///
/// # Errors
/// [`Error::NonFiniteMatrix`], [`Error::NotOrthogonal`] or
/// [`Error::Reflection`].
pub fn from_matrix(m: [f64; 9]) -> Result<Mat3, Error> {
    if m.iter().any(|v| !v.is_finite()) {
        return Err(Error::NonFiniteMatrix);
    }
    let r: Mat3 = [[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]];
    let e = orthogonality_error(&r);
    if e > 1e-6 {
        return Err(Error::NotOrthogonal { error: e });
    }
    if det(&r) < 0.0 {
        return Err(Error::Reflection);
    }
    Ok(r)
}

/// Coefficients of `L'(d) = L(R^T d)` in closed form (see the module docs).
/// `R` must be orthogonal.
pub fn rotate(c: &ShCoeffs, r: &Mat3) -> ShCoeffs {
    let k = basis::consts();
    let mut out = ShCoeffs::zero();
    for ch in 0..3 {
        let l = c.channel(ch);
        out.c[0][ch] = l[0];
        // Band 1: b = (x, y, z) coefficients = (L11, L1-1, L10).
        let b = mat3_mul_vec(r, [l[3], l[1], l[2]]);
        out.c[3][ch] = b[0];
        out.c[1][ch] = b[1];
        out.c[2][ch] = b[2];
        // Band 2: Q' = R Q R^T.
        let q = band2_form(&l, &k);
        let qr = mat3_mul(r, &mat3_mul(&q, &transpose(r)));
        let [l2m2, l2m1, l20, l21, l22] = band2_coeffs(&qr, &k);
        out.c[4][ch] = l2m2;
        out.c[5][ch] = l2m1;
        out.c[6][ch] = l20;
        out.c[7][ch] = l21;
        out.c[8][ch] = l22;
    }
    out
}

/// [`rotate`] as a 9x9 matrix `M` (row-major, storage order): the rotated
/// coefficient `i` is `sum_j M[i][j] L_j` in each channel. Column `j` is the
/// rotation of the unit coefficient vector `e_j` (`rotate` is linear), so `M`
/// is block diagonal: 1, the 3x3 of band 1, the 5x5 of band 2. A GPU that
/// holds the coefficients rotates them with this matrix and no readback.
pub fn matrix(r: &Mat3) -> [[f64; 9]; 9] {
    let mut m = [[0.0; 9]; 9];
    for j in 0..9 {
        let mut e = ShCoeffs::zero();
        e.c[j] = [1.0, 0.0, 0.0];
        let col = rotate(&e, r);
        for i in 0..9 {
            m[i][j] = col.c[i][0];
        }
    }
    m
}

/// The traceless quadratic form of a channel's band 2.
fn band2_form(l: &[f64; 9], k: &basis::BasisConsts) -> Mat3 {
    let xy = 0.5 * k.k2m * l[4];
    let yz = 0.5 * k.k2m * l[5];
    let xz = 0.5 * k.k2m * l[7];
    let z0 = k.k20 * l[6];
    let d = k.k22 * l[8];
    [[-z0 + d, xy, xz], [xy, -z0 - d, yz], [xz, yz, 2.0 * z0]]
}

/// Inverse of [`band2_form`] for a traceless symmetric form:
/// `(L2-2, L2-1, L20, L21, L22)`.
fn band2_coeffs(q: &Mat3, k: &basis::BasisConsts) -> [f64; 5] {
    // Symmetrise against rounding in R Q R^T; the trace is zero up to
    // rounding, and Q_zz = 2 K20 L20 is read from the traceless part.
    let xy = 0.5 * (q[0][1] + q[1][0]);
    let yz = 0.5 * (q[1][2] + q[2][1]);
    let xz = 0.5 * (q[0][2] + q[2][0]);
    let tr = (q[0][0] + q[1][1] + q[2][2]) / 3.0;
    let zz = q[2][2] - tr;
    [
        2.0 * xy / k.k2m,
        2.0 * yz / k.k2m,
        zz / (2.0 * k.k20),
        2.0 * xz / k.k2m,
        (q[0][0] - q[1][1]) / (2.0 * k.k22),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frame;

    fn sample() -> ShCoeffs {
        // Any values: every coefficient non-zero and distinct per channel.
        let mut c = ShCoeffs::zero();
        for i in 0..9 {
            for ch in 0..3 {
                c.c[i][ch] = ((i * 3 + ch) as f64 * 0.731).sin() + 0.1 * ch as f64;
            }
        }
        c
    }

    fn assert_close(a: &ShCoeffs, b: &ShCoeffs, tol: f64) {
        for i in 0..9 {
            for ch in 0..3 {
                assert!(
                    (a.c[i][ch] - b.c[i][ch]).abs() <= tol,
                    "coeff {i} ch {ch}: {} vs {}",
                    a.c[i][ch],
                    b.c[i][ch]
                );
            }
        }
    }

    #[test]
    fn matrix_applied_to_coefficients_is_rotate_and_is_block_diagonal() {
        let c = sample();
        let r = from_yaw_pitch_roll(37.0, -21.0, 113.0);
        let m = matrix(&r);
        let want = rotate(&c, &r);
        let mut got = ShCoeffs::zero();
        for i in 0..9 {
            for j in 0..9 {
                for ch in 0..3 {
                    got.c[i][ch] += m[i][j] * c.c[j][ch];
                }
            }
        }
        // A reordering of the same f64 sums of O(1) values.
        assert_close(&got, &want, 1e-13);
        // Bands do not mix: l = 0 | 1..=3 | 4..=8.
        let band = |k: usize| [0, 1, 1, 1, 2, 2, 2, 2, 2][k];
        for i in 0..9 {
            for j in 0..9 {
                if band(i) != band(j) {
                    assert_eq!(m[i][j], 0.0, "M[{i}][{j}]");
                }
            }
        }
    }

    #[test]
    fn closed_form_matches_quadrature_transform() {
        let c = sample();
        for (y, p, r) in [
            (0.0, 0.0, 0.0),
            (90.0, 0.0, 0.0),
            (37.0, -21.0, 113.0),
            (-170.0, 89.0, 5.0),
        ] {
            let m = from_yaw_pitch_roll(y, p, r);
            // Both are exact; they differ by rounding only (values O(1)).
            assert_close(&rotate(&c, &m), &frame::transform(&c, &m), 1e-12);
        }
        // A reflection too (the three.js change of axes).
        let refl = crate::Frame::ThreeJs.from_probe();
        assert_close(&rotate(&c, &refl), &frame::transform(&c, &refl), 1e-12);
    }

    #[test]
    fn rotated_function_is_the_function_at_rotated_points() {
        // L'(R s) = L(s) pointwise, checked on the reconstructed radiance.
        let c = sample();
        let m = from_yaw_pitch_roll(12.0, 34.0, 56.0);
        let rc = rotate(&c, &m);
        for s in [[0.0, 0.0, 1.0], [0.6, 0.0, 0.8], [0.48, -0.6, 0.64]] {
            let a = c.radiance(s);
            let b = rc.radiance(mat3_mul_vec(&m, s));
            for ch in 0..3 {
                assert!((a[ch] - b[ch]).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn yaw_pitch_roll_axes_and_handedness() {
        // yaw +90 takes +z to +x; pitch +90 takes +y to +z; roll +90 takes
        // +x to +y (counter-clockwise looking from the positive axis end).
        let close = |a: [f64; 3], b: [f64; 3]| (0..3).all(|i| (a[i] - b[i]).abs() < 1e-15);
        assert!(close(
            mat3_mul_vec(&from_yaw_pitch_roll(90.0, 0.0, 0.0), [0.0, 0.0, 1.0]),
            [1.0, 0.0, 0.0]
        ));
        assert!(close(
            mat3_mul_vec(&from_yaw_pitch_roll(0.0, 90.0, 0.0), [0.0, 1.0, 0.0]),
            [0.0, 0.0, 1.0]
        ));
        assert!(close(
            mat3_mul_vec(&from_yaw_pitch_roll(0.0, 0.0, 90.0), [1.0, 0.0, 0.0]),
            [0.0, 1.0, 0.0]
        ));
        // Order: yaw first, then pitch about the fixed x axis: +z -> +x
        // (yaw 90) stays +x under pitch.
        assert!(close(
            mat3_mul_vec(&from_yaw_pitch_roll(90.0, 90.0, 0.0), [0.0, 0.0, 1.0]),
            [1.0, 0.0, 0.0]
        ));
    }

    #[test]
    fn quaternion_matches_axis_angle() {
        // 90 degrees about +y: q = (0, sin 45, 0, cos 45).
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let q = from_quaternion([0.0, h, 0.0, h]).unwrap();
        let m = rot_y(std::f64::consts::FRAC_PI_2);
        for i in 0..3 {
            for j in 0..3 {
                assert!((q[i][j] - m[i][j]).abs() < 1e-15);
            }
        }
        // Not normalised: scaled quaternion gives the same rotation.
        let q2 = from_quaternion([0.0, 2.0, 0.0, 2.0]).unwrap();
        assert!(q2
            .iter()
            .flatten()
            .zip(q.iter().flatten())
            .all(|(a, b)| (a - b).abs() < 1e-15));
        assert!(from_quaternion([0.0; 4]).is_err());
    }

    /// A latlong image of a smooth RGB function of direction, sampled at the
    /// texel directions sh9's layout assigns.
    fn image_of(
        w: usize,
        h: usize,
        f: impl Fn([f64; 3]) -> [f64; 3],
    ) -> (Vec<f32>, crate::EnvLayout) {
        use crate::layout::Layout;
        let lay = crate::EnvLayout::new(crate::LayoutKind::LatLong, w, h).unwrap();
        let mut data = vec![0f32; 3 * w * h];
        for y in 0..h {
            for x in 0..w {
                let d = lay.texel_direction(x, y).unwrap();
                let v = f(d);
                for ch in 0..3 {
                    data[3 * (y * w + x) + ch] = v[ch] as f32;
                }
            }
        }
        (data, lay)
    }

    fn env(d: [f64; 3]) -> [f64; 3] {
        // A broad lobe toward (0.6, 0.48, 0.64) on a tinted gradient.
        let s = [0.6, 0.48, 0.64];
        let c = (d[0] * s[0] + d[1] * s[1] + d[2] * s[2]).max(0.0);
        [
            1.0 + 4.0 * c.powi(3) + 0.3 * d[1],
            0.5 + 2.0 * c * c,
            0.8 - 0.2 * d[0] + c,
        ]
    }

    fn project(data: &[f32], lay: &crate::EnvLayout) -> ShCoeffs {
        use crate::layout::Layout;
        let view = crate::ImageView {
            width: lay.width(),
            height: lay.height(),
            data,
        };
        // The all-f64 projection: these tests check the rotation to 1e-9,
        // below the f32-lane kernels' rounding (`projection::lanes`, up to
        // ~1e-6 of the total flux).
        crate::projection::project_f64(&view, lay).unwrap().coeffs
    }

    #[test]
    fn yaw_by_whole_columns_equals_projecting_the_shifted_map() {
        // Yaw about +y by 360/W * k degrees permutes the latlong's columns:
        // the projection of the shifted image is the rotated projection up to
        // float summation order (1e-9 relative to L00).
        let (w, h) = (256, 128);
        let (data, lay) = image_of(w, h, env);
        let k = 37;
        let mut shifted = vec![0f32; data.len()];
        for y in 0..h {
            for x in 0..w {
                // Yaw +a moves content from column x to column x + k.
                let xs = (x + k) % w;
                for ch in 0..3 {
                    shifted[3 * (y * w + xs) + ch] = data[3 * (y * w + x) + ch];
                }
            }
        }
        let yaw = 360.0 * k as f64 / w as f64;
        let want = project(&shifted, &lay);
        let got = rotate(&project(&data, &lay), &from_yaw_pitch_roll(yaw, 0.0, 0.0));
        let scale = want.c[0][0].abs();
        assert_close(&got, &want, 1e-9 * scale);
    }

    #[test]
    fn general_rotation_equals_projecting_the_rotated_environment() {
        // L'(d) = L(R^T d) sampled on the grid and projected, vs the
        // rotated projection of L: both carry the same quadrature error of a
        // 512x256 latlong on a smooth function, measured well below 2e-4 of
        // L00 (the lobe's kink at c = 0 is the worst part).
        let (w, h) = (512, 256);
        let r = from_yaw_pitch_roll(37.0, -21.0, 113.0);
        let rt = transpose(&r);
        let (d0, lay) = image_of(w, h, env);
        let (d1, _) = image_of(w, h, |d| env(mat3_mul_vec(&rt, d)));
        let want = project(&d1, &lay);
        let got = rotate(&project(&d0, &lay), &r);
        assert_close(&got, &want, 2e-4 * want.c[0][0].abs());
    }

    #[test]
    fn matrix_input_is_checked() {
        let m = from_yaw_pitch_roll(10.0, 20.0, 30.0);
        let flat: [f64; 9] = std::array::from_fn(|k| m[k / 3][k % 3]);
        assert!(from_matrix(flat).is_ok());
        assert!(from_matrix([1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0]).is_err());
        assert!(from_matrix([1.0, 0.1, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]).is_err());
        assert!(from_matrix([f64::NAN, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]).is_err());
    }
}
