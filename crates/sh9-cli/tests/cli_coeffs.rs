//! `sh9 coeffs` end to end: happy paths and one test per bad-input case.

use sh9_testkit::cli::run;
use sh9_testkit::cli::Out;
use sh9_testkit::probe;
use std::path::Path;

/// A little-endian colour PFM (rows stored bottom to top).
fn write_pfm(path: &Path, w: usize, h: usize, f: impl Fn(usize, usize) -> [f32; 3]) {
    let mut bytes = format!("PF\n{w} {h}\n-1.0\n").into_bytes();
    for y in (0..h).rev() {
        for x in 0..w {
            for v in f(x, y) {
                bytes.extend_from_slice(&v.to_le_bytes());
            }
        }
    }
    std::fs::write(path, bytes).unwrap();
}

/// A failed run: exit 1, and the error is one line naming `what`.
fn assert_fails_naming(o: &Out, what: &str) {
    assert_eq!(o.code, 1, "stderr: {}", o.stderr);
    let err_lines: Vec<&str> = o.stderr.lines().filter(|l| l.starts_with("sh9:")).collect();
    assert_eq!(
        err_lines.len(),
        1,
        "expected one error line, got: {}",
        o.stderr
    );
    assert!(
        err_lines[0].contains(what),
        "error should name {what}: {}",
        err_lines[0]
    );
    assert!(!o.stderr.contains("panicked"), "{}", o.stderr);
}

#[test]
fn embedded_default_prints_the_table() {
    let o = run(&["coeffs"]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    assert!(o.stdout.contains("embedded:royal_esplanade_1k.hdr"));
    for name in [
        "L00", "L1-1", "L10", "L11", "L2-2", "L2-1", "L20", "L21", "L22",
    ] {
        assert!(o.stdout.contains(name), "{name} missing");
    }
    assert!(o.stdout.contains("Irradiance matrices"));
}

#[test]
fn json_has_the_documented_fields() {
    let o = run(&[
        "coeffs",
        "--json",
        probe("latlong/grace_latlong_512x256.hdr").to_str().unwrap(),
    ]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    let v: serde_json::Value = serde_json::from_str(&o.stdout).unwrap();
    for key in [
        "schema",
        "order",
        "coefficients",
        "irradiance_matrices",
        "frame",
        "layout",
        "width",
        "height",
        "solid_angle_sum",
        "input",
        "values",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(v["schema"], "sh9.coeffs/1");
    assert_eq!(v["layout"], "latlong");
    assert_eq!(v["frame"], "probe");
    assert_eq!(v["values"], "raw");
    assert_eq!(v["coefficients"].as_array().unwrap().len(), 9);
    assert_eq!(v["irradiance_matrices"].as_array().unwrap().len(), 3);
    let s = v["solid_angle_sum"].as_f64().unwrap();
    assert!((s - 4.0 * std::f64::consts::PI).abs() < 1e-9);
}

#[test]
fn constant_pfm_gives_closed_form_l00() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("const.pfm");
    write_pfm(&p, 64, 32, |_, _| [2.0, 1.0, 0.5]);
    let o = run(&["coeffs", "--json", p.to_str().unwrap()]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    let v: serde_json::Value = serde_json::from_str(&o.stdout).unwrap();
    // L00 = L * sqrt(4 pi) exactly (exact latlong texel integrals).
    let l00 = v["coefficients"][0][0].as_f64().unwrap();
    assert!((l00 - 2.0 * (4.0 * std::f64::consts::PI).sqrt()).abs() < 1e-9);
}

#[test]
fn exposure_scales_linearly() {
    let p = probe("latlong/grace_latlong_512x256.hdr");
    let a = run(&["coeffs", "--json", p.to_str().unwrap()]);
    let b = run(&["coeffs", "--json", "--exposure", "4", p.to_str().unwrap()]);
    let va: serde_json::Value = serde_json::from_str(&a.stdout).unwrap();
    let vb: serde_json::Value = serde_json::from_str(&b.stdout).unwrap();
    let x = va["coefficients"][0][0].as_f64().unwrap();
    let y = vb["coefficients"][0][0].as_f64().unwrap();
    // f32 pixels times 4 are exact (power of two)
    assert!((y - 4.0 * x).abs() < 1e-9 * y.abs());
}

#[test]
fn faces_directory_equals_faces_flag() {
    let dir = probe("cube/pisa");
    let a = run(&["coeffs", "--json", dir.to_str().unwrap()]);
    assert_eq!(a.code, 0, "{}", a.stderr);
    let faces: Vec<String> = ["px", "nx", "py", "ny", "pz", "nz"]
        .iter()
        .map(|f| dir.join(format!("{f}.hdr")).to_str().unwrap().to_string())
        .collect();
    let mut args = vec!["coeffs", "--json", "--faces"];
    args.extend(faces.iter().map(|s| s.as_str()));
    let b = run(&args);
    assert_eq!(b.code, 0, "{}", b.stderr);
    let va: serde_json::Value = serde_json::from_str(&a.stdout).unwrap();
    let vb: serde_json::Value = serde_json::from_str(&b.stdout).unwrap();
    assert_eq!(va["coefficients"], vb["coefficients"]);
    assert_eq!(va["layout"], "faces");
}

#[test]
fn jsonl_keeps_going_past_a_bad_file() {
    let dir = tempfile::tempdir().unwrap();
    write_pfm(&dir.path().join("a.pfm"), 16, 8, |_, _| [1.0; 3]);
    std::fs::write(dir.path().join("b.hdr"), b"#?RADIANCE\ngarbage").unwrap();
    write_pfm(&dir.path().join("c.pfm"), 16, 8, |_, _| [2.0; 3]);
    let o = run(&["coeffs", "--jsonl", dir.path().to_str().unwrap()]);
    assert_eq!(o.code, 1);
    let lines: Vec<serde_json::Value> = o
        .stdout
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 3);
    assert!(lines[0].get("coefficients").is_some());
    assert!(lines[1]["error"].as_str().unwrap().contains("b.hdr"));
    assert!(lines[2].get("coefficients").is_some());
}

#[test]
fn unknown_flag_is_a_usage_error() {
    let o = run(&["coeffs", "--no-such-flag"]);
    assert_eq!(o.code, 2);
}

#[test]
fn bad_layout_name_is_a_usage_error() {
    let o = run(&["coeffs", "--layout", "spiral"]);
    assert_eq!(o.code, 2);
}

// ---- bad input: one test per case ----

#[test]
fn missing_file() {
    let o = run(&["coeffs", "/nonexistent/nowhere.hdr"]);
    assert_fails_naming(&o, "nowhere.hdr");
}

#[test]
fn directory_without_faces() {
    let dir = tempfile::tempdir().unwrap();
    let o = run(&["coeffs", dir.path().to_str().unwrap()]);
    assert_fails_naming(&o, &dir.path().display().to_string());
}

#[test]
fn truncated_file() {
    let dir = tempfile::tempdir().unwrap();
    let bytes = std::fs::read(probe("latlong/grace_latlong_512x256.hdr")).unwrap();
    let p = dir.path().join("cut.hdr");
    std::fs::write(&p, &bytes[..bytes.len() / 2]).unwrap();
    let o = run(&["coeffs", p.to_str().unwrap()]);
    assert_fails_naming(&o, "cut.hdr");
}

#[test]
fn corrupt_rle_data() {
    let dir = tempfile::tempdir().unwrap();
    let mut bytes = std::fs::read(probe("latlong/grace_latlong_512x256.hdr")).unwrap();
    // Past the header, overwrite a stretch of scanline data with run
    // lengths that overflow the scanline.
    let start = bytes.len() / 3;
    for b in &mut bytes[start..start + 4096] {
        *b = 0xff;
    }
    let p = dir.path().join("rle.hdr");
    std::fs::write(&p, &bytes).unwrap();
    let o = run(&["coeffs", p.to_str().unwrap()]);
    assert_fails_naming(&o, "rle.hdr");
}

#[test]
fn zero_size() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("zero.hdr");
    std::fs::write(&p, b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 0 +X 0\n").unwrap();
    let o = run(&["coeffs", p.to_str().unwrap()]);
    assert_fails_naming(&o, "zero.hdr");
}

#[test]
fn aspect_fitting_no_layout() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("odd.pfm");
    write_pfm(&p, 30, 10, |_, _| [1.0; 3]);
    let o = run(&["coeffs", p.to_str().unwrap()]);
    assert_fails_naming(&o, "odd.pfm");
    assert!(o.stderr.contains("30x10"));
}

#[test]
fn forced_layout_that_does_not_fit() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("sq.pfm");
    write_pfm(&p, 16, 16, |_, _| [1.0; 3]);
    let o = run(&["coeffs", "--layout", "latlong", p.to_str().unwrap()]);
    assert_fails_naming(&o, "sq.pfm");
}

