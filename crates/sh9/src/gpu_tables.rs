//! What a GPU projector (RH2001 eq. 10 as a compute shader, e.g.
//! `sh9-render`'s `project.wgsl`, run natively by wgpu and in the browser by
//! WebGPU) needs from the core, computed in f64 and rounded once to f32: the
//! latlong per-row and per-column integrals, the cube's per-texel solid
//! angles, the six faces of a cube image in the order and orientation the
//! shader reads, and the WGSL constants. Nothing here re-derives a formula;
//! each value is one of the core's (see [`crate::layout::LatLong`] and
//! [`crate::layout::CubeLayout`]). No GPU code lives here: this is the data, so
//! every front end (wgpu, wasm) uploads the same tables.

use crate::basis;
use crate::image::ImageView;
use crate::layout::{CubeArrangement, CubeFace, CubeLayout, EnvLayout, LatLong, Layout};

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
/// [`crate::layout::latlong::ColumnIntegrals`]; `sin^2 = dphi - cos^2`).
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
    let [c1, c2, c3, c4, c5] = crate::irradiance::matrix_constants();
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

/// The rotation uniform of `project.wgsl`'s `rotate` for the lighting turned
/// by `r` (orthogonal): the core's 9x9 matrix ([`crate::rotation::matrix`],
/// the convention of [`crate::rotation::rotate`]), row `i` at floats
/// `12 i .. 12 i + 9` (a WGSL uniform array of 27 `vec4<f32>`).
pub fn rotation_uniform(r: &crate::frame::Mat3) -> [f32; 108] {
    let m = crate::rotation::matrix(r);
    let mut out = [0f32; 108];
    for (i, row) in m.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            out[12 * i + j] = *v as f32;
        }
    }
    out
}

/// The six faces of a cube image (`layout` must be a cube layout of face
/// edge `f`), layers `+X -X +Y -Y +Z -Z` ([`CubeFace::ALL`]), each `f x f`
/// RGB row-major in the face's own orientation (row 0 = top, `t = -1`):
/// what a GPU cube texture holds. Each texel is found through the core's
/// `direction_to_pixel` at the texel centre, so every arrangement (and the
/// cross's rotated -Z face) is read the way the CPU projection reads it.
pub fn cube_faces(img: &ImageView, layout: &EnvLayout, f: usize) -> [Vec<f32>; 6] {
    CubeFace::ALL.map(|face| face_pixels(img, layout, face, f))
}

fn face_pixels(img: &ImageView, layout: &EnvLayout, face: CubeFace, f: usize) -> Vec<f32> {
    let mut out = Vec::with_capacity(3 * f * f);
    let c = |i: usize| (2 * i + 1) as f64 / f as f64 - 1.0;
    for j in 0..f {
        for i in 0..f {
            let p = layout.direction_to_pixel(face.dir(c(i), c(j)));
            let [x0, y0, x1, y1] = p.region;
            let x = (p.x.floor() as usize).clamp(x0, x1 - 1);
            let y = (p.y.floor() as usize).clamp(y0, y1 - 1);
            out.extend_from_slice(&img.pixel(x, y));
        }
    }
    out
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
    fn cube_faces_put_each_face_in_its_layer_for_every_arrangement() {
        use crate::layout::LayoutKind;
        let f = 4;
        for kind in [LayoutKind::VCross, LayoutKind::HCross, LayoutKind::Faces] {
            let layout = EnvLayout::with_size(kind, f).unwrap();
            let (w, h) = (layout.width(), layout.height());
            // Each texel holds the CubeFace::ALL index of the face its centre
            // looks at (largest axis, sign): 1..=6, 0 outside the cross.
            let mut data = vec![0f32; 3 * w * h];
            for y in 0..h {
                for x in 0..w {
                    if let Some(d) = layout.texel_direction(x, y) {
                        let a = (0..3)
                            .max_by(|&i, &j| d[i].abs().total_cmp(&d[j].abs()))
                            .unwrap();
                        let v = (2 * a + usize::from(d[a] < 0.0) + 1) as f32;
                        data[3 * (w * y + x)..3 * (w * y + x) + 3].fill(v);
                    }
                }
            }
            let img = ImageView::new(w, h, &data).unwrap();
            let faces = cube_faces(&img, &layout, f);
            for (k, face) in faces.iter().enumerate() {
                assert_eq!(face.len(), 3 * f * f);
                assert!(
                    face.iter().all(|&v| v == (k + 1) as f32),
                    "{kind:?} face {k}: {face:?}"
                );
            }
        }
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
