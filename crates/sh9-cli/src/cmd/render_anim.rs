//! `sh9 render --frames N`: an animation whose environment changes on the
//! GPU every frame (turned about the vertical axis, or a sun disc moving
//! across it), projected and relit there in the same submission
//! (sh9-render's `dynamic` module); a numbered image per frame.

use crate::error::{CliError, Result};
use crate::input::EnvInput;
use clap::{Args, ValueEnum};
use sh9_render::dynamic::{DynamicLighting, EnvFrame, Sun};
use sh9_render::project::GpuProjector;
use sh9_render::{Background, EnvMap, GpuScene, Lighting, RenderSettings, Renderer};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// What changes from frame to frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Animate {
    /// The environment (lighting and background) turns about +y.
    Rotate,
    /// A sun disc moves about +y across the sky; it lights the mesh and is
    /// drawn in the background where it lights from.
    Sun,
}

#[derive(Args, Debug, Clone)]
pub struct AnimArgs {
    /// Render N frames, OUTPUT_0000.png ... (or .exr), the environment made,
    /// projected and relit on the GPU each frame (needs a latlong --env or
    /// the embedded default).
    #[arg(long, value_name = "N", conflicts_with_all = ["rotate_env", "coeffs", "only", "set"])]
    pub frames: Option<u32>,

    /// With --frames: rotate (the environment turns) or sun (a sun disc
    /// moves).
    #[arg(long, value_enum, default_value = "rotate", requires = "frames")]
    pub animate: Animate,

    /// With --frames: degrees turned over the sequence (frame i of N is at
    /// SWEEP * i / N, so 360 loops seamlessly).
    #[arg(
        long,
        default_value_t = 360.0,
        value_name = "DEG",
        requires = "frames",
        allow_hyphen_values = true
    )]
    pub sweep: f64,

    /// With --animate sun: the sun's direction at frame 0 (probe frame).
    #[arg(
        long,
        default_value = "1,0.5,0",
        value_name = "X,Y,Z",
        allow_hyphen_values = true
    )]
    pub sun_dir: String,

    /// With --animate sun: the disc's angular radius in degrees.
    #[arg(long, default_value_t = 2.0, value_name = "DEG")]
    pub sun_size: f64,

    /// With --animate sun: radiance added inside the disc (the map's units).
    #[arg(long, default_value = "2000,1800,1500", value_name = "R,G,B")]
    pub sun_radiance: String,
}

fn triple(flag: &str, s: &str) -> Result<[f64; 3]> {
    let v: Vec<f64> = s
        .split(',')
        .map(|p| p.trim().parse::<f64>())
        .collect::<std::result::Result<_, _>>()
        .map_err(|_| CliError::usage(format!("{flag} '{s}': expected three numbers A,B,C")))?;
    match v[..] {
        [a, b, c] if v.iter().all(|x| x.is_finite()) => Ok([a, b, c]),
        _ => Err(CliError::usage(format!(
            "{flag} '{s}': expected three finite numbers A,B,C"
        ))),
    }
}

/// The frame schedule, checked before any GPU work.
pub struct Schedule {
    n: u32,
    sweep: f64,
    sun: Option<Sun>,
}

impl Schedule {
    pub fn new(a: &AnimArgs, n: u32) -> Result<Schedule> {
        if n == 0 {
            return Err(CliError::usage("--frames must be at least 1"));
        }
        if !a.sweep.is_finite() {
            return Err(CliError::usage("--sweep must be a finite number"));
        }
        let sun = match a.animate {
            Animate::Rotate => None,
            Animate::Sun => {
                let dir = triple("--sun-dir", &a.sun_dir)?;
                if dir.iter().all(|v| *v == 0.0) {
                    return Err(CliError::usage("--sun-dir must not be 0,0,0"));
                }
                if !(a.sun_size > 0.0 && a.sun_size < 90.0) {
                    return Err(CliError::usage("--sun-size must be in (0, 90) degrees"));
                }
                let r = triple("--sun-radiance", &a.sun_radiance)?;
                Some(Sun {
                    dir,
                    radius: a.sun_size.to_radians(),
                    radiance: r.map(|v| v as f32),
                })
            }
        };
        Ok(Schedule {
            n,
            sweep: a.sweep,
            sun,
        })
    }

    /// Frame `i`: the environment turned by `SWEEP i / N`, or the sun
    /// turned by it about +y.
    fn frame(&self, i: u32) -> EnvFrame {
        let angle = (self.sweep * i as f64 / self.n as f64).to_radians();
        match self.sun {
            None => EnvFrame {
                yaw: angle,
                sun: None,
            },
            Some(s) => {
                let turn = EnvFrame {
                    yaw: angle,
                    sun: None,
                }
                .rotation();
                let d = s.dir;
                let dir = std::array::from_fn(|r| (0..3).map(|c| turn[r][c] * d[c]).sum());
                EnvFrame {
                    yaw: 0.0,
                    sun: Some(Sun { dir, ..s }),
                }
            }
        }
    }
}

/// `out.png` -> `out_0007.png`.
fn numbered(output: &Path, i: u32) -> PathBuf {
    let stem = output
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let ext = output
        .extension()
        .map(|e| format!(".{}", e.to_string_lossy()))
        .unwrap_or_default();
    output.with_file_name(format!("{stem}_{i:04}{ext}"))
}

/// Renders the sequence; `s` holds everything but the lighting.
pub fn run(
    schedule: &Schedule,
    renderer: &Renderer,
    scene: &GpuScene,
    s: &mut RenderSettings,
    env: &EnvInput,
    output: &Path,
) -> Result<u32> {
    use sh9::layout::Layout;
    if env.layout.kind() != sh9::LayoutKind::LatLong {
        return Err(CliError::runtime(format!(
            "{}: --frames needs a latlong environment, not {}",
            env.name,
            env.layout.kind().name()
        )));
    }
    let fail = |e: sh9_render::RenderError| CliError::runtime(e.to_string());
    let gpu = &renderer.gpu;
    let projector = GpuProjector::new(gpu).map_err(fail)?;
    let dynamic = DynamicLighting::new(gpu, &projector, &env.view())
        .map_err(|e| CliError::runtime(format!("{}: {e}", env.name)))?;
    let mut target = renderer.target(s).map_err(fail)?;
    let show = std::io::IsTerminal::is_terminal(&std::io::stderr());
    let bar = crate::progress::bar(schedule.n as u64, "rendering", show);
    let zero = Lighting::from_coeffs(&sh9::ShCoeffs::zero()).matrices;
    let still = s.background.clone();
    for i in 0..schedule.n {
        let f = schedule.frame(i);
        // The matrices come from the GPU; the rotation turns the background.
        s.lighting = Lighting::from_matrices(zero, f.rotation());
        // The sun is drawn in the background too, where it lights from.
        if let (Some(sun), Background::Environment(e)) = (f.sun, &still) {
            let mut data = e.data.clone();
            sun.composite(&mut data, e.width, e.height);
            let lit = EnvMap::new(data, e.width, e.height, e.layout.clone()).map_err(fail)?;
            s.background = Background::Environment(Arc::new(lit));
        }
        renderer
            .draw_dynamic(&mut target, scene, s, &dynamic, &f)
            .map_err(fail)?;
        let img = renderer.read(&target).map_err(fail)?;
        img.save(&numbered(output, i)).map_err(fail)?;
        bar.inc(1);
    }
    bar.finish_and_clear();
    s.background = still;
    Ok(schedule.n)
}
