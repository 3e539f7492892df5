//! Seeded random numbers (xoshiro256++), so every run checks the same chains
//! and configurations. The tests use it through `common`; `build.rs`, which
//! writes the random chains, includes this file with `#[path]`.

use rand_xoshiro::rand_core::{Rng as _, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// A seeded generator.
pub struct Rng(Xoshiro256PlusPlus);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(Xoshiro256PlusPlus::seed_from_u64(seed))
    }

    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.0.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Uniform in 0..n.
    pub fn pick(&mut self, n: usize) -> usize {
        ((self.unit() * n as f64) as usize).min(n - 1)
    }

    /// A unit vector: axis-aligned half the time (structural zeros), else general.
    pub fn unit_vector(&mut self) -> [f64; 3] {
        if self.unit() < 0.5 {
            let mut v = [0.0; 3];
            v[self.pick(3)] = if self.unit() < 0.5 { -1.0 } else { 1.0 };
            return v;
        }
        loop {
            let v = [(); 3].map(|_| self.uniform(-1.0, 1.0));
            let norm = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            if norm > 0.2 {
                return v.map(|x| x / norm);
            }
        }
    }

    /// A configuration with joint i uniform in `ranges[i]`.
    pub fn config<const N: usize>(&mut self, ranges: &[(f64, f64); N]) -> [f64; N] {
        let mut theta = [0.0; N];
        for (value, &(lo, hi)) in theta.iter_mut().zip(ranges) {
            *value = self.uniform(lo, hi);
        }
        theta
    }
}
