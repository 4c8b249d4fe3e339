//! `sh9 coeffs --gpu`: the same documents as the CPU projection, with the
//! adapter named; a clear error for layouts and builds it cannot serve.
#![cfg(feature = "gpu")]

use serde_json::Value;
use sh9_testkit::probe_str as probe;

fn run(args: &[&str]) -> (i32, String, String) {
    let o = sh9_testkit::cli::run(args);
    (o.code, o.stdout, o.stderr)
}

/// Whether an adapter exists; otherwise a SKIP line (a failure with
/// `SH9_REQUIRE_GPU=1`).
fn have_gpu() -> bool {
    let ok = !sh9_render::list_adapters().is_empty();
    if !ok {
        sh9_testkit::gpu::skip("no GPU adapter");
    }
    ok
}

fn coefficients(doc: &Value) -> Vec<f64> {
    doc["coefficients"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|row| row.as_array().unwrap().iter().map(|v| v.as_f64().unwrap()))
        .collect()
}

#[test]
fn gpu_json_equals_cpu_json_and_names_the_adapter() {
    if !have_gpu() {
        return;
    }
    for file in ["latlong/grace_latlong_512x256.hdr", "cross/grace_cross.hdr"] {
        let path = probe(file);
        let (code, cpu, err) = run(&["coeffs", "--json", &path]);
        assert_eq!(code, 0, "{err}");
        let (code, gpu, err) = run(&["coeffs", "--gpu", "--json", &path]);
        assert_eq!(code, 0, "{err}");
        let (cpu, gpu): (Value, Value) = (
            serde_json::from_str(&cpu).unwrap(),
            serde_json::from_str(&gpu).unwrap(),
        );
        let (a, b) = (coefficients(&gpu), coefficients(&cpu));
        let num: f64 = a.iter().zip(&b).map(|(x, y)| (x - y).powi(2)).sum();
        let den: f64 = b.iter().map(|y| y * y).sum();
        // The projector's contract (f32 tree sums vs f64): 1e-5 relative L2.
        assert!((num / den).sqrt() < 1e-5, "{file}: {}", (num / den).sqrt());
        assert!(!gpu["gpu"]["adapter"].as_str().unwrap().is_empty());
        assert!(
            cpu.get("gpu").is_none(),
            "the CPU document has no gpu field"
        );
        assert_eq!(gpu["schema"], cpu["schema"]);
    }
}

#[test]
fn gpu_table_says_where_it_was_projected() {
    if !have_gpu() {
        return;
    }
    let (code, out, err) = run(&[
        "coeffs",
        "--gpu",
        &probe("latlong/grace_latlong_512x256.hdr"),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("L22") && out.contains("projected on the GPU: "),
        "{out}"
    );
}

#[test]
fn gpu_refuses_an_angular_probe_in_one_line() {
    if !have_gpu() {
        return;
    }
    let path = probe("angular/grace_probe.hdr");
    let (code, out, err) = run(&["coeffs", "--gpu", &path]);
    assert_eq!(code, 1, "{err}");
    assert!(out.is_empty());
    // One line from sh9 (Mesa's EGL probe may add its own XDG_RUNTIME_DIR
    // notes on headless machines; they are not sh9's).
    let ours = err
        .lines()
        .filter(|l| !l.contains("XDG_RUNTIME_DIR"))
        .count();
    assert_eq!(ours, 1, "{err}");
    assert!(
        err.contains("grace_probe.hdr") && err.contains("latlong and cube"),
        "{err}"
    );
}

#[test]
fn adapter_without_gpu_is_a_usage_error() {
    let (code, _, err) = run(&["coeffs", "--adapter", "0"]);
    assert_eq!(code, 2, "{err}");
}

#[test]
fn an_unknown_adapter_is_a_clear_error() {
    let (code, _, err) = run(&["coeffs", "--gpu", "--adapter", "no-such-adapter-xyz"]);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("--gpu") && err.contains("no-such-adapter-xyz"),
        "{err}"
    );
}

/// No adapter at all: the Vulkan loader pointed at no driver
/// (`VK_ICD_FILENAMES`) and wgpu held to Vulkan (`WGPU_BACKEND`, which sh9
/// honours as any wgpu program does), so even Mesa lavapipe is hidden.
/// One line on stderr saying what to install, exit 1, nothing on stdout.
#[test]
fn no_adapter_is_one_line_naming_what_to_install() {
    let path = probe("latlong/grace_latlong_512x256.hdr");
    let o = sh9_testkit::cli::sh9()
        .args(["coeffs", "--gpu", "--json", &path])
        .env("VK_ICD_FILENAMES", "/nonexistent/sh9-no-driver.json")
        .env("WGPU_BACKEND", "vulkan")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(o.stdout.is_empty());
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("no GPU adapter") && err.contains("mesa-vulkan-drivers"),
        "{err}"
    );
}
