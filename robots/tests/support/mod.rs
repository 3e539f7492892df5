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
        core::array::from_fn(|i| {
            let [low, high] = limits[i].unwrap_or([-core::f64::consts::PI, core::f64::consts::PI]);
            self.uniform(low, high)
        })
    }
}

/// A serial chain as a run-time tree with a frame on every link: frame k
/// (k < N) moves with joint k, at the joint's point q_k with the base's axes
/// at θ = 0, and frame N is the chain's tool frame g0. For a Panda, its
/// seven link frames and the flange: the poses a motion planner checks for
/// collisions.
pub fn link_frames<const N: usize, const F: usize>(
    chain: &screwgen::PoeChain<f64, N>,
) -> screwgen::PoeTree<f64, N, F> {
    use screwgen::nalgebra::Matrix3;
    use screwgen::{Se3, TreeFrame, TreeJoint};
    assert_eq!(F, N + 1, "one frame per link and the tool");
    let joints = core::array::from_fn(|j| TreeJoint::new(chain.joints()[j], j.checked_sub(1)));
    let frames = core::array::from_fn(|k| {
        if k < N {
            let home = Se3::from_parts(Matrix3::identity(), chain.joints()[k].point);
            TreeFrame::new(Some(k), home)
        } else {
            TreeFrame::new(N.checked_sub(1), *chain.home_pose())
        }
    });
    screwgen::PoeTree::new(joints, frames).expect("a valid chain gives a valid tree")
}

/// Every `SimdLevel` this CPU runs, the portable one first.
pub fn levels() -> Vec<screwgen::SimdLevel> {
    use screwgen::SimdLevel;
    [
        Some(SimdLevel::PORTABLE),
        SimdLevel::avx2(),
        SimdLevel::avx512(),
    ]
    .into_iter()
    .flatten()
    .collect()
}

/// The median time of one Criterion benchmark in ns per iteration, read from
/// Criterion's estimates under the target directory (`None` if it did not
/// run).
pub fn criterion_median_ns(group: &str, id: &str) -> Option<f64> {
    use std::path::PathBuf;
    // Criterion's directory for an id: `/` and `^` become `_`.
    let directory: String = id
        .chars()
        .map(|c| if matches!(c, '/' | '^') { '_' } else { c })
        .collect();
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .or_else(|| {
            let exe = std::env::current_exe().ok()?;
            exe.ancestors().nth(3).map(PathBuf::from)
        })
        .unwrap_or_else(|| PathBuf::from("target"));
    let path = target
        .join("criterion")
        .join(group)
        .join(directory)
        .join("new/estimates.json");
    let text = std::fs::read_to_string(path).ok()?;
    let json: serde_json::Value = serde_json::from_str(&text).ok()?;
    json["median"]["point_estimate"].as_f64()
}
