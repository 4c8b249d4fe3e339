//! Determinism across thread counts, for every layout and every
//! projection path: the nine-coefficient fast paths (latlong's exact texel
//! integrals, the disc and cube loops), the general N-band projection and
//! the brute-force reference. ARCHITECTURE.md names this file as the guard
//! of the invariant "the same input gives the same bits on any number of
//! threads" (researchers diff outputs across machines).

mod common;
use common::*;
use sh9::layout::{Layout, LayoutKind};
use sh9::projection::project_detailed;
use sh9::reference::reference_irradiance;
use sh9::ImageView;

/// Sizes with several row blocks (the projection sums 16 rows per task)
/// and a last block that is not full, so a split that depended on the
/// thread count would show.
fn size_of(kind: LayoutKind) -> usize {
    match kind {
        LayoutKind::LatLong => 61,
        LayoutKind::Angular | LayoutKind::MirrorBall => 97,
        _ => 13,
    }
}

/// A smooth map with every band present, and a bright spot so that the
/// sums mix large and small terms (where a changed order would round
/// differently).
fn light(d: [f64; 3]) -> [f64; 3] {
    let spot = if d[1] > 0.95 { 500.0 } else { 0.0 };
    [
        1.0 + d[0] * d[1] + spot,
        2.0 + d[2] * d[2] * d[0],
        (3.0 * d[0]).sin() + 2.0,
    ]
}

#[test]
fn every_layout_projects_to_the_same_bits_on_1_to_4_threads() {
    for kind in LayoutKind::ALL {
        let l = layout(kind, size_of(kind));
        let data = render(&l, light);
        let img = ImageView::new(l.width(), l.height(), &data).unwrap();
        let run = |n| on_threads(n, || project_detailed(&img, &l).unwrap());
        let one = run(1);
        for n in 2..=4 {
            let p = run(n);
            // Bit equality: no tolerance, the claim is exact.
            assert_eq!(p.coeffs.to_flat(), one.coeffs.to_flat(), "{kind:?}, {n}");
            assert_eq!(p.solid_angle_sum, one.solid_angle_sum, "{kind:?}, {n}");
        }
    }
}

#[test]
fn n_band_projection_is_the_same_bits_on_1_and_3_threads() {
    for kind in [LayoutKind::LatLong, LayoutKind::Angular, LayoutKind::VCross] {
        let l = layout(kind, size_of(kind));
        let data = render(&l, light);
        let img = ImageView::new(l.width(), l.height(), &data).unwrap();
        let run = |n| on_threads(n, || sh9::sh::project::project(&img, &l, 6).unwrap());
        assert_eq!(run(1).c, run(3).c, "{kind:?}");
    }
}

#[test]
fn reference_irradiance_is_the_same_bits_on_1_and_3_threads() {
    let l = layout(LayoutKind::LatLong, 24);
    let data = render(&l, light);
    let img = ImageView::new(l.width(), l.height(), &data).unwrap();
    // More normals than one task holds, so several tasks run in parallel.
    let normals: Vec<[f64; 3]> = (0..100)
        .map(|k| {
            let z = 1.0 - 2.0 * (k as f64 + 0.5) / 100.0;
            let r = (1.0 - z * z).sqrt();
            let phi = k as f64 * 2.399_963_229_728_653;
            [r * phi.cos(), r * phi.sin(), z]
        })
        .collect();
    let run = |n| on_threads(n, || reference_irradiance(&img, &l, &normals).unwrap());
    assert_eq!(run(1), run(3));
}
