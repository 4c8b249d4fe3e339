//! Tone mapping and sRGB on the CPU. The operators and the sRGB transfer
//! are `sh9-io`'s, the one copy ([`ToneMap`], [`tonemap`], [`srgb_encode`],
//! [`srgb_decode`], [`encode_srgb8`]); `tonemap()` and `srgb_encode()` in
//! `shaders/sh9.wgsl` implement the same formulas on the GPU, and the tests
//! compare GPU images against CPU references made with these functions.

pub use sh9_io::{encode_srgb8, srgb_eotf as srgb_decode, srgb_oetf as srgb_encode};
pub use sh9_io::{tonemap, ToneMap};

/// Parses `linear`, `reinhard`, `aces` (also `aces-fit`, `acesfit`).
pub fn tonemap_from_name(s: &str) -> Option<ToneMap> {
    match s.to_ascii_lowercase().as_str() {
        "linear" | "clamp" => Some(ToneMap::Linear),
        "reinhard" => Some(ToneMap::Reinhard),
        "aces" | "aces-fit" | "acesfit" => Some(ToneMap::AcesFit),
        _ => None,
    }
}

/// The `--tonemap` name of an operator.
pub fn tonemap_name(t: ToneMap) -> &'static str {
    match t {
        ToneMap::Linear => "linear",
        ToneMap::Reinhard => "reinhard",
        ToneMap::AcesFit => "aces",
    }
}

/// The exposure multiplier of `ev` stops: `2^ev`.
pub fn exposure_from_ev(ev: f32) -> f32 {
    ev.exp2()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_values() {
        assert_eq!(
            tonemap([0.5, 1.0, 3.0], ToneMap::Reinhard),
            [1.0 / 3.0, 0.5, 0.75]
        );
        assert_eq!(tonemap([-1.0, 0.5, 3.0], ToneMap::Linear), [0.0, 0.5, 1.0]);
        assert!(tonemap([1e30; 3], ToneMap::AcesFit)[0] <= 1.0);
        assert_eq!(encode_srgb8(0.18), 118);
        for v in 0..=255u8 {
            assert_eq!(encode_srgb8(srgb_decode(v as f32 / 255.0)), v);
        }
        assert_eq!(tonemap_from_name("ACES"), Some(ToneMap::AcesFit));
    }
}
