//! `sh9 compare`: the irradiance map built two ways, from the nine
//! coefficients and by the exact hemispherical sum over every input texel,
//! with how far apart they are and how long each took (RH2001 section 3 and
//! its speed claim, on real data). Definitions: `sh9::metrics` and
//! docs/irradiance.md (schema `sh9.compare/1`).

use crate::cmd::irradiance::{self as irr, BruteForce};
use crate::error::{CliError, Result};
use crate::input::{load_env, parse_layout, EnvArgs, EnvInput};
use clap::Args as ClapArgs;
use serde_json::{json, Map, Value};
use sh9::irrmap::{self, Quantity};
use sh9::layout::{EnvLayout, Layout, LayoutKind};
use sh9::metrics::{self, ErrorReport, ErrorStats, CHANNELS};
use sh9::sh::ShN;
use sh9::{Frame, ShCoeffs};
use std::path::PathBuf;
use std::time::Instant;

pub const SCHEMA: &str = "sh9.compare/1";

const EXAMPLES: &str = "Examples:
  sh9 compare grace_probe.hdr              # 64x32 latlong: errors and timings
  sh9 compare stpeters_cross.hdr --size 64 # 128x64 output map
  sh9 compare sky.hdr --json               # schema sh9.compare/1
  sh9 compare rnl_cross.hdr --figure rnl.png   # exact | SH | error, colour bar
  sh9 compare ../shared/probes/cube/pisa   # six faces px nx py ny pz nz
  sh9 compare grace_probe.hdr --bands 9    # 81 coefficients: E with A_l, l <= 8";

/// Default output size: a 64x32 latlong map (T = 2048).
pub const DEFAULT_SIZE: usize = 32;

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

    /// Layout of the compared output map (`--layout` is the input's).
    #[arg(long = "out-layout", value_name = "LAYOUT", default_value = "latlong", value_parser = parse_layout)]
    pub out_layout: LayoutKind,

    /// Size of the output map: latlong height (width twice), square side,
    /// cube face edge. Default 32: a 64x32 latlong map.
    #[arg(long, default_value_t = DEFAULT_SIZE, value_name = "N")]
    pub size: usize,

    /// Print JSON (schema sh9.compare/1) instead of the table.
    #[arg(long)]
    pub json: bool,

    /// Also write a PNG: exact map, SH map and the luminance error, side by
    /// side with a colour bar (RH2001 figures 1-2).
    #[arg(long, value_name = "OUT.png")]
    pub figure: Option<PathBuf>,

    /// Allow sizes and brute-force jobs beyond the limits of `sh9 irradiance`.
    #[arg(long)]
    pub force: bool,

    /// Show a progress bar on stderr (default: when stderr is a terminal).
    #[arg(long)]
    pub progress: bool,

    /// Number of SH bands N (1 to 32; default 3, the paper's nine
    /// coefficients) of the SH map: E with the exact A_l of every l.
    #[arg(long, default_value_t = 3, value_name = "N", value_parser = crate::cmd::bands::parse_bands)]
    pub bands: usize,
}

/// Everything measured for one input.
pub struct Comparison {
    pub input: EnvInput,
    /// The first nine (bands l <= 2; zero-padded below three bands).
    pub coeffs: ShCoeffs,
    /// `--bands`, and the N-band coefficients when N != 3.
    pub bands: usize,
    pub high: Option<ShN>,
    pub out: EnvLayout,
    pub sh: Vec<[f64; 3]>,
    pub exact: BruteForce,
    pub report: ErrorReport,
    pub projection_s: f64,
    pub sh_map_s: f64,
    /// The input's `--exposure` factor.
    pub exposure: f64,
}

impl Comparison {
    pub fn sh_s(&self) -> f64 {
        self.projection_s + self.sh_map_s
    }
    pub fn exact_s(&self) -> f64 {
        self.exact.setup_s + self.exact.sum_s
    }
    pub fn output_texels(&self) -> usize {
        self.report.texels
    }
    /// RH2001's predicted speed-up of the SH method: O(T S) / O(9 S) = T / 9;
    /// with N bands O(T S) / O(N^2 S) = T / N^2.
    pub fn predicted_ratio(&self) -> f64 {
        self.output_texels() as f64 / (self.bands * self.bands) as f64
    }
}

