//! Each kind of bad input gets a one-line error that names the file.

mod common;

use common::{assert_names_file, real_hdr, ExpectError, Scratch};
use sh9_io::{load, load_bytes, IoError};

/// Byte offset of the first scanline in a Radiance file.
fn data_start(b: &[u8]) -> usize {
    let blank = b.windows(2).position(|w| w == b"\n\n").unwrap() + 2;
    blank + b[blank..].iter().position(|&c| c == b'\n').unwrap() + 1
}

fn hdr_with_resolution(res: &str, pixels: &[u8]) -> Vec<u8> {
    let mut b = format!("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n{res}\n").into_bytes();
    b.extend_from_slice(pixels);
    b
}

#[test]
fn missing_file() {
    let e = load(std::path::Path::new("missing.hdr")).expect_error();
    assert!(matches!(e, IoError::NotFound { .. }));
    assert_eq!(
        assert_names_file(&e, "missing.hdr"),
        "missing.hdr: no such file"
    );
}

#[test]
fn directory_is_unreadable() {
    let dir = Scratch::new("bad-dir");
    let p = dir.path("looks_like.hdr");
    std::fs::create_dir(&p).unwrap();
    let e = load(&p).expect_error();
    let msg = assert_names_file(&e, &p.display().to_string());
    assert!(msg.ends_with("cannot read: is a directory"), "{msg}");
}

#[cfg(unix)]
#[test]
fn permission_denied_is_unreadable() {
    use std::os::unix::fs::PermissionsExt;
    let dir = Scratch::new("bad-perm");
    let p = dir.path("secret.hdr");
    std::fs::write(&p, real_hdr()).unwrap();
    std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o000)).unwrap();
    if std::fs::read(&p).is_ok() {
        // Running as root: permissions are not enforced; nothing to test.
        return;
    }
    let e = load(&p).expect_error();
    let msg = assert_names_file(&e, &p.display().to_string());
    assert!(msg.ends_with("cannot read: permission denied"), "{msg}");
}

#[test]
fn empty_file() {
    let dir = Scratch::new("bad-empty");
    let p = dir.path("empty.exr");
    std::fs::write(&p, b"").unwrap();
    let e = load(&p).expect_error();
    assert!(matches!(e, IoError::Empty { .. }));
    let msg = assert_names_file(&e, &p.display().to_string());
    assert!(msg.ends_with(": empty file"));
    assert_eq!(
        load_bytes(&[], "e.hdr").expect_error().to_string(),
        "e.hdr: empty file"
    );
}

#[test]
fn unknown_format() {
    let e = load_bytes(b"hello, world, this is text", "x.exr").expect_error();
    assert!(matches!(e, IoError::UnknownFormat { .. }));
    assert_eq!(
        assert_names_file(&e, "x.exr"),
        "x.exr: not an image sh9 can read (expected Radiance .hdr, OpenEXR, PFM, PNG or JPEG)"
    );
    // A TIFF / GIF by magic is just as unknown.
    assert!(matches!(
        load_bytes(b"GIF89a....", "a.gif"),
        Err(IoError::UnknownFormat { .. })
    ));
}

#[test]
fn truncated_hdr_in_scanlines_names_the_scanline() {
    let b = real_hdr();
    // Cut in the middle of the pixel data.
    let e = load_bytes(&b[..b.len() / 2], "grace.hdr").expect_error();
    assert!(matches!(e, IoError::Truncated { .. }));
    let msg = assert_names_file(&e, "grace.hdr");
    assert!(
        msg.starts_with("grace.hdr: truncated Radiance HDR: scanline "),
        "{msg}"
    );
    assert!(msg.ends_with(" of 512 ends early"), "{msg}");
    // Cut right after the header: scanline 1.
    let e = load_bytes(&b[..data_start(b)], "grace.hdr").expect_error();
    assert_eq!(
        e.to_string(),
        "grace.hdr: truncated Radiance HDR: scanline 1 of 512 ends early"
    );
}

