//! Deterministic noise for the fit tests and studies.

use std::f64::consts::PI;

/// Standard normal numbers from a seed: xorshift64* (Vigna 2016) for
/// uniforms in (0, 1), Box-Muller for the normal deviate.
pub struct Gauss(pub u64);

impl Gauss {
    pub fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        ((self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    #[allow(clippy::should_implement_trait)]
    pub fn next(&mut self) -> f64 {
        let (a, b) = (self.uniform(), self.uniform());
        (-2.0 * a.ln()).sqrt() * (2.0 * PI * b).cos()
    }
}

/// Adds Gaussian noise of `fraction` of each channel's mean radiance to
/// every sample (`Gauss(seed)`).
pub fn add_noise(samples: &mut [sh9::fit::Sample], fraction: f64, seed: u64) {
    let n = samples.len() as f64;
    let mean: [f64; 3] =
        std::array::from_fn(|c| samples.iter().map(|s| s.radiance[c]).sum::<f64>() / n);
    let mut g = Gauss(seed);
    for s in samples {
        for c in 0..3 {
            s.radiance[c] += fraction * mean[c] * g.next();
        }
    }
}