/// Builds both maps and compares them.
pub fn compare(
    input: EnvInput,
    out: EnvLayout,
    exposure: f64,
    show: bool,
    force: bool,
    bands: usize,
) -> Result<Comparison> {
    irr::check_budget(&out, &input.layout, force)?;
    let t0 = Instant::now();
    let high = match bands {
        3 => None,
        n => Some(crate::output::project_bands(&input, exposure, n)?),
    };
    let coeffs = match &high {
        Some(h) => h.nine(),
        None => crate::output::project(&input, exposure)?,
    };
    let projection_s = t0.elapsed().as_secs_f64();
    // The timed SH map is the f32 image `sh9 irradiance` writes; the f64
    // values compared below are the same function (tests/irr_map.rs,
    // sh9/tests/bands_maps.rs).
    let t1 = Instant::now();
    let image = match &high {
        Some(h) => sh9::sh::map::image(h, &out, Quantity::Irradiance),
        None => irrmap::irradiance_image(&coeffs, &out, Quantity::Irradiance),
    };
    let sh_map_s = t1.elapsed().as_secs_f64();
    std::hint::black_box(&image);
    let sh = match &high {
        Some(h) => sh9::sh::map::values(h, &out, Quantity::Irradiance),
        None => irrmap::irradiance_values(&coeffs, &out),
    };
    let exact = irr::brute_force(&input, &out, show)?;
    let phi = metrics::total_intensity(&coeffs);
    if phi[3].is_nan() || phi[3] <= 0.0 {
        return Err(CliError::runtime(format!(
            "{}: the map has no light (total intensity {}); relative errors are undefined",
            input.name,
            crate::num::sig(phi[3], 3)
        )));
    }
    let report = metrics::compare_maps(&sh, &exact.values, &out, phi).map_err(CliError::runtime)?;
    Ok(Comparison {
        input,
        coeffs,
        bands,
        high,
        out,
        sh,
        exact,
        report,
        projection_s,
        sh_map_s,
        exposure,
    })
}

fn stats_json(s: &ErrorStats) -> Value {
    json!({
        "max": s.max,
        "max_normal": s.max_dir,
        "mean": s.mean,
        "rms": s.rms,
        "rel_max": s.rel_max,
        "rel_mean": s.rel_mean,
        "negative_fraction": s.negative_fraction,
        "negative_texels": s.negative_texels,
    })
}

