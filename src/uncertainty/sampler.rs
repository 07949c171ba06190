//! Random draws of one Monte Carlo sample, the same bits wherever it is
//! computed (docs/case-format.md, "Uncertainty").
//!
//! Sample i draws from its own counter-based stream: ChaCha20 keyed by the
//! case's `seed` (expanded to 32 bytes by `rand_core`'s documented PCG32
//! `seed_from_u64`), stream number i, from word 0. Sample i is therefore
//! the same whoever computes it, in whatever chunk, natively or in
//! WebAssembly: no state passes from one sample to the next.
//!
//! Normal deviates are made from two uniform draws by the Box-Muller
//! transform with the `libm` crate's `log`, `sqrt` and `cos` (pure Rust, the
//! same bits on every target). `rand_distr`'s ziggurat would call `f64::exp`
//! and `ln` through `num-traits`, whose `std` feature is on in this build
//! (through `num-complex`), and the platform's last bits may differ.

use rand::distr::{Distribution, Open01, StandardUniform};
use rand::SeedableRng;
use rand_chacha::ChaCha20Rng;

/// Truncation of every deviate: ±3 standard deviations.
pub const TRUNCATION_SIGMAS: f64 = 3.0;

/// Draws before [`SampleRng::factor`] gives up on the truncation interval
/// and returns ε = 0. The interval always holds at least (−min(3σ, 1), 0],
/// a third of the normal's mass or more for the accepted CoVs, so the
/// chance of reaching this is below 0.67¹⁰⁰⁰.
const MAX_DRAWS: usize = 1000;

/// The random stream of one sample.
#[derive(Debug, Clone)]
pub struct SampleRng(ChaCha20Rng);

impl SampleRng {
    /// The stream of sample `index` for `seed`.
    pub fn new(seed: u64, index: u64) -> Self {
        let mut rng = ChaCha20Rng::seed_from_u64(seed);
        rng.set_stream(index);
        rng.set_word_pos(0);
        SampleRng(rng)
    }

    /// A standard normal deviate (Box-Muller, cosine branch): two uniform
    /// draws, u₁ in (0, 1) and u₂ in [0, 1). `log` and `cos` from `libm`, the
    /// same code natively and in wasm; the square root is IEEE's correctly
    /// rounded one everywhere (`f64::sqrt`, one wasm instruction, the same
    /// bits as `libm::sqrt`).
    pub fn standard_normal(&mut self) -> f64 {
        let u1: f64 = Open01.sample(&mut self.0);
        let u2: f64 = StandardUniform.sample(&mut self.0);
        (-2.0 * libm::log(u1)).sqrt() * libm::cos(2.0 * std::f64::consts::PI * u2)
    }

    /// ε = cov·z with z standard normal, truncated to |z| ≤ 3 and to
    /// lo < ε < hi (rejection: redrawn until inside, which is exactly the
    /// truncated normal). A zero CoV gives ε = 0 (after the same draws).
    pub fn factor(&mut self, cov: f64, lo: f64, hi: f64) -> f64 {
        for _ in 0..MAX_DRAWS {
            let z = self.standard_normal();
            let eps = cov * z;
            if z.abs() <= TRUNCATION_SIGMAS && eps > lo && eps < hi {
                return eps;
            }
        }
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn streams_are_reproducible_and_distinct() {
        let a: Vec<f64> = (0..4)
            .map(|_| SampleRng::new(7, 3).standard_normal())
            .collect();
        assert!(a.iter().all(|x| x.to_bits() == a[0].to_bits()));
        let b = SampleRng::new(7, 4).standard_normal();
        let c = SampleRng::new(8, 3).standard_normal();
        assert_ne!(a[0].to_bits(), b.to_bits());
        assert_ne!(a[0].to_bits(), c.to_bits());
    }

    #[test]
    fn normal_deviates_have_unit_variance() {
        let n = 20_000;
        let z: Vec<f64> = (0..n)
            .map(|i| SampleRng::new(1, i).standard_normal())
            .collect();
        let mean = z.iter().sum::<f64>() / n as f64;
        let var = z.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
        // standard errors: 1/√n = 0.007 for the mean, √(2/n) = 0.01 for the variance
        assert!(mean.abs() < 0.03, "mean {mean}");
        assert!((var - 1.0).abs() < 0.04, "variance {var}");
    }

    #[test]
    fn factors_respect_the_truncation() {
        let mut r = SampleRng::new(2, 0);
        for _ in 0..5000 {
            let e = r.factor(0.5, -1.0, 0.2);
            assert!(e > -1.0 && e < 0.2 && e.abs() <= 1.5);
        }
        assert_eq!(SampleRng::new(2, 0).factor(0.0, -1.0, f64::INFINITY), 0.0);
    }
}
