//! Dynamic lighting: environments made on the GPU each frame, projected
//! there. Rotation frames against `sh9::rotation` of the original
//! coefficients; sun frames against the CPU projection of the same map.

mod common;

use sh9::layout::{EnvLayout, LayoutKind};
use sh9_render::dynamic::{DynamicLighting, EnvFrame, Sun};
use sh9_render::project::GpuProjector;

fn grace() -> sh9_io::Image {
    sh9_io::load(&common::probe_path("latlong/grace_latlong_512x256.hdr"))
        .unwrap()
        .image
}

#[test]
fn rotated_frames_equal_the_rotation_of_the_original_coefficients() {
    let Some(gpu) = common::gpu() else { return };
    let img = grace();
    let view = sh9::ImageView::new(img.width, img.height, &img.data).unwrap();
    let layout = EnvLayout::new(LayoutKind::LatLong, img.width, img.height).unwrap();
    let original = sh9::project(&view, &layout).unwrap();
    let projector = GpuProjector::new(&gpu).unwrap();
    let dynamic = DynamicLighting::new(&gpu, &projector, &view).unwrap();
    // Whole-texel and fractional shifts, both directions, a full turn.
    for deg in [0.0, 1.0, 37.3, 90.0, 181.7, -45.0, 359.9] {
        let f = EnvFrame {
            yaw: f64::to_radians(deg),
            sun: None,
        };
        let got = dynamic.project_frame(&gpu, &f).unwrap();
        let want = sh9::rotation::rotate(&original, &f.rotation());
        let e = common::rel_l2(&got.coeffs, &want);
        eprintln!("yaw {deg}: relative L2 {e:.2e}");
        // Issue #13's bound. Expected: f32 sums (~1e-7) plus the Catmull-Rom
        // resampling's loss at azimuthal frequency m <= 2, (m dphi)^4 ~ 1e-8
        // at W = 512.
        assert!(e < 1e-4, "yaw {deg}: {e:e}");
    }
}

#[test]
fn sun_frames_equal_the_cpu_projection_of_the_same_sky() {
    let Some(gpu) = common::gpu() else { return };
    let (w, h) = (128usize, 64usize);
    let sky: Vec<f32> = (0..w * h)
        .flat_map(|i| [0.2, 0.3, 0.5 + (i % 7) as f32 * 0.01])
        .collect();
    let view = sh9::ImageView::new(w, h, &sky).unwrap();
    let layout = EnvLayout::new(LayoutKind::LatLong, w, h).unwrap();
    let projector = GpuProjector::new(&gpu).unwrap();
    let dynamic = DynamicLighting::new(&gpu, &projector, &view).unwrap();
    let sun = Sun {
        dir: [0.3, 0.8, -0.52],
        radius: 0.15,
        radiance: [500.0, 450.0, 400.0],
    };
    // The same sky with the disc added on the CPU, texel centres (f64).
    let n = (0.3f64 * 0.3 + 0.8 * 0.8 + 0.52 * 0.52).sqrt();
    let c = [0.3 / n, 0.8 / n, -0.52 / n];
    let mut with_sun = sky.clone();
    let mut closest = f64::MAX;
    for y in 0..h {
        for x in 0..w {
            use sh9::Layout;
            let d = layout.texel_direction(x, y).unwrap();
            let dot = d[0] * c[0] + d[1] * c[1] + d[2] * c[2];
            closest = closest.min((dot - sun.radius.cos()).abs());
            if dot >= sun.radius.cos() {
                for ch in 0..3 {
                    with_sun[3 * (y * w + x) + ch] += sun.radiance[ch];
                }
            }
        }
    }
    // No texel centre is so near the rim that f32 could put it on the other
    // side (the GPU tests the same rule in f32).
    assert!(closest > 1e-5, "a texel centre is {closest} from the rim");
    // Regression (issue 13, item 3: the sun lit the mesh but was missing
    // from the background): the background `sh9 render --animate sun`
    // draws is Sun::composite of the sky, exactly this disc.
    let mut drawn = sky.clone();
    sun.composite(&mut drawn, w, h);
    assert!(
        drawn == with_sun,
        "Sun::composite differs from the disc the GPU adds"
    );
    let want = sh9::project(&sh9::ImageView::new(w, h, &with_sun).unwrap(), &layout).unwrap();
    let got = dynamic
        .project_frame(
            &gpu,
            &EnvFrame {
                yaw: 0.0,
                sun: Some(sun),
            },
        )
        .unwrap();
    let e = common::rel_l2(&got.coeffs, &want);
    eprintln!("sun: relative L2 {e:.2e}");
    // The projector's 1e-5 bound (the composited map is exact in f32).
    assert!(e < 1e-5, "{e:e}");
}

#[test]
fn dynamic_render_matches_the_cpu_reference_of_the_rotated_coefficients() {
    use sh9_render::*;
    let Some(gpu) = common::gpu() else { return };
    let img = grace();
    let view = sh9::ImageView::new(img.width, img.height, &img.data).unwrap();
    let layout = EnvLayout::new(LayoutKind::LatLong, img.width, img.height).unwrap();
    let original = sh9::project(&view, &layout).unwrap();
    let projector = GpuProjector::new(&gpu).unwrap();
    let dynamic = DynamicLighting::new(&gpu, &projector, &view).unwrap();
    let r = Renderer::new(gpu).unwrap();
    let albedo = [0.8; 3];
    let scene = r.upload(&shapes::sphere_scene(512, 256, albedo)).unwrap();
    let f = EnvFrame {
        yaw: 1.1,
        sun: None,
    };
    // The settings' own lighting is zero: every bit of light comes from the
    // GPU-projected matrices copied in the frame's submission.
    let mut s = RenderSettings::new(160, 128, Lighting::from_coeffs(&sh9::ShCoeffs::zero()));
    s.tonemap = ToneMap::Reinhard;
    s.background = Background::Color([32, 64, 96]);
    let mut target = r.target(&s).unwrap();
    r.draw_dynamic(&mut target, &scene, &s, &dynamic, &f)
        .unwrap();
    let out = r.read(&target).unwrap();
    let rc = sh9::rotation::rotate(&original, &f.rotation());
    let reference = cpu_ref::render_sphere(
        &cpu_ref::SphereRef {
            center: [0.0; 3],
            radius: 1.0,
            albedo,
            coeffs: &rc,
            rotation: f.rotation(),
            background: &s.background,
            exposure: s.exposure,
            tonemap: s.tonemap,
        },
        &out.camera,
        s.width,
        s.height,
    );
    // The tolerance of tests/gpu_sphere.rs: interior pixels within 2 codes
    // (f32 shading and 8-bit rounding), mean under 0.35.
    let (mut worst, mut sum, mut n) = (0i32, 0i64, 0i64);
    for y in 0..s.height {
        for x in 0..s.width {
            if reference.interior(x, y) {
                let (g, c) = (out.rgba8(x, y).unwrap(), reference.pixel(x, y));
                for ch in 0..3 {
                    let d = (i32::from(g[ch]) - i32::from(c[ch])).abs();
                    worst = worst.max(d);
                    sum += i64::from(d);
                    n += 1;
                }
            }
        }
    }
    let mean = sum as f64 / n as f64;
    eprintln!("dynamic render: worst {worst}, mean {mean:.3} over {n}");
    assert!(
        n > 1000 && worst <= 2 && mean < 0.35,
        "worst {worst}, mean {mean}"
    );
}
