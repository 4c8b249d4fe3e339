//! Regression tests of issue 10 ("hostile and huge inputs"), one per case
//! of its "Why" list for images, outputs and batches (the mesh cases are in
//! tests/hostile_meshes.rs), each named after the defect. Each runs `sh9`
//! as a user does: under a 4 GiB address-space limit (`ulimit -v`) and a
//! wall-clock limit, and asserts the exit code, the one-line message and,
//! where an output is involved, that the input is byte for byte unchanged.
//! The hostile files are made here, a few KB each.
#![cfg(unix)]

use serde_json::Value;
use sh9_io::{Image, SaveOptions};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

struct Run {
    code: i32,
    stdout: String,
    stderr: String,
    took: Duration,
}

fn quote(s: &str) -> String {
    format!("'{}'", s.replace('\'', "'\\''"))
}

/// `sh9 ARGS... > STDOUT` under `ulimit -v 4 GiB` and `timeout 60`, in `dir`.
fn sh9_to(dir: &Path, args: &[&str], stdout: Option<&str>) -> Run {
    let bin = env!("CARGO_BIN_EXE_sh9");
    let mut script = format!("ulimit -v 4194304; exec timeout 60 {}", quote(bin));
    for a in args {
        script.push(' ');
        script.push_str(&quote(a));
    }
    if let Some(o) = stdout {
        script.push_str(&format!(" > {o}"));
    }
    let t0 = Instant::now();
    let o = Command::new("sh")
        .arg("-c")
        .arg(&script)
        .current_dir(dir)
        .output()
        .unwrap();
    Run {
        code: o.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&o.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&o.stderr).into_owned(),
        took: t0.elapsed(),
    }
}

fn sh9(dir: &Path, args: &[&str]) -> Run {
    sh9_to(dir, args, None)
}

/// Exit `code`, exactly one stderr line (warnings aside) containing every
/// `needle`, no panic text, within 30 s (a debug build on a loaded machine;
/// each case took well under a second when written).
fn assert_one_line(r: &Run, code: i32, needles: &[&str]) {
    assert_eq!(r.code, code, "stderr: {}", r.stderr);
    assert!(!r.stderr.contains("panicked"), "{}", r.stderr);
    let lines: Vec<&str> = r
        .stderr
        .lines()
        .filter(|l| !l.starts_with("warning:"))
        .collect();
    assert_eq!(lines.len(), 1, "not one line: {:?}", r.stderr);
    for n in needles {
        assert!(lines[0].contains(n), "wanted {n:?} in {}", lines[0]);
    }
    assert!(r.took < Duration::from_secs(30), "took {:?}", r.took);
}

/// A constant latlong PFM of `w x h` pixels of value `v`.
fn pfm(path: &Path, w: usize, h: usize, v: f32) {
    let img = Image {
        width: w,
        height: h,
        data: vec![v; w * h * 3],
    };
    sh9_io::save(path, &img, &SaveOptions::default()).unwrap();
}

/// A 3.9 KB OpenEXR (a valid 4x4 one) whose dataWindow claims `w x h`.
fn exr_claiming(path: &Path, w: i32, h: i32) {
    let img = Image {
        width: 4,
        height: 4,
        data: vec![0.5; 48],
    };
    let mut b = sh9_io::encode(&img, sh9_io::Format::Exr, &Default::default(), "t").unwrap();
    let key = b"dataWindow\0box2i\0";
    let at = b.windows(key.len()).position(|x| x == key).unwrap() + key.len() + 4;
    for (i, v) in [0i32, 0, w - 1, h - 1].iter().enumerate() {
        b[at + 4 * i..at + 4 * i + 4].copy_from_slice(&v.to_le_bytes());
    }
    std::fs::write(path, b).unwrap();
}

/// 139 KB-style old-RLE Radiance file claiming 23168x11584 (3 GB decoded).
fn old_rle_hdr(path: &Path) {
    let mut b = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 11584 +X 23168\n".to_vec();
    b.extend_from_slice(&[128, 128, 128, 128]);
    for _ in 0..4096 {
        b.extend_from_slice(&[1, 1, 1, 255]);
    }
    std::fs::write(path, b).unwrap();
}

fn mkfifo(p: &Path) {
    let ok = Command::new("mkfifo").arg(p).status().unwrap().success();
    assert!(ok, "mkfifo {}", p.display());
}

fn jsonl(r: &Run) -> Vec<Value> {
    r.stdout
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

fn field<'a>(v: &'a Value, k: &str) -> &'a str {
    v[k].as_str().unwrap_or("")
}

