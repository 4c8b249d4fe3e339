//! `sh9 render --frames`: a numbered sequence lit on the GPU; usage errors.
#![cfg(feature = "gpu")]

use sh9_testkit::probe_str as probe;

/// Whether an adapter exists; otherwise a SKIP line (a failure with
/// `SH9_REQUIRE_GPU=1`).
fn have_gpu() -> bool {
    let ok = !sh9_render::list_adapters().is_empty();
    if !ok {
        sh9_testkit::gpu::skip("no GPU adapter");
    }
    ok
}

fn run(args: &[&str]) -> (i32, String) {
    let o = sh9_testkit::cli::run(args);
    (o.code, o.stderr)
}

#[test]
fn rotate_and_sun_write_numbered_frames() {
    if !have_gpu() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let env = probe("latlong/grace_latlong_512x256.hdr");
    for (anim, name) in [("rotate", "r.png"), ("sun", "s.png")] {
        let out = dir.path().join(name);
        let (code, err) = run(&[
            "render",
            "--env",
            &env,
            "--frames",
            "3",
            "--animate",
            anim,
            "--size",
            "48x48",
            "-o",
            out.to_str().unwrap(),
        ]);
        assert_eq!(code, 0, "{err}");
        let stem = name.trim_end_matches(".png");
        for i in 0..3 {
            let f = dir.path().join(format!("{stem}_{i:04}.png"));
            assert!(f.is_file(), "{} missing", f.display());
        }
        assert!(!dir.path().join(format!("{stem}_0003.png")).exists());
    }
}

