//! The WGSL sources, parsed and validated by naga.

use std::path::Path;

use naga::valid::{Capabilities, ModuleInfo, ValidationFlags, Validator};

/// The renderer's shader, shared by `sh9 render` and the viewer's WebGPU path.
pub const SH9_WGSL: &str = "crates/sh9-render/src/shaders/sh9.wgsl";
/// The viewer's background lookup.
pub const BACKGROUND_WGSL: &str = "web/src/gpu/background.wgsl";

/// One WGSL file as naga's IR, with its validation info.
pub struct Source {
    /// Path from the repository root, for the generated headers.
    pub path: &'static str,
    pub module: naga::Module,
}

impl Source {
    pub fn read(root: &Path, path: &'static str) -> Result<Self, String> {
        let text = std::fs::read_to_string(root.join(path)).map_err(|e| format!("{path}: {e}"))?;
        let module = naga::front::wgsl::parse_str(&text)
            .map_err(|e| format!("{path}: {}", e.emit_to_string(&text)))?;
        Validator::new(ValidationFlags::all(), Capabilities::default())
            .validate(&module)
            .map_err(|e| format!("{path}: invalid WGSL: {e}"))?;
        Ok(Source { path, module })
    }

    /// The module with only `entry` and what it uses (naga's GLSL back end
    /// asks for the features of every type in a module, so a storage
    /// texture of another entry point would make GLSL ES 3.00 refuse it).
    pub fn only(&self, entry: &str) -> Result<(naga::Module, ModuleInfo), String> {
        let mut module = self.module.clone();
        module.entry_points.retain(|e| e.name == entry);
        if module.entry_points.is_empty() {
            return Err(format!("{}: no entry point {entry}", self.path));
        }
        naga::compact::compact(&mut module, naga::compact::KeepUnused::No);
        let info = Validator::new(ValidationFlags::all(), Capabilities::default())
            .validate(&module)
            .map_err(|e| format!("{}: {entry}: invalid after compaction: {e}", self.path))?;
        Ok((module, info))
    }

    /// The named struct type, for layouts.
    pub fn struct_type(&self, name: &str) -> Result<naga::Handle<naga::Type>, String> {
        self.module
            .types
            .iter()
            .find(|(_, t)| t.name.as_deref() == Some(name))
            .map(|(h, _)| h)
            .ok_or_else(|| format!("{}: no struct {name}", self.path))
    }
}
