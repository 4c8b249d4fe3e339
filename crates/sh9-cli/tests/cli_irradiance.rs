//! `sh9 irradiance` and `sh9 compare` end to end: happy paths, RH2001's
//! error claims on the Debevec probes, one test per bad-input case.

use serde_json::Value;
use sh9_io::{Image, SaveOptions};
use sh9_testkit::cli::run;
use sh9_testkit::cli::Out;
use sh9_testkit::probe;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

fn ok(args: &[&str]) -> Out {
    let o = run(args);
    assert_eq!(o.code, 0, "{args:?}: {}", o.stderr);
    o
}

fn fails(args: &[&str], code: i32, needle: &str) -> Out {
    let o = run(args);
    assert_eq!(
        o.code, code,
        "{args:?}: stdout {} stderr {}",
        o.stdout, o.stderr
    );
    let first = o.stderr.lines().next().unwrap_or("");
    assert!(
        first.to_lowercase().contains(&needle.to_lowercase()),
        "{args:?}: stderr lacks '{needle}': {}",
        o.stderr
    );
    // sh9's own errors are one line; clap's usage errors add a hint line.
    if first.starts_with("sh9:") {
        assert_eq!(
            o.stderr.trim().lines().count(),
            1,
            "one-line error: {}",
            o.stderr
        );
    }
    o
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Writes a constant latlong map of radiance `l` (2h x h) as PFM.
fn constant_map(dir: &Path, h: usize, l: [f32; 3]) -> PathBuf {
    let p = dir.join(format!("const_{h}.pfm"));
    let mut img = Image::new(2 * h, h);
    for y in 0..h {
        for x in 0..2 * h {
            img.set(x, y, l);
        }
    }
    sh9_io::save(&p, &img, &SaveOptions::default()).unwrap();
    p
}

fn load(p: &Path) -> Image {
    sh9_io::load(p).unwrap().image
}

/// Files in `dir` other than the inputs named: no output, no temporaries.
fn stray_files(dir: &Path, inputs: &[&Path]) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| !inputs.iter().any(|i| i == p))
        .map(|p| p.display().to_string())
        .collect()
}

// ---------------------------------------------------------------------------
// sh9 irradiance: happy paths
// ---------------------------------------------------------------------------

#[test]
fn constant_sky_gives_pi_l_from_the_coefficients() {
    let d = tempfile::tempdir().unwrap();
    let input = constant_map(d.path(), 32, [0.5, 1.0, 2.0]);
    let out = d.path().join("irr.exr");
    let o = ok(&["irradiance", s(&input), "-o", s(&out), "--size", "16"]);
    assert!(o.stdout.contains("latlong 32x16"), "{}", o.stdout);
    let img = load(&out);
    assert_eq!((img.width, img.height), (32, 16));
    // Projection of a constant latlong map is exact (texel integrals), so
    // E = pi L to f32 rounding.
    for px in img.data.chunks(3) {
        for (v, l) in px.iter().zip([0.5, 1.0, 2.0]) {
            assert!((*v as f64 - PI * l).abs() < 1e-5 * PI * l, "{v}");
        }
    }
    // E/pi = L.
    let out2 = d.path().join("rad.pfm");
    ok(&[
        "irradiance",
        s(&input),
        "-o",
        s(&out2),
        "--size",
        "8",
        "--quantity",
        "radiance",
    ]);
    let img = load(&out2);
    assert_eq!((img.width, img.height), (16, 8));
    assert!(img.data.chunks(3).all(|p| (p[1] - 1.0).abs() < 1e-5));
}

#[test]
fn constant_sky_by_the_exact_sum() {
    let d = tempfile::tempdir().unwrap();
    let input = constant_map(d.path(), 64, [1.0, 1.0, 1.0]);
    let out = d.path().join("exact.hdr");
    ok(&[
        "irradiance",
        s(&input),
        "-o",
        s(&out),
        "--size",
        "8",
        "--method",
        "brute",
    ]);
    let img = load(&out);
    assert_eq!((img.width, img.height), (16, 8));
    // Midpoint rule of the clamped cosine over 128x64 texels: O(h^2) with
    // h = pi/64, 2.4e-3; RGBE keeps 8 mantissa bits (0.4%): 1% in all.
    for v in &img.data {
        assert!((*v as f64 - PI).abs() < 0.01 * PI, "{v}");
    }
}

