//! The `sh9 fit --figure` image: the input, the surface re-rendered from the
//! fitted coefficients (`albedo / pi * E(n)` at each used pixel's normal),
//! and the signed luminance error `(B_fit - B) / mean B` in the diverging
//! colour map of `sh9 compare --figure`, with a colour bar and a line of
//! figures. Drawn with the compare figure's canvas, colours and font.

use crate::canvas::{Canvas, Rgb};
use crate::colour::{colour_bar, diverging, nice_ceil, short_name, srgb, BG, EMPTY, INK};
use crate::font;
use sh9::fit::{Fit, SampleSet};
use sh9::metrics::luminance;

/// What the fit figure shows: the image a fit was made from, the samples
/// it used and the fit.
pub struct FitFigure<'a> {
    /// The input's name (its file name is printed).
    pub name: &'a str,
    /// The input image, `width x height` linear RGB, top row first.
    pub width: usize,
    /// The input image's height in pixels.
    pub height: usize,
    /// The input's pixels: `3 * width * height` floats.
    pub rgb: &'a [f32],
    /// The samples the fit used (each names its pixel).
    pub samples: &'a SampleSet,
    /// The fitted lighting and its statistics.
    pub fit: &'a Fit,
    /// The surface's albedo per channel.
    pub albedo: [f64; 3],
}

/// Panels at most this many pixels on a side.
const PANEL: usize = 320;

struct Panels {
    w: usize,
    h: usize,
    input: Vec<[f64; 3]>,
    fitted: Vec<Option<[f64; 3]>>,
    err: Vec<Option<f64>>,
    /// The 99th percentile of |err|: the colour scale (highlights and
    /// occluders beyond it saturate).
    err_scale: f64,
    peak: f64,
}

fn panels(r: &FitFigure) -> Panels {
    let (w, h) = (r.width, r.height);
    let input: Vec<[f64; 3]> = r
        .rgb
        .chunks_exact(3)
        .map(|p| [p[0], p[1], p[2]].map(f64::from))
        .collect();
    let mut fitted = vec![None; w * h];
    let mut err = vec![None; w * h];
    let albedo = r.albedo;
    let mean = r
        .samples
        .samples
        .iter()
        .map(|s| luminance(s.radiance))
        .sum::<f64>()
        / r.samples.samples.len() as f64;
    let mut abs = Vec::with_capacity(r.samples.samples.len());
    let mut peak = 0.0f64;
    for s in &r.samples.samples {
        let e = sh9::irradiance(&r.fit.coeffs, s.normal);
        let b: [f64; 3] = std::array::from_fn(|c| albedo[c] * e[c] / std::f64::consts::PI);
        let d = (luminance(b) - luminance(s.radiance)) / mean;
        peak = peak.max(b.iter().copied().fold(0.0, f64::max));
        fitted[s.pixel] = Some(b);
        err[s.pixel] = Some(d);
        abs.push(d.abs());
    }
    abs.sort_by(f64::total_cmp);
    let p99 = abs.get(abs.len() * 99 / 100).copied().unwrap_or(0.0);
    Panels {
        w,
        h,
        input,
        fitted,
        err,
        err_scale: nice_ceil(p99),
        peak,
    }
}

/// Draws a `pw x ph` panel at `(x0, y0)`, sampling the image's pixels.
fn draw(
    cv: &mut Canvas,
    p: &Panels,
    (x0, y0, pw, ph): (usize, usize, usize, usize),
    color: &dyn Fn(usize) -> Rgb,
) {
    for py in 0..ph {
        for px in 0..pw {
            let i = (py * p.h / ph) * p.w + px * p.w / pw;
            cv.put(x0 + px, y0 + py, color(i));
        }
    }
    cv.frame(x0, y0, pw, ph, INK);
}

/// The fit figure.
pub fn fit_figure(r: &FitFigure) -> Canvas {
    let p = panels(r);
    let k = if p.peak > 0.0 { 1.0 / p.peak } else { 1.0 };
    let scale = PANEL as f64 / p.w.max(p.h) as f64;
    let (pw, ph) = (
        ((p.w as f64 * scale) as usize).max(1),
        ((p.h as f64 * scale) as usize).max(1),
    );
    let (gap, s) = (24, 2);
    let line = (font::H + 3) * s;
    let title_y = 12 + 2 * line;
    let map_y = title_y + line + 4;
    let bar_y = map_y + ph + 12;
    let bar_h = 14;
    // The legend goes under the colour bar's labels: the panels are too
    // narrow for it beside the bar.
    let legend_y = bar_y + bar_h + 8 + line + 6;
    let mut cv = Canvas::new(3 * pw + 4 * gap, legend_y + 3 * line + 12, BG);
    let res = &r.fit.residuals;
    cv.text(
        gap,
        12,
        &format!("{}  FITTED FROM {} PIXELS", short_name(r.name), r.fit.used).to_uppercase(),
        s,
        INK,
    );
    cv.text(
        gap,
        12 + line,
        &format!(
            "RESIDUAL RMS {:.2}% {:.2}% {:.2}% OF THE MEAN  CONDITION {:.1}",
            100.0 * res.relative_rms[0],
            100.0 * res.relative_rms[1],
            100.0 * res.relative_rms[2],
            r.fit.conditioning.condition
        ),
        s,
        INK,
    );
    let xs = [gap, 2 * gap + pw, 3 * gap + 2 * pw];
    for (x, t) in xs
        .iter()
        .zip(["INPUT", "RE-RENDERED FROM 9 COEFFS", "(B_FIT - B) / MEAN B"])
    {
        cv.text(*x, title_y, t, s, INK);
    }
    let tone = |v: [f64; 3]| -> Rgb { v.map(|x| srgb(x * k)) };
    draw(&mut cv, &p, (xs[0], map_y, pw, ph), &|i| tone(p.input[i]));
    draw(&mut cv, &p, (xs[1], map_y, pw, ph), &|i| {
        p.fitted[i].map_or(EMPTY, tone)
    });
    let m = p.err_scale;
    draw(&mut cv, &p, (xs[2], map_y, pw, ph), &|i| {
        p.err[i].map_or(EMPTY, |e| diverging(e / m))
    });
    colour_bar(&mut cv, (xs[2], bar_y, pw, bar_h), m, gap, s);
    let legend = [
        format!(
            "IMAGES SCALED BY 1/{:.4} (BRIGHTEST FITTED PIXEL = WHITE), SRGB",
            p.peak
        ),
        "ERROR: BLUE = FIT TOO DARK, RED = TOO BRIGHT, GREY = PIXEL NOT USED".to_string(),
        "COLOUR SCALE: 99TH PERCENTILE OF |ERROR|; LARGER VALUES SATURATE".to_string(),
    ];
    for (i, t) in legend.iter().enumerate() {
        cv.text(xs[0], legend_y + i * line, t, s, INK);
    }
    cv
}
