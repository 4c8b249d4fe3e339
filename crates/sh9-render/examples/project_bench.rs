//! GPU projection vs the CPU core, in the same run, and the per-frame cost
//! of dynamic against static lighting. Median of repeated runs (static and
//! dynamic frames interleaved); the
//! adapter, its timer and the load average are printed with every figure.
//!
//! GPU time is measured two ways: the projection pass's own duration from
//! timestamp queries (`Features::TIMESTAMP_QUERY`, where the adapter has
//! it), and the wall time around a fenced submission (submit, then wait
//! for the queue to be idle), which every adapter has and which includes
//! the submission and the wait.
//!
//! `bash benchmarks/gpu/run.sh` (a release build of this example).

use sh9::layout::{EnvLayout, LayoutKind};
use sh9_render::dynamic::{DynamicLighting, EnvFrame};
use sh9_render::project::{EnvFormat, GpuEnvMap, GpuProjector, ProjectionPlan};
use sh9_render::*;
use std::time::Instant;

fn median(mut t: Vec<f64>) -> f64 {
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

fn median_ms(reps: usize, mut f: impl FnMut()) -> f64 {
    f();
    median(
        (0..reps)
            .map(|_| {
                let s = Instant::now();
                f();
                s.elapsed().as_secs_f64() * 1e3
            })
            .collect(),
    )
}

fn load() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "?".into())
}

/// Timestamps of the projection pass: a query set of two and its readback.
struct Timer {
    set: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    read: wgpu::Buffer,
    period_ns: f64,
}

impl Timer {
    fn new(gpu: &Gpu) -> Option<Timer> {
        if !gpu
            .device
            .features()
            .contains(wgpu::Features::TIMESTAMP_QUERY)
        {
            return None;
        }
        let d = &gpu.device;
        let buf = |usage| {
            d.create_buffer(&wgpu::BufferDescriptor {
                label: Some("timestamps"),
                size: 16,
                usage,
                mapped_at_creation: false,
            })
        };
        Some(Timer {
            set: d.create_query_set(&wgpu::QuerySetDescriptor {
                label: Some("projection timestamps"),
                ty: wgpu::QueryType::Timestamp,
                count: 2,
            }),
            resolve: buf(wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC),
            read: buf(wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ),
            period_ns: gpu.queue.get_timestamp_period() as f64,
        })
    }

    /// One timed projection: milliseconds between the pass's timestamps.
    fn time(&self, gpu: &Gpu, plan: &ProjectionPlan) -> f64 {
        let mut enc = gpu.device.create_command_encoder(&Default::default());
        plan.encode_timed(
            &mut enc,
            Some(wgpu::ComputePassTimestampWrites {
                query_set: &self.set,
                beginning_of_pass_write_index: Some(0),
                end_of_pass_write_index: Some(1),
            }),
        );
        enc.resolve_query_set(&self.set, 0..2, &self.resolve, 0);
        enc.copy_buffer_to_buffer(&self.resolve, 0, &self.read, 0, 16);
        gpu.queue.submit([enc.finish()]);
        let slice = self.read.slice(..);
        slice.map_async(wgpu::MapMode::Read, |_| {});
        gpu.device
            .poll(wgpu::PollType::wait_indefinitely())
            .unwrap();
        let bytes = slice.get_mapped_range().unwrap().to_vec();
        let t: [u64; 2] = bytemuck::cast_slice(&bytes).try_into().unwrap();
        self.read.unmap();
        t[1].saturating_sub(t[0]) as f64 * self.period_ns * 1e-6
    }
}