#[test]
fn any_layout_to_any_layout() {
    let d = tempfile::tempdir().unwrap();
    let input = probe("cross/rnl_cross.hdr");
    for (layout, size, dims) in [
        ("latlong", "8", (16, 8)),
        ("angular", "20", (20, 20)),
        ("mirrorball", "20", (20, 20)),
        ("vcross", "8", (24, 32)),
        ("hcross", "8", (32, 24)),
        ("faces", "8", (8, 48)),
    ] {
        let out = d.path().join(format!("{layout}.exr"));
        ok(&[
            "irradiance",
            s(&input),
            "-o",
            s(&out),
            "--out-layout",
            layout,
            "--size",
            size,
        ]);
        let img = load(&out);
        assert_eq!((img.width, img.height), dims, "{layout}");
        assert!(img.data.iter().all(|v| v.is_finite()));
    }
    // The angular corner holds no direction: zero.
    let img = load(&d.path().join("angular.exr"));
    assert_eq!(img.pixel(0, 0), [0.0; 3]);
}

#[test]
fn sh_and_brute_maps_agree_on_a_real_probe() {
    // Both methods through the CLI, any input layout (angular) to a cube
    // output; RH2001 claims < 5% of the total intensity pointwise, so the
    // two maps differ by less than 5% of 4 pi times the mean radiance.
    let d = tempfile::tempdir().unwrap();
    let input = probe("angular/grace_probe.hdr");
    let a = d.path().join("sh.pfm");
    let b = d.path().join("brute.pfm");
    ok(&[
        "irradiance",
        s(&input),
        "-o",
        s(&a),
        "--out-layout",
        "faces",
        "--size",
        "4",
    ]);
    ok(&[
        "irradiance",
        s(&input),
        "-o",
        s(&b),
        "--out-layout",
        "faces",
        "--size",
        "4",
        "--method",
        "brute",
    ]);
    let (a, b) = (load(&a), load(&b));
    let peak = b.data.iter().fold(0.0f32, |m, v| m.max(*v));
    assert!(peak > 0.0);
    let diff = a
        .data
        .iter()
        .zip(&b.data)
        .fold(0.0f32, |m, (x, y)| m.max((x - y).abs()));
    assert!(diff < 0.05 * 4.0 * peak, "{diff} vs peak {peak}");
}

#[test]
fn png_preview_maps_the_brightest_texel_to_white() {
    let d = tempfile::tempdir().unwrap();
    let input = constant_map(d.path(), 16, [1.0, 1.0, 1.0]);
    let out = d.path().join("prev.png");
    ok(&["irradiance", s(&input), "-o", s(&out), "--size", "8"]);
    let img = load(&out);
    assert_eq!((img.width, img.height), (16, 8));
    // Constant E, auto exposure: every texel is white (sRGB 255 decodes to 1).
    assert!(
        img.data.iter().all(|v| (*v - 1.0).abs() < 1e-6),
        "{:?}",
        &img.data[..3]
    );
    // A fixed factor: E = pi, times 0.1, sRGB round trip within 1/255.
    let out2 = d.path().join("prev.jpg");
    ok(&[
        "irradiance",
        s(&input),
        "-o",
        s(&out2),
        "--size",
        "8",
        "--preview-exposure",
        "0.1",
    ]);
    let img = load(&out2);
    assert!(
        img.data.iter().all(|v| (*v as f64 - 0.1 * PI).abs() < 0.02),
        "{:?}",
        &img.data[..3]
    );
}

#[test]
fn embedded_default_and_six_faces() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("default.exr");
    ok(&["irradiance", "-o", s(&out), "--size", "4"]);
    assert_eq!(load(&out).width, 8);
    let out = d.path().join("pisa.exr");
    ok(&[
        "irradiance",
        s(&probe("cube/pisa")),
        "-o",
        s(&out),
        "--size",
        "4",
    ]);
    assert_eq!(load(&out).width, 8);
}

