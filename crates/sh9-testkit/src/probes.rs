//! The seven shared Debevec probe files, reduced to small maps for tests
//! that integrate over every texel.

use sh9::layout::{EnvLayout, LayoutKind};

/// Every shared Debevec probe file: path under `../shared/probes`, layout.
pub const DEBEVEC: [(&str, LayoutKind); 7] = [
    ("angular/grace_probe.hdr", LayoutKind::Angular),
    ("cross/grace_cross.hdr", LayoutKind::VCross),
    ("cross/rnl_cross.hdr", LayoutKind::VCross),
    ("cross/stpeters_cross.hdr", LayoutKind::VCross),
    ("latlong/grace_latlong_512x256.hdr", LayoutKind::LatLong),
    ("latlong/stpeters_latlong_1500x750.hdr", LayoutKind::LatLong),
    ("cube/pisa", LayoutKind::Faces),
];

/// A probe (`rel` under `../shared/probes`; a folder of six faces for
/// `Faces`) box-filtered down by `factor` on each axis, with its layout;
/// `None` when the shared files are missing.
pub fn small(rel: &str, kind: LayoutKind, factor: usize) -> Option<(sh9_io::Image, EnvLayout)> {
    let path = crate::probe(rel);
    let img = if kind == LayoutKind::Faces {
        let faces: Vec<_> = sh9_io::FACE_NAMES
            .iter()
            .map(|f| path.join(format!("{f}.hdr")))
            .collect();
        sh9_io::load_cube_faces(&faces).ok()?.0
    } else {
        sh9_io::load(&path).ok()?.image
    };
    let small = img.resample_box(img.width / factor, img.height / factor);
    let layout = EnvLayout::new(kind, small.width, small.height).ok()?;
    Some((small, layout))
}
