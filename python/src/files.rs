//! Reading environment maps from files through the one loading API
//! (`sh9_io::env`, as `sh9 coeffs` reads them): one image file, or a
//! directory holding the six cube faces `px nx py ny pz nz` (any image
//! extension, also spelled `posx`/`negx`...), stacked top to bottom into the
//! `faces` layout.

use crate::error::Result;
use crate::options::{warning_text, Options};
use sh9::layout::EnvLayout;
use sh9::ImageView;
use sh9_io::env::Source;
use sh9_io::Image;
use std::path::Path;

/// A decoded image and the decoder's warnings (no pixel policy).
pub struct Decoded {
    pub image: Image,
    pub warnings: Vec<String>,
}

/// Decodes a file, or the six faces of a directory, within `max_pixels`
/// (`None`: the default limit); no pixel policy.
pub fn decode(path: &Path, max_pixels: Option<u64>) -> Result<Decoded> {
    let mut limits = sh9_io::Limits::default();
    if let Some(n) = max_pixels {
        limits.max_pixels = n.max(1);
    }
    let d = sh9_io::env::decode(Source::Path(path), limits)?;
    Ok(Decoded {
        image: d.image,
        warnings: d.warnings.iter().map(warning_text).collect(),
    })
}

/// A loaded map ready for projection: pixel policy applied, exposure
/// applied, layout resolved (sh9-io's order, the CLI's).
pub struct EnvInput {
    pub name: String,
    pub image: Image,
    pub layout: EnvLayout,
    pub warnings: Vec<String>,
}

impl EnvInput {
    pub fn view(&self) -> ImageView<'_> {
        self.image.view()
    }
}

/// `sh9_io::load_env` for one path.
pub fn load_env(path: &Path, opts: &Options) -> Result<EnvInput> {
    let env = sh9_io::load_env(Source::Path(path), &opts.load)?;
    Ok(EnvInput {
        name: env.name,
        image: env.image,
        layout: env.layout,
        warnings: env.warnings.iter().map(warning_text).collect(),
    })
}
