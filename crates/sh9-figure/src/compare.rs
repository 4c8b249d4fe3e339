//! The `sh9 compare --figure` image (after RH2001 figures 1 and 2): the
//! exact irradiance map, the nine-coefficient map, and the luminance error
//! `(E_sh - E) / Phi` in a diverging colour map, side by side, with titles,
//! a colour bar with its scale, and a line of figures.

use crate::canvas::{Canvas, Rgb};
use crate::colour::{colour_bar, diverging, nice_ceil, short_name, srgb, BG, EMPTY, INK};
use crate::font;
use sh9::layout::{EnvLayout, Layout};
use sh9::metrics::{luminance, ErrorReport};

/// What the compare figure shows: two irradiance maps on one layout and
/// the core's error report of the pair.
pub struct CompareFigure<'a> {
    /// The input's name (its file name is printed).
    pub name: &'a str,
    /// The layout both maps are on.
    pub layout: &'a EnvLayout,
    /// The exact irradiance per texel, row-major.
    pub exact: &'a [[f64; 3]],
    /// The irradiance from the nine coefficients per texel, row-major.
    pub sh: &'a [[f64; 3]],
    /// `sh9::metrics::compare` of the two.
    pub report: &'a ErrorReport,
    /// Bands of the SH map (3: the nine coefficients).
    pub bands: usize,
    /// Seconds for the projection and the SH map.
    pub sh_seconds: f64,
    /// Seconds for the exact map.
    pub exact_seconds: f64,
}

/// The panels' geometry, shared by the drawing steps.
struct Frame {
    /// The integer upscale of the maps, the panels' size and x positions.
    up: usize,
    pw: usize,
    xs: [usize; 3],
    gap: usize,
    /// Font scale and line height.
    s: usize,
    line: usize,
    map_y: usize,
    bar_y: usize,
}

const BAR_H: usize = 14;

/// Draws one map (`color` per texel index) at `(x0, y0)`, each texel an
/// `up x up` block, texels without solid angle grey.
fn draw_map(
    cv: &mut Canvas,
    layout: &EnvLayout,
    (x0, y0, up): (usize, usize, usize),
    color: &dyn Fn(usize) -> Rgb,
) {
    let (w, h) = (layout.width(), layout.height());
    for y in 0..h {
        for x in 0..w {
            let col = if layout.texel_solid_angle(x, y) > 0.0 {
                color(y * w + x)
            } else {
                EMPTY
            };
            cv.rect(x0 + x * up, y0 + y * up, up, up, col);
        }
    }
    cv.frame(x0, y0, w * up, h * up, INK);
}

/// The three maps with their titles: one exposure for the first two, the
/// brightest exact texel (over all channels) at white, linear then sRGB.
/// Returns that peak.
fn panels(cv: &mut Canvas, c: &CompareFigure, f: &Frame) -> f64 {
    let title_y = f.map_y - f.line - 4;
    let titles = [
        "EXACT: SUM OVER ALL TEXELS".to_string(),
        format!("FROM {} COEFFICIENTS (SH)", c.bands * c.bands),
        "(E_SH - E) / PHI, LUMINANCE".to_string(),
    ];
    for (x, t) in f.xs.iter().zip(&titles) {
        cv.text(*x, title_y, t, f.s, INK);
    }
    let peak = c
        .exact
        .iter()
        .flat_map(|v| v.iter().copied())
        .fold(0.0f64, f64::max);
    let k = if peak > 0.0 { 1.0 / peak } else { 1.0 };
    let tone = |v: [f64; 3]| -> Rgb { v.map(|x| srgb(x * k)) };
    draw_map(cv, c.layout, (f.xs[0], f.map_y, f.up), &|i| {
        tone(c.exact[i])
    });
    draw_map(cv, c.layout, (f.xs[1], f.map_y, f.up), &|i| tone(c.sh[i]));
    // Panel 3: signed luminance error over a symmetric, rounded scale.
    let phi = c.report.total_intensity[3];
    let m = nice_ceil(c.report.luminance().max);
    draw_map(cv, c.layout, (f.xs[2], f.map_y, f.up), &|i| {
        diverging((luminance(c.sh[i]) - luminance(c.exact[i])) / phi / m)
    });
    colour_bar(cv, (f.xs[2], f.bar_y, f.pw, BAR_H), m, f.gap, f.s);
    peak
}

/// The comparison figure.
pub fn compare_figure(c: &CompareFigure) -> Canvas {
    let (w, h) = (c.layout.width(), c.layout.height());
    // Panels about 384 px wide (or the map's own size when larger).
    let up = (384 / w.max(1)).max(1);
    let (pw, ph) = (w * up, h * up);
    let (gap, s) = (24, 2);
    let line = (font::H + 3) * s;
    let map_y = 12 + 3 * line + 4;
    let bar_y = map_y + ph + 12;
    let f = Frame {
        up,
        pw,
        xs: [gap, 2 * gap + pw, 3 * gap + 2 * pw],
        gap,
        s,
        line,
        map_y,
        bar_y,
    };
    let height = bar_y + BAR_H + 8 + line + 2 * line + 12;
    let mut cv = Canvas::new(3 * pw + 4 * gap, height, BG);
    let lum = c.report.luminance();
    let head = format!(
        "{}  ->  {} {w}X{h}",
        short_name(c.name),
        c.layout.kind().name()
    );
    cv.text(gap, 12, &head.to_uppercase(), s, INK);
    cv.text(
        gap,
        12 + line,
        &format!(
            "LUMINANCE ERROR / TOTAL INTENSITY: MAX {:.2}%  MEAN {:.2}%  (RH2001 POINT SOURCE: 9.4%, 3.1%)",
            100.0 * lum.max,
            100.0 * lum.mean
        ),
        s,
        INK,
    );
    let peak = panels(&mut cv, c, &f);
    // Legend under panels 1-2. RH2001's predicted speed-up of the SH
    // method: O(T S) / O(9 S) = T / 9 for T output texels (T / N^2 for N
    // bands).
    let n2 = c.bands * c.bands;
    let predicted = c.report.texels as f64 / n2 as f64;
    let legend = [
        format!("MAPS: E SCALED BY 1/{peak:.4} (BRIGHTEST EXACT TEXEL = WHITE), SRGB"),
        "ERROR: BLUE = SH TOO DARK, RED = SH TOO BRIGHT, GREY = NO TEXEL".to_string(),
        format!(
            "TIME: SH {:.2} MS, EXACT {:.0} MS: {:.0}X FASTER (RH2001: T/{n2} = {predicted:.0}X)",
            1e3 * c.sh_seconds,
            1e3 * c.exact_seconds,
            c.exact_seconds / c.sh_seconds,
        ),
    ];
    for (i, t) in legend.iter().enumerate() {
        cv.text(f.xs[0], bar_y + i * line, t, s, INK);
    }
    cv
}
