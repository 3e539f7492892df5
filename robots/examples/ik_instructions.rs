//! Instruction counts of numerical inverse kinematics, for callgrind (times
//! on a loaded machine mean little; instructions are deterministic):
//!
//! ```sh
//! cargo build --release -p screwgen-robots --features instructions --example ik_instructions
//! for what in none ik dyn-ik; do
//!   valgrind --tool=callgrind --callgrind-out-file=/dev/null \
//!     target/release/examples/ik_instructions $what 2>&1 | grep "Collected"
//! done
//! ```
//!
//! Each run solves `what` for the same 100 targets of the Panda and the UR5
//! (Levenberg–Marquardt with the default options), each the pose of a
//! configuration and solved from another: `ik` with [`solve_ik`] on their
//! [`PoeChain`]s, `dyn-ik` with [`DynChain::solve_ik`] on the same arms as
//! [`DynChain`]s (the same answers: the number printed, iterations plus a
//! checksum of the answers, is the same). (Its count − the count of `none`)
//! / 200 is the cost of one solve.

use std::hint::black_box;

use screwgen::{solve_ik, Chain, DynChain, IkOptions, PoeChain, Se3};
use screwgen_robots::{Panda, Ur5};

mod instructions;
use instructions::configuration;

const TARGETS: usize = 100;

/// The answer's bits, folded into the number printed (a change of any
/// answer changes it).
fn checksum(theta: &[f64]) -> usize {
    let bits = theta.iter().fold(0u64, |hash, value| {
        (hash ^ value.to_bits()).wrapping_mul(0x100_0000_01b3)
    });
    (bits % 1000) as usize
}

/// Solves every target of `chain` (N joints) with `solve`, which returns
/// the iterations taken and the answer; their sum, plus a checksum of the
/// answers.
fn run<const N: usize>(
    chain: &PoeChain<f64, N>,
    mut solve: impl FnMut(&Se3<f64>, &[f64; N]) -> (usize, Vec<f64>),
) -> usize {
    (0..TARGETS)
        .map(|call| {
            let target = chain.forward_kinematics(&configuration::<N>(call, 0));
            let guess = configuration::<N>(call, 5);
            let (iterations, theta) = solve(black_box(&target), black_box(&guess));
            iterations + checksum(&theta)
        })
        .sum()
}

fn main() {
    let what = instructions::argument(1, "none");
    let panda: PoeChain<f64, 7> = Panda.to_poe_chain().expect("a valid chain");
    let ur5: PoeChain<f64, 6> = Ur5.to_poe_chain().expect("a valid chain");
    let (dyn_panda, dyn_ur5) = (DynChain::from(panda), DynChain::from(ur5));
    let options = IkOptions::default();
    let total = match what.as_str() {
        "none" => 0,
        "ik" => {
            run(&panda, |target, guess| {
                let solution = solve_ik(&panda, target, guess, &options).expect("valid input");
                (solution.iterations, solution.theta.to_vec())
            }) + run(&ur5, |target, guess| {
                let solution = solve_ik(&ur5, target, guess, &options).expect("valid input");
                (solution.iterations, solution.theta.to_vec())
            })
        }
        "dyn-ik" => {
            run(&panda, |target, guess| {
                let solution = dyn_panda
                    .solve_ik(target, guess, &options)
                    .expect("valid input");
                (solution.iterations, solution.theta)
            }) + run(&ur5, |target, guess| {
                let solution = dyn_ur5
                    .solve_ik(target, guess, &options)
                    .expect("valid input");
                (solution.iterations, solution.theta)
            })
        }
        other => panic!("unknown case {other}: none, ik, dyn-ik"),
    };
    println!("{what}: {total} (iterations + checksum of the answers)");
}
