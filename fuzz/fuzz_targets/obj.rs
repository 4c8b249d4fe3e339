//! Coverage-guided fuzzing of the OBJ loader through sh9-mesh's own entry
//! point (`load_obj_bytes_with`, default limits; no folder, so `mtllib` and
//! `map_Kd` are not read). Any panic, abort or out-of-memory is a finding.
#![no_main]

use sh9_mesh::{obj::load_obj_bytes_with, MeshLimits};

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(e) = load_obj_bytes_with(data, None, "fuzz.obj", &MeshLimits::default()) {
        let msg = e.to_string();
        assert!(!msg.contains('\n'), "{msg}");
    }
});
