//! The tables the projection shader reads, computed in f64 by the sh9 core
//! and rounded once to f32: the latlong per-row and per-column integrals and
//! the cube's per-texel solid angles. Nothing here re-derives a formula;
//! each value is one of the core's (see `sh9::layout::latlong` and
//! `sh9::layout::cube`).

use sh9::basis;
use sh9::layout::{CubeArrangement, CubeLayout, LatLong, Layout};

/// Latlong row factors, 12 f32 (3 vec4) per row. With the core's polar
/// integrals `p1, pc, ps, psc, pss, pcc` of the row's band, the column's
/// integral `dphi = 2 pi / W` and the basis constants `k`, the exact
/// integral of each `Y_lm` over texel (x, y) is (as in
/// `sh9::projection::latlong_row`, which sums the columns first):
///
/// | coefficient | weight |
/// |---|---|
/// | L00  | `k00 p1 dphi` |
/// | L1-1 | `k1 pc dphi` |
/// | L10  | `k1 ps * cos(x)` |
/// | L11  | `k1 ps * sin(x)` |
/// | L2-2 | `k2m psc * sin(x)` |
/// | L2-1 | `k2m psc * cos(x)` |
/// | L20  | `3 k20 pss * cos2(x) - k20 p1 dphi` |
/// | L21  | `k2m pss * sincos(x)` |
/// | L22  | `k22 pss * sin2(x) - k22 pcc dphi` |
///
/// where `cos(x)`, `sin(x)`, `cos2(x)`, `sincos(x)`, `sin2(x)` are the
/// column integrals ([`latlong_cols`]). Row layout:
/// `[k00 p1 dphi, k1 pc dphi, k1 ps, k2m psc | 3 k20 pss, k20 p1 dphi, k2m pss,
/// k22 pss | k22 pcc dphi, p1 dphi (the solid angle of a texel), 0, 0]`.
pub fn latlong_rows(ll: &LatLong) -> Vec<f32> {
    let k = basis::consts();
    let dphi = ll.column_integrals().dphi;
    let mut out = Vec::with_capacity(12 * ll.height());
    for y in 0..ll.height() {
        let p = ll.row_integrals(y);
        let row = [
            k.k00 * p.p1 * dphi,
            k.k1 * p.pc * dphi,
            k.k1 * p.ps,
            k.k2m * p.psc,
            3.0 * k.k20 * p.pss,
            k.k20 * p.p1 * dphi,
            k.k2m * p.pss,
            k.k22 * p.pss,
            k.k22 * p.pcc * dphi,
            p.p1 * dphi,
            0.0,
            0.0,
        ];
        out.extend(row.iter().map(|&v| v as f32));
    }
    out
}

/// Latlong column integrals, 8 f32 (2 vec4) per column:
/// `[cos, sin, cos^2, sin cos | sin^2, 0, 0, 0]`, each the exact integral of
/// that function of phi over the column (the core's
/// [`sh9::layout::latlong::ColumnIntegrals`]; `sin^2 = dphi - cos^2`).
pub fn latlong_cols(ll: &LatLong) -> Vec<f32> {
    let c = ll.column_integrals();
    let mut out = Vec::with_capacity(8 * ll.width());
    for x in 0..ll.width() {
        let row = [
            c.cos[x],
            c.sin[x],
            c.cos2[x],
            c.sincos[x],
            c.dphi - c.cos2[x],
            0.0,
            0.0,
            0.0,
        ];
        out.extend(row.iter().map(|&v| v as f32));
    }
    out
}

/// Solid angle of each texel of one cube face of edge `f`, row-major (the
/// core's four-corner arctan formula; the same table for all six faces).
pub fn cube_omega(f: usize) -> Vec<f32> {
    // Stacked faces: +X is the top f x f square, in its own orientation.
    let cube = CubeLayout::new(CubeArrangement::Stacked, f);
    let mut out = Vec::with_capacity(f * f);
    for j in 0..f {
        for i in 0..f {
            out.push(cube.texel_solid_angle(i, j) as f32);
        }
    }
    out
}

/// The WGSL constants the shader takes from the core: the basis constants
/// (RH2001 eq. 3) and c1..c5 (RH2001 eq. 12), printed with 9 significant
/// digits (enough to round-trip an f32).
pub fn wgsl_constants() -> String {
    let k = basis::consts();
    let [c1, c2, c3, c4, c5] = sh9::irradiance::matrix_constants();
    let consts = [
        ("K00", k.k00),
        ("K1", k.k1),
        ("K2M", k.k2m),
        ("K20", k.k20),
        ("K22", k.k22),
        ("C1", c1),
        ("C2", c2),
        ("C3", c3),
        ("C4", c4),
        ("C5", c5),
    ];
    consts
        .iter()
        .map(|(n, v)| format!("const {n}: f32 = {:.9e};\n", *v as f32))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cube_omega_sums_to_a_sixth_of_the_sphere() {
        let s: f64 = cube_omega(16).iter().map(|&v| v as f64).sum();
        // f32 rounding of 256 values of ~0.008: well under 1e-6.
        assert!((s - 4.0 * std::f64::consts::PI / 6.0).abs() < 1e-6, "{s}");
    }

    #[test]
    fn latlong_rows_solid_angles_sum_to_the_sphere() {
        let ll = LatLong::new(32, 16);
        let rows = latlong_rows(&ll);
        let s: f64 = (0..16).map(|y| rows[12 * y + 9] as f64 * 32.0).sum();
        // 16 f32-rounded rows: relative error ~1e-7.
        assert!((s - 4.0 * std::f64::consts::PI).abs() < 1e-5, "{s}");
    }

    #[test]
    fn wgsl_constants_name_every_constant() {
        let s = wgsl_constants();
        for n in [
            "K00", "K1", "K2M", "K20", "K22", "C1", "C2", "C3", "C4", "C5",
        ] {
            assert!(s.contains(&format!("const {n}: f32 = ")), "{n} in {s}");
        }
    }
}
