//! The tile-by-tile brute force of disc layouts (`sh9::reference::tiles`)
//! against the plain sum over every texel, written out here in `f64` from
//! the layout's texel directions and solid angles (not from the code under
//! test), on analytic inputs and on the real Grace Cathedral probe read as
//! an angular map and as a mirror ball.
//!
//! Tolerance: the module's proven bound is `(4 + RUN_CHUNKS) 2^-24 Phi =
//! 1.2e-6 Phi` (`Phi = sum |L| dOmega`; `f32` products and lane sums over
//! the straddled tiles only, `f64` everywhere else), and the plain `f64`
//! loop itself rounds by at most about `S 2^-53 Phi` (1e-10 Phi at S =
//! 1e6), so every case asserts `|E_tiles - E_plain| <= 1.2e-6 Phi`. For
//! non-negative radiance the largest E is at least `Phi / 4` (the mean of
//! E over the sphere of normals is `Phi / 4`), so the same bound is 4.8e-6
//! of the largest E, and those cases also assert the 1e-5 of the largest E
//! that issue 12 asks.

mod common;
use common::*;
use sh9::layout::{EnvLayout, Layout, LayoutKind};
use sh9::reference::{cost_in_pairs, Cancelled, Source, RUN_CHUNKS, TILE_SQRT_PAIRS};
use sh9::ImageView;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

const DISCS: [LayoutKind; 2] = [LayoutKind::Angular, LayoutKind::MirrorBall];

/// The proven bound, in units of Phi.
fn bound() -> f64 {
    (4 + RUN_CHUNKS) as f64 * 2f64.powi(-24)
}

/// Largest `|a - b|` per channel over normals.
fn worst(a: &[[f64; 3]], b: &[[f64; 3]]) -> [f64; 3] {
    let mut m = [0.0f64; 3];
    for (x, y) in a.iter().zip(b) {
        for ch in 0..3 {
            m[ch] = m[ch].max((x[ch] - y[ch]).abs());
        }
    }
    m
}

/// Largest E per channel.
fn max_e(e: &[[f64; 3]]) -> [f64; 3] {
    let mut m = [0.0f64; 3];
    for v in e {
        for ch in 0..3 {
            m[ch] = m[ch].max(v[ch]);
        }
    }
    m
}

/// The axes, normals whose great circle runs through the disc's rim (the
/// back direction -z and around it) and a Fibonacci set.
fn test_normals(k: usize) -> Vec<[f64; 3]> {
    let mut v = vec![
        [1.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.0, 0.0, -1.0],
    ];
    for a in [0.0f64, 0.01, 0.2] {
        v.push([a.cos(), 0.0, a.sin()]);
        v.push([0.0, a.cos(), -a.sin()]);
    }
    v.extend(sh9::quadrature::fibonacci_sphere(k));
    v
}

fn tiles(img: &ImageView, l: &EnvLayout) -> Source {
    let s = Source::from_image(img, l).unwrap();
    assert_eq!(s.path(), "texel tiles");
    s
}

#[test]
fn one_lit_texel_gives_its_own_term() {
    // E(n) = L dOmega max(0, n . l) for the one texel: at the disc's
    // centre, on a tile corner, at the rim (where the mirror ball's
    // texels span the widest angles) and in a partial tile of an odd size.
    // Tolerance: the module's bound, 1.2e-6 Phi with Phi = L dOmega.
    for kind in DISCS {
        let l = layout(kind, 61);
        let normals = test_normals(200);
        for (x, y) in [(30, 30), (8, 16), (30, 0), (60, 30), (57, 41)] {
            let w = l.texel_solid_angle(x, y);
            let Some(d) = l.texel_direction(x, y).filter(|_| w > 0.0) else {
                panic!("{kind:?}: texel ({x}, {y}) holds no direction");
            };
            let mut data = vec![0.0f32; 3 * 61 * 61];
            data[3 * (y * 61 + x)..3 * (y * 61 + x) + 3].copy_from_slice(&[1.0, 2.0, 0.5]);
            let img = ImageView::new(61, 61, &data).unwrap();
            let got = tiles(&img, &l).irradiance_at(&normals);
            for (n, e) in normals.iter().zip(&got) {
                let want = w * dot(*n, d).max(0.0);
                for (ch, s) in [1.0, 2.0, 0.5].into_iter().enumerate() {
                    let err = (e[ch] - s * want).abs();
                    assert!(
                        err <= bound() * s * w,
                        "{kind:?} ({x}, {y}) n {n:?}: {err:e}"
                    );
                }
            }
        }
    }
}

