//! Instruction counts of the whole-robot functions, for callgrind (times on
//! a loaded machine mean little; instructions are deterministic):
//!
//! ```sh
//! cargo build --release -p screwgen-robots --example tree_instructions
//! for what in none floor poses spatial poses-and-spatial poses+spatial all evaluator panda-tool panda-links; do
//!   valgrind --tool=callgrind --callgrind-out-file=/dev/null \
//!     target/release/examples/tree_instructions $what 2>&1 | grep "Collected"
//! done
//! ```
//!
//! Each run evaluates `what` on the same 1000 configurations; (its count −
//! the count of `none`) / 1000 is the cost of one call.

use std::hint::black_box;

use screwgen::{Chain, Kinematics, PoeTree, Tree};
use screwgen_robots::{PandaLinks, G1};

/// The Panda's tool pose alone, from the same URDF as `PandaLinks`.
#[derive(Kinematics)]
#[chain(urdf = "urdf/panda.urdf", base = "panda_link0", tip = "panda_link8")]
struct PandaTool;

const CALLS: usize = 1000;

/// Keeps a result alive in memory without moving it: `black_box(value)`
/// copies it into the call's argument, and glibc copies large values
/// (`frame_kinematics`' 14.4 KB) with `rep movsb`, which callgrind counts
/// once per byte: 14 400 "instructions" a call that were the harness's,
/// not the function's.
fn consume<T>(value: &T) {
    black_box(value);
}

fn inputs<const N: usize>() -> Vec<[f64; N]> {
    (0..CALLS)
        .map(|call| core::array::from_fn(|i| ((call * 31 + i * 7) as f64 * 0.013).sin()))
        .collect()
}

fn main() {
    let what = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "none".to_string());
    let g1_inputs = inputs::<29>();
    let panda_inputs = inputs::<7>();
    let evaluator: PoeTree<f64, 29, 5> = G1.to_poe_tree().expect("a valid tree");
    for (theta, panda) in g1_inputs.iter().zip(&panda_inputs) {
        let theta = black_box(theta);
        let panda = black_box(panda);
        match what.as_str() {
            "none" => {}
            "floor" => {
                for &angle in theta {
                    black_box(angle.sin_cos());
                }
            }
            "poses" => consume(&G1.frame_poses(theta)),
            "spatial" => consume(&G1.frame_spatial_jacobians(theta)),
            "poses+spatial" => {
                consume(&G1.frame_poses(theta));
                consume(&G1.frame_spatial_jacobians(theta));
            }
            "poses-and-spatial" => consume(&G1.frame_poses_and_spatial_jacobians(theta)),
            "all" => consume(&G1.frame_kinematics(theta)),
            "evaluator" => consume(&evaluator.frame_kinematics(theta)),
            "panda-tool" => consume(&PandaTool.forward_kinematics(panda)),
            "panda-links" => consume(&PandaLinks.frame_poses(panda)),
            other => panic!("unknown `{other}`"),
        }
    }
}
