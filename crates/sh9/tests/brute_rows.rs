//! The row-by-row brute force (`sh9::reference::arcs` for latlong,
//! `sh9::reference::segments` for cube layouts) against the plain sum over every texel, written out here in `f64` from the layout's
//! texel directions and solid angles (not from the code under test).
//!
//! Tolerance: the modules' rounding bounds are about `6 W 2^-53 Phi`
//! (`Phi = sum |L| dOmega`) and `4 f 2^-53 Phi`, 1e-13 Phi at the widths
//! used here, and the
//! plain `f64` loop itself rounds by up to about `S 2^-53 Phi` (S <= 32768:
//! 4e-12 Phi). So every case asserts `|E_rows - E_plain| <= 1e-11 Phi`, far
//! inside the 1e-5 the issue asks for (the `f32` texel kernel's own bound is
//! 4e-6 Phi), and the real probe also per normal relative to E itself.

mod common;
use common::*;
use sh9::layout::{EnvLayout, Layout, LayoutKind};
use sh9::reference::{reference_map, Cancelled, Source};
use sh9::ImageView;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Largest `|a - b| / Phi` over normals and channels.
fn worst(a: &[[f64; 3]], b: &[[f64; 3]], phi: [f64; 3]) -> f64 {
    let mut m: f64 = 0.0;
    for (x, y) in a.iter().zip(b) {
        for ch in 0..3 {
            m = m.max((x[ch] - y[ch]).abs() / phi[ch]);
        }
    }
    m
}

/// Normals that probe the arc logic: the poles, the equator, directions at
/// column centres and column edges of the input, and a Fibonacci set.
fn test_normals(input_w: usize) -> Vec<[f64; 3]> {
    let mut v = vec![
        [0.0, 1.0, 0.0],
        [0.0, -1.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 0.0, -1.0],
    ];
    for k in 0..8 {
        // Column centres (k + 1/2) / W and column edges k / W of phi.
        for off in [0.5, 0.0] {
            let phi = 2.0 * std::f64::consts::PI * ((k as f64 * 3.0 + off) / input_w as f64 - 0.5);
            for ny in [0.0f64, 0.3, -0.7] {
                let r = (1.0 - ny * ny).sqrt();
                v.push([r * phi.sin(), ny, r * phi.cos()]);
            }
        }
    }
    v.extend(sh9::quadrature::fibonacci_sphere(300));
    v
}

fn rows(img: &ImageView, l: &EnvLayout) -> Source {
    let s = Source::from_image(img, l).unwrap();
    let want = if l.kind() == LayoutKind::LatLong {
        "latlong rows"
    } else {
        "cube rows"
    };
    assert_eq!(s.path(), want);
    s
}

/// A smooth positive field, a sharp one-sided lobe, and a signed field.
fn analytic(d: [f64; 3]) -> [f64; 3] {
    [
        1.0 + 0.5 * d[1] + 0.25 * d[0] * d[2],
        (8.0 * (dot(d, [0.6, 0.64, 0.48]) - 1.0)).exp(),
        d[0] - 0.3 * d[1] * d[1],
    ]
}

#[test]
fn rows_match_the_plain_sum_on_analytic_lighting() {
    // A smooth positive field, a sharp one-sided lobe, and a signed field:
    // the arcs must agree whatever the sign of L.
    for (kind, size) in [
        (LayoutKind::LatLong, 64),
        (LayoutKind::VCross, 16),
        (LayoutKind::HCross, 9),
        (LayoutKind::Faces, 1),
        (LayoutKind::Faces, 12),
    ] {
        let l = layout(kind, size);
        let data = render(&l, analytic);
        let img = ImageView::new(l.width(), l.height(), &data).unwrap();
        let normals = test_normals(l.width());
        let (want, phi) = plain_brute(&img, &l, &normals);
        let got = rows(&img, &l).irradiance_at(&normals);
        let err = worst(&got, &want, phi);
        assert!(err < 1e-11, "{kind:?} {size}: worst error {err:e} of Phi");
    }
}

#[test]
fn cube_rows_match_the_plain_sum_for_one_lit_texel_at_face_edges() {
    // One texel lit per case, at the first and last column of a face row
    // (the ends of a run), in the turned -Z face of a vertical cross too.
    let l = layout(LayoutKind::VCross, 8);
    let (w, h) = (l.width(), l.height());
    let normals = test_normals(w);
    for (x, y) in [
        (8, 0),
        (15, 7),
        (0, 9),
        (23, 12),
        (8, 24),
        (15, 31),
        (12, 27),
    ] {
        let mut data = vec![0.0f32; 3 * w * h];
        data[3 * (y * w + x)..3 * (y * w + x) + 3].copy_from_slice(&[1.0, 2.0, 3.0]);
        let img = ImageView::new(w, h, &data).unwrap();
        let (want, phi) = plain_brute(&img, &l, &normals);
        let got = rows(&img, &l).irradiance_at(&normals);
        let err = worst(&got, &want, phi);
        assert!(err < 1e-11, "texel ({x}, {y}): worst error {err:e} of Phi");
    }
}

#[test]
fn rows_match_the_plain_sum_for_one_lit_texel_at_every_position_of_a_row() {
    // One texel lit per case: the arc must include it exactly when
    // n . l > 0, at the wrap-around column 0 / W-1 too.
    let l = layout(LayoutKind::LatLong, 16);
    let (w, h) = (l.width(), l.height());
    let normals = test_normals(w);
    for (x, y) in [(0, 3), (w - 1, 3), (w / 2, 0), (5, h - 1), (11, h / 2)] {
        let mut data = vec![0.0f32; 3 * w * h];
        data[3 * (y * w + x)..3 * (y * w + x) + 3].copy_from_slice(&[1.0, 2.0, 3.0]);
        let img = ImageView::new(w, h, &data).unwrap();
        let (want, phi) = plain_brute(&img, &l, &normals);
        let got = rows(&img, &l).irradiance_at(&normals);
        let err = worst(&got, &want, phi);
        assert!(err < 1e-11, "texel ({x}, {y}): worst error {err:e} of Phi");
    }
}