#[test]
fn frames_refuse_a_non_latlong_environment() {
    if !have_gpu() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("a.png");
    let (code, err) = run(&[
        "render",
        "--env",
        &probe("angular/grace_probe.hdr"),
        "--frames",
        "2",
        "--size",
        "32x32",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("latlong"), "{err}");
}

#[test]
fn bad_animation_values_are_usage_errors() {
    for args in [
        &["render", "--frames", "0", "-o", "x.png"][..],
        &[
            "render",
            "--frames",
            "2",
            "--animate",
            "sun",
            "--sun-dir",
            "0,0,0",
            "-o",
            "x.png",
        ],
        &[
            "render",
            "--frames",
            "2",
            "--animate",
            "sun",
            "--sun-size",
            "120",
            "-o",
            "x.png",
        ],
        &["render", "--frames", "2", "--only", "-o", "x.png"],
        &["render", "--animate", "sun", "-o", "x.png"],
    ] {
        let (code, err) = run(args);
        assert_eq!(code, 2, "{args:?}: {err}");
    }
}

/// Regression (issue 13, item 3): with `--animate sun` the sun lit the mesh
/// but the background was drawn from the sky without it. A dark sky with a
/// 4-degree sun 24 degrees off the probe's -z or +z axis, toward a corner:
/// the default camera looks along one of the two (which one is the render
/// frame's choice, README "Rendering frame"), so one of the two suns is in
/// view outside the sphere (which spans 18 degrees of the 40-degree view)
/// and the other behind the camera. The disc (radiance 20, linear tone map)
/// saturates its pixels; the sphere, lit by at most 20 x 0.015 sr / pi = 0.1
/// from it, does not; the same frame with `--animate rotate` (no sun) has
/// no saturated pixel at all.
#[test]
fn sun_is_drawn_in_the_background_where_it_lights_from() {
    if !have_gpu() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let sky = dir.path().join("dark.pfm");
    let (w, h) = (64usize, 32usize);
    let mut pfm = format!("PF\n{w} {h}\n-1.0\n").into_bytes();
    for _ in 0..3 * w * h {
        pfm.extend_from_slice(&0.02f32.to_le_bytes());
    }
    std::fs::write(&sky, pfm).unwrap();
    let saturated = |anim: &str, sun_dir: &str, name: &str| -> usize {
        let out = dir.path().join(format!("{name}.png"));
        let (code, err) = run(&[
            "render",
            "--env",
            sky.to_str().unwrap(),
            "--frames",
            "1",
            "--animate",
            anim,
            "--sun-dir",
            sun_dir,
            "--sun-size",
            "4",
            "--sun-radiance",
            "20,20,20",
            "--size",
            "64x64",
            "-o",
            out.to_str().unwrap(),
        ]);
        assert_eq!(code, 0, "{err}");
        let img = sh9_io::load(&dir.path().join(format!("{name}_0000.png")))
            .unwrap()
            .image;
        img.data
            .chunks_exact(3)
            .filter(|p| p.iter().all(|&v| v >= 0.95))
            .count()
    };
    let minus_z = saturated("sun", "0.2876,0.2876,-0.9135", "minus_z");
    let plus_z = saturated("sun", "0.2876,0.2876,0.9135", "plus_z");
    let (seen, behind) = (minus_z.max(plus_z), minus_z.min(plus_z));
    assert!(seen >= 10, "the sun disc shows in {seen} pixels");
    assert_eq!(behind, 0, "the sun behind the camera shows");
    assert_eq!(saturated("rotate", "0.2876,0.2876,-0.9135", "rotate"), 0);
}

/// Issue 13's done-when, "lighting turns with the background": frame i of
/// `--frames 3` (the environment turned by 120 i degrees on the GPU, the
/// coefficients projected there) is the static render with `--rotate-env
/// 120i,0,0` (CPU projection, `sh9::rotation`, the same background lookup),
/// linear EXR value for value. Bound: 2e-3 of each value (+1e-6). The
/// GPU's coefficients of a turned map are within 1e-4 relative L2 of the
/// rotated ones (tests/gpu_dynamic.rs; 1e-7 measured), far below the
/// `Rgba16Float` target's step (2^-10 relative at most), so a value may at
/// worst round to the neighbouring half: 2e-3 allows that and still fails
/// for a turn the wrong way (frame 1 against the 240-degree render, checked
/// here to differ in most of the image) or a background that does not turn.
#[test]
fn rotated_frames_are_the_static_renders_of_the_rotated_environment() {
    if !have_gpu() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let env = probe("latlong/grace_latlong_512x256.hdr");
    let render = |extra: &[&str], out: &str| {
        let out = dir.path().join(out);
        let mut args = vec!["render", "--env", &env, "--size", "40x40"];
        args.extend_from_slice(extra);
        args.extend_from_slice(&["-o", out.to_str().unwrap()]);
        let (code, err) = run(&args);
        assert_eq!(code, 0, "{args:?}: {err}");
    };
    let load = |name: &str| sh9_io::load(&dir.path().join(name)).unwrap().image.data;
    render(&["--frames", "3"], "anim.exr");
    let statics: Vec<Vec<f32>> = [0, 120, 240]
        .iter()
        .map(|yaw| {
            let name = format!("static_{yaw}.exr");
            render(&["--rotate-env", &format!("{yaw},0,0")], &name);
            load(&name)
        })
        .collect();
    // Values outside the bound, and the largest difference.
    let compare = |a: &[f32], b: &[f32]| -> (usize, f32) {
        assert_eq!(a.len(), b.len());
        let off = a
            .iter()
            .zip(b)
            .filter(|(x, y)| (*x - *y).abs() > 2e-3 * y.abs() + 1e-6)
            .count();
        let worst = a
            .iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f32::max);
        (off, worst)
    };
    for (i, want) in statics.iter().enumerate() {
        let (off, worst) = compare(&load(&format!("anim_{i:04}.exr")), want);
        eprintln!("frame {i}: {off} values outside the bound, largest difference {worst:.3e}");
        assert_eq!(off, 0, "frame {i}: largest difference {worst}");
    }
    let (off, _) = compare(&load("anim_0001.exr"), &statics[2]);
    eprintln!(
        "frame 1 against the 240-degree render: {off} of {} values differ",
        statics[2].len()
    );
    assert!(
        off > statics[2].len() / 2,
        "a turn the wrong way differs in only {off} values"
    );
}
