//! `sh9 eval`: E(n) (or the radiance reconstruction) of a coefficients
//! document (any number of bands) or an environment map at given
//! directions, for scripts and tests.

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
  printf '0 1 0\\n1 0 0\\n' | sh9 eval sky.json   # directions from stdin
  sh9 eval sky.hdr --bands 9 --quantity reconstruction --dir 0,1,0";

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Quantity {
    /// E(n) = sum A_l L_lm Y_lm(n), the irradiance at a surface with normal n.
    Irradiance,
    /// L(d) = sum L_lm Y_lm(d), the environment as the bands reconstruct it (alias radiance).
    // `radiance` is this quantity's old name here, kept for scripts; in `sh9
    // irradiance` the same word means E/pi (README, Conventions).
    #[value(alias = "radiance")]
    Reconstruction,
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

    /// Number of SH bands N (1 to 32): irradiance with the exact A_l of
    /// every l, reconstruction sum L_lm Y_lm. A map: projected onto N bands
    /// (default 3). A JSON: its own count (`bands`), or fewer (its first N).
    #[arg(long, value_name = "N", value_parser = crate::cmd::bands::parse_bands)]
    pub bands: Option<usize>,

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
    let input = crate::coeffs_input::load_coeffs(a.input.as_deref(), &a.env, a.bands)?;
    for w in &input.warnings {
        eprintln!("warning: {w}");
    }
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
    // Three bands: the nine-term sums, as `sh9 eval` always evaluated them.
    // Others: the basis by recurrence with the exact A_l of every l.
    let nine = (input.coeffs.bands() == 3)
        .then(|| sh9::frame::convert(&input.coeffs.nine(), Frame::Probe, a.frame));
    let c = sh9::sh::rotate::convert_frame(&input.coeffs, Frame::Probe, a.frame);
    let e = sh9::sh::irradiance::irradiance_coeffs(&c);
    let ev = std::cell::RefCell::new(sh9::sh::irradiance::Evaluator::new(c.bands()));
    let eval = |d: [f64; 3]| match (a.quantity, &nine) {
        (Quantity::Irradiance, Some(n)) => sh9::irradiance(n, d),
        (Quantity::Reconstruction, Some(n)) => n.radiance(d),
        (Quantity::Irradiance, None) => ev.borrow_mut().eval(&e, d),
        (Quantity::Reconstruction, None) => ev.borrow_mut().eval(&c, d),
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
