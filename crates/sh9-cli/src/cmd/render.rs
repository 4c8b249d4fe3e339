//! `sh9 render`: a mesh or built-in shape lit by nine coefficients on the
//! GPU (RH2001's quadratic form per pixel, crates/sh9-render).

use crate::error::{CliError, Result};
use crate::input::{load_env, parse_layout, EnvArgs, EnvInput};
use clap::Args;
use sh9::layout::LayoutKind;
use sh9::ShCoeffs;
use sh9_render::{
    AdapterChoice, Background, EnvMap, Gpu, GpuOptions, Lighting, OrbitCamera, RenderSettings,
    Renderer, Shape, ToneMap,
};
use std::path::{Path, PathBuf};
use std::sync::Arc;

const EXAMPLES: &str = "Examples:
  sh9 render --env grace_probe.hdr --mesh model.glb -o out.png
  sh9 render --shape sphere -o sphere.png        # the embedded default map
  sh9 render --coeffs c.json --shape spheres --background '#202020' -o row.png
  sh9 render --only --set L00=0.5 --set L20=-0.2 --shape sphere -o l20.png
  sh9 render --env sky.exr --set L21=0.5,0.2,0.1 --mesh bunny.obj \\
      --yaw 30 --pitch 10 -o b.png
  sh9 render --env probe.hdr --rotate-env 90,0,0 --mesh truck.glb \\
      --tonemap aces -o t.png
  # spot.obj faces -Z in its file: --turn 180 shows its face
  sh9 render --mesh spot.obj --texture spot.png --env probe.hdr --turn 180 \\
      -o spot.png
  # linear float, transparent background:
  sh9 render --env probe.hdr --mesh m.glb --background transparent -o m.exr
  sh9 render --adapter list     # GPUs (and Mesa lavapipe/llvmpipe)
  # 60 frames, the environment turning, relit on the GPU (f_0000.png ...):
  sh9 render --env sky.hdr --mesh spot.obj --frames 60 -o f.png
  sh9 render --env sky.hdr --frames 30 --animate sun --sun-size 3 -o s.png

Lighting: coefficients of --env (projected), of --coeffs (a `sh9 coeffs --json`
file), or zero with --only; --set changes single coefficients on top, then
--rotate-env turns the lighting and the environment background together.
Without --env, --coeffs or --only the embedded default map is used.

Frame: a mesh is drawn in its own axes, glTF's (+Y up, its front facing +Z;
OBJ files are read the same, nothing is flipped). The default camera
(--yaw 0 --pitch 0) looks at the front, down -Z, towards the map's centre:
the scene's X, Y, Z are the probe's x, y, -z, so behind the object is the
centre of the map with +x to the right (as the file shows it), a latlong's
seam is behind the camera, and the side facing the camera is lit from -z.
--turn turns the mesh instead of the camera, for assets that face -Z.
--rotate-env, --animate rotate and --sun-dir act in the probe frame, as
`sh9 coeffs --rotate` (positive yaw turns the map's centre towards +x, to the
right). The coefficients and exports are not affected.";

#[derive(Args, Debug)]
#[command(before_help = EXAMPLES)]
pub struct RenderArgs {
    /// Environment map (any layout): its coefficients light the scene and
    /// it is the default background.
    #[arg(long, value_name = "FILE")]
    pub env: Option<PathBuf>,

    /// Layout of --env (default: detected from the aspect ratio; square =
    /// angular probe).
    #[arg(long, value_name = "LAYOUT", value_parser = parse_layout, requires = "env")]
    pub layout: Option<LayoutKind>,

    /// Replace NaN/Inf pixels of --env by 0 instead of refusing it.
    #[arg(long, requires = "env")]
    pub sanitize: bool,