/// The JSON document (schema sh9.compare/1, docs/irradiance.md).
pub fn document(c: &Comparison) -> Map<String, Value> {
    let r = &c.report;
    let mut m = Map::new();
    m.insert("schema".into(), json!(SCHEMA));
    m.insert("sh9_version".into(), json!(env!("CARGO_PKG_VERSION")));
    m.insert("input".into(), json!(c.input.name));
    m.insert(
        "input_layout".into(),
        json!({
            "layout": c.input.layout.kind().name(),
            "width": c.input.image.width,
            "height": c.input.image.height,
            "texels": c.exact.input_texels,
        }),
    );
    m.insert(
        "output_layout".into(),
        json!({
            "layout": c.out.kind().name(),
            "width": c.out.width(),
            "height": c.out.height(),
            "texels": r.texels,
        }),
    );
    m.insert("frame".into(), json!(Frame::Probe.name()));
    m.insert(
        "frame_description".into(),
        json!(Frame::Probe.description()),
    );
    m.insert("exposure".into(), json!(c.exposure));
    m.insert("quantity".into(), json!(Quantity::Irradiance.name()));
    m.insert(
        "normalisation".into(),
        json!("max, mean, rms: |E_sh - E_exact| / Phi with Phi = integral of L over the sphere = 2 sqrt(pi) L00 (per channel; luminance = Rec. 709 weights); means are over the sphere of normals (texels weighted by solid angle); rel_*: |E_sh - E_exact| / E_exact over texels with E_exact > 1% of its max; negative_fraction: fraction of the sphere where E_sh < 0"),
    );
    m.insert(
        "total_intensity".into(),
        Value::Object(
            CHANNELS
                .iter()
                .zip(r.total_intensity)
                .map(|(k, v)| (k.to_string(), json!(v)))
                .collect(),
        ),
    );
    m.insert(
        "exact_max".into(),
        Value::Object(
            CHANNELS
                .iter()
                .zip(r.exact_max)
                .map(|(k, v)| (k.to_string(), json!(v)))
                .collect(),
        ),
    );
    m.insert(
        "errors".into(),
        Value::Object(
            CHANNELS
                .iter()
                .zip(r.stats.iter())
                .map(|(k, s)| (k.to_string(), stats_json(s)))
                .collect(),
        ),
    );
    let lum = r.luminance();
    m.insert(
        "paper".into(),
        json!({
            "point_source_max": 3.0 / 32.0,
            "point_source_mean": point_source_mean(),
            "claimed_max": 0.05,
            "claimed_mean": 0.01,
            "within_claims": lum.max < 0.05 && lum.mean < 0.01,
        }),
    );
    m.insert(
        "timing".into(),
        json!({
            "threads": rayon::current_num_threads(),
            "sh_seconds": c.sh_s(),
            "projection_seconds": c.projection_s,
            "sh_map_seconds": c.sh_map_s,
            "exact_seconds": c.exact_s(),
            "exact_setup_seconds": c.exact.setup_s,
            "exact_sum_seconds": c.exact.sum_s,
            "speed_ratio": c.exact_s() / c.sh_s(),
            "predicted_ratio": c.predicted_ratio(),
        }),
    );
    m.insert("coefficients".into(), crate::output::coeffs_json(&c.coeffs));
    m.insert("warnings".into(), json!(c.input.warnings));
    // N != 3: the bands, and all N^2 coefficients in their order (three
    // bands keep the document they always had).
    if let Some(h) = &c.high {
        m.insert("bands".into(), json!(c.bands));
        m.insert(
            "order".into(),
            json!((0..h.c.len()).map(sh9::sh::name).collect::<Vec<_>>()),
        );
        m.insert(
            "coefficients".into(),
            Value::Array(h.c.iter().map(|r| json!(r)).collect()),
        );
    }
    m
}

/// The mean error of RH2001's order-2 point source over the sphere,
/// `int_0^1 |d(c)| dc` with `d(c) = 15c^2/32 - c/2 + 3/32` (derivation in
/// sh9/tests/reference.rs): d has roots `(8 -+ sqrt(19)) / 15` and the
/// antiderivative `D(c) = 5c^3/32 - c^2/4 + 3c/32`, so the integral is
/// `2 D(r1) - 2 D(r2) = 0.0307`.
pub fn point_source_mean() -> f64 {
    let d = |c: f64| 5.0 * c * c * c / 32.0 - c * c / 4.0 + 3.0 * c / 32.0;
    let r = 19f64.sqrt();
    2.0 * d((8.0 - r) / 15.0) - 2.0 * d((8.0 + r) / 15.0)
}

fn pct(v: f64) -> String {
    format!("{:.3}", 100.0 * v)
}

fn secs(s: f64) -> String {
    if s < 1.0 {
        format!("{:.2} ms", 1e3 * s)
    } else {
        format!("{s:.2} s")
    }
}

