//! `sh9 export`, and the shaping flags `sh9 coeffs` shares with it:
//! `--format`, `--rotate*`, `--window*`, plus the `min_irradiance` report.

use crate::error::{CliError, Result};
use crate::num::{sig, signed_sig};
use crate::output;
use clap::Args;
use serde_json::{json, Map, Value};
use sh9::ringing::min_irradiance;
use sh9::sh::window::{self as shw, MinE};
use sh9::sh::ShN;
use sh9::window::{self, Window, Windowing};
use sh9::{Frame, ShCoeffs};
use sh9_export::Format;
use std::path::PathBuf;

const EXAMPLES: &str = "Examples:
  sh9 coeffs --json sky.hdr > sky.json
  sh9 export sky.json --format threejs     # SphericalHarmonics3.fromArray data
  sh9 export sky.hdr --format babylon      # a map: projected as sh9 coeffs does
  sh9 export sky.json --format glsl -o sh.glsl   # irradiance(n), values inline
  sh9 export sky.json --format filament --window auto
  sh9 export sky.json --format unity --rotate 90,0,0
  sh9 export sky.hdr --bands 9 --format json   # 81 coefficients per channel";

/// Flags that shape the coefficients and choose the output form.
#[derive(Args, Debug, Clone, Default)]
pub struct ShapeArgs {
    /// Output form: table, json (sh9.coeffs/1), glsl, hlsl, wgsl, threejs,
    /// babylon, filament, unity, gltf, matrix. Each states its frame, sign
    /// convention and scale (docs/conventions.md). The engine forms
    /// (threejs, babylon, filament, unity) use the engine's frame; the others
    /// use --frame.
    #[arg(long, value_name = "F", value_parser = parse_format)]
    pub format: Option<OutForm>,

    /// Rotate the lighting: yaw,pitch,roll in degrees, in sh9's probe frame
    /// (x right, y up, +z = image centre): yaw about +y, then pitch about +x,
    /// then roll about +z, fixed axes, positive = counter-clockwise looking
    /// from the axis's positive end (yaw +90 moves the image centre to the
    /// column a quarter turn to its right).
    #[arg(long, value_name = "Y,P,R", allow_hyphen_values = true, conflicts_with_all = ["rotate_matrix", "rotate_quat"])]
    pub rotate: Option<String>,

    /// Rotate by a 3x3 rotation matrix (9 numbers, row-major, probe frame,
    /// d' = R d); must be orthogonal with determinant +1.
    #[arg(
        long,
        value_name = "M00,..,M22",
        allow_hyphen_values = true,
        conflicts_with = "rotate_quat"
    )]
    pub rotate_matrix: Option<String>,

    /// Rotate by a unit quaternion x,y,z,w (glTF / three.js order), probe frame.
    #[arg(long, value_name = "X,Y,Z,W", allow_hyphen_values = true)]
    pub rotate_quat: Option<String>,

    /// Window the bands against ringing: hann, lanczos, sinc4, or auto (the
    /// mildest of the three, each at its largest cutoff with E(n) >= 0).
    #[arg(long, value_name = "W")]
    pub window: Option<String>,

    /// Window cutoff in bands (> 0; larger = milder), or auto (the largest
    /// cutoff with E(n) >= 0 everywhere). Default auto.
    #[arg(
        long,
        value_name = "C|auto",
        requires = "window",
        allow_hyphen_values = true
    )]
    pub window_cutoff: Option<String>,
}

/// What `--format` names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OutForm {
    Table,
    Json,
    Export(Format),
}

pub fn parse_format(s: &str) -> std::result::Result<OutForm, String> {
    match s.to_ascii_lowercase().as_str() {
        "table" => Ok(OutForm::Table),
        "json" => Ok(OutForm::Json),
        other => Format::from_name(other).map(OutForm::Export).ok_or_else(|| {
            format!("unknown format '{s}' (expected table, json, glsl, hlsl, wgsl, threejs, babylon, filament, unity, gltf or matrix)")
        }),
    }
}