    /// Refuse an --env image with more pixels than this, before decoding it.
    #[arg(long, value_name = "N", default_value_t = sh9_io::MAX_PIXELS as u64,
          value_parser = clap::value_parser!(u64).range(1..))]
    pub max_pixels: u64,

    /// Coefficients JSON written by `sh9 coeffs --json` (fields
    /// `coefficients`, 9 x 3, and `frame`), instead of projecting --env.
    #[arg(long, value_name = "JSON", conflicts_with = "only")]
    pub coeffs: Option<PathBuf>,

    /// Start from all-zero coefficients (then --set).
    #[arg(long)]
    pub only: bool,

    /// Set one coefficient: NAME=V (grey) or NAME=R,G,B, NAME one of L00
    /// L1-1 L10 L11 L2-2 L2-1 L20 L21 L22 (raw L_lm). Repeatable.
    #[arg(long = "set", value_name = "NAME=V", value_parser = parse_set, allow_hyphen_values = true)]
    pub set: Vec<(usize, [f64; 3])>,

    /// Rotate the environment (lighting and background together):
    /// yaw,pitch,roll in degrees about +y, then +x, then +z (fixed axes, as
    /// `sh9 coeffs --rotate`).
    #[arg(long, value_name = "Y,P,R", allow_hyphen_values = true)]
    pub rotate_env: Option<String>,

    /// Scene file: Wavefront .obj (+ .mtl), glTF .gltf or .glb.
    #[arg(long, value_name = "FILE", conflicts_with = "shape")]
    pub mesh: Option<PathBuf>,

    /// Built-in scene: sphere (default) or spheres (a row of five).
    #[arg(long, value_name = "SHAPE", value_parser = parse_shape)]
    pub shape: Option<Shape>,

    /// Base colour texture for materials without one (an OBJ without MTL).
    #[arg(long, value_name = "IMAGE", requires = "mesh")]
    pub texture: Option<PathBuf>,

    #[command(flatten)]
    pub mesh_limits: super::mesh_args::MeshArgs,

    /// Turn the mesh (or shape) about its +Y axis by DEG degrees before it
    /// is framed and lit (+ = its +Z towards +X), for an asset whose front
    /// is not +Z: spot.obj faces -Z, --turn 180 shows its face with the
    /// map's centre still behind it (--yaw 180 would show the seam).
    #[arg(
        long,
        value_name = "DEG",
        default_value_t = 0.0,
        allow_hyphen_values = true
    )]
    pub turn: f64,

    /// Camera orbit angle about +y in degrees (+ = camera moves towards +x).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub yaw: f64,

    /// Camera elevation in degrees, -90..90 (+ = looking down).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub pitch: f64,

    /// Camera distance from the scene centre (default: frames the scene).
    #[arg(long)]
    pub distance: Option<f64>,

    /// Vertical field of view in degrees.
    #[arg(long, default_value_t = 40.0)]
    pub fov: f64,

    /// Image size.
    #[arg(long, value_name = "WxH", default_value = "800x800", value_parser = parse_size)]
    pub size: (u32, u32),

    /// env (the environment map, rotated with the lighting), transparent,
    /// or a colour #rrggbb. Default: env when there is an environment map,
    /// else #404040.
    #[arg(long, value_name = "BG")]
    pub background: Option<String>,

    /// Exposure in stops (the radiance is multiplied by 2^EV).
    #[arg(
        long,
        default_value_t = 0.0,
        value_name = "EV",
        allow_hyphen_values = true
    )]
    pub exposure: f64,

    /// Tone map for PNG output: linear (clamp), reinhard, aces. EXR output
    /// is linear and never tone-mapped.
    #[arg(long, default_value = "linear", value_parser = parse_tonemap)]
    pub tonemap: ToneMap,

    /// GPU adapter: an index or a name substring from `--adapter list`, or
    /// `list` to print them and exit. Default: the best one.
    #[arg(long, value_name = "list|INDEX|NAME")]
    pub adapter: Option<String>,

    #[command(flatten)]
    pub anim: crate::cmd::render_anim::AnimArgs,

    /// Output image: .png (8-bit sRGB, tone-mapped) or .exr (linear float).
    #[arg(short, long, value_name = "FILE", required_unless_present = "adapter")]
    pub output: Option<PathBuf>,
}

fn parse_shape(s: &str) -> std::result::Result<Shape, String> {
    Shape::from_name(s).ok_or_else(|| format!("unknown shape '{s}' (expected sphere or spheres)"))
}

fn parse_tonemap(s: &str) -> std::result::Result<ToneMap, String> {
    sh9_render::tonemap::tonemap_from_name(s)
        .ok_or_else(|| format!("unknown tone map '{s}' (expected linear, reinhard or aces)"))
}

