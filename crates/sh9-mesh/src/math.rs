//! Small f64 linear algebra for node transforms and the camera: points and
//! directions ([`Vec3`]) and 4x4 affine transforms ([`Mat4`]). Matrices are
//! row-major `m[row][col]` acting on column vectors (`p' = M p`), like
//! [`sh9::Mat4`]; [`to_wgsl_cols`] converts to the column-major layout WGSL
//! expects. The 3x3 type and its products, transpose, determinant and
//! rotations are the core's ([`sh9::frame::Mat3`], [`sh9::frame`],
//! [`sh9::rotation`]): one 3x3 type for coefficients, environments and
//! meshes.

use sh9::frame::{self, Mat3};

/// A 4x4 matrix, row-major: `m[row][col]`.
pub type Mat4 = [[f64; 4]; 4];
/// A point or direction.
pub type Vec3 = [f64; 3];

/// The 4x4 identity.
pub const IDENTITY4: Mat4 = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
];

/// The product `a b`.
pub fn mul4(a: &Mat4, b: &Mat4) -> Mat4 {
    let mut r = [[0.0; 4]; 4];
    for (i, row) in r.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = (0..4).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    r
}

/// `M (p, 1)` with the perspective divide skipped (affine transforms).
pub fn transform_point(m: &Mat4, p: Vec3) -> Vec3 {
    std::array::from_fn(|i| m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3])
}

/// The upper-left 3x3 block (the linear part of an affine transform).
pub fn upper3(m: &Mat4) -> Mat3 {
    std::array::from_fn(|i| std::array::from_fn(|j| m[i][j]))
}

/// Inverse of a 3x3 matrix, `None` when (nearly) singular.
pub fn inverse3(m: &Mat3) -> Option<Mat3> {
    let d = sh9::rotation::det(m);
    let scale = m.iter().flatten().fold(0.0f64, |a, &v| a.max(v.abs()));
    if !d.is_finite() || d.abs() <= 1e-12 * scale.powi(3) || scale == 0.0 {
        return None;
    }
    let c =
        |r0: usize, c0: usize, r1: usize, c1: usize| m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0];
    // Adjugate (transposed cofactors) over the determinant.
    Some([
        [c(1, 1, 2, 2) / d, -c(0, 1, 2, 2) / d, c(0, 1, 1, 2) / d],
        [-c(1, 0, 2, 2) / d, c(0, 0, 2, 2) / d, -c(0, 0, 1, 2) / d],
        [c(1, 0, 2, 1) / d, -c(0, 0, 2, 1) / d, c(0, 0, 1, 1) / d],
    ])
}

/// The matrix that transforms normals of a model matrix: the inverse
/// transpose of its upper-left 3x3 (the upper 3x3 itself if singular),
/// embedded in a 4x4 with an identity last row and column.
pub fn normal_matrix(model: &Mat4) -> Mat4 {
    let u = upper3(model);
    let n = inverse3(&u).map(|inv| frame::transpose(&inv)).unwrap_or(u);
    let mut r = IDENTITY4;
    for i in 0..3 {
        for j in 0..3 {
            r[i][j] = n[i][j];
        }
    }
    r
}

/// `a - b`.
pub fn sub(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `a + b`.
pub fn add(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// `s a`.
pub fn scale(a: Vec3, s: f64) -> Vec3 {
    [a[0] * s, a[1] * s, a[2] * s]
}

/// The dot product.
pub fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The cross product `a x b` (right-handed).
pub fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The Euclidean length.
pub fn length(a: Vec3) -> f64 {
    dot(a, a).sqrt()
}

/// Unit vector along `a`; `a` itself when it is zero.
pub fn normalize(a: Vec3) -> Vec3 {
    let l = length(a);
    if l > 0.0 {
        scale(a, 1.0 / l)
    } else {
        a
    }
}

/// Converts a row-major matrix (`m[row][col]`) to the column-major array of
/// columns a WGSL `mat4x4<f32>` is laid out as: `out[c][r] = m[r][c]`.
pub fn to_wgsl_cols(m: &Mat4) -> [[f32; 4]; 4] {
    std::array::from_fn(|c| std::array::from_fn(|r| m[r][c] as f32))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_round_trip() {
        let m = [[2.0, 0.5, 0.0], [0.1, 1.0, 0.3], [0.0, -0.2, 3.0]];
        let inv = inverse3(&m).unwrap();
        let p = frame::mat3_mul(&m, &inv);
        for (i, row) in p.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((v - want).abs() < 1e-12);
            }
        }
        assert!(inverse3(&[[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 0.0, 1.0]]).is_none());
    }

    #[test]
    fn wgsl_columns() {
        let mut m = IDENTITY4;
        m[0][3] = 5.0; // translation x lives in the last column
        let c = to_wgsl_cols(&m);
        assert_eq!(c[3][0], 5.0);
        assert_eq!(c[0][3], 0.0);
    }
}
