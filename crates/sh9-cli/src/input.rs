//! Loading an environment map for any subcommand: file, directory of six
//! faces, `--faces` list, or the embedded default; layout detection; the
//! NaN/Inf and negative-pixel policy.

use crate::error::{CliError, Result};
use clap::Args;
use sh9::layout::{EnvLayout, LayoutKind};
use sh9::ImageView;
use sh9_io::Image;
use std::path::{Path, PathBuf};

/// Flags shared by every command that reads an environment map.
#[derive(Args, Debug, Clone, Default)]
pub struct EnvArgs {
    #[arg(long, value_name = "LAYOUT", value_parser = parse_layout, help = layout_help())]
    pub layout: Option<LayoutKind>,

    /// Six cube faces in the order px nx py ny pz nz (OpenGL cube-map
    /// orientation), instead of FILE.
    #[arg(long, num_args = 6, value_name = "FACE")]
    pub faces: Option<Vec<PathBuf>>,

    /// Multiply the input radiance by this factor before anything else.
    #[arg(long, default_value_t = 1.0, value_name = "FACTOR")]
    pub exposure: f64,

    /// Replace NaN/Inf pixels by 0 and clamp negative ones to 0 (reported on
    /// stderr) instead of refusing the file.
    #[arg(long)]
    pub sanitize: bool,
}

pub fn parse_layout(s: &str) -> std::result::Result<LayoutKind, String> {
    s.parse::<LayoutKind>().map_err(|e| e.to_string())
}

/// The `--layout` help, from the core's one list of names and aliases.
pub fn layout_help() -> String {
    format!(
        "Layout of the input: {}. Default: detected from the aspect ratio (2:1 latlong, 3:4 vcross, 4:3 hcross, 1:6 stacked faces); a square image is taken as a Debevec angular probe unless `--layout mirrorball` is given.",
        LayoutKind::names_text()
    )
}

/// A loaded, validated environment map with its layout.
pub struct EnvInput {
    /// What to call it in messages and outputs (the path, or
    /// `embedded:royal_esplanade_1k.hdr`).
    pub name: String,
    pub image: Image,
    pub layout: EnvLayout,
    pub warnings: Vec<String>,
}

impl EnvInput {
    pub fn view(&self) -> ImageView<'_> {
        ImageView {
            width: self.image.width,
            height: self.image.height,
            data: &self.image.data,
        }
    }
}

/// Name under which the embedded default map appears.
pub fn embedded_name() -> String {
    format!("embedded:{}", sh9_io::embedded_default().0)
}

/// Loads the map named by `path` (or the embedded default when `None` and
/// no `--faces`), applies exposure and the pixel policy, picks the layout.
pub fn load_env(path: Option<&Path>, args: &EnvArgs) -> Result<EnvInput> {
    if !args.exposure.is_finite() || args.exposure <= 0.0 {
        return Err(CliError::usage(format!(
            "--exposure must be a positive number, got {}",
            args.exposure
        )));
    }
    let mut warnings = Vec::new();
    let (name, mut image, forced) = match (&args.faces, path) {
        (Some(_), Some(p)) => {
            return Err(CliError::usage(format!(
                "give either FILE ({}) or --faces, not both",
                p.display()
            )))
        }
        (Some(faces), None) => {
            let img = load_faces(faces, &mut warnings)?;
            (
                format!(
                    "faces:{}",
                    faces[0].parent().unwrap_or(Path::new(".")).display()
                ),
                img,
                Some(LayoutKind::Faces),
            )
        }
        (None, Some(p)) if p.is_dir() => {
            let faces = find_faces(p)?;
            let img = load_faces(&faces, &mut warnings)?;
            (p.display().to_string(), img, Some(LayoutKind::Faces))
        }
        (None, Some(p)) => {
            let loaded = sh9_io::load(p)?;
            warnings.extend(loaded.warnings);
            (p.display().to_string(), loaded.image, None)
        }
        (None, None) => {
            let (fname, bytes) = sh9_io::embedded_default();
            let loaded = sh9_io::load_bytes(bytes, fname)?;
            (embedded_name(), loaded.image, None)
        }
    };
    check_pixel_policy(&name, &mut image, args.sanitize, &mut warnings)?;
    if args.exposure != 1.0 {
        image.scale(args.exposure as f32);
    }
    let kind = match (args.layout, forced) {
        (Some(k), Some(f)) if k != f => {
            return Err(CliError::usage(format!(
                "{name}: six faces are layout 'faces', not '{}'",
                k.name()
            )))
        }
        (Some(k), _) => k,
        (None, Some(f)) => f,
        (None, None) => LayoutKind::detect(image.width, image.height, LayoutKind::Angular)
            .map_err(|e| {
                CliError::runtime(format!("{name}: {}", crate::error::core_message(&e)))
            })?,
    };
    let layout = cached_layout(kind, image.width, image.height)
        .map_err(|e| CliError::runtime(format!("{name}: {e}")))?;
    Ok(EnvInput {
        name,
        image,
        layout,
        warnings,
    })
}