pub fn parse_size(s: &str) -> std::result::Result<(u32, u32), String> {
    let bad = || format!("size '{s}': expected WxH, e.g. 1920x1080, each 1..=16384");
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let w: u32 = w.trim().parse().map_err(|_| bad())?;
    let h: u32 = h.trim().parse().map_err(|_| bad())?;
    if !(1..=sh9_render::render::MAX_SIZE).contains(&w)
        || !(1..=sh9_render::render::MAX_SIZE).contains(&h)
    {
        return Err(bad());
    }
    Ok((w, h))
}

/// `NAME=V` or `NAME=R,G,B`.
pub fn parse_set(s: &str) -> std::result::Result<(usize, [f64; 3]), String> {
    let (name, vals) = s
        .split_once('=')
        .ok_or_else(|| format!("--set '{s}': expected NAME=V or NAME=R,G,B"))?;
    let i = sh9::basis::index_of_name(name.trim()).ok_or_else(|| {
        format!(
            "--set '{s}': unknown coefficient '{name}' (L00 L1-1 L10 L11 L2-2 L2-1 L20 L21 L22)"
        )
    })?;
    let v: Vec<f64> = vals
        .split(',')
        .map(|t| t.trim().parse::<f64>())
        .collect::<std::result::Result<_, _>>()
        .map_err(|_| format!("--set '{s}': values must be numbers"))?;
    if v.iter().any(|x| !x.is_finite()) {
        return Err(format!("--set '{s}': values must be finite"));
    }
    match v.as_slice() {
        [g] => Ok((i, [*g; 3])),
        [r, g, b] => Ok((i, [*r, *g, *b])),
        _ => Err(format!("--set '{s}': give 1 (grey) or 3 (R,G,B) values")),
    }
}

fn parse_rotation(s: &str) -> Result<sh9::frame::Mat3> {
    let v: Vec<f64> = s
        .split(',')
        .map(|t| t.trim().parse::<f64>())
        .collect::<std::result::Result<_, _>>()
        .map_err(|_| {
            CliError::usage(format!(
                "--rotate-env '{s}': expected yaw,pitch,roll in degrees"
            ))
        })?;
    match v.as_slice() {
        [y, p, r] if v.iter().all(|x| x.is_finite()) => {
            Ok(sh9::rotation::from_yaw_pitch_roll(*y, *p, *r))
        }
        _ => Err(CliError::usage(format!(
            "--rotate-env '{s}': expected three finite numbers yaw,pitch,roll"
        ))),
    }
}

/// A `--background` the renderer refused, worded with the CLI's flags.
fn background_usage(e: sh9_render::RenderError) -> CliError {
    match e {
        sh9_render::RenderError::BackgroundNeedsEnvironment => {
            CliError::usage("--background env needs an environment map (--env)")
        }
        other => CliError::usage(other),
    }
}

fn runtime(e: sh9_render::RenderError) -> CliError {
    CliError::runtime(e.to_string())
}

fn adapter_choice(a: &Option<String>) -> AdapterChoice {
    a.as_deref().map(AdapterChoice::parse).unwrap_or_default()
}

/// Prints the adapters, one per line, `INDEX: NAME [BACKEND, TYPE] (DRIVER)`.
fn list() -> Result<()> {
    let adapters = sh9_render::list_adapters();
    if adapters.is_empty() {
        return Err(runtime(sh9_render::RenderError::NoAdapter));
    }
    let text: String = adapters.iter().map(|a| format!("{a}\n")).collect();
    crate::stdout::write(&text)
}

fn load_env_map(path: &Option<PathBuf>, a: &RenderArgs) -> Result<EnvInput> {
    let args = EnvArgs {
        layout: a.layout,
        sanitize: a.sanitize,
        max_pixels: a.max_pixels,
        ..Default::default()
    };
    load_env(path.as_deref(), &args)
}

/// Everything `run` needs besides the GPU.
pub struct Prepared {
    pub coeffs: ShCoeffs,
    pub env: Option<EnvInput>,
    pub rotation: sh9::frame::Mat3,
}

