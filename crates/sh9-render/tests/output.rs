//! Output kinds, backgrounds and adapter selection.

mod common;

use common::*;
use sh9_render::*;

#[test]
fn exr_output_is_linear_radiance_times_exposure() {
    let Some(r) = renderer() else { return };
    let scene = r
        .upload(&shapes::sphere_scene(128, 64, [0.5, 0.25, 1.0]))
        .unwrap();
    let c = only("L00", 0.7);
    let mut s = RenderSettings::new(64, 64, Lighting::from_coeffs(&c));
    s.output = OutputKind::LinearFloat;
    s.exposure = 3.0;
    s.tonemap = ToneMap::AcesFit; // ignored for float output
    s.background = Background::Transparent;
    let img = r.render(&scene, &s).unwrap();
    let ImageData::RgbaF32(px) = &img.data else {
        panic!("float image expected")
    };
    // E = pi L00 Y00 everywhere; radiance = albedo E / pi; times exposure.
    let e = 0.7 * 0.282_094_791_773_878_1 * 3.0;
    let i = 4 * (32 * 64 + 32);
    for (ch, a) in [0.5, 0.25, 1.0].iter().enumerate() {
        let want = (a * e) as f32;
        // Half-float storage: 11 significant bits, relative error <= 2^-11.
        assert!(
            (px[i + ch] - want).abs() <= want * 1e-3,
            "ch {ch}: {} vs {want}",
            px[i + ch]
        );
    }
    assert_eq!(px[i + 3], 1.0);
    assert_eq!(&px[0..4], &[0.0, 0.0, 0.0, 0.0]);
    let path = out_dir("output").join("sphere.exr");
    img.save(&path).unwrap();
    let back = sh9_io::load(&path).unwrap().image;
    assert_eq!((back.width, back.height), (64, 64));
    assert!((back.pixel(32, 32)[2] - (e as f32)).abs() < 1e-3 * e as f32);
    // A float image cannot go into a PNG and vice versa.
    assert!(img.save(&out_dir("output").join("x.png")).is_err());
    assert!(output_kind_for(std::path::Path::new("a.jpg")).is_err());
}

#[test]
fn background_colour_is_written_unchanged_and_transparent_is_empty() {
    let Some(r) = renderer() else { return };
    let scene = r.upload(&Shape::Sphere.scene()).unwrap();
    let mut s = RenderSettings::new(48, 48, Lighting::from_coeffs(&grace()));
    s.exposure = 8.0;
    s.tonemap = ToneMap::Reinhard;
    s.background = Background::Color([0x12, 0x80, 0xfe]);
    let img = r.render(&scene, &s).unwrap();
    // Not exposed, not tone-mapped.
    assert_eq!(img.rgba8(0, 0).unwrap(), [0x12, 0x80, 0xfe, 255]);
    // Transparent: alpha 0 outside. Under uniform lighting (L00 only) the
    // sphere has one colour, and silhouette pixels of partial coverage keep
    // it (straight alpha, not premultiplied: not darker at the edge).
    s.background = Background::Transparent;
    s.lighting = Lighting::from_coeffs(&only("L00", 0.5));
    s.exposure = 4.0;
    s.tonemap = ToneMap::Linear;
    let img = r.render(&scene, &s).unwrap();
    assert_eq!(img.rgba8(0, 0).unwrap(), [0, 0, 0, 0]);
    let centre = img.rgba8(24, 24).unwrap();
    assert_eq!(centre[3], 255);
    let partial: Vec<[u8; 4]> = (0..48)
        .flat_map(|y| (0..48).map(move |x| (x, y)))
        .filter_map(|(x, y)| img.rgba8(x, y))
        .filter(|p| p[3] > 40 && p[3] < 215)
        .collect();
    assert!(!partial.is_empty());
    for p in partial {
        // 8-bit alpha and colour quantisation amplified by 1/alpha: a few
        // codes.
        assert!(
            (i32::from(p[0]) - i32::from(centre[0])).abs() <= 4,
            "{p:?} vs {centre:?}"
        );
    }
}