fn numbers<const N: usize>(flag: &str, s: &str) -> Result<[f64; N]> {
    let v: Vec<f64> = s
        .split(',')
        .map(|t| t.trim().parse::<f64>())
        .collect::<std::result::Result<_, _>>()
        .map_err(|_| {
            CliError::usage(format!(
                "--{flag} '{s}': expected {N} comma-separated finite numbers"
            ))
        })?;
    if v.len() != N || v.iter().any(|x| !x.is_finite()) {
        return Err(CliError::usage(format!(
            "--{flag} '{s}': expected {N} comma-separated finite numbers"
        )));
    }
    Ok(std::array::from_fn(|i| v[i]))
}

/// The rotation the flags ask for (probe frame), if any.
pub fn rotation(a: &ShapeArgs) -> Result<Option<(sh9::frame::Mat3, String)>> {
    use sh9::rotation as rot;
    if let Some(s) = &a.rotate {
        let [y, p, r] = numbers::<3>("rotate", s)?;
        return Ok(Some((rot::from_yaw_pitch_roll(y, p, r), format!("rotated yaw {y} pitch {p} roll {r} degrees (probe frame, yaw about +y then pitch about +x then roll about +z, fixed axes)"))));
    }
    if let Some(s) = &a.rotate_matrix {
        let m = numbers::<9>("rotate-matrix", s)?;
        let r =
            rot::from_matrix(m).map_err(|e| CliError::usage(format!("--rotate-matrix: {e}")))?;
        return Ok(Some((
            r,
            format!("rotated by the matrix {s} (probe frame, d' = R d)"),
        )));
    }
    if let Some(s) = &a.rotate_quat {
        let q = numbers::<4>("rotate-quat", s)?;
        let r =
            rot::from_quaternion(q).map_err(|e| CliError::usage(format!("--rotate-quat: {e}")))?;
        return Ok(Some((
            r,
            format!("rotated by the quaternion x,y,z,w = {s} (probe frame)"),
        )));
    }
    Ok(None)
}

/// What a window did.
#[derive(Clone, Debug)]
pub struct WindowReport {
    pub family: Window,
    /// `None`: auto found E(n) >= 0 without a window.
    pub cutoff: Option<f64>,
    pub auto: bool,
    pub change: window::Change,
    /// The worst channel minimum before the window.
    pub min_before: f64,
}

/// Everything `sh9 coeffs` reports beyond the coefficients.
#[derive(Clone, Debug, Default)]
pub struct Shaping {
    pub notes: Vec<String>,
    pub window: Option<WindowReport>,
    /// Min of E(n) per channel, direction in the output frame: exact up to
    /// four bands, sampled from five on (`sh9::sh::window`).
    pub min: Option<MinE>,
}

/// The exact minimum of the nine coefficients' E, as a [`MinE`].
pub fn min_nine(c: &ShCoeffs) -> MinE {
    MinE {
        channels: min_irradiance(c),
        exact: true,
    }
}

/// The window the flags ask for.
enum WindowAsk {
    /// A family at a given cutoff.
    Fixed(Window, f64),
    /// The mildest cutoff with E >= 0, of one family or the best of several.
    Auto(Vec<Window>),
}

