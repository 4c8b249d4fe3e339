//! `sh9 fit`: the nine lighting coefficients from an image of a diffuse
//! object of known shape (a grey ball, or any surface with a normal
//! buffer). The estimator is `sh9::fit`; this file reads the images and the
//! flags, and `fit_output` writes the result.

use crate::cmd::export::{parse_format, OutForm};
use crate::cmd::fit_output::{self, FitReport, Source};
use crate::error::{CliError, Result};
use clap::Args;
use sh9::fit::{
    self as core, Albedo, Circle, FitOptions, PixelPolicy, Robust, SphereCamera, Tikhonov,
};
use sh9::{ImageView, ShCoeffs};
use sh9_io::{Format, Image};
use std::path::{Path, PathBuf};

const EXAMPLES: &str = "Examples:
  sh9 fit --sphere ball.exr        # ball on black: circle found, orthographic
  sh9 fit --sphere plate.exr --circle 812,430,64 --fov 35 \\
      --albedo 0.18,0.18,0.18
  sh9 fit --sphere ball.png --robust --json   # 8-bit sRGB: 255 = clipped
  sh9 fit --radiance beauty.exr --normals n.exr --mask m.png \\
      --normals-space world
  sh9 fit --sphere ball.exr --format threejs  # straight to an engine
  sh9 fit --sphere ball.exr --figure fit.png  # input | re-rendered | error

Frame: for --sphere the probe frame as `sh9 render`'s default camera sees it
(x right and y up on the image, +z the direction the camera looks, so the
ball's visible side faces -z; a ball rendered by `sh9 render` fits back to
its lighting); for --normals the normals' frame.";

#[derive(Args, Debug)]
#[command(before_help = EXAMPLES)]
pub struct FitArgs {
    /// Image of a diffuse sphere (linear EXR/HDR/PFM, or 8-bit sRGB PNG/JPEG).
    #[arg(long, value_name = "IMAGE", conflicts_with_all = ["radiance", "normals"], required_unless_present = "radiance")]
    pub sphere: Option<PathBuf>,

    /// The ball's outline in pixels: centre x, centre y, radius (pixel
    /// (0,0) covers [0,1)x[0,1)). Default: from --mask, else the circle of
    /// the non-black pixels.
    #[arg(long, value_name = "X,Y,R", requires = "sphere")]
    pub circle: Option<String>,

    /// Perspective camera with this vertical field of view in degrees
    /// (optical axis through the image centre); default orthographic.
    #[arg(long, value_name = "DEG", requires = "sphere")]
    pub fov: Option<f64>,

    /// Pixels within this distance of the ball's outline are left out.
    #[arg(long, value_name = "PX", default_value_t = 1.0, requires = "sphere")]
    pub rim: f64,

    /// Radiance image of a surface with a normal buffer.
    #[arg(long, value_name = "IMAGE", requires = "normals")]
    pub radiance: Option<PathBuf>,

    /// Normal buffer (float image, signed unit normals; zero = no surface).
    #[arg(long, value_name = "IMAGE", requires = "radiance")]
    pub normals: Option<PathBuf>,

    /// Frame of the normal buffer, stated in the output: world or camera.
    #[arg(long, value_name = "SPACE", default_value = "world", value_parser = ["world", "camera"], requires = "normals")]
    pub normals_space: String,

    /// Mask image: pixels with any channel above 0.5 are used.
    #[arg(long, value_name = "IMAGE")]
    pub mask: Option<PathBuf>,

    /// Linear albedo of the surface, each in (0, 1]. Default: unknown, the
    /// coefficients are those of a white surface (divide by the albedo).
    #[arg(long, value_name = "R,G,B")]
    pub albedo: Option<String>,

    /// Robust fit (Huber, iteratively reweighted) against specular
    /// highlights and occluders.
    #[arg(long)]
    pub robust: bool,

    /// Huber threshold in robust standard deviations.
    #[arg(long, value_name = "K", default_value_t = 1.345, requires = "robust")]
    pub robust_k: f64,

    /// Tikhonov regularisation strength (dimensionless, relative to the
    /// mean squared singular value), toward zero or toward --prior.
    #[arg(long, value_name = "LAMBDA")]
    pub regularize: Option<f64>,

    /// Coefficients JSON (sh9.coeffs/1) to regularise toward.
    #[arg(long, value_name = "COEFFS.json", requires = "regularize")]
    pub prior: Option<PathBuf>,

