//! What the instruction-count examples share (each includes this file as
//! `mod instructions;`): the fixed inputs, the workload named on the
//! command line, and the sin/cos floor a run is compared with.
#![allow(dead_code)] // each includer uses its own part

use std::hint::black_box;

/// The evaluations in one run: (a run's count − the count of `none`) /
/// `CALLS` is the cost of one call.
pub const CALLS: usize = 1000;

/// `CALLS` configurations of N values in [−1, 1], the same every run;
/// `seed` shifts them (another seed for θ̇, θ̈).
pub fn inputs<const N: usize>(seed: usize) -> Vec<[f64; N]> {
    (0..CALLS).map(|call| configuration(call, seed)).collect()
}

/// The configuration number `call` of [`inputs`] with `seed`.
pub fn configuration<const N: usize>(call: usize, seed: usize) -> [f64; N] {
    core::array::from_fn(|i| ((call * 31 + i * 7 + seed) as f64 * 0.013).sin())
}

/// The command line's argument number `index` (from 1), `default` where
/// there is none.
pub fn argument(index: usize, default: &str) -> String {
    std::env::args()
        .nth(index)
        .unwrap_or_else(|| default.to_string())
}

/// The floor of a function of θ: one `sin_cos` per joint.
pub fn floor(theta: &[f64]) {
    for &angle in theta {
        black_box(angle.sin_cos());
    }
}
