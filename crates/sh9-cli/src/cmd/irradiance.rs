//! `sh9 irradiance`: an irradiance environment map, from the nine
//! coefficients (RH2001 eq. 11-12, O(T)) or any number of bands
//! (`sh9::sh::map`, also the radiance reconstruction), or by the brute-force hemispherical
//! sum over every input texel (latlong and cube inputs row by row, O(T H);
//! disc layouts tile by tile, about O(T sqrt S)),
//! in any output layout. Also the parts
//! `sh9 compare` shares: output-layout sizing and limits, the brute-force
//! run with its progress bar, Ctrl-C handling.

use crate::error::{CliError, Result};
use crate::input::{load_env, parse_layout, EnvArgs, EnvInput};
use clap::{Args as ClapArgs, ValueEnum};
use sh9::irrmap::{self, Quantity};
use sh9::layout::{EnvLayout, Layout, LayoutKind};
use sh9::reference::{self, Cancelled, Source};
use sh9_io::{Image, SaveOptions, ToneMap};
use std::path::{Path, PathBuf};
use std::time::Instant;

const EXAMPLES: &str = "Examples:
  # latlong 256x128 irradiance E, from the 9 coefficients:
  sh9 irradiance probe.hdr -o irr.exr
  sh9 irradiance grace_probe.hdr -o irr.hdr --out-layout angular --size 256
  # E/pi, as a tone-mapped sRGB preview:
  sh9 irradiance sky.exr -o irr.png --quantity radiance
  # the sky as 9 bands (81 coefficients) reconstruct it, sum L_lm Y_lm:
  sh9 irradiance sky.exr -o sky9.exr --quantity reconstruction --bands 9
  # the exact hemispherical sum (by rows for latlong and cube, tiles for discs):
  sh9 irradiance stpeters_cross.hdr -o exact.exr --method brute --size 32
  sh9 irradiance --faces px.hdr nx.hdr py.hdr ny.hdr pz.hdr nz.hdr \\
      -o irr.pfm --out-layout faces";

/// Default characteristic size of the output map (latlong height, square
/// side, cube face edge).
pub const DEFAULT_SIZE: usize = 128;
/// Largest `--size` without `--force`.
pub const MAX_SIZE: usize = 8192;
/// Largest output map (texels) without `--force`: 2^25, e.g. latlong
/// 8192x4096 (400 MB as f32 RGB).
pub const MAX_TEXELS: usize = 1 << 25;
/// Largest brute-force job without `--force`, in texel pairs of the direct
/// kernel (`sh9::reference::cost_in_pairs`: for latlong and cube inputs
/// output texels x input rows x 64, for disc layouts output texels x
/// min(P, 128 sqrt P) for P input pixels): 2^36 = 6.9e10,
/// on the order of 30 s on two cores (BENCHMARKS.md, section 2).
pub const BRUTE_BUDGET: u128 = 1 << 36;

/// How the map is computed.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// From the nine coefficients: E(n) = n^T M n (RH2001 eq. 11-12), O(T).
    Sh,
    /// The exact sum over every input texel of L max(n.l, 0) dOmega: O(T H)
    /// for latlong and cube inputs (row by row), by tiles for disc layouts
    /// (whole tiles on one side of n.l = 0 at once).
    Brute,
}

#[derive(ClapArgs, Debug)]
#[command(before_help = EXAMPLES)]
pub struct Args {
    /// Environment map (Radiance .hdr, OpenEXR, PFM, PNG/JPEG), or a
    /// directory holding six faces px nx py ny pz nz. None: the embedded
    /// default map.
    #[arg(value_name = "FILE")]
    pub file: Option<PathBuf>,

    #[command(flatten)]
    pub env: EnvArgs,

    /// Output file; the format follows the extension: .exr (float32), .hdr
    /// (Radiance RGBE), .pfm (float) keep linear values; .png / .jpg are an
    /// 8-bit sRGB preview (see --preview-exposure).
    #[arg(short = 'o', long, value_name = "OUT")]
    pub output: PathBuf,

    /// Layout of the OUTPUT map, named as for --layout (which is the
    /// input's); faces writes six faces stacked px nx py ny pz nz in one image.
    #[arg(long = "out-layout", value_name = "LAYOUT", default_value = "latlong", value_parser = parse_layout)]
    pub out_layout: LayoutKind,

    /// Size of the output: latlong height (width is twice), side of a square
    /// layout, cube face edge. At most 8192 and 2^25 texels unless --force.
    #[arg(long, default_value_t = DEFAULT_SIZE, value_name = "N")]
    pub size: usize,

    /// sh: from the nine coefficients (fast); brute: the exact
    /// hemispherical sum over every input texel (O(T H) for latlong and
    /// cube inputs, row by row; tile by tile for disc layouts; refused
    /// beyond a cost of 2^36 texel pairs unless --force).
    #[arg(long, value_enum, default_value_t = Method::Sh)]
    pub method: Method,

