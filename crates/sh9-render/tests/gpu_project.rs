//! The GPU projector against the CPU core (f64): analytic maps first, then
//! the shared probes; determinism run to run.
//!
//! Tolerance: 1e-5 relative L2 over the 27 numbers (issue #13). The GPU sums
//! in f32 (24-bit mantissa, unit roundoff 6e-8) through a pairwise tree of
//! depth log2(S) ~ 20, with tables rounded once from f64: the expected error
//! is a few 1e-7, so 1e-5 leaves a margin of ~30 and still catches any wrong
//! weight, texel or order (those give errors of 1e-3 and more).

mod common;

use sh9::layout::{CubeFace, EnvLayout, LayoutKind};
use sh9::ImageView;
use sh9_render::project::{self, EnvFormat, GpuEnvMap, GpuProjector, ProjectionPlan};

const TOL: f64 = 1e-5;

/// A device and its projector (built once per test: compiling the shader
/// is most of a small map's time on lavapipe).
struct Ctx(sh9_render::Gpu, GpuProjector);

fn ctx() -> Option<Ctx> {
    let gpu = common::gpu()?;
    let p = GpuProjector::new(&gpu).unwrap();
    Some(Ctx(gpu, p))
}

fn cpu(img: &ImageView, layout: &EnvLayout) -> sh9::ShCoeffs {
    sh9::project(img, layout).unwrap()
}

/// Projects on the GPU and checks it against the CPU within `TOL`;
/// `rgba16float` is compared with the CPU projection of the same image
/// rounded to f16 (what the texture holds).
fn check(g: &Ctx, name: &str, w: usize, h: usize, data: &[f32], kind: LayoutKind) {
    let layout = EnvLayout::new(kind, w, h).unwrap();
    for format in [EnvFormat::Rgba32Float, EnvFormat::Rgba16Float] {
        let rounded: Vec<f32> = match format {
            EnvFormat::Rgba32Float => data.to_vec(),
            EnvFormat::Rgba16Float => data
                .iter()
                .map(|&v| half::f16::from_f32(v).to_f32())
                .collect(),
        };
        let img = ImageView::new(w, h, &rounded).unwrap();
        let want = cpu(&img, &layout);
        let got = g.1.project_image(&g.0, &img, &layout, format).unwrap();
        let e = common::rel_l2(&got.coeffs, &want);
        eprintln!("{name} {format:?}: relative L2 {e:.2e}");
        assert!(e < TOL, "{name} {format:?}: relative L2 {e:e}");
        // The solid angles are the core's: they sum to 4 pi (f32 sums of
        // ~1e6 positive terms: relative error well under 1e-6).
        let sa = got.solid_angle_sum;
        assert!(
            (sa / (4.0 * std::f64::consts::PI) - 1.0).abs() < 1e-6,
            "{name}: {sa}"
        );
        // The matrices are RH2001 eq. 12 of the same coefficients (f32
        // products of f32 sums: 1e-6 of the largest coefficient).
        let m = sh9::irradiance::matrices(&got.coeffs);
        let scale = got
            .coeffs
            .to_flat()
            .iter()
            .fold(0.0f64, |a, v| a.max(v.abs()));
        for ch in 0..3 {
            for r in 0..4 {
                for c in 0..4 {
                    let d = (got.matrices[ch][r][c] - m[ch][r][c]).abs();
                    assert!(d <= 1e-6 * scale, "{name} M[{ch}][{r}][{c}] off by {d}");
                }
            }
        }
    }
}

/// A latlong map of `f(direction)` sampled at texel centres.
fn latlong_of(w: usize, h: usize, f: impl Fn([f64; 3]) -> [f32; 3]) -> Vec<f32> {
    let layout = EnvLayout::new(LayoutKind::LatLong, w, h).unwrap();
    let mut v = Vec::with_capacity(3 * w * h);
    for y in 0..h {
        for x in 0..w {
            use sh9::Layout;
            v.extend(f(layout.texel_direction(x, y).unwrap()));
        }
    }
    v
}

/// Six stacked faces (`faces` layout) of `f(direction)`.
fn cube_of(face: usize, f: impl Fn([f64; 3]) -> [f32; 3]) -> Vec<f32> {
    let layout = EnvLayout::new(LayoutKind::Faces, face, 6 * face).unwrap();
    let mut v = Vec::with_capacity(3 * 36 * face * face);
    for y in 0..6 * face {
        for x in 0..face {
            use sh9::Layout;
            v.extend(f(layout.texel_direction(x, y).unwrap()));
        }
    }
    v
}

