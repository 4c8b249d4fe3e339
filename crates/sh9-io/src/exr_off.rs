//! Stand-in for the OpenEXR codec in a build without the `exr` feature
//! (the quick start's light binary, which needs only the embedded Radiance
//! map): the same functions as `exr.rs`, each refusing with a typed error
//! that names the missing feature.

use crate::validate::Limits;
use crate::{Format, Image, IoError};

const WHY: &str = "this build has no OpenEXR codec (sh9-io feature `exr`)";
const WHY_WRITE: &str = "cannot write: this build has no OpenEXR codec (sh9-io feature `exr`)";

pub(crate) fn decode(
    _bytes: &[u8],
    file: &str,
    _limits: Limits,
) -> Result<(Image, Vec<String>), IoError> {
    Err(IoError::unsupported(file, Format::Exr, WHY))
}

pub(crate) fn encode_rgb(_img: &Image, file: &str) -> Result<Vec<u8>, IoError> {
    Err(IoError::write(file, WHY_WRITE))
}

pub(crate) fn encode_rgba(
    _width: usize,
    _height: usize,
    _rgba: &[f32],
    file: &str,
) -> Result<Vec<u8>, IoError> {
    Err(IoError::write(file, WHY_WRITE))
}

#[cfg(test)]
mod tests {
    use super::*;

    // Compiled into every test build (lib.rs), so the default test suite
    // checks the wording the light binary prints.
    #[test]
    fn refusals_name_the_file_and_the_missing_feature() {
        let e = decode(b"v/1\x01", "x.exr", Limits::default())
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("x.") && e.contains("feature `exr`"), "{e}");
        let e = encode_rgba(1, 1, &[0.0; 4], "out.exr")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("out.exr: cannot write") && e.contains("feature `exr`"),
            "{e}"
        );
    }
}