fn window_ask(a: &ShapeArgs) -> Result<Option<WindowAsk>> {
    let Some(w) = &a.window else {
        return Ok(None);
    };
    let cutoff = match a.window_cutoff.as_deref().map(|s| s.to_ascii_lowercase()) {
        None => None,
        Some(s) if s == "auto" => None,
        Some(s) => match s.parse::<f64>() {
            Ok(v) if v.is_finite() && v > 0.0 => Some(v),
            _ => {
                return Err(CliError::usage(format!(
                    "--window-cutoff '{s}': expected a positive number or auto"
                )))
            }
        },
    };
    if w.eq_ignore_ascii_case("auto") {
        if cutoff.is_some() {
            return Err(CliError::usage(
                "--window auto chooses the cutoff itself; drop --window-cutoff or name a window",
            ));
        }
        return Ok(Some(WindowAsk::Auto(Window::ALL.to_vec())));
    }
    let f = Window::from_name(w).ok_or_else(|| {
        CliError::usage(format!(
            "--window '{w}': expected hann, lanczos, sinc4 or auto"
        ))
    })?;
    Ok(Some(match cutoff {
        Some(c) => WindowAsk::Fixed(f, c),
        None => WindowAsk::Auto(vec![f]),
    }))
}

fn window_note(report: &WindowReport) -> String {
    match report.cutoff {
        Some(c) => format!(
            "windowed: {} cutoff {}{}; energy of E changed {} (relative), max |dE| {} ({} of max E)",
            report.family.name(),
            sig(c, 6),
            if report.auto { " (auto: largest cutoff with E >= 0)" } else { "" },
            signed_sig(report.change.energy_rel, 3),
            sig(report.change.max_abs_diff, 6),
            sig(report.change.max_rel_diff, 3)
        ),
        None => "window auto: E(n) >= 0 already, no window applied".into(),
    }
}

/// Applies rotation then window to probe-frame coefficients.
pub fn shape(c: &ShCoeffs, a: &ShapeArgs) -> Result<(ShCoeffs, Shaping)> {
    let mut out = *c;
    let mut sh = Shaping::default();
    if let Some((r, note)) = rotation(a)? {
        out = sh9::rotation::rotate(&out, &r);
        sh.notes.push(note);
    }
    let out = apply_window(out, a, &mut sh)?;
    Ok((out, sh))
}

/// [`shape`] for any number of bands: three bands are [`shape`] itself
/// (bit for bit); others rotate by `sh9::sh::rotate` and window with the
/// minimum of E of all N bands (`sh9::sh::window`: exact up to four bands,
/// sampled from five on).
pub fn shape_bands(c: &ShN, a: &ShapeArgs) -> Result<(ShN, Shaping)> {
    if c.bands() == 3 {
        let (out, sh) = shape(&c.nine(), a)?;
        return Ok((ShN::from_nine(&out), sh));
    }
    let mut out = c.clone();
    let mut sh = Shaping::default();
    if let Some((r, note)) = rotation(a)? {
        out = sh9::sh::rotate::rotate(&out, &r);
        sh.notes.push(note);
    }
    let out = apply_window(out, a, &mut sh)?;
    Ok((out, sh))
}

/// The window the flags ask for, on nine coefficients or N bands alike
/// (`sh9::window::Windowing`), with its report and note in `sh`.
fn apply_window<T: Windowing>(before: T, a: &ShapeArgs, sh: &mut Shaping) -> Result<T> {
    let Some(ask) = window_ask(a)? else {
        return Ok(before);
    };
    let min_before = before.worst_min_irradiance();
    let (out, report) = match ask {
        WindowAsk::Fixed(f, cut) => {
            let out = before.windowed(f, cut);
            let change = out.change_from(&before);
            let report = WindowReport {
                family: f,
                cutoff: Some(cut),
                auto: false,
                change,
                min_before,
            };
            (out, report)
        }
        WindowAsk::Auto(families) => {
            let r = before.auto_windowed(&families).map_err(CliError::runtime)?;
            let report = WindowReport {
                family: r.family,
                cutoff: r.cutoff,
                auto: true,
                change: r.change,
                min_before,
            };
            (r.coeffs, report)
        }
    };
    sh.notes.push(window_note(&report));
    sh.window = Some(report);
    Ok(out)
}

