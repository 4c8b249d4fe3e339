//! `sh9 coeffs --format/--rotate/--window`, `min_irradiance`, `sh9 export`
//! and `sh9 eval` end to end, with one test per bad-input case.

use serde_json::Value;
use sh9::ShCoeffs;
use sh9_testkit::cli::run;
use sh9_testkit::cli::run_in;
use sh9_testkit::probe;
use std::path::{Path, PathBuf};

fn ok_json(args: &[&str]) -> Value {
    let o = run(args);
    assert_eq!(o.code, 0, "{args:?}: {}", o.stderr);
    serde_json::from_str(&o.stdout).unwrap_or_else(|e| panic!("{args:?}: {e}\n{}", o.stdout))
}

fn coeffs_of(doc: &Value) -> ShCoeffs {
    let mut c = ShCoeffs::zero();
    for i in 0..9 {
        for ch in 0..3 {
            c.c[i][ch] = doc["coefficients"][i][ch].as_f64().unwrap();
        }
    }
    c
}

/// A little-endian colour PFM (rows stored bottom to top) of a top-first image.
fn write_pfm(path: &Path, w: usize, h: usize, data: &[f32]) {
    let mut bytes = format!("PF\n{w} {h}\n-1.0\n").into_bytes();
    for y in (0..h).rev() {
        for v in &data[3 * w * y..3 * w * (y + 1)] {
            bytes.extend_from_slice(&v.to_le_bytes());
        }
    }
    std::fs::write(path, bytes).unwrap();
}

fn save_coeffs(dir: &Path, map: &str, extra: &[&str]) -> PathBuf {
    let p = dir.join("c.json");
    let mut args = vec!["coeffs", "--json"];
    args.extend_from_slice(extra);
    let m = probe(map);
    args.push(m.to_str().unwrap());
    let o = run(&args);
    assert_eq!(o.code, 0, "{}", o.stderr);
    std::fs::write(&p, o.stdout).unwrap();
    p
}

#[test]
fn rotate_yaw_equals_projecting_the_column_shifted_real_map() {
    // Yaw by a quarter turn permutes the latlong's columns (content moves W/4
    // to the right): the shifted map's projection must equal the rotated
    // coefficients up to float summation order.
    let dir = tempfile::tempdir().unwrap();
    let img = sh9_io::load(&probe("latlong/grace_latlong_512x256.hdr"))
        .unwrap()
        .image;
    let (w, h) = (img.width, img.height);
    let mut shifted = vec![0f32; img.data.len()];
    for y in 0..h {
        for x in 0..w {
            let xs = (x + w / 4) % w;
            shifted[3 * (y * w + xs)..3 * (y * w + xs) + 3]
                .copy_from_slice(&img.data[3 * (y * w + x)..3 * (y * w + x) + 3]);
        }
    }
    let orig = dir.path().join("orig.pfm");
    let shf = dir.path().join("shifted.pfm");
    write_pfm(&orig, w, h, &img.data);
    write_pfm(&shf, w, h, &shifted);
    let rotated = coeffs_of(&ok_json(&[
        "coeffs",
        "--json",
        "--rotate",
        "90,0,0",
        orig.to_str().unwrap(),
    ]));
    let want = coeffs_of(&ok_json(&["coeffs", "--json", shf.to_str().unwrap()]));
    let scale = want.c[0][0].abs();
    for i in 0..9 {
        for ch in 0..3 {
            assert!(
                (rotated.c[i][ch] - want.c[i][ch]).abs() < 1e-6 * scale,
                "L{i} ch{ch}: {} vs {}",
                rotated.c[i][ch],
                want.c[i][ch]
            );
        }
    }
    // The three rotation spellings agree: yaw 90 = quaternion (0, sin45, 0, cos45)
    // = the matrix with rows (0 0 1), (0 1 0), (-1 0 0).
    let h2 = std::f64::consts::FRAC_1_SQRT_2.to_string();
    let q = format!("0,{h2},0,{h2}");
    let by_q = coeffs_of(&ok_json(&[
        "coeffs",
        "--json",
        "--rotate-quat",
        &q,
        orig.to_str().unwrap(),
    ]));
    let by_m = coeffs_of(&ok_json(&[
        "coeffs",
        "--json",
        "--rotate-matrix",
        "0,0,1,0,1,0,-1,0,0",
        orig.to_str().unwrap(),
    ]));
    assert!(by_q.rel_l2(&rotated) < 1e-12 && by_m.rel_l2(&rotated) < 1e-12);
}

