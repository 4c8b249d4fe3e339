//! Rotating the environment: one matrix for the lighting and the background.

use sh9::frame::{mat3_mul, transform, Mat3};
use sh9::rotation::{rot_x, rot_y};
use sh9::ShCoeffs;

/// `R = R_y(yaw) R_x(pitch)`, row-major: the environment is first tilted
/// about +x by `pitch`, then turned about +y (up) by `yaw`, both in degrees
/// and right-handed (positive yaw takes +z toward +x). A feature of the map
/// at direction `v` appears at `R v`.
pub fn rotation_matrix(yaw_deg: f64, pitch_deg: f64) -> Mat3 {
    mat3_mul(&rot_y(yaw_deg.to_radians()), &rot_x(pitch_deg.to_radians()))
}

/// Coefficients of the environment rotated by `R`: `L'(d) = L(R^T d)`,
/// exact for l <= 2 ([`sh9::frame::transform`]).
pub fn rotate(c: &ShCoeffs, yaw_deg: f64, pitch_deg: f64) -> ShCoeffs {
    if yaw_deg == 0.0 && pitch_deg == 0.0 {
        return *c;
    }
    transform(c, &rotation_matrix(yaw_deg, pitch_deg))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quarter_yaw_takes_z_to_x_and_moves_the_dipole() {
        let r = rotation_matrix(90.0, 0.0);
        let z = sh9::frame::mat3_mul_vec(&r, [0.0, 0.0, 1.0]);
        assert!((z[0] - 1.0).abs() < 1e-12 && z[2].abs() < 1e-12);
        // Light from +z only in the dipole term L10 (Y10 ~ z): after the
        // quarter turn it must sit in L11 (Y11 ~ x), same value.
        let mut c = ShCoeffs::zero();
        c.c[2] = [1.0, 2.0, 3.0];
        let out = rotate(&c, 90.0, 0.0);
        for ch in 0..3 {
            // transform() integrates degree-4 polynomials exactly; 1e-12 is
            // f64 rounding over its 128 nodes.
            assert!((out.c[3][ch] - c.c[2][ch]).abs() < 1e-12);
            assert!(out.c[2][ch].abs() < 1e-12);
        }
    }

    #[test]
    fn pitch_takes_y_toward_z() {
        let r = rotation_matrix(0.0, 90.0);
        let y = sh9::frame::mat3_mul_vec(&r, [0.0, 1.0, 0.0]);
        assert!((y[2] - 1.0).abs() < 1e-12);
    }
}
