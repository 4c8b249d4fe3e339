//! GPU tests without a GPU: a visible SKIP line, and a failure when the
//! run asks for a GPU (`SH9_REQUIRE_GPU=1`, as the README's test command
//! sets where it expects one).

/// Call where a GPU test finds no adapter (or device): prints
/// `SKIP <test>: <reason>` to stderr (the test is named by its thread, as
/// the test harness names it) and returns, so the test can return early;
/// with `SH9_REQUIRE_GPU=1` it panics instead, so a skip never counts as a
/// pass in a run that needs the GPU.
pub fn skip(reason: &str) {
    let thread = std::thread::current();
    let test = thread.name().unwrap_or("a GPU test");
    if require_gpu() {
        panic!("{test}: {reason}, and SH9_REQUIRE_GPU=1 forbids skipping");
    }
    // Straight to the stderr handle: the test harness captures eprintln!
    // (shown only on failure), and a skip must be seen in a passing run.
    use std::io::Write;
    let _ = writeln!(std::io::stderr(), "SKIP {test}: {reason}");
}

/// Whether this run forbids GPU skips (`SH9_REQUIRE_GPU=1`).
pub fn require_gpu() -> bool {
    std::env::var("SH9_REQUIRE_GPU").is_ok_and(|v| v == "1")
}
