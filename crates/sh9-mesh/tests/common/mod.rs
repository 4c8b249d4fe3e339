//! Shared helpers of the mesh tests.
#![allow(dead_code)]

/// A file of the shared meshes (`../shared/meshes/REL` beside the checkout).
pub fn mesh_path(rel: &str) -> std::path::PathBuf {
    std::path::PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/meshes/"
    ))
    .join(rel)
}

/// Where a test may write files (`$TMPDIR/sh9-mesh-tests/NAME`).
pub fn out_dir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join("sh9-mesh-tests").join(name);
    std::fs::create_dir_all(&d).unwrap();
    d
}