#[test]
fn tiles_match_the_plain_sum_on_analytic_lighting() {
    // A smooth positive field, a sharp one-sided lobe (most of E from a few
    // tiles), and a signed field (the bound in Phi holds whatever the sign).
    let f = |d: [f64; 3]| {
        [
            1.0 + 0.5 * d[1] + 0.25 * d[0] * d[2],
            (8.0 * (dot(d, [0.6, 0.64, -0.48]) - 1.0)).exp(),
            d[0] - 0.3 * d[1] * d[1],
        ]
    };
    for kind in DISCS {
        for size in [64, 257] {
            let l = layout(kind, size);
            let data = render(&l, f);
            let img = ImageView::new(size, size, &data).unwrap();
            let normals = test_normals(300);
            let (want, phi) = plain_brute(&img, &l, &normals);
            let got = tiles(&img, &l).irradiance_at(&normals);
            let (err, top) = (worst(&got, &want), max_e(&want));
            for ch in 0..3 {
                assert!(
                    err[ch] <= bound() * phi[ch],
                    "{kind:?} {size} ch {ch}: {:e} Phi",
                    err[ch] / phi[ch]
                );
            }
            for ch in 0..2 {
                assert!(
                    err[ch] <= 1e-5 * top[ch],
                    "{kind:?} {size} ch {ch}: {:e} of max E",
                    err[ch] / top[ch]
                );
            }
        }
    }
}

fn shared(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared")
        .join(rel)
}

#[test]
fn real_probe_matches_the_plain_sum_on_one_and_two_threads() {
    // grace_probe.hdr (1000 x 1000, 787k texels in the disc) read as both
    // disc layouts: within the bound of the plain f64 sum, within 1e-5 of
    // the largest E (non-negative radiance), and the same bits on 1 and 2
    // threads (each normal's sum runs in one fixed order).
    let path = shared("probes/angular/grace_probe.hdr");
    let img = sh9_io::load(&path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .image;
    let view = ImageView::new(img.width, img.height, &img.data).unwrap();
    let normals = test_normals(120);
    for kind in DISCS {
        let l = EnvLayout::new(kind, img.width, img.height).unwrap();
        let (want, phi) = plain_brute(&view, &l, &normals);
        let one = on_threads(1, || tiles(&view, &l).irradiance_at(&normals));
        let two = on_threads(2, || tiles(&view, &l).irradiance_at(&normals));
        assert_eq!(one, two, "{kind:?}: 1 and 2 threads differ");
        let (err, top) = (worst(&one, &want), max_e(&want));
        for ch in 0..3 {
            let rel = err[ch] / top[ch];
            println!(
                "{kind:?} ch {ch}: {rel:.2e} of max E, {:.2e} of Phi",
                err[ch] / phi[ch]
            );
            assert!(
                err[ch] <= bound() * phi[ch],
                "{kind:?} ch {ch}: {:e} Phi",
                err[ch] / phi[ch]
            );
            assert!(rel <= 1e-5, "{kind:?} ch {ch}: {rel:e} of max E");
        }
    }
}

#[test]
fn tiles_report_progress_for_every_normal_and_can_cancel() {
    let l = layout(LayoutKind::Angular, 128);
    let data = vec![1.0f32; 3 * 128 * 128];
    let img = ImageView::new(128, 128, &data).unwrap();
    let src = tiles(&img, &l);
    let normals = sh9::quadrature::fibonacci_sphere(1000);
    let done = AtomicUsize::new(0);
    let r = src.irradiance_at_with(&normals, &|k| {
        done.fetch_add(k, Ordering::Relaxed);
        true
    });
    assert!(r.is_ok());
    assert_eq!(done.load(Ordering::Relaxed), 1000);
    let r = src.irradiance_at_with(&normals, &|_| false);
    assert_eq!(r, Err(Cancelled));
}

#[test]
fn cost_of_a_large_disc_grows_as_the_square_root_of_its_pixels() {
    // 1000 x 1000 angular: TILE_SQRT_PAIRS x 1000 a normal (below the
    // 10^6 pixels, and above the 787k texels' 128 x 888: an upper bound);
    // a 16 x 16 disc: its 256 pixels (the smaller).
    let l = layout(LayoutKind::Angular, 1000);
    assert_eq!(cost_in_pairs(&l, 10), 10 * TILE_SQRT_PAIRS * 1000);
    let l = layout(LayoutKind::Angular, 16);
    assert_eq!(cost_in_pairs(&l, 10), 10 * 256);
}
