//! `sh9`: irradiance environment maps (Ramamoorthi & Hanrahan 2001) from the
//! command line. See `sh9 --help` and the README.
#![forbid(unsafe_code)]

mod batch;
mod cmd;
mod coeffs_input;
mod error;
mod input;
mod num;
mod output;
mod progress;
mod server;
mod signals;
mod stdout;

use clap::{Parser, Subcommand};

const ABOUT: &str = "Nine spherical-harmonic lighting coefficients of HDR environment maps, irradiance maps, and renders lit by them (Ramamoorthi & Hanrahan, SIGGRAPH 2001).";

const EXAMPLES: &str = "Examples:
  sh9 coeffs                          # 9 RGB coefficients of the embedded map
  sh9 coeffs --layout ball ball.hdr   # any layout: latlong, angular, ball, cube
  sh9 coeffs --format threejs sky.hdr # for THREE.LightProbe (babylon, unity...)
  sh9 eval sky.hdr --dir 0,1,0        # E(n) facing up, from a map or a JSON
  sh9 irradiance grace_probe.hdr -o irr.exr      # irradiance map from the 9
  sh9 compare grace_probe.hdr --figure cmp.png   # SH vs the exact integral
  sh9 render --env grace_probe.hdr -o out.png    # GPU render lit by the 9
  sh9 fit --sphere ball.exr --json    # lighting from a photo of a diffuse ball
  sh9 figures figs/                   # the paper's Figures 3-6
  sh9 view grace_probe.hdr            # browser viewer on 127.0.0.1

Exit status: 0 success, 1 failed (bad or unreadable input, unwritable output), 2 usage error.";

#[derive(Parser, Debug)]
#[command(name = "sh9", version, about = ABOUT, before_help = EXAMPLES)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Nine RGB lighting coefficients L_lm and the 4x4 irradiance matrices.
    Coeffs(cmd::coeffs::CoeffsArgs),
    /// Benchmarks: projection vs a streaming read, end-to-end vs decode.
    Bench(cmd::bench::BenchArgs),
    /// E(n) or the band-limited radiance of a coefficients JSON or a map at directions.
    Eval(cmd::eval::EvalArgs),
    /// A coefficients JSON or a map as GLSL/HLSL/WGSL or for three.js, Babylon.js, Filament, Unity, glTF.
    Export(cmd::export::ExportArgs),
    /// The browser viewer on 127.0.0.1: drop a map, see and shape its coefficients.
    View(cmd::view::ViewArgs),
    /// Render a mesh or sphere lit by the nine coefficients on the GPU (PNG or EXR).
    #[cfg(feature = "gpu")]
    Render(cmd::render::RenderArgs),
    /// Render a mesh or sphere lit by the nine coefficients on the GPU (not in this light build).
    #[cfg(not(feature = "gpu"))]
    Render(cmd::no_gpu::NoGpuArgs),
    /// RH2001 Figures 3-6: a sphere lit by one hand-set coefficient each.
    #[cfg(feature = "gpu")]
    Figures(cmd::figures::FiguresArgs),
    /// RH2001 Figures 3-6 on the GPU (not in this light build).
    #[cfg(not(feature = "gpu"))]
    Figures(cmd::no_gpu::NoGpuArgs),
    /// An irradiance environment map (any layout), from the nine coefficients or by the exact sum.
    Irradiance(cmd::irradiance::Args),
    /// Lighting from an image of a diffuse ball or a surface with normals (inverse of render).
    Fit(cmd::fit::FitArgs),
    /// The irradiance map both ways: error (% of total intensity) and speed, as in RH2001 section 3.
    Compare(cmd::compare::Args),
    /// Benchmarks of sh9 irradiance / compare (docs/irradiance.md); run with --release.
    #[command(hide = true)]
    BenchIrradiance(cmd::bench_irr::Args),
}

fn main() {
    // Before any thread exists: keeps the graphics stack's window-system
    // probing quiet on headless machines (sh9_render::headless).
    #[cfg(feature = "gpu")]
    sh9_render::prepare_headless_env();
    let cli = Cli::parse();
    // On the main thread, before any pool of the batch exists.
    input::total_threads();
    if !matches!(cli.command, Command::View(_)) {
        signals::install();
    }
    let result = match cli.command {
        Command::Coeffs(a) => cmd::coeffs::run(a),
        Command::Bench(a) => cmd::bench::run(a),
        Command::Eval(a) => cmd::eval::run(a),
        Command::Export(a) => cmd::export::run(a),
        Command::View(a) => cmd::view::run(a),
        #[cfg(feature = "gpu")]
        Command::Render(a) => cmd::render::run(a),
        #[cfg(feature = "gpu")]
        Command::Figures(a) => cmd::figures::run(a),
        #[cfg(not(feature = "gpu"))]
        Command::Render(a) => cmd::no_gpu::run("render", a),
        #[cfg(not(feature = "gpu"))]
        Command::Figures(a) => cmd::no_gpu::run("figures", a),
        Command::Irradiance(a) => cmd::irradiance::run(a),
        Command::Compare(a) => cmd::compare::run(a),
        Command::Fit(a) => cmd::fit::run(a),
        Command::BenchIrradiance(a) => cmd::bench_irr::run(a),
    };
    if let Err(e) = result {
        if !e.is_quiet() {
            eprintln!("sh9: {e}");
        }
        std::process::exit(e.exit_code());
    }
}
