//! `sh9 coeffs`: the nine RGB lighting coefficients of environment maps.

use crate::error::{CliError, Result};
use crate::input::{load_env, EnvArgs, EnvInput};
use crate::output;
use clap::Args;
use serde_json::{json, Map, Value};
use sh9::{Frame, ShCoeffs};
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
    /// the nine-coefficient values; the irradiance matrices are those of
    /// l <= 2; the minimum of E and --window auto use all N bands (exact
    /// up to N = 4, sampled from N = 5 on); engine formats take N <= 3.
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
    from_projection(input, p, frame, exposure, gpu)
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
        return from_projection(input, p, args.frame, args.env.exposure, None);
    }
    load_env(path, &args.env).and_then(|i| compute(i, args.frame, args.env.exposure, gpu))
}

fn from_projection(
    input: EnvInput,
    p: sh9::projection::Projection,
    frame: Frame,
    exposure: f64,
    gpu: Option<&crate::cmd::coeffs_gpu::GpuContext>,
) -> Result<CoeffsResult> {
    // Every coefficient output starts here: none is non-finite (issue 10).
    output::check_coeffs(&input.name, &p.coeffs, exposure)?;
    let coeffs = sh9::frame::convert(&p.coeffs, Frame::Probe, frame);
    Ok(CoeffsResult {
        input,
        coeffs,
        frame,
        solid_angle_sum: p.solid_angle_sum,
        exposure,
        shaping: Default::default(),
        gpu: gpu.map(|g| g.json_field()),
        bands: 3,
        high: None,
    })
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
    crate::cmd::export::extend_document(&mut m, &r.shaping, r.bands);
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
    let rows = crate::cmd::bands::table_rows(&r.coeffs, r.high.as_ref());
    s.push_str(&output::rows_table(&rows, &r.coeffs));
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

/// One entry of a batch, in output order.
enum Job {
    /// A map to load: a path, or the embedded default.
    Load(Option<PathBuf>),
    /// An entry of a walk that cannot be read (a FIFO named `x.hdr`): an
    /// error line, and the batch goes on.
    Refused(String, String),
    /// A folder reached again through a link: a warning, no line.
    Note(String),
}

/// The jobs the command line names: with `--jsonl` each directory is
/// walked by `sh9_io::walk_maps` (the one walk: sorted, no folder twice, a
/// faces folder as one map, special files refused).
fn jobs(args: &CoeffsArgs) -> Vec<Job> {
    let mut jobs = Vec::new();
    if args.files.is_empty() {
        jobs.push(Job::Load(None));
    }
    for f in &args.files {
        if !(args.jsonl && f.is_dir() && args.env.faces.is_none()) {
            jobs.push(Job::Load(Some(f.clone())));
            continue;
        }
        for item in sh9_io::walk_maps(f) {
            jobs.push(match item {
                sh9_io::WalkItem::Refused(p, e) => {
                    Job::Refused(p.display().to_string(), CliError::from(e).to_string())
                }
                sh9_io::WalkItem::Revisited { path, first } => Job::Note(format!(
                    "{}: skipped, the folder {} reached again through a link",
                    path.display(),
                    first.display()
                )),
                other => match other.input() {
                    Some(p) => Job::Load(Some(p.to_path_buf())),
                    None => continue,
                },
            });
        }
    }
    jobs
}

/// What one input gives, formatted: small, so many can wait for their turn.
enum Body {
    /// Written as is (an export, a JSON line, a table).
    Text(String),
    /// An element of the `--json` array.
    Doc(Value),
    /// A table (blank line between tables).
    Table(String),
}

struct Done {
    warnings: Vec<String>,
    body: Body,
}

/// The whole work of one input: load, project, shape, format. The image is
/// dropped here, so only the text waits for its turn.
fn process(
    p: Option<&Path>,
    args: &CoeffsArgs,
    gpu: Option<&crate::cmd::coeffs_gpu::GpuContext>,
) -> Result<Done> {
    let r = load_and_compute(p, args, gpu).and_then(|r| match args.bands {
        3 => crate::cmd::export::shape_result(r, &args.shape),
        n => crate::cmd::bands::with_bands(r, &args.shape, n),
    })?;
    let mut warnings = r.input.warnings.clone();
    warnings.extend(crate::cmd::export::ringing_warning(
        &r.input.name,
        &r.shaping,
    ));
    let body = if let Some(text) = crate::cmd::export::export_of(&r, &args.shape) {
        Body::Text(text)
    } else if args.jsonl {
        Body::Text(format!("{}\n", Value::Object(document(&r))))
    } else if args.json {
        Body::Doc(Value::Object(document(&r)))
    } else {
        Body::Table(table(&r))
    };
    Ok(Done { warnings, body })
}

/// Writes the results in order as they come, and counts the failures.
struct Sink {
    jsonl: bool,
    json: bool,
    inputs: usize,
    written: usize,
    failed: usize,
    first_err: Option<CliError>,
    docs: Vec<Value>,
}

impl Sink {
    fn emit(&mut self, name: &str, r: Result<Done>) -> Result<()> {
        let done = match r {
            Ok(d) => d,
            Err(e) => return self.fail(name, e),
        };
        for w in &done.warnings {
            eprintln!("warning: {w}");
        }
        match done.body {
            Body::Text(t) => crate::stdout::write(&t)?,
            Body::Doc(v) => self.docs.push(v),
            Body::Table(t) => {
                let sep = if self.written + self.failed > 0 {
                    "\n"
                } else {
                    ""
                };
                crate::stdout::write(&format!("{sep}{t}\n"))?;
            }
        }
        self.written += 1;
        Ok(())
    }

    fn fail(&mut self, name: &str, e: CliError) -> Result<()> {
        self.failed += 1;
        if self.jsonl {
            let line = json!({"schema": output::SCHEMA, "input": name, "error": e.to_string()});
            crate::stdout::line(&line.to_string())?;
        }
        // A single input's error is printed once, by main.
        if self.inputs > 1 {
            eprintln!("error: {e}");
        }
        self.first_err.get_or_insert(e);
        Ok(())
    }

    fn finish(mut self) -> Result<()> {
        // A single input that failed leaves stdout empty (no `[]`).
        if self.json && !(self.inputs == 1 && self.failed == 1) {
            let v = if self.docs.len() == 1 && self.inputs == 1 {
                self.docs.pop().unwrap_or_default()
            } else {
                Value::Array(std::mem::take(&mut self.docs))
            };
            crate::stdout::line(&serde_json::to_string_pretty(&v).unwrap_or_default())?;
        }
        match self.first_err {
            None => Ok(()),
            Some(e) if self.inputs == 1 => Err(e),
            Some(_) => Err(CliError::Runtime(format!(
                "{} of {} inputs failed",
                self.failed, self.inputs
            ))),
        }
    }
}

fn job_name(j: &Job) -> String {
    match j {
        Job::Load(Some(p)) => p.display().to_string(),
        Job::Load(None) => crate::input::embedded_name(),
        Job::Refused(n, _) | Job::Note(n) => n.clone(),
    }
}

pub fn run(args: CoeffsArgs) -> Result<()> {
    let args = crate::cmd::export::resolve_format(args)?;
    crate::cmd::bands::check_format(args.bands, crate::cmd::export::export_name(&args.shape))?;
    if args.gpu && args.bands != 3 {
        return Err(CliError::usage(format!(
            "--gpu projects the nine coefficients (bands l <= 2); --bands {} runs on the CPU (drop --gpu)",
            args.bands
        )));
    }
    if args.env.faces.is_some() && !args.files.is_empty() {
        return Err(CliError::usage("give either FILE... or --faces, not both"));
    }
    let jobs = jobs(&args);
    let inputs = jobs.iter().filter(|j| !matches!(j, Job::Note(_))).count();
    let show =
        args.progress || (inputs > 1 && std::io::IsTerminal::is_terminal(&std::io::stderr()));
    let gpu = if args.gpu {
        Some(crate::cmd::coeffs_gpu::GpuContext::open(
            args.adapter.as_deref(),
        )?)
    } else {
        None
    };
    let bar = crate::progress::bar(inputs as u64, "projecting", show);
    let mut sink = Sink {
        jsonl: args.jsonl,
        json: args.json,
        inputs,
        written: 0,
        failed: 0,
        first_err: None,
        docs: Vec::new(),
    };
    let work = |j: &Job| match j {
        Job::Load(p) => Some(process(p.as_deref(), &args, gpu.as_ref())),
        Job::Refused(_, e) => Some(Err(CliError::runtime(e))),
        Job::Note(_) => None,
    };
    let panicked = |i: usize| {
        Some(Err(CliError::runtime(format!(
            "{}: internal error (a bug in sh9; please report it)",
            job_name(&jobs[i])
        ))))
    };
    let mut k = 0usize;
    let streamed =
        crate::batch::ordered_parallel(&jobs, rayon::current_num_threads(), work, panicked, |r| {
            let j = &jobs[k];
            k += 1;
            match r {
                None => {
                    eprintln!("warning: {}", job_name(j));
                    Ok(())
                }
                Some(r) => {
                    bar.inc(1);
                    sink.emit(&job_name(j), r)
                }
            }
        });
    bar.finish_and_clear();
    streamed?;
    sink.finish()
}
