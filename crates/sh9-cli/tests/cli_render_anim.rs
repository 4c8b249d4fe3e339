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
