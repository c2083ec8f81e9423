//! Deterministic Gaussian measurement noise: SplitMix64 feeding the Box–Muller
//! transform.
//!
//! SplitMix64 (Steele, Lea and Flood, 2014; the seeding generator of xoshiro) passes
//! BigCrush and needs one `u64` of state, so a seed fully determines the sequence on
//! every platform. Box–Muller turns two uniforms u₁ ∈ (0, 1] and u₂ ∈ [0, 1) into two
//! independent standard normals
//!
//! ```text
//! r = √(−2 ln u₁),   z₀ = r cos 2πu₂,   z₁ = r sin 2πu₂
//! ```
//!
//! u₁ is never 0 (it is drawn from (0, 1]), so r ≤ √(−2 ln 2⁻⁵³) ≈ 8.57: the noise is
//! always finite.

/// A stream of standard normal pairs, reproducible from its seed.
#[derive(Debug, Clone)]
pub(super) struct Gaussian {
    state: u64,
}

impl Gaussian {
    pub(super) fn new(seed: u64) -> Gaussian {
        Gaussian { state: seed }
    }

    fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A uniform number k·2⁻⁵³ with k drawn from the top 53 bits: exactly representable,
    /// in [0, 1).
    fn uniform(&mut self) -> f64 {
        const SCALE: f64 = 1.0 / (1u64 << 53) as f64;
        (self.next_u64() >> 11) as f64 * SCALE
    }

    /// Two independent standard normal numbers.
    pub(super) fn pair(&mut self) -> (f64, f64) {
        let u1 = 1.0 - self.uniform();
        let u2 = self.uniform();
        let r = (-2.0 * u1.ln()).sqrt();
        let (sin, cos) = (std::f64::consts::TAU * u2).sin_cos();
        (r * cos, r * sin)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix64_matches_the_reference_sequence() {
        // First outputs of the reference C implementation seeded with 1234567.
        let mut generator = Gaussian::new(1_234_567);
        let expected = [
            6_457_827_717_110_365_317u64,
            3_203_168_211_198_807_973,
            9_817_491_932_198_370_423,
        ];
        for value in expected {
            assert_eq!(generator.next_u64(), value);
        }
    }

    #[test]
    fn normals_have_zero_mean_and_unit_variance() {
        let mut generator = Gaussian::new(42);
        let n = 200_000;
        let (mut sum, mut sum_sq) = (0.0, 0.0);
        for _ in 0..n / 2 {
            let (a, b) = generator.pair();
            sum += a + b;
            sum_sq += a * a + b * b;
        }
        let mean = sum / n as f64;
        let variance = sum_sq / n as f64 - mean * mean;
        // Standard errors: 1/√n ≈ 0.0022 for the mean, √(2/n) ≈ 0.0032 for the variance.
        assert!(mean.abs() < 0.012, "mean {mean}");
        assert!((variance - 1.0).abs() < 0.016, "variance {variance}");
    }
}