/// The human-readable report.
pub fn table(c: &Comparison) -> String {
    use std::fmt::Write as _;
    let r = &c.report;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{}: {} {}x{} (S = {} texels) -> {} {}x{} (T = {} normals), probe frame",
        c.input.name,
        c.input.layout.kind().name(),
        c.input.image.width,
        c.input.image.height,
        c.exact.input_texels,
        c.out.kind().name(),
        c.out.width(),
        c.out.height(),
        r.texels
    );
    let _ = writeln!(
        s,
        "Irradiance from the {} vs the exact sum over every texel; errors in % of the total\nintensity Phi = integral of L over the sphere (per channel); means over the sphere of normals.",
        coeff_words(c.bands)
    );
    let _ = writeln!(
        s,
        "{:<28}{:>10}{:>10}{:>10}{:>11}",
        "", "R", "G", "B", "luminance"
    );
    type Row = (&'static str, fn(&ErrorStats) -> f64);
    let rows: [Row; 6] = [
        ("max |E_sh - E|", |x| x.max),
        ("mean |E_sh - E|", |x| x.mean),
        ("rms E_sh - E", |x| x.rms),
        ("max |E_sh - E|/E (E>1%max)", |x| x.rel_max),
        ("mean |E_sh - E|/E", |x| x.rel_mean),
        ("E_sh < 0 (% of sphere)", |x| x.negative_fraction),
    ];
    for (name, f) in rows {
        let _ = write!(s, "{name:<28}");
        for (k, st) in r.stats.iter().enumerate() {
            let w = if k == 3 { 11 } else { 10 };
            let _ = write!(s, "{:>w$}", pct(f(st)));
        }
        let _ = writeln!(s);
    }
    let lum = r.luminance();
    let verdict = if lum.max < 0.05 && lum.mean < 0.01 {
        "within them"
    } else {
        "NOT within them"
    };
    let _ = writeln!(
        s,
        "RH2001: point source max 9.4%, mean 3.1% (the worst case); real lighting max < 5%, mean < 1%: luminance {verdict}"
    );
    let _ = write!(
        s,
        "time ({} threads): {} {} (projection {} + map {}); exact {} (setup {} + sum {}); measured ratio {:.1}x, RH2001's T/{} = {:.1}x",
        rayon::current_num_threads(),
        coeff_words(c.bands),
        secs(c.sh_s()),
        secs(c.projection_s),
        secs(c.sh_map_s),
        secs(c.exact_s()),
        secs(c.exact.setup_s),
        secs(c.exact.sum_s),
        c.exact_s() / c.sh_s(),
        c.bands * c.bands,
        c.predicted_ratio()
    );
    s
}

/// "9 coefficients", or "N bands (N^2 coefficients)".
fn coeff_words(bands: usize) -> String {
    match bands {
        3 => "9 coefficients".into(),
        n => format!("{n} bands ({} coefficients)", n * n),
    }
}

pub fn run(args: Args) -> Result<()> {
    let out = irr::output_layout(args.out_layout, args.size, args.force)?;
    if let Some(f) = &args.figure {
        let fmt = irr::output_format(f)?;
        if fmt != sh9_io::Format::Png {
            return Err(CliError::usage(format!(
                "--figure {}: the figure is a PNG; use a .png name",
                f.display()
            )));
        }
        crate::input::refuse_output_onto_inputs(f, args.file.as_deref(), &args.env)?;
        sh9_io::check_writable(f)?;
    }
    let input = load_env(args.file.as_deref(), &args.env)?;
    for w in &input.warnings {
        eprintln!("warning: {w}");
    }
    let c = compare(
        input,
        out,
        args.env.exposure,
        irr::show_progress(args.progress),
        args.force,
        args.bands,
    )?;
    if let Some(f) = &args.figure {
        let canvas = sh9_figure::compare_figure(&sh9_figure::CompareFigure {
            name: &c.input.name,
            layout: &c.out,
            exact: &c.exact.values,
            sh: &c.sh,
            report: &c.report,
            bands: c.bands,
            sh_seconds: c.sh_s(),
            exact_seconds: c.exact_s(),
        });
        sh9_io::save_rgba8_png(f, canvas.width, canvas.height, &canvas.rgba)?;
    }
    if args.json {
        let v = Value::Object(document(&c));
        crate::stdout::line(&serde_json::to_string_pretty(&v).unwrap_or_default())
    } else {
        let mut text = table(&c);
        if let Some(f) = &args.figure {
            text += &format!("\nwrote {}", f.display());
        }
        crate::stdout::line(&text)
    }
}
