//! Hostile meshes (issue 10, "Meshes"): each test is named after the
//! defect it guards against and asserts the typed error and its one-line
//! message naming the file. Memory-bound cases also run as the CLI under a
//! 4 GiB address-space limit (crates/sh9-cli/tests/hostile_meshes.rs).

mod common;

use common::*;
use sh9_mesh::gltf::load_gltf_bytes_with;
use sh9_mesh::*;
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::Duration;

/// One triangle, (0,0,0) (1,0,0) (0,1,0), as little-endian f32: 36 bytes.
fn triangle_bytes() -> Vec<u8> {
    [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]
        .iter()
        .flat_map(|v| v.to_le_bytes())
        .collect()
}

fn triangle_uri() -> String {
    format!(
        "data:application/octet-stream;base64,{}",
        base64::encode(triangle_bytes())
    )
}

/// A glTF of one triangle mesh (accessor 0, POSITION) with `nodes` and
/// scene roots `roots`; `extra` adds top-level members (leading comma).
fn gltf(buffer_uri: &str, nodes: &str, roots: &str, extra: &str) -> String {
    format!(
        r#"{{"asset":{{"version":"2.0"}},
"buffers":[{{"byteLength":36,"uri":"{buffer_uri}"}}],
"bufferViews":[{{"buffer":0,"byteLength":36}}],
"accessors":[{{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}}],
"meshes":[{{"primitives":[{{"attributes":{{"POSITION":0}}}}]}}],
"nodes":[{nodes}],"scenes":[{{"nodes":[{roots}]}}],"scene":0{extra}}}"#
    )
}

/// The error of loading `text` as `name` in a fresh folder, with `limits`.
fn load_err(dir: &Path, name: &str, text: &str, limits: &MeshLimits) -> (MeshError, String) {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    let e = load_scene_with(&p, None, limits).expect_err("a hostile mesh loaded");
    let msg = e.to_string();
    assert!(!msg.contains('\n'), "not one line: {msg:?}");
    assert!(
        msg.starts_with(&p.display().to_string()),
        "does not start with the file name: {msg}"
    );
    (e, msg)
}

/// Runs `f` on a thread and fails the test if it takes longer than `secs`
/// (a read of a FIFO would block forever).
fn within<T: Send + 'static>(secs: u64, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(Duration::from_secs(secs))
        .expect("the load did not finish: it blocked")
}

fn fifo(dir: &Path, name: &str) -> PathBuf {
    let p = dir.join(name);
    let _ = std::fs::remove_file(&p);
    let ok = std::process::Command::new("mkfifo")
        .arg(&p)
        .status()
        .unwrap()
        .success();
    assert!(ok, "mkfifo failed");
    p
}

