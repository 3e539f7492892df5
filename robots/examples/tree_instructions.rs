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

mod instructions;

/// Keeps a result alive in memory without moving it: `black_box(value)`
/// copies it into the call's argument, and glibc copies large values
/// (`frame_kinematics`' 14.4 KB) with `rep movsb`, which callgrind counts
/// once per byte: 14 400 "instructions" a call that were the harness's,
/// not the function's.
fn consume<T>(value: &T) {
    black_box(value);
}

fn main() {
    let what = instructions::argument(1, "none");
    let g1_inputs = instructions::inputs::<29>(0);
    let panda_inputs = instructions::inputs::<7>(0);
    let evaluator: PoeTree<f64, 29, 5> = G1.to_poe_tree().expect("a valid tree");
    for (theta, panda) in g1_inputs.iter().zip(&panda_inputs) {
        let theta = black_box(theta);
        let panda = black_box(panda);
        match what.as_str() {
            "none" => {}
            "floor" => instructions::floor(theta),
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