    /// What the map holds, one of:
    ///   irradiance: E, input radiance x sr (pi L under a constant sky L);
    ///   radiance: E/pi, the radiance of a white Lambertian surface;
    ///   reconstruction: sum L_lm Y_lm, the sky itself as the bands hold it.
    #[arg(long, default_value = "irradiance", value_parser = parse_quantity, verbatim_doc_comment)]
    pub quantity: Quantity,

    /// Number of SH bands N (1 to 32; default 3, the nine coefficients) of
    /// --method sh: E with the exact A_l of every l, or the reconstruction.
    #[arg(long, default_value_t = 3, value_name = "N", value_parser = crate::cmd::bands::parse_bands)]
    pub bands: usize,

    /// For .png/.jpg only: multiply by FACTOR before clamping to [0, 1] and
    /// sRGB encoding; `auto` maps the brightest texel to white.
    #[arg(long, default_value = "auto", value_name = "FACTOR|auto", value_parser = parse_preview_exposure)]
    pub preview_exposure: PreviewExposure,

    /// Allow sizes and brute-force jobs beyond the limits above.
    #[arg(long)]
    pub force: bool,

    /// Show a progress bar on stderr for the brute-force sum (default:
    /// when stderr is a terminal).
    #[arg(long)]
    pub progress: bool,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PreviewExposure {
    Auto,
    Factor(f64),
}

fn parse_preview_exposure(s: &str) -> std::result::Result<PreviewExposure, String> {
    if s.eq_ignore_ascii_case("auto") {
        return Ok(PreviewExposure::Auto);
    }
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(PreviewExposure::Factor(v)),
        _ => Err(format!("'{s}' is not a positive number or 'auto'")),
    }
}

pub fn parse_quantity(s: &str) -> std::result::Result<Quantity, String> {
    Quantity::from_name(s).ok_or_else(|| {
        format!("unknown quantity '{s}' (expected irradiance, radiance or reconstruction)")
    })
}

/// `--method brute` is the exact E (or E/pi): it has no bands and no
/// reconstruction.
fn check_brute(args: &Args) -> Result<()> {
    if args.method != Method::Brute {
        return Ok(());
    }
    if args.quantity.scale().is_none() {
        return Err(CliError::usage(
            "--quantity reconstruction is the sum of the SH bands; --method brute computes the exact irradiance (use --method sh)",
        ));
    }
    if args.bands != 3 {
        return Err(CliError::usage(format!(
            "--bands {} applies to --method sh; --method brute is the exact sum, with no bands",
            args.bands
        )));
    }
    Ok(())
}

/// What the summary line calls the quantity.
fn quantity_symbol(q: Quantity) -> &'static str {
    match q {
        Quantity::Irradiance => "E",
        Quantity::Radiance => "E/pi",
        Quantity::Reconstruction => "sum L_lm Y_lm",
    }
}

/// The output layout of `kind` at `size`, within the limits unless `force`.
pub fn output_layout(kind: LayoutKind, size: usize, force: bool) -> Result<EnvLayout> {
    if size == 0 {
        return Err(CliError::usage("--size must be at least 1"));
    }
    if size > MAX_SIZE && !force {
        return Err(CliError::usage(format!(
            "--size {size} is above the limit of {MAX_SIZE} (pass --force to go beyond)"
        )));
    }
    let (w, h) = kind.dims_for(size);
    let texels = w.checked_mul(h).filter(|&t| t <= sh9_io::MAX_PIXELS);
    let Some(texels) = texels else {
        return Err(CliError::usage(format!(
            "--size {size} makes a {} map larger than sh9 can write ({} pixels at most)",
            kind.name(),
            sh9_io::MAX_PIXELS
        )));
    };
    if texels > MAX_TEXELS && !force {
        return Err(CliError::usage(format!(
            "--size {size} makes a {w}x{h} {} map ({texels} texels), above the limit of {MAX_TEXELS} (pass --force to go beyond)",
            kind.name()
        )));
    }
    EnvLayout::with_size(kind, size).map_err(CliError::usage)
}

/// Refuses brute-force jobs above [`BRUTE_BUDGET`] unless `force`.
pub fn check_budget(out: &EnvLayout, input: &EnvLayout, force: bool) -> Result<()> {
    let t = out.width() * out.height();
    let cost = reference::cost_in_pairs(input, t);
    if cost > BRUTE_BUDGET && !force {
        return Err(CliError::usage(format!(
            "the exact sum over {t} output texels would cost {cost} texel pairs, above the limit of {BRUTE_BUDGET} (about half a minute on two cores); use a smaller --size or pass --force"
        )));
    }
    Ok(())
}

/// The output format of `path`, or a usage error.
pub fn output_format(path: &Path) -> Result<sh9_io::Format> {
    sh9_io::output_format(path).map_err(|e| CliError::usage(e.to_string()))
}