    /// Pixels with a channel at or above this are clipped and left out.
    /// Default: 1.0 for 8/16-bit PNG/JPEG input, none for float images.
    #[arg(long, value_name = "V")]
    pub clip: Option<f64>,

    /// Pixels with every channel at or below this are left out.
    #[arg(
        long,
        value_name = "V",
        default_value_t = 0.0,
        allow_hyphen_values = true
    )]
    pub black: f64,

    /// Print the sh9.coeffs/1 JSON document with the fit's fields.
    #[arg(long)]
    pub json: bool,

    /// Output form: table, json, or an export format (as `sh9 coeffs --format`).
    #[arg(long, value_name = "F", value_parser = parse_format, conflicts_with = "json")]
    pub format: Option<OutForm>,

    /// Write a PNG: the input, the surface re-rendered from the fit, the error.
    #[arg(long, value_name = "PNG")]
    pub figure: Option<PathBuf>,
}

fn numbers<const N: usize>(flag: &str, s: &str) -> Result<[f64; N]> {
    let v: Vec<f64> = s.split(',').filter_map(|t| t.trim().parse().ok()).collect();
    if v.len() != N || s.split(',').count() != N || v.iter().any(|x| !x.is_finite()) {
        return Err(CliError::usage(format!(
            "--{flag} '{s}': expected {N} comma-separated finite numbers"
        )));
    }
    Ok(std::array::from_fn(|i| v[i]))
}

fn load(path: &Path, warnings: &mut Vec<String>) -> Result<(Image, Format)> {
    let l = sh9_io::load(path)?;
    warnings.extend(l.warnings);
    Ok((l.image, l.format))
}

fn view(img: &Image) -> ImageView<'_> {
    ImageView {
        width: img.width,
        height: img.height,
        data: &img.data,
    }
}

fn load_mask(path: &Path, w: usize, h: usize, warnings: &mut Vec<String>) -> Result<Vec<bool>> {
    let (m, _) = load(path, warnings)?;
    if (m.width, m.height) != (w, h) {
        return Err(CliError::runtime(format!(
            "{}: the mask is {}x{} but the image is {w}x{h}",
            path.display(),
            m.width,
            m.height
        )));
    }
    Ok(m.data
        .chunks_exact(3)
        .map(|p| p.iter().any(|&v| v > 0.5))
        .collect())
}

fn options(a: &FitArgs) -> Result<FitOptions> {
    let albedo = match &a.albedo {
        Some(s) => Albedo::Known(numbers::<3>("albedo", s)?),
        None => Albedo::Unknown,
    };
    let tikhonov = match a.regularize {
        None => None,
        Some(lambda) => {
            let prior = match &a.prior {
                None => ShCoeffs::zero(),
                Some(p) => {
                    let (c, warning) = crate::coeffs_input::read_nine_file(p, "the --prior")?;
                    if let Some(w) = warning {
                        eprintln!("warning: {w}");
                    }
                    c
                }
            };
            Some(Tikhonov { lambda, prior })
        }
    };
    let o = FitOptions {
        albedo,
        robust: a.robust.then_some(Robust { k: a.robust_k }),
        tikhonov,
        ..Default::default()
    };
    o.validate().map_err(|e| classify("", e))?;
    Ok(o)
}

/// The CLI flag of a core parameter name.
fn flag_of(name: &str) -> &str {
    match name {
        "robust k" => "robust-k",
        "lambda" => "regularize",
        other => other,
    }
}

/// A parameter error of the core becomes a usage error naming the flag;
/// anything else is about the input file.
fn classify(name: &str, e: core::FitError) -> CliError {
    match e {
        core::FitError::BadParameter { name: p, reason } => {
            CliError::usage(format!("--{}: {reason}", flag_of(p)))
        }
        e => CliError::runtime(format!("{name}: {e}")),
    }
}