#[test]
fn min_irradiance_reported_and_warned_for_a_sun() {
    let o = run(&[
        "coeffs",
        "--json",
        probe("polyhaven/studio_small_03_1k.hdr").to_str().unwrap(),
    ]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    let doc: Value = serde_json::from_str(&o.stdout).unwrap();
    let mi = &doc["min_irradiance"];
    assert_eq!(mi["negative"], Value::Bool(true));
    let c = coeffs_of(&doc);
    for (ch, key) in ["R", "G", "B"].iter().enumerate() {
        let v = mi["channels"][key]["value"].as_f64().unwrap();
        let d: Vec<f64> = mi["channels"][key]["direction"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        // The reported value is E at the reported direction (to rounding).
        let e = sh9::irradiance(&c, [d[0], d[1], d[2]])[ch];
        assert!((e - v).abs() < 1e-9 * c.c[0][ch].abs());
    }
    assert!(
        o.stderr.contains("irradiance goes negative"),
        "{}",
        o.stderr
    );
    let t = run(&[
        "coeffs",
        probe("polyhaven/studio_small_03_1k.hdr").to_str().unwrap(),
    ]);
    assert!(
        t.stdout.contains("min_irradiance R") && t.stdout.contains("NEGATIVE"),
        "{}",
        t.stdout
    );
}

#[test]
fn window_auto_removes_the_negative_lobe() {
    for w in ["auto", "hann", "lanczos", "sinc4"] {
        let doc = ok_json(&[
            "coeffs",
            "--json",
            "--window",
            w,
            probe("polyhaven/studio_small_03_1k.hdr").to_str().unwrap(),
        ]);
        assert_eq!(doc["min_irradiance"]["negative"], Value::Bool(false), "{w}");
        let win = &doc["window"];
        assert!(win["min_irradiance_before"].as_f64().unwrap() < 0.0);
        assert!(win["cutoff"].as_f64().unwrap() > 1.0);
        assert!(win["max_abs_difference"].as_f64().unwrap() > 0.0);
    }
    // An explicit cutoff is applied as given (band 0 unchanged).
    let a = coeffs_of(&ok_json(&[
        "coeffs",
        "--json",
        probe("polyhaven/venice_sunset_1k.hdr").to_str().unwrap(),
    ]));
    let b = coeffs_of(&ok_json(&[
        "coeffs",
        "--json",
        "--window",
        "hann",
        "--window-cutoff",
        "4",
        probe("polyhaven/venice_sunset_1k.hdr").to_str().unwrap(),
    ]));
    assert_eq!(a.c[0], b.c[0]);
    let w1 = 0.5 * (1.0 + (std::f64::consts::PI / 4.0).cos());
    assert!((b.c[2][1] - w1 * a.c[2][1]).abs() < 1e-12 * a.c[0][1].abs());
}

#[test]
fn every_format_is_produced_and_json_ones_parse() {
    let dir = tempfile::tempdir().unwrap();
    let cj = save_coeffs(dir.path(), "polyhaven/potsdamer_platz_1k.hdr", &[]);
    for f in [
        "table", "json", "glsl", "hlsl", "wgsl", "threejs", "babylon", "filament", "unity", "gltf",
        "matrix",
    ] {
        let o = run(&["export", cj.to_str().unwrap(), "--format", f]);
        assert_eq!(o.code, 0, "{f}: {}", o.stderr);
        assert!(!o.stdout.is_empty());
        if ["json", "threejs", "babylon", "unity", "gltf", "matrix"].contains(&f) {
            serde_json::from_str::<Value>(&o.stdout).unwrap_or_else(|e| panic!("{f}: {e}"));
        }
        // The same from `sh9 coeffs --format` directly.
        let d = run(&[
            "coeffs",
            "--format",
            f,
            probe("polyhaven/potsdamer_platz_1k.hdr").to_str().unwrap(),
        ]);
        assert_eq!(d.code, 0, "{f}: {}", d.stderr);
    }
    // The threejs export is the three.js-frame coefficients, flattened.
    let t = ok_json(&["export", cj.to_str().unwrap(), "--format", "threejs"]);
    let j = coeffs_of(&ok_json(&[
        "coeffs",
        "--json",
        "--frame",
        "threejs",
        probe("polyhaven/potsdamer_platz_1k.hdr").to_str().unwrap(),
    ]));
    let flat: Vec<f64> = t["coefficients"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    for (a, b) in flat.iter().zip(j.to_flat().iter()) {
        assert!((a - b).abs() < 1e-12 * (1.0 + b.abs()));
    }
    // -o writes the file.
    let out = dir.path().join("sh.wgsl");
    let o = run(&[
        "export",
        cj.to_str().unwrap(),
        "--format",
        "wgsl",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    assert!(std::fs::read_to_string(&out)
        .unwrap()
        .contains("fn irradiance("));
}

#[test]
fn eval_matches_the_library_and_reads_stdin() {
    let dir = tempfile::tempdir().unwrap();
    let cj = save_coeffs(dir.path(), "latlong/grace_latlong_512x256.hdr", &[]);
    let c = coeffs_of(&serde_json::from_str(&std::fs::read_to_string(&cj).unwrap()).unwrap());
    let o = run(&[
        "eval",
        cj.to_str().unwrap(),
        "--dir",
        "0,2,0",
        "--dir",
        "0.6,0,-0.8",
        "--json",
    ]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    let v: Value = serde_json::from_str(&o.stdout).unwrap();
    for (k, d) in [[0.0, 1.0, 0.0], [0.6, 0.0, -0.8]].iter().enumerate() {
        let e = sh9::irradiance(&c, *d);
        for ch in 0..3 {
            assert!(
                (v[k]["value"][ch].as_f64().unwrap() - e[ch]).abs() < 1e-12 * (1.0 + e[ch].abs())
            );
        }
    }
    let s = run_in(
        &["eval", cj.to_str().unwrap(), "--quantity", "radiance"],
        Some("# comment\n0 0 1\n1,0,0\n"),
    );
    assert_eq!(s.code, 0, "{}", s.stderr);
    let lines: Vec<&str> = s.stdout.lines().collect();
    assert_eq!(lines.len(), 2);
    let first: Vec<f64> = lines[0]
        .split_whitespace()
        .map(|t| t.parse().unwrap())
        .collect();
    let want = c.radiance([0.0, 0.0, 1.0]);
    assert!((first[0] - want[0]).abs() < 1e-12 * (1.0 + want[0].abs()));
    // --frame threejs: the direction is in three.js's frame (X = z_probe).
    let t = run(&[
        "eval",
        cj.to_str().unwrap(),
        "--frame",
        "threejs",
        "--dir",
        "1,0,0",
    ]);
    let p = run(&["eval", cj.to_str().unwrap(), "--dir", "0,0,1"]);
    let a: Vec<f64> = t
        .stdout
        .split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect();
    let b: Vec<f64> = p
        .stdout
        .split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect();
    for ch in 0..3 {
        assert!((a[ch] - b[ch]).abs() < 1e-12 * (1.0 + b[ch].abs()));
    }
}

#[test]
fn bad_inputs_fail_cleanly() {
    let dir = tempfile::tempdir().unwrap();
    let cj = save_coeffs(dir.path(), "latlong/grace_latlong_512x256.hdr", &[]);
    let c = cj.to_str().unwrap();
    let map = probe("latlong/grace_latlong_512x256.hdr");
    let m = map.to_str().unwrap();
    let bad = dir.path().join("bad.json");
    std::fs::write(&bad, "{\"coefficients\": [[1,2,3]]}").unwrap();
    let cases: Vec<(Vec<&str>, i32, &str)> = vec![
        (vec!["eval", c, "--dir", "0,0,0"], 2, "zero vector"),
        (vec!["eval", c, "--dir", "1,2"], 2, "three"),
        (
            vec!["eval", "/nonexistent.json", "--dir", "0,1,0"],
            1,
            "/nonexistent.json: no such file",
        ),
        (
            vec!["eval", bad.to_str().unwrap(), "--dir", "0,1,0"],
            1,
            "rows",
        ),
        (vec!["coeffs", "--rotate", "1,2", m], 2, "3 comma-separated"),
        (
            vec!["coeffs", "--rotate-matrix", "1,0,0,0,1,0,0,0,-1", m],
            2,
            "reflection",
        ),
        (
            vec!["coeffs", "--rotate-matrix", "1,0.5,0,0,1,0,0,0,1", m],
            2,
            "orthogonal",
        ),
        (
            vec!["coeffs", "--rotate-quat", "0,0,0,0", m],
            2,
            "no direction",
        ),
        (vec!["coeffs", "--window", "box", m], 2, "hann, lanczos"),
        (
            vec!["coeffs", "--window", "hann", "--window-cutoff", "-1", m],
            2,
            "positive",
        ),
        (vec!["coeffs", "--format", "nope", m], 2, "unknown format"),
        (vec!["coeffs", "--format", "threejs", m, m], 2, "one map"),
        (
            vec![
                "export",
                c,
                "--format",
                "glsl",
                "-o",
                "/nonexistent-dir/x.glsl",
            ],
            1,
            "",
        ),
    ];
    for (args, code, msg) in cases {
        let o = run(&args);
        assert_eq!(o.code, code, "{args:?}: {}", o.stderr);
        assert!(o.stderr.contains(msg), "{args:?}: {}", o.stderr);
        assert!(!o.stderr.contains("panicked"), "{args:?}");
    }
    assert!(!Path::new("/nonexistent-dir/x.glsl").exists());
}
