//! An RGBA8 canvas with rectangles, frames and text in the one font.

use crate::font;

/// An 8-bit sRGB colour.
pub type Rgb = [u8; 3];

/// An RGBA8 image, top row first.
pub struct Canvas {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// `4 * width * height` bytes, R G B A per pixel, rows top first.
    pub rgba: Vec<u8>,
}

impl Canvas {
    /// A `width x height` canvas filled with `bg` (opaque).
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

    /// One pixel; outside the canvas it is dropped.
    pub fn put(&mut self, x: usize, y: usize, c: Rgb) {
        if x < self.width && y < self.height {
            let i = 4 * (y * self.width + x);
            self.rgba[i..i + 3].copy_from_slice(&c);
        }
    }

    /// A filled `w x h` rectangle with its top-left corner at `(x, y)`;
    /// the part outside the canvas is dropped.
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

    /// Text at `(x, y)` (top-left), each font pixel `scale` pixels square,
    /// one empty column between characters; clipped to the canvas.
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

/// Appends a caption strip below an RGBA8 image (`width x height`, top row
/// first): one line per entry of `lines`, light grey on near-black, each
/// centred, the font at `scale`. Returns the new image and its height.
///
/// # Panics
/// If `rgba` is shorter than `4 * width * height` bytes.
pub fn with_caption(
    rgba: &[u8],
    width: u32,
    height: u32,
    lines: &[&str],
    scale: u32,
) -> (Vec<u8>, u32) {
    let s = scale.max(1) as usize;
    let (w, h) = (width as usize, height as usize);
    let line_h = (font::H + 3) * s;
    let new_h = h + line_h * lines.len() + 4 * s;
    let mut cv = Canvas::new(w, new_h, [16, 16, 16]);
    cv.rgba[..4 * w * h].copy_from_slice(&rgba[..4 * w * h]);
    for (i, line) in lines.iter().enumerate() {
        let x = w.saturating_sub(text_width(line, s)) / 2;
        cv.text(x, h + 3 * s + i * line_h, line, s, [235, 235, 235]);
    }
    (cv.rgba, new_h as u32)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_draws_inside_the_canvas_only() {
        let mut c = Canvas::new(20, 10, [255; 3]);
        c.text(15, 5, "WW", 1, [20; 3]);
        assert_eq!(c.rgba.len(), 4 * 20 * 10);
        assert!(c.rgba.chunks(4).any(|p| p[0] == 20));
    }

    #[test]
    fn widths() {
        assert_eq!(text_width("AB", 2), 22);
        assert_eq!(text_width("", 2), 0);
    }

    #[test]
    fn caption_strip_grows_image_and_keeps_it() {
        let img = vec![255u8; 40 * 10 * 4];
        let (out, h) = with_caption(&img, 40, 10, &["L=0.5"], 1);
        // One line of 7 + 3 rows, and 4 rows of margin.
        assert_eq!(h, 10 + 14);
        assert_eq!(out.len(), 40 * 24 * 4);
        assert_eq!(&out[..img.len()], &img[..]);
        // Ink in the strip, centred: "L=0.5" is 29 px wide, from x = 5.
        let strip = &out[40 * 10 * 4..];
        let ink: Vec<usize> = strip
            .chunks_exact(4)
            .enumerate()
            .filter(|(_, p)| p[0] == 235)
            .map(|(i, _)| i % 40)
            .collect();
        assert_eq!(ink.iter().min(), Some(&5));
        assert_eq!(ink.iter().max(), Some(&33));
    }
}
