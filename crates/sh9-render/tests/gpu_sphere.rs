//! GPU images of a sphere against the CPU reference, and the shader's
//! irradiance against the core's nine-term sum.

mod common;

use common::*;
use sh9_render::cpu_ref::{self, SphereRef};
use sh9_render::*;

const W: u32 = 192;
const H: u32 = 160;

fn sphere_settings(
    c: &sh9::ShCoeffs,
    tm: ToneMap,
    exposure: f32,
    bg: Background,
) -> RenderSettings {
    let mut s = RenderSettings::new(W, H, Lighting::from_coeffs(c));
    s.tonemap = tm;
    s.exposure = exposure;
    s.background = bg;
    s.camera = OrbitCamera {
        yaw_deg: 25.0,
        pitch_deg: 15.0,
        ..Default::default()
    };
    s
}

fn reference(
    c: &sh9::ShCoeffs,
    s: &RenderSettings,
    img: &RenderedImage,
    albedo: [f32; 3],
) -> cpu_ref::RefImage {
    let r = SphereRef {
        center: [0.0; 3],
        radius: 1.0,
        albedo,
        coeffs: c,
        rotation: s.lighting.rotation,
        background: &s.background,
        exposure: s.exposure,
        tonemap: s.tonemap,
    };
    cpu_ref::render_sphere(&r, &img.camera, s.width, s.height)
}

/// The finely tessellated sphere of these tests.
fn fine_sphere(albedo: [f32; 3]) -> Scene {
    shapes::sphere_scene(512, 256, albedo)
}

#[test]
fn shader_irradiance_matches_nine_term_sum() {
    let Some(r) = renderer() else { return };
    // Grace Cathedral and a set with every coefficient distinct and of both
    // signs, so each entry of M is exercised.
    let mixed = sh9::ShCoeffs::from_flat(&std::array::from_fn(|k| {
        ((k * 7919) % 23) as f64 / 11.0 - 1.0
    }));
    for c in [grace(), mixed] {
        let ms = sh9::irradiance::matrices(&c);
        let dirs = fibonacci(5000);
        let normals: Vec<[f32; 3]> = dirs.iter().map(|d| d.map(|v| v as f32)).collect();
        let gpu = r.irradiance_at(&ms, &normals).unwrap();
        assert_eq!(gpu.len(), dirs.len());
        // f32 evaluation of a quadratic form whose matrix entries are
        // bounded by `scale`: each of the 16 products and sums rounds with
        // relative error 2^-24 ~ 6e-8, and the f32 normal differs from the
        // f64 one by ~6e-8 per component; 16 terms * scale * 1e-7 bounds
        // the error with room to spare, 3e-6 * scale is loose and still far
        // below anything visible (1/255 of the range).
        let scale: f64 = ms.iter().flatten().flatten().map(|v| v.abs()).sum::<f64>() / 3.0;
        let mut worst = 0.0f64;
        for (d, g) in dirs.iter().zip(&gpu) {
            let want = sh9::irradiance::irradiance(&c, *d);
            for ch in 0..3 {
                worst = worst.max((f64::from(g[ch]) - want[ch]).abs());
            }
        }
        assert!(
            worst <= 3e-6 * scale,
            "worst |GPU - CPU| = {worst} (scale {scale})"
        );
        eprintln!(
            "adapter {}: worst |E_gpu - E_cpu| = {worst:.2e}",
            r.gpu.info
        );
    }
}

/// Compares the interior pixels (all 8 neighbours on the sphere too) and
/// the background pixels well away from the silhouette.
///
/// Tolerance: 2 codes of 8 bits per channel, and a mean below 0.35. The
/// values differ by (a) the f32 shader against the f64 reference —
/// negligible (< 1e-5 relative, see the irradiance test); (b) the polygonal
/// sphere: with 512 x 256 segments the surface point seen through a pixel
/// and the interpolated normal differ from the exact sphere's by ~1e-4,
/// again far below a code; (c) the sRGB encoding: the reference rounds the
/// f64 value to nearest, the GPU's sRGB target encodes with its own
/// precision (D3D/Vulkan allow ~0.6 code) — a value near a rounding
/// boundary can land one code away, and both effects together two. The
/// silhouette pixels are excluded: there MSAA coverage of a polygon
/// against a true disc differs by design.
fn compare(gpu: &RenderedImage, cpu: &cpu_ref::RefImage, what: &str) {
    let mut worst = 0i32;
    let mut sum = 0i64;
    let mut n = 0i64;
    let mut bg_worst = 0i32;
    for y in 0..gpu.height {
        for x in 0..gpu.width {
            let g = gpu.rgba8(x, y).unwrap();
            let c = cpu.pixel(x, y);
            let far_from_edge = (y.saturating_sub(2)..=(y + 2).min(gpu.height - 1)).all(|yy| {
                (x.saturating_sub(2)..=(x + 2).min(gpu.width - 1))
                    .all(|xx| !cpu.hit[(yy * gpu.width + xx) as usize])
            });
            if cpu.interior(x, y) {
                for ch in 0..4 {
                    let d = (i32::from(g[ch]) - i32::from(c[ch])).abs();
                    worst = worst.max(d);
                    sum += i64::from(d);
                    n += 1;
                }
            } else if far_from_edge {
                for ch in 0..4 {
                    bg_worst = bg_worst.max((i32::from(g[ch]) - i32::from(c[ch])).abs());
                }
            }
        }
    }
    assert!(n > 1000, "{what}: too few interior pixels ({n})");
    let mean = sum as f64 / n as f64;
    eprintln!("{what}: worst {worst}, mean {mean:.3}, background worst {bg_worst}");
    assert!(worst <= 2, "{what}: interior differs by {worst} codes");
    assert!(mean < 0.35, "{what}: mean difference {mean}");
    assert!(
        bg_worst <= 1,
        "{what}: background differs by {bg_worst} codes"
    );
}

