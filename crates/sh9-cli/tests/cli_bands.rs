//! `sh9 coeffs --bands N` (issue #17): N = 3 is the nine-coefficient output
//! plus a `bands` field; other N carry N^2 rows whose first nine are the
//! nine; engine formats refuse N > 3.

use serde_json::Value;

fn probe() -> String {
    sh9_testkit::probe_str("latlong/grace_latlong_512x256.hdr")
}

fn run(args: &[&str]) -> (i32, String, String) {
    let o = sh9_testkit::cli::run(args);
    (o.code, o.stdout, o.stderr)
}

fn json(args: &[&str]) -> Value {
    let (code, out, err) = run(args);
    assert_eq!(code, 0, "{err}");
    serde_json::from_str(&out).unwrap()
}

#[test]
fn three_bands_is_the_default_with_a_bands_field() {
    let p = probe();
    let (_, default, _) = run(&["coeffs", &p, "--json"]);
    let (_, three, _) = run(&["coeffs", &p, "--json", "--bands", "3"]);
    assert_eq!(default, three);
    let v: Value = serde_json::from_str(&default).unwrap();
    assert_eq!(v["bands"], 3);
    assert_eq!(v["coefficients"].as_array().unwrap().len(), 9);
    let (_, t_default, _) = run(&["coeffs", &p]);
    let (_, t_three, _) = run(&["coeffs", &p, "--bands", "3"]);
    assert_eq!(t_default, t_three);
}

#[test]
fn five_bands_hold_25_rows_whose_first_nine_are_the_nine() {
    let p = probe();
    let nine = json(&["coeffs", &p, "--json"]);
    let five = json(&["coeffs", &p, "--json", "--bands", "5"]);
    assert_eq!(five["bands"], 5);
    let rows = five["coefficients"].as_array().unwrap();
    assert_eq!(rows.len(), 25);
    assert_eq!(rows[..9], nine["coefficients"].as_array().unwrap()[..]);
    let order = five["order"].as_array().unwrap();
    assert_eq!(order[9], "L3-3");
    assert_eq!(order[24], "L44");
    // The l <= 2 reports are those of the first nine.
    assert_eq!(five["irradiance_matrices"], nine["irradiance_matrices"]);
    // The table lists every row.
    let (code, table, _) = run(&["coeffs", &p, "--bands", "5"]);
    assert_eq!(code, 0);
    assert!(table.lines().any(|l| l.trim_start().starts_with("L44 ")));
}

#[test]
fn one_band_and_threejs_frame() {
    let p = probe();
    let one = json(&["coeffs", &p, "--json", "--bands", "1"]);
    assert_eq!(one["coefficients"].as_array().unwrap().len(), 1);
    let nine = json(&["coeffs", &p, "--json", "--frame", "threejs"]);
    let four = json(&["coeffs", &p, "--json", "--bands", "4", "--frame", "threejs"]);
    assert_eq!(
        four["coefficients"].as_array().unwrap()[..9],
        nine["coefficients"].as_array().unwrap()[..]
    );
}

#[test]
fn engine_formats_refuse_more_than_nine() {
    let p = probe();
    let (code, out, err) = run(&["coeffs", &p, "--bands", "5", "--format", "threejs"]);
    assert_eq!(code, 2, "{err}");
    assert!(out.is_empty());
    assert!(err.contains("holds nine coefficients"), "{err}");
    for bad in ["0", "33", "x"] {
        let (code, _, err) = run(&["coeffs", &p, "--bands", bad]);
        assert_eq!(code, 2, "{bad}: {err}");
    }
}

fn values(out: &str) -> Vec<f64> {
    out.split_whitespace().map(|t| t.parse().unwrap()).collect()
}

/// `sh9 eval --bands`: A_3 = 0, so four bands give the irradiance of three
/// (to rounding, 1e-12 relative: the nine-term sum against the recurrence)
/// while the reconstruction changes; a nine-coefficient JSON cannot give
/// five bands (usage error naming what it holds).
#[test]
fn eval_with_bands() {
    let p = probe();
    let args = |b: &'static str, q: &'static str| {
        let (code, out, err) = run(&[
            "eval",
            &p,
            "--dir",
            "0.3,0.8,-0.5",
            "--bands",
            b,
            "--quantity",
            q,
        ]);
        assert_eq!(code, 0, "{err}");
        values(&out)
    };
    let (e3, e4) = (args("3", "irradiance"), args("4", "irradiance"));
    for (a, b) in e3.iter().zip(e4.iter()) {
        assert!((a - b).abs() <= 1e-12 * a.abs(), "{a} vs {b}");
    }
    let (r3, r4) = (args("3", "radiance"), args("4", "radiance"));
    assert!(r3.iter().zip(r4.iter()).any(|(a, b)| (a - b).abs() > 1e-6));
    let (_, json3, _) = run(&["coeffs", &p, "--json"]);
    let dir = std::env::temp_dir().join(format!("sh9_bands_eval_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let jp = dir.join("c.json");
    std::fs::write(&jp, json3).unwrap();
    let (code, _, err) = run(&[
        "eval",
        jp.to_str().unwrap(),
        "--dir",
        "0,1,0",
        "--bands",
        "5",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("holds 3 bands"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}