/// Layouts by (kind, width, height), built once per process: a batch of
/// thousands of same-size maps pays for the disc layouts' exact solid angles
/// (about a second for a 1000x1000 angular probe on 2 cores) only once.
/// Clones share the tables.
fn cached_layout(
    kind: LayoutKind,
    w: usize,
    h: usize,
) -> std::result::Result<EnvLayout, sh9::Error> {
    use std::collections::HashMap;
    use std::sync::{Mutex, OnceLock};
    type Cache = Mutex<HashMap<(LayoutKind, usize, usize), EnvLayout>>;
    static CACHE: OnceLock<Cache> = OnceLock::new();
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    if let Some(l) = cache
        .lock()
        .ok()
        .and_then(|c| c.get(&(kind, w, h)).cloned())
    {
        return Ok(l);
    }
    let l = EnvLayout::new(kind, w, h)?;
    if let Ok(mut c) = cache.lock() {
        // Bounded: a directory of mixed sizes should not grow without limit.
        if c.len() >= 16 {
            c.clear();
        }
        c.insert((kind, w, h), l.clone());
    }
    Ok(l)
}

/// NaN/Inf pixels are refused (with their count and the first position)
/// unless `sanitize`; negative pixels are a warning, clamped with `sanitize`.
pub fn check_pixel_policy(
    name: &str,
    image: &mut Image,
    sanitize: bool,
    warnings: &mut Vec<String>,
) -> Result<()> {
    let report = sh9_io::check_pixels(image);
    if report.nonfinite > 0 && !sanitize {
        let (x, y) = report.first_nonfinite.unwrap_or((0, 0));
        return Err(CliError::runtime(format!(
            "{name}: {} pixel(s) are NaN or infinite, the first at x={x} y={y}; pass --sanitize to replace them with 0",
            report.nonfinite
        )));
    }
    if sanitize && !report.is_clean() {
        warnings.extend(sh9_io::sanitize(image).sanitize_notes(name));
    } else if report.negative > 0 {
        let (x, y) = report.first_negative.unwrap_or((0, 0));
        warnings.push(format!(
            "{name}: {} pixel(s) have negative values (first at x={x} y={y}); kept as they are, --sanitize clamps them to 0",
            report.negative
        ));
    }
    Ok(())
}

/// The six face files of a directory (sh9-io's rules: `px.*`, `nx.*`, ...).
fn find_faces(dir: &Path) -> Result<Vec<PathBuf>> {
    Ok(sh9_io::find_cube_faces(dir)?)
}

/// Six square faces of one size stacked px..nz top to bottom.
fn load_faces(paths: &[PathBuf], warnings: &mut Vec<String>) -> Result<Image> {
    let (img, w) = sh9_io::load_cube_faces(paths)?;
    warnings.extend(w);
    Ok(img)
}
