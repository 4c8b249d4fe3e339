//! `sh9 coeffs`: the nine RGB lighting coefficients of environment maps.

use crate::error::{CliError, Result};
use crate::input::{load_env, EnvArgs, EnvInput};
use crate::output;
use clap::Args;
use rayon::prelude::*;
use serde_json::{json, Map, Value};
use sh9::{Frame, ShCoeffs};
use std::io::Write;
use std::path::{Path, PathBuf};

const EXAMPLES: &str = "Examples:
  sh9 coeffs                            # the embedded map (Poly Haven, CC0)
  sh9 coeffs grace_probe.hdr            # square image: Debevec angular probe
  sh9 coeffs --layout mirrorball ball.hdr
  sh9 coeffs --json stpeters_cross.hdr  # JSON, schema sh9.coeffs/1
  sh9 coeffs --frame threejs --json sky.exr     # in three.js's world frame
  sh9 coeffs --faces px.hdr nx.hdr py.hdr ny.hdr pz.hdr nz.hdr
  sh9 coeffs --jsonl probes/ > all.jsonl        # every image under a directory
  sh9 coeffs --format threejs sky.hdr   # for an engine (docs/conventions.md)
  # yaw 90 degrees, then the mildest window with E(n) >= 0:
  sh9 coeffs --rotate 90,0,0 --window auto sky.hdr
  sh9 coeffs --gpu --json sky.hdr       # on the GPU; \"gpu\" names the adapter
  sh9 coeffs --bands 9 --json sky.hdr   # 81 coefficients per channel (l <= 8)";

#[derive(Args, Debug)]
#[command(before_help = EXAMPLES)]
pub struct CoeffsArgs {
    /// Environment maps (Radiance .hdr, OpenEXR, PFM, PNG/JPEG), or a
    /// directory holding six faces px nx py ny pz nz. None: the embedded
    /// default map. With --jsonl a directory is walked for image files.
    #[arg(value_name = "FILE")]
    pub files: Vec<PathBuf>,

    #[command(flatten)]
    pub env: EnvArgs,

    /// Print JSON (schema sh9.coeffs/1; an array when several files are given).
    #[arg(long, conflicts_with = "jsonl")]
    pub json: bool,

    /// Print JSON Lines, one document per input; directories are walked
    /// recursively for image files. A file that fails gives a line with an
    /// "error" field and the others go on (exit 1 at the end).
    #[arg(long)]
    pub jsonl: bool,

    /// Frame of the output coefficients: probe (RH2001/Debevec, default) or
    /// threejs (y-up world frame three.js uses for the same equirect image).
    #[arg(long, default_value = "probe", value_parser = parse_frame)]
    pub frame: Frame,

    #[command(flatten)]
    pub shape: crate::cmd::export::ShapeArgs,

    /// Number of SH bands N (degrees l = 0 .. N-1, N^2 coefficients per
    /// channel), 1 to 32. 3 = the paper's nine. The first nine of any N are
    /// the nine-coefficient values; the irradiance matrices and minimum of E
    /// are those of l <= 2; engine formats take only N <= 3.
    #[arg(long, default_value_t = 3, value_name = "N", value_parser = crate::cmd::bands::parse_bands)]
    pub bands: usize,

    /// Show a progress bar on stderr (default: when several files are given
    /// and stderr is a terminal).
    #[arg(long)]
    pub progress: bool,

    /// Project on the GPU (the WGSL compute shader of sh9-render: f32 sums
    /// in a fixed order, equal to the CPU within 1e-5 relative L2) instead
    /// of the CPU. Latlong and cube maps (faces, crosses). The JSON gains a
    /// "gpu" field naming the adapter.
    #[arg(long)]
    pub gpu: bool,

    /// With --gpu: the adapter, an index or a name substring (see `sh9
    /// render --adapter list`). Default: the best one.
    #[arg(long, value_name = "ADAPTER", requires = "gpu")]
    pub adapter: Option<String>,
}

pub fn parse_frame(s: &str) -> std::result::Result<Frame, String> {
    Frame::from_name(s).ok_or_else(|| format!("unknown frame '{s}' (expected probe or threejs)"))
}

/// The result for one input.
pub struct CoeffsResult {
    pub input: EnvInput,
    /// Raw L_lm in the requested frame.
    pub coeffs: ShCoeffs,
    pub frame: Frame,
    pub solid_angle_sum: f64,
    pub exposure: f64,
    /// Rotation/window applied and the exact min of E (cmd::export).
    pub shaping: crate::cmd::export::Shaping,
    /// With `--gpu`: the adapter that projected it (the JSON `"gpu"` field).
    pub gpu: Option<Value>,
    /// `--bands`, and the N-band coefficients (in `frame`) when N != 3.
    pub bands: usize,
    pub high: Option<sh9::sh::ShN>,
}