fn basis_fn(k: usize) -> impl Fn([f64; 3]) -> [f32; 3] {
    move |d| {
        let y = sh9::basis::eval(d)[k] as f32;
        [y, 0.5 * y, 2.0 * y]
    }
}

/// A disc of radius 0.1 rad around a direction off every axis, 1000x the
/// unit sky: the projection of a sun.
fn disc(d: [f64; 3]) -> [f32; 3] {
    let c = [0.48f64, 0.6, 0.64];
    let cos = (d[0] * c[0] + d[1] * c[1] + d[2] * c[2]) / 1.0f64;
    if cos > 0.1f64.cos() {
        [1000.0, 900.0, 700.0]
    } else {
        [0.2, 0.3, 0.5]
    }
}

#[test]
fn constant_map_latlong_and_cube() {
    let Some(gpu) = ctx() else { return };
    check(
        &gpu,
        "constant latlong",
        64,
        32,
        &latlong_of(64, 32, |_| [1.0, 2.0, 3.0]),
        LayoutKind::LatLong,
    );
    check(
        &gpu,
        "constant cube",
        16,
        96,
        &cube_of(16, |_| [1.0, 2.0, 3.0]),
        LayoutKind::Faces,
    );
}

#[test]
fn each_basis_function_latlong_and_cube() {
    let Some(gpu) = ctx() else { return };
    for k in 0..9 {
        let n = sh9::basis::NAMES[k];
        check(
            &gpu,
            &format!("Y {n} latlong"),
            64,
            32,
            &latlong_of(64, 32, basis_fn(k)),
            LayoutKind::LatLong,
        );
        check(
            &gpu,
            &format!("Y {n} cube"),
            16,
            96,
            &cube_of(16, basis_fn(k)),
            LayoutKind::Faces,
        );
    }
}

#[test]
fn small_bright_disc_latlong_and_cube() {
    let Some(gpu) = ctx() else { return };
    check(
        &gpu,
        "disc latlong",
        256,
        128,
        &latlong_of(256, 128, disc),
        LayoutKind::LatLong,
    );
    check(
        &gpu,
        "disc cube",
        64,
        384,
        &cube_of(64, disc),
        LayoutKind::Faces,
    );
}

#[test]
fn odd_sizes_cover_partial_workgroups() {
    // 2:1 with a count that is not a multiple of 256, and a face edge of 7.
    let Some(gpu) = ctx() else { return };
    check(
        &gpu,
        "disc latlong 46x23",
        46,
        23,
        &latlong_of(46, 23, disc),
        LayoutKind::LatLong,
    );
    check(
        &gpu,
        "disc cube 7",
        7,
        42,
        &cube_of(7, disc),
        LayoutKind::Faces,
    );
}

#[test]
fn shared_latlong_probe() {
    let Some(gpu) = ctx() else { return };
    let img = sh9_io::load(&common::probe_path("latlong/grace_latlong_512x256.hdr"))
        .unwrap()
        .image;
    check(
        &gpu,
        "grace latlong",
        img.width,
        img.height,
        &img.data,
        LayoutKind::LatLong,
    );
}

#[test]
fn shared_cube_faces_probe() {
    let Some(gpu) = ctx() else { return };
    let dir = common::probe_path("cube/pisa");
    let paths = sh9_io::find_cube_faces(&dir).unwrap();
    let (img, _) = sh9_io::load_cube_faces(&paths).unwrap();
    check(
        &gpu,
        "pisa faces",
        img.width,
        img.height,
        &img.data,
        LayoutKind::Faces,
    );
}

#[test]
fn shared_vertical_cross_probe() {
    // The cross's -Z face is stored rotated; the upload must read it as the
    // CPU does.
    let Some(gpu) = ctx() else { return };
    let img = sh9_io::load(&common::probe_path("cross/grace_cross.hdr"))
        .unwrap()
        .image;
    check(
        &gpu,
        "grace vcross",
        img.width,
        img.height,
        &img.data,
        LayoutKind::VCross,
    );
}

#[test]
fn bit_identical_run_to_run() {
    let Some(gpu) = common::gpu() else { return };
    let data = latlong_of(256, 128, disc);
    let img = ImageView::new(256, 128, &data).unwrap();
    let layout = EnvLayout::new(LayoutKind::LatLong, 256, 128).unwrap();
    let projector = GpuProjector::new(&gpu).unwrap();
    let env = GpuEnvMap::upload(&gpu, &img, &layout, EnvFormat::Rgba32Float).unwrap();
    let plan = ProjectionPlan::new(&gpu, &projector, &env).unwrap();
    let bits = |p: &project::GpuProjection| p.coeffs.to_flat().map(f64::to_bits);
    plan.run(&gpu).unwrap();
    let first = bits(&plan.read(&gpu).unwrap());
    for _ in 0..5 {
        plan.run(&gpu).unwrap();
        assert_eq!(bits(&plan.read(&gpu).unwrap()), first);
    }
    // A fresh plan on a fresh upload gives the same bits too.
    let again = project::project_image(&gpu, &img, &layout, EnvFormat::Rgba32Float).unwrap();
    assert_eq!(bits(&again), first);
}

