//! The in-memory image every decoder produces and every encoder consumes.

/// Linear RGB float image, row-major, top row first, 3 `f32` per pixel
/// (R, G, B interleaved). `data.len() == width * height * 3`.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// `3 * width * height` samples, linear radiance in the file's unit
    /// (any exposure already applied), R G B per pixel.
    pub data: Vec<f32>,
}

impl Image {
    /// A black image.
    ///
    /// # Panics
    /// When `width * height * 3` overflows `usize` (use
    /// [`Image::from_data`] for sizes from untrusted input).
    pub fn new(width: usize, height: usize) -> Self {
        let len = width
            .checked_mul(height)
            .and_then(|n| n.checked_mul(3))
            .expect("image dimensions overflow usize");
        Image {
            width,
            height,
            data: vec![0.0; len],
        }
    }

    /// Wraps existing interleaved RGB data; `None` if the length is not
    /// `width * height * 3`.
    pub fn from_data(width: usize, height: usize, data: Vec<f32>) -> Option<Self> {
        let len = width.checked_mul(height)?.checked_mul(3)?;
        (data.len() == len).then_some(Image {
            width,
            height,
            data,
        })
    }

    /// The pixels as the core's borrowed view (what projection takes).
    pub fn view(&self) -> sh9::ImageView<'_> {
        sh9::ImageView {
            width: self.width,
            height: self.height,
            data: &self.data,
        }
    }

    /// Number of pixels.
    pub fn pixel_count(&self) -> usize {
        self.width * self.height
    }

    /// Whether `data` has exactly `width * height * 3` samples (the public
    /// fields make it possible to break this; encoders check it).
    pub fn is_consistent(&self) -> bool {
        self.width
            .checked_mul(self.height)
            .and_then(|n| n.checked_mul(3))
            == Some(self.data.len())
    }

    /// The pixel at column `x`, row `y` (row 0 is the top).
    ///
    /// # Panics
    /// When `(x, y)` is out of bounds, like slice indexing.
    #[inline]
    pub fn pixel(&self, x: usize, y: usize) -> [f32; 3] {
        assert!(x < self.width && y < self.height, "pixel out of bounds");
        let i = (y * self.width + x) * 3;
        [self.data[i], self.data[i + 1], self.data[i + 2]]
    }

    /// Sets the pixel at column `x`, row `y`.
    ///
    /// # Panics
    /// When `(x, y)` is out of bounds.
    #[inline]
    pub fn set(&mut self, x: usize, y: usize, rgb: [f32; 3]) {
        assert!(x < self.width && y < self.height, "pixel out of bounds");
        let i = (y * self.width + x) * 3;
        self.data[i..i + 3].copy_from_slice(&rgb);
    }

    /// Multiplies every sample by `s` (e.g. to undo an exposure).
    pub fn scale(&mut self, s: f32) {
        for v in &mut self.data {
            *v *= s;
        }
    }

    /// Largest channel value over all pixels, ignoring NaN (0 for an empty
    /// image). This is the "peak radiance" of an environment map.
    pub fn max_value(&self) -> f32 {
        self.data
            .iter()
            .copied()
            .filter(|v| !v.is_nan())
            .fold(0.0f32, f32::max)
    }

    /// Flips the image upside down in place.
    pub fn flip_vertical(&mut self) {
        let row = self.width * 3;
        if row == 0 {
            return;
        }
        let h = self.height;
        for y in 0..h / 2 {
            let (top, bottom) = self.data.split_at_mut((h - 1 - y) * row);
            top[y * row..(y + 1) * row].swap_with_slice(&mut bottom[..row]);
        }
    }

    /// Mirrors the image left to right in place.
    pub fn flip_horizontal(&mut self) {
        let w = self.width;
        for row in self.data.chunks_exact_mut(w * 3) {
            flip_row(row);
        }
    }

    /// Area-weighted box resampling to `width x height`: each output pixel is
    /// the average of the source area it covers (fractional coverage
    /// weighted), so total energy per solid angle is preserved when
    /// downsampling. Upsampling replicates. A zero target dimension gives an
    /// empty image; an empty source gives a black one.
    pub fn resample_box(&self, width: usize, height: usize) -> Image {
        let mut out = Image::new(width, height);
        if width == 0 || height == 0 || self.width == 0 || self.height == 0 {
            return out;
        }
        let xs = spans(self.width, width);
        let ys = spans(self.height, height);
        let mut acc = vec![0.0f64; width * 3];
        for (oy, yspan) in ys.iter().enumerate() {
            acc.iter_mut().for_each(|a| *a = 0.0);
            for &(sy, wy) in yspan {
                let src = &self.data[sy * self.width * 3..(sy + 1) * self.width * 3];
                for (ox, xspan) in xs.iter().enumerate() {
                    for &(sx, wx) in xspan {
                        let w = wx * wy;
                        for c in 0..3 {
                            acc[ox * 3 + c] += w * f64::from(src[sx * 3 + c]);
                        }
                    }
                }
            }
            let dst = &mut out.data[oy * width * 3..(oy + 1) * width * 3];
            for (d, a) in dst.iter_mut().zip(&acc) {
                *d = *a as f32;
            }
        }
        out
    }
}