#[test]
fn gpu_sphere_matches_cpu_reference() {
    let Some(r) = renderer() else { return };
    let albedo = [0.9, 0.75, 0.6];
    let scene = r.upload(&fine_sphere(albedo)).unwrap();
    for (tm, exposure) in [
        (ToneMap::Linear, 1.0),
        (ToneMap::Reinhard, 2.0),
        (ToneMap::AcesFit, 1.5),
    ] {
        let c = grace();
        let s = sphere_settings(&c, tm, exposure, Background::Color([32, 64, 96]));
        let img = r.render(&scene, &s).unwrap();
        let cpu = reference(&c, &s, &img, albedo);
        if tm == ToneMap::Linear {
            let d = out_dir("sphere");
            img.save(&d.join("gpu.png")).unwrap();
            sh9_io::save_rgba8_png(&d.join("cpu.png"), W as usize, H as usize, &cpu.rgba8).unwrap();
        }
        compare(&img, &cpu, &format!("grace, {tm:?}, exposure {exposure}"));
    }
}

#[test]
fn rotated_environment_matches_cpu_reference() {
    let Some(r) = renderer() else { return };
    let albedo = [0.8; 3];
    let scene = r.upload(&fine_sphere(albedo)).unwrap();
    // A synthetic latlong environment: a smooth colour gradient plus a
    // bright patch, so the background shows where it is rotated to.
    let (w, h) = (128usize, 64usize);
    let layout = sh9::EnvLayout::new(sh9::LayoutKind::LatLong, w, h).unwrap();
    let mut data = Vec::with_capacity(w * h * 3);
    for y in 0..h {
        for x in 0..w {
            let bright = (40..52).contains(&x) && (20..30).contains(&y);
            let b = if bright { 4.0 } else { 0.0 };
            data.extend_from_slice(&[x as f32 / w as f32 + b, y as f32 / h as f32 + b, 0.3 + b]);
        }
    }
    let env = std::sync::Arc::new(EnvMap::new(data, w, h, layout).unwrap());
    let rot = sh9::rotation::from_yaw_pitch_roll(70.0, 20.0, -10.0);
    let c = grace();
    let mut s = sphere_settings(&c, ToneMap::Reinhard, 1.0, Background::Environment(env));
    s.lighting = Lighting::rotated(&c, &rot);
    let img = r.render(&scene, &s).unwrap();
    img.save(&out_dir("env").join("rotated.png")).unwrap();
    let rc = sh9::rotation::rotate(&c, &rot);
    let cpu = reference(&rc, &s, &img, albedo);
    compare(&img, &cpu, "rotated environment");
}

#[test]
fn l00_alone_lights_the_sphere_uniformly() {
    let Some(r) = renderer() else { return };
    let scene = r.upload(&fine_sphere([1.0; 3])).unwrap();
    let c = only("L00", 0.5);
    let s = sphere_settings(&c, ToneMap::Linear, 4.0, Background::Transparent);
    let img = r.render(&scene, &s).unwrap();
    let cpu = reference(&c, &s, &img, [1.0; 3]);
    let mut values = std::collections::BTreeSet::new();
    for y in 0..H {
        for x in 0..W {
            if cpu.interior(x, y) {
                values.insert(img.rgba8(x, y).unwrap());
            }
        }
    }
    // E = pi * L00 * Y00 everywhere: one colour (two if it sits on a
    // rounding boundary of the sRGB encoding).
    assert!(!values.is_empty() && values.len() <= 2, "{values:?}");
    let v = values.iter().next().unwrap();
    let want = tonemap::encode_srgb8((0.5 * 0.282_094_791_773_878_1 * 4.0) as f32);
    assert!(
        (i32::from(v[0]) - i32::from(want)).abs() <= 1,
        "{v:?} vs {want}"
    );
    // Transparent background: the corners are empty.
    assert_eq!(img.rgba8(0, 0).unwrap()[3], 0);
}

#[test]
fn l10_alone_is_a_top_to_bottom_gradient() {
    let Some(r) = renderer() else { return };
    let scene = r.upload(&fine_sphere([1.0; 3])).unwrap();
    let c = only("L10", 0.5);
    let mut s = RenderSettings::new(W, H, Lighting::from_coeffs(&c));
    s.exposure = 4.0;
    // Y10 is proportional to z. Seen from above (pitch 90: camera on +y,
    // +x right and, the scene's -Z being the probe's +z, +z up on screen:
    // RH2001's z-up view, `sh9 figures`'s) L10 > 0 brightens the top and
    // darkens the bottom.
    s.camera.pitch_deg = 90.0;
    let img = r.render(&scene, &s).unwrap();
    img.save(&out_dir("l10").join("l10.png")).unwrap();
    let x = W / 2;
    let col: Vec<u8> = (0..H)
        .filter_map(|y| img.rgba8(x, y).filter(|p| p[3] == 255).map(|p| p[0]))
        .collect();
    assert!(col.len() > 50, "{col:?}");
    assert!(
        col.windows(2).all(|w| w[0] >= w[1]),
        "not monotone in y: {col:?}"
    );
    assert!(col[0] > col[col.len() - 1] + 100, "{col:?}");
    // Left-right symmetric: no x dependence.
    let y = H / 2;
    let (a, b) = (
        img.rgba8(W / 2 - 20, y).unwrap(),
        img.rgba8(W / 2 + 20, y).unwrap(),
    );
    assert!(
        (i32::from(a[0]) - i32::from(b[0])).abs() <= 1,
        "{a:?} {b:?}"
    );
}