/// The brute-force map and its timings.
pub struct BruteForce {
    /// E per output texel, row major (zero where the layout has none).
    pub values: Vec<[f64; 3]>,
    /// Input texels summed over (S).
    pub input_texels: usize,
    /// Seconds spent precomputing the texels and in the sum.
    pub setup_s: f64,
    pub sum_s: f64,
}

/// Runs the brute-force sum of `input` for the texels of `out`, with a
/// progress bar when `show` (Ctrl-C ends the process: crate::signals).
pub fn brute_force(input: &EnvInput, out: &EnvLayout, show: bool) -> Result<BruteForce> {
    let t0 = Instant::now();
    let texels = Source::from_image(&input.view(), &input.layout)
        .map_err(|e| CliError::runtime(format!("{}: {e}", input.name)))?;
    let setup_s = t0.elapsed().as_secs_f64();
    let normals = reference::map_normals(out).0.len();
    let bar = crate::progress::bar(normals as u64, "exact irradiance", show);
    let t1 = Instant::now();
    let r = reference::reference_map_with(&texels, out, &|k| {
        bar.inc(k as u64);
        true
    });
    let sum_s = t1.elapsed().as_secs_f64();
    bar.finish_and_clear();
    match r {
        Ok(values) => Ok(BruteForce {
            values,
            input_texels: texels.len(),
            setup_s,
            sum_s,
        }),
        // Never asked for: the callback always goes on.
        Err(Cancelled) => Err(CliError::runtime("the exact sum was cancelled")),
    }
}

/// Whether a progress bar goes to stderr.
pub fn show_progress(asked: bool) -> bool {
    asked || std::io::IsTerminal::is_terminal(&std::io::stderr())
}

/// Writes an RGB f32 map of the layout `out` (linear for float formats, the
/// preview exposure and sRGB for 8-bit ones).
fn save_map(path: &Path, out: &EnvLayout, data: Vec<f32>, preview: PreviewExposure) -> Result<()> {
    let format = output_format(path)?;
    let exposure = if format.is_hdr() {
        1.0
    } else {
        match preview {
            PreviewExposure::Factor(f) => f as f32,
            PreviewExposure::Auto => {
                let peak = data.iter().fold(0.0f32, |m, v| m.max(*v));
                if peak > 0.0 && peak.is_finite() {
                    1.0 / peak
                } else {
                    1.0
                }
            }
        }
    };
    // No NaN/Inf map is ever written (issue 10).
    sh9_io::check_finite_samples(&path.display().to_string(), &data, 3, out.width())?;
    let img = Image::from_data(out.width(), out.height(), data)
        .ok_or_else(|| CliError::runtime("internal error: map buffer has the wrong size"))?;
    let opts = SaveOptions {
        exposure,
        tonemap: ToneMap::Linear,
    };
    sh9_io::save(path, &img, &opts)?;
    Ok(())
}

pub fn run(args: Args) -> Result<()> {
    let out = output_layout(args.out_layout, args.size, args.force)?;
    let format = output_format(&args.output)?;
    if format.is_hdr() && args.preview_exposure != PreviewExposure::Auto {
        eprintln!(
            "warning: --preview-exposure only applies to .png/.jpg; {} keeps linear values",
            args.output.display()
        );
    }
    crate::input::refuse_output_onto_inputs(&args.output, args.file.as_deref(), &args.env)?;
    sh9_io::check_writable(&args.output)?;
    check_brute(&args)?;
    let input = load_env(args.file.as_deref(), &args.env)?;
    for w in &input.warnings {
        eprintln!("warning: {w}");
    }
    let t0 = Instant::now();
    let data: Vec<f32> = match args.method {
        Method::Sh if args.bands == 3 => {
            let c = crate::output::project(&input, args.env.exposure)?;
            irrmap::irradiance_image(&c, &out, args.quantity)
        }
        Method::Sh => {
            let c = crate::output::project_bands(&input, args.env.exposure, args.bands)?;
            sh9::sh::map::image(&c, &out, args.quantity)
        }
        Method::Brute => {
            let scale = args.quantity.scale().expect("checked by check_brute");
            check_budget(&out, &input.layout, args.force)?;
            let b = brute_force(&input, &out, show_progress(args.progress))?;
            b.values
                .iter()
                .flat_map(|e| e.map(|v| (v * scale) as f32))
                .collect()
        }
    };
    let secs = t0.elapsed().as_secs_f64();
    save_map(&args.output, &out, data, args.preview_exposure)?;
    crate::stdout::line(&format!(
        "wrote {}: {} {}x{} {} ({}) of {}, {}, {:.3} s",
        args.output.display(),
        out.kind().name(),
        out.width(),
        out.height(),
        args.quantity.name(),
        quantity_symbol(args.quantity),
        input.name,
        match (args.method, args.bands) {
            (Method::Sh, 3) => "from the nine coefficients".to_string(),
            (Method::Sh, n) => format!("from {n} bands ({} coefficients)", n * n),
            (Method::Brute, _) => "by the exact sum over every input texel".to_string(),
        },
        secs
    ))
}