#[test]
fn adapters_are_listed_and_chosen_by_index_or_name() {
    if renderer().is_none() {
        return;
    }
    let list = list_adapters();
    assert!(!list.is_empty());
    for (i, a) in list.iter().enumerate() {
        assert_eq!(a.index, i);
        assert!(!a.name.is_empty());
    }
    let by_index = Gpu::new(&GpuOptions {
        adapter: AdapterChoice::Index(0),
        backends: None,
    })
    .unwrap();
    assert_eq!(by_index.info.index, 0);
    // A substring of the name, in another case.
    let needle: String = list[0]
        .name
        .chars()
        .take(4)
        .collect::<String>()
        .to_uppercase();
    let by_name = Gpu::new(&GpuOptions {
        adapter: AdapterChoice::Name(needle),
        backends: None,
    })
    .unwrap();
    assert_eq!(by_name.info.name, list[0].name);
    let e = Gpu::new(&GpuOptions {
        adapter: AdapterChoice::Index(list.len()),
        backends: None,
    })
    .unwrap_err();
    assert!(matches!(e, RenderError::AdapterNotFound { .. }), "{e}");
    assert!(e.to_string().contains(&list[0].name));
}

#[test]
fn bad_sizes_and_exposures_are_errors() {
    let Some(r) = renderer() else { return };
    let scene = r.upload(&Shape::Sphere.scene()).unwrap();
    let s = RenderSettings::new(0, 10, Lighting::from_coeffs(&grace()));
    assert!(matches!(r.render(&scene, &s), Err(RenderError::Invalid(_))));
    let mut s = RenderSettings::new(10, 10, Lighting::from_coeffs(&grace()));
    s.exposure = f32::NAN;
    assert!(matches!(r.render(&scene, &s), Err(RenderError::Invalid(_))));
    // An empty scene cannot be uploaded.
    let empty = Scene::single(Mesh::default(), Material::default());
    assert!(matches!(
        r.upload(&empty),
        Err(RenderError::Mesh(MeshError::EmptyScene(_)))
    ));
}

#[test]
fn the_wgsl_file_is_self_contained() {
    // The browser viewer loads the same file: no host templating markers,
    // every entry point it needs is there.
    let src = SHADER_SOURCE;
    for entry in [
        "fn vs_main",
        "fn fs_main",
        "fn fs_albedo",
        "fn vs_background",
        "fn fs_background",
        "fn cs_irradiance",
    ] {
        assert!(src.contains(entry), "{entry}");
    }
    assert!(!src.contains("{{") && !src.contains("#include"));
    let file =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/src/shaders/sh9.wgsl"))
            .unwrap();
    assert_eq!(file, src);
}

#[test]
fn background_cache_follows_rotation_and_map() {
    let Some(r) = renderer() else { return };
    let scene = r.upload(&Shape::Sphere.scene()).unwrap();
    let (w, h) = (64usize, 32usize);
    let map = |k: f32| {
        let layout = sh9::EnvLayout::new(sh9::LayoutKind::LatLong, w, h).unwrap();
        let data: Vec<f32> = (0..w * h)
            .flat_map(|i| [k * (i % w) as f32 / w as f32, 0.2, 0.3])
            .collect();
        std::sync::Arc::new(EnvMap::new(data, w, h, layout).unwrap())
    };
    let c = grace();
    let mut s = RenderSettings::new(40, 40, Lighting::from_coeffs(&c));
    s.background = Background::Environment(map(1.0));
    let mut t = r.target(&s).unwrap();
    let mut frame = |s: &RenderSettings| {
        r.draw(&mut t, &scene, s).unwrap();
        r.read(&t).unwrap().rgba8(0, 0).unwrap()
    };
    let a = frame(&s);
    assert_eq!(frame(&s), a, "same view, same background");
    s.lighting = Lighting::rotated(&c, &sh9::rotation::from_yaw_pitch_roll(90.0, 0.0, 0.0));
    let b = frame(&s);
    assert_ne!(b, a, "rotation must change the background");
    s.background = Background::Environment(map(0.0));
    assert_ne!(frame(&s), b, "another map must change the background");
}
