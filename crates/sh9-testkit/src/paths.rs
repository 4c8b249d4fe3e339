//! The shared test data beside the repository (`../shared`: probes,
//! meshes, reference files).

use std::path::PathBuf;

/// `../shared` of the repository (`rel` inside it).
pub fn shared(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared")
        .join(rel)
}

/// A file or folder under `../shared/probes`.
pub fn probe(rel: &str) -> PathBuf {
    shared("probes").join(rel)
}

/// [`probe`] as a string, for command lines.
pub fn probe_str(rel: &str) -> String {
    probe(rel).display().to_string()
}

/// A file under `../shared/meshes`.
pub fn mesh(rel: &str) -> PathBuf {
    shared("meshes").join(rel)
}
