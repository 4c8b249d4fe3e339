//! One metric (issue 11): the error figures the viewer shows (the sh9-wasm
//! code path the page runs: projection, nine-term map, binned exact map,
//! `maps::error_stats`) equal what `sh9 compare --json` prints for the same
//! map file.

use assert_cmd::Command;
use serde_json::Value;
use sh9::layout::{EnvLayout, Layout, LayoutKind};
use sh9_io::{Image, SaveOptions};
use sh9_wasm::envmap::{DecodeOptions, EnvMap};
use sh9_wasm::maps;

/// The page's irradiance maps are `IRR_W x IRR_H` = 128 x 64 and its light
/// grid `LIGHT_GRID` = 64 (web/src/protocol.ts).
const IRR: (usize, usize) = (128, 64);
const LIGHT_GRID: usize = 64;

/// A 256x128 latlong: a blue-to-white sky plus a sun of 2.5 degrees radius
/// 500 times brighter, above the horizon at (0.3, 0.8, 0.52).
fn sun_and_sky() -> Image {
    let (w, h) = (256, 128);
    let ll = EnvLayout::new(LayoutKind::LatLong, w, h).unwrap();
    let s = [0.3f64, 0.8, 0.52];
    let n = (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt();
    let mut data = Vec::with_capacity(3 * w * h);
    for y in 0..h {
        for x in 0..w {
            let d = ll.texel_direction(x, y).unwrap();
            let cos = (d[0] * s[0] + d[1] * s[1] + d[2] * s[2]) / n;
            let sun = if cos > 2.5f64.to_radians().cos() {
                500.0
            } else {
                0.0
            };
            let sky = 0.5 + 0.5 * d[1].max(0.0);
            data.extend([sky + sun, sky + sun, 1.0 + sun].map(|v| v as f32));
        }
    }
    Image::from_data(w, h, data).unwrap()
}

#[test]
fn viewer_and_compare_print_the_same_error() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("sun.pfm");
    sh9_io::save(&path, &sun_and_sky(), &SaveOptions::default()).unwrap();

    let bytes = std::fs::read(&path).unwrap();
    let map = EnvMap::decode(&bytes, "sun.pfm", &DecodeOptions::default()).unwrap();
    let (c, _) = map.project().unwrap();
    let (w, h) = IRR;
    let sh = maps::sh_irradiance_map(&c, w, h).unwrap();
    let lights = maps::bin_lights(&map, LIGHT_GRID).unwrap();
    let exact = maps::exact_irradiance_map(&lights, &sh9::frame::IDENTITY, w, h).unwrap();
    let viewer = maps::error_stats(&sh, &exact, w, h, &c).unwrap();

    let out = Command::cargo_bin("sh9")
        .unwrap()
        .args(["compare", "--json", "--size", "64"])
        .arg(&path)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let j: Value = serde_json::from_slice(&out.stdout).unwrap();
    let lum = &j["errors"]["luminance"];
    let (mean, max) = (lum["mean"].as_f64().unwrap(), lum["max"].as_f64().unwrap());
    // Both are fractions of the same Phi over the same 128x64 latlong of
    // normals; they differ only by the viewer's exact map, which bins 2x2
    // texels into one light (documented < 1% of E at bin_lights) where
    // `sh9 compare` sums every texel. Measured: mean 8.012e-3 vs 8.005e-3,
    // max 2.273e-2 vs 2.243e-2 (3e-4 apart: the sun's horizon). 1e-3 of Phi
    // is about 3x that; the old mean-E normalisation or another channel
    // would be off by far more (the mean by 4x).
    assert!(
        (viewer.mean - mean).abs() < 1e-3,
        "viewer {viewer:?}, compare mean {mean}"
    );
    assert!(
        (viewer.max - max).abs() < 1e-3,
        "viewer {viewer:?}, compare max {max}"
    );
    eprintln!(
        "viewer mean {:.6} max {:.6}; compare mean {mean:.6} max {max:.6}",
        viewer.mean, viewer.max
    );
}
