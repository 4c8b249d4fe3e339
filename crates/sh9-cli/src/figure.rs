//! The `sh9 compare --figure` image (after RH2001 figures 1 and 2): the
//! exact irradiance map, the nine-coefficient map, and the luminance error
//! `(E_sh - E) / Phi` in a diverging colour map, side by side, with titles,
//! a colour bar with its scale, and a line of figures. Drawn into an RGBA8
//! buffer with a built-in 5x7 font (no font files, no dependencies).

pub mod fit;
mod font;

use crate::cmd::compare::Comparison;
use sh9::layout::Layout;
use sh9::metrics::luminance;

/// An RGBA8 image, top row first.
pub struct Canvas {
    pub width: usize,
    pub height: usize,
    pub rgba: Vec<u8>,
}

pub(crate) type Rgb = [u8; 3];

const BG: Rgb = [255, 255, 255];
const INK: Rgb = [20, 20, 20];
const EMPTY: Rgb = [90, 90, 90];

impl Canvas {
    pub fn new(width: usize, height: usize, bg: Rgb) -> Self {
        let mut rgba = Vec::with_capacity(4 * width * height);
        for _ in 0..width * height {
            rgba.extend_from_slice(&[bg[0], bg[1], bg[2], 255]);
        }
        Self {
            width,
            height,
            rgba,
        }
    }

    pub fn put(&mut self, x: usize, y: usize, c: Rgb) {
        if x < self.width && y < self.height {
            let i = 4 * (y * self.width + x);
            self.rgba[i..i + 3].copy_from_slice(&c);
        }
    }

    pub fn rect(&mut self, x: usize, y: usize, w: usize, h: usize, c: Rgb) {
        for yy in y..y + h {
            for xx in x..x + w {
                self.put(xx, yy, c);
            }
        }
    }

    /// A one-pixel frame around `[x, x + w) x [y, y + h)`.
    pub fn frame(&mut self, x: usize, y: usize, w: usize, h: usize, c: Rgb) {
        self.rect(x.saturating_sub(1), y.saturating_sub(1), w + 2, 1, c);
        self.rect(x.saturating_sub(1), y + h, w + 2, 1, c);
        self.rect(x.saturating_sub(1), y, 1, h, c);
        self.rect(x + w, y, 1, h, c);
    }

    /// Text at `(x, y)` (top-left), each font pixel `scale` pixels square.
    pub fn text(&mut self, x: usize, y: usize, s: &str, scale: usize, c: Rgb) {
        for (k, ch) in s.chars().enumerate() {
            let rows = font::glyph(ch);
            let x0 = x + k * (font::W + 1) * scale;
            for (r, bits) in rows.iter().enumerate() {
                for col in 0..font::W {
                    if bits & (1 << (font::W - 1 - col)) != 0 {
                        self.rect(x0 + col * scale, y + r * scale, scale, scale, c);
                    }
                }
            }
        }
    }
}

/// Width in pixels of `s` drawn at `scale`.
pub fn text_width(s: &str, scale: usize) -> usize {
    let n = s.chars().count();
    if n == 0 {
        0
    } else {
        (n * (font::W + 1) - 1) * scale
    }
}

/// sRGB 8-bit of a linear value in [0, 1].
fn srgb(v: f64) -> u8 {
    sh9_io::encode_srgb8(v as f32)
}

/// Diverging colour map for `t` in [-1, 1]: blue (negative) - white - red
/// (positive), linear in sRGB between the end points of Moreland's
/// "cool to warm" map (0.23, 0.30, 0.75) and (0.71, 0.02, 0.15).
pub fn diverging(t: f64) -> Rgb {
    let t = if t.is_nan() { 0.0 } else { t.clamp(-1.0, 1.0) };
    let end = if t < 0.0 {
        [59.0, 76.0, 192.0]
    } else {
        [180.0, 4.0, 38.0]
    };
    let a = t.abs();
    std::array::from_fn(|k| (255.0 + (end[k] - 255.0) * a).round() as u8)
}

