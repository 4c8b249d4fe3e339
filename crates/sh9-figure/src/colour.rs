//! Colours, scales and the colour bar shared by the figures.

use crate::canvas::{text_width, Canvas, Rgb};

pub(crate) const BG: Rgb = [255, 255, 255];
pub(crate) const INK: Rgb = [20, 20, 20];
pub(crate) const EMPTY: Rgb = [90, 90, 90];

/// sRGB 8-bit of a linear value in [0, 1] (sh9's one sRGB transfer).
pub(crate) fn srgb(v: f64) -> u8 {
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
pub(crate) fn pct_label(v: f64, step: f64) -> String {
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

/// The colour bar under an error panel: [`diverging`] over `pw x bh` at
/// `(bx, by)`, ticks at -m, -m/2, 0, m/2, m labelled in percent (`m` a
/// fraction), each label centred on its tick and kept within the panel's
/// column (`gap` the space between panels), the font at scale `s`.
pub(crate) fn colour_bar(
    cv: &mut Canvas,
    (bx, by, pw, bh): (usize, usize, usize, usize),
    m: f64,
    gap: usize,
    s: usize,
) {
    for x in 0..pw {
        let t = 2.0 * (x as f64 + 0.5) / pw as f64 - 1.0;
        cv.rect(bx + x, by, 1, bh, diverging(t));
    }
    cv.frame(bx, by, pw, bh, INK);
    let step = 50.0 * m; // m / 2 in percent
    for j in 0..5 {
        let v = (j as f64 - 2.0) * step;
        let tx = bx + (j * (pw - 1)) / 4;
        cv.rect(tx, by + bh, 1, 5, INK);
        let label = pct_label(v, step);
        let lw = text_width(&label, s);
        let lo = bx.saturating_sub(gap / 2);
        let hi = (bx + pw + gap / 2).saturating_sub(lw).max(lo);
        cv.text(
            tx.saturating_sub(lw / 2).clamp(lo, hi),
            by + bh + 8,
            &label,
            s,
            INK,
        );
    }
}

/// The file name of a path (figures have little room).
pub(crate) fn short_name(name: &str) -> &str {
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
        assert_eq!(short_name("a/b/grace.hdr"), "grace.hdr");
        assert_eq!(short_name("dir/"), "dir");
    }
}
