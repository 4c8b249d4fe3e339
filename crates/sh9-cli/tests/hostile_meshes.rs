//! `sh9 render --mesh` on hostile meshes (issue 10), as a user runs it:
//! under a 4 GiB address-space limit (`ulimit -v`) and a 60 s wall-clock
//! limit, each must end with exit 1, one line on stderr naming the file,
//! no panic text, and no output written. The mesh is loaded before any GPU
//! is looked for, so these run without an adapter.

use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

/// The fuzz corpus's triangle glTF: three nodes drawing one triangle mesh
/// from an embedded buffer.
fn triangle() -> Value {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz/corpus/gltf/triangle.gltf");
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

struct Run {
    code: i32,
    stderr: String,
    took: Duration,
}

/// `sh9 render --mesh MESH -o OUT EXTRA...` under `ulimit -v 4 GiB`.
fn render(dir: &Path, mesh: &Path, extra: &[&str]) -> Run {
    let out = dir.join("out.png");
    let bin = assert_cmd::cargo::cargo_bin("sh9");
    let mut script = format!(
        "ulimit -v 4194304; exec timeout 60 '{}' render --mesh '{}' -o '{}'",
        bin.display(),
        mesh.display(),
        out.display()
    );
    for e in extra {
        script.push_str(&format!(" '{e}'"));
    }
    let t0 = Instant::now();
    let o = Command::new("bash")
        .arg("-c")
        .arg(&script)
        .output()
        .unwrap();
    let r = Run {
        code: o.status.code().unwrap_or(-1),
        stderr: String::from_utf8_lossy(&o.stderr).into_owned(),
        took: t0.elapsed(),
    };
    assert!(!out.exists(), "an output was written: {}", r.stderr);
    r
}

/// Exit 1, one line naming `mesh`, containing `want`, no panic text.
fn assert_refused(r: &Run, mesh: &Path, want: &str) {
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(!r.stderr.contains("panicked"), "{}", r.stderr);
    let lines: Vec<&str> = r.stderr.lines().collect();
    assert_eq!(lines.len(), 1, "not one line: {:?}", r.stderr);
    assert!(
        lines[0].contains(&mesh.display().to_string()),
        "{}",
        lines[0]
    );
    assert!(lines[0].contains(want), "wanted {want:?} in {}", lines[0]);
}

fn write(dir: &Path, name: &str, v: &Value) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, serde_json::to_vec(v).unwrap()).unwrap();
    p
}

#[test]
fn gltf_fan_out_of_4_pow_20_instances_ends_in_seconds_at_the_limit() {
    let dir = tempfile::tempdir().unwrap();
    let mut g = triangle();
    let mut nodes: Vec<Value> = (1..=20)
        .map(|n| json!({ "children": [n, n, n, n] }))
        .collect();
    nodes.push(json!({ "mesh": 0 }));
    g["nodes"] = Value::Array(nodes);
    g["scenes"] = json!([{ "nodes": [0] }]);
    let p = write(dir.path(), "fan.gltf", &g);
    assert!(std::fs::metadata(&p).unwrap().len() < 1500);
    let r = render(dir.path(), &p, &[]);
    assert_refused(&r, &p, "node instances, above the limit of 1000000");
    assert!(r.stderr.contains("--max-instances"), "{}", r.stderr);
    // It used to abort after 48 s; the walk stops at the limit.
    assert!(r.took < Duration::from_secs(30), "{:?}", r.took);
}

#[test]
fn obj_mtllib_dev_zero_is_refused_with_the_flag_named() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("zero.obj");
    std::fs::write(&p, "mtllib /dev/zero\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    let r = render(dir.path(), &p, &[]);
    assert_refused(&r, &p, "refers to '/dev/zero': an absolute path");
    assert!(r.stderr.contains("--allow-outside-paths"), "{}", r.stderr);
    // With the flag, still only regular files: refused, not read.
    let r = render(dir.path(), &p, &["--allow-outside-paths"]);
    assert_refused(&r, &p, "a character device, not a regular file");
}

#[test]
fn gltf_buffer_and_texture_dev_zero_and_fifo_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("pipe.bin");
    assert!(Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap()
        .success());
    let mut g = triangle();
    g["buffers"][0]["uri"] = json!("/dev/zero");
    let p = write(dir.path(), "zero.gltf", &g);
    let r = render(dir.path(), &p, &["--allow-outside-paths"]);
    assert_refused(&r, &p, "'/dev/zero': a character device");
    g["buffers"][0]["uri"] = json!("pipe.bin");
    let p = write(dir.path(), "fifo.gltf", &g);
    let r = render(dir.path(), &p, &[]);
    assert_refused(
        &r,
        &p,
        "'pipe.bin': a FIFO (named pipe), not a regular file",
    );
    // A texture in a FIFO: the image URI of a base colour texture.
    let mut g = triangle();
    g["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = json!({ "index": 0 });
    g["textures"] = json!([{ "source": 0 }]);
    g["images"] = json!([{ "uri": "pipe.bin" }]);
    let p = write(dir.path(), "tex.gltf", &g);
    let r = render(dir.path(), &p, &[]);
    assert_refused(&r, &p, "a FIFO");
}

#[test]
fn gltf_crate_panics_are_errors_without_panic_text() {
    let dir = tempfile::tempdir().unwrap();
    // An image buffer view of 2^53 bytes (gltf import.rs:196 panicked).
    let mut g = triangle();
    g["bufferViews"]
        .as_array_mut()
        .unwrap()
        .push(json!({ "buffer": 0, "byteLength": 9007199254740992u64 }));
    g["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = json!({ "index": 0 });
    g["textures"] = json!([{ "source": 0 }]);
    g["images"] = json!([{ "bufferView": 4, "mimeType": "image/png" }]);
    let p = write(dir.path(), "view.gltf", &g);
    let r = render(dir.path(), &p, &[]);
    assert_refused(&r, &p, "buffer view 4 ends at byte 9007199254740992");
    // `indices` pointing at the float POSITION accessor.
    let mut g = triangle();
    g["meshes"][0]["primitives"][0]["indices"] = json!(0);
    let p = write(dir.path(), "float_indices.gltf", &g);
    let r = render(dir.path(), &p, &[]);
    assert_refused(&r, &p, "indices must be unsigned integer scalars");
    // A GLB header whose length is below its own 12 bytes.
    let glb_path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz/corpus/glb/triangle.glb");
    let mut glb = std::fs::read(glb_path).unwrap();
    glb[8..12].copy_from_slice(&4u32.to_le_bytes());
    let p = dir.path().join("short.glb");
    std::fs::write(&p, &glb).unwrap();
    let r = render(dir.path(), &p, &[]);
    assert_refused(&r, &p, "GLB header claims a total length of 4 bytes");
}

#[test]
fn mesh_that_is_a_fifo_is_refused_at_once() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("in.obj");
    assert!(Command::new("mkfifo").arg(&p).status().unwrap().success());
    let r = render(dir.path(), &p, &[]);
    assert_refused(&r, &p, "a FIFO (named pipe), not a regular file");
    assert!(r.took < Duration::from_secs(30), "{:?}", r.took);
}

#[test]
fn triangle_limit_flag_refuses_and_names_itself() {
    let dir = tempfile::tempdir().unwrap();
    let p = write(dir.path(), "two.gltf", &triangle());
    let r = render(dir.path(), &p, &["--max-triangles", "1"]);
    assert_refused(&r, &p, "needs 2 triangles, above the limit of 1 triangles");
    assert!(r.stderr.contains("--max-triangles"), "{}", r.stderr);
}