#[test]
fn gltf_nodes_listing_the_next_four_times_over_20_levels_stop_at_the_instance_limit() {
    // 21 nodes, each listing the next four times: 4^20 leaf instances from
    // a file of about 1.2 KB. It used to abort allocating 9 GB after 48 s.
    let dir = out_dir("hostile_fan_out");
    let mut nodes: Vec<String> = (0..20)
        .map(|i| format!(r#"{{"children":[{n},{n},{n},{n}]}}"#, n = i + 1))
        .collect();
    nodes.push(r#"{"mesh":0}"#.into());
    let text = gltf(&triangle_uri(), &nodes.join(","), "0", "");
    assert!(text.len() < 1400, "{} bytes", text.len());
    let t0 = std::time::Instant::now();
    let (e, msg) = load_err(&dir, "fan.gltf", &text, &MeshLimits::default());
    assert!(
        matches!(
            e,
            MeshError::Limit {
                limit: Limit::Instances,
                max: MeshLimits::DEFAULT_MAX_INSTANCES,
                ..
            }
        ),
        "{e:?}"
    );
    assert!(msg.contains("node instances"), "{msg}");
    // A million node visits: well under the 48 s it took to abort. 20 s
    // leaves room for a debug build on a loaded machine.
    assert!(t0.elapsed() < Duration::from_secs(20), "{:?}", t0.elapsed());
}

#[test]
fn gltf_fan_out_within_the_limits_draws_every_instance() {
    // Five levels of four: 4^5 = 1024 instances of the triangle.
    let mut nodes: Vec<String> = (0..5)
        .map(|i| format!(r#"{{"children":[{n},{n},{n},{n}]}}"#, n = i + 1))
        .collect();
    nodes.push(r#"{"mesh":0}"#.into());
    let text = gltf(&triangle_uri(), &nodes.join(","), "0", "");
    let scene =
        load_gltf_bytes_with(text.as_bytes(), None, "fan.gltf", &MeshLimits::default()).unwrap();
    assert_eq!(scene.draws.len(), 1024);
    assert_eq!(scene.triangle_count(), 1024);
    // The same file with a triangle limit below 1024 is refused.
    let limits = MeshLimits {
        max_triangles: 1000,
        ..MeshLimits::default()
    };
    let e = load_gltf_bytes_with(text.as_bytes(), None, "fan.gltf", &limits).unwrap_err();
    assert!(
        matches!(
            e,
            MeshError::Limit {
                limit: Limit::Triangles,
                max: 1000,
                ..
            }
        ),
        "{e:?}"
    );
}

#[test]
fn gltf_node_cycle_is_an_error() {
    let dir = out_dir("hostile_cycle");
    let text = gltf(
        &triangle_uri(),
        r#"{"children":[1]},{"children":[2],"mesh":0},{"children":[1]}"#,
        "0",
        "",
    );
    let (e, msg) = load_err(&dir, "cycle.gltf", &text, &MeshLimits::default());
    assert!(matches!(e, MeshError::Scene { .. }), "{e:?}");
    assert!(
        msg.contains("own ancestor") || msg.contains("cycle"),
        "{msg}"
    );
}

#[test]
fn gltf_buffer_view_of_length_2_pow_53_is_an_error_not_a_panic() {
    // The image's buffer view claims 2^53 bytes of a 36-byte buffer; the
    // gltf crate's importer sliced it and panicked (import.rs:196).
    let dir = out_dir("hostile_view_2_53");
    let text = gltf(&triangle_uri(), r#"{"mesh":0}"#, "0", "")
        .replace(
            r#""bufferViews":[{"buffer":0,"byteLength":36}]"#,
            r#""bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteLength":9007199254740992}]"#,
        )
        .replace(
            r#""meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}]"#,
            r#""meshes":[{"primitives":[{"attributes":{"POSITION":0},"material":0}]}],
"materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],
"textures":[{"source":0}],"images":[{"bufferView":1,"mimeType":"image/png"}]"#,
        );
    let (e, msg) = load_err(&dir, "view.gltf", &text, &MeshLimits::default());
    assert!(matches!(e, MeshError::Scene { .. }), "{e:?}");
    assert!(
        msg.contains(
            "buffer view 1 ends at byte 9007199254740992, past the end of buffer 0 (36 bytes)"
        ),
        "{msg}"
    );
}

#[test]
fn gltf_indices_pointing_at_a_float_accessor_is_an_error_not_a_panic() {
    let dir = out_dir("hostile_float_indices");
    let text = gltf(&triangle_uri(), r#"{"mesh":0}"#, "0", "")
        .replace(
            r#""max":[1,1,0]}]"#,
            r#""max":[1,1,0]},{"bufferView":0,"componentType":5126,"count":3,"type":"SCALAR"}]"#,
        )
        .replace(r#"{"POSITION":0}"#, r#"{"POSITION":0},"indices":1"#);
    let (e, msg) = load_err(&dir, "float_indices.gltf", &text, &MeshLimits::default());
    assert!(matches!(e, MeshError::Scene { .. }), "{e:?}");
    assert!(
        msg.contains(
            "indices are accessor 1 of FLOAT SCALAR; indices must be unsigned integer scalars"
        ),
        "{msg}"
    );
}

#[test]
fn gltf_accessor_past_its_view_and_count_zero_are_errors() {
    let dir = out_dir("hostile_accessor_range");
    let past = gltf(&triangle_uri(), r#"{"mesh":0}"#, "0", "")
        .replace(r#""count":3,"type":"VEC3""#, r#""count":4,"type":"VEC3""#);
    let (_, msg) = load_err(&dir, "past.gltf", &past, &MeshLimits::default());
    assert!(
        msg.contains(
            "accessor 0: 4 elements end at byte 48, past the end of buffer view 0 (36 bytes)"
        ),
        "{msg}"
    );
    let zero = gltf(&triangle_uri(), r#"{"mesh":0}"#, "0", "")
        .replace(r#""count":3,"type":"VEC3""#, r#""count":0,"type":"VEC3""#);
    let (_, msg) = load_err(&dir, "zero.gltf", &zero, &MeshLimits::default());
    assert!(msg.contains("accessor 0 has count 0"), "{msg}");
    // POSITION of the wrong type would be read as f32 VEC3 by the reader.
    let bytes = gltf(&triangle_uri(), r#"{"mesh":0}"#, "0", "").replace(
        r#""componentType":5126,"count":3"#,
        r#""componentType":5121,"count":3"#,
    );
    let (_, msg) = load_err(&dir, "u8_position.gltf", &bytes, &MeshLimits::default());
    assert!(
        msg.contains("POSITION is accessor 0 of UNSIGNED_BYTE VEC3"),
        "{msg}"
    );
}

#[test]
fn gltf_buffer_uri_dev_zero_is_refused_not_read() {
    let dir = out_dir("hostile_buffer_dev_zero");
    let text = gltf("/dev/zero", r#"{"mesh":0}"#, "0", "");
    let (e, msg) = load_err(&dir, "zero.gltf", &text, &MeshLimits::default());
    assert!(
        matches!(&e, MeshError::Reference { refusal: Refusal::Absolute, reference, .. } if reference == "/dev/zero"),
        "{e:?}"
    );
    assert!(
        msg.contains("refers to '/dev/zero': an absolute path"),
        "{msg}"
    );
    // Allowed outside paths still read only regular files.
    let open = MeshLimits {
        allow_outside_paths: true,
        ..MeshLimits::default()
    };
    let (e, msg) = within(30, move || load_err(&dir, "zero.gltf", &text, &open));
    assert!(
        matches!(
            e,
            MeshError::Reference {
                refusal: Refusal::NotRegularFile("a character device"),
                ..
            }
        ),
        "{e:?}"
    );
    assert!(
        msg.contains("a character device, not a regular file"),
        "{msg}"
    );
}

#[test]
fn gltf_buffer_in_a_fifo_is_refused_without_blocking() {
    let dir = out_dir("hostile_buffer_fifo");
    fifo(&dir, "pipe.bin");
    let text = gltf("pipe.bin", r#"{"mesh":0}"#, "0", "");
    let (e, msg) = within(30, move || {
        load_err(&dir, "fifo.gltf", &text, &MeshLimits::default())
    });
    assert!(
        matches!(
            e,
            MeshError::Reference {
                refusal: Refusal::NotRegularFile("a FIFO (named pipe)"),
                ..
            }
        ),
        "{e:?}"
    );
    assert!(
        msg.contains("refers to 'pipe.bin': a FIFO (named pipe), not a regular file"),
        "{msg}"
    );
}

#[test]
fn gltf_texture_uri_dev_zero_and_fifo_are_refused() {
    let dir = out_dir("hostile_texture_uri");
    fifo(&dir, "pipe.png");
    let textured = |uri: &str| {
        gltf(&triangle_uri(), r#"{"mesh":0}"#, "0", "")
            .replace(
                r#"{"POSITION":0}}"#,
                r#"{"POSITION":0},"material":0}"#,
            )
            .replace(
                r#","scene":0"#,
                &format!(
                    r#","scene":0,"materials":[{{"pbrMetallicRoughness":{{"baseColorTexture":{{"index":0}}}}}}],"textures":[{{"source":0}}],"images":[{{"uri":"{uri}"}}]"#
                ),
            )
    };
    let zero = textured("/dev/zero");
    let fifo_text = textured("pipe.png");
    let d = dir.clone();
    let (e, _) = within(30, move || {
        load_err(&d, "tex_zero.gltf", &zero, &MeshLimits::default())
    });
    assert!(
        matches!(
            e,
            MeshError::Reference {
                refusal: Refusal::Absolute,
                ..
            }
        ),
        "{e:?}"
    );
    let (e, msg) = within(30, move || {
        load_err(&dir, "tex_fifo.gltf", &fifo_text, &MeshLimits::default())
    });
    assert!(
        matches!(
            e,
            MeshError::Reference {
                refusal: Refusal::NotRegularFile("a FIFO (named pipe)"),
                ..
            }
        ),
        "{e:?}"
    );
    assert!(msg.contains("'pipe.png'"), "{msg}");
}

#[test]
fn gltf_buffer_outside_the_folder_is_refused_unless_allowed() {
    let base = out_dir("hostile_outside");
    let inner = base.join("mesh");
    std::fs::create_dir_all(&inner).unwrap();
    std::fs::write(base.join("outside.bin"), triangle_bytes()).unwrap();
    for uri in ["../outside.bin", "sub/..%2F..%2Foutside.bin"] {
        let text = gltf(uri, r#"{"mesh":0}"#, "0", "");
        let (e, _) = load_err(&inner, "up.gltf", &text, &MeshLimits::default());
        assert!(
            matches!(
                e,
                MeshError::Reference {
                    refusal: Refusal::OutsideFolder,
                    ..
                }
            ),
            "{uri}: {e:?}"
        );
    }
    // A symbolic link in the folder that leads out is refused too.
    let link = inner.join("link.bin");
    let _ = std::fs::remove_file(&link);
    std::os::unix::fs::symlink(base.join("outside.bin"), &link).unwrap();
    let text = gltf("link.bin", r#"{"mesh":0}"#, "0", "");
    let (e, _) = load_err(&inner, "link.gltf", &text, &MeshLimits::default());
    assert!(
        matches!(
            e,
            MeshError::Reference {
                refusal: Refusal::OutsideFolder,
                ..
            }
        ),
        "{e:?}"
    );
    // With the flag, the same file loads.
    let open = MeshLimits {
        allow_outside_paths: true,
        ..MeshLimits::default()
    };
    let p = inner.join("up.gltf");
    std::fs::write(&p, gltf("../outside.bin", r#"{"mesh":0}"#, "0", "")).unwrap();
    assert_eq!(
        load_scene_with(&p, None, &open).unwrap().triangle_count(),
        1
    );
}

#[test]
fn gltf_buffer_beyond_the_byte_budget_is_refused_before_reading() {
    let dir = out_dir("hostile_budget");
    std::fs::write(dir.join("tri.bin"), triangle_bytes()).unwrap();
    let text = gltf("tri.bin", r#"{"mesh":0}"#, "0", "");
    // The file itself fits, the 36-byte buffer does not.
    let limits = MeshLimits {
        max_bytes: text.len() as u64 + 10,
        ..MeshLimits::default()
    };
    let (e, msg) = load_err(&dir, "budget.gltf", &text, &limits);
    assert!(
        matches!(
            e,
            MeshError::Limit {
                limit: Limit::Bytes,
                ..
            }
        ),
        "{e:?}"
    );
    assert!(msg.contains("'tri.bin' needs"), "{msg}");
}

#[test]
fn obj_mtllib_dev_zero_is_refused_not_read() {
    // It used to abort allocating 8 GiB.
    let dir = out_dir("hostile_mtllib_dev_zero");
    let text = "mtllib /dev/zero\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    let (e, msg) = load_err(&dir, "zero.obj", text, &MeshLimits::default());
    assert!(
        matches!(
            e,
            MeshError::Reference {
                refusal: Refusal::Absolute,
                ..
            }
        ),
        "{e:?}"
    );
    assert!(msg.contains("refers to '/dev/zero'"), "{msg}");
    let open = MeshLimits {
        allow_outside_paths: true,
        ..MeshLimits::default()
    };
    let (e, _) = within(30, move || load_err(&dir, "zero.obj", text, &open));
    assert!(
        matches!(
            e,
            MeshError::Reference {
                refusal: Refusal::NotRegularFile("a character device"),
                ..
            }
        ),
        "{e:?}"
    );
}

#[test]
fn obj_mtllib_and_map_kd_in_fifos_are_refused_without_blocking() {
    let dir = out_dir("hostile_obj_fifo");
    fifo(&dir, "pipe.mtl");
    let text = "mtllib pipe.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    let d = dir.clone();
    let (e, _) = within(30, move || {
        load_err(&d, "fifo.obj", text, &MeshLimits::default())
    });
    assert!(
        matches!(
            e,
            MeshError::Reference {
                refusal: Refusal::NotRegularFile("a FIFO (named pipe)"),
                ..
            }
        ),
        "{e:?}"
    );
    fifo(&dir, "pipe.png");
    std::fs::write(dir.join("tex.mtl"), "newmtl m\nmap_Kd pipe.png\n").unwrap();
    let text = "mtllib tex.mtl\nusemtl m\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    let (e, _) = within(30, move || {
        load_err(&dir, "tex.obj", text, &MeshLimits::default())
    });
    assert!(
        matches!(
            e,
            MeshError::Reference {
                refusal: Refusal::NotRegularFile("a FIFO (named pipe)"),
                ..
            }
        ),
        "{e:?}"
    );
}

#[test]
fn obj_missing_mtllib_stays_a_warning() {
    let dir = out_dir("hostile_obj_missing_mtl");
    let p = dir.join("m.obj");
    std::fs::write(
        &p,
        "mtllib nowhere.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
    )
    .unwrap();
    let scene = load_scene(&p, None).unwrap();
    assert_eq!(scene.triangle_count(), 1);
    assert!(
        scene
            .warnings
            .iter()
            .any(|w| w.contains("material library")),
        "{:?}",
        scene.warnings
    );
}

#[test]
fn mesh_file_that_is_a_fifo_is_refused_without_blocking() {
    let dir = out_dir("hostile_mesh_fifo");
    for name in ["in.obj", "in.gltf", "in.glb"] {
        let p = fifo(&dir, name);
        let e = within(30, move || load_scene(&p, None).unwrap_err());
        assert!(
            e.to_string()
                .contains("a FIFO (named pipe), not a regular file"),
            "{e}"
        );
    }
}

#[test]
fn texture_flag_dev_zero_is_refused() {
    let obj = mesh_path("teapot/teapot.obj");
    let e = within(30, move || {
        load_scene(&obj, Some(Path::new("/dev/zero"))).unwrap_err()
    });
    assert!(
        matches!(&e, MeshError::Texture { reason, .. } if reason.contains("a character device")),
        "{e:?}"
    );
}

#[test]
fn obj_triangles_beyond_the_limit_are_refused() {
    let dir = out_dir("hostile_obj_triangles");
    let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n";
    let limits = MeshLimits {
        max_triangles: 1,
        ..MeshLimits::default()
    };
    let (e, msg) = load_err(&dir, "two.obj", text, &limits);
    assert!(
        matches!(
            e,
            MeshError::Limit {
                limit: Limit::Triangles,
                needed: 2,
                max: 1,
                ..
            }
        ),
        "{e:?}"
    );
    assert!(
        msg.contains("needs 2 triangles, above the limit of 1 triangles"),
        "{msg}"
    );
}

#[test]
fn obj_relative_index_before_the_first_normal_is_an_error() {
    // Found by the mutation run (scripts/fuzz.sh --mutate): `f 1/1/-11`
    // with one normal made tobj compute `(1 - 11) as usize * 3`, which
    // overflowed and panicked inside tobj.
    let dir = out_dir("hostile_obj_relative_index");
    let text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/-11 2/1/1 3/1/1\n";
    let (e, msg) = load_err(&dir, "rel.obj", text, &MeshLimits::default());
    assert!(matches!(e, MeshError::Scene { .. }), "{e:?}");
    assert!(
        msg.contains("line 6: normal index -11 out of range (1 defined before it)"),
        "{msg}"
    );
    // A huge positive texture index overflowed `vt * 2 + 1` the same way.
    let text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nf 1/4611686018427387904 2 3\n";
    let (_, msg) = load_err(&dir, "big.obj", text, &MeshLimits::default());
    assert!(
        msg.contains("texture coordinate index 4611686018427387904"),
        "{msg}"
    );
}

#[test]
fn glb_header_length_below_12_is_an_error_not_a_panic() {
    // Found by the mutation run: gltf 1.4 computes `length - 12` unchecked
    // (binary.rs:252), a panic whose text reached stderr even though it was
    // caught. The check before the crate names the problem instead.
    let mut glb = std::fs::read(repo_file("fuzz/corpus/glb/triangle.glb")).unwrap();
    glb[8..12].copy_from_slice(&4u32.to_le_bytes());
    let e = load_gltf_bytes_with(&glb, None, "short.glb", &MeshLimits::default()).unwrap_err();
    assert_eq!(
        e.to_string(),
        "short.glb: malformed glTF: GLB header claims a total length of 4 bytes, less than the 12-byte header"
    );
}

fn repo_file(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(rel)
}

#[test]
fn gltf_image_without_uri_or_buffer_view_is_an_error_not_a_panic() {
    // Found by the coverage-guided gltf target (fuzz/corpus/gltf/
    // hostile_gltf_image_without_uri_or_buffer_view.gltf): an image whose
    // `uri` is misspelt made gltf's Image::source unwrap None (image.rs:128);
    // a bufferView without mimeType unwraps None on image.rs:125.
    let dir = out_dir("hostile_image_source");
    let tex = r#","images":[IMAGE],"textures":[{"source":0}],"materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}]"#;
    for (name, image, want) in [
        (
            "no_source.gltf",
            r#"{"uriz":"x.png"}"#,
            "image 0 has neither a uri nor a bufferView",
        ),
        (
            "no_mime.gltf",
            r#"{"bufferView":0}"#,
            "image 0 has a bufferView but no mimeType",
        ),
    ] {
        let text = gltf(
            &triangle_uri(),
            r#"{"mesh":0}"#,
            "0",
            &tex.replace("IMAGE", image),
        );
        let (e, msg) = load_err(&dir, name, &text, &MeshLimits::default());
        assert!(matches!(e, MeshError::Scene { .. }), "{e:?}");
        assert!(msg.contains(want), "{msg}");
    }
}