#[test]
fn tiny_exr_claiming_16777216x16_is_refused_before_allocating() {
    let d = tempfile::tempdir().unwrap();
    exr_claiming(&d.path().join("claim.exr"), 16_777_216, 16);
    let r = sh9(d.path(), &["coeffs", "claim.exr"]);
    assert_one_line(&r, 1, &["claim.exr", "16777216x16", "--max-pixels"]);
}

#[test]
fn two_old_rle_hdr_bombs_in_a_jsonl_folder_keep_the_good_results() {
    // Two files decoding to 3 GB each used to abort the batch with no line.
    let d = tempfile::tempdir().unwrap();
    let dir = d.path().join("batch");
    std::fs::create_dir(&dir).unwrap();
    old_rle_hdr(&dir.join("a_bomb.hdr"));
    pfm(&dir.join("b_good.pfm"), 16, 8, 1.0);
    old_rle_hdr(&dir.join("c_bomb.hdr"));
    let r = sh9(d.path(), &["coeffs", "--jsonl", "batch"]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    let lines = jsonl(&r);
    let names: Vec<&str> = lines.iter().map(|v| field(v, "input")).collect();
    assert_eq!(
        names,
        ["batch/a_bomb.hdr", "batch/b_good.pfm", "batch/c_bomb.hdr"]
    );
    assert!(field(&lines[0], "error").contains("23168x11584"));
    assert!(lines[1]["coefficients"].is_array(), "{}", r.stdout);
    assert!(field(&lines[2], "error").contains("--max-pixels"));
    assert!(
        r.stderr.ends_with("sh9: 2 of 3 inputs failed\n"),
        "{}",
        r.stderr
    );
}

#[test]
fn fifo_as_the_input_is_refused_at_once() {
    let d = tempfile::tempdir().unwrap();
    mkfifo(&d.path().join("pipe.hdr"));
    let r = sh9(d.path(), &["coeffs", "pipe.hdr"]);
    assert_one_line(&r, 1, &["pipe.hdr", "FIFO"]);
    assert!(r.took < Duration::from_secs(10), "{:?}", r.took);
}

#[test]
fn fifo_inside_a_jsonl_folder_is_an_error_line_and_the_batch_goes_on() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path().join("batch");
    std::fs::create_dir(&dir).unwrap();
    pfm(&dir.join("a.pfm"), 16, 8, 1.0);
    mkfifo(&dir.join("b.hdr"));
    pfm(&dir.join("c.pfm"), 16, 8, 2.0);
    let r = sh9(d.path(), &["coeffs", "--jsonl", "batch"]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    let lines = jsonl(&r);
    assert_eq!(lines.len(), 3, "{}", r.stdout);
    assert!(field(&lines[1], "error").contains("FIFO"), "{}", r.stdout);
    assert!(lines[0]["coefficients"].is_array() && lines[2]["coefficients"].is_array());
}

#[test]
fn self_referencing_directory_links_in_a_jsonl_folder_give_each_file_once() {
    // Two links to the folder itself made the walk exponential (no output
    // after 60 s); one made every file come out 41 times.
    let d = tempfile::tempdir().unwrap();
    let dir = d.path().join("batch");
    std::fs::create_dir_all(dir.join("sub")).unwrap();
    pfm(&dir.join("a.pfm"), 16, 8, 1.0);
    pfm(&dir.join("sub/b.pfm"), 16, 8, 1.0);
    std::os::unix::fs::symlink("..", dir.join("sub/up1")).unwrap();
    std::os::unix::fs::symlink(".", dir.join("sub/here")).unwrap();
    let r = sh9(d.path(), &["coeffs", "--jsonl", "batch"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let names: Vec<String> = jsonl(&r)
        .iter()
        .map(|v| field(v, "input").to_owned())
        .collect();
    assert_eq!(names, ["batch/a.pfm", "batch/sub/b.pfm"]);
    assert_eq!(r.stderr.matches("reached again through a link").count(), 2);
    assert!(r.took < Duration::from_secs(30), "{:?}", r.took);
}

#[test]
fn faces_folder_inside_a_jsonl_folder_is_one_cube_map_line() {
    // It came out as six wrong angular probes with exit 0.
    let d = tempfile::tempdir().unwrap();
    let cube = d.path().join("batch/cube");
    std::fs::create_dir_all(&cube).unwrap();
    for n in sh9_io::FACE_NAMES {
        pfm(&cube.join(format!("{n}.pfm")), 8, 8, 1.0);
    }
    let r = sh9(d.path(), &["coeffs", "--jsonl", "batch"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let lines = jsonl(&r);
    assert_eq!(lines.len(), 1, "{}", r.stdout);
    assert_eq!(field(&lines[0], "layout"), "faces");
    assert_eq!(field(&lines[0], "input"), "batch/cube");
    // A constant sky of 1: L00 = sqrt(4 pi) (exact solid angles), to the
    // f32-lane projection's proven bound g(21) k00 F = 1.25e-6 * 0.2821 *
    // 4 pi = 4.4e-6 (README, "Precision of the sums"; the solid angles are
    // rounded to f32 there, measured 3.4e-8).
    let l00 = lines[0]["coefficients"][0][0].as_f64().unwrap();
    assert!(
        (l00 - (4.0 * std::f64::consts::PI).sqrt()).abs() < 4.5e-6,
        "{l00}"
    );
}

/// The outputs of the commands that wrote over their input.
#[test]
fn render_output_onto_the_environment_texture_or_mesh_is_refused_and_inputs_unchanged() {
    // Refused before any GPU is looked for, so this runs without one.
    let d = tempfile::tempdir().unwrap();
    let p = d.path();
    sh9_io::save(
        &p.join("env.exr"),
        &Image {
            width: 16,
            height: 8,
            data: vec![1.0; 16 * 8 * 3],
        },
        &SaveOptions::default(),
    )
    .unwrap();
    std::fs::write(
        p.join("tex.png"),
        sh9_io::encode_rgba8_png(2, 2, &[200; 16], "tex.png").unwrap(),
    )
    .unwrap();
    std::fs::write(p.join("m.mtl"), "newmtl a\nmap_Kd tex.png\n").unwrap();
    std::fs::write(
        p.join("m.obj"),
        "mtllib m.mtl\nusemtl a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n",
    )
    .unwrap();
    std::os::unix::fs::symlink("env.exr", p.join("link.exr")).unwrap();
    let before: Vec<Vec<u8>> = ["env.exr", "tex.png", "m.obj"]
        .iter()
        .map(|f| std::fs::read(p.join(f)).unwrap())
        .collect();
    for (args, out) in [
        (
            vec!["render", "--env", "env.exr", "-o", "env.exr"],
            "env.exr",
        ),
        (
            vec!["render", "--env", "env.exr", "-o", "link.exr"],
            "link.exr",
        ),
        (
            vec!["render", "--mesh", "m.obj", "-o", "tex.png"],
            "tex.png",
        ),
        (
            vec![
                "render",
                "--mesh",
                "m.obj",
                "--texture",
                "tex.png",
                "-o",
                "tex.png",
            ],
            "tex.png",
        ),
    ] {
        let r = sh9(p, &args);
        assert_one_line(&r, 2, &[out, "is the input"]);
    }
    let after: Vec<Vec<u8>> = ["env.exr", "tex.png", "m.obj"]
        .iter()
        .map(|f| std::fs::read(p.join(f)).unwrap())
        .collect();
    assert!(before == after, "an input changed");
}

#[test]
fn existing_destination_that_is_a_fifo_is_refused() {
    let d = tempfile::tempdir().unwrap();
    mkfifo(&d.path().join("out.png"));
    pfm(&d.path().join("in.pfm"), 16, 8, 1.0);
    for args in [
        vec!["render", "-o", "out.png"],
        vec!["irradiance", "in.pfm", "-o", "out.png", "--size", "8"],
    ] {
        let r = sh9(d.path(), &args);
        assert_one_line(&r, 2, &["out.png", "FIFO"]);
    }
}

#[test]
fn exposure_1e38_is_exit_1_not_null_json_zero_glsl_or_a_nan_map() {
    let d = tempfile::tempdir().unwrap();
    pfm(&d.path().join("in.pfm"), 16, 8, 4.0);
    let before = std::fs::read(d.path().join("in.pfm")).unwrap();
    for args in [
        vec!["coeffs", "--json", "--exposure", "1e38", "in.pfm"],
        vec!["coeffs", "--format", "glsl", "--exposure", "1e38", "in.pfm"],
        vec![
            "irradiance",
            "in.pfm",
            "-o",
            "irr.exr",
            "--exposure",
            "1e38",
        ],
    ] {
        let r = sh9(d.path(), &args);
        assert_one_line(&r, 1, &["in.pfm", "--exposure"]);
        assert_eq!(r.stdout, "", "{args:?}");
    }
    assert!(!d.path().join("irr.exr").exists());
    assert_eq!(std::fs::read(d.path().join("in.pfm")).unwrap(), before);
}

#[test]
fn overflowing_sums_are_exit_1_naming_the_cause() {
    // Every pixel 3e38 (finite f32): L00 = 3e38 sqrt(4 pi) = 1.06e39 is
    // finite in f64 but beyond f32, where exports, shaders and maps live.
    let d = tempfile::tempdir().unwrap();
    pfm(&d.path().join("hot.pfm"), 16, 8, 3e38);
    for args in [
        vec!["coeffs", "--json", "hot.pfm"],
        vec!["coeffs", "--format", "glsl", "hot.pfm"],
        vec!["export", "hot.pfm", "--format", "threejs"],
        vec!["eval", "hot.pfm", "--dir", "0,1,0"],
        vec!["irradiance", "hot.pfm", "-o", "irr.exr"],
    ] {
        let r = sh9(d.path(), &args);
        assert_one_line(&r, 1, &["hot.pfm", "beyond 32-bit floats", "overflow"]);
        assert_eq!(r.stdout, "", "{args:?}");
    }
    assert!(!d.path().join("irr.exr").exists());
}

#[test]
fn full_stdout_is_exit_1_with_one_line() {
    // `> /dev/full` (ENOSPC) used to exit 0, for every printing command.
    let d = tempfile::tempdir().unwrap();
    pfm(&d.path().join("in.pfm"), 16, 8, 1.0);
    for args in [
        vec!["coeffs", "in.pfm"],
        vec!["coeffs", "--json", "in.pfm"],
        vec!["coeffs", "--jsonl", "in.pfm"],
        vec!["coeffs", "--format", "glsl", "in.pfm"],
        vec!["eval", "in.pfm", "--dir", "0,1,0"],
        vec!["export", "in.pfm", "--format", "threejs"],
    ] {
        let r = sh9_to(d.path(), &args, Some("/dev/full"));
        assert_one_line(&r, 1, &["standard output", "No space left on device"]);
    }
}

#[test]
fn closed_stdout_pipe_stays_quiet() {
    let d = tempfile::tempdir().unwrap();
    let dir = d.path().join("batch");
    std::fs::create_dir(&dir).unwrap();
    for k in 0..8 {
        pfm(&dir.join(format!("{k}.pfm")), 16, 8, 1.0);
    }
    let bin = env!("CARGO_BIN_EXE_sh9");
    let o = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "{} coeffs --jsonl batch | head -c 1 > /dev/null",
            quote(bin)
        ))
        .current_dir(d.path())
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success());
    assert!(
        !stderr.contains("error") && !stderr.contains("panicked"),
        "{stderr}"
    );
}

#[test]
fn coeffs_prints_an_error_once() {
    let d = tempfile::tempdir().unwrap();
    let r = sh9(d.path(), &["coeffs", "missing.hdr"]);
    assert_one_line(&r, 1, &["missing.hdr"]);
}

/// `sh9 irradiance` interrupted by `signal` while writing a large map: exit
/// `code`, "interrupted; nothing was written", no output and no temporary
/// file left beside it (they used to stay, up to 100 MB).
fn interrupted_write_leaves_nothing(signal: &str, code: i32) {
    let d = tempfile::tempdir().unwrap();
    pfm(&d.path().join("in.pfm"), 16, 8, 1.0);
    let before = std::fs::read(d.path().join("in.pfm")).unwrap();
    // An 8192x4096 PNG: the temporary file exists while 2^25 pixels are
    // tone-mapped and compressed (seconds), yet the PNG of a constant map
    // is small.
    let child = Command::new(env!("CARGO_BIN_EXE_sh9"))
        .args(["irradiance", "in.pfm", "-o", "irr.png", "--size", "4096"])
        .arg("--force")
        .current_dir(d.path())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Wait for the temporary file, then signal.
    let t0 = Instant::now();
    let tmp = |p: &Path| -> Vec<PathBuf> {
        std::fs::read_dir(p)
            .unwrap()
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.to_string_lossy().ends_with(".sh9tmp"))
            .collect()
    };
    while tmp(d.path()).is_empty() && t0.elapsed() < Duration::from_secs(60) {
        std::thread::sleep(Duration::from_millis(20));
    }
    let named = tmp(d.path());
    assert_eq!(named.len(), 1, "no temporary file appeared");
    let name = named[0].file_name().unwrap().to_string_lossy().into_owned();
    assert!(
        name.starts_with(".irr.png.") && name.ends_with(".sh9tmp"),
        "{name}"
    );
    let ok = Command::new("kill")
        .args([signal, &child.id().to_string()])
        .status()
        .unwrap();
    assert!(ok.success());
    let o = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(code), "{stderr}");
    assert_eq!(stderr.trim(), "sh9: interrupted; nothing was written");
    assert!(tmp(d.path()).is_empty(), "temporary file left");
    assert!(!d.path().join("irr.png").exists());
    assert_eq!(std::fs::read(d.path().join("in.pfm")).unwrap(), before);
}

#[test]
fn sigint_while_writing_removes_the_temporary_file_and_exits_130() {
    interrupted_write_leaves_nothing("-INT", 130);
}

#[test]
fn sigterm_while_writing_removes_the_temporary_file_and_exits_143() {
    interrupted_write_leaves_nothing("-TERM", 143);
}
