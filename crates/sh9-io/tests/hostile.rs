//! Hostile and huge inputs (issue #10): the size a file claims is checked
//! against the limit before anything is allocated, special files are refused
//! before they are opened, outputs never overwrite inputs. Each test is named
//! after the defect it guards against.

mod common;

use common::{assert_names_file, test_image, ExpectError, Scratch};
use sh9_io::{load_bytes, load_bytes_with, IoError, Limits, MAX_PIXELS};

/// A valid 4x4 OpenEXR whose dataWindow is rewritten to claim `w x h`.
fn exr_claiming(w: i32, h: i32) -> Vec<u8> {
    let mut b = sh9_io::encode(
        &test_image(4, 4),
        sh9_io::Format::Exr,
        &Default::default(),
        "t",
    )
    .expect("encode a 4x4 EXR");
    let key = b"dataWindow\0box2i\0";
    let at = b
        .windows(key.len())
        .position(|w| w == key)
        .expect("the EXR header has a dataWindow")
        + key.len()
        + 4; // the attribute's size field
    for (i, v) in [0i32, 0, w - 1, h - 1].iter().enumerate() {
        b[at + 4 * i..at + 4 * i + 4].copy_from_slice(&v.to_le_bytes());
    }
    b
}

#[test]
fn tiny_exr_claiming_16777216x16_is_refused_before_allocating() {
    // 3.9 KB once allocated 3 GiB: 2^28 pixels is twice the default limit.
    let e = load_bytes(&exr_claiming(16_777_216, 16), "claim.exr").expect_error();
    assert!(matches!(e, IoError::TooLarge { .. }), "{e}");
    let msg = assert_names_file(&e, "claim.exr");
    assert!(
        msg.contains("16777216x16") && msg.contains(&MAX_PIXELS.to_string()),
        "{msg}"
    );
}

#[test]
fn old_style_rle_hdr_claiming_23168x11584_is_refused_before_decoding() {
    // Old-style run lengths (1,1,1,n) let 139 KB decode to 3 GB; the header
    // claim alone (268378112 pixels) is over the default limit.
    let mut b = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 11584 +X 23168\n".to_vec();
    b.extend_from_slice(&[128, 128, 128, 128]);
    for _ in 0..64 {
        b.extend_from_slice(&[1, 1, 1, 255]);
    }
    let e = load_bytes(&b, "oldrle.hdr").expect_error();
    assert!(matches!(e, IoError::TooLarge { .. }), "{e}");
    let msg = assert_names_file(&e, "oldrle.hdr");
    assert!(
        msg.contains("23168x11584") && msg.contains("134217728"),
        "{msg}"
    );
}

#[test]
fn sixteen_k_latlong_header_passes_the_default_limit() {
    // 16384x8192 is exactly the default limit: the header passes and the
    // missing data is reported as truncation (no 1.5 GiB allocation: the
    // PFM decoder checks the length first).
    let e = load_bytes(b"PF\n16384 8192\n-1.0\n\0\0\0\0", "16k.pfm").expect_error();
    assert!(matches!(e, IoError::Truncated { .. }), "{e}");
    // One pixel more is refused.
    let e = load_bytes(b"PF\n16385 8192\n-1.0\n\0\0\0\0", "16k1.pfm").expect_error();
    assert!(matches!(e, IoError::TooLarge { .. }), "{e}");
}

#[test]
fn max_pixels_limit_is_the_callers() {
    let b = sh9_io::encode(
        &test_image(8, 4),
        sh9_io::Format::Pfm,
        &Default::default(),
        "t",
    )
    .unwrap();
    let tight = Limits { max_pixels: 31 };
    let e = load_bytes_with(&b, "eight.pfm", tight).expect_error();
    let msg = assert_names_file(&e, "eight.pfm");
    assert!(
        msg.contains("8x4 = 32 pixels") && msg.contains("limit of 31 pixels"),
        "{msg}"
    );
    assert!(load_bytes_with(&b, "eight.pfm", Limits { max_pixels: 32 }).is_ok());
    // Every decoder honours it.
    for fmt in [
        sh9_io::Format::Hdr,
        sh9_io::Format::Exr,
        sh9_io::Format::Png,
    ] {
        let b = sh9_io::encode(&test_image(8, 4), fmt, &Default::default(), "t").unwrap();
        let e = load_bytes_with(&b, "x", tight).expect_error();
        assert!(matches!(e, IoError::TooLarge { .. }), "{fmt:?}: {e}");
    }
}

