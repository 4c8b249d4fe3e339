//! Irradiance maps from the nine coefficients (`sh9::irrmap`) and the error
//! statistics (`sh9::metrics`).

use sh9::irrmap::{irradiance_image, irradiance_image_into, irradiance_values, Quantity};
use sh9::layout::{EnvLayout, Layout, LayoutKind};
use sh9::metrics::{compare_maps, luminance, total_intensity, REC709};
use sh9::ShCoeffs;
use std::f64::consts::PI;

fn grace() -> ShCoeffs {
    // RH2001's Grace Cathedral coefficients (any varied values would do).
    ShCoeffs::from_array(sh9_testkit::GRACE_TABLE)
}

fn layouts() -> Vec<EnvLayout> {
    [
        (LayoutKind::LatLong, 37),
        (LayoutKind::Angular, 41),
        (LayoutKind::MirrorBall, 40),
        (LayoutKind::VCross, 9),
        (LayoutKind::HCross, 10),
        (LayoutKind::Faces, 11),
    ]
    .into_iter()
    .map(|(k, s)| EnvLayout::with_size(k, s).unwrap())
    .collect()
}

#[test]
fn every_layout_matches_the_nine_term_sum() {
    // The image (f32; the latlong map through its row-separable form) and
    // the f64 values (4x4 form) against the nine-term sum of RH2001 eq. 8,
    // evaluated independently at each texel's direction.
    let c = grace();
    let scale = (0..9)
        .map(|i| c.c[i].iter().fold(0.0f64, |m, v| m.max(v.abs())))
        .sum::<f64>();
    for l in layouts() {
        for q in Quantity::ALL {
            let img = irradiance_image(&c, &l, q);
            let vals = irradiance_values(&c, &l);
            let (w, h) = (l.width(), l.height());
            assert_eq!(img.len(), 3 * w * h);
            for y in 0..h {
                for x in 0..w {
                    let i = y * w + x;
                    match l
                        .texel_direction(x, y)
                        .filter(|_| l.texel_solid_angle(x, y) > 0.0)
                    {
                        Some(d) => {
                            let e = sh9::irradiance(&c, d);
                            // The reconstruction against the nine-term sum
                            // of the basis (no A_l), E/pi and E against eq. 8.
                            let r = c.radiance(d);
                            for ch in 0..3 {
                                // f64 forms: same polynomial, rounding only.
                                assert!((vals[i][ch] - e[ch]).abs() < 1e-12 * scale);
                                // f32 image: terms at most a few times the
                                // coefficient scale, f32 rounding 6e-8 each.
                                let want = match q.scale() {
                                    Some(s) => e[ch] * s,
                                    None => r[ch],
                                };
                                assert!(
                                    (img[3 * i + ch] as f64 - want).abs() < 2e-6 * scale,
                                    "{:?} {q:?} ({x},{y}) ch{ch}: {} vs {want}",
                                    l.kind(),
                                    img[3 * i + ch]
                                );
                            }
                        }
                        None => {
                            assert_eq!(vals[i], [0.0; 3]);
                            assert_eq!(&img[3 * i..3 * i + 3], &[0.0; 3]);
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn constant_environment_gives_pi_l_or_l() {
    // L = 0.5 everywhere: L00 = 0.5 sqrt(4 pi), E = pi L, E/pi = L.
    let mut c = ShCoeffs::zero();
    c.c[0] = [0.5 * (4.0 * PI).sqrt(); 3];
    let l = EnvLayout::with_size(LayoutKind::LatLong, 64).unwrap();
    let e = irradiance_image(&c, &l, Quantity::Irradiance);
    let r = irradiance_image(&c, &l, Quantity::Radiance);
    // f32 rounding of values ~1.6.
    assert!(e.iter().all(|v| (*v as f64 - 0.5 * PI).abs() < 1e-6));
    assert!(r.iter().all(|v| (*v as f64 - 0.5).abs() < 1e-6));
}

#[test]
fn into_checks_the_buffer_and_overwrites_it() {
    let l = EnvLayout::with_size(LayoutKind::Angular, 8).unwrap();
    let mut small = vec![0.0f32; 10];
    assert!(irradiance_image_into(&grace(), &l, Quantity::Irradiance, &mut small).is_err());
    // Stale content outside the disc must be cleared.
    let mut buf = vec![f32::NAN; 3 * 64];
    irradiance_image_into(&grace(), &l, Quantity::Irradiance, &mut buf).unwrap();
    assert!(buf.iter().all(|v| v.is_finite()));
    assert_eq!(&buf[0..3], &[0.0; 3], "corner texel lies outside the disc");
}

#[test]
fn quantity_names_round_trip() {
    for q in Quantity::ALL {
        assert_eq!(Quantity::from_name(q.name()), Some(q));
    }
    assert_eq!(Quantity::from_name("E/PI"), Some(Quantity::Radiance));
    assert_eq!(Quantity::from_name("flux"), None);
    assert_eq!(Quantity::default(), Quantity::Irradiance);
}

// ---------------------------------------------------------------------------
// metrics
// ---------------------------------------------------------------------------

#[test]
fn total_intensity_of_a_constant_map_is_4_pi_l() {
    // L00 = L sqrt(4 pi); Phi = 2 sqrt(pi) L00 = 4 pi L.
    let mut c = ShCoeffs::zero();
    c.c[0] = [1.0, 2.0, 3.0].map(|l| l * (4.0 * PI).sqrt());
    let phi = total_intensity(&c);
    for (ch, l) in [1.0, 2.0, 3.0].iter().enumerate() {
        assert!((phi[ch] - 4.0 * PI * l).abs() < 1e-12);
    }
    let y = REC709[0] + 2.0 * REC709[1] + 3.0 * REC709[2];
    assert!((phi[3] - 4.0 * PI * y).abs() < 1e-12);
    assert!((REC709.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    assert!((luminance([1.0; 3]) - 1.0).abs() < 1e-12);
}

#[test]
fn statistics_of_known_differences() {
    let l = EnvLayout::with_size(LayoutKind::LatLong, 64).unwrap();
    let n = l.width() * l.height();
    let exact: Vec<[f64; 3]> = (0..n).map(|i| [1.0 + (i % 7) as f64, 2.0, 4.0]).collect();
    let phi = [10.0, 20.0, 40.0, 30.0];
    // Identical maps: all zero.
    let rep = compare_maps(&exact, &exact, &l, phi).unwrap();
    for st in &rep.stats {
        assert_eq!(
            (st.max, st.mean, st.rms, st.rel_max, st.negative_texels),
            (0.0, 0.0, 0.0, 0.0, 0)
        );
    }
    assert_eq!(rep.texels, n);
    assert!((rep.solid_angle - 4.0 * PI).abs() < 1e-12);
    // A constant offset of 0.5 in R: max = mean = rms = 0.5 / Phi.
    let off: Vec<[f64; 3]> = exact.iter().map(|e| [e[0] + 0.5, e[1], e[2]]).collect();
    let r = compare_maps(&off, &exact, &l, phi).unwrap().stats[0];
    for v in [r.max, r.mean, r.rms] {
        assert!((v - 0.05).abs() < 1e-15, "{v}");
    }
    // Relative error 0.5 / E, E from 1 to 7: max 0.5, mean between.
    assert!((r.rel_max - 0.5).abs() < 1e-15);
    assert!(r.rel_mean < 0.5 && r.rel_mean > 0.5 / 7.0);
}

#[test]
fn rms_weights_by_solid_angle_and_negative_fraction_is_by_area() {
    // approx - exact = d_x (the x component of the texel direction):
    // weighted mean of |x| over the sphere is 1/2, of x^2 is 1/3; approx =
    // d_x is negative on half the sphere.
    let l = EnvLayout::with_size(LayoutKind::LatLong, 128).unwrap();
    let w = l.width();
    let mut approx = vec![[0.0; 3]; w * l.height()];
    for y in 0..l.height() {
        l.for_each_in_row(y, &mut |x, d, _| approx[y * w + x] = [d[0]; 3]);
    }
    let exact = vec![[0.0; 3]; approx.len()];
    let r = compare_maps(&approx, &exact, &l, [1.0; 4]).unwrap().stats[1];
    // Midpoint rule on a 256x128 grid: O(h^2) = (pi/128)^2 = 6e-4 relative.
    assert!((r.mean - 0.5).abs() < 1e-3, "{}", r.mean);
    assert!((r.rms - (1.0f64 / 3.0).sqrt()).abs() < 1e-3, "{}", r.rms);
    // Columns are symmetric about x = 0 (even width, none on it): exact half.
    assert!((r.negative_fraction - 0.5).abs() < 1e-12);
    assert_eq!(r.negative_texels, approx.len() / 2);
    // The max |x| is near a column centre on the equator: within h of 1.
    assert!(r.max > 0.999 && r.max <= 1.0);
    assert!(r.max_dir[0].abs() > 0.999);
}

#[test]
fn mismatched_maps_are_an_error() {
    let l = EnvLayout::with_size(LayoutKind::LatLong, 8).unwrap();
    let a = vec![[0.0; 3]; 10];
    assert!(compare_maps(&a, &a, &l, [1.0; 4]).is_err());
}
