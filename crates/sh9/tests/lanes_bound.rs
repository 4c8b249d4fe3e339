//! The f32-lane projection (latlong, cube and disc maps) against the all-f64
//! one: within the bound proved in `common::lanes_bound` on real probes and
//! on synthetic maps built to make f32 sums go wrong, and not equal to it
//! (so the lanes are really taken).

mod common;
use common::*;
use sh9::layout::{EnvLayout, Layout, LayoutKind};
use sh9::projection::{lanes, project_detailed, project_f64};
use sh9::ImageView;

/// Checks `project_detailed` against `project_f64` on `data` laid out as
/// `l` and returns the largest measured difference as a fraction of its
/// bound.
fn check(name: &str, l: &EnvLayout, data: &[f32]) -> f64 {
    let img = ImageView::new(l.width(), l.height(), data).unwrap();
    let fast = project_detailed(&img, l).unwrap();
    let exact = project_f64(&img, l).unwrap();
    let bound = lanes_bound(l, data);
    let mut worst: f64 = 0.0;
    for i in 0..9 {
        for ch in 0..3 {
            let d = (fast.coeffs.c[i][ch] - exact.coeffs.c[i][ch]).abs();
            assert!(
                d <= bound[i][ch],
                "{name} {} ch {ch}: |{} - {}| = {d:e} > bound {:e}",
                sh9::basis::NAMES[i],
                fast.coeffs.c[i][ch],
                exact.coeffs.c[i][ch],
                bound[i][ch]
            );
            if bound[i][ch] > 0.0 {
                worst = worst.max(d / bound[i][ch]);
            }
        }
    }
    // The solid angles stay f64 on both paths (summed in another order).
    assert!((fast.solid_angle_sum - exact.solid_angle_sum).abs() < 1e-12);
    eprintln!("{name}: worst difference {worst:.2e} of the bound");
    worst
}

#[test]
fn bound_factors_are_the_documented_ones() {
    assert_eq!(lanes::bound_factors(), bound_factors());
    assert_eq!(lanes::TERMS_PER_LANE, 16);
}

#[test]
fn real_probes_are_within_the_bound() {
    let mut any = 0.0f64;
    for (rel, kind) in [
        ("latlong/grace_latlong_512x256.hdr", LayoutKind::LatLong),
        ("latlong/stpeters_latlong_1500x750.hdr", LayoutKind::LatLong),
        ("polyhaven/royal_esplanade_1k.hdr", LayoutKind::LatLong),
        ("polyhaven/venice_sunset_1k.hdr", LayoutKind::LatLong),
        ("cross/grace_cross.hdr", LayoutKind::VCross),
        ("cross/stpeters_cross.hdr", LayoutKind::VCross),
        ("angular/grace_probe.hdr", LayoutKind::Angular),
        ("angular/grace_probe.hdr", LayoutKind::MirrorBall),
    ] {
        let path = sh9_testkit::probe(rel);
        let img = sh9_io::load(&path)
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
            .image;
        let l = EnvLayout::new(kind, img.width, img.height).unwrap();
        any = any.max(check(rel, &l, &img.data));
    }
    // The lanes change the last bits: a measured difference of exactly 0
    // everywhere would mean the f64 path was taken.
    assert!(any > 0.0);
}

/// xorshift in [0, 1).
fn rng(seed: u64) -> impl FnMut() -> f64 {
    let mut s = seed;
    move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Maps meant to make f32 sums fail: a sun 1e6 times the sky (a few
/// texels carry the sums, the rest round away), values that use every
/// mantissa bit, signs alternating texel by texel (the coefficients cancel
/// to almost nothing while `F` is large), huge values, values whose
/// products underflow f32, and sizes that are not
/// multiples of the step or block (the f64 tails).
fn adversarial(l: &EnvLayout, which: usize) -> Vec<f32> {
    let (w, h) = (l.width(), l.height());
    let mut r = rng(0x5eed + which as u64);
    let mut data = vec![0.0f32; 3 * w * h];
    for y in 0..h {
        for x in 0..w {
            for ch in 0..3 {
                let i = 3 * (y * w + x) + ch;
                data[i] = match which {
                    0 => {
                        if (x + 3 * y) % 97 == 0 {
                            1e6
                        } else {
                            1e-3 * (1.0 + r()) as f32
                        }
                    }
                    1 => (1.0 + r()) as f32 * 2f32.powi((r() * 40.0) as i32 - 20),
                    2 => {
                        let s = if (x + y + ch) % 2 == 0 { 1.0 } else { -1.0 };
                        s * (1.0 + 1e-3 * r()) as f32
                    }
                    3 => (1.0 - 2.0 * r()) as f32 * 1e30,
                    // Products below f32's normal range (2^-126).
                    _ => (1.0 + r()) as f32 * 1e-33,
                };
            }
        }
    }
    data
}

#[test]
fn adversarial_maps_are_within_the_bound() {
    let sizes = [
        (LayoutKind::LatLong, 1030, 515),
        (LayoutKind::LatLong, 64, 32),
        (LayoutKind::LatLong, 6, 3),
        (LayoutKind::VCross, 3 * 300, 4 * 300),
        (LayoutKind::HCross, 4 * 21, 3 * 21),
        (LayoutKind::Faces, 133, 6 * 133),
        // Disc sides: whole blocks and a padded step (1000), the centre
        // column and a short row (301), tiny discs.
        (LayoutKind::Angular, 1000, 1000),
        (LayoutKind::Angular, 301, 301),
        (LayoutKind::MirrorBall, 301, 301),
        (LayoutKind::MirrorBall, 64, 64),
        (LayoutKind::Angular, 3, 3),
    ];
    for (kind, w, h) in sizes {
        let l = EnvLayout::new(kind, w, h).unwrap();
        for which in 0..5 {
            let data = adversarial(&l, which);
            check(&format!("{} {w}x{h} map {which}", kind.name()), &l, &data);
        }
    }
}
