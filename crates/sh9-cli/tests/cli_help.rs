//! Help texts: every subcommand's examples fit an 80-column terminal
//! without clap wrapping them (issue 16, item 6), and the layout names the
//! help shows are the ones the parser takes (item 5).

use assert_cmd::Command;
use sh9::layout::{LayoutKind, LAYOUT_NAMES};

fn help(args: &[&str], columns: usize) -> String {
    let o = Command::cargo_bin("sh9")
        .unwrap()
        .args(args)
        .arg("--help")
        .env("COLUMNS", columns.to_string())
        .output()
        .unwrap();
    assert!(o.status.success(), "{args:?}");
    String::from_utf8(o.stdout).unwrap()
}

/// The subcommands `sh9 --help` lists, plus the hidden benchmark one.
fn subcommands() -> Vec<String> {
    let top = help(&[], 200);
    let mut names: Vec<String> = top
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| !l.trim().is_empty())
        .filter_map(|l| l.split_whitespace().next().map(str::to_owned))
        .filter(|n| n != "help")
        .collect();
    names.push("bench-irradiance".into());
    names
}

/// The block that starts with `Examples:`, up to the first blank line.
fn examples(text: &str) -> Vec<&str> {
    text.lines()
        .skip_while(|l| !l.starts_with("Examples:"))
        .take_while(|l| !l.trim().is_empty())
        .collect()
}

/// Regression (issue 16, point 7): `sh9 irradiance --help` wrapped its
/// examples in the middle of a comment.
#[test]
fn every_help_shows_its_examples_unwrapped_at_80_columns() {
    let subs = subcommands();
    assert!(subs.len() >= 9, "{subs:?}");
    let mut cases: Vec<Vec<&str>> = vec![vec![]];
    cases.extend(subs.iter().map(|s| vec![s.as_str()]));
    for args in cases {
        let narrow = help(&args, 80);
        let wide = help(&args, 1000);
        let ex = examples(&narrow);
        assert!(ex.len() >= 2, "{args:?}: no examples first:\n{narrow}");
        assert!(
            narrow.starts_with("Examples:"),
            "{args:?}: help must start with examples"
        );
        for l in &ex {
            assert!(
                l.chars().count() <= 80,
                "{args:?}: {} columns: {l}",
                l.chars().count()
            );
        }
        // At 80 columns clap must not have re-flowed any example line.
        assert_eq!(ex, examples(&wide), "{args:?}");
    }
}

fn squash(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Regression (issue 16, point 6): the top-level help said "ball" and
/// `--layout ball` was refused.
#[test]
fn layout_names_in_help_errors_and_parser_are_one_list() {
    let names = squash(&LayoutKind::names_text());
    for sub in ["coeffs", "eval", "export", "irradiance", "compare"] {
        assert!(squash(&help(&[sub], 1000)).contains(&names), "{sub} --help");
    }
    let o = Command::cargo_bin("sh9")
        .unwrap()
        .args(["coeffs", "--layout", "nope"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains(&names));
    let probe = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/probes/angular/grace_probe.hdr"
    );
    for (kind, aliases) in LAYOUT_NAMES {
        if kind != LayoutKind::MirrorBall {
            continue;
        }
        for a in aliases {
            let o = Command::cargo_bin("sh9")
                .unwrap()
                .args(["coeffs", "--json", "--layout", a, probe])
                .output()
                .unwrap();
            assert!(o.status.success(), "--layout {a}");
            let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
            assert_eq!(v["layout"], "mirrorball", "--layout {a}");
        }
    }
    // Every word the top-level help offers as a layout is one the parser takes.
    let top = help(&[], 1000);
    let line = top.lines().find(|l| l.contains("any layout:")).unwrap();
    let list = line.split("any layout:").nth(1).unwrap();
    for w in list.split(',').map(str::trim) {
        assert!(
            w.parse::<LayoutKind>().is_ok(),
            "top-level help offers '{w}'"
        );
    }
}
