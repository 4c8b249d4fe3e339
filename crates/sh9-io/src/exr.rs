//! OpenEXR via the pure-Rust `exr` crate (single-threaded, so it also runs
//! on wasm32).
//!
//! Reads the first non-deep layer at its largest resolution level, scanline
//! or tiled, any compression the crate supports; half, float (and u32)
//! samples. Channels `R`, `G`, `B` (optionally layer-prefixed, e.g.
//! `diffuse.R`) give colour; a lone `Y` channel gives grey, replicated to RGB.
//! Alpha and any other channels are ignored. The data window is returned,
//! top row first.

use std::io::Cursor;

use exr::prelude::*;
// The exr prelude exports its own `Result`; ours carries `IoError`.
use std::result::Result;

use crate::validate::{check_dimensions, Limits};
use crate::{Format, Image, IoError};

pub(crate) fn map_err(file: &str, e: exr::error::Error) -> IoError {
    let fmt = Format::Exr;
    match e {
        exr::error::Error::Invalid(m) if m.contains("missing bytes") => {
            IoError::truncated(file, fmt, "data ends early")
        }
        exr::error::Error::Invalid(m) => IoError::corrupt(file, fmt, m.into_owned()),
        exr::error::Error::NotSupported(m) => IoError::unsupported(file, fmt, m.into_owned()),
        exr::error::Error::Io(io) if io.kind() == std::io::ErrorKind::UnexpectedEof => {
            IoError::truncated(file, fmt, "data ends early")
        }
        exr::error::Error::Io(io) => IoError::corrupt(file, fmt, io.to_string()),
        exr::error::Error::Aborted => IoError::corrupt(file, fmt, "decoding aborted"),
    }
}

pub(crate) fn decode(
    bytes: &[u8],
    file: &str,
    limits: Limits,
) -> Result<(Image, Vec<String>), IoError> {
    let fmt = Format::Exr;
    check_headers(bytes, file, limits)?;

    let image = read()
        .no_deep_data()
        .largest_resolution_level()
        .all_channels()
        .first_valid_layer()
        .all_attributes()
        .non_parallel()
        .from_buffered(Cursor::new(bytes))
        .map_err(|e| map_err(file, e))?;
    let layer = image.layer_data;
    let (w, h) = (layer.size.0, layer.size.1);
    check_dimensions(file, w, h, limits)?;
    let list = &layer.channel_data.list;

    let names: Vec<String> = list.iter().map(|c| c.name.to_string()).collect();
    let mut warnings = Vec::new();
    let Some((picked, grey)) = pick_channels(&names) else {
        return Err(no_colour(file, &names));
    };
    if grey {
        warnings.push(grey_note(file));
    }
    let sources = picked.map(|i| &list[i]);
    let n = w * h;
    let mut data = vec![0.0f32; n * 3];
    for (c, ch) in sources.iter().enumerate() {
        if ch.sampling != Vec2(1, 1) {
            return Err(IoError::unsupported(
                file,
                fmt,
                format!("subsampled channel {}", ch.name),
            ));
        }
        if ch.sample_data.len() != n {
            return Err(IoError::corrupt(
                file,
                fmt,
                format!("channel {} has the wrong number of samples", ch.name),
            ));
        }
        let dst = data.iter_mut().skip(c).step_by(3);
        match &ch.sample_data {
            FlatSamples::F16(v) => dst.zip(v).for_each(|(d, s)| *d = s.to_f32()),
            FlatSamples::F32(v) => dst.zip(v).for_each(|(d, s)| *d = *s),
            FlatSamples::U32(v) => dst.zip(v).for_each(|(d, s)| *d = *s as f32),
        }
    }
    Ok((
        Image {
            width: w,
            height: h,
            data,
        },
        warnings,
    ))
}

