//! `sh9 eval` and `sh9 export` take an environment map as well as a
//! coefficients JSON (issue 16, item 3), and every subcommand words a
//! missing or unrecognised file the same way, on one line, once.

use sh9_testkit::probe_str as probe;

fn run(args: &[&str]) -> (i32, String, String) {
    let o = sh9_testkit::cli::run(args);
    (o.code, o.stdout, o.stderr)
}

fn numbers(s: &str) -> Vec<f64> {
    s.split_whitespace().map(|t| t.parse().unwrap()).collect()
}

#[test]
fn eval_of_a_map_equals_eval_of_its_coefficients_json() {
    let map = probe("angular/grace_probe.hdr");
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("grace.json");
    let (code, doc, err) = run(&["coeffs", "--json", &map]);
    assert_eq!(code, 0, "{err}");
    std::fs::write(&json, doc).unwrap();
    let dirs = ["--dir", "0,1,0", "--dir", "0.3,-0.2,0.9"];
    let (c1, from_map, e1) = run(&[&["eval", &map][..], &dirs].concat());
    let (c2, from_json, e2) = run(&[&["eval", json.to_str().unwrap()][..], &dirs].concat());
    assert_eq!((c1, c2), (0, 0), "{e1} {e2}");
    // The JSON holds the shortest round-trip decimals of the same f64
    // values, so the two paths agree exactly, not within a tolerance.
    assert_eq!(numbers(&from_map), numbers(&from_json));
    assert_eq!(numbers(&from_map).len(), 6);
}

#[test]
fn export_of_a_map_equals_export_of_its_coefficients_json() {
    let map = probe("latlong/grace_latlong_512x256.hdr");
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("grace.json");
    let (_, doc, _) = run(&["coeffs", "--json", &map]);
    std::fs::write(&json, doc).unwrap();
    let (c1, a, e1) = run(&["export", &map, "--format", "threejs"]);
    let (c2, b, e2) = run(&["export", json.to_str().unwrap(), "--format", "threejs"]);
    assert_eq!((c1, c2), (0, 0), "{e1} {e2}");
    let data = |s: &str| -> Vec<f64> {
        let v: serde_json::Value = serde_json::from_str(s).unwrap();
        v["coefficients"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    assert_eq!(data(&a), data(&b));
    assert_eq!(data(&a).len(), 27);
}

#[test]
fn map_flags_work_for_eval_and_are_refused_for_a_json() {
    let map = probe("angular/grace_probe.hdr");
    let (code, plain, _) = run(&["eval", &map, "--dir", "0,1,0"]);
    assert_eq!(code, 0);
    let (code, doubled, err) = run(&["eval", &map, "--exposure", "2", "--dir", "0,1,0"]);
    assert_eq!(code, 0, "{err}");
    // E is linear in the radiance: twice the exposure, twice E (up to the
    // last bit of the f32 pixel scaling and the f64 sums).
    for (p, d) in numbers(&plain).iter().zip(numbers(&doubled)) {
        assert!((d - 2.0 * p).abs() < 1e-6 * p.abs(), "{p} {d}");
    }
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("c.json");
    std::fs::write(&json, run(&["coeffs", "--json", &map]).1).unwrap();
    let (code, _, err) = run(&["eval", json.to_str().unwrap(), "--layout", "latlong"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--layout applies to an environment map"),
        "{err}"
    );
}

#[test]
fn eval_of_a_file_that_is_neither_says_what_it_expects() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("notes.txt");
    std::fs::write(&f, "hello\n").unwrap();
    let (code, out, err) = run(&["eval", f.to_str().unwrap(), "--dir", "0,1,0"]);
    assert_eq!(code, 1);
    assert!(out.is_empty());
    assert!(
        err.contains("neither a coefficients JSON") && err.contains("environment map"),
        "{err}"
    );
    assert_eq!(err.lines().count(), 1, "{err}");
}

/// Regression (issue 16, point 4): `eval` and `export` said `cannot read:
/// No such file or directory (os error 2)`, the others `no such file`; and
/// `sh9 coeffs` printed a single input's error twice.
#[test]
fn missing_file_is_the_same_one_line_in_every_subcommand() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o.exr");
    let o = out.to_str().unwrap();
    let missing = "/nonexistent/sky.hdr";
    let want = format!("sh9: {missing}: no such file\n");
    let cases: Vec<Vec<&str>> = vec![
        vec!["coeffs", missing],
        vec!["coeffs", "--json", missing],
        vec!["eval", missing, "--dir", "0,1,0"],
        vec!["export", missing, "--format", "glsl"],
        vec!["irradiance", missing, "-o", o],
        vec!["compare", missing],
        vec!["render", "--env", missing, "-o", o],
        vec!["render", "--coeffs", missing, "-o", o],
    ];
    for args in cases {
        let (code, stdout, stderr) = run(&args);
        assert_eq!(code, 1, "{args:?}: {stderr}");
        assert_eq!(stderr, want, "{args:?}");
        assert!(stdout.is_empty(), "{args:?}: {stdout}");
    }
    assert!(!out.exists());
}
