//! The `sh9` binary as a subprocess, for the CLI's integration tests (the
//! binary cargo built for the test run, found by `assert_cmd`).

use assert_cmd::Command;
use serde_json::Value;

/// What a run printed and its exit code (-1 when killed by a signal).
pub struct Out {
    pub code: i32,
    pub stdout: String,
    pub stderr: String,
}

/// A `Command` for the `sh9` binary under test.
pub fn sh9() -> Command {
    Command::cargo_bin("sh9").unwrap()
}

/// Runs `sh9 args...` with `stdin` (none: empty).
pub fn run_in(args: &[&str], stdin: Option<&str>) -> Out {
    let mut c = sh9();
    c.args(args);
    if let Some(s) = stdin {
        c.write_stdin(s);
    }
    let o = c.output().unwrap();
    Out {
        code: o.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&o.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&o.stderr).into_owned(),
    }
}

/// Runs `sh9 args...`.
pub fn run(args: &[&str]) -> Out {
    run_in(args, None)
}

/// Runs `sh9 args...`, which must exit 0.
pub fn ok(args: &[&str]) -> Out {
    let o = run(args);
    assert_eq!(o.code, 0, "{args:?}: {}", o.stderr);
    o
}

/// Runs `sh9 args...`, which must exit 0 and print one JSON document.
pub fn json(args: &[&str]) -> Value {
    let o = ok(args);
    serde_json::from_str(&o.stdout).unwrap_or_else(|e| panic!("{args:?}: {e}: {}", o.stdout))
}
