//! `sh9 figures DIR`: RH2001's Figures 3-6 — a sphere lit by one hand-set
//! coefficient each, rendered on the GPU and captioned in the image.

use crate::cmd::render::render_coeffs;
use crate::error::{CliError, Result};
use clap::Args;
use sh9_render::{
    AdapterChoice, Background, Gpu, GpuOptions, ImageData, OrbitCamera, Renderer, Shape,
};
use std::fmt::Write as _;
use std::path::PathBuf;

const EXAMPLES: &str = "Examples:
  sh9 figures figs/        # fig3_L00.png .. fig6_L22.png and figs/README.md
  sh9 figures --size 1024 figs/";

/// The four figures: number, coefficient, value.
pub const FIGURES: [(u32, &str, f64); 4] = [
    (3, "L00", 0.5),
    (4, "L10", 0.05),
    (5, "L20", -0.2),
    (6, "L22", -0.06),
];

#[derive(Args, Debug)]
#[command(before_help = EXAMPLES)]
pub struct FiguresArgs {
    /// Directory to write the figures into (created if missing).
    #[arg(value_name = "DIR")]
    pub dir: PathBuf,

    /// Side of each (square) sphere image in pixels; the caption strip is
    /// added below.
    #[arg(long, default_value_t = 512, value_parser = clap::value_parser!(u32).range(64..=4096))]
    pub size: u32,

    /// GPU adapter (index or name substring, see `sh9 render --adapter list`).
    #[arg(long, value_name = "INDEX|NAME")]
    pub adapter: Option<String>,
}

/// `(l, m)` of a coefficient name.
fn lm(name: &str) -> (i32, i32) {
    let i = sh9::basis::index_of_name(name).expect("known coefficient");
    sh9::basis::LM[i]
}

/// Largest irradiance over the sphere (Fibonacci sampling), for exposure.
fn max_irradiance(c: &sh9::ShCoeffs) -> f64 {
    sh9::quadrature::fibonacci_sphere(20000)
        .into_iter()
        .map(|d| sh9::irradiance::irradiance(c, d)[0])
        .fold(0.0, f64::max)
}

