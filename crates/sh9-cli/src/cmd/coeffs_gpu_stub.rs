//! `sh9 coeffs --gpu` in a build without the `gpu` feature: a clear error.

use crate::error::{CliError, Result};
use crate::input::EnvInput;

/// Never constructed: [`GpuContext::open`] always fails in this build.
pub enum GpuContext {}

impl GpuContext {
    pub fn open(_adapter: Option<&str>) -> Result<GpuContext> {
        Err(CliError::runtime(
            "--gpu: this sh9 was built without the `gpu` feature (cargo build --release -p sh9-cli, default features, has it)",
        ))
    }

    pub fn project(&self, _input: &EnvInput) -> Result<sh9::projection::Projection> {
        match *self {}
    }

    pub fn json_field(&self) -> serde_json::Value {
        match *self {}
    }
}