/// Resolves the lighting: coefficients and the environment (if any).
pub fn prepare_lighting(a: &RenderArgs) -> Result<Prepared> {
    let wants_env_bg = a
        .background
        .as_deref()
        .is_some_and(|b| b.trim().eq_ignore_ascii_case("env"));
    // The embedded default map stands in when nothing names the lighting.
    let use_default = a.env.is_none() && a.coeffs.is_none() && !a.only;
    if wants_env_bg && a.env.is_none() && !use_default {
        return Err(CliError::usage("--background env needs --env FILE"));
    }
    let env = if a.env.is_some() || use_default {
        Some(load_env_map(&a.env, a)?)
    } else {
        None
    };
    let mut coeffs = if let Some(p) = &a.coeffs {
        let (c, warning) = crate::coeffs_input::read_nine_file(p, "sh9 render")?;
        if let Some(w) = warning {
            eprintln!("warning: {w}");
        }
        c
    } else if a.only {
        ShCoeffs::zero()
    } else {
        let e = env
            .as_ref()
            .expect("an environment is loaded when no --coeffs/--only");
        crate::output::project(e, 1.0)?
    };
    for (i, v) in &a.set {
        coeffs.c[*i] = *v;
    }
    let rotation = match &a.rotate_env {
        Some(s) => parse_rotation(s)?,
        None => sh9::frame::IDENTITY,
    };
    Ok(Prepared {
        coeffs,
        env,
        rotation,
    })
}

pub fn run(a: RenderArgs) -> Result<()> {
    if a.adapter
        .as_deref()
        .is_some_and(|s| s.trim().eq_ignore_ascii_case("list"))
    {
        return list();
    }
    let output = a
        .output
        .clone()
        .ok_or_else(|| CliError::usage("give the output image with -o FILE"))?;
    let kind = sh9_render::output_kind_for(&output).map_err(|e| CliError::usage(e.to_string()))?;
    // Before any work: -o must not be the map, the coefficients, the mesh
    // or the texture (issue 10); exit 2.
    let inputs: Vec<&Path> = [&a.env, &a.coeffs, &a.mesh, &a.texture]
        .into_iter()
        .filter_map(|p| p.as_deref())
        .collect();
    crate::input::refuse_output_onto(&output, &inputs)?;
    check_view_args(&a)?;

    let schedule = match a.anim.frames {
        Some(n) => Some(crate::cmd::render_anim::Schedule::new(&a.anim, n)?),
        None => None,
    };
    let lit = prepare_lighting(&a)?;
    let background = background_of(&a, environment_map(&lit)?)?;
    let scene = scene_of(&a, &output)?;

    let gpu = Gpu::new(&GpuOptions {
        adapter: adapter_choice(&a.adapter),
        backends: None,
    })
    .map_err(runtime)?;
    let adapter = gpu.info.clone();
    let renderer = Renderer::new(gpu).map_err(runtime)?;
    let uploaded = renderer.upload(&scene).map_err(runtime)?;

    let mut s = settings(&a, &lit, background, kind);
    if let (Some(schedule), Some(env)) = (&schedule, &lit.env) {
        let n = crate::cmd::render_anim::run(schedule, &renderer, &uploaded, &mut s, env, &output)?;
        eprintln!("wrote {n} frames {} on {adapter}", output.display());
        return Ok(());
    }
    let img = renderer.render(&uploaded, &s).map_err(runtime)?;
    img.save(&output).map_err(runtime)?;
    eprintln!(
        "wrote {} ({}x{}, {} triangles) on {}",
        output.display(),
        a.size.0,
        a.size.1,
        uploaded.triangles,
        adapter
    );
    Ok(())
}

/// The camera, exposure and background flags, checked before any work
/// (exit 2).
fn check_view_args(a: &RenderArgs) -> Result<()> {
    for (flag, v) in [
        ("--turn", a.turn),
        ("--yaw", a.yaw),
        ("--pitch", a.pitch),
        ("--exposure", a.exposure),
    ] {
        if !v.is_finite() {
            return Err(CliError::usage(format!("{flag} must be a finite number")));
        }
    }
    if !(-90.0..=90.0).contains(&a.pitch) {
        return Err(CliError::usage(format!(
            "--pitch {} is outside -90..90",
            a.pitch
        )));
    }
    if !(a.fov > 0.0 && a.fov < 180.0) {
        return Err(CliError::usage(format!(
            "--fov {} must be in (0, 180) degrees",
            a.fov
        )));
    }
    if let Some(d) = a.distance {
        if !(d.is_finite() && d > 0.0) {
            return Err(CliError::usage(format!("--distance {d} must be positive")));
        }
    }
    if a.exposure.abs() > 64.0 {
        return Err(CliError::usage(format!(
            "--exposure {} EV is out of range (-64..64)",
            a.exposure
        )));
    }
    // Check the background's spelling before any heavy work.
    if let Some(b) = &a.background {
        if !b.trim().eq_ignore_ascii_case("env") {
            Background::parse(b, None).map_err(background_usage)?;
        }
    }
    Ok(())
}

