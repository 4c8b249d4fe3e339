//! `--bands N` beyond `sh9 coeffs` (issue #17): N-band documents read back
//! by eval and export with their band count checked, `sh9 irradiance
//! --bands/--quantity reconstruction`, `sh9 compare --bands`, the minimum
//! of E and `--window auto` of all N bands.

use assert_cmd::Command;
use serde_json::Value;
use std::path::{Path, PathBuf};

fn probe() -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/probes/latlong/grace_latlong_512x256.hdr")
        .display()
        .to_string()
}

fn run(args: &[&str]) -> (i32, String, String) {
    let o = Command::cargo_bin("sh9")
        .unwrap()
        .args(args)
        .output()
        .unwrap();
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

fn ok(args: &[&str]) -> String {
    let (code, out, err) = run(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    out
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

/// A five-band document read back: `sh9 eval` of it prints what `sh9 eval
/// --bands 5` of the map prints (the JSON keeps every f64 exactly), in
/// both frames; `sh9 export` keeps its 25 rows; engine formats refuse it
/// unless `--bands 3` asks for its first nine, which then equal the
/// nine-coefficient document's export.
#[test]
fn five_band_documents_read_back_everywhere() {
    let p = probe();
    let dir = tempfile::tempdir().unwrap();
    for frame in ["probe", "threejs"] {
        let doc = ok(&["coeffs", &p, "--bands", "5", "--json", "--frame", frame]);
        let jp = write(dir.path(), &format!("five_{frame}.json"), &doc);
        for q in ["irradiance", "reconstruction"] {
            let from_doc = ok(&["eval", &jp, "--dir", "0.3,0.8,-0.5", "--quantity", q]);
            let from_map = ok(&[
                "eval",
                &p,
                "--bands",
                "5",
                "--dir",
                "0.3,0.8,-0.5",
                "--quantity",
                q,
            ]);
            if frame == "probe" {
                assert_eq!(from_doc, from_map, "{q}");
            } else {
                // threejs -> probe on reading: a reflection of every band,
                // rounding ~1e-16 per term (measured 2e-15): 1e-12 relative.
                let num = |s: &str| -> Vec<f64> {
                    s.split_whitespace().map(|t| t.parse().unwrap()).collect()
                };
                for (a, b) in num(&from_doc).iter().zip(num(&from_map).iter()) {
                    assert!((a - b).abs() <= 1e-12 * b.abs(), "{q}: {a} vs {b}");
                }
            }
        }
        let v: Value = serde_json::from_str(&doc).unwrap();
        let back: Value =
            serde_json::from_str(&ok(&["export", &jp, "--format", "json", "--frame", frame]))
                .unwrap();
        assert_eq!(back["bands"], 5);
        assert_eq!(back["order"], v["order"]);
        if frame == "probe" {
            assert_eq!(back["coefficients"], v["coefficients"]);
        } else {
            // Read into the probe frame and written back: two reflections
            // of every band, rounding only (1e-12 of the largest value).
            let flat = |x: &Value| -> Vec<f64> {
                x.as_array()
                    .unwrap()
                    .iter()
                    .flat_map(|r| r.as_array().unwrap().iter().map(|t| t.as_f64().unwrap()))
                    .collect()
            };
            let (a, b) = (flat(&back["coefficients"]), flat(&v["coefficients"]));
            let peak = b.iter().fold(0.0f64, |m, t| m.max(t.abs()));
            assert_eq!(a.len(), 75);
            for (x, y) in a.iter().zip(b.iter()) {
                assert!((x - y).abs() <= 1e-12 * peak, "{x} vs {y}");
            }
        }
    }
    let five = write(
        dir.path(),
        "five.json",
        &ok(&["coeffs", &p, "--bands", "5", "--json"]),
    );
    let nine = write(dir.path(), "nine.json", &ok(&["coeffs", &p, "--json"]));
    let (code, out, err) = run(&["export", &five, "--format", "threejs"]);
    assert_eq!(code, 2, "{err}");
    assert!(out.is_empty());
    assert!(
        err.contains("holds nine coefficients") && err.contains("--bands 3"),
        "{err}"
    );
    // The same export but for the "source" (the file's name).
    assert_eq!(
        ok(&["export", &five, "--bands", "3", "--format", "threejs"]).replace(&five, "X"),
        ok(&["export", &nine, "--format", "threejs"]).replace(&nine, "X")
    );
    // More bands than the document holds.
    let (code, _, err) = run(&["eval", &five, "--bands", "6", "--dir", "0,1,0"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("holds 5 bands"), "{err}");
    // A map projected by export itself.
    let direct: Value =
        serde_json::from_str(&ok(&["export", &p, "--bands", "5", "--format", "json"])).unwrap();
    let v: Value = serde_json::from_str(&std::fs::read_to_string(&five).unwrap()).unwrap();
    assert_eq!(direct["coefficients"], v["coefficients"]);
}

/// Documents whose band count does not match their rows (or whose order
/// is not sh9's) are refused with one line naming the file, exit 1.
#[test]
fn mismatched_band_documents_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let rows = |n: usize| vec![vec![0.5, 0.25, 0.125]; n];
    let cases: Vec<(Value, &str)> = vec![
        (
            serde_json::json!({"bands": 5, "coefficients": rows(9)}),
            "'bands' is 5 (25 rows) but 'coefficients' has 9 rows",
        ),
        (
            serde_json::json!({"coefficients": rows(10)}),
            "has 10 rows; a document without 'bands' holds the nine",
        ),
        (
            serde_json::json!({"coefficients": rows(25)}),
            "has 25 rows; a document without 'bands' holds the nine",
        ),
        (
            serde_json::json!({"bands": 0, "coefficients": rows(0)}),
            "'bands' is 0",
        ),
        (
            serde_json::json!({"bands": "four", "coefficients": rows(16)}),
            "'bands' is \"four\"",
        ),
        (
            serde_json::json!({"bands": 2, "coefficients": rows(4), "order": ["L00", "L1-1", "L10"]}),
            "'order' names 3 coefficients but 'coefficients' has 4 rows",
        ),
        (
            serde_json::json!({"bands": 2, "coefficients": rows(4), "order": ["L00", "L11", "L10", "L1-1"]}),
            "where sh9's order (index l(l+1)+m) has L1-1",
        ),
    ];
    for (k, (doc, want)) in cases.iter().enumerate() {
        let jp = write(dir.path(), &format!("bad{k}.json"), &doc.to_string());
        for args in [
            vec!["eval", jp.as_str(), "--dir", "0,1,0"],
            vec!["export", jp.as_str(), "--format", "json"],
        ] {
            let (code, out, err) = run(&args);
            assert_eq!(code, 1, "{doc}: {err}");
            assert!(out.is_empty());
            assert!(err.contains(want) && err.contains(&jp), "{doc}: {err}");
            assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        }
    }
    // `bands` says how many: 4 rows are 2 bands.
    let two = serde_json::json!({"bands": 2, "coefficients": rows(4)});
    let jp = write(dir.path(), "two.json", &two.to_string());
    let v: Value = serde_json::from_str(&ok(&["export", &jp, "--format", "json"])).unwrap();
    assert_eq!(v["bands"], 2);
    assert_eq!(v["coefficients"].as_array().unwrap().len(), 4);
}

fn read_pfm(path: &Path) -> sh9_io::Image {
    sh9_io::load(path).unwrap().image
}

/// The direction of latlong texel (x, y) of a W x H map (README,
/// Conventions): phi = 2 pi (u - 1/2), theta = pi v from +y.
fn latlong_dir(x: usize, y: usize, w: usize, h: usize) -> String {
    let phi = 2.0 * std::f64::consts::PI * ((x as f64 + 0.5) / w as f64 - 0.5);
    let theta = std::f64::consts::PI * (y as f64 + 0.5) / h as f64;
    format!(
        "{},{},{}",
        theta.sin() * phi.sin(),
        theta.cos(),
        theta.sin() * phi.cos()
    )
}

/// `sh9 irradiance --bands 3` is the default map byte for byte; `--bands 9
/// --quantity reconstruction` holds `sh9 eval --bands 9 --quantity
/// reconstruction` at the texel directions (to the f32 of the PFM: 1e-6
/// of the largest value); `--method brute` refuses bands and the
/// reconstruction (exit 2).
#[test]
fn irradiance_maps_of_any_order_and_the_reconstruction() {
    let p = probe();
    let dir = tempfile::tempdir().unwrap();
    let out = |name: &str| dir.path().join(name).display().to_string();
    ok(&["irradiance", &p, "-o", &out("a.pfm"), "--size", "16"]);
    ok(&[
        "irradiance",
        &p,
        "-o",
        &out("b.pfm"),
        "--size",
        "16",
        "--bands",
        "3",
    ]);
    assert_eq!(
        std::fs::read(out("a.pfm")).unwrap(),
        std::fs::read(out("b.pfm")).unwrap()
    );
    let line = ok(&[
        "irradiance",
        &p,
        "-o",
        &out("r.pfm"),
        "--size",
        "16",
        "--bands",
        "9",
        "--quantity",
        "reconstruction",
    ]);
    assert!(line.contains("from 9 bands (81 coefficients)"), "{line}");
    let img = read_pfm(Path::new(&out("r.pfm")));
    let (w, h) = (img.width, img.height);
    let peak = img.data.iter().fold(0.0f32, |m, v| m.max(v.abs())) as f64;
    for (x, y) in [(0, 0), (5, 3), (17, 8), (31, 15)] {
        let want: Vec<f64> = ok(&[
            "eval",
            &p,
            "--bands",
            "9",
            "--quantity",
            "reconstruction",
            "--dir",
            &latlong_dir(x, y, w, h),
        ])
        .split_whitespace()
        .map(|t| t.parse().unwrap())
        .collect();
        for ch in 0..3 {
            let got = img.data[3 * (y * w + x) + ch] as f64;
            assert!(
                (got - want[ch]).abs() < 1e-6 * peak,
                "({x},{y}) {got} vs {}",
                want[ch]
            );
        }
    }
    let never = out("never.pfm");
    for extra in [["--quantity", "reconstruction"], ["--bands", "5"]] {
        let mut args = vec!["irradiance", &p, "-o", &never, "--method", "brute"];
        args.extend(extra);
        let (code, _, err) = run(&args);
        assert_eq!(code, 2, "{err}");
        assert!(!Path::new(&never).exists());
    }
}

/// `sh9 compare --bands 5`: the document says so and carries 25 rows; on
/// Grace the irradiance error falls from three to five bands (RESULTS.md:
/// A_4 is the first non-zero band after l = 2); the default document has
/// no `bands` field (unchanged) and the table names the bands.
#[test]
fn compare_with_bands() {
    let p = probe();
    let doc = |b: &str| -> Value {
        serde_json::from_str(&ok(&["compare", &p, "--size", "8", "--json", "--bands", b])).unwrap()
    };
    let (three, five) = (doc("3"), doc("5"));
    assert!(three.get("bands").is_none());
    assert_eq!(three["coefficients"].as_array().unwrap().len(), 9);
    assert_eq!(five["bands"], 5);
    assert_eq!(five["coefficients"].as_array().unwrap().len(), 25);
    let lum = |v: &Value, k: &str| v["errors"]["luminance"][k].as_f64().unwrap();
    assert!(lum(&five, "max") < lum(&three, "max"));
    assert!(lum(&five, "mean") < lum(&three, "mean"));
    let t = ok(&["compare", &p, "--size", "8", "--bands", "5"]);
    assert!(
        t.contains("Irradiance from the 5 bands (25 coefficients)"),
        "{t}"
    );
    assert!(t.contains("RH2001's T/25"), "{t}");
}

/// A 64x32 latlong PFM lit by one bright texel (and a dim floor): a
/// point-like light, which rings at every order.
fn point_light_map(dir: &Path) -> String {
    let (w, h) = (64, 32);
    let mut data = vec![0.01f32; 3 * w * h];
    let i = 3 * (10 * w + 40);
    data[i..i + 3].copy_from_slice(&[500.0, 400.0, 300.0]);
    let p = dir.join("spot.pfm");
    let img = sh9_io::Image::from_data(w, h, data).unwrap();
    sh9_io::save(&p, &img, &sh9_io::SaveOptions::default()).unwrap();
    p.display().to_string()
}

/// The minimum of E and `--window auto` of all N bands: exact up to four
/// bands, sampled from five on (the document says which); a point-like
/// light rings at every N and the auto window leaves the reported minimum
/// >= 0. On Grace five and nine bands do not ring, and no window is applied.
#[test]
fn minimum_and_auto_window_of_all_bands() {
    let dir = tempfile::tempdir().unwrap();
    let spot = point_light_map(dir.path());
    for (b, exact) in [("4", true), ("5", false), ("9", false)] {
        let v: Value = serde_json::from_str(&ok(&[
            "coeffs", &spot, "--bands", b, "--json", "--window", "auto",
        ]))
        .unwrap();
        let min = &v["min_irradiance"];
        assert_eq!(min["exact"], exact, "{b}");
        assert_eq!(min["negative"], false, "{b}: {min}");
        assert_eq!(v["window"]["auto"], true);
        assert!(
            v["window"]["cutoff"].as_f64().is_some(),
            "{b}: {}",
            v["window"]
        );
        assert!(v["window"]["min_irradiance_before"].as_f64().unwrap() < 0.0);
        let d = min["description"].as_str().unwrap();
        assert!(d.contains(&format!("all {b} bands")), "{d}");
    }
    let p = probe();
    for b in ["5", "9"] {
        let v: Value = serde_json::from_str(&ok(&[
            "coeffs", &p, "--bands", b, "--json", "--window", "auto",
        ]))
        .unwrap();
        assert!(v["window"]["cutoff"].is_null(), "{b}: {}", v["window"]);
        assert_eq!(v["min_irradiance"]["negative"], false);
    }
    // Three bands: the document it always was (no `exact` field).
    let v: Value = serde_json::from_str(&ok(&["coeffs", &p, "--json"])).unwrap();
    assert!(v["min_irradiance"].get("exact").is_none());
}

/// `sh9 coeffs` printed the coefficient rows and the matrices twice (two
/// changes to the table merged side by side).
#[test]
fn coeffs_table_prints_the_coefficients_once() {
    let p = probe();
    for b in ["3", "5"] {
        let t = ok(&["coeffs", &p, "--bands", b]);
        let count = |s: &str| t.lines().filter(|l| l.trim_start().starts_with(s)).count();
        assert_eq!(count("L00 "), 1, "{t}");
        assert_eq!(count("Irradiance matrices"), 1, "{t}");
    }
}