/// Projects one loaded map, on the GPU when `gpu` is given.
pub fn compute(
    input: EnvInput,
    frame: Frame,
    exposure: f64,
    gpu: Option<&crate::cmd::coeffs_gpu::GpuContext>,
) -> Result<CoeffsResult> {
    let p = match gpu {
        Some(g) => g.project(&input)?,
        None => sh9::projection::project_detailed(&input.view(), &input.layout)
            .map_err(|e| CliError::runtime(format!("{}: {e}", input.name)))?,
    };
    Ok(from_projection(input, p, frame, exposure, gpu))
}

/// Loads and projects one map. On the CPU for the nine coefficients the
/// rows are streamed into the projection (`input::project_streamed`: a
/// Radiance file is never held decoded, the same bits); on the GPU or for
/// `--bands` the map is loaded whole.
fn load_and_compute(
    path: Option<&Path>,
    args: &CoeffsArgs,
    gpu: Option<&crate::cmd::coeffs_gpu::GpuContext>,
) -> Result<CoeffsResult> {
    if gpu.is_none() && args.bands == 3 {
        let (input, p) = crate::input::project_streamed(path, &args.env)?;
        return Ok(from_projection(
            input,
            p,
            args.frame,
            args.env.exposure,
            None,
        ));
    }
    load_env(path, &args.env).and_then(|i| compute(i, args.frame, args.env.exposure, gpu))
}

fn from_projection(
    input: EnvInput,
    p: sh9::projection::Projection,
    frame: Frame,
    exposure: f64,
    gpu: Option<&crate::cmd::coeffs_gpu::GpuContext>,
) -> CoeffsResult {
    let coeffs = sh9::frame::convert(&p.coeffs, Frame::Probe, frame);
    CoeffsResult {
        input,
        coeffs,
        frame,
        solid_angle_sum: p.solid_angle_sum,
        exposure,
        shaping: Default::default(),
        gpu: gpu.map(|g| g.json_field()),
        bands: 3,
        high: None,
    }
}

/// The JSON document of one result (schema sh9.coeffs/1).
pub fn document(r: &CoeffsResult) -> Map<String, Value> {
    use sh9::layout::Layout;
    let mut m = output::convention_fields(r.frame);
    m.insert("input".into(), json!(r.input.name));
    m.insert("layout".into(), json!(r.input.layout.kind().name()));
    m.insert("width".into(), json!(r.input.image.width));
    m.insert("height".into(), json!(r.input.image.height));
    m.insert("exposure".into(), json!(r.exposure));
    m.insert("solid_angle_sum".into(), json!(r.solid_angle_sum));
    m.insert("coefficients".into(), output::coeffs_json(&r.coeffs));
    m.insert(
        "irradiance_matrices".into(),
        output::matrices_json(&r.coeffs),
    );
    m.insert("warnings".into(), json!(r.input.warnings));
    if let Some(g) = &r.gpu {
        m.insert("gpu".into(), g.clone());
    }
    crate::cmd::export::extend_document(&mut m, &r.shaping);
    crate::cmd::bands::extend_document(&mut m, r.bands, r.high.as_ref());
    m
}

/// The paper-style table of one result.
pub fn table(r: &CoeffsResult) -> String {
    use sh9::layout::Layout;
    use std::fmt::Write as _;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{}  {} {}x{}  frame {}  raw L_lm (input radiance x sr)",
        r.input.name,
        r.input.layout.kind().name(),
        r.input.image.width,
        r.input.image.height,
        r.frame.name()
    );
    s.push_str(&output::coeffs_table(&r.coeffs));
    let _ = writeln!(s, "{:>6} {:>12} {:>12} {:>12}", "", "R", "G", "B");
    for (name, c) in crate::cmd::bands::table_rows(&r.coeffs, r.high.as_ref()) {
        let _ = writeln!(s, "{name:>6} {:>12.6} {:>12.6} {:>12.6}", c[0], c[1], c[2]);
    }
    let _ = writeln!(
        s,
        "Irradiance matrices (E(n) = n^T M n, n = (x, y, z, 1), RH2001 eq. 12):"
    );
    for (ch, m) in ["R", "G", "B"].iter().zip(sh9::matrices(&r.coeffs).iter()) {
        for (k, row) in m.iter().enumerate() {
            let lead = if k == 0 { *ch } else { " " };
            let _ = writeln!(
                s,
                "  {lead} [{:>11.6} {:>11.6} {:>11.6} {:>11.6}]",
                row[0], row[1], row[2], row[3]
            );
        }
    }
    let _ = write!(
        s,
        "solid angle sum {:.9} (4 pi = {:.9})",
        r.solid_angle_sum,
        4.0 * std::f64::consts::PI
    );
    if let Some(a) = r.gpu.as_ref().and_then(|g| g["adapter"].as_str()) {
        let _ = write!(s, "\nprojected on the GPU: {a}");
    }
    let extra = crate::cmd::export::table_lines(&r.shaping);
    if !extra.is_empty() {
        let _ = write!(s, "\n{}", extra.trim_end());
    }
    s
}

