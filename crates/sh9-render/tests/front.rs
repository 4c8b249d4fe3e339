//! The default view (issue 16 item 7): a mesh is seen from its front (its
//! +Z, glTF's convention; OBJ files are taken in the same axes), with the
//! centre of the map behind it, the map's right to the right, and the
//! lighting on the side facing the camera coming from behind the camera.
//! Expected values are written out from the README's conventions, not from
//! the renderer's code: the centre column of a latlong is +z, u grows to
//! the right, and the scene's -Z is the probe's +z.

mod common;

use common::*;
use sh9_render::*;
use std::f64::consts::PI;
use std::path::Path;

/// A latlong whose columns can be told apart: red = u of the column centre
/// (0 at the left edge, 1 at the right), green 0.25, blue 0.75 in the top
/// half and 0.25 in the bottom half.
fn column_map(w: usize, h: usize) -> EnvMap {
    let mut data = Vec::with_capacity(w * h * 3);
    for y in 0..h {
        for x in 0..w {
            let u = (x as f32 + 0.5) / w as f32;
            data.extend_from_slice(&[u, 0.25, if y < h / 2 { 0.75 } else { 0.25 }]);
        }
    }
    let layout = sh9::EnvLayout::new(sh9::LayoutKind::LatLong, w, h).unwrap();
    EnvMap::new(data, w, h, layout).unwrap()
}

/// Linear RGBA of pixel `(x, y)` of a float render.
fn px(img: &RenderedImage, x: u32, y: u32) -> [f32; 4] {
    let ImageData::RgbaF32(d) = &img.data else {
        panic!("expected a float image")
    };
    let i = 4 * (y * img.width + x) as usize;
    [d[i], d[i + 1], d[i + 2], d[i + 3]]
}

fn write(dir: &Path, name: &str, text: &str) -> std::path::PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// Two small triangles at x = -1 and x = +1: the scene is framed around
/// the origin and the image centre sees the background between them.
const TWO_TRIANGLES: &str = "v -1.05 -0.05 0\nv -0.95 -0.05 0\nv -1 0.05 0\n\
                             v 0.95 -0.05 0\nv 1.05 -0.05 0\nv 1 0.05 0\n\
                             f 1 2 3\nf 4 5 6\n";

#[test]
fn background_behind_the_object_is_the_centre_column_of_the_map() {
    let Some(r) = renderer() else { return };
    let dir = out_dir("front");
    let scene = load_scene(&write(&dir, "two.obj", TWO_TRIANGLES), None).unwrap();
    let gpu = r.upload(&scene).unwrap();
    let (w, h) = (64usize, 32usize);
    let env = std::sync::Arc::new(column_map(w, h));
    let mut s = RenderSettings::new(65, 65, Lighting::from_coeffs(&grace()));
    s.output = OutputKind::LinearFloat;
    s.background = Background::Environment(env);
    let img = r.render(&gpu, &s).unwrap();
    img.save(&out_dir("front").join("background.exr")).unwrap();
    // The centre pixel's ray is the view direction: the map's centre (u =
    // 1/2, halfway between the centres of columns 31 and 32; rgba16float
    // holds 0.5 exactly). Its row is the middle: blue halfway too.
    let c = px(&img, 32, 32);
    assert!(c[3] == 1.0 && (c[0] - 0.5).abs() < 1e-3, "centre {c:?}");
    assert!((c[2] - 0.5).abs() < 2e-3, "centre row {c:?}");
    // Not mirrored: the map's right (u > 1/2) on the image's right, and the
    // top of the map at the top.
    let (left, right) = (px(&img, 24, 32), px(&img, 40, 32));
    assert!(right[0] > 0.5 && left[0] < 0.5, "{left:?} {right:?}");
    assert!(px(&img, 32, 24)[2] > 0.7 && px(&img, 32, 40)[2] < 0.3);
    // Turned round (yaw 180), the camera faces the seam: u near 0 on the
    // centre's right, near 1 on its left (8 pixels out is 5 degrees, more
    // than the half texel over which the bilinear lookup wraps).
    s.camera.yaw_deg = 180.0;
    let back = r.render(&gpu, &s).unwrap();
    let (l, rr) = (px(&back, 24, 32)[0], px(&back, 40, 32)[0]);
    assert!(l > 0.9 && rr < 0.1, "seam: left {l} right {rr}");
}

/// A unit cube whose +Z face has material `front` (red) and the others
/// `side` (green).
const CUBE_OBJ: &str = "mtllib cube.mtl\n\
    v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\n\
    v -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n\
    usemtl front\nf 5 6 7\nf 5 7 8\n\
    usemtl side\nf 2 1 4\nf 2 4 3\nf 1 5 8\nf 1 8 4\nf 6 2 3\nf 6 3 7\n\
    f 8 7 3\nf 8 3 4\nf 1 2 6\nf 1 6 5\n";
