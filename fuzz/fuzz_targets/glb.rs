//! Coverage-guided fuzzing of the glTF loader on GLB input through
//! sh9-mesh's own entry point (`load_gltf_bytes_with`, default limits;
//! no folder, so only embedded data is read). Any panic, abort or
//! out-of-memory is a finding.
#![no_main]

use sh9_mesh::{gltf::load_gltf_bytes_with, MeshLimits};

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(e) = load_gltf_bytes_with(data, None, "fuzz.glb", &MeshLimits::default()) {
        let msg = e.to_string();
        assert!(!msg.contains('\n'), "{msg}");
    }
});