/// Adds the N-band coefficients for `--bands N` (N != 3).
fn with_bands(mut r: CoeffsResult, args: &CoeffsArgs) -> Result<CoeffsResult> {
    r.bands = args.bands;
    if args.bands != 3 {
        let rot = crate::cmd::export::rotation(&args.shape)?.map(|(m, _)| m);
        let high =
            crate::cmd::bands::project(&r.input, r.frame, args.bands, &r.coeffs, &r.shaping, rot)?;
        r.high = Some(high);
    }
    Ok(r)
}

/// Image files under `dir`, sorted, recursively.
fn walk(dir: &Path, out: &mut Vec<PathBuf>) -> Result<()> {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| CliError::runtime(format!("{}: cannot list directory: {e}", dir.display())))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            walk(&p, out)?;
        } else if sh9_io::Format::from_extension(&p).is_some() {
            out.push(p);
        }
    }
    Ok(())
}

pub fn run(args: CoeffsArgs) -> Result<()> {
    let args = crate::cmd::export::resolve_format(args)?;
    crate::cmd::bands::check_format(args.bands, crate::cmd::export::export_name(&args.shape))?;
    let mut inputs: Vec<Option<PathBuf>> = Vec::new();
    if args.files.is_empty() {
        inputs.push(None);
    }
    for f in &args.files {
        if args.jsonl && f.is_dir() && args.env.faces.is_none() {
            let mut found = Vec::new();
            walk(f, &mut found)?;
            inputs.extend(found.into_iter().map(Some));
        } else {
            inputs.push(Some(f.clone()));
        }
    }
    if args.env.faces.is_some() && !args.files.is_empty() {
        return Err(CliError::usage("give either FILE... or --faces, not both"));
    }
    let show =
        args.progress || (inputs.len() > 1 && std::io::IsTerminal::is_terminal(&std::io::stderr()));
    let gpu = if args.gpu {
        Some(crate::cmd::coeffs_gpu::GpuContext::open(
            args.adapter.as_deref(),
        )?)
    } else {
        None
    };
    let bar = crate::progress::bar(inputs.len() as u64, "projecting", show);
    let results: Vec<Result<CoeffsResult>> = inputs
        .par_iter()
        .map(|p| {
            let r = load_and_compute(p.as_deref(), &args, gpu.as_ref())
                .and_then(|r| crate::cmd::export::shape_result(r, &args.shape))
                .and_then(|r| with_bands(r, &args));
            bar.inc(1);
            r
        })
        .collect();
    bar.finish_and_clear();

    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    let mut failed = 0usize;
    let mut first_err = None;
    let mut docs = Vec::new();
    for (p, r) in inputs.iter().zip(results) {
        match r {
            Ok(r) => {
                for w in &r.input.warnings {
                    eprintln!("warning: {w}");
                }
                if let Some(w) = crate::cmd::export::ringing_warning(&r.input.name, &r.shaping) {
                    eprintln!("warning: {w}");
                }
                if let Some(text) = crate::cmd::export::export_of(&r, &args.shape) {
                    let _ = write!(out, "{text}");
                    continue;
                }
                if args.jsonl {
                    let _ = writeln!(out, "{}", Value::Object(document(&r)));
                } else if args.json {
                    docs.push(Value::Object(document(&r)));
                } else {
                    if failed + docs.len() > 0 || !docs.is_empty() {
                        let _ = writeln!(out);
                    }
                    let _ = writeln!(out, "{}", table(&r));
                    docs.push(Value::Null);
                }
            }
            Err(e) => {
                failed += 1;
                let name = p
                    .as_ref()
                    .map(|p| p.display().to_string())
                    .unwrap_or_else(crate::input::embedded_name);
                if args.jsonl {
                    let _ = writeln!(
                        out,
                        "{}",
                        json!({"schema": output::SCHEMA, "input": name, "error": e.to_string()})
                    );
                }
                // A single input's error is printed once, by main.
                if inputs.len() > 1 {
                    eprintln!("error: {e}");
                }
                if first_err.is_none() {
                    first_err = Some(e);
                }
            }
        }
    }
    // A single input that failed leaves stdout empty (no `[]`).
    if args.json && !(inputs.len() == 1 && failed == 1) {
        let v = if docs.len() == 1 && inputs.len() == 1 {
            docs.pop().unwrap()
        } else {
            Value::Array(docs)
        };
        let _ = writeln!(
            out,
            "{}",
            serde_json::to_string_pretty(&v).unwrap_or_default()
        );
    }
    let _ = out.flush();
    match first_err {
        None => Ok(()),
        Some(e) if inputs.len() == 1 => Err(e),
        Some(_) => Err(CliError::Runtime(format!(
            "{failed} of {} inputs failed",
            inputs.len()
        ))),
    }
}
