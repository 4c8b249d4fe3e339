//! A borrowed view of a linear RGB float image.

use crate::error::Error;

/// Linear RGB, 3 `f32` per pixel interleaved, row-major, top row first.
#[derive(Clone, Copy, Debug)]
pub struct ImageView<'a> {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// `3 * width * height` floats, linear radiance (any unit), R G B per
    /// pixel; [`ImageView::new`] checks the length.
    pub data: &'a [f32],
}

impl<'a> ImageView<'a> {
    /// Checks that `data` holds exactly `3 * width * height` floats.
    ///
    /// # Errors
    /// [`Error::SizeOverflow`] when `3 * width * height` overflows `usize`,
    /// [`Error::BufferLength`] when `data` has another length.
    pub fn new(width: usize, height: usize, data: &'a [f32]) -> Result<Self, Error> {
        let want = width
            .checked_mul(height)
            .and_then(|n| n.checked_mul(3))
            .ok_or(Error::SizeOverflow { width, height })?;
        if data.len() != want {
            return Err(Error::BufferLength {
                len: data.len(),
                width,
                height,
            });
        }
        Ok(Self {
            width,
            height,
            data,
        })
    }

    /// The RGB value of pixel `(x, y)` (row 0 at the top).
    ///
    /// # Panics
    /// When `(x, y)` lies outside the image (or `data` is shorter than
    /// [`ImageView::new`] checks).
    #[inline(always)]
    pub fn pixel(&self, x: usize, y: usize) -> [f32; 3] {
        let i = 3 * (y * self.width + x);
        [self.data[i], self.data[i + 1], self.data[i + 2]]
    }

    /// One row as a slice of `3 * width` floats.
    ///
    /// # Panics
    /// When `y >= height`.
    #[inline(always)]
    pub fn row(&self, y: usize) -> &'a [f32] {
        &self.data[3 * y * self.width..3 * (y + 1) * self.width]
    }
}