#[test]
fn truncated_hdr_in_header() {
    let e = load_bytes(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n", "h.hdr").expect_error();
    let msg = assert_names_file(&e, "h.hdr");
    assert!(matches!(e, IoError::Truncated { .. }), "{msg}");
    let e = load_bytes(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 4", "h.hdr").expect_error();
    assert!(matches!(e, IoError::Truncated { .. }), "{e}");
}

#[test]
fn corrupt_rle_zero_length_run() {
    let mut b = real_hdr().to_vec();
    let s = data_start(&b);
    assert_eq!(&b[s..s + 2], &[2, 2]);
    b[s + 4] = 0; // first run code of the red channel
    let e = load_bytes(&b, "z.hdr").expect_error();
    assert!(matches!(e, IoError::Corrupt { .. }));
    assert_eq!(
        assert_names_file(&e, "z.hdr"),
        "z.hdr: corrupt Radiance HDR: scanline 1 of 512 has a zero-length run"
    );
}

#[test]
fn corrupt_rle_run_overruns_scanline() {
    // A hand-made 8-pixel scanline whose red channel claims a 100-pixel run.
    let e = load_bytes(
        &hdr_with_resolution("-Y 1 +X 8", &[2, 2, 0, 8, 128 + 100, 7]),
        "o.hdr",
    )
    .expect_error();
    let msg = assert_names_file(&e, "o.hdr");
    assert!(matches!(e, IoError::Corrupt { .. }));
    assert!(
        msg.contains("corrupt run-length data in scanline 1 of 1"),
        "{msg}"
    );
    // Old-style repeat running past the end.
    let px = [10, 10, 10, 130, 1, 1, 1, 200];
    let e = load_bytes(&hdr_with_resolution("-Y 1 +X 4", &px), "old.hdr").expect_error();
    assert!(matches!(e, IoError::Corrupt { .. }), "{e}");
}

#[test]
fn corrupt_rle_scanline_width_mismatch() {
    let mut b = real_hdr().to_vec();
    let s = data_start(&b);
    b[s + 3] ^= 1; // width low byte: 1024 -> 1025
    let e = load_bytes(&b, "w.hdr").expect_error();
    let msg = assert_names_file(&e, "w.hdr");
    assert!(
        msg.contains("scanline 1 of 512 says it is 1025 pixels wide, the header says 1024"),
        "{msg}"
    );
}

#[test]
fn zero_width_or_height() {
    for res in ["-Y 0 +X 16", "-Y 16 +X 0"] {
        let e = load_bytes(&hdr_with_resolution(res, &[]), "zero.hdr").expect_error();
        assert!(matches!(e, IoError::Dimensions { .. }), "{e}");
        assert!(assert_names_file(&e, "zero.hdr").contains("zero size"));
    }
    let e = load_bytes(b"PF\n0 4\n-1.0\n", "zero.pfm").expect_error();
    assert!(matches!(e, IoError::Dimensions { .. }), "{e}");
    assert_names_file(&e, "zero.pfm");
}

#[test]
fn absurd_dimensions_are_refused_before_allocating() {
    let e = load_bytes(
        &hdr_with_resolution("-Y 100000 +X 100000", &[0; 64]),
        "huge.hdr",
    )
    .expect_error();
    assert!(matches!(e, IoError::TooLarge { .. }), "{e}");
    assert!(assert_names_file(&e, "huge.hdr").contains("100000x100000"));
    let e = load_bytes(
        &hdr_with_resolution("-Y 18446744073709551615 +X 2", &[]),
        "ovf.hdr",
    )
    .expect_error();
    assert!(
        matches!(e, IoError::TooLarge { .. } | IoError::Corrupt { .. }),
        "{e}"
    );
    let e = load_bytes(b"PF\n70000 70000\n-1.0\n\0\0\0\0", "huge.pfm").expect_error();
    assert!(matches!(e, IoError::TooLarge { .. }), "{e}");
}

#[test]
fn header_size_disagreeing_with_data() {
    // Allowed size (2^27 pixels, the default limit) but a few bytes of data:
    // truncation, and no 1.5 GiB allocation on the way.
    let e = load_bytes(
        &hdr_with_resolution("-Y 8192 +X 16384", &[2, 2, 64, 0, 1, 2]),
        "liar.hdr",
    )
    .expect_error();
    assert!(matches!(e, IoError::Truncated { .. }), "{e}");
    assert_names_file(&e, "liar.hdr");
    // PFM: too few and too many bytes.
    let mut short = b"PF\n4 4\n-1.0\n".to_vec();
    short.extend_from_slice(&[0; 4 * 4 * 12 - 8]);
    let e = load_bytes(&short, "short.pfm").expect_error();
    assert!(matches!(e, IoError::Truncated { .. }), "{e}");
    assert_eq!(
        e.to_string(),
        "short.pfm: truncated PFM: row 4 of 4 (counting from the bottom, as stored) ends early"
    );
    let mut long = b"PF\n4 4\n-1.0\n".to_vec();
    long.extend_from_slice(&[0; 4 * 4 * 12 * 2]);
    let e = load_bytes(&long, "long.pfm").expect_error();
    assert!(matches!(e, IoError::Dimensions { .. }), "{e}");
    assert!(assert_names_file(&e, "long.pfm").contains("header says 4x4"));
}

#[test]
fn unsupported_radiance_variants() {
    let xyze = b"#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 1 +X 1\n\x80\x80\x80\x80";
    let e = load_bytes(xyze, "xyz.hdr").expect_error();
    assert!(matches!(e, IoError::Unsupported { .. }));
    assert!(assert_names_file(&e, "xyz.hdr").contains("32-bit_rle_xyze"));
    let e = load_bytes(&hdr_with_resolution("+X 4 -Y 4", &[0; 64]), "col.hdr").expect_error();
    assert!(matches!(e, IoError::Unsupported { .. }));
    assert!(assert_names_file(&e, "col.hdr").contains("column-major"));
}

#[test]
fn bad_resolution_line() {
    let e = load_bytes(&hdr_with_resolution("-Y abc +X 4", &[]), "r.hdr").expect_error();
    assert!(matches!(e, IoError::Corrupt { .. }));
    let msg = assert_names_file(&e, "r.hdr");
    assert!(msg.contains("bad resolution line \"-Y abc +X 4\""), "{msg}");
}

#[test]
fn garbage_header_is_bounded() {
    // No newline for 100 KiB: corrupt, not a search through all of it.
    let mut b = b"#?RADIANCE".to_vec();
    b.extend(std::iter::repeat_n(b'x', 100_000));
    let e = load_bytes(&b, "long.hdr").expect_error();
    assert!(matches!(e, IoError::Corrupt { .. }), "{e}");
    assert_names_file(&e, "long.hdr");
}

#[test]
fn truncated_pfm_header_and_bad_scale() {
    let e = load_bytes(b"PF\n4 4", "t.pfm").expect_error();
    assert!(matches!(e, IoError::Truncated { .. }), "{e}");
    let e = load_bytes(b"PF\n4 4\n0.0\n", "s.pfm").expect_error();
    assert!(matches!(e, IoError::Corrupt { .. }), "{e}");
    assert!(assert_names_file(&e, "s.pfm").contains("bad scale"));
}

#[test]
fn truncated_exr_png_and_jpeg() {
    let img = common::test_image(64, 48);
    for (fmt, name) in [
        (sh9_io::Format::Exr, "t.exr"),
        (sh9_io::Format::Png, "t.png"),
        (sh9_io::Format::Jpeg, "t.jpg"),
    ] {
        let b = sh9_io::encode(&img, fmt, &Default::default(), name).unwrap();
        let e = load_bytes(&b[..b.len() / 2], name).expect_error();
        let msg = assert_names_file(&e, name);
        assert!(
            matches!(e, IoError::Truncated { .. } | IoError::Corrupt { .. }),
            "{msg}"
        );
    }
}

#[test]
fn file_names_with_newlines_still_give_one_line() {
    let e = load_bytes(b"junk", "evil\nname.hdr").expect_error();
    let msg = e.to_string();
    assert!(!msg.contains('\n'));
    assert!(msg.starts_with("evil name.hdr: "));
}
