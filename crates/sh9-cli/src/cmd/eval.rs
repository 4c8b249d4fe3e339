//! `sh9 eval`: E(n) (or the band-limited radiance) of a coefficients
//! document or an environment map at given directions, for scripts and tests.

use crate::error::{CliError, Result};
use crate::input::EnvArgs;
use clap::{Args, ValueEnum};
use serde_json::json;
use sh9::Frame;
use std::io::BufRead;
use std::path::PathBuf;

const EXAMPLES: &str = "Examples:
  sh9 eval sky.json --dir 0,1,0           # irradiance facing up (probe frame)
  sh9 eval grace_probe.hdr --dir 0,1,0    # a map: projected as sh9 coeffs does
  sh9 eval sky.json --dir 1,0,0 --dir 0,0,-1 --json
  sh9 eval sky.json --frame threejs --dir 0,1,0   # in three.js's frame
  printf '0 1 0\\n1 0 0\\n' | sh9 eval sky.json   # directions from stdin";

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Quantity {
    /// E(n), the irradiance at a surface with normal n (RH2001 eq. 8).
    Irradiance,
    /// L(d) = sum L_lm Y_lm(d), the order-2 band-limited radiance.
    Radiance,
}

#[derive(Args, Debug)]
#[command(before_help = EXAMPLES)]
pub struct EvalArgs {
    /// A coefficients document written by `sh9 coeffs --json` (sh9.coeffs/1),
    /// or an environment map (or a directory of six faces), projected first
    /// as `sh9 coeffs` does. None: the embedded default map.
    #[arg(value_name = "COEFFS.json|MAP")]
    pub input: Option<PathBuf>,

    #[command(flatten)]
    pub env: EnvArgs,

    /// A direction x,y,z (normalised; repeatable). Without --dir, directions
    /// are read from standard input, one per line, as x y z or x,y,z.
    #[arg(long = "dir", value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub dirs: Vec<String>,

    /// Frame of the given directions: probe (default) or threejs.
    #[arg(long, default_value = "probe", value_parser = crate::cmd::coeffs::parse_frame)]
    pub frame: Frame,

    /// What to evaluate.
    #[arg(long, value_enum, default_value = "irradiance")]
    pub quantity: Quantity,

    /// Number of SH bands N of a map's projection (1 to 32, default 3):
    /// irradiance with the exact A_l of every l, radiance sum L_lm Y_lm.
    /// N != 3 needs a map (a coefficients JSON holds nine values).
    #[arg(long, default_value_t = 3, value_name = "N", value_parser = crate::cmd::bands::parse_bands)]
    pub bands: usize,

    /// Print a JSON array of {"dir": [x,y,z], "value": [r,g,b]} instead of lines.
    #[arg(long)]
    pub json: bool,
}

/// Parses "x,y,z" or "x y z" and normalises; `what` names it in errors.
pub fn parse_dir(s: &str, what: &str) -> Result<[f64; 3]> {
    let v: Vec<f64> = s
        .split(|c: char| c == ',' || c.is_whitespace())
        .filter(|t| !t.is_empty())
        .map(|t| t.parse::<f64>())
        .collect::<std::result::Result<_, _>>()
        .map_err(|_| CliError::usage(format!("{what} '{s}': expected three numbers x,y,z")))?;
    if v.len() != 3 || v.iter().any(|x| !x.is_finite()) {
        return Err(CliError::usage(format!(
            "{what} '{s}': expected three finite numbers x,y,z"
        )));
    }
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if n < 1e-12 {
        return Err(CliError::usage(format!(
            "{what} '{s}': the zero vector has no direction"
        )));
    }
    Ok([v[0] / n, v[1] / n, v[2] / n])
}

pub fn run(a: EvalArgs) -> Result<()> {
    let high = if a.bands != 3 {
        let (c, warnings) =
            crate::cmd::bands::map_coeffs(a.input.as_deref(), &a.env, a.bands, a.frame)?;
        for w in &warnings {
            eprintln!("warning: {w}");
        }
        Some(c)
    } else {
        None
    };
    let (c, warnings) = match &high {
        Some(h) => (h.nine(), Vec::new()),
        None => {
            let input = crate::coeffs_input::load_coeffs(a.input.as_deref(), &a.env)?;
            (input.coeffs, input.warnings)
        }
    };
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    let c = if high.is_some() {
        c
    } else {
        sh9::frame::convert(&c, Frame::Probe, a.frame)
    };
    let irr_high = high.as_ref().map(sh9::sh::irradiance::irradiance_coeffs);
    let ev = std::cell::RefCell::new(sh9::sh::irradiance::Evaluator::new(a.bands));
    let mut dirs = Vec::new();
    for s in &a.dirs {
        dirs.push(parse_dir(s, "--dir")?);
    }
    if a.dirs.is_empty() {
        for (k, line) in std::io::stdin().lock().lines().enumerate() {
            let line = line.map_err(|e| CliError::runtime(format!("stdin: {e}")))?;
            if line.trim().is_empty() || line.trim_start().starts_with('#') {
                continue;
            }
            dirs.push(parse_dir(&line, &format!("stdin line {}", k + 1))?);
        }
    }
    let eval = |d: [f64; 3]| match (a.quantity, &high, &irr_high) {
        (Quantity::Irradiance, _, Some(e)) => ev.borrow_mut().eval(e, d),
        (Quantity::Radiance, Some(h), _) => ev.borrow_mut().eval(h, d),
        (Quantity::Irradiance, _, _) => sh9::irradiance(&c, d),
        (Quantity::Radiance, _, _) => c.radiance(d),
    };
    let mut text = String::new();
    if a.json {
        let v: Vec<_> = dirs
            .iter()
            .map(|d| json!({"dir": d, "value": eval(*d)}))
            .collect();
        text = serde_json::to_string(&v).unwrap_or_default() + "\n";
    } else {
        for d in &dirs {
            let e = eval(*d);
            // The shortest decimal that reads back as the same f64 (Rust's
            // Display): exact for scripts, short for people (README).
            text += &format!("{} {} {}\n", e[0], e[1], e[2]);
        }
    }
    crate::stdout::write(&text)
}