/// The loaded environment as the renderer's map (its warnings printed), if
/// there is one.
fn environment_map(lit: &Prepared) -> Result<Option<Arc<EnvMap>>> {
    let Some(e) = &lit.env else {
        return Ok(None);
    };
    for w in &e.warnings {
        eprintln!("warning: {w}");
    }
    let map = EnvMap::new(
        e.image.data.clone(),
        e.image.width,
        e.image.height,
        e.layout.clone(),
    )
    .map_err(runtime)?;
    Ok(Some(Arc::new(map)))
}

/// `--background`, or its default: the environment when there is one,
/// else grey.
fn background_of(a: &RenderArgs, env_map: Option<Arc<EnvMap>>) -> Result<Background> {
    Ok(match &a.background {
        Some(b) => Background::parse(b, env_map).map_err(background_usage)?,
        None => match env_map {
            Some(e) => Background::Environment(e),
            None => Background::Color([0x40, 0x40, 0x40]),
        },
    })
}

/// The mesh (its warnings printed, -o onto one of its textures refused) or
/// the built-in shape.
fn scene_of(a: &RenderArgs, output: &Path) -> Result<sh9_render::Scene> {
    let mut scene = match &a.mesh {
        Some(p) => sh9_render::load_scene_with(p, a.texture.as_deref(), &a.mesh_limits.limits())
            .map_err(super::mesh_args::mesh_error)?,
        None => a.shape.unwrap_or(Shape::Sphere).scene(),
    };
    if a.turn != 0.0 {
        scene.turn_about_y(a.turn);
    }
    for w in &scene.warnings {
        eprintln!("warning: {w}");
    }
    if let Some(m) = &a.mesh {
        // The textures the mesh names (relative to its folder), known only
        // now: -o onto one is refused before the GPU starts (exit 2).
        let dir = m.parent().unwrap_or(Path::new("."));
        let textures: Vec<PathBuf> = scene.textures.iter().map(|t| dir.join(&t.name)).collect();
        let refs: Vec<&Path> = textures.iter().map(PathBuf::as_path).collect();
        crate::input::refuse_output_onto(output, &refs)?;
    }
    Ok(scene)
}

/// The image's settings from the flags: size, lighting (rotated by
/// --rotate-env), camera, background, exposure, tone map, output kind.
fn settings(
    a: &RenderArgs,
    lit: &Prepared,
    background: Background,
    kind: sh9_render::OutputKind,
) -> RenderSettings {
    let mut s = RenderSettings::new(
        a.size.0,
        a.size.1,
        Lighting::rotated(&lit.coeffs, &lit.rotation),
    );
    s.camera = OrbitCamera {
        yaw_deg: a.yaw,
        pitch_deg: a.pitch,
        distance: a.distance,
        fov_deg: a.fov,
        target: None,
    };
    s.background = background;
    s.exposure = sh9_render::tonemap::exposure_from_ev(a.exposure as f32);
    s.tonemap = a.tonemap;
    s.output = kind;
    s
}

