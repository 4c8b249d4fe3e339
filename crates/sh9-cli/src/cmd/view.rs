//! `sh9 view`: the browser viewer, served from the binary on loopback.
//!
//! The page (web/, built into web/dist/ by scripts/setup.d/40-web.sh) is
//! embedded at compile time by build.rs (`$OUT_DIR/web_assets.rs`); a build
//! without web/dist still compiles and `sh9 view` then says how to build the
//! page. The HTTP server is [`crate::server`] (its bounds and checks are
//! documented there); it binds 127.0.0.1 only.
//! `sh9 view FILE` also serves FILE's bytes at the fixed URL `/api/probe`
//! (its name in the `X-Sh9-Name` header), which the page loads at start.
//! FILE is decoded and held to the pixel policy first, as the page holds a
//! dropped file: NaN/Inf pixels are refused unless `--sanitize` (then the
//! sanitized map is served, as PFM), negative pixels are a warning.

use crate::error::{CliError, Result};
use crate::server::{serve, Limits, Site};
use clap::Args;
use std::io::Write;
use std::net::{Ipv4Addr, TcpListener, TcpStream};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;

mod assets {
    include!(concat!(env!("OUT_DIR"), "/web_assets.rs"));
}

const EXAMPLES: &str = "Examples:
  sh9 view                          # the viewer with the embedded default map
  sh9 view probe.hdr --open         # open the browser with probe.hdr loaded
  sh9 view --port 8099 sky.exr      # a fixed port (default: a free one)";

#[derive(Args, Debug)]
#[command(before_help = EXAMPLES)]
pub struct ViewArgs {
    /// Environment map the page loads at start (served at /api/probe);
    /// without it the page shows the embedded default map.
    #[arg(value_name = "FILE")]
    pub file: Option<PathBuf>,

    /// TCP port on 127.0.0.1 (default: a free port chosen by the system).
    #[arg(long)]
    pub port: Option<u16>,

    /// Open the page in the default browser (xdg-open).
    #[arg(long)]
    pub open: bool,

    /// Replace NaN/Inf pixels of FILE by 0 and clamp negative ones to 0
    /// (reported on stderr) instead of refusing it; the page's "replace
    /// NaN/Inf" box does the same for a dropped file.
    #[arg(long, requires = "file")]
    pub sanitize: bool,
}

/// FILE's name and the bytes to serve for it, after the pixel policy.
fn load_probe(p: &Path, sanitize: bool) -> Result<(String, Vec<u8>)> {
    let shown = p.display().to_string();
    let meta = std::fs::metadata(p).map_err(|e| sh9_io::IoError::from_read(&shown, &e))?;
    if !meta.is_file() {
        return Err(CliError::runtime(format!(
            "{shown}: not a regular file (sh9 view serves one image file)"
        )));
    }
    let bytes = std::fs::read(p).map_err(|e| sh9_io::IoError::from_read(&shown, &e))?;
    // Decode once here so a bad file fails now, with the CLI's message.
    let mut image = sh9_io::load_bytes(&bytes, &shown)?.image;
    let dirty = !sh9_io::check_pixels(&image).is_clean();
    let policy = if sanitize {
        sh9_io::PixelPolicy::Sanitize
    } else {
        sh9_io::PixelPolicy::Refuse
    };
    let mut warnings = Vec::new();
    sh9_io::env::apply_pixel_policy(&shown, &mut image, policy, &mut warnings)?;
    for w in &warnings {
        eprintln!("warning: {}", crate::input::warning_text(w));
    }
    let name = p
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "probe".into());
    if sanitize && dirty {
        // Serve what was sanitized, losslessly (PFM is float32).
        let pfm = sh9_io::encode(
            &image,
            sh9_io::Format::Pfm,
            &sh9_io::SaveOptions::default(),
            &shown,
        )?;
        return Ok((format!("{name}.sanitized.pfm"), pfm));
    }
    Ok((name, bytes))
}

