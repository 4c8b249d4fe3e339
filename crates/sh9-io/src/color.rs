//! sRGB transfer functions and the tone-mapping operators used for 8-bit
//! previews.

/// How linear radiance is squeezed into [0, 1] before sRGB encoding for 8-bit
/// outputs (PNG/JPEG). Float outputs are never tone-mapped.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ToneMap {
    /// Clamp to [0, 1].
    #[default]
    Linear,
    /// Per-channel Reinhard, `x / (1 + x)`.
    Reinhard,
    /// Krzysztof Narkowicz's fit of the ACES filmic curve, per channel:
    /// `x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14)`, clamped.
    AcesFit,
}

/// sRGB-encodes a linear value in [0, 1] (clamped; NaN gives 0) to 8 bits,
/// rounding to nearest.
pub fn encode_srgb8(linear: f32) -> u8 {
    (srgb_oetf(linear) * 255.0 + 0.5) as u8
}

/// Linear value of an 8-bit sRGB code.
pub fn decode_srgb8(v: u8) -> f32 {
    srgb_eotf(f32::from(v) / 255.0)
}

/// sRGB encoding of a linear value, clamped to [0, 1] (NaN gives 0).
pub fn srgb_oetf(linear: f32) -> f32 {
    let l = if linear.is_nan() {
        0.0
    } else {
        linear.clamp(0.0, 1.0)
    };
    if l <= 0.003_130_8 {
        12.92 * l
    } else {
        1.055 * l.powf(1.0 / 2.4) - 0.055
    }
}

/// Linear value of an sRGB-encoded value in [0, 1].
pub fn srgb_eotf(e: f32) -> f32 {
    if e <= 0.040_45 {
        e / 12.92
    } else {
        ((e + 0.055) / 1.055).powf(2.4)
    }
}

/// Applies a tone-mapping operator per channel. Input NaN and negatives map
/// to 0 and +inf to the operator's white; the result is in [0, 1].
pub fn tonemap(v: [f32; 3], t: ToneMap) -> [f32; 3] {
    v.map(|x| {
        // NaN -> 0, negative -> 0, huge -> bounded (keeps ACES finite).
        let x = if x.is_nan() { 0.0 } else { x.clamp(0.0, 1e18) };
        let y = match t {
            ToneMap::Linear => x,
            ToneMap::Reinhard => x / (1.0 + x),
            ToneMap::AcesFit => (x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14),
        };
        y.clamp(0.0, 1.0)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb8_roundtrip_every_code() {
        for v in 0..=255u8 {
            assert_eq!(encode_srgb8(decode_srgb8(v)), v, "code {v}");
        }
    }

    #[test]
    fn srgb_known_values() {
        assert_eq!(encode_srgb8(0.0), 0);
        assert_eq!(encode_srgb8(1.0), 255);
        assert_eq!(encode_srgb8(2.0), 255);
        assert_eq!(encode_srgb8(-1.0), 0);
        assert_eq!(encode_srgb8(f32::NAN), 0);
        // 18% grey is sRGB 118.
        assert_eq!(encode_srgb8(0.18), 118);
        assert!((decode_srgb8(128) - 0.2158605).abs() < 1e-6);
    }

    #[test]
    fn tonemaps_are_bounded_and_monotonic() {
        for t in [ToneMap::Linear, ToneMap::Reinhard, ToneMap::AcesFit] {
            let mut prev = -1.0;
            for i in 0..2000 {
                let x = i as f32 * 0.01;
                let y = tonemap([x; 3], t)[0];
                assert!((0.0..=1.0).contains(&y));
                assert!(y >= prev, "{t:?} not monotonic at {x}");
                prev = y;
            }
            let odd = tonemap([f32::NAN, f32::INFINITY, -5.0], t);
            assert_eq!(odd[0], 0.0);
            assert!(odd[1] > 0.99);
            assert_eq!(odd[2], 0.0);
        }
        assert_eq!(
            tonemap([0.5, 1.0, 3.0], ToneMap::Reinhard),
            [1.0 / 3.0, 0.5, 0.75]
        );
        assert_eq!(tonemap([0.5, 1.0, 3.0], ToneMap::Linear), [0.5, 1.0, 1.0]);
    }
}