// ---------------------------------------------------------------------------
// sh9 compare
// ---------------------------------------------------------------------------

fn compare_json(args: &[&str]) -> Value {
    let mut a = vec!["compare", "--json"];
    a.extend_from_slice(args);
    let o = ok(&a);
    serde_json::from_str(&o.stdout).unwrap_or_else(|e| panic!("{e}: {}", o.stdout))
}

#[test]
fn compare_json_schema_on_a_constant_sky() {
    let d = tempfile::tempdir().unwrap();
    let input = constant_map(d.path(), 32, [1.0, 2.0, 3.0]);
    let v = compare_json(&[s(&input), "--size", "8"]);
    assert_eq!(v["schema"], "sh9.compare/1");
    assert_eq!(v["frame"], "probe");
    assert_eq!(v["output_layout"]["width"], 16);
    assert_eq!(v["output_layout"]["texels"], 128);
    assert_eq!(v["input_layout"]["texels"], 64 * 32);
    // Phi = 4 pi L per channel.
    let phi = v["total_intensity"]["b"].as_f64().unwrap();
    assert!((phi - 4.0 * PI * 3.0).abs() < 1e-9 * phi);
    // A constant sky is order 0: the only error is the brute force's
    // midpoint rule, O(h^2) with h = pi/32: 1% of pi L = 1/400 of Phi.
    for ch in ["r", "g", "b", "luminance"] {
        let e = &v["errors"][ch];
        assert!(e["max"].as_f64().unwrap() < 2.5e-3, "{ch}: {e}");
        assert!(e["negative_fraction"].as_f64().unwrap() == 0.0);
    }
    let t = &v["timing"];
    assert!((t["predicted_ratio"].as_f64().unwrap() - 128.0 / 9.0).abs() < 1e-9);
    assert!(t["exact_seconds"].as_f64().unwrap() > 0.0);
    assert_eq!(v["paper"]["within_claims"], true);
    assert_eq!(v["coefficients"].as_array().unwrap().len(), 9);
}

/// RH2001 section 3: for the light probes, average error below 1% and
/// maximum below 5% (of the total intensity). Checked on luminance (the
/// per-channel figures are in RESULTS.md: Grace Cathedral's
/// blue channel has a mean of 1.27%). Per channel, the bounds that hold for
/// any non-negative lighting: by linearity over point sources,
/// |E_sh - E|(n) <= integral L(l) |d(n.l)| dl with d the point-source error
/// (sh9/tests/reference.rs), so max <= 3/32 and mean <= 0.0307 of Phi.
#[test]
fn debevec_probes_meet_the_papers_claims() {
    for p in [
        "angular/grace_probe.hdr",
        "cross/grace_cross.hdr",
        "latlong/grace_latlong_512x256.hdr",
        "cross/stpeters_cross.hdr",
        "latlong/stpeters_latlong_1500x750.hdr",
        "cross/rnl_cross.hdr",
    ] {
        let v = compare_json(&[s(&probe(p))]);
        let e = &v["errors"]["luminance"];
        let (max, mean) = (e["max"].as_f64().unwrap(), e["mean"].as_f64().unwrap());
        assert!(max < 0.05 && mean < 0.01, "{p}: max {max} mean {mean}");
        assert_eq!(v["paper"]["within_claims"], true);
        for ch in ["r", "g", "b"] {
            let e = &v["errors"][ch];
            let (max, mean) = (e["max"].as_f64().unwrap(), e["mean"].as_f64().unwrap());
            assert!(
                max < 3.0 / 32.0 && mean < 0.0307,
                "{p} {ch}: max {max} mean {mean}"
            );
        }
    }
}

#[test]
fn compare_table_and_figure() {
    let d = tempfile::tempdir().unwrap();
    let fig = d.path().join("fig.png");
    let o = ok(&[
        "compare",
        s(&probe("cross/rnl_cross.hdr")),
        "--size",
        "16",
        "--figure",
        s(&fig),
    ]);
    assert!(o.stdout.contains("T/9"), "{}", o.stdout);
    assert!(o.stdout.contains("mean |E_sh - E|"), "{}", o.stdout);
    let img = load(&fig);
    // Three 352-px panels (32 x 11) plus margins.
    assert!(
        img.width > 3 * 352 && img.height > 176,
        "{}x{}",
        img.width,
        img.height
    );
}