#[test]
fn angular_layout_is_refused_with_a_clear_error() {
    let Some(gpu) = common::gpu() else { return };
    let data = vec![1.0f32; 3 * 16 * 16];
    let img = ImageView::new(16, 16, &data).unwrap();
    let layout = EnvLayout::new(LayoutKind::Angular, 16, 16).unwrap();
    let err = project::project_image(&gpu, &img, &layout, EnvFormat::Rgba32Float).unwrap_err();
    assert!(err.to_string().contains("latlong and cube"), "{err}");
}

#[test]
fn cube_face_order_is_the_cores() {
    // A map lit on +X only: L11 (x) positive, L10 (z) and L1-1 (y) zero.
    let Some(gpu) = common::gpu() else { return };
    let f = 8;
    let mut data = vec![0.0f32; 3 * 6 * f * f];
    let px = CubeFace::PX as usize;
    for v in &mut data[3 * px * f * f..3 * (px + 1) * f * f] {
        *v = 1.0;
    }
    let img = ImageView::new(f, 6 * f, &data).unwrap();
    let layout = EnvLayout::new(LayoutKind::Faces, f, 6 * f).unwrap();
    let got = project::project_image(&gpu, &img, &layout, EnvFormat::Rgba32Float).unwrap();
    assert!(got.coeffs.c[3][0] > 0.1, "{:?}", got.coeffs);
    assert!(got.coeffs.c[1][0].abs() < 1e-6 && got.coeffs.c[2][0].abs() < 1e-6);
}

#[test]
fn rotation_on_the_gpu_is_the_cores_rotation_with_no_readback() {
    // Project, then rotate the result buffer on the GPU (the viewer's and
    // an engine's dynamic path): equal to sh9::rotation::rotate of the CPU
    // projection within TOL (the projection's own f32 error, a few 1e-7,
    // plus one f32 9x9 product, ~1e-7), and bit-stable run to run.
    let Some(g) = ctx() else { return };
    let (w, h) = (128, 64);
    let data = latlong_of(w, h, disc);
    let img = ImageView::new(w, h, &data).unwrap();
    let layout = EnvLayout::new(LayoutKind::LatLong, w, h).unwrap();
    let want0 = cpu(&img, &layout);
    let env = GpuEnvMap::upload(&g.0, &img, &layout, EnvFormat::Rgba32Float).unwrap();
    let plan = ProjectionPlan::new(&g.0, &g.1, &env).unwrap();
    let rot = project::CoeffRotation::new(&g.0, &g.1, plan.output()).unwrap();
    for (yaw, pitch, roll) in [(0.0, 0.0, 0.0), (90.0, 0.0, 0.0), (37.0, -21.0, 113.0)] {
        let r = sh9::rotation::from_yaw_pitch_roll(yaw, pitch, roll);
        rot.set(&g.0, &r);
        let mut enc = g.0.device.create_command_encoder(&Default::default());
        plan.encode(&mut enc);
        rot.encode(&mut enc);
        g.0.queue.submit([enc.finish()]);
        let got = rot.read(&g.0).unwrap();
        let want = sh9::rotation::rotate(&want0, &r);
        let e = common::rel_l2(&got.coeffs, &want);
        eprintln!("rotate ({yaw}, {pitch}, {roll}): relative L2 {e:.2e}");
        assert!(e < TOL, "({yaw}, {pitch}, {roll}): relative L2 {e:e}");
        // Rotation keeps the solid angle and rebuilds eq. 12 from the
        // rotated coefficients (f32: 1e-6 of the largest coefficient).
        assert!((got.solid_angle_sum / (4.0 * std::f64::consts::PI) - 1.0).abs() < 1e-6);
        let m = sh9::irradiance::matrices(&got.coeffs);
        let scale = got
            .coeffs
            .to_flat()
            .iter()
            .fold(0.0f64, |a, v| a.max(v.abs()));
        for ch in 0..3 {
            for i in 0..4 {
                for j in 0..4 {
                    let d = (got.matrices[ch][i][j] - m[ch][i][j]).abs();
                    assert!(d <= 1e-6 * scale, "M[{ch}][{i}][{j}] off by {d}");
                }
            }
        }
    }
}
