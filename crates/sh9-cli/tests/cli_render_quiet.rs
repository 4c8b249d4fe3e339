//! A successful render prints nothing of the graphics stack on stderr
//! (issue 16, item 2): no `XDG_RUNTIME_DIR is invalid or not set` from
//! libwayland when the variable is missing, as on CI and in containers.
#![cfg(feature = "gpu")]

use assert_cmd::Command;

fn sh9_without_runtime_dir(args: &[&str]) -> (i32, String) {
    let o = Command::cargo_bin("sh9")
        .unwrap()
        .args(args)
        .env_remove("XDG_RUNTIME_DIR")
        .output()
        .unwrap();
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// Regression (issue 16, point 2): every `sh9 render`, `sh9 figures` and
/// `--adapter list` run printed the libwayland line twice.
#[test]
fn no_driver_noise_on_a_successful_render() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s.png");
    let (code, err) = sh9_without_runtime_dir(&["render", "--adapter", "list"]);
    if code != 0 {
        // No adapter on this machine: the one line says what to install.
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains("apt-get install"), "{err}");
        sh9_testkit::gpu::skip("no GPU adapter (the no-adapter message was checked)");
        return;
    }
    assert_eq!(err, "", "--adapter list");
    let (code, err) = sh9_without_runtime_dir(&[
        "render",
        "--shape",
        "sphere",
        "--size",
        "32x32",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(!err.contains("XDG_RUNTIME_DIR"), "{err}");
    assert!(!err.to_lowercase().contains("error"), "{err}");
    assert!(out.exists());
}
