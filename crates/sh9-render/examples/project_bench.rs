//! GPU projection vs the CPU core, in the same run, and the per-frame cost
//! of dynamic against static lighting. Wall time around a fenced
//! submission (submit + wait), median of repeated runs; the adapter and
//! the load average are printed with every figure.
//!
//! `cargo run --release -p sh9-render --example project_bench`

use sh9::layout::{EnvLayout, LayoutKind};
use sh9_render::dynamic::{DynamicLighting, EnvFrame};
use sh9_render::project::{EnvFormat, GpuEnvMap, GpuProjector, ProjectionPlan};
use sh9_render::*;
use std::time::Instant;

fn median_ms(reps: usize, mut f: impl FnMut()) -> f64 {
    f();
    let mut t: Vec<f64> = (0..reps)
        .map(|_| {
            let s = Instant::now();
            f();
            s.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[reps / 2]
}

fn load() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "?".into())
}

fn main() -> Result<(), RenderError> {
    let gpu = Gpu::new(&GpuOptions::default())?;
    let projector = GpuProjector::new(&gpu)?;
    println!("adapter: {}", gpu.info);
    println!("| map | CPU core (ms) | GPU (ms) | GPU / CPU | load |");
    println!("|---|---|---|---|---|");
    let cases = [
        ("latlong 1024x512", LayoutKind::LatLong, 1024, 512),
        ("latlong 2048x1024", LayoutKind::LatLong, 2048, 1024),
        ("latlong 4096x2048", LayoutKind::LatLong, 4096, 2048),
        ("cube 6x256^2", LayoutKind::Faces, 256, 6 * 256),
        ("cube 6x512^2", LayoutKind::Faces, 512, 6 * 512),
    ];
    for (name, kind, w, h) in cases {
        let data: Vec<f32> = (0..3 * w * h).map(|i| (i % 97) as f32 * 0.01).collect();
        let img = sh9::ImageView::new(w, h, &data).unwrap();
        let layout = EnvLayout::new(kind, w, h).unwrap();
        let cpu = median_ms(7, || {
            std::hint::black_box(sh9::project(&img, &layout).unwrap());
        });
        let env = GpuEnvMap::upload(&gpu, &img, &layout, EnvFormat::Rgba32Float)?;
        let plan = ProjectionPlan::new(&gpu, &projector, &env)?;
        let g = median_ms(7, || plan.run(&gpu).unwrap());
        println!(
            "| {name} | {cpu:.2} | {g:.2} | {:.2} | {} |",
            g / cpu,
            load()
        );
    }
    // Dynamic vs static lighting, one 512x512 frame of a sphere, 1024x512 sky.
    let (w, h) = (1024, 512);
    let data: Vec<f32> = (0..3 * w * h).map(|i| (i % 89) as f32 * 0.01).collect();
    let img = sh9::ImageView::new(w, h, &data).unwrap();
    let dynamic = DynamicLighting::new(&gpu, &projector, &img)?;
    let r = Renderer::new(gpu)?;
    let scene = r.upload(&Shape::Sphere.scene())?;
    let c = sh9::project(&img, &EnvLayout::new(LayoutKind::LatLong, w, h).unwrap()).unwrap();
    let s = RenderSettings::new(512, 512, Lighting::from_coeffs(&c));
    let mut target = r.target(&s)?;
    let st = median_ms(9, || {
        r.draw(&mut target, &scene, &s).unwrap();
        r.finish().unwrap();
    });
    let mut k = 0.0;
    let dy = median_ms(9, || {
        k += 0.1;
        let f = EnvFrame { yaw: k, sun: None };
        r.draw_dynamic(&mut target, &scene, &s, &dynamic, &f)
            .unwrap();
        r.finish().unwrap();
    });
    println!();
    println!("| 512x512 sphere frame, 1024x512 sky | ms | load |");
    println!("|---|---|---|");
    println!("| static lighting | {st:.2} | {} |", load());
    println!(
        "| dynamic (rotate + project + relight) | {dy:.2} | {} |",
        load()
    );
    println!("| dynamic / static | {:.2} | |", dy / st);
    Ok(())
}
