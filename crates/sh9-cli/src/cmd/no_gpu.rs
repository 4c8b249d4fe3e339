//! `sh9 render` and `sh9 figures` in a binary built without the `gpu`
//! feature (`cargo build -p sh9-cli --no-default-features`, the light binary
//! scripts/quickstart.sh builds first): the subcommands stay listed so that
//! the help reads the same, and running one says how to get the full binary.

use crate::error::{CliError, Result};
use clap::Args;

#[derive(Args, Debug)]
pub struct NoGpuArgs {
    /// Ignored: this binary has no GPU renderer.
    #[arg(trailing_var_arg = true, allow_hyphen_values = true, hide = true)]
    pub rest: Vec<String>,
}

/// The one message for every GPU subcommand of a light binary (exit 1: the
/// command line is fine, this binary cannot do the work).
pub fn run(subcommand: &str, _a: NoGpuArgs) -> Result<()> {
    Err(CliError::runtime(format!(
        "{subcommand}: this sh9 was built without the GPU renderer (cargo feature `gpu`); \
         build the full binary: cargo build --release -p sh9-cli"
    )))
}