pub fn run(args: ViewArgs) -> Result<()> {
    // The map first: a bad file is the user's first problem to hear about.
    let probe = match &args.file {
        None => None,
        Some(p) => Some(load_probe(p, args.sanitize)?),
    };
    if assets::FILES.is_empty() {
        return Err(CliError::runtime(
            "the viewer page is not built into this binary: run `bash scripts/setup.d/40-web.sh` (needs node and npm; it builds web/dist), then rebuild sh9 (`cargo build -p sh9-cli`)",
        ));
    }
    let listener =
        TcpListener::bind((Ipv4Addr::LOCALHOST, args.port.unwrap_or(0))).map_err(|e| {
            CliError::runtime(format!(
                "cannot listen on 127.0.0.1:{}: {e}",
                args.port.unwrap_or(0)
            ))
        })?;
    let addr = listener
        .local_addr()
        .map_err(|e| CliError::runtime(e.to_string()))?;
    let url = format!("http://{addr}/");
    println!("sh9 view: serving {url}  (Ctrl-C to stop)");
    let _ = std::io::stdout().flush();
    let stop = Arc::new(AtomicBool::new(false));
    {
        let stop = stop.clone();
        ctrlc::set_handler(move || {
            stop.store(true, Ordering::SeqCst);
            // Wake the blocking accept() so the loop sees the flag.
            let _ = TcpStream::connect_timeout(&addr, Duration::from_millis(200));
        })
        .map_err(|e| CliError::runtime(format!("cannot install the Ctrl-C handler: {e}")))?;
    }
    if args.open {
        open_browser(&url);
    }
    let site = Arc::new(Site {
        files: assets::FILES,
        probe,
        limits: Limits::default(),
    });
    serve(listener, site, stop);
    eprintln!("sh9 view: stopped");
    Ok(())
}

fn open_browser(url: &str) {
    match std::process::Command::new("xdg-open")
        .arg(url)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
    {
        Ok(_) => {}
        Err(e) => eprintln!("sh9 view: could not run xdg-open ({e}); open {url} yourself"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 4x2 PFM with one NaN pixel, and one negative.
    fn nan_pfm(dir: &Path) -> PathBuf {
        let mut img = sh9_io::Image::new(4, 2);
        img.data.fill(0.5);
        img.data[0] = f32::NAN;
        img.data[5] = -1.0;
        let bytes = sh9_io::encode(
            &img,
            sh9_io::Format::Pfm,
            &sh9_io::SaveOptions::default(),
            "t",
        )
        .unwrap();
        let p = dir.join("nan.pfm");
        std::fs::write(&p, bytes).unwrap();
        p
    }

    #[test]
    fn file_with_nan_is_refused_as_a_dropped_file_is() {
        let dir = tempfile::tempdir().unwrap();
        let p = nan_pfm(dir.path());
        let e = load_probe(&p, false).unwrap_err().to_string();
        assert!(
            e.contains("NaN or infinite") && e.contains("--sanitize"),
            "{e}"
        );
        assert!(e.starts_with(&p.display().to_string()), "{e}");
    }

    #[test]
    fn sanitized_file_is_served_as_the_sanitized_map() {
        let dir = tempfile::tempdir().unwrap();
        let p = nan_pfm(dir.path());
        let (name, bytes) = load_probe(&p, true).unwrap();
        assert_eq!(name, "nan.pfm.sanitized.pfm");
        let served = sh9_io::load_bytes(&bytes, &name).unwrap().image;
        // NaN became 0 and the negative sample was clamped to 0; the rest
        // is unchanged (PFM is float32, lossless).
        assert_eq!(served.data[0], 0.0);
        assert_eq!(served.data[5], 0.0);
        assert!(served.data.iter().all(|v| v.is_finite() && *v >= 0.0));
        assert_eq!(served.data[1], 0.5);
    }

    #[test]
    fn fifo_given_as_the_file_is_refused_at_once() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("pipe.hdr");
        assert!(std::process::Command::new("mkfifo")
            .arg(&p)
            .status()
            .unwrap()
            .success());
        let e = load_probe(&p, false).unwrap_err().to_string();
        assert!(e.contains("not a regular file"), "{e}");
    }
}
