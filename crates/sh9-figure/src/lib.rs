//! sh9's figures, drawn into RGBA8 images with no GPU and no font files:
//!
//! - [`compare_figure`]: `sh9 compare --figure` (after RH2001 figures 1-2),
//!   the exact and nine-coefficient irradiance maps and their luminance
//!   error;
//! - [`fit_figure`]: `sh9 fit --figure`, the input, the re-rendered surface
//!   and the error of a lighting fit;
//! - [`with_caption`]: a caption strip under an image (`sh9 figures`).
//!
//! Everything is drawn on a [`Canvas`] with the one built-in 5x7 font
//! ([`font`]). The front end computes the figures' data (the maps, the fit)
//! with the core and writes the image; this crate only lays it out.
#![forbid(unsafe_code)]
#![warn(missing_docs)]
#![warn(clippy::missing_errors_doc, clippy::missing_panics_doc)]

mod canvas;
mod colour;
mod compare;
mod fit;
pub mod font;

pub use canvas::{text_width, with_caption, Canvas, Rgb};
pub use colour::{diverging, nice_ceil};
pub use compare::{compare_figure, CompareFigure};
pub use fit::{fit_figure, FitFigure};