/// `min_irradiance` of a document; `bands` says which E it is the minimum of.
fn min_json(m: &MinE, bands: usize) -> Value {
    let ch = ["R", "G", "B"];
    let per: Map<String, Value> = m
        .channels
        .iter()
        .zip(ch)
        .map(|(x, c)| (c.to_string(), json!({"value": x.value, "direction": x.dir})))
        .collect();
    let description = match (bands, m.exact) {
        (3, _) => "exact minimum over the unit sphere of E(n) per channel (trust-region solution of the 4x4 quadratic form, not sampled), direction in this document's frame".to_string(),
        (_, true) => format!("exact minimum over the unit sphere of E(n) of all {bands} bands per channel (A_3 = 0, so E is the 4x4 quadratic form of the first nine; trust-region solution, not sampled), direction in this document's frame"),
        (_, false) => format!("minimum of E(n) of all {bands} bands per channel found by sampling {} Fibonacci-sphere normals and refining by local search: a value E reaches (an upper bound of the true minimum, which has no closed form beyond l = 4), direction in this document's frame", shw::SAMPLES),
    };
    let mut v = json!({
        "description": description,
        "channels": per,
        "negative": m.worst() < 0.0,
    });
    // Three bands keep the document they always had (always exact).
    if bands != 3 {
        v["exact"] = json!(m.exact);
    }
    v
}

/// Adds `min_irradiance` (and the window report) to a coefficients
/// document of `bands` bands.
pub fn extend_document(m: &mut Map<String, Value>, sh: &Shaping, bands: usize) {
    if let Some(min) = &sh.min {
        m.insert("min_irradiance".into(), min_json(min, bands));
    }
    if let Some(w) = &sh.window {
        m.insert(
            "window".into(),
            json!({
                "family": w.family.name(),
                "cutoff": w.cutoff,
                "auto": w.auto,
                "min_irradiance_before": w.min_before,
                "energy_change_relative": w.change.energy_rel,
                "max_abs_difference": w.change.max_abs_diff,
                "max_relative_difference": w.change.max_rel_diff,
            }),
        );
    }
    if !sh.notes.is_empty() {
        m.insert("notes".into(), json!(sh.notes));
    }
}

/// Lines for the table output.
pub fn table_lines(sh: &Shaping) -> String {
    use std::fmt::Write as _;
    let mut s = String::new();
    if let Some(min) = &sh.min {
        for (x, c) in min.channels.iter().zip(["R", "G", "B"]) {
            let _ = writeln!(
                s,
                "min_irradiance {c} {:>12.6} at ({:.4}, {:.4}, {:.4}){}",
                x.value,
                x.dir[0],
                x.dir[1],
                x.dir[2],
                if x.value < 0.0 {
                    "  NEGATIVE (ringing)"
                } else {
                    ""
                }
            );
        }
    }
    for n in &sh.notes {
        let _ = writeln!(s, "{n}");
    }
    s
}

/// The warning printed on stderr when E(n) < 0 somewhere.
pub fn ringing_warning(name: &str, sh: &Shaping) -> Option<String> {
    let min = sh.min.as_ref()?;
    let w = min.worst();
    (w < 0.0).then(|| {
        format!("{name}: irradiance goes negative (min E = {w:.6}) on the side away from the brightest light (ringing); --window auto removes it")
    })
}

/// The text of an export of probe-frame coefficients.
pub fn export_text(
    f: Format,
    name: &str,
    probe: &ShCoeffs,
    frame: Frame,
    notes: Vec<String>,
) -> String {
    sh9_export::export(
        f,
        &sh9_export::Source {
            name,
            coeffs: *probe,
            frame,
            notes,
        },
    )
}

/// `sh9 export COEFFS.json|MAP --format F`.
#[derive(Args, Debug)]
#[command(before_help = EXAMPLES)]
pub struct ExportArgs {
    /// A coefficients document written by `sh9 coeffs --json` (sh9.coeffs/1),
    /// or an environment map (or a directory of six faces), projected first
    /// as `sh9 coeffs` does.
    #[arg(value_name = "COEFFS.json|MAP")]
    pub input: PathBuf,