const CUBE_MTL: &str = "newmtl front\nKd 1 0 0\nnewmtl side\nKd 0 1 0\n";

#[test]
fn a_front_marked_obj_shows_its_front_by_default() {
    let Some(r) = renderer() else { return };
    // A folder of its own: the tests run in parallel and two of them write
    // a cube.obj and cube.mtl (one read a half-written .mtl, grey 0.8).
    let dir = out_dir("front-default-view");
    write(&dir, "cube.mtl", CUBE_MTL);
    let scene = load_scene(&write(&dir, "cube.obj", CUBE_OBJ), None).unwrap();
    let gpu = r.upload(&scene).unwrap();
    // Uniform light E = pi: a face shows its albedo.
    let mut c = sh9::ShCoeffs::zero();
    c.c[0] = [2.0 * PI.sqrt(); 3];
    let mut s = RenderSettings::new(48, 48, Lighting::from_coeffs(&c));
    s.output = OutputKind::LinearFloat;
    let front = px(&r.render(&gpu, &s).unwrap(), 24, 24);
    assert!(front[0] > 0.99 && front[1] < 0.01, "default view {front:?}");
    s.camera.yaw_deg = 180.0;
    let back = px(&r.render(&gpu, &s).unwrap(), 24, 24);
    assert!(back[1] > 0.99 && back[0] < 0.01, "from behind {back:?}");
}

#[test]
fn a_mesh_turned_half_round_shows_its_back_with_the_map_centre_behind() {
    // `sh9 render --turn 180` (Scene::turn_about_y): for assets that face
    // -Z (the shared spot). The mesh turns, the camera and the background
    // do not: the cube shows a side face (green) where it showed red, and
    // the image centre still sees the map's centre column (u = 1/2).
    let Some(r) = renderer() else { return };
    let dir = out_dir("front-other-meshes");
    write(&dir, "cube.mtl", CUBE_MTL);
    let mut scene = load_scene(&write(&dir, "cube.obj", CUBE_OBJ), None).unwrap();
    scene.turn_about_y(180.0);
    let gpu = r.upload(&scene).unwrap();
    let mut c = sh9::ShCoeffs::zero();
    c.c[0] = [2.0 * PI.sqrt(); 3];
    let mut s = RenderSettings::new(48, 48, Lighting::from_coeffs(&c));
    s.output = OutputKind::LinearFloat;
    let seen = px(&r.render(&gpu, &s).unwrap(), 24, 24);
    assert!(seen[1] > 0.99 && seen[0] < 0.01, "turned cube {seen:?}");

    let mut two = load_scene(&write(&dir, "two.obj", TWO_TRIANGLES), None).unwrap();
    two.turn_about_y(180.0);
    let gpu = r.upload(&two).unwrap();
    let mut s = RenderSettings::new(65, 65, Lighting::from_coeffs(&grace()));
    s.output = OutputKind::LinearFloat;
    s.background = Background::Environment(std::sync::Arc::new(column_map(64, 32)));
    let centre = px(&r.render(&gpu, &s).unwrap(), 32, 32);
    // As in the background test: rgba16float holds 0.5 exactly.
    assert!((centre[0] - 0.5).abs() < 1e-3, "centre {centre:?}");
}

#[test]
fn the_side_facing_the_camera_is_lit_from_behind_the_camera() {
    // L00 + L10 < 0: more light from the probe's -z, the direction behind
    // the default camera (the latlong's seam). The normal at the centre of
    // the sphere faces the camera, the probe's -z: E = pi Y00 L00 + (2 pi /
    // 3) Y10 L10 (-1) (RH2001 eq. 7-9 with Y00 = 0.282095, Y10 = 0.488603 z).
    let Some(r) = renderer() else { return };
    let gpu = r.upload(&Shape::Sphere.scene()).unwrap();
    let mut c = sh9::ShCoeffs::zero();
    c.c[0] = [1.0; 3];
    c.c[2] = [-0.5; 3];
    let e =
        |z: f64| PI * 0.282_094_791_773_878_1 + 2.0 * PI / 3.0 * 0.488_602_511_902_919_9 * -0.5 * z;
    let mut s = RenderSettings::new(64, 64, Lighting::from_coeffs(&c));
    s.output = OutputKind::LinearFloat;
    for (yaw, z) in [(0.0, -1.0), (180.0, 1.0)] {
        s.camera.yaw_deg = yaw;
        let got = px(&r.render(&gpu, &s).unwrap(), 32, 32)[0];
        // Albedo 0.8 (the built-in sphere). 1%: the faceted sphere's
        // interpolated normal at the pixel centre and rgba16float (1e-3).
        let want = (0.8 * e(z) / PI) as f32;
        assert!(
            (got / want - 1.0).abs() < 1e-2,
            "yaw {yaw}: {got} vs {want}"
        );
    }
}