#[test]
fn rows_match_the_plain_sum_on_a_real_probe_for_every_output_layout() {
    // Royal Esplanade reduced to 128x64; outputs in three layouts.
    let (img, l) =
        sh9_testkit::probes::small("polyhaven/royal_esplanade_1k.hdr", LayoutKind::LatLong, 8)
            .expect("the shared probe royal_esplanade_1k.hdr");
    check_probe(&img, &l);
}

#[test]
fn cube_rows_match_the_plain_sum_on_a_real_cross() {
    // St Peter's cross reduced to 6 x 32^2 faces.
    let (img, l) = sh9_testkit::probes::small("cross/stpeters_cross.hdr", LayoutKind::VCross, 8)
        .expect("the shared probe stpeters_cross.hdr");
    check_probe(&img, &l);
}

/// A real probe against the plain sum in three output layouts, and the
/// f32 texel kernel within its bound.
fn check_probe(img: &sh9_io::Image, l: &EnvLayout) {
    let view = ImageView::new(img.width, img.height, &img.data).unwrap();
    let src = rows(&view, l);
    let plain_src = Source::texels(&view, l).unwrap();
    for (kind, size) in [
        (LayoutKind::LatLong, 16),
        (LayoutKind::VCross, 6),
        (LayoutKind::Angular, 12),
    ] {
        let out = layout(kind, size);
        let (idx, normals) = sh9::reference::map_normals(&out);
        let (want, phi) = plain_brute(&view, l, &normals);
        let map = reference_map(&view, l, &out).unwrap();
        let got: Vec<[f64; 3]> = idx.iter().map(|&i| map[i]).collect();
        assert_eq!(got, src.irradiance_at(&normals));
        let err = worst(&got, &want, phi);
        assert!(err < 1e-11, "{kind:?}: worst error {err:e} of Phi");
        // Per normal, relative to E itself: every normal of these probes
        // sees light (E >= 1e-3 Phi), so 1e-11 Phi is below 1e-8 of E.
        for (g, p) in got.iter().zip(&want) {
            for ch in 0..3 {
                assert!(p[ch] > 1e-3 * phi[ch], "{kind:?}: a dark normal {p:?}");
                assert!(
                    (g[ch] - p[ch]).abs() <= 1e-8 * p[ch],
                    "{kind:?}: {g:?} vs {p:?}"
                );
            }
        }
        // The f32 texel kernel agrees within its own bound (4e-6 Phi).
        let k = plain_src.irradiance_at(&normals);
        let err = worst(&k, &want, phi);
        assert!(err < 4e-6, "{kind:?}: texel kernel {err:e} of Phi");
    }
}

#[test]
fn rows_report_progress_for_every_normal_and_can_cancel() {
    let l = layout(LayoutKind::LatLong, 512);
    let data = vec![1.0f32; 3 * l.width() * l.height()];
    let img = ImageView::new(l.width(), l.height(), &data).unwrap();
    let src = rows(&img, &l);
    let normals = sh9::quadrature::fibonacci_sphere(100);
    let done = AtomicUsize::new(0);
    let r = src.irradiance_at_with(&normals, &|k| {
        done.fetch_add(k, Ordering::Relaxed);
        true
    });
    assert!(r.is_ok());
    assert_eq!(done.load(Ordering::Relaxed), 100);
    // 512 rows in blocks of 2^15 / 1024 = 32: 16 blocks; stop after the first.
    let calls = AtomicUsize::new(0);
    let r = src.irradiance_at_with(&normals, &|_| {
        calls.fetch_add(1, Ordering::Relaxed);
        false
    });
    assert_eq!(r, Err(Cancelled));
    assert_eq!(calls.load(Ordering::Relaxed), 1);
}

#[test]
fn disc_layouts_take_the_tile_path() {
    for kind in [LayoutKind::Angular, LayoutKind::MirrorBall] {
        let l = layout(kind, 8);
        let data = vec![1.0f32; 3 * l.width() * l.height()];
        let img = ImageView::new(l.width(), l.height(), &data).unwrap();
        assert_eq!(Source::from_image(&img, &l).unwrap().path(), "texel tiles");
        assert_eq!(Source::texels(&img, &l).unwrap().path(), "texels");
    }
}

#[test]
fn cost_counts_rows_for_latlong_and_texels_otherwise() {
    // Latlong 1024x512: 512 rows, ROW_STEP_PAIRS each; a cross of 8^2
    // faces: 6 x 8 face rows, ROW_STEP_PAIRS each; a disc: its texels.
    let cost = sh9::reference::cost_in_pairs;
    assert_eq!(
        cost(&layout(LayoutKind::LatLong, 512), 10),
        10 * 512 * sh9::reference::ROW_STEP_PAIRS
    );
    assert_eq!(
        cost(&layout(LayoutKind::VCross, 8), 10),
        10 * 48 * sh9::reference::ROW_STEP_PAIRS
    );
    // An angular map of 8x8: its 64 pixels (fewer than TILE_SQRT_PAIRS
    // sqrt(64); tests/brute_tiles.rs has a large disc).
    let ang = layout(LayoutKind::Angular, 8);
    assert_eq!(cost(&ang, 10), 10 * 64);
}