    #[command(flatten)]
    pub env: crate::input::EnvArgs,

    #[command(flatten)]
    pub shape: ShapeArgs,

    /// Number of SH bands N (1 to 32). A map: projected onto N bands
    /// (default 3). A JSON: its own count (the `bands` field), or fewer
    /// (its first N bands). Engine formats hold nine values: N <= 3.
    #[arg(long, value_name = "N", value_parser = crate::cmd::bands::parse_bands)]
    pub bands: Option<usize>,

    /// Frame for glsl, hlsl, wgsl, gltf, matrix, json and table: probe or threejs.
    #[arg(long, default_value = "probe", value_parser = crate::cmd::coeffs::parse_frame)]
    pub frame: Frame,

    /// Write to this file (atomically) instead of standard output.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

pub fn run(a: ExportArgs) -> Result<()> {
    let input = crate::coeffs_input::load_coeffs(Some(&a.input), &a.env, a.bands)?;
    for w in &input.warnings {
        eprintln!("warning: {w}");
    }
    let name = input.name;
    let body = if input.coeffs.bands() == 3 {
        nine_body(&a, &name, &input.coeffs.nine())?
    } else {
        bands_body(&a, &name, &input.coeffs)?
    };
    match &a.output {
        Some(p) => sh9_io::write_atomic(p, |w| {
            w.write_all(body.as_bytes())
                .map_err(|e| sh9_io::IoError::Write {
                    file: p.display().to_string(),
                    reason: e.to_string(),
                })
        })?,
        None => crate::stdout::write(&body)?,
    }
    Ok(())
}

/// The output of nine probe-frame coefficients (the export as it has
/// always been).
fn nine_body(a: &ExportArgs, name: &str, probe: &ShCoeffs) -> Result<String> {
    let (shaped, mut sh) = shape(probe, &a.shape)?;
    let in_frame = sh9::frame::convert(&shaped, Frame::Probe, a.frame);
    sh.min = Some(min_nine(&in_frame));
    if let Some(w) = ringing_warning(name, &sh) {
        eprintln!("warning: {w}");
    }
    let rows = crate::cmd::bands::table_rows(&in_frame, None);
    Ok(match a.shape.format.unwrap_or(OutForm::Json) {
        OutForm::Export(f) => export_text(f, name, &shaped, a.frame, sh.notes.clone()),
        form => {
            let mut m = output::convention_fields(a.frame);
            m.insert("input".into(), json!(name));
            m.insert("coefficients".into(), output::coeffs_json(&in_frame));
            m.insert(
                "irradiance_matrices".into(),
                output::matrices_json(&in_frame),
            );
            extend_document(&mut m, &sh, 3);
            document_text(form, m, &rows, &sh)
        }
    })
}

/// The output of N != 3 bands (probe frame): engine formats hold nine
/// values, so they take only N < 3 (zero-padded, exact); the JSON and the
/// table carry every band.
fn bands_body(a: &ExportArgs, name: &str, probe: &ShN) -> Result<String> {
    let bands = probe.bands();
    if let Some(f) = export_name(&a.shape).filter(|_| bands > 3) {
        return Err(CliError::usage(format!(
            "--format {f} holds nine coefficients (bands l <= 2) and {name} has {bands} bands; pass --bands 3 to export its first nine, or use --format json or table"
        )));
    }
    let (shaped, mut sh) = shape_bands(probe, &a.shape)?;
    let in_frame = sh9::sh::rotate::convert_frame(&shaped, Frame::Probe, a.frame);
    sh.min = Some(shw::min_irradiance(&in_frame));
    if let Some(w) = ringing_warning(name, &sh) {
        eprintln!("warning: {w}");
    }
    let nine = in_frame.nine();
    let rows = crate::cmd::bands::table_rows(&nine, Some(&in_frame));
    Ok(match a.shape.format.unwrap_or(OutForm::Json) {
        OutForm::Export(f) => export_text(f, name, &shaped.nine(), a.frame, sh.notes.clone()),
        form => {
            let mut m = output::convention_fields(a.frame);
            m.insert("input".into(), json!(name));
            m.insert("irradiance_matrices".into(), output::matrices_json(&nine));
            extend_document(&mut m, &sh, bands);
            crate::cmd::bands::extend_document(&mut m, bands, Some(&in_frame));
            document_text(form, m, &rows, &sh)
        }
    })
}

/// The JSON document, or the table of `rows` with the shaping lines.
fn document_text(
    form: OutForm,
    m: Map<String, Value>,
    rows: &[(String, [f64; 3])],
    sh: &Shaping,
) -> String {
    if form == OutForm::Table {
        let mut s = String::new();
        for (n, c) in rows {
            s.push_str(&format!(
                "{n:>6} {:>12.6} {:>12.6} {:>12.6}\n",
                c[0], c[1], c[2]
            ));
        }
        s.push_str(&table_lines(sh));
        s
    } else {
        serde_json::to_string_pretty(&Value::Object(m)).unwrap_or_default() + "\n"
    }
}

// ---- hooks used by `sh9 coeffs` (crate::cmd::coeffs) ----

/// Applies the shaping flags to a projected result: rotation and window in
/// the probe frame, then back to the result's frame, and the exact minimum.
pub fn shape_result(
    mut r: crate::cmd::coeffs::CoeffsResult,
    a: &ShapeArgs,
) -> Result<crate::cmd::coeffs::CoeffsResult> {
    let probe = sh9::frame::convert(&r.coeffs, r.frame, Frame::Probe);
    let (shaped, mut sh) = shape(&probe, a).map_err(|e| match e {
        CliError::Runtime(m) => CliError::Runtime(format!("{}: {m}", r.input.name)),
        u => u,
    })?;
    r.coeffs = sh9::frame::convert(&shaped, Frame::Probe, r.frame);
    sh.min = Some(min_nine(&r.coeffs));
    r.shaping = sh;
    Ok(r)
}

/// `--format json|table` become the existing flags; an export format needs
/// exactly one input and no --jsonl.
pub fn resolve_format(
    mut a: crate::cmd::coeffs::CoeffsArgs,
) -> Result<crate::cmd::coeffs::CoeffsArgs> {
    match a.shape.format {
        Some(OutForm::Json) => a.json = true,
        Some(OutForm::Table) if a.json || a.jsonl => {
            return Err(CliError::usage(
                "--format table conflicts with --json/--jsonl",
            ))
        }
        Some(OutForm::Export(f)) => {
            if a.json || a.jsonl {
                return Err(CliError::usage(format!(
                    "--format {} conflicts with --json/--jsonl",
                    f.name()
                )));
            }
            if a.files.len() > 1 {
                return Err(CliError::usage(format!(
                    "--format {} exports one map at a time (got {} files)",
                    f.name(),
                    a.files.len()
                )));
            }
        }
        _ => {}
    }
    Ok(a)
}

/// The name of the engine format `--format` names, if it names one.
pub fn export_name(a: &ShapeArgs) -> Option<&'static str> {
    match a.format {
        Some(OutForm::Export(f)) => Some(f.name()),
        _ => None,
    }
}

/// The export text of a result when `--format` names an export format.
pub fn export_of(r: &crate::cmd::coeffs::CoeffsResult, a: &ShapeArgs) -> Option<String> {
    match a.format {
        Some(OutForm::Export(f)) => {
            let probe = sh9::frame::convert(&r.coeffs, r.frame, Frame::Probe);
            Some(export_text(
                f,
                &r.input.name,
                &probe,
                r.frame,
                r.shaping.notes.clone(),
            ))
        }
        _ => None,
    }
}
