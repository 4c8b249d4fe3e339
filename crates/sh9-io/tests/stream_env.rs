//! `stream_env` is `load_env` for a consumer of row blocks: the same rows
//! (so the streamed projection has the whole-image projection's bits), the
//! same notes and the same errors.

mod common;

use common::{probes_dir, real_hdr, Scratch};
use sh9::layout::Layout;
use sh9::projection::{project_detailed, StreamProjector};
use sh9_io::env::{stream_env, LoadOptions, Source, StreamedEnv};
use sh9_io::load_env;
use std::path::Path;

/// The streamed projection of `path` and what stream_env says.
fn streamed(
    path: &Path,
    opts: &LoadOptions,
) -> Result<(StreamedEnv, sh9::projection::Projection), String> {
    let mut proj: Option<StreamProjector> = None;
    let env = stream_env(Source::Path(path), opts, &mut |layout, y0, rows| {
        let p = proj.get_or_insert_with(|| StreamProjector::new(layout.clone()));
        p.feed(y0, rows).unwrap();
    })
    .map_err(|e| e.to_string())?;
    Ok((env, proj.unwrap().finish().unwrap()))
}

fn same_as_load_env(path: &Path, opts: &LoadOptions, expect_streamed: bool) {
    let whole = load_env(Source::Path(path), opts).unwrap();
    let view =
        sh9::ImageView::new(whole.image.width, whole.image.height, &whole.image.data).unwrap();
    let want = project_detailed(&view, &whole.layout).unwrap();
    let (env, got) = streamed(path, opts).unwrap();
    assert_eq!(env.streamed, expect_streamed, "{}", path.display());
    assert_eq!(
        (env.width, env.height),
        (whole.image.width, whole.image.height)
    );
    assert_eq!(env.layout.kind(), whole.layout.kind());
    assert_eq!(env.warnings, whole.warnings, "{}", path.display());
    // Bit for bit: the same rows through the same fixed-order reduction.
    assert_eq!(got.coeffs.c, want.coeffs.c, "{}", path.display());
    assert_eq!(got.solid_angle_sum, want.solid_angle_sum);
}

#[test]
fn real_radiance_maps_stream_to_the_whole_image_bits() {
    let p = probes_dir();
    for f in [
        "latlong/grace_latlong_512x256.hdr",
        "angular/grace_probe.hdr",
        "cross/grace_cross.hdr",
    ] {
        same_as_load_env(&p.join(f), &LoadOptions::default(), true);
    }
    let s = Scratch::new("stream-real");
    let f = s.path("embedded.hdr");
    std::fs::write(&f, real_hdr()).unwrap();
    let opts = LoadOptions {
        exposure: 0.5,
        ..Default::default()
    };
    same_as_load_env(&f, &opts, true);
}

/// A flat-RGBE Radiance file, bottom row first and right to left
/// (`+Y H -X W`), with an EXPOSURE line and trailing bytes.
fn odd_hdr(w: usize, h: usize, exposure: &str, trailing: &[u8]) -> Vec<u8> {
    let mut b =
        format!("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\nEXPOSURE={exposure}\n\n+Y {h} -X {w}\n")
            .into_bytes();
    for y in 0..h {
        for x in 0..w {
            // Red never 2, so no scanline looks like new-style RLE.
            b.extend_from_slice(&[(3 + x % 200) as u8, (y % 251) as u8, 7, 128 + (x % 3) as u8]);
        }
    }
    b.extend_from_slice(trailing);
    b
}

#[test]
fn flipped_files_with_notes_stream_the_same() {
    let s = Scratch::new("stream-odd");
    for (w, h, exposure, trailing, name) in [
        (40, 20, "2", &b"xx"[..], "a.hdr"),
        (37, 37, "1", &b""[..], "sq.pfm"), // extension note, angular
        (200, 100, "0.25", &b"\n"[..], "b.hdr"), // several blocks
        (12, 9, "-3", &b""[..], "c.hdr"),  // nonsensical EXPOSURE note
    ] {
        let f = s.path(name);
        std::fs::write(&f, odd_hdr(w, h, exposure, trailing)).unwrap();
        same_as_load_env(&f, &LoadOptions::default(), true);
    }
}

#[test]
fn errors_are_load_envs() {
    let s = Scratch::new("stream-err");
    let mut cases: Vec<(&str, Vec<u8>, LoadOptions)> = Vec::new();
    let mut cut = odd_hdr(40, 20, "1", b"");
    cut.truncate(cut.len() - 10);
    cases.push(("cut.hdr", cut, LoadOptions::default()));
    cases.push((
        "bright.hdr",
        odd_hdr(40, 20, "1", b""),
        LoadOptions {
            exposure: 1e39,
            ..Default::default()
        },
    ));
    cases.push((
        "header.hdr",
        odd_hdr(40, 20, "1e-45", b""),
        LoadOptions::default(),
    ));
    cases.push(("odd.hdr", odd_hdr(30, 20, "1", b""), LoadOptions::default())); // no layout fits
    let mut huge = LoadOptions::default();
    huge.limits.max_pixels = 100;
    cases.push(("big.hdr", odd_hdr(40, 20, "1", b""), huge));
    for (name, bytes, opts) in cases {
        let f = s.path(name);
        std::fs::write(&f, bytes).unwrap();
        let Err(want) = load_env(Source::Path(&f), &opts).map(|_| ()) else {
            panic!("{name}: load_env accepted it");
        };
        let want = want.to_string();
        let got = streamed(&f, &opts).unwrap_err();
        assert_eq!(got, want, "{name}");
    }
}

#[test]
fn other_formats_fall_back_to_one_block() {
    let s = Scratch::new("stream-pfm");
    let img = common::test_image(32, 16);
    let f = s.path("m.pfm");
    std::fs::write(
        &f,
        sh9_io::encode(&img, sh9_io::Format::Pfm, &Default::default(), "t").unwrap(),
    )
    .unwrap();
    same_as_load_env(&f, &LoadOptions::default(), false);
}