/// The smallest of 1, 2, 2.5, 5 times a power of ten that is >= v (> 0).
pub fn nice_ceil(v: f64) -> f64 {
    if !(v.is_finite() && v > 0.0) {
        return 1.0;
    }
    let p = 10f64.powf(v.log10().floor());
    for m in [1.0, 2.0, 2.5, 5.0, 10.0] {
        if m * p >= v * (1.0 - 1e-12) {
            return m * p;
        }
    }
    10.0 * p
}

/// Formats a percentage with as many decimals as multiples of `step`
/// need (2.5 -> one, 0.25 -> two), at most four.
fn pct_label(v: f64, step: f64) -> String {
    let digits = (0..4)
        .find(|&d| {
            let x = step * 10f64.powi(d);
            (x - x.round()).abs() < 1e-9 * x.max(1.0)
        })
        .unwrap_or(4) as usize;
    if v == 0.0 {
        "0%".to_string()
    } else {
        format!("{v:+.digits$}%")
    }
}

/// Draws one map (`values` per texel) into `canvas` at `(x0, y0)` with an
/// integer upscale, `color` mapping a texel's value to a colour.
fn draw_map(
    canvas: &mut Canvas,
    c: &Comparison,
    (x0, y0, up): (usize, usize, usize),
    color: &dyn Fn(usize) -> Option<Rgb>,
) {
    let (w, h) = (c.out.width(), c.out.height());
    for y in 0..h {
        for x in 0..w {
            let has = c.out.texel_solid_angle(x, y) > 0.0;
            let col = if has {
                color(y * w + x).unwrap_or(EMPTY)
            } else {
                EMPTY
            };
            canvas.rect(x0 + x * up, y0 + y * up, up, up, col);
        }
    }
    canvas.frame(x0, y0, w * up, h * up, INK);
}

/// The comparison figure.
pub fn compare_figure(c: &Comparison) -> Canvas {
    let (w, h) = (c.out.width(), c.out.height());
    // Panels about 384 px wide (or the map's own size when larger).
    let up = (384 / w.max(1)).max(1);
    let (pw, ph) = (w * up, h * up);
    let gap = 24;
    let s = 2; // font scale
    let line = (font::H + 3) * s;
    let title_y = 12 + 2 * line;
    let map_y = title_y + line + 4;
    let bar_y = map_y + ph + 12;
    let bar_h = 14;
    let width = 3 * pw + 4 * gap;
    let height = bar_y + bar_h + 8 + line + 2 * line + 12;
    let mut cv = Canvas::new(width, height, BG);

    let r = &c.report;
    let lum = r.luminance();
    cv.text(
        gap,
        12,
        &format!(
            "{}  ->  {} {}X{}",
            short_name(&c.input.name),
            c.out.kind().name(),
            w,
            h
        ),
        s,
        INK,
    );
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

    // Panels 1 and 2: one exposure for both, the brightest exact texel
    // (over all channels) at white, linear then sRGB.
    let peak = c
        .exact
        .values
        .iter()
        .flat_map(|v| v.iter().copied())
        .fold(0.0f64, f64::max);
    let k = if peak > 0.0 { 1.0 / peak } else { 1.0 };
    let tone = |v: [f64; 3]| -> Rgb { v.map(|x| srgb(x * k)) };
    let xs = [gap, 2 * gap + pw, 3 * gap + 2 * pw];
    let titles = [
        "EXACT: SUM OVER ALL TEXELS".to_string(),
        format!("FROM {} COEFFICIENTS (SH)", c.bands * c.bands),
        "(E_SH - E) / PHI, LUMINANCE".to_string(),
    ];
    for (x, t) in xs.iter().zip(&titles) {
        cv.text(*x, title_y, t, s, INK);
    }
    draw_map(&mut cv, c, (xs[0], map_y, up), &|i| {
        Some(tone(c.exact.values[i]))
    });
    draw_map(&mut cv, c, (xs[1], map_y, up), &|i| Some(tone(c.sh[i])));

    // Panel 3: signed luminance error over a symmetric, rounded scale.
    let phi = r.total_intensity[3];
    let err = |i: usize| (luminance(c.sh[i]) - luminance(c.exact.values[i])) / phi;
    let m = nice_ceil(lum.max);
    draw_map(&mut cv, c, (xs[2], map_y, up), &|i| {
        Some(diverging(err(i) / m))
    });

    // Colour bar under panel 3, ticks at -m, -m/2, 0, m/2, m.
    let bx = xs[2];
    for x in 0..pw {
        let t = 2.0 * (x as f64 + 0.5) / pw as f64 - 1.0;
        cv.rect(bx + x, bar_y, 1, bar_h, diverging(t));
    }
    cv.frame(bx, bar_y, pw, bar_h, INK);
    let step = 50.0 * m; // m / 2 in percent
    for j in 0..5 {
        let v = (j as f64 - 2.0) * step;
        let tx = bx + (j * (pw - 1)) / 4;
        cv.rect(tx, bar_y + bar_h, 1, 5, INK);
        let label = pct_label(v, step);
        let lw = text_width(&label, s);
        // Centred on the tick, kept within the panel's column.
        let lo = bx.saturating_sub(gap / 2);
        let hi = (bx + pw + gap / 2).saturating_sub(lw).max(lo);
        let lx = tx.saturating_sub(lw / 2).clamp(lo, hi);
        cv.text(lx, bar_y + bar_h + 8, &label, s, INK);
    }
    // Legend under panels 1-2.
    let ly = bar_y;
    cv.text(
        xs[0],
        ly,
        &format!("MAPS: E SCALED BY 1/{peak:.4} (BRIGHTEST EXACT TEXEL = WHITE), SRGB"),
        s,
        INK,
    );
    cv.text(
        xs[0],
        ly + line,
        "ERROR: BLUE = SH TOO DARK, RED = SH TOO BRIGHT, GREY = NO TEXEL",
        s,
        INK,
    );
    cv.text(
        xs[0],
        ly + 2 * line,
        &format!(
            "TIME: SH {:.2} MS, EXACT {:.0} MS: {:.0}X FASTER (RH2001: T/{} = {:.0}X)",
            1e3 * c.sh_s(),
            1e3 * c.exact_s(),
            c.exact_s() / c.sh_s(),
            c.bands * c.bands,
            c.predicted_ratio()
        ),
        s,
        INK,
    );
    cv
}