/// The channels that give R, G, B (indices into `names`, the channel
/// list): `R`, `G`, `B`, else layer-prefixed ones (`diffuse.R`), else a lone
/// `Y` for all three (then `true`: grey).
pub(crate) fn pick_channels(names: &[String]) -> Option<([usize; 3], bool)> {
    let find = |name: &str| {
        let suffix = format!(".{name}");
        names
            .iter()
            .position(|c| c == name)
            .or_else(|| names.iter().position(|c| c.ends_with(&suffix)))
    };
    match (find("R"), find("G"), find("B"), find("Y")) {
        (Some(r), Some(g), Some(b), _) => Some(([r, g, b], false)),
        (_, _, _, Some(y)) => Some(([y, y, y], true)),
        _ => None,
    }
}

/// The note for a grey file.
pub(crate) fn grey_note(file: &str) -> String {
    format!("{file}: grey (Y-only) OpenEXR, replicated to RGB")
}

fn no_colour(file: &str, names: &[String]) -> IoError {
    IoError::unsupported(
        file,
        Format::Exr,
        format!("no R, G, B or Y channels (found: {})", names.join(", ")),
    )
}

/// Checks every header's claimed size before the crate allocates anything
/// for it (a 3.9 KB file may claim 16777216x16): each non-deep layer's data
/// window against the pixel limit, and the samples the crate will hold for
/// all its channels (it decodes every channel before we pick R, G, B)
/// against the samples of a limit-sized RGB image plus one alpha.
fn check_headers(bytes: &[u8], file: &str, limits: Limits) -> Result<(), IoError> {
    let meta =
        MetaData::read_from_buffered(Cursor::new(bytes), false).map_err(|e| map_err(file, e))?;
    check_layer_sizes(&meta.headers, file, limits)
}

/// [`check_headers`] on headers already read.
pub(crate) fn check_layer_sizes(
    headers: &[exr::meta::header::Header],
    file: &str,
    limits: Limits,
) -> Result<(), IoError> {
    let mut any = false;
    for h in headers.iter().filter(|h| !h.deep) {
        any = true;
        let (w, hh) = (h.layer_size.0, h.layer_size.1);
        check_dimensions(file, w, hh, limits)?;
        let channels = h.channels.list.len().max(1) as u128;
        if (w as u128) * (hh as u128) * channels > 4 * u128::from(limits.max_pixels) {
            return Err(IoError::TooLarge {
                file: file.to_owned(),
                width: w as u64 * channels as u64,
                height: hh as u64,
                bytes: 0,
                limit: 4 * limits.max_pixels,
            });
        }
    }
    if !any {
        return Err(IoError::unsupported(
            file,
            Format::Exr,
            "only deep-data layers",
        ));
    }
    Ok(())
}

fn encoding() -> Encoding {
    // ZIP, scanlines: lossless and readable by every OpenEXR implementation.
    Encoding::SMALL_LOSSLESS
}

/// float32 RGB, ZIP compressed.
pub(crate) fn encode_rgb(img: &Image, file: &str) -> Result<Vec<u8>, IoError> {
    let (w, d) = (img.width, &img.data);
    let channels = SpecificChannels::rgb(|p: Vec2<usize>| {
        let i = (p.y() * w + p.x()) * 3;
        (d[i], d[i + 1], d[i + 2])
    });
    let image =
        exr::image::Image::from_encoded_channels((img.width, img.height), encoding(), channels);
    let mut out = Cursor::new(Vec::new());
    image
        .write()
        .non_parallel()
        .to_buffered(&mut out)
        .map_err(|e| IoError::write(file, format!("cannot encode OpenEXR: {e}")))?;
    Ok(out.into_inner())
}

/// float32 RGBA, ZIP compressed (`rgba.len() == width * height * 4`).
pub(crate) fn encode_rgba(
    width: usize,
    height: usize,
    rgba: &[f32],
    file: &str,
) -> Result<Vec<u8>, IoError> {
    let channels = SpecificChannels::rgba(|p: Vec2<usize>| {
        let i = (p.y() * width + p.x()) * 4;
        (rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3])
    });
    let image = exr::image::Image::from_encoded_channels((width, height), encoding(), channels);
    let mut out = Cursor::new(Vec::new());
    image
        .write()
        .non_parallel()
        .to_buffered(&mut out)
        .map_err(|e| IoError::write(file, format!("cannot encode OpenEXR: {e}")))?;
    Ok(out.into_inner())
}
