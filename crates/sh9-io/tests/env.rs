//! The one loading API (`sh9_io::env`): every source, the policy order, the
//! typed hints (no front end's flag in any message).

mod common;

use common::{test_image, Scratch};
use sh9::layout::{Layout, LayoutKind};
use sh9_io::env::{Hint, LoadError, LoadOptions, PixelPolicy, Source, Warning};
use sh9_io::{load_env, Format, Image};

fn pfm(img: &Image) -> Vec<u8> {
    sh9_io::encode(img, Format::Pfm, &Default::default(), "t").unwrap()
}

fn no_flag(msg: &str) {
    for flag in ["--", "sanitize", "layout=", "max_pixels", "tick"] {
        assert!(
            !msg.contains(flag),
            "a front end's words in a library message: {msg}"
        );
    }
}

#[test]
fn bytes_are_decoded_with_the_layout_detected() {
    let b = pfm(&test_image(16, 8));
    let env = load_env(
        Source::Bytes {
            bytes: &b,
            name: "m.pfm",
        },
        &LoadOptions::default(),
    )
    .unwrap();
    assert_eq!(
        (env.name.as_str(), env.layout.kind()),
        ("m.pfm", LayoutKind::LatLong)
    );
    assert_eq!(env.format, Some(Format::Pfm));
    // A square image is a Debevec angular probe unless told otherwise.
    let b = pfm(&test_image(8, 8));
    let src = Source::Bytes {
        bytes: &b,
        name: "sq.pfm",
    };
    assert_eq!(
        load_env(src, &LoadOptions::default())
            .unwrap()
            .layout
            .kind(),
        LayoutKind::Angular
    );
    let ball = LoadOptions {
        layout: Some(LayoutKind::MirrorBall),
        ..Default::default()
    };
    assert_eq!(
        load_env(src, &ball).unwrap().layout.kind(),
        LayoutKind::MirrorBall
    );
}

#[test]
fn embedded_default_is_named_embedded() {
    let env = load_env(Source::Embedded, &LoadOptions::default()).unwrap();
    assert!(env.name.starts_with("embedded:"), "{}", env.name);
    assert_eq!(env.layout.kind(), LayoutKind::LatLong);
}

#[test]
fn unknown_layout_has_a_layout_hint_and_no_flag() {
    let b = pfm(&test_image(7, 5));
    let e = load_env(
        Source::Bytes {
            bytes: &b,
            name: "odd.pfm",
        },
        &LoadOptions::default(),
    )
    .unwrap_err();
    assert!(
        matches!(
            e,
            LoadError::UnknownLayout {
                width: 7,
                height: 5,
                ..
            }
        ),
        "{e}"
    );
    assert_eq!(e.hint(), Some(Hint::Layout));
    let msg = e.to_string();
    assert!(
        msg.starts_with("odd.pfm: image is 7x5, which fits no layout"),
        "{msg}"
    );
    no_flag(&msg);
    assert_eq!(
        e.with_hint(|_| Some("pass --layout")),
        format!("{msg}; pass --layout")
    );
}

