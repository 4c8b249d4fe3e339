//! Numbers printed for people are the shortest decimal that round-trips,
//! or a fixed documented precision, never an exponent form such as
//! `5.57657625870843798e0` (issue 16, item 4).

use assert_cmd::Command;
use std::path::{Path, PathBuf};

fn sh9(args: &[&str]) -> String {
    let o = Command::cargo_bin("sh9")
        .unwrap()
        .args(args)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout).unwrap()
}

/// Regression (issue 16, point 5): `sh9 eval` printed `5.57657625870843798e0`.
#[test]
fn eval_prints_the_shortest_round_trip_decimal() {
    let dirs = ["--dir", "0,1,0", "--dir", "1,0,0", "--dir", "-0.2,0.4,-0.9"];
    let text = sh9(&[&["eval"][..], &dirs].concat());
    let json: serde_json::Value =
        serde_json::from_str(&sh9(&[&["eval", "--json"][..], &dirs].concat())).unwrap();
    let tokens: Vec<&str> = text.split_whitespace().collect();
    assert_eq!(tokens.len(), 9);
    for (k, t) in tokens.iter().enumerate() {
        let v = json[k / 3]["value"][k % 3].as_f64().unwrap();
        // Same value exactly, written as serde_json's (ryu's) shortest form:
        // an independent shortest-decimal algorithm.
        assert_eq!(t.parse::<f64>().unwrap(), v, "{t}");
        assert_eq!(*t, serde_json::to_string(&v).unwrap(), "{t}");
        assert!(!t.contains(['e', 'E']), "{t}");
    }
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// Format specs like `{:.17e}` or `{x:+.3e}`: a `{...}` holding a colon
/// and ending in `e`/`E`, with nothing but spec characters inside.
fn exponent_specs(src: &str) -> Vec<String> {
    let mut found = Vec::new();
    let b = src.as_bytes();
    for (i, _) in src.match_indices('{') {
        let Some(len) = src[i + 1..].find('}') else {
            continue;
        };
        let inner = &src[i + 1..i + 1 + len];
        let spec_chars = inner
            .bytes()
            .all(|c| c.is_ascii_alphanumeric() || b"_:.+-#$<>^".contains(&c));
        if spec_chars && inner.contains(':') && inner.ends_with(['e', 'E']) && b[i + 1] != b'{' {
            found.push(format!("{{{inner}}}"));
        }
    }
    found
}

#[test]
fn exponent_format_scanner_finds_what_it_should() {
    assert_eq!(
        exponent_specs(r#"format!("{:.17e} {x:+.3e}")"#),
        ["{:.17e}", "{x:+.3e}"]
    );
    assert!(exponent_specs(r#"format!("{e} {name} {:.6} {value}")"#).is_empty());
}

#[test]
fn cli_sources_print_no_exponent_forms() {
    let mut files = Vec::new();
    rust_files(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &mut files,
    );
    assert!(files.len() > 10, "found {} sources", files.len());
    let mut bad = Vec::new();
    for f in files {
        let src = std::fs::read_to_string(&f).unwrap();
        for s in exponent_specs(&src) {
            bad.push(format!("{}: {s}", f.display()));
        }
    }
    assert!(
        bad.is_empty(),
        "exponent formats printed for people: {bad:#?}"
    );
}