/// Renders one image with the given coefficients on an open renderer: what
/// `sh9 figures` shares with `sh9 render`.
pub fn render_coeffs(
    renderer: &Renderer,
    scene: &sh9_render::GpuScene,
    coeffs: &ShCoeffs,
    size: (u32, u32),
    camera: OrbitCamera,
    exposure: f32,
    background: Background,
) -> Result<sh9_render::RenderedImage> {
    let mut s = RenderSettings::new(size.0, size.1, Lighting::from_coeffs(coeffs));
    s.camera = camera;
    s.exposure = exposure;
    s.background = background;
    renderer.render(scene, &s).map_err(runtime)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser)]
    struct T {
        #[command(flatten)]
        a: RenderArgs,
    }

    fn args(v: &[&str]) -> RenderArgs {
        T::try_parse_from(std::iter::once("sh9-render").chain(v.iter().copied()))
            .unwrap()
            .a
    }

    /// Whether GPU tests can run: otherwise a SKIP line, or a failure with
    /// `SH9_REQUIRE_GPU=1` (sh9_testkit::gpu::skip).
    pub(crate) fn have_gpu() -> bool {
        let ok = !sh9_render::list_adapters().is_empty();
        if !ok {
            sh9_testkit::gpu::skip("no GPU adapter");
        }
        ok
    }

    #[test]
    fn sets() {
        assert_eq!(parse_set("L20=-0.2").unwrap(), (6, [-0.2; 3]));
        assert_eq!(parse_set("L21=0.5,0.2,0.1").unwrap(), (7, [0.5, 0.2, 0.1]));
        assert!(parse_set("L33=1").is_err());
        assert!(parse_set("L00=1,2").is_err());
        assert!(parse_set("L00").is_err());
        assert!(parse_set("L00=nan").is_err());
    }

    #[test]
    fn sizes() {
        assert_eq!(parse_size("1920x1080").unwrap(), (1920, 1080));
        assert!(parse_size("0x10").is_err());
        assert!(parse_size("10").is_err());
        assert!(parse_size("99999x10").is_err());
    }

    #[test]
    fn lighting_from_only_and_set() {
        let a = args(&[
            "--only",
            "--set",
            "L10=0.5",
            "--set",
            "L21=1,2,3",
            "-o",
            "x.png",
        ]);
        let p = prepare_lighting(&a).unwrap();
        assert!(p.env.is_none());
        assert_eq!(p.coeffs.c[2], [0.5; 3]);
        assert_eq!(p.coeffs.c[7], [1.0, 2.0, 3.0]);
        assert_eq!(p.coeffs.c[0], [0.0; 3]);
        // No lighting named: the embedded map, projected.
        let p = prepare_lighting(&args(&["-o", "x.png"])).unwrap();
        assert!(p.env.is_some() && p.coeffs.c[0][0] > 0.0);
    }

    #[test]
    fn usage_errors_exit_2_runtime_errors_exit_1() {
        let code = |v: &[&str]| run(args(v)).unwrap_err().exit_code();
        assert_eq!(code(&["--only", "-o", "x.jpg"]), 2);
        assert_eq!(code(&["--only", "--background", "env", "-o", "x.png"]), 2);
        assert_eq!(
            code(&["--only", "--background", "#12345", "-o", "x.png"]),
            2
        );
        assert_eq!(code(&["--only", "--rotate-env", "1,2", "-o", "x.png"]), 2);
        assert_eq!(code(&["--only", "--pitch", "95", "-o", "x.png"]), 2);
        assert_eq!(code(&["--only", "--turn", "nan", "-o", "x.png"]), 2);
        assert_eq!(
            code(&["--only", "--mesh", "/no/such/mesh.obj", "-o", "x.png"]),
            1
        );
        assert_eq!(code(&["--coeffs", "/no/such/c.json", "-o", "x.png"]), 1);
        assert!(T::try_parse_from(["r", "--set", "L99=1", "-o", "x.png"]).is_err());
        assert!(T::try_parse_from(["r", "--size", "10", "-o", "x.png"]).is_err());
        assert!(
            T::try_parse_from(["r", "--mesh", "a.obj", "--shape", "sphere", "-o", "x.png"])
                .is_err()
        );
    }

    #[test]
    fn renders_a_png_and_an_exr() {
        if !have_gpu() {
            return;
        }
        let dir = tempfile::tempdir().unwrap();
        let png = dir.path().join("s.png");
        let p = png.to_str().unwrap();
        run(args(&[
            "--only",
            "--set",
            "L00=1",
            "--size",
            "64x48",
            "--background",
            "#102030",
            "-o",
            p,
        ]))
        .unwrap();
        let img = sh9_io::load(&png).unwrap().image;
        assert_eq!((img.width, img.height), (64, 48));
        let exr = dir.path().join("s.exr");
        let e = exr.to_str().unwrap();
        run(args(&[
            "--shape",
            "spheres",
            "--rotate-env",
            "30,0,0",
            "--size",
            "64x32",
            "-o",
            e,
        ]))
        .unwrap();
        assert_eq!(sh9_io::load(&exr).unwrap().image.width, 64);
    }
}