/// For each of `n_out` output cells over `n_in` input cells: the input
/// indices it overlaps and the normalised overlap weights.
fn spans(n_in: usize, n_out: usize) -> Vec<Vec<(usize, f64)>> {
    let ratio = n_in as f64 / n_out as f64;
    (0..n_out)
        .map(|o| {
            let a = o as f64 * ratio;
            let b = (o + 1) as f64 * ratio;
            let first = a.floor() as usize;
            let last = (b.ceil() as usize).min(n_in);
            let mut v: Vec<(usize, f64)> = (first..last)
                .map(|i| {
                    let lo = a.max(i as f64);
                    let hi = b.min((i + 1) as f64);
                    (i, (hi - lo).max(0.0))
                })
                .filter(|&(_, w)| w > 0.0)
                .collect();
            let total: f64 = v.iter().map(|&(_, w)| w).sum();
            if total > 0.0 {
                v.iter_mut().for_each(|(_, w)| *w /= total);
            }
            v
        })
        .collect()
}

/// Reverses the pixel order of one RGB row.
pub(crate) fn flip_row(row: &mut [f32]) {
    let w = row.len() / 3;
    for x in 0..w / 2 {
        for c in 0..3 {
            row.swap(x * 3 + c, (w - 1 - x) * 3 + c);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ramp(w: usize, h: usize) -> Image {
        let mut img = Image::new(w, h);
        for y in 0..h {
            for x in 0..w {
                img.set(x, y, [x as f32, y as f32, (x * y) as f32]);
            }
        }
        img
    }

    #[test]
    fn pixel_set_roundtrip_and_layout() {
        let mut img = Image::new(3, 2);
        img.set(2, 1, [1.0, 2.0, 3.0]);
        assert_eq!(img.pixel(2, 1), [1.0, 2.0, 3.0]);
        assert_eq!(&img.data[15..18], &[1.0, 2.0, 3.0]);
        assert_eq!(img.pixel(0, 0), [0.0; 3]);
    }

    #[test]
    fn scale_and_max() {
        let mut img = ramp(4, 3);
        img.scale(2.0);
        assert_eq!(img.pixel(3, 2), [6.0, 4.0, 12.0]);
        assert_eq!(img.max_value(), 12.0);
    }

    #[test]
    fn flips() {
        let img = ramp(5, 3);
        let mut v = img.clone();
        v.flip_vertical();
        assert_eq!(v.pixel(1, 0), img.pixel(1, 2));
        assert_eq!(v.pixel(1, 1), img.pixel(1, 1));
        let mut h = img.clone();
        h.flip_horizontal();
        assert_eq!(h.pixel(0, 2), img.pixel(4, 2));
        assert_eq!(h.pixel(2, 2), img.pixel(2, 2));
    }

    #[test]
    fn resample_box_halves_average() {
        let img = ramp(4, 2);
        let r = img.resample_box(2, 1);
        // Output (0,0) averages x in {0,1}, y in {0,1}.
        assert_eq!(r.pixel(0, 0), [0.5, 0.5, 0.25]);
        assert_eq!(r.pixel(1, 0), [2.5, 0.5, 1.25]);
    }

    #[test]
    fn resample_box_preserves_mean_for_fractional_ratio() {
        let img = ramp(7, 5);
        let r = img.resample_box(3, 2);
        let mean = |i: &Image| i.data.iter().map(|&v| v as f64).sum::<f64>() / i.data.len() as f64;
        assert!((mean(&img) - mean(&r)).abs() < 1e-4);
        assert_eq!(img.resample_box(7, 5), img);
        assert!(img.resample_box(0, 3).data.is_empty());
    }
}