/// The file name of a path (figures have little room).
fn short_name(name: &str) -> &str {
    name.rsplit(['/', '\\'])
        .find(|p| !p.is_empty())
        .unwrap_or(name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_scale() {
        assert_eq!(nice_ceil(0.013), 0.02);
        assert_eq!(nice_ceil(0.02), 0.02);
        assert_eq!(nice_ceil(0.021), 0.025);
        assert_eq!(nice_ceil(0.0049), 0.005);
        assert_eq!(nice_ceil(0.06), 0.1);
        assert_eq!(nice_ceil(0.0), 1.0);
    }

    #[test]
    fn colour_map_ends_and_middle() {
        assert_eq!(diverging(0.0), [255, 255, 255]);
        assert_eq!(diverging(-1.0), [59, 76, 192]);
        assert_eq!(diverging(1.0), [180, 4, 38]);
        assert_eq!(diverging(5.0), diverging(1.0));
        assert_eq!(diverging(f64::NAN), diverging(0.0));
    }

    #[test]
    fn labels() {
        assert_eq!(pct_label(0.0, 0.5), "0%");
        assert_eq!(pct_label(-0.5, 0.5), "-0.5%");
        assert_eq!(pct_label(1.0, 1.0), "+1%");
        assert_eq!(pct_label(-2.5, 2.5), "-2.5%");
        assert_eq!(pct_label(5.0, 2.5), "+5.0%");
        assert_eq!(pct_label(-0.25, 0.25), "-0.25%");
        assert_eq!(text_width("AB", 2), 22);
        assert_eq!(text_width("", 2), 0);
    }

    #[test]
    fn text_draws_inside_the_canvas_only() {
        let mut c = Canvas::new(20, 10, BG);
        c.text(15, 5, "WW", 1, INK);
        assert_eq!(c.rgba.len(), 4 * 20 * 10);
        assert!(c.rgba.chunks(4).any(|p| p[0] == INK[0]));
    }
}
