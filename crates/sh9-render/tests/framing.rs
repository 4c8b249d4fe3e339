//! `sh9 render`'s default framing on the cases the viewer's camera is tested
//! on too (tests/framing/cases.json, read by web/test/unit/math.test.ts): the
//! same box, view and image give the same camera distance and eye in both,
//! so `sh9 render` and `sh9 view` frame a mesh the same. The expected values
//! were computed independently (Python, from the definition in the file).

use sh9_render::mesh::Bounds;
use sh9_render::OrbitCamera;

fn v3(v: &serde_json::Value) -> [f64; 3] {
    std::array::from_fn(|i| v[i].as_f64().unwrap())
}

#[test]
fn the_scene_sits_in_the_probe_frame_as_the_viewer_places_it() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/framing/cases.json"
    );
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let m: [[f64; 3]; 3] = std::array::from_fn(|i| v3(&doc["probe_from_scene"][i]));
    assert_eq!(m, sh9::frame::PROBE_FROM_SCENE);
}

#[test]
fn default_framing_matches_the_shared_cases() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/framing/cases.json"
    );
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let cases = doc["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 5);
    for c in cases {
        let name = c["name"].as_str().unwrap();
        let bounds = Bounds {
            min: v3(&c["min"]),
            max: v3(&c["max"]),
        };
        let cam = OrbitCamera {
            yaw_deg: c["yaw_deg"].as_f64().unwrap(),
            pitch_deg: c["pitch_deg"].as_f64().unwrap(),
            fov_deg: c["fov_deg"].as_f64().unwrap(),
            ..OrbitCamera::default()
        }
        .resolve(
            &bounds,
            c["width"].as_u64().unwrap() as u32,
            c["height"].as_u64().unwrap() as u32,
        );
        let want = v3(&c["eye"]);
        let d: f64 = (0..3)
            .map(|i| (cam.eye[i] - cam.target[i]).powi(2))
            .sum::<f64>()
            .sqrt();
        // f64 trigonometry in both: 1e-12 relative is rounding.
        let dist = c["distance"].as_f64().unwrap();
        assert!(
            (d - dist).abs() <= 1e-12 * dist,
            "{name}: distance {d} vs {dist}"
        );
        for i in 0..3 {
            assert!(
                (cam.eye[i] - want[i]).abs() <= 1e-12 * dist,
                "{name}: eye {:?} vs {want:?}",
                cam.eye
            );
        }
    }
}
