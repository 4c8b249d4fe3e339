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

/// The streamed projection of `path` and what stream_env says, decoded on
/// a thread of its own; the same file decoded inline
/// (`decode_thread: false`, one thread in all) must give the same bits,
/// notes and errors.
fn streamed(
    path: &Path,
    opts: &LoadOptions,
) -> Result<(StreamedEnv, sh9::projection::Projection), String> {
    let run = |decode_thread| {
        let opts = LoadOptions {
            decode_thread,
            ..*opts
        };
        let mut proj: Option<StreamProjector> = None;
        let env = stream_env(Source::Path(path), &opts, &mut |layout, y0, rows| {
            let p = proj.get_or_insert_with(|| StreamProjector::new(layout.clone()));
            p.feed(y0, rows).unwrap();
        })
        .map_err(|e| e.to_string())?;
        Ok((env, proj.unwrap().finish().unwrap()))
    };
    let (threaded, inline) = (run(true), run(false));
    match (&threaded, &inline) {
        (Ok((a, pa)), Ok((b, pb))) => {
            assert_eq!(
                pa.coeffs.c,
                pb.coeffs.c,
                "{}: inline decode",
                path.display()
            );
            assert_eq!(pa.solid_angle_sum.to_bits(), pb.solid_angle_sum.to_bits());
            assert_eq!(a.warnings, b.warnings, "{}: inline decode", path.display());
            assert_eq!(a.streamed, b.streamed);
        }
        (Err(a), Err(b)) => assert_eq!(a, b, "{}: inline decode", path.display()),
        _ => panic!("{}: inline decode disagrees: {inline:?}", path.display()),
    }
    threaded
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

/// A PFM file by hand: `PF`/`Pf`, the scale, the header's last byte(s)
/// and trailing bytes; rows bottom to top, values that vary by row and
/// column (so a row in the wrong place changes the coefficients).
fn pfm(w: usize, h: usize, grey: bool, scale: &str, sep: &str, trailing: &[u8]) -> Vec<u8> {
    let sig = if grey { "Pf" } else { "PF" };
    let mut b = format!("{sig}\n{w} {h}\n{scale}{sep}").into_bytes();
    let little = scale.starts_with('-');
    for stored in 0..h {
        for x in 0..w {
            for c in 0..if grey { 1 } else { 3 } {
                let v = (1 + x * 3 + c) as f32 * 0.01 + stored as f32 * 0.5;
                b.extend_from_slice(&if little {
                    v.to_le_bytes()
                } else {
                    v.to_be_bytes()
                });
            }
        }
    }
    b.extend_from_slice(trailing);
    b
}

#[test]
fn pfm_files_stream_to_the_whole_image_bits() {
    let s = Scratch::new("stream-pfm");
    for (w, h, grey, scale, sep, trailing, name) in [
        (32, 16, false, "-1.0", "\n", &b""[..], "a.pfm"),
        (200, 100, false, "-1.0", "\n", &b""[..], "blocks.pfm"), // 64 + 36 rows
        (400, 200, true, "1.0", "\n", &b"\n"[..], "grey_be.pfm"), // big-endian, grey, note
        (40, 20, false, "-2.5", "\r\n", &b""[..], "crlf.pfm"),   // scale note, CRLF
        (37, 37, false, "-1", "\n", &b""[..], "sq.hdr"),         // extension note, angular
    ] {
        let f = s.path(name);
        std::fs::write(&f, pfm(w, h, grey, scale, sep, trailing)).unwrap();
        same_as_load_env(&f, &LoadOptions::default(), true);
    }
    // Sanitize and an exposure through the streamed rows too.
    let f = s.path("nan.pfm");
    let mut b = pfm(200, 100, false, "-1.0", "\n", b"");
    let at = b.len() - 4 * 3 * 150; // a pixel near the top (stored last)
    b[at..at + 4].copy_from_slice(&f32::NAN.to_le_bytes());
    b[at + 12..at + 16].copy_from_slice(&(-2.0f32).to_le_bytes());
    std::fs::write(&f, &b).unwrap();
    let opts = LoadOptions {
        pixels: sh9_io::PixelPolicy::Sanitize,
        exposure: 3.0,
        ..Default::default()
    };
    same_as_load_env(&f, &opts, true);
}

#[test]
fn pfm_errors_are_load_envs() {
    let s = Scratch::new("stream-pfm-err");
    let good = pfm(200, 100, false, "-1.0", "\n", b"");
    let mut cut = good.clone();
    cut.truncate(good.len() - 7);
    let mut nan = good.clone();
    nan[20..24].copy_from_slice(&f32::INFINITY.to_le_bytes());
    let mut huge = LoadOptions::default();
    huge.limits.max_pixels = 100;
    for (name, bytes, opts) in [
        ("cut.pfm", cut, LoadOptions::default()),
        (
            "long.pfm",
            [&good[..], &[0u8; 40]].concat(),
            LoadOptions::default(),
        ),
        (
            "zero.pfm",
            b"PF\n200 100\n0\n".to_vec(),
            LoadOptions::default(),
        ),
        ("head.pfm", b"PF\n200 10".to_vec(), LoadOptions::default()),
        ("inf.pfm", nan, LoadOptions::default()), // refused after the stream
        ("big.pfm", good.clone(), huge),
        (
            "odd.pfm",
            pfm(30, 20, false, "-1", "\n", b""),
            LoadOptions::default(),
        ),
    ] {
        let f = s.path(name);
        std::fs::write(&f, bytes).unwrap();
        let Err(want) = load_env(Source::Path(&f), &opts).map(|_| ()) else {
            panic!("{name}: load_env accepted it");
        };
        let got = streamed(&f, &opts).unwrap_err();
        assert_eq!(got, want.to_string(), "{name}");
    }
}

/// The streamed projection and notes of six faces, against load_env's.
fn faces_same_as_load_env(source: Source<'_>) {
    let whole = load_env(source, &LoadOptions::default()).unwrap();
    let view =
        sh9::ImageView::new(whole.image.width, whole.image.height, &whole.image.data).unwrap();
    let want = project_detailed(&view, &whole.layout).unwrap();
    // Decoded on a thread of its own and inline: the same bits either way.
    for decode_thread in [true, false] {
        let opts = LoadOptions {
            decode_thread,
            ..Default::default()
        };
        let mut proj: Option<StreamProjector> = None;
        let mut blocks = 0;
        let env = stream_env(source, &opts, &mut |layout, y0, rows| {
            blocks += 1;
            let p = proj.get_or_insert_with(|| StreamProjector::new(layout.clone()));
            p.feed(y0, rows).unwrap();
        })
        .unwrap();
        assert!(env.streamed);
        assert!(blocks >= 6, "{blocks} blocks");
        assert_eq!(env.name, whole.name);
        assert_eq!(env.warnings, whole.warnings);
        let got = proj.unwrap().finish().unwrap();
        assert_eq!(got.coeffs.c, want.coeffs.c, "decode_thread {decode_thread}");
        assert_eq!(got.solid_angle_sum, want.solid_angle_sum);
    }
}

#[test]
fn faces_stream_one_face_at_a_time_to_the_whole_image_bits() {
    let dir = probes_dir().join("cube/pisa");
    faces_same_as_load_env(Source::Path(&dir));
    let files = sh9_io::find_cube_faces(&dir).unwrap();
    faces_same_as_load_env(Source::Faces(&files));
}

#[test]
fn face_errors_are_load_envs() {
    let s = Scratch::new("stream-faces-err");
    let face = |n: usize| {
        sh9_io::encode(
            &common::test_image(n, n),
            sh9_io::Format::Pfm,
            &Default::default(),
            "t",
        )
        .unwrap()
    };
    let names = ["px", "nx", "py", "ny", "pz", "nz"];
    let mut files: Vec<_> = names.iter().map(|n| s.path(&format!("{n}.pfm"))).collect();
    for (i, f) in files.iter().enumerate() {
        // The fifth face has another size.
        std::fs::write(f, face(if i == 4 { 8 } else { 16 })).unwrap();
    }
    let opts = LoadOptions::default();
    let want = load_env(Source::Faces(&files), &opts)
        .unwrap_err()
        .to_string();
    assert!(want.contains("one size"), "{want}");
    let got = stream_env(Source::Faces(&files), &opts, &mut |_, _, _| {}).unwrap_err();
    assert_eq!(got.to_string(), want);
    // A layout asked for that six faces cannot be: load_env's error.
    std::fs::write(&files[4], face(16)).unwrap();
    let latlong = LoadOptions {
        layout: Some(sh9::layout::LayoutKind::LatLong),
        ..Default::default()
    };
    let want = load_env(Source::Faces(&files), &latlong)
        .unwrap_err()
        .to_string();
    let got = stream_env(Source::Faces(&files), &latlong, &mut |_, _, _| {}).unwrap_err();
    assert_eq!(got.to_string(), want);
    files.truncate(5);
    let want = load_env(Source::Faces(&files), &opts)
        .unwrap_err()
        .to_string();
    let got = stream_env(Source::Faces(&files), &opts, &mut |_, _, _| {}).unwrap_err();
    assert_eq!(got.to_string(), want);
}

#[test]
fn other_formats_fall_back_to_one_block() {
    let s = Scratch::new("stream-png");
    let img = common::test_image(32, 16);
    let f = s.path("m.png");
    std::fs::write(
        &f,
        sh9_io::encode(&img, sh9_io::Format::Png, &Default::default(), "t").unwrap(),
    )
    .unwrap();
    same_as_load_env(&f, &LoadOptions::default(), false);
}

/// Scanline OpenEXR files stream a chunk at a time; tiled ones fall back.
#[cfg(feature = "exr")]
mod exr_files {
    use super::*;
    use exr::prelude::*;

    /// A file with the given channels (`kind` picks the sample type) and
    /// encoding; each channel's values vary by row and column.
    fn exr_file(names: &[&str], w: usize, h: usize, half: bool, enc: Encoding) -> Vec<u8> {
        let n = w * h;
        let value =
            |c: usize, i: usize| 0.01 + (i % w) as f32 * 0.03 + (i / w) as f32 * (0.7 + c as f32);
        let list = names
            .iter()
            .enumerate()
            .map(|(c, name)| {
                let samples = if half {
                    FlatSamples::F16((0..n).map(|i| f16::from_f32(value(c, i))).collect())
                } else {
                    FlatSamples::F32((0..n).map(|i| value(c, i)).collect())
                };
                AnyChannel::new(*name, samples)
            })
            .collect();
        let channels = AnyChannels::sort(SmallVec::from_vec(list));
        let layer = Layer::new((w, h), LayerAttributes::named("main"), enc, channels);
        let mut out = std::io::Cursor::new(Vec::new());
        exr::image::Image::from_layer(layer)
            .write()
            .non_parallel()
            .to_buffered(&mut out)
            .unwrap();
        out.into_inner()
    }

    fn enc(compression: Compression, line_order: LineOrder) -> Encoding {
        Encoding {
            compression,
            blocks: Blocks::ScanLines,
            line_order,
        }
    }

    #[test]
    fn scanline_exr_streams_to_the_whole_image_bits() {
        let s = Scratch::new("stream-exr");
        for (name, bytes) in [
            // sh9's own writer: f32, ZIP (16-line chunks).
            (
                "zip.exr",
                sh9_io::encode(
                    &common::test_image(200, 100),
                    sh9_io::Format::Exr,
                    &Default::default(),
                    "t",
                )
                .unwrap(),
            ),
            // Half RGBA, one line a chunk, bottom chunk first; mislabelled.
            (
                "rgba.hdr",
                exr_file(
                    &["R", "G", "B", "A"],
                    120,
                    60,
                    true,
                    enc(Compression::Uncompressed, LineOrder::Decreasing),
                ),
            ),
            // Layer-prefixed channels, PIZ (32-line chunks), 4 chunks.
            (
                "prefixed.exr",
                exr_file(
                    &["diffuse.B", "diffuse.G", "diffuse.R"],
                    256,
                    128,
                    true,
                    enc(Compression::PIZ, LineOrder::Increasing),
                ),
            ),
            // Grey, RLE.
            (
                "grey.exr",
                exr_file(
                    &["Y"],
                    64,
                    32,
                    false,
                    enc(Compression::RLE, LineOrder::Increasing),
                ),
            ),
        ] {
            let f = s.path(name);
            std::fs::write(&f, bytes).unwrap();
            same_as_load_env(&f, &LoadOptions::default(), true);
        }
    }

    #[test]
    fn tiled_exr_falls_back_to_a_whole_decode() {
        let s = Scratch::new("stream-exr-tiled");
        let tiled = Encoding {
            compression: Compression::ZIP16,
            blocks: Blocks::Tiles(Vec2(16, 16)),
            line_order: LineOrder::Increasing,
        };
        let f = s.path("tiled.exr");
        std::fs::write(&f, exr_file(&["R", "G", "B"], 64, 32, true, tiled)).unwrap();
        same_as_load_env(&f, &LoadOptions::default(), false);
    }

    #[test]
    fn exr_errors_are_load_envs() {
        let s = Scratch::new("stream-exr-err");
        let good = exr_file(
            &["R", "G", "B"],
            128,
            64,
            false,
            enc(Compression::ZIP16, LineOrder::Increasing),
        );
        let mut nan = exr_file(
            &["R", "G", "B"],
            128,
            64,
            false,
            enc(Compression::Uncompressed, LineOrder::Increasing),
        );
        let at = nan.len() - 40;
        nan[at..at + 4].copy_from_slice(&f32::NAN.to_le_bytes());
        let mut huge = LoadOptions::default();
        huge.limits.max_pixels = 100;
        for (name, bytes, opts) in [
            (
                "cut.exr",
                good[..good.len() - 300].to_vec(),
                LoadOptions::default(),
            ),
            ("head.exr", good[..200].to_vec(), LoadOptions::default()),
            ("nan.exr", nan, LoadOptions::default()),
            ("big.exr", good.clone(), huge),
            (
                "depth.exr",
                exr_file(&["Z"], 64, 32, false, Encoding::UNCOMPRESSED),
                LoadOptions::default(),
            ),
        ] {
            let f = s.path(name);
            std::fs::write(&f, bytes).unwrap();
            let Err(want) = load_env(Source::Path(&f), &opts).map(|_| ()) else {
                panic!("{name}: load_env accepted it");
            };
            let got = streamed(&f, &opts).unwrap_err();
            assert_eq!(got, want.to_string(), "{name}");
        }
    }
}
