//! Instruction counts of numerical inverse kinematics, for callgrind (times
//! on a loaded machine mean little; instructions are deterministic):
//!
//! ```sh
//! cargo build --release -p screwgen-robots --example ik_instructions
//! for what in none ik; do
//!   valgrind --tool=callgrind --callgrind-out-file=/dev/null \
//!     target/release/examples/ik_instructions $what 2>&1 | grep "Collected"
//! done
//! ```
//!
//! Each run solves `what` for the same 100 targets of the Panda and the UR5
//! ([`PoeChain`]s, Levenberg–Marquardt with the default options), each the
//! pose of a configuration and solved from another; (its count − the count
//! of `none`) / 200 is the cost of one solve.

use std::hint::black_box;

use screwgen::{solve_ik, Chain, IkOptions, PoeChain};
use screwgen_robots::{Panda, Ur5};

const TARGETS: usize = 100;

fn configuration<const N: usize>(call: usize, offset: usize) -> [f64; N] {
    core::array::from_fn(|i| ((call * 31 + i * 7 + offset) as f64 * 0.013).sin())
}

/// Solves every target of `chain` with `solve`; the iterations taken in all (plus a
/// checksum of the answers).
fn run<const N: usize>(
    chain: &PoeChain<f64, N>,
    solve: &dyn Fn(&PoeChain<f64, N>, &[f64; N], &[f64; N]) -> usize,
) -> usize {
    (0..TARGETS)
        .map(|call| {
            let target = configuration::<N>(call, 0);
            let guess = configuration::<N>(call, 5);
            solve(chain, black_box(&target), black_box(&guess))
        })
        .sum()
}

fn main() {
    let what = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "none".to_string());
    let panda: PoeChain<f64, 7> = Panda.to_poe_chain().expect("a valid chain");
    let ur5: PoeChain<f64, 6> = Ur5.to_poe_chain().expect("a valid chain");
    let iterations = match what.as_str() {
        "none" => 0,
        "ik" => {
            fn fixed<const N: usize>(
                chain: &PoeChain<f64, N>,
                target: &[f64; N],
                guess: &[f64; N],
            ) -> usize {
                let pose = chain.forward_kinematics(target);
                let solution =
                    solve_ik(chain, &pose, guess, &IkOptions::default()).expect("valid input");
                // The answer's bits, folded into the count printed (a change
                // of any answer changes the number).
                let bits = solution.theta.iter().fold(0u64, |hash, value| {
                    (hash ^ value.to_bits()).wrapping_mul(0x100_0000_01b3)
                });
                black_box(solution.theta);
                solution.iterations + (bits % 1000) as usize
            }
            run(&panda, &fixed) + run(&ur5, &fixed)
        }
        other => panic!("unknown case {other}: none, ik"),
    };
    println!("{what}: {iterations} iterations");
}
