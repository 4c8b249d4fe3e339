//! SIGINT and SIGTERM in every subcommand but `sh9 view` (which stops its
//! server itself): the temporary files of outputs being written are removed
//! (sh9-io's registry, `sh9_io::remove_temporary_files`), one line says so,
//! and the process exits 130 or 143 (128 + the signal, as shells report it).
//! Outputs are renamed into place under the registry's lock, so after the
//! line no output appears or changes. A temporary file left by a run killed
//! otherwise (SIGKILL, power loss) is `.NAME.PID.N.sh9tmp` beside the
//! destination NAME (README, "Outputs"): safe to delete.

/// The line printed on a signal; `written`: outputs already complete.
pub fn message(written: usize) -> String {
    match written {
        0 => "interrupted; nothing was written".to_owned(),
        n => format!(
            "interrupted; the output being written was removed ({n} written before it stay)"
        ),
    }
}

/// Installs the handler (a thread waiting for the signals). Where it cannot
/// be installed the default action stays: the process dies, and outputs are
/// still never half-written (temporary file + rename).
#[cfg(unix)]
pub fn install() {
    use signal_hook::consts::{SIGINT, SIGTERM};
    let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM]) else {
        return;
    };
    std::thread::spawn(move || {
        if let Some(sig) = signals.forever().next() {
            let written = sh9_io::remove_temporary_files();
            eprintln!("sh9: {}", message(written));
            std::process::exit(128 + sig);
        }
    });
}

/// Elsewhere: Ctrl-C through the `ctrlc` crate, exit 130.
#[cfg(not(unix))]
pub fn install() {
    let _ = ctrlc::set_handler(|| {
        let written = sh9_io::remove_temporary_files();
        eprintln!("sh9: {}", message(written));
        std::process::exit(130);
    });
}