#[test]
fn nan_pixels_are_refused_or_sanitized() {
    let mut img = test_image(8, 4);
    img.set(3, 1, [f32::NAN, 1.0, 1.0]);
    img.set(5, 2, [-1.0, 1.0, 1.0]);
    let b = pfm(&img);
    let src = Source::Bytes {
        bytes: &b,
        name: "n.pfm",
    };
    let e = load_env(src, &LoadOptions::default()).unwrap_err();
    assert_eq!(e.hint(), Some(Hint::SanitizeNonFinite));
    assert_eq!(
        e.to_string(),
        "n.pfm: 1 pixel(s) are NaN or infinite, the first at x=3 y=1"
    );
    let opts = LoadOptions {
        pixels: PixelPolicy::Sanitize,
        ..Default::default()
    };
    let env = load_env(src, &opts).unwrap();
    assert!(env.image.data.iter().all(|v| v.is_finite() && *v >= 0.0));
    assert_eq!(env.warnings.len(), 2, "{:?}", env.warnings);
    // Negative pixels alone: kept, with a warning carrying a hint.
    let mut neg = test_image(8, 4);
    neg.set(5, 2, [-1.0, 1.0, 1.0]);
    let b = pfm(&neg);
    let env = load_env(
        Source::Bytes {
            bytes: &b,
            name: "g.pfm",
        },
        &LoadOptions::default(),
    )
    .unwrap();
    match env.warnings.as_slice() {
        [w @ Warning::NegativePixels {
            count: 1,
            first: (5, 2),
            ..
        }] => {
            assert_eq!(w.hint(), Some(Hint::SanitizeNegative));
            no_flag(&w.to_string());
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn exposure_that_overflows_pixels_is_an_error_naming_the_cause() {
    // --exposure 1e38 gave NaN/Inf coefficients with exit 0; the test image
    // peaks near 1500, so 1e38 overflows f32 (max 3.4e38).
    let b = pfm(&test_image(8, 4));
    let src = Source::Bytes {
        bytes: &b,
        name: "e.pfm",
    };
    let opts = LoadOptions {
        exposure: 1e38,
        ..Default::default()
    };
    let e = load_env(src, &opts).unwrap_err();
    assert!(matches!(e, LoadError::ExposureOverflow { .. }), "{e}");
    assert!(
        e.to_string()
            .contains("exposure 100000000000000000000000000000000000000"),
        "{e}"
    );
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let opts = LoadOptions {
            exposure: bad,
            ..Default::default()
        };
        assert!(
            matches!(load_env(src, &opts), Err(LoadError::BadExposure { .. })),
            "{bad}"
        );
    }
    // A valid exposure scales after the policy.
    let opts = LoadOptions {
        exposure: 2.0,
        ..Default::default()
    };
    let env = load_env(src, &opts).unwrap();
    assert_eq!(
        env.image.pixel(1, 1)[0],
        2.0 * test_image(8, 4).pixel(1, 1)[0]
    );
}

fn write_faces(dir: &Scratch, sizes: [usize; 6]) -> Vec<std::path::PathBuf> {
    sh9_io::FACE_NAMES
        .iter()
        .zip(sizes)
        .map(|(n, s)| {
            let p = dir.path(&format!("{n}.pfm"));
            std::fs::write(&p, pfm(&test_image(s, s))).unwrap();
            p
        })
        .collect()
}

#[test]
fn faces_folder_and_face_list_are_one_cube_map() {
    let dir = Scratch::new("env-faces");
    let faces = write_faces(&dir, [4; 6]);
    let a = load_env(Source::Path(&dir.0), &LoadOptions::default()).unwrap();
    let b = load_env(Source::Faces(&faces), &LoadOptions::default()).unwrap();
    assert_eq!(
        (a.layout.kind(), a.image.width, a.image.height),
        (LayoutKind::Faces, 4, 24)
    );
    assert_eq!(a.image.data, b.image.data);
    assert!(b.name.starts_with("faces:"), "{}", b.name);
    let latlong = LoadOptions {
        layout: Some(LayoutKind::LatLong),
        ..Default::default()
    };
    let e = load_env(Source::Path(&dir.0), &latlong).unwrap_err();
    assert!(matches!(e, LoadError::FacesLayout { .. }), "{e}");
}

#[test]
fn faces_share_the_pixel_limit() {
    // Six 4x4 faces are 96 pixels: a limit of 95 refuses them (each face may
    // have a sixth), 96 lets them through.
    let dir = Scratch::new("env-faces-limit");
    write_faces(&dir, [4; 6]);
    let limited = |n| LoadOptions {
        limits: sh9_io::Limits { max_pixels: n },
        ..Default::default()
    };
    let e = load_env(Source::Path(&dir.0), &limited(95)).unwrap_err();
    assert_eq!(e.hint(), Some(Hint::MaxPixels), "{e}");
    assert!(load_env(Source::Path(&dir.0), &limited(96)).is_ok());
}

#[test]
fn layout_tables_are_built_once_per_size() {
    // Two loads of one size share the cached layout: equal solid angles,
    // bit for bit, for every texel of a row.
    let b = pfm(&test_image(8, 8));
    let src = Source::Bytes {
        bytes: &b,
        name: "a.pfm",
    };
    let x = load_env(src, &LoadOptions::default()).unwrap();
    let y = load_env(src, &LoadOptions::default()).unwrap();
    for t in 0..8 {
        assert_eq!(
            x.layout.texel_solid_angle(t, 3),
            y.layout.texel_solid_angle(t, 3)
        );
    }
}
