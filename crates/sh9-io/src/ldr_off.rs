//! Stand-in for the PNG/JPEG codecs in a build without the `ldr` feature
//! (the quick start's light binary, which needs only the embedded Radiance
//! map): the same functions as `ldr.rs`, each refusing with a typed error
//! that names the missing feature.

use std::io::Write;

use crate::validate::Limits;
use crate::{Format, Image, IoError};

const WHY: &str = "this build has no PNG/JPEG codec (sh9-io feature `ldr`)";
const WHY_WRITE: &str = "cannot write: this build has no PNG/JPEG codec (sh9-io feature `ldr`)";

pub(crate) fn decode(
    _bytes: &[u8],
    file: &str,
    fmt: Format,
    _limits: Limits,
) -> Result<(Image, Vec<String>), IoError> {
    Err(IoError::unsupported(file, fmt, WHY))
}

pub(crate) fn encode_png(
    file: &str,
    _w: usize,
    _h: usize,
    _channels: usize,
    _pixels: &[u8],
    _out: &mut dyn Write,
) -> Result<(), IoError> {
    Err(IoError::write(file, WHY_WRITE))
}

pub(crate) fn encode_jpeg(
    file: &str,
    _w: usize,
    _h: usize,
    _rgb: &[u8],
    _out: &mut dyn Write,
) -> Result<(), IoError> {
    Err(IoError::write(file, WHY_WRITE))
}

#[cfg(test)]
mod tests {
    use super::*;

    // Compiled into every test build (lib.rs), so the default test suite
    // checks the wording the light binary prints.
    #[test]
    fn refusals_name_the_file_and_the_missing_feature() {
        let e = decode(b"\x89PNG", "x.png", Format::Png, Limits::default())
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("x.") && e.contains("feature `ldr`"), "{e}");
        let e = encode_png("out.png", 1, 1, 3, &[0; 3], &mut Vec::new())
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("out.png: cannot write") && e.contains("feature `ldr`"),
            "{e}"
        );
    }
}