/// The samples of `--sphere`: circle (given, from the mask, or from the
/// non-black pixels), camera, rim.
fn sphere_set(
    a: &FitArgs,
    name: &str,
    img: &Image,
    mask: Option<&[bool]>,
    policy: &PixelPolicy,
) -> Result<(core::SampleSet, Source)> {
    let circle = match &a.circle {
        Some(s) => {
            let [cx, cy, r] = numbers::<3>("circle", s)?;
            Circle { cx, cy, r }
        }
        None => mask
            .and_then(|m| core::circle_from_mask(m, img.width))
            .or_else(|| core::circle_from_image(&view(img), policy.black))
            .ok_or_else(|| {
                CliError::runtime(format!(
                    "{name}: no ball found (no pixel above the black level); give --circle X,Y,R"
                ))
            })?,
    };
    let camera = match a.fov {
        Some(f) => SphereCamera::Perspective { fov_y_deg: f },
        None => SphereCamera::Orthographic,
    };
    let geom = core::SphereGeometry::new(circle, camera, img.width, img.height)
        .map_err(|e| classify(name, e))?;
    let set = core::sphere_samples(&view(img), &geom, mask, a.rim, policy)
        .map_err(|e| classify(name, e))?;
    let source = Source::Sphere {
        circle,
        camera,
        rim: a.rim,
    };
    Ok((set, source))
}

/// The samples of `--radiance --normals`; errors about the normals name
/// the normal image.
fn buffer_set(
    a: &FitArgs,
    name: &str,
    img: &Image,
    mask: Option<&[bool]>,
    policy: &PixelPolicy,
    warnings: &mut Vec<String>,
) -> Result<(core::SampleSet, Source)> {
    let np = a
        .normals
        .as_ref()
        .expect("clap requires --normals with --radiance");
    let (normals, _) = load(np, warnings)?;
    let nname = np.display().to_string();
    let set =
        core::buffer_samples(&view(img), &view(&normals), mask, policy).map_err(|e| match e {
            core::FitError::NonUnitNormals { .. } | core::FitError::SizeMismatch { .. } => {
                classify(&nname, e)
            }
            e => classify(name, e),
        })?;
    let source = Source::Buffer {
        space: a.normals_space.clone(),
    };
    Ok((set, source))
}

fn check_figure(a: &FitArgs) -> Result<()> {
    if let Some(f) = &a.figure {
        if sh9_io::output_format(f)? != Format::Png {
            return Err(CliError::usage(format!(
                "--figure {}: the figure is a PNG; use a .png name",
                f.display()
            )));
        }
        sh9_io::check_writable(f)?;
    }
    Ok(())
}

pub fn run(a: FitArgs) -> Result<()> {
    let opts = options(&a)?;
    let form = match (a.json, a.format) {
        (true, _) => OutForm::Json,
        (false, f) => f.unwrap_or(OutForm::Table),
    };
    check_figure(&a)?;
    let mut warnings = Vec::new();
    let path = a.sphere.as_ref().or(a.radiance.as_ref()).ok_or_else(|| {
        CliError::usage("give --sphere IMAGE or --radiance IMAGE --normals IMAGE")
    })?;
    let name = path.display().to_string();
    let (img, format) = load(path, &mut warnings)?;
    let ldr = matches!(format, Format::Png | Format::Jpeg);
    if ldr {
        warnings.push(format!(
            "{name}: 8/16-bit sRGB input, linearised with the sRGB curve; values at 1.0 (255) are taken as clipped"
        ));
    }
    let policy = PixelPolicy {
        clip: a.clip.unwrap_or(if ldr { 1.0 } else { f64::INFINITY }),
        black: a.black,
    };
    let mask = match &a.mask {
        Some(p) => Some(load_mask(p, img.width, img.height, &mut warnings)?),
        None => None,
    };
    let (set, source) = if a.sphere.is_some() {
        sphere_set(&a, &name, &img, mask.as_deref(), &policy)?
    } else {
        buffer_set(&a, &name, &img, mask.as_deref(), &policy, &mut warnings)?
    };
    let fit = core::fit(&set.samples, &opts).map_err(|e| classify(&name, e))?;
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    let report = FitReport {
        name,
        img,
        set,
        fit,
        opts,
        source,
        policy,
        warnings,
    };
    if let Some(f) = &a.figure {
        let canvas = sh9_figure::fit_figure(&sh9_figure::FitFigure {
            name: &report.name,
            width: report.img.width,
            height: report.img.height,
            rgb: &report.img.data,
            samples: &report.set,
            fit: &report.fit,
            albedo: report.opts.albedo.values(),
        });
        sh9_io::save_rgba8_png(f, canvas.width, canvas.height, &canvas.rgba)?;
    }
    fit_output::print(&report, form)
}
