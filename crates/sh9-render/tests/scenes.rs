//! Scene inputs: OBJ and glTF with textures render their textures; bad
//! input gives errors or documented fallbacks, never a panic.

mod common;

use common::*;
use sh9_render::*;
use std::path::Path;

/// Uniform white light: `E = pi` everywhere, so a surface shows exactly its
/// albedo (`albedo * E / pi`).
fn white_light() -> Lighting {
    let mut c = sh9::ShCoeffs::zero();
    c.c[0] = [std::f64::consts::PI.sqrt() * 2.0; 3];
    Lighting::from_coeffs(&c)
}

fn render_file(
    r: &Renderer,
    path: &Path,
    texture: Option<&Path>,
    size: (u32, u32),
    name: &str,
) -> RenderedImage {
    let scene = load_scene(path, texture).unwrap();
    let gpu = r.upload(&scene).unwrap();
    let mut s = RenderSettings::new(size.0, size.1, white_light());
    s.background = Background::Color([0, 0, 0]);
    let img = r.render(&gpu, &s).unwrap();
    img.save(&out_dir("scenes").join(format!("{name}.png")))
        .unwrap();
    img
}

/// Mean RGB of the pixels of a rectangle given in fractions of the image.
fn mean(img: &RenderedImage, x0: f32, y0: f32, x1: f32, y1: f32) -> [f32; 3] {
    let (w, h) = (img.width as f32, img.height as f32);
    let mut acc = [0.0f32; 3];
    let mut n = 0.0;
    for y in (y0 * h) as u32..(y1 * h) as u32 {
        for x in (x0 * w) as u32..(x1 * w) as u32 {
            let p = img.rgba8(x, y).unwrap();
            for c in 0..3 {
                acc[c] += f32::from(p[c]);
            }
            n += 1.0;
        }
    }
    acc.map(|v| v / n)
}

/// Count of pixels in a rectangle darker than `t` in every channel.
fn dark_pixels(img: &RenderedImage, x0: f32, y0: f32, x1: f32, y1: f32, t: u8) -> usize {
    let (w, h) = (img.width as f32, img.height as f32);
    let mut n = 0;
    for y in (y0 * h) as u32..(y1 * h) as u32 {
        for x in (x0 * w) as u32..(x1 * w) as u32 {
            let p = img.rgba8(x, y).unwrap();
            if p[0] < t && p[1] < t && p[2] < t {
                n += 1;
            }
        }
    }
    n
}

#[test]
fn gltf_texture_coordinate_test_shows_its_quadrants() {
    let Some(r) = renderer() else { return };
    let img = render_file(
        &r,
        &mesh_path("gltf/TextureCoordinateTest.glb"),
        None,
        (256, 256),
        "texture_coordinate_test",
    );
    // The factors colour the quadrants; the (mostly white) texture keeps
    // them and adds black corner checkers and labels. Orientation: the
    // yellow square is top left, blue bottom left, green bottom right.
    let tl = mean(&img, 0.2, 0.2, 0.45, 0.45);
    let bl = mean(&img, 0.2, 0.55, 0.45, 0.8);
    let br = mean(&img, 0.55, 0.55, 0.8, 0.8);
    eprintln!("top left {tl:?}, bottom left {bl:?}, bottom right {br:?}");
    assert!(
        tl[0] > 100.0 && tl[1] > 100.0 && tl[2] < 0.5 * tl[0],
        "top left not yellow: {tl:?}"
    );
    assert!(
        bl[2] > 100.0 && bl[2] > 1.5 * bl[0],
        "bottom left not blue: {bl:?}"
    );
    assert!(
        br[1] > 100.0 && br[1] > 1.5 * br[0] && br[1] > 1.5 * br[2],
        "bottom right not green: {br:?}"
    );
    // The texture's black checkers and labels inside the coloured square
    // (a missing texture would leave it flat yellow).
    let ink = dark_pixels(&img, 0.21, 0.21, 0.43, 0.43, 60);
    assert!(ink > 10, "only {ink} dark texels in the top-left square");
}

#[test]
fn gltf_box_textured_shows_its_texture() {
    let Some(r) = renderer() else { return };
    let path = mesh_path("gltf/BoxTextured.glb");
    let scene = load_scene(&path, None).unwrap();
    assert!(scene.warnings.is_empty(), "{:?}", scene.warnings);
    assert_eq!(scene.textures.len(), 1);
    let gpu = r.upload(&scene).unwrap();
    let mut s = RenderSettings::new(200, 200, white_light());
    s.background = Background::Color([0, 0, 0]);
    s.camera.yaw_deg = 30.0;
    s.camera.pitch_deg = 25.0;
    let img = r.render(&gpu, &s).unwrap();
    img.save(&out_dir("scenes").join("box_textured.png"))
        .unwrap();
    // Without its texture the box would be one flat colour per face; with
    // it, the face shows the texture's many colours.
    let mut colours = std::collections::HashSet::new();
    for y in 60..140 {
        for x in 60..140 {
            let p = img.rgba8(x, y).unwrap();
            colours.insert([p[0] / 16, p[1] / 16, p[2] / 16]);
        }
    }
    assert!(
        colours.len() > 20,
        "only {} colours: texture missing?",
        colours.len()
    );
}

