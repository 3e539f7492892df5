//! [`Rng`], in a file of its own: the tests' build script includes it
//! (`#[path]`), so that the host build needs neither the kit's `nalgebra`
//! feature nor nalgebra (cargo turns the feature on for the kit's host
//! build too, the generator's tests asking for it).

use rand_xoshiro::rand_core::{Rng as _, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// A seeded generator (xoshiro256++): the same seed gives the same
/// numbers on every run and machine.
///
/// ```
/// let mut rng = screwgen_testkit::Rng::new(1);
/// let u = rng.unit();
/// assert!((0.0..1.0).contains(&u));
/// let axis = rng.unit_vector();
/// assert!((axis.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-15);
/// ```
#[derive(Clone, Debug)]
pub struct Rng(Xoshiro256PlusPlus);

impl Rng {
    /// A generator seeded with `seed`.
    pub fn new(seed: u64) -> Self {
        Self(Xoshiro256PlusPlus::seed_from_u64(seed))
    }

    /// The next raw 64 bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0.next_u64()
    }

    /// The next raw 32 bits.
    pub fn next_u32(&mut self) -> u32 {
        self.0.next_u32()
    }

    /// Uniform in [0, 1): the top 53 bits of a draw.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [low, high).
    pub fn uniform(&mut self, low: f64, high: f64) -> f64 {
        low + (high - low) * self.unit()
    }

    /// Uniform in 0..n (n > 0).
    pub fn pick(&mut self, n: usize) -> usize {
        ((self.unit() * n as f64) as usize).min(n - 1)
    }

    /// True with probability `p`.
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    /// N values uniform in [low, high).
    pub fn array<const N: usize>(&mut self, low: f64, high: f64) -> [f64; N] {
        core::array::from_fn(|_| self.uniform(low, high))
    }

    /// A unit vector: axis-aligned (±x, ±y or ±z) half the time, so the
    /// generator's structural zeros are exercised, else of a random
    /// direction (a draw in the cube of norm above 0.2, normalized).
    pub fn unit_vector(&mut self) -> [f64; 3] {
        if self.chance(0.5) {
            let mut v = [0.0; 3];
            v[self.pick(3)] = if self.chance(0.5) { -1.0 } else { 1.0 };
            return v;
        }
        self.direction()
    }

    /// A unit vector of a random direction (never axis-aligned on
    /// purpose).
    pub fn direction(&mut self) -> [f64; 3] {
        loop {
            let v: [f64; 3] = self.array(-1.0, 1.0);
            let norm = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            if norm > 0.2 {
                return v.map(|x| x / norm);
            }
        }
    }

    /// A configuration with joint i uniform in `ranges[i]`.
    pub fn config<const N: usize>(&mut self, ranges: &[(f64, f64); N]) -> [f64; N] {
        core::array::from_fn(|i| self.uniform(ranges[i].0, ranges[i].1))
    }

    /// A configuration uniform within `limits` (as `Chain::joint_limits`
    /// returns them); an unbounded joint is drawn from [−π, π).
    ///
    /// ```
    /// let mut rng = screwgen_testkit::Rng::new(3);
    /// let theta = rng.within(&[Some([0.0, 0.5]), None]);
    /// assert!((0.0..0.5).contains(&theta[0]));
    /// assert!((-3.15..3.15).contains(&theta[1]));
    /// ```
    pub fn within<const N: usize>(&mut self, limits: &[Option<[f64; 2]>; N]) -> [f64; N] {
        core::array::from_fn(|i| self.within_one(limits[i]))
    }

    /// [`Rng::within`] for joint counts known at run time.
    pub fn within_slice(&mut self, limits: &[Option<[f64; 2]>]) -> Vec<f64> {
        limits.iter().map(|&limit| self.within_one(limit)).collect()
    }

    /// Uniform within one joint's limit, [−π, π) if it has none.
    fn within_one(&mut self, limit: Option<[f64; 2]>) -> f64 {
        let [low, high] = limit.unwrap_or([-core::f64::consts::PI, core::f64::consts::PI]);
        self.uniform(low, high)
    }
}