fn projection_table(
    gpu: &Gpu,
    projector: &GpuProjector,
    timer: Option<&Timer>,
) -> Result<f64, RenderError> {
    println!(
        "| map | CPU core (ms, {} threads) | GPU pass, timestamps (ms) | GPU fenced wall (ms) | GPU / CPU | load |",
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    println!("|---|---|---|---|---|---|");
    let cases = [
        ("latlong 1024x512", LayoutKind::LatLong, 1024, 512),
        ("latlong 2048x1024", LayoutKind::LatLong, 2048, 1024),
        ("latlong 4096x2048", LayoutKind::LatLong, 4096, 2048),
        ("cube 6x256^2", LayoutKind::Faces, 256, 6 * 256),
        ("cube 6x512^2", LayoutKind::Faces, 512, 6 * 512),
    ];
    let mut cube256 = f64::NAN;
    for (name, kind, w, h) in cases {
        let data: Vec<f32> = (0..3 * w * h).map(|i| (i % 97) as f32 * 0.01).collect();
        let img = sh9::ImageView::new(w, h, &data).unwrap();
        let layout = EnvLayout::new(kind, w, h).unwrap();
        let cpu = median_ms(7, || {
            std::hint::black_box(sh9::project(&img, &layout).unwrap());
        });
        let env = GpuEnvMap::upload(gpu, &img, &layout, EnvFormat::Rgba32Float)?;
        let plan = ProjectionPlan::new(gpu, projector, &env)?;
        let wall = median_ms(7, || plan.run(gpu).unwrap());
        let (stamp, best) = match timer {
            Some(t) => {
                t.time(gpu, &plan);
                let g = median((0..7).map(|_| t.time(gpu, &plan)).collect());
                (format!("{g:.3}"), g)
            }
            None => ("n/a (no TIMESTAMP_QUERY)".into(), wall),
        };
        println!(
            "| {name} | {cpu:.2} | {stamp} | {wall:.2} | {:.2} | {} |",
            best / cpu,
            load()
        );
        if w == 256 {
            cube256 = best;
        }
    }
    Ok(cube256)
}

/// Static vs dynamic lighting of one `w x h` frame of a sphere under a
/// 1024x512 sky: medians in ms.
fn frame_costs(
    r: &Renderer,
    projector: &GpuProjector,
    w: u32,
    h: u32,
) -> Result<(f64, f64), RenderError> {
    let (ew, eh) = (1024, 512);
    let data: Vec<f32> = (0..3 * ew * eh).map(|i| (i % 89) as f32 * 0.01).collect();
    let img = sh9::ImageView::new(ew, eh, &data).unwrap();
    let dynamic = DynamicLighting::new(&r.gpu, projector, &img)?;
    let scene = r.upload(&Shape::Sphere.scene())?;
    let c = sh9::project(&img, &EnvLayout::new(LayoutKind::LatLong, ew, eh).unwrap()).unwrap();
    let s = RenderSettings::new(w, h, Lighting::from_coeffs(&c));
    let mut target = r.target(&s)?;
    // Interleaved: a static frame, then a dynamic one, nine times, so that
    // a change of load hits both alike.
    let (mut st, mut dy) = (Vec::new(), Vec::new());
    let mut k = 0.0;
    for rep in 0..10 {
        let t = Instant::now();
        r.draw(&mut target, &scene, &s)?;
        r.finish()?;
        let t_st = t.elapsed().as_secs_f64() * 1e3;
        k += 0.1;
        let f = EnvFrame { yaw: k, sun: None };
        let t = Instant::now();
        r.draw_dynamic(&mut target, &scene, &s, &dynamic, &f)?;
        r.finish()?;
        let t_dy = t.elapsed().as_secs_f64() * 1e3;
        // The first pair warms the pipelines up and is not counted.
        if rep > 0 {
            st.push(t_st);
            dy.push(t_dy);
        }
    }
    let (st, dy) = (median(st), median(dy));
    Ok((st, dy))
}

fn main() -> Result<(), RenderError> {
    let gpu = Gpu::new(&GpuOptions::default())?;
    let projector = GpuProjector::new(&gpu)?;
    let timer = Timer::new(&gpu);
    println!("adapter: {}", gpu.info);
    println!(
        "GPU timer: {}",
        if timer.is_some() {
            "timestamp queries (the projection pass alone); fenced wall time beside it"
        } else {
            "no TIMESTAMP_QUERY on this adapter: wall time around a fenced submission"
        }
    );
    println!(
        "build: {}",
        if cfg!(debug_assertions) {
            "debug"
        } else {
            "release"
        }
    );
    println!();
    let info = gpu.info.to_string();
    let cube256 = projection_table(&gpu, &projector, timer.as_ref())?;
    let r = Renderer::new(gpu)?;
    println!();
    println!("| frame (sphere, 1024x512 sky) | static (ms) | dynamic: rotate + project + relight (ms) | dynamic - static (ms) | dynamic / static | load |");
    println!("|---|---|---|---|---|---|");
    let mut share_1080p = f64::NAN;
    for (w, h) in [(512, 512), (1920, 1080)] {
        let (st, dy) = frame_costs(&r, &projector, w, h)?;
        println!(
            "| {w}x{h} | {st:.2} | {dy:.2} | {:.2} | {:.2} | {} |",
            dy - st,
            dy / st,
            load()
        );
        share_1080p = (dy - st) / st;
    }
    // Issue 13's targets for a real GPU; on a software adapter (lavapipe,
    // llvmpipe, SwiftShader) they are printed but mean little.
    println!();
    let software = if r.gpu.info.device_type == "Cpu" {
        "; a software adapter, not the hardware the targets are for"
    } else {
        ""
    };
    let verdict = |ok: bool| if ok { "met" } else { "not met" };
    println!(
        "target, 6x256^2 cube projected in under 0.1 ms: {cube256:.3} ms, {} (adapter {info}{software})",
        verdict(cube256 < 0.1)
    );
    println!(
        "target, dynamic lighting under 5% of a 1080p frame: {:.1}%, {} (adapter {info}{software})",
        100.0 * share_1080p,
        verdict(share_1080p < 0.05)
    );
    Ok(())
}