#[test]
fn obj_with_texture_flag_renders_the_texture() {
    let Some(r) = renderer() else { return };
    let obj = mesh_path("spot/spot_triangulated.obj");
    let tex = mesh_path("spot/spot_texture.png");
    let plain = render_file(&r, &obj, None, (200, 200), "spot_plain");
    let textured = render_file(&r, &obj, Some(&tex), (200, 200), "spot_textured");
    let mut differ = 0;
    for y in 0..200 {
        for x in 0..200 {
            if plain.rgba8(x, y) != textured.rgba8(x, y) {
                differ += 1;
            }
        }
    }
    assert!(
        differ > 2000,
        "texture made no difference ({differ} pixels)"
    );
}

/// Writes a quad facing +z with an MTL whose `map_Kd` is a 2x2 PNG: red top
/// left, green top right, blue bottom left, white bottom right.
fn quad_obj(dir: &Path, map: &str) -> std::path::PathBuf {
    let png = [
        255u8, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255,
    ];
    sh9_io::save_rgba8_png(&dir.join("quad.png"), 2, 2, &png).unwrap();
    std::fs::write(
        dir.join("quad.mtl"),
        format!("newmtl m\nKd 1 1 1\nmap_Kd {map}\n"),
    )
    .unwrap();
    let obj = dir.join("quad.obj");
    std::fs::write(
        &obj,
        "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3 4/4\n",
    )
    .unwrap();
    obj
}

#[test]
fn obj_mtl_texture_orientation() {
    let Some(r) = renderer() else { return };
    let dir = out_dir("quad");
    let obj = quad_obj(&dir, "quad.png");
    let scene = load_scene(&obj, None).unwrap();
    assert!(scene.warnings.is_empty(), "{:?}", scene.warnings);
    let gpu = r.upload(&scene).unwrap();
    let mut s = RenderSettings::new(100, 100, white_light());
    // At distance 4 with the 40 degree field of view, x = +-0.5 (the texel
    // centres, u = 0.25 and 0.75) falls on pixels 33 and 67 of 100.
    s.camera.distance = Some(4.0);
    let img = r.render(&gpu, &s).unwrap();
    img.save(&out_dir("quad").join("quad_render.png")).unwrap();
    let px = |x, y| img.rgba8(x, y).unwrap();
    let (tl, tr, bl, br) = (px(33, 33), px(67, 33), px(33, 67), px(67, 67));
    assert!(tl[0] > 200 && tl[1] < 120 && tl[2] < 120, "top left {tl:?}");
    assert!(tr[1] > 200 && tr[0] < 120, "top right {tr:?}");
    assert!(bl[2] > 200 && bl[0] < 120, "bottom left {bl:?}");
    assert!(
        br[0] > 200 && br[1] > 200 && br[2] > 200,
        "bottom right {br:?}"
    );
}

#[test]
fn missing_texture_falls_back_to_base_colour_with_a_warning() {
    let dir = out_dir("missing_texture");
    let obj = quad_obj(&dir, "does_not_exist.png");
    let scene = load_scene(&obj, None).unwrap();
    assert_eq!(scene.warnings.len(), 1, "{:?}", scene.warnings);
    assert!(
        scene.warnings[0].contains("does_not_exist.png"),
        "{}",
        scene.warnings[0]
    );
    assert!(scene.materials.iter().all(|m| m.texture.is_none()));
    // Kd 1 1 1 is kept.
    assert_eq!(scene.materials[0].base_color, [1.0, 1.0, 1.0, 1.0]);
    if let Some(r) = renderer() {
        let gpu = r.upload(&scene).unwrap();
        let img = r
            .render(&gpu, &RenderSettings::new(64, 64, white_light()))
            .unwrap();
        assert_eq!(img.rgba8(32, 32).unwrap(), [255, 255, 255, 255]);
    }
    // A --texture that does not exist is an error, not a fallback: the user
    // asked for it by name.
    let e = load_scene(&obj, Some(&dir.join("nope.png"))).unwrap_err();
    assert!(matches!(e, MeshError::Texture { .. }), "{e}");
}