// ---------------------------------------------------------------------------
// Bad input: one line, the right exit code, nothing written.
// ---------------------------------------------------------------------------

#[test]
fn missing_corrupt_odd_and_nan_inputs() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("out.exr");
    fails(
        &["irradiance", s(&d.path().join("nope.hdr")), "-o", s(&out)],
        1,
        "nope.hdr",
    );
    let bad = d.path().join("bad.hdr");
    std::fs::write(&bad, b"#?RADIANCE\ngarbage").unwrap();
    fails(&["irradiance", s(&bad), "-o", s(&out)], 1, "bad.hdr");
    let odd = d.path().join("odd.pfm");
    sh9_io::save(&odd, &Image::new(30, 17), &SaveOptions::default()).unwrap();
    fails(&["compare", s(&odd)], 1, "fits no layout");
    let nan = d.path().join("nan.pfm");
    let mut img = Image::new(16, 8);
    img.set(3, 2, [f32::NAN, 0.0, 0.0]);
    sh9_io::save(&nan, &img, &SaveOptions::default()).unwrap();
    fails(&["irradiance", s(&nan), "-o", s(&out)], 1, "--sanitize");
    ok(&[
        "irradiance",
        s(&nan),
        "-o",
        s(&out),
        "--sanitize",
        "--size",
        "4",
    ]);
    std::fs::remove_file(&out).unwrap();
    assert!(stray_files(d.path(), &[&bad, &odd, &nan]).is_empty());
}

#[test]
fn size_limits() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("out.exr");
    fails(
        &["irradiance", "-o", s(&out), "--size", "0"],
        2,
        "at least 1",
    );
    fails(
        &["irradiance", "-o", s(&out), "--size", "100000"],
        2,
        "--force",
    );
    // Within --size but over the texel limit: faces 4096 = 4096 x 24576.
    fails(
        &[
            "irradiance",
            "-o",
            s(&out),
            "--size",
            "4096",
            "--out-layout",
            "faces",
        ],
        2,
        "--force",
    );
    // Beyond what can be written at all, even with --force.
    fails(
        &["irradiance", "-o", s(&out), "--size", "100000", "--force"],
        2,
        "larger than",
    );
    // Brute force over budget: 4096 x 2048 outputs x 1024 x 512 inputs.
    fails(
        &[
            "irradiance",
            "-o",
            s(&out),
            "--size",
            "2048",
            "--method",
            "brute",
        ],
        2,
        "--force",
    );
    fails(&["compare", "--size", "2048"], 2, "--force");
    assert!(stray_files(d.path(), &[]).is_empty());
}

#[test]
fn unwritable_output_is_reported_before_any_work() {
    // The output directory is missing AND the input does not exist: the
    // output is checked first, so its error is the one reported.
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("no/such/dir/out.exr");
    fails(
        &[
            "irradiance",
            "/no/such/input.hdr",
            "-o",
            s(&out),
            "--method",
            "brute",
        ],
        1,
        "does not exist",
    );
    let o = run(&["irradiance", "/no/such/input.hdr", "-o", s(&out)]);
    assert!(o.stderr.contains("dir"), "{}", o.stderr);
    let fig = d.path().join("no/dir/fig.png");
    fails(
        &["compare", "/no/such/input.hdr", "--figure", s(&fig)],
        1,
        "does not exist",
    );
    // A directory as output.
    fails(&["irradiance", "-o", s(d.path()), "--size", "4"], 2, "");
}

