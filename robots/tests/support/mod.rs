//! Reproducible random numbers for the catalog's tests, benchmarks and
//! examples, which include this file with `#[path]`: one helper for "a
//! configuration uniform within the joint limits".
#![allow(dead_code)] // each includer uses its own part

use rand_xoshiro::rand_core::{Rng, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// A seeded generator (xoshiro256++): the same seed gives the same numbers.
pub struct Sampler(Xoshiro256PlusPlus);

impl Sampler {
    /// A generator seeded with `seed`.
    pub fn new(seed: u64) -> Self {
        Sampler(Xoshiro256PlusPlus::seed_from_u64(seed))
    }

    /// Uniform in [0, 1): the top 53 bits of a draw.
    pub fn unit(&mut self) -> f64 {
        (self.0.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [low, high).
    pub fn uniform(&mut self, low: f64, high: f64) -> f64 {
        low + (high - low) * self.unit()
    }

    /// A configuration uniform within `limits` (as `Chain::joint_limits`
    /// returns them); an unbounded joint is drawn from [−π, π).
    pub fn within<const N: usize>(&mut self, limits: &[Option<[f64; 2]>; N]) -> [f64; N] {
        core::array::from_fn(|i| self.within_one(limits[i]))
    }

    /// [`Sampler::within`] for joint counts known at run time.
    pub fn within_slice(&mut self, limits: &[Option<[f64; 2]>]) -> Vec<f64> {
        limits.iter().map(|&limit| self.within_one(limit)).collect()
    }

    /// Uniform within one joint's limit, [−π, π) if it has none.
    fn within_one(&mut self, limit: Option<[f64; 2]>) -> f64 {
        let [low, high] = limit.unwrap_or([-core::f64::consts::PI, core::f64::consts::PI]);
        self.uniform(low, high)
    }
}