#[test]
fn faces_of_different_sizes() {
    let dir = tempfile::tempdir().unwrap();
    for (i, f) in ["px", "nx", "py", "ny", "pz", "nz"].iter().enumerate() {
        let n = if i == 3 { 8 } else { 16 };
        write_pfm(&dir.path().join(format!("{f}.pfm")), n, n, |_, _| [1.0; 3]);
    }
    let o = run(&["coeffs", dir.path().to_str().unwrap()]);
    assert_fails_naming(&o, "ny.pfm");
}

#[test]
fn nan_and_inf_pixels_are_refused_with_count_and_position() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("nan.pfm");
    write_pfm(&p, 16, 8, |x, y| match (x, y) {
        (3, 2) => [f32::NAN, 0.0, 0.0],
        (5, 6) => [0.0, f32::INFINITY, 0.0],
        _ => [1.0; 3],
    });
    let o = run(&["coeffs", p.to_str().unwrap()]);
    assert_fails_naming(&o, "nan.pfm");
    assert!(o.stderr.contains("2 pixel(s)"), "{}", o.stderr);
    assert!(o.stderr.contains("x=3 y=2"), "{}", o.stderr);
    let o = run(&["coeffs", "--sanitize", "--json", p.to_str().unwrap()]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    assert!(o.stderr.contains("replaced 2 NaN/Inf"), "{}", o.stderr);
}

#[test]
fn negative_pixels_warn_and_sanitize_clamps() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("neg.pfm");
    write_pfm(
        &p,
        16,
        8,
        |x, _| if x < 2 { [-1.0, 1.0, 1.0] } else { [1.0; 3] },
    );
    let o = run(&["coeffs", "--json", p.to_str().unwrap()]);
    assert_eq!(o.code, 0);
    assert!(
        o.stderr.contains("16 pixel(s) have negative values"),
        "{}",
        o.stderr
    );
    let o2 = run(&["coeffs", "--json", "--sanitize", p.to_str().unwrap()]);
    assert!(o2.stderr.contains("clamped 16 negative"), "{}", o2.stderr);
    let a: serde_json::Value = serde_json::from_str(&o.stdout).unwrap();
    let b: serde_json::Value = serde_json::from_str(&o2.stdout).unwrap();
    assert!(b["coefficients"][0][0].as_f64().unwrap() > a["coefficients"][0][0].as_f64().unwrap());
}

#[test]
fn empty_file() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("empty.exr");
    std::fs::write(&p, b"").unwrap();
    let o = run(&["coeffs", p.to_str().unwrap()]);
    assert_fails_naming(&o, "empty.exr");
}