#[test]
fn exposure_header_making_pixels_infinite_says_so() {
    // EXPOSURE=1e-40: dividing it out overflows f32; it used to surface as
    // "N pixel(s) are NaN or infinite" with no cause.
    let mut b = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\nEXPOSURE=1e-40\n\n-Y 1 +X 2\n".to_vec();
    b.extend_from_slice(&[128, 128, 128, 129, 128, 128, 128, 129]);
    let e = load_bytes(&b, "exp.hdr").expect_error();
    let msg = assert_names_file(&e, "exp.hdr");
    assert!(
        msg.contains("EXPOSURE=") && msg.contains("non-finite"),
        "{msg}"
    );
}

#[cfg(unix)]
fn mkfifo(p: &std::path::Path) {
    let ok = std::process::Command::new("mkfifo")
        .arg(p)
        .status()
        .unwrap();
    assert!(ok.success(), "mkfifo {}", p.display());
}

#[cfg(unix)]
#[test]
fn fifo_input_is_refused_without_blocking() {
    // Reading a FIFO with no writer blocked forever.
    let dir = Scratch::new("fifo");
    let p = dir.path("pipe.hdr");
    mkfifo(&p);
    let e = sh9_io::load(&p).expect_error();
    assert!(matches!(e, IoError::NotRegular { .. }), "{e}");
    assert!(assert_names_file(&e, &p.display().to_string()).contains("FIFO"));
}

#[cfg(unix)]
#[test]
fn device_input_is_refused_before_reading() {
    // /dev/zero never ends: reading it ran out of memory.
    let e = sh9_io::load(std::path::Path::new("/dev/zero")).expect_error();
    assert!(matches!(e, IoError::NotRegular { .. }), "{e}");
    assert_names_file(&e, "/dev/zero");
}

#[test]
fn file_larger_than_any_image_within_the_limit_is_refused_before_reading() {
    let dir = Scratch::new("big");
    let p = dir.path("big.pfm");
    std::fs::write(&p, vec![0u8; 2000]).unwrap();
    let limits = Limits { max_pixels: 1 };
    // 32 bytes a pixel + 64 MiB of headers: a 2000-byte file passes...
    assert!(!matches!(
        sh9_io::load_with(&p, limits),
        Err(IoError::TooLarge { .. })
    ));
    // ...and read_regular with a byte bound below it does not.
    let e = sh9_io::read_regular(&p, "big.pfm", 1000).unwrap_err();
    assert!(e.to_string().contains("2000 bytes"), "{e}");
}

#[cfg(unix)]
#[test]
fn output_that_is_the_input_is_refused_through_links() {
    let dir = Scratch::new("same");
    let input = dir.path("in.hdr");
    std::fs::write(&input, b"original").unwrap();
    let link = dir.path("link.hdr");
    std::os::unix::fs::symlink(&input, &link).unwrap();
    let hard = dir.path("hard.hdr");
    std::fs::hard_link(&input, &hard).unwrap();
    for out in [&input, &link, &hard] {
        let e = sh9_io::check_output(out, &[&input]).unwrap_err();
        assert!(e.to_string().contains("is the input"), "{e}");
    }
    assert!(sh9_io::check_output(&dir.path("new.hdr"), &[&input]).is_ok());
    assert_eq!(std::fs::read(&input).unwrap(), b"original");
}

#[cfg(unix)]
#[test]
fn existing_special_destination_is_refused() {
    let dir = Scratch::new("dest-fifo");
    let p = dir.path("out.hdr");
    mkfifo(&p);
    let e = sh9_io::check_output(&p, &[]).unwrap_err();
    assert!(e.to_string().contains("not a regular file"), "{e}");
    let e = sh9_io::check_writable(std::path::Path::new("/dev/null")).unwrap_err();
    assert!(e.to_string().contains("not a regular file"), "{e}");
}

#[test]
fn io_errors_keep_their_source() {
    use std::error::Error as _;
    let dir = Scratch::new("source");
    let e = sh9_io::save(
        &dir.path("missing-dir/out.hdr"),
        &test_image(2, 1),
        &Default::default(),
    )
    .unwrap_err();
    // Either a WriteFailed with its io::Error, or the directory check's words.
    if let IoError::WriteFailed { .. } = e {
        assert!(e.source().is_some());
    }
    let e = sh9_io::read_regular(&dir.path("nope"), "nope", 10).unwrap_err();
    assert!(matches!(e, IoError::NotFound { .. }), "{e}");
}
