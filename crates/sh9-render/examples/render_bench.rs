//! Frames per second of the sh9 renderer at 1920x1080 (4x MSAA) for a
//! generated ~1M-triangle mesh, with and without readback, and the cost of
//! the irradiance shader relative to an albedo-only shader of the same
//! texture pass, all on one adapter in one run.
//!
//! ```text
//! cargo run --release -p sh9-render --example render_bench -- [--adapter NAME|INDEX]
//!     [--size WxH] [--segments N] [--seconds S]
//! ```
//!
//! The background is a flat colour: the environment background's per-pixel
//! CPU lookup would be measured otherwise (it is cached per camera, so an
//! interactive viewer pays it only when the view changes).

use sh9_render::*;
use std::time::{Duration, Instant};

fn arg(name: &str) -> Option<String> {
    let args: Vec<String> = std::env::args().collect();
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1).cloned())
}

/// Runs `frame` until at least `min_frames` ran and `budget` elapsed; returns
/// frames per second.
fn measure(
    budget: Duration,
    min_frames: u32,
    mut frame: impl FnMut() -> Result<(), RenderError>,
) -> Result<f64, RenderError> {
    let t = Instant::now();
    let mut n = 0;
    while n < min_frames || t.elapsed() < budget {
        frame()?;
        n += 1;
    }
    Ok(f64::from(n) / t.elapsed().as_secs_f64())
}

fn main() -> Result<(), RenderError> {
    let (w, h) = arg("--size")
        .and_then(|s| {
            s.split_once('x')
                .map(|(a, b)| (a.parse().unwrap_or(1920), b.parse().unwrap_or(1080)))
        })
        .unwrap_or((1920, 1080));
    let segments: u32 = arg("--segments")
        .and_then(|s| s.parse().ok())
        .unwrap_or(1000);
    let seconds: f64 = arg("--seconds").and_then(|s| s.parse().ok()).unwrap_or(3.0);
    let budget = Duration::from_secs_f64(seconds);
    let gpu = Gpu::new(&GpuOptions {
        adapter: arg("--adapter")
            .map(|s| AdapterChoice::parse(&s))
            .unwrap_or_default(),
        backends: None,
    })?;
    let adapter = gpu.info.clone();
    let renderer = Renderer::new(gpu)?;
    // 2 * segments * (rings - 1) triangles: 1000 x 501 gives 1,000,000.
    let mesh = shapes::uv_sphere(1.0, segments, segments / 2 + 1);
    let scene = Scene::single(mesh, Material::default());
    let gpu_scene = renderer.upload(&scene)?;
    let grace = sh9::ShCoeffs::from_array(sh9_testkit::GRACE_TABLE);
    let mut sh = RenderSettings::new(w, h, Lighting::from_coeffs(&grace));
    sh.background = Background::Color([32, 32, 32]);
    let mut albedo = sh.clone();
    albedo.shading = Shading::AlbedoOnly;
    let mut target = renderer.target(&sh)?;
    println!("adapter:   {adapter}");
    println!(
        "scene:     {} triangles, {w}x{h}, {}x MSAA, sRGB8 target",
        gpu_scene.triangles, target.samples
    );
    // Warm up: pipelines, first-use allocations.
    for s in [&sh, &albedo] {
        renderer.draw(&mut target, &gpu_scene, s)?;
        renderer.read(&target)?;
    }
    renderer.finish()?;

    // Without readback: submit frames back to back, wait at the end (the
    // wait is inside the timed region).
    let no_readback = |s: &RenderSettings, target: &mut Target| -> Result<f64, RenderError> {
        let t = Instant::now();
        let mut n = 0u32;
        while n < 3 || t.elapsed() < budget {
            renderer.draw(target, &gpu_scene, s)?;
            n += 1;
            // Keep the queue from running far ahead of the clock.
            if n.is_multiple_of(4) {
                renderer.finish()?;
            }
        }
        renderer.finish()?;
        Ok(f64::from(n) / t.elapsed().as_secs_f64())
    };
    // Alternate the two shaders twice so drift (thermal, other load) hits
    // both alike.
    let mut fps_sh = Vec::new();
    let mut fps_albedo = Vec::new();
    for _ in 0..2 {
        fps_sh.push(no_readback(&sh, &mut target)?);
        fps_albedo.push(no_readback(&albedo, &mut target)?);
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let (a, b) = (mean(&fps_sh), mean(&fps_albedo));
    let with_readback = measure(budget, 3, || {
        renderer.draw(&mut target, &gpu_scene, &sh)?;
        renderer.read(&target).map(|_| ())
    })?;
    println!(
        "SH shader, no readback:     {a:8.2} fps ({:.2} ms/frame)",
        1000.0 / a
    );
    println!(
        "SH shader, with readback:   {with_readback:8.2} fps ({:.2} ms/frame)",
        1000.0 / with_readback
    );
    println!(
        "albedo only, no readback:   {b:8.2} fps ({:.2} ms/frame)",
        1000.0 / b
    );
    println!(
        "SH / albedo frame time:     {:8.3} (1.0 = the quadratic form costs nothing)",
        b / a
    );
    Ok(())
}