#[test]
fn usage_errors() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("out.txt");
    fails(&["irradiance", "-o", s(&out)], 2, ".txt");
    let out = d.path().join("out.exr");
    fails(
        &["irradiance", "-o", s(&out), "--out-layout", "sphere-ish"],
        2,
        "unknown layout",
    );
    fails(
        &["irradiance", "-o", s(&out), "--quantity", "flux"],
        2,
        "unknown quantity",
    );
    fails(
        &["irradiance", "-o", s(&out), "--preview-exposure=-1"],
        2,
        "positive",
    );
    fails(
        &["irradiance", "-o", s(&out), "--method", "fast"],
        2,
        "fast",
    );
    fails(
        &["compare", "--figure", s(&d.path().join("f.jpg"))],
        2,
        "png",
    );
    let o = run(&["irradiance"]);
    assert_eq!(o.code, 2, "-o is required");
    assert!(stray_files(d.path(), &[]).is_empty());
}

#[test]
fn black_map_cannot_be_compared() {
    let d = tempfile::tempdir().unwrap();
    let input = constant_map(d.path(), 8, [0.0; 3]);
    fails(&["compare", s(&input), "--size", "4"], 1, "no light");
}

#[test]
fn help_starts_with_examples() {
    for cmd in ["irradiance", "compare"] {
        let o = ok(&[cmd, "--help"]);
        assert!(
            o.stdout.trim_start().starts_with("Examples:"),
            "{cmd}: {}",
            o.stdout
        );
        assert!(o.stdout.contains("--out-layout"));
    }
}

#[cfg(unix)]
#[test]
fn ctrl_c_stops_the_exact_sum_and_writes_nothing() {
    // A brute-force job of 524,288 normals (a 1024x512 map) over the
    // 787,000 texels of an angular map (tile by tile: about 40 ms of CPU
    // per 512 normals, so about 10 s in a release build on two idle cores;
    // 6.71e10 texel pairs by `cost_in_pairs`, inside the 2^36 budget),
    // interrupted after 2 s with SIGINT: the process ends at once, the
    // command exits 130 saying so, and no file (output or temporary) is
    // left. (Latlong and cube inputs are summed row by row, too fast to
    // stop.)
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("exact.exr");
    let child = std::process::Command::new(env!("CARGO_BIN_EXE_sh9"))
        .args(["irradiance", s(&probe("angular/grace_probe.hdr"))])
        .args(["-o", s(&out), "--method", "brute", "--size", "512"])
        .stderr(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_secs(2));
    let killed = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let o = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(130), "{stderr}");
    assert!(
        stderr.contains("interrupted; nothing was written"),
        "{stderr}"
    );
    assert!(stray_files(d.path(), &[]).is_empty());
}

/// Regression (issue 10): `sh9 irradiance in.hdr -o in.hdr`, and the same
/// through a symlink, overwrote the input with exit 0. Now exit 2 before
/// any work, one line naming the file, the input byte for byte unchanged.
#[test]
fn irradiance_output_onto_its_input_is_refused_and_the_input_is_unchanged() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("in.hdr");
    small_latlong(&input);
    let before = std::fs::read(&input).unwrap();
    let link = dir.path().join("link.hdr");
    std::os::unix::fs::symlink(&input, &link).unwrap();
    let i = input.to_str().unwrap();
    for out in [input.to_str().unwrap(), link.to_str().unwrap()] {
        let o = run(&["irradiance", i, "-o", out, "--size", "8"]);
        assert_eq!(o.code, 2, "{out}: {}", o.stderr);
        assert_eq!(o.stderr.lines().count(), 1, "{}", o.stderr);
        assert!(o.stderr.contains("is the input"), "{}", o.stderr);
    }
    assert_eq!(std::fs::read(&input).unwrap(), before, "input changed");
    // `compare --figure` writes a PNG: an 8-bit PNG map as the input.
    let png = dir.path().join("in.png");
    small_latlong(&png);
    let before = std::fs::read(&png).unwrap();
    let p = png.to_str().unwrap();
    let o = run(&["compare", p, "--figure", p, "--size", "8"]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    assert!(o.stderr.contains("is the input"), "{}", o.stderr);
    assert_eq!(std::fs::read(&png).unwrap(), before, "input changed");
}

/// A small latlong map (64x32, constant) written as Radiance HDR.
fn small_latlong(path: &Path) {
    let img = Image {
        width: 64,
        height: 32,
        data: vec![0.5; 64 * 32 * 3],
    };
    sh9_io::save(path, &img, &SaveOptions::default()).unwrap();
}