#[test]
fn malformed_obj_is_an_error() {
    let dir = out_dir("malformed_obj");
    let p = dir.join("bad.obj");
    std::fs::write(&p, "v 1 2 banana\nv 0 0 0\nv 1 0 0\nf 1 2 3\n").unwrap();
    let e = load_scene(&p, None).unwrap_err();
    assert!(matches!(e, MeshError::Scene { .. }), "{e:?}");
    assert!(e.to_string().contains("bad.obj"), "{e}");
    // Face indices beyond the vertices.
    std::fs::write(&p, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n").unwrap();
    assert!(load_scene(&p, None).is_err());
    assert!(load_scene(&dir.join("missing.obj"), None).is_err());
}

#[test]
fn malformed_gltf_is_an_error() {
    let dir = out_dir("malformed_gltf");
    let p = dir.join("bad.gltf");
    std::fs::write(&p, "{ \"asset\": { \"version\": \"2.0\" }, \"meshes\": [ { \"primitives\": [ { \"attributes\": { \"POSITION\": 7 } } ] } ] }").unwrap();
    let e = load_scene(&p, None).unwrap_err();
    assert!(matches!(e, MeshError::Scene { .. }), "{e:?}");
    std::fs::write(&p, "{ not json").unwrap();
    assert!(matches!(load_scene(&p, None), Err(MeshError::Scene { .. })));
    // A truncated GLB.
    let glb = std::fs::read(mesh_path("gltf/BoxTextured.glb")).unwrap();
    let t = dir.join("truncated.glb");
    std::fs::write(&t, &glb[..glb.len() / 2]).unwrap();
    assert!(matches!(load_scene(&t, None), Err(MeshError::Scene { .. })));
    // An unknown extension.
    assert!(load_scene(&dir.join("x.stl"), None).is_err());
}

#[test]
fn empty_mesh_is_an_error() {
    let dir = out_dir("empty_mesh");
    let p = dir.join("empty.obj");
    std::fs::write(&p, "# vertices but no faces\nv 0 0 0\nv 1 0 0\nv 0 1 0\n").unwrap();
    let e = load_scene(&p, None).unwrap_err();
    assert!(matches!(e, MeshError::EmptyScene(_)), "{e:?}");
    let g = dir.join("empty.gltf");
    std::fs::write(
        &g,
        "{ \"asset\": { \"version\": \"2.0\" }, \"scenes\": [ { \"nodes\": [] } ], \"scene\": 0 }",
    )
    .unwrap();
    assert!(matches!(
        load_scene(&g, None),
        Err(MeshError::EmptyScene(_))
    ));
}

#[test]
fn no_adapter_is_an_error_with_install_hint() {
    let opts = GpuOptions {
        adapter: AdapterChoice::Auto,
        backends: Some(wgpu::Backends::empty()),
    };
    let e = Gpu::new(&opts).unwrap_err();
    assert!(matches!(e, RenderError::NoAdapter), "{e}");
    assert!(
        e.to_string()
            .contains("apt-get install -y mesa-vulkan-drivers"),
        "{e}"
    );
    // A named adapter that is not there lists the ones that are.
    let opts = GpuOptions {
        adapter: AdapterChoice::Name("no-such-gpu-anywhere".into()),
        backends: None,
    };
    match Gpu::new(&opts) {
        Err(RenderError::AdapterNotFound { .. }) | Err(RenderError::NoAdapter) => {}
        other => panic!("unexpected {other:?}"),
    }
}

#[test]
fn gltf_node_transforms_and_instances() {
    let scene = load_scene(&mesh_path("gltf/CesiumMilkTruck.glb"), None).unwrap();
    // Two wheel nodes share one mesh: more draws than meshes.
    assert!(
        scene.draws.len() > scene.meshes.len(),
        "{} draws, {} meshes",
        scene.draws.len(),
        scene.meshes.len()
    );
    assert_eq!(scene.triangle_count(), 3624);
    assert!(
        scene
            .materials
            .iter()
            .filter(|m| m.texture.is_some())
            .count()
            >= 2
    );
    let b = scene.bounds().unwrap();
    assert!(b.radius() > 1.0 && b.radius() < 20.0, "{b:?}");
    if let Some(r) = renderer() {
        let gpu = r.upload(&scene).unwrap();
        let mut s = RenderSettings::new(240, 160, white_light());
        s.camera.yaw_deg = 40.0;
        s.camera.pitch_deg = 15.0;
        s.background = Background::Color([40, 40, 40]);
        let img = r.render(&gpu, &s).unwrap();
        img.save(&out_dir("scenes").join("milk_truck.png")).unwrap();
    }
}

#[test]
fn every_shared_mesh_loads_and_renders() {
    let r = renderer();
    for (rel, tris) in [
        ("gltf/Suzanne/Suzanne.gltf", 3936),
        ("bunny/stanford-bunny.obj", 69451),
        ("teapot/teapot.obj", 6320),
        ("spot/spot_triangulated.obj", 5856),
    ] {
        let scene = load_scene(&mesh_path(rel), None).unwrap();
        assert_eq!(scene.triangle_count(), tris, "{rel}");
        if let Some(r) = &r {
            let gpu = r.upload(&scene).unwrap();
            let mut s = RenderSettings::new(160, 160, Lighting::from_coeffs(&grace()));
            s.exposure = 2.0;
            s.background = Background::Color([60, 60, 70]);
            let img = r.render(&gpu, &s).unwrap();
            let name = Path::new(rel)
                .file_stem()
                .unwrap()
                .to_string_lossy()
                .to_string();
            img.save(&out_dir("scenes").join(format!("{name}.png")))
                .unwrap();
            // Something is drawn in the middle.
            assert_ne!(img.rgba8(80, 80).unwrap(), [60, 60, 70, 255], "{rel}");
        }
    }
}