pub fn run(a: FiguresArgs) -> Result<()> {
    std::fs::create_dir_all(&a.dir).map_err(|e| {
        CliError::runtime(format!("{}: cannot create directory: {e}", a.dir.display()))
    })?;
    let gpu = Gpu::new(&GpuOptions {
        adapter: a
            .adapter
            .as_deref()
            .map(AdapterChoice::parse)
            .unwrap_or_default(),
        backends: None,
    })
    .map_err(|e| CliError::runtime(e.to_string()))?;
    let adapter = gpu.info.to_string();
    let renderer = Renderer::new(gpu).map_err(|e| CliError::runtime(e.to_string()))?;
    let mut sphere = Shape::Sphere.scene();
    sphere.materials[0].base_color = [1.0, 1.0, 1.0, 1.0];
    let scene = renderer
        .upload(&sphere)
        .map_err(|e| CliError::runtime(e.to_string()))?;
    // RH2001's axes: z up, x to the right. The scene's -Z is the probe's +z
    // (sh9::frame::PROBE_FROM_SCENE), so the orbit camera at pitch 90 (above,
    // looking down +y) has the probe's +z up and +x to the right. The paper
    // looks from -y; the four functions are even in y, so the images are
    // the same.
    let camera = OrbitCamera {
        pitch_deg: 90.0,
        ..Default::default()
    };
    let mut index = String::from(
        "# RH2001 Figures 3-6\n\nA white (albedo 1) Lambertian sphere lit by a single hand-set coefficient,\n\
         rendered by `sh9 figures` with the quadratic form of RH2001 eq. 12 on the GPU.\n\
         View: z up, x to the right, the camera on +y looking down (RH2001 looks\n\
         from -y; these four functions are even in y, so the images are the same).\n\
         Where the irradiance of the\n\
         single term is negative the sphere is black (irradiance is clamped at 0);\n\
         the background is grey so those parts still read as the sphere.\n\
         Each figure is exposed so that its brightest point is near white; the\n\
         exposure is printed in its caption.\n\n",
    );
    let _ = writeln!(index, "Adapter: {adapter}\n");
    index.push_str("| figure | file | (l, m) | L_lm | exposure |\n|---|---|---|---|---|\n");
    for (fig, name, value) in FIGURES {
        let mut c = sh9::ShCoeffs::zero();
        c.c[sh9::basis::index_of_name(name).expect("known coefficient")] = [value; 3];
        // Outgoing radiance of albedo 1 is E / pi; bring the maximum to 0.9
        // with a whole or half stop.
        let peak = max_irradiance(&c) / std::f64::consts::PI;
        let ev = ((0.9 / peak).log2() * 2.0).floor() / 2.0;
        let exposure = 2f64.powf(ev) as f32;
        let img = render_coeffs(
            &renderer,
            &scene,
            &c,
            (a.size, a.size),
            camera,
            exposure,
            // Grey, so black (negative) lobes read as part of the sphere.
            Background::Color([0x40, 0x40, 0x40]),
        )?;
        let ImageData::Rgba8(px) = &img.data else {
            return Err(CliError::runtime("internal: expected an 8-bit image"));
        };
        let (l, m) = lm(name);
        let line1 = format!("Figure {fig}: (l,m) = ({l},{m}), L = {value}");
        let line2 = format!("exposure {ev:+.1} EV, z up");
        let scale = (a.size / 256).max(1);
        let (out, h) = sh9_figure::with_caption(px, a.size, a.size, &[&line1, &line2], scale);
        let file = format!("fig{fig}_{name}.png");
        let path = a.dir.join(&file);
        sh9_io::save_rgba8_png(&path, a.size as usize, h as usize, &out)?;
        eprintln!("wrote {}", path.display());
        let _ = writeln!(
            index,
            "| {fig} | [{file}]({file}) | ({l}, {m}) | {value} | {ev:+.1} EV |"
        );
    }
    let readme = a.dir.join("README.md");
    std::fs::write(&readme, index)
        .map_err(|e| CliError::runtime(format!("{}: {e}", readme.display())))?;
    eprintln!("wrote {}", readme.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_four_captioned_figures_and_an_index() {
        if !crate::cmd::render::tests::have_gpu() {
            return;
        }
        let dir = tempfile::tempdir().unwrap();
        run(FiguresArgs {
            dir: dir.path().join("figs"),
            size: 96,
            adapter: None,
        })
        .unwrap();
        let readme = std::fs::read_to_string(dir.path().join("figs/README.md")).unwrap();
        for (fig, name, _) in FIGURES {
            let file = format!("fig{fig}_{name}.png");
            assert!(readme.contains(&file));
            let img = sh9_io::load(&dir.path().join("figs").join(&file))
                .unwrap()
                .image;
            // The sphere image plus the two-line caption strip.
            assert_eq!(img.width, 96);
            assert!(img.height > 96);
            if name == "L10" {
                // RH2001's view is z up: Y10 = 0.488603 z with L10 > 0 lights
                // the top of the sphere and leaves the bottom black.
                let (top, bottom) = (img.pixel(48, 16)[0], img.pixel(48, 80)[0]);
                assert!(top > 0.5 && bottom < 0.05, "top {top} bottom {bottom}");
            }
        }
    }

    #[test]
    fn exposure_brings_the_peak_near_white() {
        let mut c = sh9::ShCoeffs::zero();
        c.c[0] = [0.5; 3];
        // E = pi * 0.5 * Y00 everywhere.
        let e = max_irradiance(&c);
        assert!((e - std::f64::consts::PI * 0.5 * 0.282_094_791_773_878_1).abs() < 1e-9);
    }
}
